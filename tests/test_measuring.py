"""Measure the drive: the torque arm and the dial (generator/kit/parts/measuring.py, scad/measuring.scad,
generator/ratings/arm.py).

* The arm's bending formula sigma = 6 M / (h w^2) against plane-stress finite elements (scikit-fem)
  of a cantilever bar loaded at its end, and its bolt shares against the torque they carry.
* On the rendered meshes (one render each, OpenSCAD 2021.01): both render in under 3 s, lie flat
  and print without supports (no face looks down but on the bed), their print sizes are the meshes',
  the dial's rim has 360 grooves 1 deg apart (deeper every 5 and 10), the vernier 31 grooves 29/30
  deg apart (so the reading resolves 2 arcmin) on the head's face at the rim's radius, and placed on
  the demo kit (output hub and housing rendered too) no two of them overlap, the dial 0.3 mm above
  the arm.
* ``hdgear rate`` on the demo: the arm holds the ratcheting torque with its margin.
"""

from __future__ import annotations

import json
import math
import time

import numpy as np
import pytest

from generator.config.reader import load_config
from generator.kit.build import build_model
from generator.kit.parts.measuring import MAIN_PITCH, VERNIER, measuring_dims
from generator.kit.print_size import print_sizes
from generator.outputs.part_placements import placements
from generator.outputs.scad import emit
from generator.foundation.layout import scad_file
from generator.ratings.arm import MARGIN, arm_strength
from cli_util import run_cli
from mesh_util import polygons, solid
from openscad_util import OPENSCAD, needs_openscad, render
from tool_guard import uses

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "demo.toml"


@pytest.fixture(scope="module")
def model():
    return build_model(load_config(DEMO))


def _cantilever_sigma(L: float, w: float, F: float, nx: int = 60, ny: int = 12) -> tuple[float, float]:
    """Plane-stress FE (quadratic triangles, scikit-fem) of a bar L x w, clamped at x = 0, a shear F
    [N per mm of thickness] spread over its end: (sigma_xx [MPa] near the section x = L/2 on the edge
    fibre, M y / I there: the arm's 6 M / (h w^2) at y = w / 2)."""
    from skfem import Basis, ElementTriP2, ElementVector, FacetBasis, LinearForm, MeshTri, asm, condense, solve
    from skfem.models.elasticity import lame_parameters, linear_elasticity
    mesh = MeshTri.init_tensor(np.linspace(0, L, nx + 1), np.linspace(-w / 2, w / 2, ny + 1))
    e = ElementVector(ElementTriP2())
    ib = Basis(mesh, e)
    lam, mu = lame_parameters(2000.0, 0.35)
    lam = 2 * lam * mu / (lam + 2 * mu)     # plane stress
    K = asm(linear_elasticity(lam, mu), ib)
    fb = FacetBasis(mesh, e, facets=mesh.facets_satisfying(lambda x: np.isclose(x[0], L)))

    @LinearForm
    def traction(v, _):
        return v[1] * (-F / w)
    u = solve(*condense(K, asm(traction, fb), D=ib.get_dofs(lambda x: np.isclose(x[0], 0.0))))
    (ux, bx), (uy, by) = ib.split(u)
    # inside one element (its P2 field is smooth there): the top row's middle, half a cell off the section
    x0 = L / 2 + 0.25 * L / nx
    y0 = w / 2 - 0.25 * w / ny
    d = 1e-3 * min(L / nx, w / ny)

    def at(basis, field, x, y):
        return float((basis.probes(np.array([[x], [y]])) @ field)[0])
    exx = (at(bx, ux, x0 + d, y0) - at(bx, ux, x0 - d, y0)) / (2 * d)
    eyy = (at(by, uy, x0, y0 + d) - at(by, uy, x0, y0 - d)) / (2 * d)
    sxx = (lam + 2 * mu) * exx + lam * eyy
    M = F * (L - x0)
    return sxx, M * y0 / (w ** 3 / 12)


def test_arm_bending_formula_against_plane_stress_finite_elements():
    """An end-loaded cantilever's sigma_xx at mid-span on its edge fibre is 6 M / (h w^2) (the arm's
    formula, generator/ratings/arm.py), from the plane-stress FE to 1 %."""
    fe, beam = _cantilever_sigma(L=120.0, w=30.0, F=100.0)
    print(f"sigma_xx mid-span edge: FE {fe:.4f} MPa, 6 M / (h w^2) {beam:.4f} MPa")
    assert fe == pytest.approx(beam, rel=0.01)


def test_arm_strength_reads_the_model(model):
    """The bar's moment is the torque less the pad's share, T (1 - r0 / R) at the farthest hole; the
    bolts' forces carry the torque (n F_b d_b / 2 = T); a hole's force times its radius is the torque."""
    md = measuring_dims(model)
    T = 30e3
    a = arm_strength(model, T)
    R, r0 = max(md.load_holes), 0.5 * md.pad
    assert a["bar_root_mpa"] * md.thickness * md.width ** 2 / 6 == pytest.approx(T * (1 - r0 / R))
    assert md.bolts[0] * a["bolt_force_n"] * 0.5 * md.bolts[2] == pytest.approx(T)
    assert all(h["force_n"] * h["radius_mm"] == pytest.approx(T) for h in a["holes"])
    # the arm's bolt pattern is the output hub's load pattern, its pad the load disc
    hk = model.housing
    assert md.bolts[0] == hk.load_bolts[0] and md.bolts[2] == hk.load_bolts[2] and md.pad == hk.load_disc
    # the stresses scale with the torque
    assert arm_strength(model, 2 * T)["bar_root_mpa"] == pytest.approx(2 * a["bar_root_mpa"])


def test_arm_section_from_the_margin(model):
    """The kit sizes the arm's section (measuring.arm_section) for its design torque (arm_torque: the cup's
    buckling torque, at most ARM_TORQUE) with ARM_MARGIN: checked by the ratings' own stresses (arm_strength, written the other
    way round). There the bar's root has the margin to its rounding (the width up to 0.1 mm: within 1 %),
    the bolts' holes at least it (the plate goes up to a stock screw's length), and a torque 2 % higher is
    under it. The design torque is `hdgear rate`'s buckling row, computed there from the design's curve."""
    from generator.design import design_of
    from generator.kit.parts.measuring import ARM_MARGIN, ARM_TORQUE, PETG_YIELD, arm_section, arm_torque
    from generator.ratings.rate import buckling_torque
    T = arm_torque(model)
    assert T == pytest.approx(min(ARM_TORQUE * 1e3, buckling_torque(design_of(model.gear_set))), rel=1e-12)
    assert T < ARM_TORQUE * 1e3       # the demo's cup buckles below the cap: its arm is sized for its cup
    md = measuring_dims(model)
    a = arm_strength(model, T)
    assert PETG_YIELD / a["bar_root_mpa"] == pytest.approx(ARM_MARGIN, rel=0.01)
    assert PETG_YIELD / a["bar_root_mpa"] >= ARM_MARGIN and PETG_YIELD / a["bolt_bearing_mpa"] >= ARM_MARGIN
    assert a["ok"] and not arm_strength(model, 1.02 * T)["ok"]
    h, _ = arm_section(T, 0.5 * md.pad, max(md.load_holes), md.bolts[0], md.bolts[2], 3.0)
    assert md.thickness >= h and md.width <= md.pad


def test_torsional_buckling_closed_form():
    """Donnell's torsional buckling (analysis.strain.torsional_buckling) against its formula written out,
    and its scaling: t^(9/4) at a given r and L (2 pi r^2 t tau_cr, tau_cr ~ t^(5/4)), L^(-1/2)."""
    from generator.analysis.strain import torsional_buckling
    E, t, r, L = 2000.0, 1.6, 40.0, 48.0
    tau = 0.67 * 0.747 * E * (t / r) ** 1.25 * (r / L) ** 0.5
    assert torsional_buckling(E, t, r, L) == pytest.approx(2 * 3.141592653589793 * r * r * t * tau, rel=1e-12)
    assert torsional_buckling(E, 2 * t, r, L) / torsional_buckling(E, t, r, L) == pytest.approx(2 ** 2.25)
    assert torsional_buckling(E, t, r, 4 * L) / torsional_buckling(E, t, r, L) == pytest.approx(0.5)


@pytest.mark.slow
def test_rate_checks_the_torque_arm_at_the_ratcheting_torque(capsys):
    """`hdgear rate` on the demo: the arm at the predicted ratcheting torque (below the demo's
    buckling torque, so the most its drive passes on), with its margin."""
    code, out, err = run_cli(capsys, "rate", str(DEMO), "--format", "json")
    assert code == 0, err
    r = json.loads(out)
    t_r = next(x["value"] for x in r["rows"] if x["row"] == "ratcheting torque")
    assert t_r < next(x["value"] for x in r["rows"] if x["row"] == "buckling torque")
    arm = r["torque_arm"]
    print(f"ratcheting {t_r:.3f} N m: bar {arm['bar_root_mpa']:.2f} MPa, bolts {arm['bolt_bearing_mpa']:.2f} MPa, "
          f"margin {arm['margin']:.2f}")
    assert arm["torque_n_m"] == pytest.approx(t_r) and arm["limit"] == "ratcheting"
    assert arm["ok"] and arm["margin"] >= MARGIN


def test_the_arm_is_checked_at_the_lower_of_ratcheting_and_buckling():
    """A drive whose cup buckles before its teeth skip passes on no more than its buckling torque."""
    from generator.ratings.arm import drive_limit
    rows = [{"row": "ratcheting torque", "value": 267.0}, {"row": "buckling torque", "value": 155.0}]
    assert drive_limit({"rows": rows}) == (155e3, "buckling")
    rows[0]["value"] = 100.0
    assert drive_limit({"rows": rows}) == (100e3, "ratcheting")


def _grooves(points: np.ndarray, r_lo: float, r_hi: float) -> tuple[np.ndarray, np.ndarray]:
    """(centre angle [deg], depth below r_hi [mm]) of each groove among a contour's points: runs of
    points with r_lo < r < r_hi - 0.2, split where the angle jumps by more than 0.3 deg."""
    r = np.hypot(points[:, 0], points[:, 1])
    a = np.degrees(np.arctan2(points[:, 1], points[:, 0]))
    sel = (r > r_lo) & (r < r_hi - 0.2)
    a, r = a[sel], r[sel]
    order = np.argsort(a)
    a, r = a[order], r[order]
    cut = np.flatnonzero(np.diff(a) > 0.3) + 1
    groups = np.split(np.arange(len(a)), cut)
    # the run across -180/180 is one groove
    if len(groups) > 1 and a[groups[0][0]] < -179.5 and a[groups[-1][-1]] > 179.5:
        g0, g1 = groups.pop(0), groups.pop()
        groups.append(np.concatenate([g1, g0]))
        a = a.copy()
        a[g0] += 360
    centres = np.array([0.5 * (a[g].min() + a[g].max()) for g in groups])
    depths = np.array([r_hi - r[g].min() for g in groups])
    order = np.argsort(centres)
    return centres[order], depths[order]


@pytest.fixture(scope="module")
@uses("render")
def meshes(model, tmp_path_factory):
    """The demo's torque arm, dial, output hub and housing rendered (each once), and the arm's and dial's times."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    d = tmp_path_factory.mktemp("measuring")
    emit(model, d)
    out, times = {}, {}
    for p in ("torque_arm", "dial", "output_hub", "housing"):
        t0 = time.perf_counter()
        render(d / scad_file(p), d / f"{p}.stl")
        times[p] = time.perf_counter() - t0
        out[p] = trimesh.load(d / f"{p}.stl")
    return out, times, d


@needs_openscad
def test_arm_and_dial_render_quickly_lie_flat_and_need_no_supports(model, meshes):
    out, times, _ = meshes
    sizes = print_sizes(model)
    for p in ("torque_arm", "dial"):
        m = out[p]
        print(f"{p}: rendered in {times[p]:.2f} s, {len(m.faces)} faces, extents {m.extents}")
        assert times[p] < 3.0, (p, times[p])
        assert m.is_watertight and m.volume > 0, p
        lo, hi = m.bounds
        assert abs(lo[2]) < 1e-6, p
        # the print size the build-volume check judges is the mesh's (polygons lie inside their circles)
        assert np.all(np.array(sizes[p]) - (hi - lo) >= -1e-3) and np.all(np.array(sizes[p]) - (hi - lo) <= 0.05), \
            (p, sizes[p], hi - lo)
        # no supports: every face that looks down (beyond 45 deg) lies on the bed (but float32 slivers)
        v = m.vertices[m.faces]
        down = m.face_normals[:, 2] < -math.cos(math.radians(45))
        up_there = down & (np.abs(v[:, :, 2]).max(axis=1) > 1e-6)
        print(f"{p}: {m.area_faces[down & ~up_there].sum():.0f} mm^2 on the bed, {m.area_faces[up_there].sum():.2e} "
              f"mm^2 looking down above it")
        assert m.area_faces[up_there].sum() < 1e-3, p


@needs_openscad
@pytest.mark.mesh
def test_the_scales_on_the_rendered_meshes(model, meshes):
    """The dial's main scale and the arm's vernier, measured on sections of the rendered meshes."""
    out, _, _ = meshes
    md = measuring_dims(model)
    R = md.rim
    dial = polygons(solid(out["dial"]).slice(0.5 * md.dial_height))
    a, depth = _grooves(np.array(dial.exterior.coords), R - 3, R)
    print(f"dial: {len(a)} grooves, pitch {np.mean(np.diff(a)):.5f} deg, depths {sorted(set(np.round(depth, 2)))}")
    assert len(a) == round(360 / MAIN_PITCH)
    assert np.allclose(np.diff(a), MAIN_PITCH, atol=0.02)
    # deeper every 5th and 10th, from groove 0 on +x
    k = np.round(a / MAIN_PITCH).astype(int) % len(a)
    cls = np.where(k % 10 == 0, 2, np.where(k % 5 == 0, 1, 0))
    for c in range(3):
        assert np.allclose(depth[cls == c], md.groove[1 + c], atol=0.02), c
    arm = polygons(solid(out["torque_arm"]).slice(0.5 * md.thickness))
    edge = np.array(arm.exterior.coords)
    b, vdepth = _grooves(edge, R - 3, R)
    inside = np.abs(b - 90) < 0.5 * md.head_span - 0.5      # the head's outer face (+y), not its two ends
    b, vdepth = b[inside], vdepth[inside]
    pv = np.mean(np.diff(b))
    res = (MAIN_PITCH - pv) * 60
    print(f"vernier: {len(b)} grooves, pitch {pv:.5f} deg: resolves {res:.3f} arcmin (stated {md.resolution_arcmin:g})")
    assert len(b) == VERNIER + 1
    assert np.allclose(np.diff(b), MAIN_PITCH * (VERNIER - 1) / VERNIER, atol=0.02)
    assert res == pytest.approx(md.resolution_arcmin, abs=0.05)
    # the vernier's index (groove 0) and 10, 20, 30 deep, the 5s middling
    kv = np.arange(len(b))
    cv = np.where(kv % 10 == 0, 2, np.where(kv % 5 == 0, 1, 0))
    for c in range(3):
        assert np.allclose(vdepth[cv == c], md.groove[1 + c], atol=0.02), c
    # the head's outer face is on the rim's cylinder: the lands between the grooves at R
    r = np.hypot(*edge.T)
    head = np.abs(np.degrees(np.arctan2(edge[:, 1], edge[:, 0])) - 90) < 0.5 * md.head_span
    assert r[head].max() == pytest.approx(R, abs=0.01)


@needs_openscad
@pytest.mark.mesh
def test_arm_and_dial_place_on_the_demo_kit_without_overlap(model, meshes):
    """Placed as `hdgear placements` puts them (two output angles), the arm, the dial, the output hub and
    the housing overlap nowhere; the arm's pad is on the load face, the dial 0.3 mm above the arm."""
    out, _, _ = meshes
    md = measuring_dims(model)
    for phase in (0.0, 1234.5):
        P = {p["name"]: np.array(p["matrix"]) for p in placements(model, phase)}
        sol = {n: solid(out[n], P[n]) for n in ("torque_arm", "dial", "output_hub", "housing")}
        names = list(sol)
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                v = (sol[a] ^ sol[b]).volume()
                gap = sol[a].min_gap(sol[b], 5.0)
                print(f"phase {phase}: {a} x {b}: overlap {v:.2e} mm^3, gap {gap:.3f} mm")
                assert v < 1e-3, (a, b, v)
        assert sol["torque_arm"].min_gap(sol["output_hub"], 1.0) < 1e-3          # bolted face to face
        assert sol["torque_arm"].min_gap(sol["dial"], 1.0) == pytest.approx(0.3, abs=0.02)
        assert sol["dial"].min_gap(sol["housing"], 1.0) < 0.05                    # pushed over its tube
    assert md.z_arm + md.thickness == pytest.approx(model.housing.z_load)

