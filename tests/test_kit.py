"""The gearbox kit around the demo's gears (generator/kit/housing.py, scad/housing.scad), on the rendered meshes.

* every new part renders watertight, lies flat, fits 220 x 220 x 250 mm, has no wall thinner
  than two nozzle widths (test_demo's wall measure) and slices in PrusaSlicer without a warning
  with profiles/rigid.ini;
* the output bearing's seat, the circular spline's centring bore and the motor's pilot are on
  the gear axis (the assembled kit, overlaps, contacts and running gaps for every wave generator
  type, is tests/test_placements.py's, from `hdgear placements`);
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

from generator.outputs.bom import bom
from generator.config.reader import load_config
from generator.outputs.scad import emit
from generator.kit.housing import LEDGE, NEMA17, housing_kit
from generator.foundation.layout import part_file, scad_file
from generator.kit.build import build_model
from generator.outputs.print_summary import stl_volume
from generator.kit.print_size import print_sizes
from mesh_util import solid
from openscad_util import OPENSCAD, render, render_cached
from tool_guard import uses

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "demo.toml"
KIT = ("housing", "motor_mount", "output_hub", "bearing_spacer", "knob")
COUPONS = ("coupon_bearing", "coupon_bore", "coupon_screw", "coupon_teeth", "coupon_tube", "coupon_skirt", "coupon_flex")
PRUSA = shutil.which("prusa-slicer")


@pytest.fixture(scope="module")
@uses("render")
def kit(tmp_path_factory):
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    model = build_model(load_config(DEMO))
    d = tmp_path_factory.mktemp("kit")
    emit(model, d)
    jobs = [(d / scad_file(p), d / part_file(p, "stl"), ()) for p in KIT + COUPONS]
    with ThreadPoolExecutor(max_workers=2) as pool:   # shared with test_placements' four-roller
        secs = list(pool.map(lambda j: render_cached(j[0], j[1], *j[2])[1], jobs))
    meshes = {Path(j[1]).stem: trimesh.load(j[1]) for j in jobs}
    return {"model": model, "hk": housing_kit(model), "dir": d, "mesh": meshes,
            "seconds": {Path(j[1]).stem: s for j, s in zip(jobs, secs)}}


@pytest.mark.mesh
def test_kit_parts_are_printable(kit):
    from test_demo import thinnest_wall
    gs = kit["model"].gear_set
    box = np.array([gs["printing.build_x"], gs["printing.build_y"], gs["printing.build_z"]])
    need = 2 * gs["printing.nozzle"]
    sizes = print_sizes(kit["model"])
    print()
    for part in KIT + COUPONS:
        mesh = kit["mesh"][part]
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0, part
        lo, hi = mesh.bounds
        assert abs(lo[2]) < 1e-6 and np.all(hi - lo <= box), (part, lo, hi)
        # the size the build-volume check judges (generator/kit/print_size.py): the mesh's, or up to 0.03 mm more
        gap = np.array(sizes[part]) - (hi - lo)
        assert np.all(gap >= -1e-4) and np.all(gap <= 0.03), (part, sizes[part], hi - lo)
        v = mesh.vertices[mesh.faces]
        bottom = np.all(np.abs(v[:, :, 2]) < 1e-6, axis=1) & (mesh.face_normals[:, 2] < -0.999)
        assert mesh.area_faces[bottom].sum() > 0.5 * (hi[0] - lo[0]) * 2, part      # stands on a flat face
        # our own STL volume (signed tetrahedra) against trimesh's
        assert stl_volume(kit["dir"] / part_file(part, "stl")) == pytest.approx(mesh.volume, rel=1e-6)
        if part in ("coupon_teeth", "coupon_flex"):   # teeth are features, not walls (test_demo.test_teeth_are_printable)
            continue
        w, where = thinnest_wall(mesh, kit["model"], part)
        print(f"{part:15s} {kit['seconds'][part]:.2f} s, {np.round(hi - lo, 1)} mm, thinnest wall {w:.2f} mm ({where})")
        assert w >= need - 1e-3, (part, w, where)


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
        "lower bearing seat": (m["housing"], Q["housing"], 0.5 * hk.seat, hk.z_bearing_lower,
                               hk.z_bearing_lower + hk.bearing.width),
        "circular spline bore": (m["housing"], Q["housing"], 0.5 * hk.tube_bore, hk.z_ledge, hk.z_tube_top),
        "motor pilot": (m["motor_mount"], Q["motor_mount"], 0.5 * hk.pilot, hk.plate_z, hk.plate_z + hk.plate),
        "skirt on housing": (m["motor_mount"], Q["motor_mount"], 0.5 * hk.grip_bore, hk.z_cs_top - hk.skirt_grip,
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


@pytest.mark.mesh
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
    # hub screws: head on the spacer's foot (clamped on the cup's hub), into the inserts whose tops are the insert holes' ceilings,
    # measured on the output hub's mesh (the highest point of the insert hole's wall); tip inside the
    # load face and 1.5 d or more of the insert engaged
    s = screws["flexspline"]
    hub_top = model.cup.hub_thickness + model.kit.foot
    load_face = solid(m["output_hub"], Q["output_hub"].matrix()).bounding_box()[2]
    u = np.asarray(m["output_hub"].vertices) + [0, 0, Q["output_hub"].z]
    iw = u[np.abs(np.hypot(u[:, 0] - 0.5 * hk.hub_bolts[2], u[:, 1]) - 0.5 * hk.hub_insert[0]) < 0.01]
    ceiling = iw[:, 2].max()
    assert iw[:, 2].min() == pytest.approx(load_face, abs=1e-3) and ceiling - load_face >= hk.hub_insert[1] - 1e-3
    tip = hub_top - s.length
    engaged = ceiling - max(tip, ceiling - hk.hub_insert[1])
    print(f"{s.item} (hub): tip {tip - load_face:.2f} mm above the load face, {engaged:.2f} mm "
          f"({engaged / model.screw.diameter:.2f} d) in the {hk.hub_insert[1]:g} mm insert")
    assert tip >= load_face + 0.3 and engaged >= 1.5 * model.screw.diameter
    # NEMA 17 screws: through the plate, at most the motor's thread depth into it
    s = screws["NEMA"]
    assert s.length - hk.plate <= NEMA17["thread_depth"] and s.length - hk.plate >= 3.0
    # mounting screws: through the flange, measured at its holes on the housing mesh, then 1.5 d to 3 d
    # of thread in the maker's plate or T-nut
    s = screws["mounting:"]
    n, hole, circle = hk.mount_holes
    at = 0.5 * circle * np.array([np.cos(np.pi / 4), np.sin(np.pi / 4)])
    wall = v[np.abs(np.hypot(v[:, 0] - at[0], v[:, 1] - at[1]) - 0.5 * hole) < 0.01]
    grip = wall[:, 2].max() - wall[:, 2].min()
    print(f"{s.item} (mounting): flange {grip:.2f} mm at its hole, {s.length - grip:.2f} mm of thread beyond it")
    assert wall[:, 2].min() == pytest.approx(hk.z_web, abs=1e-3) and grip == pytest.approx(s.grip, abs=1e-3)
    assert 1.5 * hk.mount_bolt.diameter <= s.length - grip <= 3.0 * hk.mount_bolt.diameter
    # the load holes are blind: their wall ends at the ceiling load_depth above the load face, LOAD_FLOOR
    # under the disc's top face (nothing a load screw could reach the housing through)
    u = np.asarray(m["output_hub"].vertices) + [0, 0, Q["output_hub"].z]
    nl, lh, lc = hk.load_bolts
    a = np.pi / nl                       # the first load hole sits between hub bolts
    c = 0.5 * lc * np.array([np.cos(a), np.sin(a)])
    lw = u[np.abs(np.hypot(u[:, 0] - c[0], u[:, 1] - c[1]) - 0.5 * lh) < 0.01]
    depth = lw[:, 2].max() - hk.z_load
    print(f"load holes: {depth:.2f} mm deep in the {hk.load_thickness:g} mm disc, a load screw at most "
          f"{hk.load_screw_max:g} mm into the hub")
    assert lw[:, 2].min() == pytest.approx(hk.z_load, abs=1e-3) and depth == pytest.approx(hk.load_depth, abs=1e-3)
    assert hk.load_thickness - depth >= 1.2 - 1e-6 and hk.load_screw_max == pytest.approx(depth - 0.5)


def test_bill_of_materials_lists_the_kit(kit):
    rows = bom(kit["model"], kit["dir"])
    printed = {r["file"]: r for r in rows if r["kind"] == "print"}
    for part in KIT:
        r = printed[part_file(part, "stl")]
        assert r["mass_g"] == pytest.approx(kit["mesh"][part].volume / 1000 * 1.27, abs=0.051)
    items = {r["item"]: r["qty"] for r in rows}
    hk = kit["hk"]
    assert items[f"ball bearing {hk.bearing.name}"] == 2       # the output stage's pair
    # the ledge's, the hub bolts' (in the output hub) and the load face's
    cl = hk.clamp
    # and the wave generator's clamp's, which holds its set screw (a nut only where no insert can)
    assert items["heat-set insert M3"] == hk.bolt_count + model_hub_bolts(kit) + hk.load_bolts[0] + (cl.insert is not None)
    assert items.get("hex nut M3", 0) == (cl.insert is None)
    assert items[f"set screw M3 x {cl.length}"] == 1
    # the set screw from the D-flat: ending inside the insert (>= 1.5 d in it), or through the whole nut's
    # slot, and inside the boss
    if cl.insert is not None:
        assert cl.reach + cl.length <= cl.insert_span[1] and cl.engaged >= 1.5 * 3.0
    else:
        assert cl.reach + cl.length >= cl.nut_offset + cl.nut_width + 0.5
    assert cl.reach + cl.length <= cl.outside
    # the ledge's, the cup's hub's, the motor's, the flange's, the torque arm's into the load
    # inserts (kit/parts/measuring.py) and one on each roller's peg (hardware_kinds.peg_retainer)
    rollers = len(kit["model"].wave_parts.centers) if kit["model"].wave_parts.retainer else 0
    assert sum(q for i, q in items.items() if i.startswith("socket head cap screw")) == \
        hk.bolt_count + 6 + 4 + 4 + hk.load_bolts[0] + rollers
    assert all(re.match(r"socket head cap screw M\d(\.\d)? x \d+$", i) for i in items if i.startswith("socket"))
    assert "output flange" not in {r["item"] for r in rows}
    assert all(r["file"] is None and r["mass_g"] is None for r in rows if r["kind"] == "buy")


def model_hub_bolts(kit):
    return kit["model"].cup.bolts[0]


@pytest.mark.render
@pytest.mark.mesh
def test_hand_crank_base(tmp_path):
    """shaft = "hex": the motor mount becomes a base with a 608 input bearing in its centre hole."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    model = build_model(load_config(DEMO, ["wave_generator.shaft=hex"]))
    hk = housing_kit(model)
    assert hk.input_bearing.name == "608" and hk.motor_holes == (0.0, 0.0)
    assert hk.pilot == pytest.approx(22 + model.gear_set["printing.seat_fit"])
    emit(model, tmp_path)
    render(tmp_path / scad_file("motor_mount"), tmp_path / "base.stl")
    mesh = trimesh.load(tmp_path / "base.stl")
    assert mesh.is_watertight and mesh.bounds[1][2] == pytest.approx(hk.plate + hk.plate_z - hk.z_cs_top + hk.skirt_grip)
    items = {r["item"] for r in bom(model, tmp_path)}
    assert "ball bearing 608" in items and "input base" in items and not any("NEMA" in i for i in items)
    # hdgear placements: the input bearing's model sits in the base's seat (touching, not overlapping)
    from generator.outputs.part_placements import placements
    from mesh_util import pair_report
    by = {p["name"]: p for p in placements(model, 30.0)}
    assert "motor" not in by and by["motor_mount"]["item"] == "input base" and by["input_bearing"]["on_axis"]
    base = solid(mesh, np.array(by["motor_mount"]["matrix"]))
    ring = solid(trimesh.load(tmp_path / by["input_bearing"]["file"]), np.array(by["input_bearing"]["matrix"]))
    (overlap, gap), = pair_report({"base": base, "bearing": ring}, 1.0).values()
    assert overlap < 5e-3 and gap <= 0.5 * model.gear_set["printing.seat_fit"] + 0.01, (overlap, gap)


@pytest.mark.skipif(PRUSA is None, reason="prusa-slicer is not installed (make test installs it)")
@pytest.mark.slice
@pytest.mark.plates     # 20 s: with the plates' full slice (make test-plates); make test slices a part and a plate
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
        proc = subprocess.run(["bash", str(ROOT / "scripts" / "slice.sh"), str(kit["dir"] / part_file(part, "stl")), str(out),
                               *inis], capture_output=True, text=True, timeout=600)
        return part, proc, out
    # not coupon_flex: the flexspline's tooth ring takes PrusaSlicer 52 s (no test slices the flexspline either)
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(slice_, [p for p in KIT + COUPONS if p != "coupon_flex"]))
    from generator.outputs.print_summary import gcode_stats
    print()
    for part, proc, out in results:
        assert proc.returncode == 0 and out.is_file(), proc.stdout + proc.stderr
        st = gcode_stats(out)
        solid_g = kit["mesh"][part].volume / 1000 * 1.27
        print(f"{part:15s} {st['grams']:.1f} g sliced ({solid_g:.1f} g solid), {st['time']}")
        assert 0.2 * solid_g < st["grams"] < 1.3 * solid_g + 1.0


@pytest.mark.mesh
def test_coupons_try_each_allowance_at_three_sizes(kit):
    """Each coupon's variants are the kit's allowance and 0.1 mm either side, measured on its mesh."""
    c = kit["model"].coupons
    gs = kit["model"].gear_set
    for key, field in (("screw", "printing.hole_clearance"), ("bore", "printing.shaft_clearance"),
                       ("teeth", "printing.tooth_backlash"), ("tube", "printing.centring_clearance"),
                       ("skirt", "printing.centring_clearance")):
        v = c[key]["values"]
        assert c[key]["field"] == field and v[1] == pytest.approx(gs[field])
        assert v[2] - v[1] == pytest.approx(0.1) and v[1] - v[0] == pytest.approx(0.1 if key in ("tube", "skirt") else min(0.1, v[1]))
    for f in c["bearing"]["fits"]:
        v = f["values"]
        assert v[1] == pytest.approx(gs[f["field"]]) and np.allclose(np.diff(v), 0.1)
    # the screw holes, found on the rendered mesh as circles
    mesh = kit["mesh"]["coupon_screw"]
    from mesh_util import polygons
    sec = polygons(solid(mesh).slice(4.0))
    holes = sorted((h for p in getattr(sec, "geoms", [sec]) for h in p.interiors), key=lambda h: h.centroid.x)
    found = [2 * _circle_centre(np.asarray(h.coords)[:-1])[1] for h in holes]
    # OpenSCAD's circles are inscribed polygons: their fitted diameter is a little below the nominal
    assert np.allclose(found, c["screw"]["holes"], atol=0.03), (found, c["screw"]["holes"])
    assert np.all(np.diff(found) > 0.09), found


def _flat_area(mesh, matrix, z, up: bool, r0: float, r1: float) -> float:
    """Area of the mesh's horizontal faces at height z facing up (or down), between radii r0 and r1."""
    v = np.asarray(mesh.vertices) @ matrix[:3, :3].T + matrix[:3, 3]
    t = v[np.asarray(mesh.faces)]
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    c = t.mean(axis=1)
    r = np.hypot(c[:, 0], c[:, 1])
    sel = (np.abs(t[:, :, 2] - z).max(axis=1) < 1e-3) & ((n[:, 2] > 0) == up) & (r > r0) & (r < r1)
    return 0.5 * np.abs(n[sel, 2]).sum()


def test_the_output_bearings_sit_on_the_shoulder_both_ways(kit):
    """Measured on the housing mesh: the shoulder's top face (the upper bearing's outer race rests on
    it) and its lower face (the lower one's pushes on it) are the annulus lip .. seat that
    generator.kit.output_load's axial limit takes its contact area from."""
    hk, m = kit["hk"], kit["mesh"]
    pl = hk.placements["housing"].matrix()
    want = math.pi / 4 * (hk.seat ** 2 - hk.lip ** 2)
    top = _flat_area(m["housing"], pl, hk.z_bearing, True, 0.5 * hk.lip - 0.1, 0.5 * hk.seat + 0.1)
    below = _flat_area(m["housing"], pl, hk.z_bearing - hk.shoulder, False, 0.5 * hk.lip - 0.1, 0.5 * hk.seat + 0.1)
    print(f"\nshoulder faces: {top:.1f} mm^2 up, {below:.1f} mm^2 down (annulus {want:.1f} mm^2)")
    assert top == pytest.approx(want, rel=0.01) and below == pytest.approx(want, rel=0.01)
    # the bearings' outer races cover the part of it that output_load rates with
    assert 0.5 * hk.lip < 0.5 * hk.bearing.outer_race < 0.5 * hk.bearing.outside <= 0.5 * hk.seat
    assert hk.z_bearing_lower == hk.z_web and hk.z_bearing - hk.shoulder - hk.bearing.width == hk.z_bearing_lower


def _polygon_at(mesh, z, centre, radius):
    """The loop (an outline or a hole) of the mesh's section at height z that is nearest the circle
    (centre, radius) [mm]: its corners' count, their distance from the centre (min, max) and the
    loop's nearest point (a D-bore's flat).

    A cut through a wall of quads split into triangles also crosses the diagonals, on the wall's
    edge between two corners: shapely's simplify(0.1 um) drops those points, keeping the corners
    (a 120-gon's corner stands 5 um off its neighbours' chord at r = 4 mm).
    """
    from mesh_util import polygons
    sec = polygons(solid(mesh).slice(z))
    best = None
    for p in getattr(sec, "geoms", [sec]):
        for ring in (p.exterior, *p.interiors):
            d = np.hypot(*(np.asarray(ring.coords)[:-1] - centre).T)
            err = abs(np.median(d) - radius)
            if best is None or err < best[0]:
                best = (err, ring, d)
    err, ring, _ = best
    assert err < 0.1, (z, centre, radius, err)
    corners = np.hypot(*(np.asarray(ring.simplify(1e-4).coords)[:-1] - centre).T)
    from shapely.geometry import Point
    return len(corners), corners.min(), corners.max(), Point(centre).distance(ring)


@pytest.mark.mesh
def test_coupons_are_the_parts_fits_as_rendered(kit):
    """Each centring and bearing coupon's kit-size variant is the part's own polygon on the rendered
    meshes: the housing's seat, tube bore and outside, the output hub's journal, the motor mount's
    grip (the same corners at the same radius, to the STL's 1 um); the variants 0.05 mm either side
    in radius."""
    hk, m, c = kit["hk"], kit["mesh"], kit["model"].coupons
    b = c["bearing"]
    ring = {(r[3], r[2]): np.array(r[:2]) for r in b["rings"]}          # (kind, diameter) -> centre
    seat = next(f for f in b["fits"] if f["kind"] == "seat" and "the housing's output bearing seat" in f["where"])
    journal = next(f for f in b["fits"] if f["kind"] == "journal" and "the output hub's journal" in f["where"])
    assert seat["sizes"][1] == hk.seat and journal["sizes"][1] == hk.journal
    assert c["tube"]["bores"][1] == hk.tube_bore and c["tube"]["outside"] == hk.outside
    assert c["skirt"]["bores"][1] == hk.grip_bore
    top = hk.plate + (hk.plate_z - hk.z_cs_top) + hk.skirt_grip          # the motor mount's top, printed
    zero = np.zeros(2)
    pairs = {   # what: (the part's mesh, height, centre, radius), (the coupon's ...)
        "output bearing seat": ((m["housing"], hk.z_bearing - hk.z_web + 1.0, zero, 0.5 * hk.seat),
                                (m["coupon_bearing"], 2.5, ring[(0, hk.seat)], 0.5 * hk.seat)),
        "output hub journal": ((m["output_hub"], hk.load_thickness + 1.0, zero, 0.5 * hk.journal),
                               (m["coupon_bearing"], 2.5, ring[(1, hk.journal)], 0.5 * hk.journal)),
        "housing tube bore": ((m["housing"], hk.z_tube_top - hk.z_web - 1.0, zero, 0.5 * hk.tube_bore),
                              (m["coupon_tube"], 3.0, zero, 0.5 * hk.tube_bore)),
        "housing tube outside": ((m["housing"], hk.z_tube_top - hk.z_web - 1.0, zero, 0.5 * hk.outside),
                                 (m["coupon_tube"], 1.0, zero, 0.5 * hk.outside)),
        "skirt's grip": ((m["motor_mount"], top - 1.0, zero, 0.5 * hk.grip_bore),
                         (m["coupon_skirt"], 3.0, zero, 0.5 * hk.grip_bore)),
    }
    print()
    for what, (part, coupon) in pairs.items():
        n1, lo1, hi1, _ = _polygon_at(*part)
        n2, lo2, hi2, _ = _polygon_at(*coupon)
        print(f"{what:22s} part {n1} corners at {lo1:.4f}..{hi1:.4f} mm, coupon {n2} at {lo2:.4f}..{hi2:.4f} mm")
        assert n1 == n2 and abs(hi1 - hi2) < 2e-3 and abs(lo1 - lo2) < 2e-3, what
    # the other bands and rings: 0.05 mm (radius) apart, tightest first
    for key in ("tube", "skirt"):
        r = [_polygon_at(m[f"coupon_{key}"], z, zero, 0.5 * d)[2] for z, d in zip((1.0, 3.0, 5.0), c[key]["bores"])]
        print(f"coupon_{key} bands' radii {np.round(r, 4)} mm")
        assert np.allclose(np.diff(r), 0.05, atol=2e-3), (key, r)
    for f in b["fits"]:
        k = 0 if f["kind"] == "seat" else 1
        r = [_polygon_at(m["coupon_bearing"], 2.5, ring[(k, d)], 0.5 * d)[2] for d in f["sizes"]]
        print(f"coupon_bearing {f['bearing'].split()[0]} {f['kind']}s' radii {np.round(r, 4)} mm")
        assert np.allclose(np.diff(r), 0.05 if k == 0 else -0.05, atol=2e-3), (f["where"], r)


@pytest.mark.mesh
def test_the_wave_generators_fits_are_its_coupons(kit, tmp_path):
    """The demo's wave generator, rendered: its 608 pegs are coupon_bearing's kit-size pegs and its
    D-bore is coupon_bore's middle block's (the same corners, radius and flat on the meshes); the
    clamp blocks carry the wave generator's own clamp numbers."""
    trimesh = pytest.importorskip("trimesh")
    model, c = kit["model"], kit["model"].coupons
    wp, cl = model.wave_parts, model.housing.clamp
    render(kit["dir"] / scad_file("wave_generator"), tmp_path / "wg.stl")
    wg = trimesh.load(tmp_path / "wg.stl")
    ring = {(r[3], r[2]): np.array(r[:2]) for r in c["bearing"]["rings"]}
    z_peg = wp.plate + wp.shoulder + 1.0                 # printed plate down, the pegs up
    peg = _polygon_at(wg, z_peg, wp.centers[0], 0.5 * wp.axle)
    coupon = _polygon_at(kit["mesh"]["coupon_bearing"], 2.5, ring[(1, wp.axle)], 0.5 * wp.axle)
    bo = c["bore"]
    pitch = 2 * bo["clamp"]["radius"] + bo["clamp"]["gap"]
    bore = _polygon_at(wg, 0.5, np.zeros(2), 0.5 * wp.input.diameter)
    block = _polygon_at(kit["mesh"]["coupon_bore"], 0.5, np.array([pitch, 0.0]), 0.5 * bo["bores"][1])
    print(f"\n608 peg: wave generator {peg}, coupon {coupon}\nD-bore: wave generator {bore}, coupon {block}")
    for a, b_ in ((peg, coupon), (bore, block)):
        assert a[0] == b_[0] and np.allclose(a[1:], b_[1:], atol=2e-3), (a, b_)
    assert bo["bores"][1] == wp.input.diameter and bo["clamp"]["scad"][:4] == cl.scad[:4]
    assert (2 * bo["clamp"]["radius"], bo["clamp"]["height"]) == cl.boss


@pytest.mark.mesh
def test_the_flex_coupon_is_the_flexspline_tooth_ring(kit, tmp_path):
    """coupon_flex's section is the flexspline's tooth ring's on the rendered meshes (the cup's
    tooth ring cut at mid-width, the coupon at mid-height): the same region to 1e-4 of its area."""
    trimesh = pytest.importorskip("trimesh")
    from mesh_util import polygons
    model = kit["model"]
    render(kit["dir"] / scad_file("flexspline"), tmp_path / "flexspline.stl")
    cup = polygons(solid(trimesh.load(tmp_path / "flexspline.stl")).slice(model.cup.length + 0.5 * model.gear_set["flexspline.width"]))
    ring = polygons(solid(kit["mesh"]["coupon_flex"]).slice(0.5 * model.coupons["flex"]["width"]))
    diff = cup.symmetric_difference(ring).area
    print(f"\ntooth ring {cup.area:.3f} mm^2 (flexspline), {ring.area:.3f} mm^2 (coupon), differing by {diff:.2e} mm^2")
    assert diff < 1e-4 * cup.area and kit["mesh"]["coupon_flex"].bounds[1][2] == pytest.approx(model.gear_set["flexspline.width"])
