"""The gearbox kit around the demo's gears (generator/kit.py, scad/housing.scad), on the rendered meshes.

* every new part renders watertight, lies flat, fits 220 x 220 x 250 mm, has no wall thinner
  than two nozzle widths (test_demo's wall measure) and slices in PrusaSlicer without a warning
  with profiles/rigid.ini;
* assembled (generator.kit's placements; the circular spline and the deformed flexspline as
  model.placements says; the output bearing and the motor as simple solids), no two parts overlap,
  the parts that carry each other touch, and the output bearing's seat, the circular spline's
  centring bore and the motor's pilot are on the gear axis;
* every screw's length is checked again on the meshes: the stack it clamps, measured from the
  placed parts' faces, and the room its tip has.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from generator.bom import bom
from generator.config import load_config
from generator.emit.scad import emit
from generator.kit import LEDGE, NEMA17, housing_kit
from generator.model import build_model
from generator.printinfo import stl_volume
from mesh_util import cylinder, solid
from openscad_util import OPENSCAD, render

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "demo.toml"
KIT = ("housing", "motor_mount", "output_hub", "bearing_spacer")
COUPONS = ("coupon_bearing", "coupon_bore", "coupon_screw", "coupon_teeth")
PRUSA = shutil.which("prusa-slicer")
ONLY_FLEX = [f"show_{q}=false" for q in ("circular_spline", "wave_generator", "bearings", "output_flange", "spacer", "kit")]


@pytest.fixture(scope="module")
def kit(tmp_path_factory):
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    model = build_model(load_config(DEMO))
    d = tmp_path_factory.mktemp("kit")
    emit(model, d)
    jobs = [(d / f"{p}.scad", d / f"{p}.stl", ()) for p in KIT + COUPONS + ("circular_spline", "wave_generator", "spacer")]
    jobs.append((d / "assembly.scad", d / "loft.stl", tuple(ONLY_FLEX)))
    with ThreadPoolExecutor(max_workers=2) as pool:
        secs = list(pool.map(lambda j: render(j[0], j[1], *j[2])[1], jobs))
    meshes = {Path(j[1]).stem: trimesh.load(j[1]) for j in jobs}
    return {"model": model, "hk": housing_kit(model), "dir": d, "mesh": meshes,
            "seconds": {Path(j[1]).stem: s for j, s in zip(jobs, secs)}}


def test_kit_parts_are_printable(kit):
    from test_demo import thinnest_wall
    gs = kit["model"].gear_set
    box = np.array([gs["printing.build_x"], gs["printing.build_y"], gs["printing.build_z"]])
    need = 2 * gs["printing.nozzle"]
    print()
    for part in KIT + COUPONS:
        mesh = kit["mesh"][part]
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0, part
        lo, hi = mesh.bounds
        assert abs(lo[2]) < 1e-6 and np.all(hi - lo <= box), (part, lo, hi)
        v = mesh.vertices[mesh.faces]
        bottom = np.all(np.abs(v[:, :, 2]) < 1e-6, axis=1) & (mesh.face_normals[:, 2] < -0.999)
        assert mesh.area_faces[bottom].sum() > 0.5 * (hi[0] - lo[0]) * 2, part      # stands on a flat face
        # our own STL volume (signed tetrahedra) against trimesh's
        assert stl_volume(kit["dir"] / f"{part}.stl") == pytest.approx(mesh.volume, rel=1e-6)
        if part == "coupon_teeth":   # teeth are features, not walls (test_demo.test_teeth_are_printable)
            continue
        w, where = thinnest_wall(mesh, kit["model"], part)
        print(f"{part:15s} {kit['seconds'][part]:.2f} s, {np.round(hi - lo, 1)} mm, thinnest wall {w:.2f} mm ({where})")
        assert w >= need - 1e-3, (part, w, where)


def _turn(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    return m


def _ring(outside, bore, width, z):
    return (cylinder(width, 0.5 * outside, 720) - cylinder(width + 2, 0.5 * bore, 360).translate((0, 0, -1))) \
        .translate((0, 0, z))


def _motor(hk, gs):
    """A NEMA 17 as body + pilot boss + 24 mm D-shaft, its face on the motor mount's top face."""
    import manifold3d as m3
    face = hk.plate_z + hk.plate
    body = m3.Manifold.cube((NEMA17["body"], NEMA17["body"], 40.0), True).translate((0, 0, face + 20.0))
    boss = cylinder(NEMA17["pilot_height"], 0.5 * NEMA17["pilot"], 360).translate((0, 0, face - NEMA17["pilot_height"]))
    d = gs["wave_generator.shaft_size"]
    shaft = cylinder(24.0, 0.5 * d, 180) ^ m3.Manifold.cube((d, d, 24.0)).translate(
        (-0.5 * d, -0.5 * d, 0)).translate((-gs["wave_generator.shaft_flat"], 0, 0))
    return body + boss + shaft.translate((0, 0, face - 24.0))


def test_assembled_kit_does_not_overlap_and_holds_together(kit):
    model, hk = kit["model"], kit["hk"]
    gs = model.gear_set
    P, Q = model.placements, hk.placements
    m = kit["mesh"]
    b = hk.bearing
    sol = {
        "housing": solid(m["housing"], Q["housing"].matrix()),
        "motor_mount": solid(m["motor_mount"], Q["motor_mount"].matrix()),
        "output_hub": solid(m["output_hub"], Q["output_hub"].matrix()),
        "spacer_top": solid(m["bearing_spacer"], Q["bearing_spacer_top"].matrix()),
        "spacer_bottom": solid(m["bearing_spacer"], Q["bearing_spacer_bottom"].matrix()),
        "circular_spline": solid(m["circular_spline"], P["circular_spline"].matrix()),
        "wave_generator": solid(m["wave_generator"], P["wave_generator"].matrix()),
        "shaft_spacer": solid(m["spacer"], P["spacer"].matrix()),
        "flexspline": solid(m["loft"]),
        "output_bearing": _ring(b.outside, b.bore, b.width, hk.z_bearing),
        "motor": _motor(hk, gs),
    }
    names = list(sol)
    print()
    worst = 0.0
    for i, a in enumerate(names):
        for c in names[i + 1:]:
            v = (sol[a] ^ sol[c]).volume()
            worst = max(worst, v)
            assert v < 2e-3, (a, c, v)
    print(f"largest pairwise overlap of {len(names)} parts: {worst:.2e} mm^3")
    # what carries what touches it (the printed fits' clearances, at most 0.15 mm including facets)
    touching = [("output_bearing", "housing", 0.05), ("output_bearing", "output_hub", 0.05),
                ("spacer_top", "output_bearing", 1e-3), ("spacer_bottom", "output_bearing", 1e-3),
                ("spacer_bottom", "output_hub", 1e-3), ("flexspline", "output_hub", 1e-3),
                ("circular_spline", "housing", 1e-3), ("motor_mount", "circular_spline", 1e-3),
                ("motor_mount", "housing", 0.15), ("motor", "motor_mount", 1e-3)]
    for a, c, tol in touching:
        g = sol[a].min_gap(sol[c], 2.0)
        print(f"{a:15s} - {c:15s} gap {g:.4f} mm")
        assert g <= tol, (a, c, g)
    # turning parts keep their running gap to the standing ones
    for a, c in (("flexspline", "housing"), ("output_hub", "housing"), ("wave_generator", "motor_mount"),
                 ("flexspline", "motor_mount"), ("spacer_top", "housing")):
        g = sol[a].min_gap(sol[c], 5.0)
        print(f"{a:15s} - {c:15s} running gap {g:.3f} mm")
        assert g >= 0.4, (a, c, g)


def _circle_centre(points):
    """Least-squares circle through 2D points (Kasa fit): centre and radius."""
    x, y = points[:, 0], points[:, 1]
    A = np.stack([2 * x, 2 * y, np.ones_like(x)], 1)
    (cx, cy, c), *_ = np.linalg.lstsq(A, x * x + y * y, rcond=None)
    return np.array([cx, cy]), math.sqrt(c + cx * cx + cy * cy)


def _surface(mesh, matrix, radius, z0, z1, tol=0.06):
    v = np.asarray(mesh.vertices) @ matrix[:3, :3].T + matrix[:3, 3]
    r = np.hypot(v[:, 0], v[:, 1])
    sel = v[(np.abs(r - radius) < tol) & (v[:, 2] > z0) & (v[:, 2] < z1)]
    assert len(sel) >= 24, (radius, z0, z1, len(sel))
    return sel


def test_one_axis_for_motor_circular_spline_and_output_bearing(kit):
    """The centring cylinders, found on the placed meshes, are circles about the gear axis (x = y = 0)."""
    hk, m = kit["hk"], kit["mesh"]
    Q = hk.placements
    checks = {
        "output bearing seat": (m["housing"], Q["housing"], 0.5 * hk.seat, hk.z_bearing, hk.z_bearing + hk.bearing.width),
        "circular spline bore": (m["housing"], Q["housing"], 0.5 * hk.tube_bore, hk.z_ledge, hk.z_tube_top),
        "motor pilot": (m["motor_mount"], Q["motor_mount"], 0.5 * hk.pilot, hk.plate_z, hk.plate_z + hk.plate),
        "skirt on housing": (m["motor_mount"], Q["motor_mount"], 0.5 * (hk.outside + 0.2), hk.z_cs_top - hk.skirt_grip,
                             hk.z_cs_top),
        "output journal": (m["output_hub"], Q["output_hub"], 0.5 * hk.journal, hk.z_load + hk.load_thickness, 0.0),
    }
    print()
    for what, (mesh, pl, r, z0, z1) in checks.items():
        c, radius = _circle_centre(_surface(mesh, pl.matrix(), r, z0 - 0.01, z1 + 0.01))
        print(f"{what:22s} centre ({c[0]:+.1e}, {c[1]:+.1e}) mm, radius {radius:.3f} mm (designed {r:.3f})")
        assert np.hypot(*c) < 1e-3 and radius == pytest.approx(r, abs=0.05), what
    # the fits that centre them leave at most this much radial play between motor and output bearing
    play = (hk.tube_bore - hk.cs_outside) / 2 + 0.1 + (hk.seat - hk.bearing.outside) / 2
    assert play <= 0.25


def test_screw_lengths_against_the_meshes(kit):
    """Every screw clamps what kit.py says: the stack measured between the placed meshes' faces."""
    model, hk, m = kit["model"], kit["hk"], kit["mesh"]
    Q = hk.placements
    screws = {s.use.split(" ")[0]: s for s in hk.screws}
    # circular spline screws: head on the motor mount's top face, through the circular spline into the ledge
    mm = solid(m["motor_mount"], Q["motor_mount"].matrix())
    top = mm.bounding_box()[5]
    cs_bottom = model.placements["circular_spline"].z
    s = screws["motor"]
    assert top - cs_bottom == pytest.approx(s.grip, abs=1e-3)
    # the insert hole's floor on the housing mesh: the lowest point of the hole's wall
    v = np.asarray(m["housing"].vertices) + [0, 0, Q["housing"].z]
    r0 = 0.5 * hk.bolt_circle
    near = v[np.hypot(v[:, 0] - r0, v[:, 1]) < 0.5 * hk.insert[0] + 0.01]
    floor = near[:, 2].min()
    assert floor == pytest.approx(hk.z_ledge - LEDGE, abs=0.02)
    tip = top - s.length
    print(f"\nM3 x {s.length} (circular spline): tip {tip - floor:.2f} mm above the hole's floor, "
          f"{hk.z_ledge - tip:.2f} mm in the ledge (insert {hk.insert[1]} mm)")
    assert floor + 0.5 <= tip and hk.z_ledge - tip >= 0.7 * hk.insert[1]
    # hub screws: head on the cup's hub, nut in the load disc; tip inside the load face
    s = screws["flexspline"]
    hub_top = model.cup.hub_thickness
    load_face = solid(m["output_hub"], Q["output_hub"].matrix()).bounding_box()[2]
    tip = hub_top - s.length
    assert tip >= load_face + 0.3 and hub_top - s.grip - tip >= 0.8 * model.screw.nut_height
    # NEMA 17 screws: through the plate, at most the motor's thread depth into it
    s = screws["NEMA"]
    assert s.length - hk.plate <= NEMA17["thread_depth"] and s.length - hk.plate >= 3.0


def test_bill_of_materials_lists_the_kit(kit):
    rows = bom(kit["model"], kit["dir"])
    printed = {r["file"]: r for r in rows if r["kind"] == "print"}
    for part in KIT:
        r = printed[f"{part}.stl"]
        assert r["mass_g"] == pytest.approx(kit["mesh"][part].volume / 1000 * 1.27, abs=0.051)
    items = {r["item"]: r["qty"] for r in rows}
    hk = kit["hk"]
    assert items[f"ball bearing {hk.bearing.name}"] == 1
    assert items["heat-set insert M3"] == hk.bolt_count + hk.load_bolts[0]
    assert items["hex nut M3"] == model_hub_bolts(kit) + 1          # and the wave generator's clamp
    cl = hk.clamp
    assert items[f"set screw M3 x {cl.length}"] == 1
    # the set screw from the D-flat: through the whole nut's slot, and ending inside the boss
    assert cl.reach + cl.length >= cl.nut_offset + cl.nut_width + 0.5 and cl.reach + cl.length <= cl.outside
    assert sum(q for i, q in items.items() if i.startswith("socket head cap screw")) == hk.bolt_count + 6 + 4
    assert all(re.match(r"socket head cap screw M\d(\.\d)? x \d+$", i) for i in items if i.startswith("socket"))
    assert "output flange" not in {r["item"] for r in rows}
    assert all(r["file"] is None and r["mass_g"] is None for r in rows if r["kind"] == "buy")


def model_hub_bolts(kit):
    return kit["model"].cup.bolts[0]


def test_hand_crank_base(tmp_path):
    """shaft = "hex": the motor mount becomes a base with a 608 input bearing in its centre hole."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    model = build_model(load_config(DEMO, ["wave_generator.shaft=hex"]))
    hk = housing_kit(model)
    assert hk.input_bearing.name == "608" and hk.motor_holes == (0.0, 0.0)
    assert hk.pilot == pytest.approx(22 + model.gear_set["printing.bearing_fit"])
    emit(model, tmp_path)
    render(tmp_path / "motor_mount.scad", tmp_path / "base.stl")
    mesh = trimesh.load(tmp_path / "base.stl")
    assert mesh.is_watertight and mesh.bounds[1][2] == pytest.approx(hk.plate + hk.plate_z - hk.z_cs_top + hk.skirt_grip)
    items = {r["item"] for r in bom(model, tmp_path)}
    assert "ball bearing 608" in items and "input base" in items and not any("NEMA" in i for i in items)


@pytest.mark.skipif(PRUSA is None, reason="prusa-slicer is not installed (make test installs it)")
def test_kit_parts_slice_without_a_warning(kit, tmp_path):
    """The small parts with profiles/rigid.ini as `make slice` does; the two big ones (14 h and 8 h of
    printing, 20 s of slicing each) with coarse.ini on top (0.3 mm layers, 2 perimeters, no infill),
    which keeps the geometry the slicer could warn about and takes a third of the time."""
    coarse = tmp_path / "coarse.ini"
    coarse.write_text("layer_height = 0.3\nfirst_layer_height = 0.3\nfill_density = 0%\nperimeters = 2\n"
                      "top_solid_layers = 3\nbottom_solid_layers = 3\n")

    def slice_(part):
        out = tmp_path / f"{part}.gcode"
        inis = [str(ROOT / "profiles" / "rigid.ini")] + ([str(coarse)] if part in ("housing", "motor_mount") else [])
        proc = subprocess.run(["bash", str(ROOT / "scripts" / "slice.sh"), str(kit["dir"] / f"{part}.stl"), str(out),
                               *inis], capture_output=True, text=True, timeout=600)
        return part, proc, out
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(slice_, KIT + COUPONS))
    from generator.printinfo import gcode_stats
    print()
    for part, proc, out in results:
        assert proc.returncode == 0 and out.is_file(), proc.stdout + proc.stderr
        st = gcode_stats(out)
        solid_g = kit["mesh"][part].volume / 1000 * 1.27
        print(f"{part:15s} {st['grams']:.1f} g sliced ({solid_g:.1f} g solid), {st['time']}")
        assert 0.2 * solid_g < st["grams"] < 1.3 * solid_g + 1.0


def test_coupons_try_each_allowance_at_three_sizes(kit):
    """Each coupon's variants are the kit's allowance and 0.1 mm either side, measured on its mesh."""
    from generator.kit import coupon_dims
    gs = kit["model"].gear_set
    c = coupon_dims(kit["model"])
    for key, field in (("bearing", "printing.bearing_fit"), ("screw", "printing.hole_clearance"),
                       ("bore", "printing.shaft_clearance"), ("teeth", "printing.tooth_backlash")):
        v = c[key]["values"]
        assert c[key]["field"] == field and v[1] == pytest.approx(gs[field])
        assert v[2] - v[1] == pytest.approx(0.1) and v[1] - v[0] == pytest.approx(min(0.1, v[1]) if key != "bearing" else 0.1)
    # the seats and the screw holes, found on the rendered meshes as circles
    for part, sizes, z in (("coupon_bearing", c["bearing"]["seats"], 2.0), ("coupon_screw", c["screw"]["holes"], 4.0)):
        mesh = kit["mesh"][part]
        man = solid(mesh)
        from mesh_util import polygons
        sec = polygons(man.slice(z))
        holes = sorted((h for p in getattr(sec, "geoms", [sec]) for h in p.interiors), key=lambda h: h.centroid.x)
        found = [2 * _circle_centre(np.asarray(h.coords)[:-1])[1] for h in holes]
        # OpenSCAD's circles are inscribed polygons: their fitted diameter is a little below the nominal
        assert np.allclose(found, sizes, atol=0.03), (part, found, sizes)
        assert np.all(np.diff(found) > 0.09), found


def test_kit_heights_of_the_wave_generators():
    """Two-roller and four-roller carriers stand alike, and so do the two cams: the rendered check below
    covers one of each pair (and the dual-disk) to keep the test time down."""
    z = {k: housing_kit(build_model(load_config(DEMO, [f"wave_generator.type={k}"]))).plate_z
         for k in ("four-roller", "two-roller", "cosine-cam", "elliptical")}
    assert z["four-roller"] == z["two-roller"] and z["cosine-cam"] == z["elliptical"]


@pytest.mark.parametrize("kind", ["dual-disk", "cosine-cam"])
def test_kit_fits_every_wave_generator(kind, tmp_path):
    """The housing and the motor mount follow the wave generator's height (the dual-disk's 21 mm tooth
    ring, the cams flush with it): no overlap with the wave generator or the circular spline, the
    circular spline clamped between ledge and skirt, the wave generator clear of the motor mount."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    more = ["flexspline.width=21"] if kind == "dual-disk" else []
    model = build_model(load_config(DEMO, [f"wave_generator.type={kind}"] + more))
    hk = housing_kit(model)
    emit(model, tmp_path)
    parts = ("housing", "motor_mount", "wave_generator", "circular_spline")
    with ThreadPoolExecutor(max_workers=2) as pool:
        list(pool.map(lambda p: render(tmp_path / f"{p}.scad", tmp_path / f"{p}.stl"), parts))
    P, Q = model.placements, hk.placements
    place = {"housing": Q["housing"], "motor_mount": Q["motor_mount"], "wave_generator": P["wave_generator"],
             "circular_spline": P["circular_spline"]}
    sol = {p: solid(trimesh.load(tmp_path / f"{p}.stl"), place[p].matrix()) for p in parts}
    for i, a in enumerate(parts):
        for c in parts[i + 1:]:
            assert (sol[a] ^ sol[c]).volume() < 2e-3, (kind, a, c)
    assert sol["circular_spline"].min_gap(sol["housing"], 1.0) < 1e-3
    assert sol["circular_spline"].min_gap(sol["motor_mount"], 1.0) < 1e-3
    assert sol["wave_generator"].min_gap(sol["motor_mount"], 10.0) >= 0.4
