"""The STEP files (generator/outputs/step.py, `make step`), read back by two readers.

For the demo and the paper's gear set: each STEP file, read by build123d (OpenCASCADE) and by gmsh's
OCC import, holds the named solids it should, each one valid closed solid whose volume matches the
part's STL rendered by OpenSCAD from its own .scad within 0.5 %; the flanks, sampled on the re-read
geometry, lie within 1 um of hdgear's exact flank points; the assembly's parts overlap no more than
the STL assembly's. Marker `step` (make test-step; not in make test): build123d and gmsh are the
optional extra of requirements-step.txt.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from openscad_util import needs_openscad, render_cached
from tool_guard import uses

build123d = pytest.importorskip("build123d")
pytest.importorskip("gmsh")

import step_util  # noqa: E402
from generator.config.reader import load_config  # noqa: E402
from generator.design.gear_design import design_of  # noqa: E402
from generator.geometry.tooth_placement import place_teeth  # noqa: E402
from generator.kit.build import build_model  # noqa: E402
from generator.outputs import scad as scad_out  # noqa: E402
from generator.outputs import step as step_out  # noqa: E402

pytestmark = [pytest.mark.step, pytest.mark.slow]

CONFIGS = ["examples/demo.toml", "examples/paper.toml"]
#: The issue's bounds: volume against the STL, flank points against the re-read faces.
VOLUME_REL = 0.005
FLANK_TOL = 1e-3


@pytest.fixture(scope="module", params=CONFIGS, ids=["demo", "paper"])
@uses("render", "step")
def made(request, tmp_path_factory):
    """The gear set's SCAD files and STLs (OpenSCAD) and its STEP files, in one output folder."""
    out = tmp_path_factory.mktemp("step")
    gs = load_config(request.param, [])
    model = build_model(gs)
    scad_out.emit(model, out)
    _, st = step_out.write(model, out)
    stl = {}
    for part in ("print/flexspline", "print/circular_spline", "assembled/flexspline_assembled", "print/output_hub"):
        render_cached(out / f"{part}.scad", out / f"{part}.stl")
        stl[part.split("/")[1]] = out / f"{part}.stl"
    read = {name: step_util.named_solids(step_util.occ_read(out / "step" / name)) for name in st.shapes}
    return {"out": out, "gs": gs, "model": model, "fits": st.fits, "stl": stl,
            "profile": design_of(gs).profile, "read": read}


def stl_volume(path) -> float:
    """Signed tetrahedra of a binary STL [mm^3] (numpy, not either reader)."""
    b = path.read_bytes()
    n = int(np.frombuffer(b[80:84], "<u4")[0])
    rec = np.frombuffer(b[84:84 + 50 * n], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    v = rec["v"].astype(float)
    return float(np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6)


#: Each STEP file's solids, by name, and the STL of each (None: a bought part, no STL of its own).
def expected(model):
    roller = {f"roller_{i + 1}": None for i in range(len(model.wave_parts.centers))}
    return {"flexspline.step": {"flexspline": "flexspline"},
            "circular_spline.step": {"circular_spline": "circular_spline"},
            "assembly.step": {"circular_spline": "circular_spline", "flexspline": "flexspline_assembled", **roller},
            "wave_generator.step": roller,
            "output_hub.step": {"output_hub": "output_hub"}}


# --- exact points -----------------------------------------------------------------------------------------

def _rot(p, a):
    c, s = math.cos(a), math.sin(a)
    return p @ np.array([[c, s], [-s, c]])


def flex_points(profile, teeth, z, n=12, which=(0,)):
    """The exact flank points (profile.flank_points, dense and not at the fit's nodes) of teeth `which`,
    both flanks, at height z: tooth k's axis at 2 pi k / z1."""
    s = (np.arange(n) + 0.37) / n
    right, _ = profile.flank_points(s)
    pts = []
    for k in which:
        for side in (right, right * [-1.0, 1.0]):
            q = _rot(side, 2 * math.pi * k / teeth - 0.5 * math.pi)
            pts.append(np.column_stack([q, np.full(len(q), z)]))
    return np.concatenate(pts)


def deformed_points(profile, gs, z, n=12, which=(0,)):
    """The same flank points carried by the paper's placement (place_teeth: equal arc length,
    turned by lambda) at wave-generator angle 0."""
    pl = place_teeth(gs.curve(), gs.z1)
    s = (np.arange(n) + 0.37) / n
    right, _ = profile.flank_points(s)
    pts = []
    for k in which:
        for side in (right, right * [-1.0, 1.0]):
            local = side - [0.0, gs.neutral_radius]
            q = _rot(local, float(pl.axis_angle[k]) - 0.5 * math.pi) + pl.root[k]
            pts.append(np.column_stack([q, np.full(len(q), z)]))
    return np.concatenate(pts)


def cs_points(cs, z, n=12, which=(0,)):
    """The circular spline's flank points: rho (cos(a +- psi), sin(a +- psi)) with psi from
    InternalGear.space_half_angle (the involute's closed form), space k centred on 2 pi k / z2."""
    rho = cs.tip_radius + (np.arange(n) + 0.37) / n * (cs.root_radius - cs.tip_radius)
    psi = cs.space_half_angle(rho)
    pts = []
    for k in which:
        a = 2 * math.pi * k / cs.teeth
        for sg in (1.0, -1.0):
            pts.append(np.column_stack([rho * np.cos(a + sg * psi), rho * np.sin(a + sg * psi), np.full(n, z)]))
    return np.concatenate(pts)


def flank_cases(made):
    """(file, solid name, exact points) to measure."""
    gs, model, prof = made["gs"], made["model"], made["profile"]
    width, cup = float(gs["flexspline.width"]), model.cup
    teeth = (0, gs.z1 // 3)
    return [("flexspline.step", "flexspline", flex_points(prof, gs.z1, cup.length + 0.5 * width, which=teeth)),
            ("circular_spline.step", "circular_spline",
             cs_points(model.circular_spline, 0.5 * width, which=(0, gs.z2 // 4 + 1))),
            ("assembly.step", "flexspline", deformed_points(prof, gs, 0.5 * width, which=(0, gs.z1 // 4 + 1))),
            ("assembly.step", "circular_spline", cs_points(model.circular_spline, 0.5 * width, which=(1,)))]


# --- the tests -----------------------------------------------------------------------------------------------

@needs_openscad
def test_each_step_holds_valid_closed_named_solids_of_the_stl_volume(made):
    out = made["out"]
    report = []
    for name, solids in expected(made["model"]).items():
        path = out / "step" / name
        # build123d (OCC)
        got = made["read"][name]
        assert sorted(got) == sorted(solids), (name, sorted(got))
        for label, s in got.items():
            assert s.is_valid, (name, label)
            assert step_util.closed_shells(s) == [True], (name, label)
            if solids[label] is None:
                continue
            want = stl_volume(made["stl"][solids[label]])
            report.append((name, label, "build123d", s.volume, want))
            assert s.volume == pytest.approx(want, rel=VOLUME_REL), (name, label, s.volume, want)
        # gmsh
        g = step_util.GmshModel(path)
        try:
            vols = g.volumes()
            assert sorted(vols) == sorted(solids), (name, sorted(vols))
            for label, tag in vols.items():
                if solids[label] is None:
                    continue
                want = stl_volume(made["stl"][solids[label]])
                v = g.volume(tag)
                report.append((name, label, "gmsh", v, want))
                assert v == pytest.approx(want, rel=VOLUME_REL), (name, label, v, want)
        finally:
            g.close()
    for r in report:
        print(f"{r[0]} {r[1]} ({r[2]}): {r[3]:.2f} mm^3, STL {r[4]:.2f}: {100 * (r[3] / r[4] - 1):+.3f} %")


def test_the_flank_fit_is_measured_well_inside_1_um(made):
    """The fit's own measure (exact points between the interpolation points, projected)."""
    for part, dev in made["fits"].items():
        assert 0 <= dev < step_out.FIT_TOLERANCE, (part, dev)


def test_cs_flank_tangent_is_the_derivative_of_its_points(made):
    """cs_flank_points' closed-form tangent against a central difference of its own points."""
    cs = made["model"].circular_spline
    f = step_out.cs_flank_points(cs, cs.tip_radius, cs.root_radius)
    s = np.linspace(0.05, 0.95, 19)
    h = 1e-6
    d = (f(s + h)[0] - f(s - h)[0]) / (2 * h)
    assert np.allclose(f(s)[1], d / np.linalg.norm(d, axis=1)[:, None], atol=1e-7)


def test_flanks_on_the_reread_geometry_lie_within_1_um_of_the_exact_points(made):
    out = made["out"]
    for name, label, pts in flank_cases(made):
        path = out / "step" / name
        solid = made["read"][name][label]
        d_occ = step_util.occ_distance(solid.faces(), pts)
        g = step_util.GmshModel(path)
        try:
            d_gmsh = g.distance(g.volumes()[label], pts)
        finally:
            g.close()
        print(f"{name} {label}: {len(pts)} exact flank points, largest distance build123d "
              f"{d_occ.max() * 1e3:.4f} um, gmsh {d_gmsh.max() * 1e3:.4f} um")
        assert d_occ.max() < FLANK_TOL, (name, label, d_occ.max())
        assert d_gmsh.max() < FLANK_TOL, (name, label, d_gmsh.max())


@pytest.mark.mesh
@needs_openscad
def test_assembly_parts_overlap_no_more_than_the_stl_assembly(made):
    """OCC's common volume of the parts that meet in assembly.step (the circular spline and the tooth
    ring; the ring and each roller), against manifold3d's intersection of the circular spline's and
    the deformed tooth ring's STLs (both rendered in the assembly's frame, z from 0 to the face
    width) and 0 for the rollers. The rollers stand clear of the circular spline by the numbers."""
    import trimesh
    import mesh_util
    solids = made["read"]["assembly.step"]
    a, b = (mesh_util.solid(trimesh.load(made["stl"][k])) for k in ("circular_spline", "flexspline_assembled"))
    stl_overlap = (a ^ b).volume()
    model = made["model"]
    rollers = sorted(k for k in solids if k.startswith("roller_"))
    reach = np.hypot(*np.asarray(model.wave_parts.centers, float).T).max() + model.wave_parts.radius
    assert reach < model.circular_spline.tip_radius
    for x, y in [("circular_spline", "flexspline")] + [("flexspline", r) for r in rollers]:
        both = solids[x].intersect(solids[y])
        common = sum(s.volume for s in both.solids()) if both is not None else 0.0
        allowed = stl_overlap if {x, y} == {"circular_spline", "flexspline"} else 0.0
        print(f"overlap {x} / {y}: STEP {common:.4f} mm^3, STL {allowed:.4f} mm^3")
        assert common <= allowed + 1e-3, (x, y, common, allowed)


def test_the_files_are_those_step_names_says(made):
    assert sorted(made["read"]) == sorted(step_out.step_names(made["model"])) == sorted(expected(made["model"]))


@uses("step")
def test_a_cam_wave_generator_is_its_profile_extruded(tmp_path):
    """wave_generator.step of a cam type (the demo with the elliptical cam): one named valid closed
    solid in both readers, its volume the shoelace area of the model's cam profile times the face
    width (numpy, the same points as a polygon) within 0.5 %, every profile point on its faces within
    1 um."""
    model = build_model(load_config("examples/demo.toml", ["wave_generator.type=elliptical"]))
    prof = np.asarray(model.wave_parts.profile, float)
    width = float(model.gear_set["flexspline.width"])
    solid, = step_out.wave_generator_solids(model)
    path = tmp_path / "wave_generator.step"
    path.write_bytes(step_out.step_bytes(solid, tmp_path / "w.step"))
    got = step_util.named_solids(step_util.occ_read(path))
    assert list(got) == ["wave_generator"]
    s = got["wave_generator"]
    assert s.is_valid and step_util.closed_shells(s) == [True]
    x, y = prof.T
    want = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) * width
    pts = np.column_stack([prof, np.full(len(prof), 0.5 * width)])[::7]
    d_occ = step_util.occ_distance(s.faces(), pts)
    g = step_util.GmshModel(path)
    try:
        tag = g.volumes()["wave_generator"]
        v_gmsh, d_gmsh = g.volume(tag), g.distance(tag, pts)
    finally:
        g.close()
    print(f"cam: build123d {s.volume:.2f} mm^3, gmsh {v_gmsh:.2f}, polygon {want:.2f} "
          f"({100 * (s.volume / want - 1):+.4f} %); profile points {d_occ.max() * 1e3:.4f} / {d_gmsh.max() * 1e3:.4f} um")
    assert s.volume == pytest.approx(want, rel=VOLUME_REL) and v_gmsh == pytest.approx(want, rel=VOLUME_REL)
    assert d_occ.max() < FLANK_TOL and d_gmsh.max() < FLANK_TOL


def _stl_extent(path):
    b = path.read_bytes()
    n = int(np.frombuffer(b[80:84], "<u4")[0])
    v = np.frombuffer(b[84:84 + 50 * n], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))["v"]
    v = v.reshape(-1, 3).astype(float)
    return v.max(0) - v.min(0)


@needs_openscad
def test_the_output_hub_has_its_stls_extent(made):
    """The same shape as print/output_hub.scad's STL: besides the volume (above), the same extents
    (the disc's diameter, the height to the journal's top) within 0.01 mm (the STL's polygon
    vertices lie on the circles)."""
    bb = made["read"]["output_hub.step"]["output_hub"].bounding_box()
    got = np.array([bb.max.X - bb.min.X, bb.max.Y - bb.min.Y, bb.max.Z - bb.min.Z])
    np.testing.assert_allclose(got, _stl_extent(made["stl"]["output_hub"]), atol=0.01)
