"""The printable demonstrator (examples/demo.toml): it meshes, it survives, it prints, it fits together.

* Every wave generator type passes `hdgear check` (no interference over a revolution) and keeps
  at least the configured FDM play, printing.tooth_backlash, on every flank at every one of 72
  phases (generator.analysis.meshing.sweep); its bending strain is below PETG's allowable.
* The bearings are where the theory puts the contact: the inner wall at each contact angle is
  bearing_OD / 2 from the bearing's emitted centre within 0.01 mm (rollers at +-beta and
  180 +- beta, or 0 and 180; the dual-disk's disks at 0 and +-C, and over the whole wrap
  |theta| <= C), and nowhere closer.
* Every part (rendered by OpenSCAD 2021.01) lies flat on the bed (z >= 0, a flat bottom face),
  fits 220 x 220 x 250 mm and has no wall thinner than two nozzle widths. How the walls are
  measured, on the rendered mesh (manifold3d cross-sections, shapely):
    - horizontal sections halfway between every two levels of horizontal faces: the distance
      between any two different boundary loops of a cross-section polygon (outer edge, bore,
      bolt holes, the inner wall and the toothed outline, ...): every annular wall and every
      wall around a hole;
    - axial sections (planes through the axis, at 0 and 90 deg and through every bearing
      centre): the length of every segment that lines parallel and perpendicular to the axis
      (every 0.2 mm) cut from the section: plate, diaphragm and flange thicknesses, radial walls.
  The teeth are features, not walls: their tip thickness is checked against one nozzle width.
* Assembled (every part placed as model.placements says, the flexspline deformed: the loft of
  assembly.scad), no two printed parts overlap and no printed part overlaps a bearing: the
  volume of every pairwise intersection (manifold3d) is zero to rounding.
* Strain: the analytic curvature agrees with finite differences of the point curve, and the
  cosine cam's strain on its axes with the closed form.

OpenSCAD renders are shared by the module; render times are a benchmark's business, not a test's
(benchmarks/bench_render.py, `make bench`: each part beside its floor).
"""

from __future__ import annotations

import math
import re
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from generator.design import sweep
from generator.analysis.strain import MATERIALS, bending_strain, strain_summary
from generator.foundation.catalogue import BEARINGS, bearing
from generator.config.reader import ConfigError, load_config
from generator.outputs.scad import emit
from generator.geometry.wall_contact import disk_circle, inner_wall_point, wrap_for_disk
from generator.foundation.layout import part_file, scad_file
from generator.kit.build import build_model
from generator.kit.print_size import print_sizes
from generator.geometry.wave_generators import wave_types
from conftest import hardware_of, one_type_per_hardware_kind
from mesh_util import cylinder, polygons, solid
from openscad_util import OPENSCAD, needs_openscad, render, render_cached
from tool_guard import uses

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "demo.toml"
PRINTED = ("flexspline", "circular_spline", "wave_generator", "spacer")


#: The dual-disk's two 6814 bearings (10 mm each, 1 mm apart) need a 21 mm tooth ring: the demo's
#: flexspline.width = "auto" gives it (the other types keep 10 mm, a tenth of the pitch diameter).
WIDER = {"dual-disk"}


def demo(kind: str | None = None, *more: str):
    return load_config(DEMO, ([f"wave_generator.type={kind}"] if kind else []) + list(more))


# ------------------------------------------------------------------------------------------
# meshing and strain over a revolution (no OpenSCAD)


@pytest.mark.parametrize("kind", wave_types())
def test_demo_meshes_with_the_fdm_play_over_a_revolution(kind):
    gs = demo(kind)
    allowance = gs["printing.tooth_backlash"]
    assert allowance == 0.1 and gs["circular_spline.min_backlash"] == allowance
    s = sweep(gs, 72)
    assert not s["interference"]
    # every engaged flank at every phase keeps the configured play (the "auto" x2 guarantees it)
    assert s["min_backlash_mm"] >= allowance - 1e-6, s["min_backlash_mm"]
    st = strain_summary(gs)
    assert st["ok"] and st["material"] == "PETG" and st["peak_strain_pct"] < 0.5 * st["allowable_pct"]


def test_tooth_backlash_sets_the_circular_spline_fields(tmp_path):
    gs = demo()
    assert gs["circular_spline.backlash"] == pytest.approx(0.2)
    assert gs["circular_spline.min_backlash"] == pytest.approx(0.1)
    # given explicitly, they win; a min_backlash below the allowance is refused
    assert demo(None, "circular_spline.backlash=0.05")["circular_spline.backlash"] == 0.05
    with pytest.raises(ConfigError, match="min_backlash: must be at least printing.tooth_backlash"):
        demo(None, "circular_spline.min_backlash=0.05")
    # the paper's (machined) set has no FDM play: its fields are unchanged
    paper = load_config(ROOT / "examples" / "paper.toml")
    assert paper["printing.tooth_backlash"] is None and paper["circular_spline.backlash"] == 0.0
    emit(build_model(gs), tmp_path)
    assert re.search(r"^backlash = 0\.2;", (tmp_path / scad_file("circular_spline")).read_text(), re.M)


# ------------------------------------------------------------------------------------------
# bearings at the theory's contact points (no OpenSCAD)


def scad_array(text: str, name: str) -> np.ndarray:
    m = re.search(rf"^{name} = (\[.*?\]);$", text, re.M | re.S)
    return np.array(eval(m.group(1)), float)   # a list of [x, y] numbers


@pytest.mark.parametrize("kind", [k for k in wave_types() if hardware_of(k).bearing_field])
def test_bearings_touch_the_inner_wall_where_the_theory_puts_the_contact(kind, tmp_path):
    gs = demo(kind)
    model = build_model(gs)
    wp = model.wave_parts
    b = bearing(gs[f"wave_generator.{hardware_of(kind).bearing_field}"])
    assert wp.bearing == b and wp.radius == 0.5 * b.outside
    emit(model, tmp_path)
    data = (tmp_path / "gear_set_points.scad").read_text()
    centers = scad_array(data, "hd_wave_centers")          # as emitted, rounded to 1e-4 mm
    radius = float(re.search(r"^hd_wave_radius = ([\d.]+);", data, re.M).group(1))
    assert radius == 0.5 * b.outside
    wave, r_m, t = gs.wave(), gs.neutral_radius, gs.wall_thickness

    def gap(theta):
        """Distance from the theory's inner wall at theta to the nearest bearing's outside diameter."""
        p = inner_wall_point(wave, r_m, t, np.atleast_1d(theta))
        d = np.hypot(p[:, None, 0] - centers[None, :, 0], p[:, None, 1] - centers[None, :, 1])
        return d.min(axis=1) - radius

    contacts = np.radians(wp.contact_deg)
    if kind == "dual-disk":
        C = math.radians(gs["wave_generator.wrap_angle"])
        assert wp.contact_deg == (0.0, pytest.approx(math.degrees(C)))
        contacts = np.array([0.0, C, -C, math.pi, math.pi - C, math.pi + C])
        wrap = np.concatenate([np.linspace(-C, C, 401), math.pi + np.linspace(-C, C, 401)])
        dev = np.abs(gap(wrap)).max()
        print(f"\ndual-disk ({b.name}, C = {math.degrees(C):.4f} deg): the wall over the wrap is within "
              f"{dev * 1e3:.2f} um of the disk")
        assert dev < 0.01
    elif kind == "four-roller":
        beta = gs["wave_generator.roller_angle"]
        assert sorted(wp.contact_deg) == pytest.approx(sorted([beta, 180 - beta, 180 + beta, 360 - beta]))
    else:
        assert wp.contact_deg == (0.0, 180.0)
    err = np.abs(gap(contacts))
    print(f"\n{kind}: {len(centers)} x {b.describe()}, contact error {err.max() * 1e3:.3f} um")
    assert err.max() < 0.01                                   # the brief's 0.01 mm
    assert err.max() < 2e-4                                   # in fact: the emission's rounding
    # Nowhere does the wall come closer than the bearing's outside radius (no penetration).
    every = np.linspace(0, 2 * math.pi, 20000, endpoint=False)
    assert gap(every).min() > -2e-4


def test_the_disk_bearing_fixes_the_wrap_angle():
    gs = demo("dual-disk")
    w0, r_m, t = gs.max_deformation, gs.neutral_radius, gs.wall_thickness
    # R(C) grows strictly with C, so the wrap angle of a given disk is unique
    C = np.radians(np.linspace(0.01, 85, 400))
    R = np.array([disk_circle(w0, r_m, t, c)[1] for c in C])
    assert np.all(np.diff(R) > 0)
    c6814 = wrap_for_disk(w0, r_m, t, 90.0)
    assert 2 * disk_circle(w0, r_m, t, c6814)[1] == pytest.approx(90.0, abs=1e-9)
    assert gs["wave_generator.wrap_angle"] == pytest.approx(math.degrees(c6814), abs=1e-9)
    assert gs.wrap_angle_source == "6814"
    # a numeric wrap angle must agree with the bearing; the message says which angle does
    with pytest.raises(ConfigError, match=r"wrap_angle = 19\.96"):
        demo("dual-disk", "wave_generator.wrap_angle=30")
    with pytest.raises(ConfigError, match="needs a wave_generator.disk_bearing"):
        demo("dual-disk", "wave_generator.disk_bearing=none")
    with pytest.raises(ConfigError, match="cannot wrap this flexspline"):
        demo("dual-disk", "wave_generator.disk_bearing=6810")
    with pytest.raises(ConfigError, match="roller_bearing: must be"):
        demo(None, "wave_generator.roller_bearing=609X")
    # the demo's "auto" width grows to the two bearings and their gap; a width the user gives is
    # kept, and two 10 mm bearings do not fit under a 10 mm tooth ring: the build says how wide it must be
    assert gs["flexspline.width"] == 2 * bearing("6814").width + 1.0 == 21.0
    from generator.geometry.outline import GeometryError
    with pytest.raises(GeometryError, match="set flexspline.width = 21 or more"):
        build_model(load_config(DEMO, ["wave_generator.type=dual-disk", "flexspline.width=10"]))


def test_bearing_table():
    for name, (d, D, B) in {"608": (8, 22, 7), "625": (5, 16, 5), "624": (4, 13, 5), "623": (3, 10, 4),
                            "MR85": (5, 8, 2.5), "688": (8, 16, 4), "6800": (10, 19, 5),
                            "6814": (70, 90, 10)}.items():
        b = bearing(name)
        assert (b.bore, b.outside, b.width) == (d, D, B)
    assert bearing("61814") == bearing("6814") and bearing("mr85").name == "MR85"
    assert all(0 < b.bore < b.inner_race < b.outside and b.width > 0 for b in BEARINGS.values())


# ------------------------------------------------------------------------------------------
# strain


@pytest.mark.parametrize("config", ["demo.toml", "paper.toml"])
@pytest.mark.parametrize("kind", wave_types())
def test_curvature_agrees_with_finite_differences_of_the_point_curve(config, kind):
    gs = load_config(ROOT / "examples" / config, [f"wave_generator.type={kind}"])
    curve = gs.curve()
    h = 1e-4
    theta = np.linspace(0.013, 2 * math.pi, 997, endpoint=False)
    # keep the stencil off the break points (w''' jumps there; kappa itself is continuous)
    br = curve.wave.all_breaks()
    theta = theta[np.min(np.abs(theta[:, None] - br[None, :]), axis=1) > 3 * h]
    p = [curve.point(theta + k * h) for k in (-2, -1, 0, 1, 2)]
    d1 = (p[0] - 8 * p[1] + 8 * p[3] - p[4]) / (12 * h)
    d2 = (-p[0] + 16 * p[1] - 30 * p[2] + 16 * p[3] - p[4]) / (12 * h * h)
    kappa_fd = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(d1[:, 0], d1[:, 1]) ** 3
    kappa = curve.curvature(theta)
    assert np.max(np.abs(kappa_fd - kappa)) * gs.wall_thickness / 2 < 1e-8   # strain to 1e-8
    assert np.max(np.abs(kappa_fd - kappa) / kappa) < 1e-6


def test_cosine_cam_strain_on_its_axes_is_the_closed_form():
    """Q = r + w0 cos(2 theta): on the major axis Q = r + w0, Q' = 0, Q'' = -4 w0, so
    kappa = (Q - Q'') / Q^2 = (r + 5 w0) / (r + w0)^2; on the minor axis (r - 5 w0) / (r - w0)^2."""
    for config in ("demo.toml", "paper.toml"):
        gs = load_config(ROOT / "examples" / config, ["wave_generator.type=cosine-cam"])
        r, w0, t = gs.neutral_radius, gs.max_deformation, gs.wall_thickness
        major = 0.5 * t * ((r + 5 * w0) / (r + w0) ** 2 - 1 / r)
        minor = 0.5 * t * ((r - 5 * w0) / (r - w0) ** 2 - 1 / r)
        theta, eps = bending_strain(gs, samples=4096)
        assert eps[0] == pytest.approx(major, rel=1e-12)
        assert eps[np.argmin(np.abs(theta - 0.5 * math.pi))] == pytest.approx(minor, rel=1e-12)
        s = strain_summary(gs)
        assert s["max_tension_pct"] == pytest.approx(100 * major, rel=1e-9)
        assert s["max_compression_pct"] == pytest.approx(100 * minor, rel=1e-9)
        assert s["peak_strain_pct"] == pytest.approx(100 * max(abs(major), abs(minor)), rel=1e-9)


def test_materials_table_is_sourced():
    for name, m in MATERIALS.items():
        assert m["source"] and m["note"] and m["allowable_pct"] > 0
        # the allowable is (at most) the fatigue strength over the modulus
        assert m["allowable_pct"] <= 100 * m["fatigue_mpa"] / (1000 * m["modulus_gpa"]) * 1.0001, name
    # The demo's PETG flexspline is within its allowable, and PLA, the stiffest and most brittle
    # of the polymers, has the smallest allowable of them (docs/printing.md's argument).
    s = strain_summary(demo())
    assert s["material"] == "PETG" and s["ok"] and s["peak_strain_pct"] < MATERIALS["PETG"]["allowable_pct"]
    polymers = [k for k in MATERIALS if k != "steel"]
    assert min(polymers, key=lambda k: MATERIALS[k]["allowable_pct"]) == "PLA"


# ------------------------------------------------------------------------------------------
# the rendered parts


ONLY = {p: [f"show_{q}=false" for q in ("circular_spline", "flexspline", "wave_generator", "bearings",
                                         "spacer", "kit") if q != p]
        for p in ("flexspline", "wave_generator")}


@pytest.fixture(scope="module")
@uses("render")
def kits(tmp_path_factory):
    """For every wave generator type: the model, and its printed parts and assembled flexspline as meshes."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    jobs, out = [], {}
    for kind in wave_types():
        gs = demo(kind)
        model = build_model(gs)
        d = tmp_path_factory.mktemp(kind)
        emit(model, d)
        # the cup does not depend on the wave generator, only on the ring's width
        # (the dual-disk's "auto" width is wider): render them once per width
        assert (kind in WIDER) == (gs["flexspline.width"] != demo()["flexspline.width"]), kind
        parts = PRINTED if kind == wave_types()[0] or kind in WIDER else ("circular_spline", "wave_generator", "spacer")
        jobs += [(kind, p, d / scad_file(p), d / part_file(p, "stl"), ()) for p in parts]
        jobs.append((kind, "loft", d / scad_file("assembly"), d / "loft.stl", tuple(ONLY["flexspline"])))
        out[kind] = {"model": model, "dir": d, "stl": {}}
    # render_cached: the same files (and the rollers' lofts at phase 0, the same defines) are
    # test_placements.py's drive fixture's, rendered once in a test run
    with ThreadPoolExecutor(max_workers=2) as pool:
        list(pool.map(lambda j: render_cached(j[2], j[3], *j[4]), jobs))
    for kind, part, _, stl, _ in jobs:
        out[kind]["stl"][part] = trimesh.load(stl)
    for kind in wave_types()[1:]:
        out[kind]["stl"].setdefault("flexspline", out[wave_types()[0]]["stl"]["flexspline"])
    return out


@needs_openscad
@pytest.mark.parametrize("kind", wave_types())
def test_parts_lie_flat_and_fit_the_build_volume(kits, kind):
    k = kits[kind]
    gs = k["model"].gear_set
    box = np.array([gs["printing.build_x"], gs["printing.build_y"], gs["printing.build_z"]])
    sizes = print_sizes(k["model"])
    for part in PRINTED:
        mesh = k["stl"][part]
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0, part
        lo, hi = mesh.bounds
        assert abs(lo[2]) < 1e-6, (part, lo)                         # on the bed
        size = hi - lo
        assert np.all(size <= box), (part, size)
        # the size the build-volume check judges (generator/kit/print_size.py) is the mesh's (float32 STL), or up to
        # 0.03 mm more (OpenSCAD's polygons lie inside their circles)
        assert np.all(np.array(sizes[part]) - size >= -1e-4), (part, sizes[part], size)
        assert np.all(np.array(sizes[part]) - size <= 0.03), (part, sizes[part], size)
        # a flat bottom: downward faces at z = 0 carry the part
        v = mesh.vertices[mesh.faces]
        bottom = np.all(np.abs(v[:, :, 2]) < 1e-6, axis=1) & (mesh.face_normals[:, 2] < -0.999)
        assert mesh.area_faces[bottom].sum() > 20.0, part
        assert k["model"].meta["warnings"] == []


def ring_walls(geom) -> float:
    """Smallest distance between two different boundary loops of any polygon in geom."""
    best = math.inf
    for poly in getattr(geom, "geoms", [geom]):
        if poly.is_empty:
            continue
        rings = [poly.exterior, *poly.interiors]
        for i in range(len(rings)):
            for j in range(i + 1, len(rings)):
                best = min(best, rings[i].distance(rings[j]))
    return best


def line_walls(geom, step: float = 0.2) -> float:
    """Shortest segment that lines parallel to x and to y (every `step` mm) cut from geom."""
    import shapely
    from shapely.geometry import LineString
    if geom.is_empty:
        return math.inf
    x0, y0, x1, y1 = geom.bounds
    lines = [LineString([(x, y0 - 1), (x, y1 + 1)]) for x in np.arange(x0 + 0.0137, x1, step)]
    lines += [LineString([(x0 - 1, y), (x1 + 1, y)]) for y in np.arange(y0 + 0.0137, y1, step)]
    cuts = shapely.get_parts(shapely.intersection(np.array(lines, dtype=object), geom))
    lengths = [c.length for c in cuts if c.geom_type == "LineString" and c.length > 1e-9]
    return min(lengths) if lengths else math.inf


def thinnest_wall(mesh, model, part) -> tuple[float, str]:
    man = solid(mesh)
    z = np.unique(np.round(mesh.vertices[:, 2], 4))
    best, where = math.inf, ""
    for a, b in zip(z[:-1], z[1:]):
        if b - a < 0.02:
            continue
        w = ring_walls(polygons(man.slice(0.5 * (a + b))))
        if w < best:
            best, where = w, f"z = {0.5 * (a + b):.2f} section, between loops"
    angles = [0.37, 90.37]
    if part == "wave_generator" and len(model.wave_parts.centers):
        angles += [math.degrees(math.atan2(c[1], c[0])) for c in model.wave_parts.centers]
    # The set-screw clamp near the axis (its hole meets the nut's slot at a corner, which a section
    # plane at an angle cuts into slivers that are no wall) is left to the horizontal sections above
    # and to tests/test_wave_clamp.py.
    cl = model.housing.clamp if part == "wave_generator" else None
    for phi in angles:
        sec = polygons(man.rotate((0, 0, -phi)).rotate((90, 0, 0)).slice(0.0))
        if cl is not None:
            from shapely.geometry import box as _box
            r = max(cl.nut_offset + cl.nut_width + 3 * model.gear_set["printing.nozzle"] + 0.5,
                    0.5 * cl.boss[0] if cl.boss else 0.0)
            sec = sec.difference(_box(-r, -1e3, r, 1e3))
        w = line_walls(sec)
        if w < best:
            best, where = w, f"axial section at {phi:.1f} deg"
    return best, where


@needs_openscad
@pytest.mark.parametrize("kind", wave_types())
@pytest.mark.mesh
def test_no_wall_thinner_than_two_nozzle_widths(kits, kind):
    k = kits[kind]
    gs = k["model"].gear_set
    need = 2 * gs["printing.nozzle"]
    parts = PRINTED if kind == wave_types()[0] or kind in WIDER else ("circular_spline", "wave_generator", "spacer")
    print()
    for part in parts:
        w, where = thinnest_wall(k["stl"][part], k["model"], part)
        print(f"{kind:12s} {part:16s} thinnest wall {w:.3f} mm ({where})")
        assert w >= need - 1e-3, (part, w, where)


def test_teeth_are_printable():
    """Teeth are not walls; each tip is at least one nozzle width thick, so the slicer lays a line in it."""
    gs = demo()
    from generator.design import circular_spline as circular_spline_of
    nozzle = gs["printing.nozzle"]
    assert gs.tooth.tip_thickness >= 2 * nozzle     # 0.81 mm: two lines
    for kind in wave_types():
        cs = circular_spline_of(demo(kind))
        ra = cs.tip_radius
        tip = 2 * ra * (math.pi / cs.teeth - float(cs.space_half_angle(ra)))
        assert tip >= 1.5 * nozzle, (kind, tip)      # 0.65 mm (the spaces are widened by the FDM play)


PAIRS = [("loft", "circular_spline"), ("loft", "wave_generator"), ("loft_wall", "spacer"), ("loft", "bearings"),
         ("flexspline", "spacer"), ("circular_spline", "wave_generator"),
         ("circular_spline", "bearings"), ("circular_spline", "spacer"),
         ("wave_generator", "spacer"), ("wave_generator", "bearings"), ("spacer", "bearings")]


#: The bearings touch the flexspline's wall by design; the meshes (the wall a polygon of 400
#: chords, coordinates rounded to 1e-4 mm and stored as float32) let them overlap by a sliver
#: about 2 um deep. The overlap check uses bearings 5 um smaller; a second check that they touch.
TOUCH = 0.005


def bearing_solids(model, placement, shrink: float = 0.0):
    """The wave generator's bearings as rings (manifold3d), in the assembly, `shrink` mm smaller."""
    wp = model.wave_parts
    if wp.bearing is None:
        return None
    b = wp.bearing
    ring = (cylinder(b.width, 0.5 * b.outside - shrink, 720)
            - cylinder(b.width + 2, 0.5 * b.bore, 180).translate((0, 0, -1)))
    if wp.kind == "rollers":
        spots = [(c, wp.plate + wp.shoulder) for c in wp.centers]
    else:
        spots = [(wp.centers[0], 0.0), (wp.centers[1], wp.width + wp.gap)]
    out = None
    for c, z in spots:
        r = ring.translate((float(c[0]), float(c[1]), float(z))).transform(placement.matrix()[:3, :])
        out = r if out is None else out + r
    return out


@needs_openscad
@pytest.mark.parametrize("kind", one_type_per_hardware_kind())
@pytest.mark.mesh
def test_assembled_parts_do_not_overlap(kits, kind):
    """The assembled parts as meshes (manifold3d), one wave generator of each hardware kind (the
    bearings, the disks, the cam riding on the wall: what can overlap is the kind's; every type's
    parts touching the inner wall are tests/test_model.py's)."""
    k = kits[kind]
    model = k["model"]
    P = model.placements
    sol = {"loft": solid(k["stl"]["loft"]), "flexspline": solid(k["stl"]["flexspline"])}
    # the loft's diaphragm has no centre bore (hd_flexspline_loft: the deformed wall, as tests/test_placements.py
    # trims it too): the spacer, whose spigot is in the printed cup's bore, is checked against the printed cup
    # there and against the loft above the diaphragm
    sol["loft_wall"] = sol["loft"].trim_by_plane((0, 0, 1), model.cup.diaphragm)
    for part in ("circular_spline", "wave_generator", "spacer"):
        sol[part] = solid(k["stl"][part], P[part].matrix())
    sol["bearings"] = bearing_solids(model, P["wave_generator"], TOUCH)
    print()
    for a, b in PAIRS:
        if sol[a] is None or sol[b] is None:
            continue
        v = (sol[a] ^ sol[b]).volume()
        gap = sol[a].min_gap(sol[b], 5.0)
        print(f"{kind:12s} {a:15s} x {b:15s} overlap {v:.2e} mm^3, gap {gap:.3f} mm")
        assert v < 2e-3, (a, b, v)
    # the bearings touch the wall (and so reproduce w at the contact points)
    if sol["bearings"] is not None:
        assert sol["loft"].min_gap(bearing_solids(model, P["wave_generator"]), 1.0) < 0.002
    # the cam rides on the wall with its race gap
    if model.wave_parts.kind == "cam":
        assert sol["loft"].min_gap(sol["wave_generator"], 5.0) == pytest.approx(model.wave_parts.race_gap, abs=0.02)


@needs_openscad
@pytest.mark.parametrize("phase", [17.3, 131.0])
@pytest.mark.mesh
def test_assembled_parts_do_not_overlap_as_the_wave_generator_turns(kits, tmp_path, phase):
    """The same at other wave generator angles: the loft re-rendered there, the wave generator and its
    bearings turned by the angle, the flexspline back by angle / ratio."""
    k = kits["four-roller"]
    model = k["model"]
    P = model.placements
    render(k["dir"] / scad_file("assembly"), tmp_path / "loft.stl", f"wave_generator_angle={phase}", *ONLY["flexspline"])
    import trimesh
    loft = solid(trimesh.load(tmp_path / "loft.stl"))

    def turn(deg):
        c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
        m = np.eye(4)
        m[:2, :2] = [[c, -s], [s, c]]
        return m

    wg = solid(k["stl"]["wave_generator"], turn(phase) @ P["wave_generator"].matrix())
    cs = solid(k["stl"]["circular_spline"], P["circular_spline"].matrix())
    brg = bearing_solids(model, P["wave_generator"], TOUCH).transform(turn(phase)[:3, :])
    for name, other in (("circular_spline", cs), ("wave_generator", wg), ("bearings", brg)):
        v = (loft ^ other).volume()
        print(f"\nphase {phase:g} deg: loft x {name}: overlap {v:.2e} mm^3, gap {loft.min_gap(other, 5.0):.3f} mm")
        assert v < 2e-3, (name, v)


@needs_openscad
def test_assembly_scad_places_the_wave_generator_like_the_model(kits, tmp_path):
    """assembly.scad and the overlap check use the same placements: the rendered bounds agree."""
    k = kits["four-roller"]
    render(k["dir"] / scad_file("assembly"), tmp_path / "wg.stl", *ONLY["wave_generator"])
    import trimesh
    placed = trimesh.load(tmp_path / "wg.stl")
    mine = k["stl"]["wave_generator"].copy()
    mine.apply_transform(k["model"].placements["wave_generator"].matrix())
    # z exactly; x and y to the facets (the assembly uses coarser $fs than the part file)
    assert np.allclose(placed.bounds[:, 2], mine.bounds[:, 2], atol=1e-4)
    assert np.allclose(placed.bounds[:, :2], mine.bounds[:, :2], atol=0.05)
    lo, hi = placed.bounds
    L, W = k["model"].cup.length, k["model"].gear_set["flexspline.width"]
    wp = k["model"].wave_parts
    # the bearings' mid-plane is the tooth ring's
    top = hi[2]
    assert top - wp.plate - wp.shoulder - 0.5 * wp.width == pytest.approx(L + 0.5 * W)


# ------------------------------------------------------------------------------------------
# bill of materials and pictures


def test_bill_of_materials():
    from generator.outputs.bom import bom, bom_markdown
    rows = bom(build_model(demo()))
    kinds = {r["item"]: r for r in rows}
    assert kinds["ball bearing 608"]["qty"] == 4
    # the housing kit (tests/test_kit.py): the hub screws reach through the output hub's journal
    # into the hub bolts' inserts (among the 23 heat-set inserts: the ledge's, the hub bolts', the load
    # face's and the wave generator's clamp's, which holds its set screw: no nut)
    assert kinds["socket head cap screw M3 x 40"]["qty"] == 6 and "hex nut M3" not in kinds
    assert kinds["heat-set insert M3"]["qty"] == 12 + 6 + 4 + 1
    assert kinds["set screw M3 x 6"]["qty"] == 1
    # the gear set's parts, the kit's 4 parts, the knob, the torque arm and the dial, and 7 fit coupons,
    # each with its STL in print/
    assert sum(r["kind"] == "print" for r in rows) == len(PRINTED) + 4 + 1 + 2 + 7
    assert all(r["file"] == part_file(Path(r["file"]).stem, "stl") and r["file"].startswith("print/")
               for r in rows if r["kind"] == "print")
    # one table per section: a heading, a blank line, the head and its rule, the rows, a blank line
    # (the last blank line is the text's end)
    sections = {r["section"] for r in rows}
    assert bom_markdown(rows).count("\n") == len(rows) + 5 * len(sections) - 1
    rows = bom(build_model(demo("dual-disk")))
    assert {r["item"]: r["qty"] for r in rows}["ball bearing 6814"] == 2
    rows = bom(build_model(demo("two-roller", "wave_generator.shaft=hex")))
    items = {r["item"]: r["qty"] for r in rows}
    # the base's input bearing and the two rollers: one row of three 608s
    assert items["ball bearing 608"] == 1 + 2 and "hex key 5 mm" not in items and items["crank"] == 1
    assert "hex nut M3" not in items and not any(i.startswith("set screw") for i in items)   # the crank: no clamp


@needs_openscad
@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="xvfb-run is not installed")
def test_animated_gif_and_exploded_view(kits, tmp_path):
    PIL = pytest.importorskip("PIL")
    from PIL import Image

    from generator.outputs.pictures import exploded_view, make_gif
    scad = kits["four-roller"]["dir"] / scad_file("assembly")
    gif = make_gif(scad, tmp_path / "a.gif", frames=3, size=(240, 180), jobs=2)
    im = Image.open(gif)
    assert im.format == "GIF" and im.n_frames == 3 and im.size == (240, 180)
    # the output's red arrow turns visibly: 50 input turns over the GIF, a third of an output
    # turn (120 deg) from frame to frame; its centre moves by pixels, not by nothing
    from test_guide import red_mask
    centres = []
    for i in range(3):
        im.seek(i)
        red = np.argwhere(red_mask(np.asarray(im.convert("RGB"))))
        assert len(red) >= 5, i
        centres.append(red.mean(axis=0))
    assert np.linalg.norm(centres[1] - centres[0]) > 2 and np.linalg.norm(centres[2] - centres[1]) > 2, centres
    png = exploded_view(scad, tmp_path / "x.png", size=(200, 260))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    del PIL
