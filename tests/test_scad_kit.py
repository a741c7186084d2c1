"""The kit's part modules (scad/housing.scad, scad/coupons.scad) as one polyhedron each, on their meshes.

Each part exports with no WARNING/ERROR and trimesh finds it closed (watertight, consistently
wound, no degenerate triangle) with the genus its through holes give; every flat face at the
levels we know faces the right way; and its volume matches an independent calculation:

* bodies of revolution from their (r, z) profile with shapely: a solid whose every ring is the
  regular n-gon of circumradius r has the cross-section k (r_out^2 - r_in^2) at each height,
  k = n/2 sin(2 pi / n), so its volume is 2 k times the profile's first moment about the axis,
  ``n sin(2 pi / n) * area * centroid_r`` [mm^3] (Pappus with the n-gon's k for pi);
* flat parts as outline areas (shapely) times heights, holes as regular polygons.

_hd_face() (scad/_hd_common.scad), which joins a face's holes by bridges, is also run on random
layouts of holes (rows at one height and columns at one x included, where the bridge search
meets ties) and must give a closed plate of the area times the height. And coupon_teeth.scad's
flexspline sector, cut from the 7 teeth round it, is the same mesh as when cut from the whole ring.
"""

from __future__ import annotations

import math
import random
import re
from pathlib import Path

import numpy as np
import pytest

from test_scad_parts import check_closed, check_flat_faces, circle, export, regular_area, rel

shapely_geometry = pytest.importorskip("shapely.geometry")
Polygon = shapely_geometry.Polygon

ROOT = Path(__file__).resolve().parents[1]
HOUSING = ROOT / "scad" / "housing.scad"
COUPONS = ROOT / "scad" / "coupons.scad"
COMMON = ROOT / "scad" / "_hd_common.scad"


def frag(r: float, fa: float = 12.0, fs: float = 2.0) -> int:
    """OpenSCAD's facet count of a circle of radius r with $fn = 0 (the defaults $fa = 12, $fs = 2)."""
    return int(math.ceil(max(min(360.0 / fa, r * 2 * math.pi / fs), 5)))


def revolved(profile, n: int) -> float:
    """Volume of the profile [(r, z), ...] revolved with n-gon rings [mm^3]."""
    p = Polygon(profile)
    return n * math.sin(2 * math.pi / n) * p.area * p.centroid.x


@pytest.mark.render
def test_housing(tmp_path):
    fn = 96
    o, tb, h, lb, lt, ld, holes, seat, sh, sw, lip, web = 130.3, 125.5, 83.3, 101.5, 73.5, 12, (12, 4, 115.3), 42.05, 7, 2.4, 38, 3
    mesh, dt, _ = export(tmp_path, HOUSING, f"hd_housing({o}, {tb}, {h}, {lb}, {lt}, {ld}, [{holes[0]}, {holes[1]}, "
                         f"{holes[2]}], {seat}, {sh}, {sw}, {lip}, {web}, $fn = {fn});", "housing")
    check_closed(mesh, genus=1)                       # the blind insert holes add none
    z0, cone = lt - ld, (tb - lb) / 2
    check_flat_faces(mesh, up=(web, web + sh, z0, lt, h), down=(0.0,))
    profile = [(lip / 2, 0), (o / 2, 0), (o / 2, h), (tb / 2, h), (tb / 2, lt), (lb / 2, lt), (lb / 2, z0),
               (tb / 2, z0 - cone), (tb / 2, web), (seat / 2 + sw, web), (seat / 2 + sw, web + sh), (seat / 2, web + sh),
               (seat / 2, web), (lip / 2, web)]
    ref = revolved(profile, fn) - holes[0] * regular_area(holes[1] / 2, 24) * ld
    assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)
    # the insert holes end on the ledge's lower face: 24 corners each there, at the hole's radius
    v = mesh.vertices
    for i in range(holes[0]):
        a = 2 * math.pi * i / holes[0]
        c = holes[2] / 2 * np.array([math.cos(a), math.sin(a)])
        at = np.isclose(v[:, 2], z0, atol=1e-5) & np.isclose(np.hypot(*(v[:, :2] - c).T), holes[1] / 2, atol=1e-4)
        assert at.sum() == 24, (i, at.sum())
    print(f"\nhd_housing: {dt:.2f} s, {len(mesh.faces)} triangles")


@pytest.mark.parametrize("motor, spot", [((31, 3.4), None), ((0, 0), None), ((31, 3.4), (5.9, 1.0))],
                         ids=["nema17", "hand-crank", "nema17-counterbored"])
@pytest.mark.parametrize("grip", [4, 0])
@pytest.mark.render
def test_motor_mount(tmp_path, motor, spot, grip):
    fn = 96
    o, t, pilot, holes, sb, sk, gb = 135.3, 5, 22.4, (12, 3.4, 115.3), 120.3, 7, 130.5
    extra = f", motor_spot = [{spot[0]}, {spot[1]}]" if spot else ""
    mesh, _, _ = export(tmp_path, HOUSING, f"hd_motor_mount({o}, {t}, {pilot}, [{motor[0]}, {motor[1]}], "
                        f"[{holes[0]}, {holes[1]}, {holes[2]}], {sb}, {sk}, {gb}, {grip}{extra}, $fn = {fn});", "mount")
    nm = 4 if motor[0] else 0
    check_closed(mesh, genus=1 + nm + holes[0])
    if spot:   # the motor screws' counterbores: each floor faces the plate's inner side, spot[1] below it
        up = (t - spot[1], t, t + sk, t + sk + grip)
        check_flat_faces(mesh, up=up, down=(0.0,))
        skirt = [(sb / 2, t), (o / 2, t), (o / 2, t + sk + grip), (gb / 2, t + sk + grip), (gb / 2, t + sk),
                 (sb / 2, t + sk)]
        ref = ((regular_area(o / 2, fn) - regular_area(pilot / 2, fn) - nm * regular_area(motor[1] / 2, 24)
                - holes[0] * regular_area(holes[1] / 2, 24)) * t + revolved(skirt, fn)
               - nm * (regular_area(spot[0] / 2, 24) - regular_area(motor[1] / 2, 24)) * spot[1])
        assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)
        return
    top = t + sk + grip
    check_flat_faces(mesh, up=(t, t + sk, top), down=(0.0,))   # t + sk: the skirt's face under the grip
    skirt = [(sb / 2, t), (o / 2, t), (o / 2, top), (gb / 2, top), (gb / 2, t + sk), (sb / 2, t + sk)]
    plate = (regular_area(o / 2, fn) - regular_area(pilot / 2, fn) - nm * regular_area(motor[1] / 2, 24)
             - holes[0] * regular_area(holes[1] / 2, 24))
    ref = plate * t + revolved(skirt, fn)
    assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)


@pytest.mark.parametrize("journal, load", [(29.95, (4, 4, 47.6)), (50, (4, 4, 40))], ids=["through", "capped"])
@pytest.mark.render
def test_output_hub(tmp_path, journal, load):
    fn = 64
    disc, lt, jh, hub, ins, bore = 55.2, 6, 14, (6, 3.4, 22.5), 4.0, 5.15
    mesh, _, _ = export(tmp_path, HOUSING, f"hd_output_hub({disc}, {lt}, {journal}, {jh}, [{hub[0]}, {hub[1]}, {hub[2]}], "
                        f"{ins}, [{load[0]}, {load[1]}, {load[2]}], bore = {bore}, $fn = {fn});", "hub")
    capped = load[2] / 2 < journal / 2
    check_closed(mesh, genus=1 + hub[0] + (0 if capped else load[0]))
    check_flat_faces(mesh, up=(lt + jh,), down=(0.0,))
    # at z = lt the hub bolts' insert holes' ceilings (and the capped load holes') face the bed, the disc's top face up
    v = mesh.vertices[mesh.faces]
    at = (np.ptp(v[:, :, 2], axis=1) < 1e-6) & np.isclose(v[:, 0, 2], lt, atol=1e-5)
    mid = v[at].mean(axis=1)[:, :2]
    under = np.hypot(*mid.T) < journal / 2
    assert np.all(mesh.face_normals[at][under, 2] < -0.99) and np.all(mesh.face_normals[at][~under, 2] > 0.99)
    assert under.sum() > 0 and (capped or (~under).sum() > 0)
    pocket = regular_area(ins / 2, 24)      # each hub bolt's insert hole, through the disc
    a_load = load[0] * regular_area(load[1] / 2, 24)
    ref = ((regular_area(disc / 2, fn) - regular_area(bore / 2, fn) - hub[0] * pocket - a_load) * lt
           + (regular_area(journal / 2, fn) - regular_area(bore / 2, fn) - hub[0] * regular_area(hub[1] / 2, 24)) * jh)
    assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)


def _notched(lo, hi, notch):
    h = math.sqrt(0.5)
    return Polygon([lo, (notch - h, lo[1]), (notch, lo[1] + h), (notch + h, lo[1]), (hi[0], lo[1]), hi, (lo[0], hi[1])])


@pytest.mark.render
def test_coupon_bearing(tmp_path):
    fn, seats, journals, t, jh = 48, (21.95, 22.05, 22.15), (7.85, 7.95, 8.05), 5, 6
    mesh, _, _ = export(tmp_path, COUPONS, f"hd_coupon_bearing({list(seats)}, {list(journals)}, {t}, {jh}, $fn = {fn});",
                        "coupon_bearing")
    check_closed(mesh, genus=len(seats))
    check_flat_faces(mesh, up=(t, t + jh), down=(0.0,))
    n, pitch, row = len(seats), max(seats) + 4, max(journals) + 6
    plate = _notched((-pitch / 2, -row), (n * pitch - pitch / 2, pitch), (n // 2) * pitch)
    for i, d in enumerate(seats):
        plate = plate.difference(Polygon(circle(d / 2, fn, (i * pitch, pitch / 2))))
    ref = plate.area * t + sum(regular_area(d / 2, fn) for d in journals) * jh
    assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)


@pytest.mark.render
def test_coupon_screw(tmp_path):
    fn, holes, nuts, t, nd = 32, (3.3, 3.4, 3.5), (5.6, 5.7, 5.8), 5, 2.6
    mesh, _, _ = export(tmp_path, COUPONS, f"hd_coupon_screw({list(holes)}, {list(nuts)}, {t}, {nd}, $fn = {fn});",
                        "coupon_screw")
    check_closed(mesh, genus=len(holes))
    check_flat_faces(mesh, up=(t,), down=(0.0, nd))     # the traps' ceilings face the bed
    n, pitch = len(holes), max(nuts) + 5
    plate = _notched((-pitch / 2, -pitch / 2), (n * pitch - pitch / 2, pitch / 2), (n // 2) * pitch)
    ref = (plate.area - sum(1.5 * math.sqrt(3) * (f / math.sqrt(3)) ** 2 for f in nuts)) * nd \
        + (plate.area - sum(regular_area(d / 2, fn) for d in holes)) * (t - nd)
    assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)


KIT_BAD = [
    (HOUSING, "hd_output_hub(55.2, 6, 29.95, 14, [6, 4.5, 22.5], 4, [4, 4, 47.6]);", "must be smaller than their insert holes"),
    (HOUSING, "hd_output_hub(55.2, 6, 40, 14, [6, 3.4, 22.5], 4, [4, 4, 40]);", "wholly outside the journal"),
    (COUPONS, "hd_coupon_screw([3.3, 6, 3.5], [5.6, 5.7, 5.8], 5, 2.6);", "smaller than its nut trap"),
    (COUPONS, "hd_coupon_rings([[0, 0, 22, 0, 1], [27.5, 0, 22, 0, 2]], 5, 3, 2, 1.2, 6);", "two rings closer than 0.5 mm"),
    (COUPONS, "hd_coupon_band_ring([20.2, 20.1, 20.3], 24, 2);", "must grow from the bed up"),
    (HOUSING, "hd_housing(130.3, 125.5, 83.3, 101.5, 73.5, 12, [12, 4, 100], 42.05, 7, 2.4, 38, 3);", "must lie in the ledge"),
    (HOUSING, "hd_housing(130.3, 125.5, 83.3, 101.5, 73.5, 12, [48, 8, 115.3], 42.05, 7, 2.4, 38, 3);",
     "the insert holes overlap"),
    (HOUSING, "hd_motor_mount(135.3, 5, 22.4, [31, 3.4], [8, 3.4, 44], 120.3, 7, 130.5, 4);",
     "must not overlap and must lie inside skirt_bore"),
    (HOUSING, "hd_output_hub(55.2, 6, 29.95, 14, [18, 3.4, 22.5], 4, [4, 4, 47.6]);", "the hub bolts' insert holes overlap"),
    (HOUSING, "hd_output_hub(55.2, 6, 29.95, 14, [6, 3.4, 22.5], 4, [40, 4, 47.6]);", "the load bolt holes overlap"),
    (HOUSING, "hd_motor_mount(135.3, 5, 22.4, [31, 3.4], [12, 3.4, 115.3], 120.3, 7, 130.5, 4, motor_spot = [3, 1]);",
     "motor_spot must be undef or [diameter, depth]"),
]


@pytest.mark.parametrize("lib, body, message", KIT_BAD, ids=[m for _, _, m in KIT_BAD])
@pytest.mark.render
def test_kit_bad_input_stops_with_message(tmp_path, lib, body, message):
    from test_scad_parts import test_bad_input_stops_with_message
    test_bad_input_stops_with_message(tmp_path, lib, body, message)


def _random_holes(seed: int, count: int):
    """Disjoint circles (centre, radius, facets, start angle) inside a 50 mm radius, some in rows and columns."""
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        r = rng.uniform(1.0, 6.0)
        if out and rng.random() < 0.4:      # share a y (a row) or an x (a column) with an earlier hole
            c0 = rng.choice(out)[0]
            c = (rng.uniform(-42, 42), c0[1]) if rng.random() < 0.5 else (c0[0], rng.uniform(-42, 42))
        else:
            c = (rng.uniform(-42, 42), rng.uniform(-42, 42))
        if math.hypot(*c) + r > 48 or any(math.dist(c, q) < r + s + 0.5 for q, s, _, _ in out):
            continue
        out.append((c, r, rng.choice([5, 6, 8, 24, 31]), rng.choice([0.0, 30.0, 45.0, rng.uniform(0, 360)])))
    return out


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
@pytest.mark.render
def test_face_with_random_holes(tmp_path, seed):
    holes = _random_holes(seed, 18)
    fn, t = 64, 3.0
    hs = ", ".join(f"_hd_circle_pts({r!r}, {n}, [{c[0]!r}, {c[1]!r}], {a!r})" for c, r, n, a in holes)
    body = f"""
holes = [{hs}];
outer = _hd_circle_pts(50, {fn});
rings = concat([[outer, 0], [outer, {t}]], [for (h = holes) each [[h, 0], [h, {t}]]]);
off = _hd_offsets([for (r = rings) r[0]]);
loop = function(r) _hd_ring_loop(rings, off, r);
nh = len(holes);
_hd_polyhedron(rings, concat(
    [_hd_flip(_hd_face(loop(0), [for (j = [0:nh - 1]) loop(2 + 2 * j)])), _hd_face(loop(1), [for (j = [0:nh - 1]) loop(3 + 2 * j)])],
    _hd_wall(off[0], off[1], {fn}), [for (j = [0:nh - 1]) each _hd_wall(off[2 + 2 * j], off[3 + 2 * j], len(holes[j]), hole=true)]));
"""
    mesh, _, _ = export(tmp_path, COMMON, body, f"face{seed}")
    check_closed(mesh, genus=len(holes))
    check_flat_faces(mesh, up=(t,), down=(0.0,))
    ref = (regular_area(50, fn) - sum(regular_area(r, n) for _, r, n, _ in holes)) * t
    assert rel(mesh.volume, ref) < 1e-6, (mesh.volume, ref)


@pytest.mark.parametrize("sets", [[], ["flexspline.profile=double-arc"]], ids=["involute", "conjugate"])
@pytest.mark.render
def test_coupon_teeth_sectors_are_the_whole_rings(tmp_path, sets):
    """coupon_teeth.scad cuts its sectors from the 7 teeth (or tooth spaces) round them: the same mesh as when cut
    from the whole flexspline ring and from hd_circular_spline2d()'s whole ring, for an involute circular spline
    and a conjugate one (space_profile)."""
    from generator.config.reader import load_config
    from generator.outputs.scad import emit
    from generator.foundation.layout import scad_file
    from generator.kit.build import build_model
    trimesh = pytest.importorskip("trimesh")
    from openscad_util import render
    model = build_model(load_config(ROOT / "examples" / "demo.toml", sets))
    assert (model.cs_space is None) == (not sets)
    emit(model, tmp_path)
    src = (tmp_path / scad_file("coupon_teeth")).read_text()
    whole, n1 = re.subn(r"^flex_teeth_near_x = .*?;$", "flex_teeth_near_x = hd_tooth_ring_points(hd_tooth_profile, flex_round);",
                        src, count=1, flags=re.M | re.S)
    clearance = None if sets else re.search(r"hd_circ_profile_shift, b,\s*([0-9.]+), flank_steps", src).group(1)
    cs = ("hd_circular_spline2d(mod = hd_mod, teeth = hd_circ_teeth, backlash = backlash[i], rim_width = rim_width, "
          "flank_steps = flank_steps, space_profile = hd_circ_space);" if sets else
          "hd_circular_spline2d(mod = hd_mod, teeth = hd_circ_teeth, pressure_angle = hd_pressure_angle, "
          f"profile_shift = hd_circ_profile_shift, backlash = backlash[i], clearance = {clearance}, "
          "rim_width = rim_width, flank_steps = flank_steps);")
    whole, n2 = re.subn(r"difference\(\) \{   // hd_circular_spline2d\(\).*?\n            \}\n", cs + "\n", whole,
                        count=1, flags=re.S)
    assert n1 == 1 and n2 == 1, (n1, n2)
    whole_scad = (tmp_path / scad_file("coupon_teeth")).with_name("whole.scad")   # beside it: the same paths
    whole_scad.write_text(whole)
    render(tmp_path / scad_file("coupon_teeth"), tmp_path / "near.stl")
    render(whole_scad, tmp_path / "whole.stl")
    near, ring = trimesh.load(tmp_path / "near.stl"), trimesh.load(tmp_path / "whole.stl")
    assert near.is_watertight and len(near.faces) == len(ring.faces)
    assert np.allclose(np.sort(near.vertices, axis=0), np.sort(ring.vertices, axis=0), atol=1e-9)


def _marked(r: float, n: int, v: int, center=(0.0, 0.0)) -> Polygon:
    """_hd_coupon_marked_circle(): the n-gon with the corners nearest 98, 106, ... deg pulled in by 0.8 mm."""
    pts = circle(r, n, center)
    for j in range(v):
        k = int(math.floor((98 + 8 * j) / 360 * n + 0.5)) % n
        pts[k] = np.array(center) + (pts[k] - np.array(center)) * (r - 0.8) / r
    return Polygon(pts)


@pytest.mark.render
def test_coupon_rings(tmp_path):
    """A seat, a hollow journal and a solid peg: separate closed bodies, the volume of their outlines
    (the notched rims, the fitting circles with their own facets) times their heights."""
    fn, h, wall, fl, fh = 40, 5.0, 3.0, 2.0, 1.2
    rings = [[20, 20, 30.05, 0, 1, 64], [60, 20, 29.95, 1, 2, 64], [90, 20, 7.95, 1, 3, 48]]
    mesh, _, _ = export(tmp_path, COUPONS, f"hd_coupon_rings({rings}, {h}, {wall}, {fl}, {fh}, 6, $fn = {fn});",
                        "coupon_rings")
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.body_count == 3
    assert mesh.euler_number == 0 + 0 + 2          # the seat and the tube have a hole each, the peg none
    check_flat_faces(mesh, up=(h, fh), down=(0.0,))
    seat = (_marked(30.05 / 2 + wall, fn, 1).area - regular_area(30.05 / 2, 64)) * h
    tube = (_marked(29.95 / 2 + fl, fn, 2).area * fh + regular_area(29.95 / 2, 64) * (h - fh)
            - regular_area(29.95 / 2 - wall, fn) * h)
    peg = _marked(7.95 / 2 + fl, fn, 3).area * fh + regular_area(7.95 / 2, 48) * (h - fh)
    assert rel(mesh.volume, seat + tube + peg) < 1e-6, (mesh.volume, seat + tube + peg)


@pytest.mark.render
def test_coupon_band_ring(tmp_path):
    """Three bands of bore, tightest at the bed: Pappus on the stepped (r, z) profile."""
    fn, bores, outside, band = 48, (20.1, 20.2, 20.3), 24.0, 2.0
    mesh, _, _ = export(tmp_path, COUPONS, f"hd_coupon_band_ring({list(bores)}, {outside}, {band}, $fn = {fn});",
                        "coupon_band")
    check_closed(mesh, genus=1)
    check_flat_faces(mesh, up=(band, 2 * band, 3 * band), down=(0.0,))    # the steps face up: no overhang
    profile = [(bores[0] / 2, 0), (outside / 2, 0), (outside / 2, 3 * band), (bores[2] / 2, 3 * band),
               (bores[2] / 2, 2 * band), (bores[1] / 2, 2 * band), (bores[1] / 2, band), (bores[0] / 2, band)]
    assert rel(mesh.volume, revolved(profile, fn)) < 1e-6


@pytest.mark.render
def test_coupon_clamp(tmp_path):
    """Three clamp blocks, one polyhedron: each the same body as hd_wave_generator_cam() makes of its
    notched round profile with that clamp, moved along x."""
    fn, bores, flats, r, h = 48, [5.05, 5.15, 5.25], [2.025, 2.075, 2.125], 7.5, 9.0
    cl = [3.4, 5.7, 2.6, 3.275, 4.5]
    mesh, _, _ = export(tmp_path, COUPONS, f"hd_coupon_clamp({bores}, {flats}, {r}, {h}, {cl}, gap = 3, $fn = {fn});",
                        "coupon_clamp")
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.body_count == 3
    lo, hi = mesh.bounds
    assert np.allclose(lo, [-r, -r, 0], atol=1e-4) and np.allclose(hi, [2 * (2 * r + 3) + r, r, h], atol=1e-4)
    wg = (ROOT / "scad" / "wave_generator.scad").as_posix()
    total = 0.0
    for k in range(3):
        one, _, _ = export(tmp_path, COUPONS, f"use <{wg}>\nhd_wave_generator_cam(_hd_coupon_marked_circle({r}, {k + 1}, "
                           f"[0, 0]), {h}, {bores[k]}, bore_flat = {flats[k]}, clamp = {cl}, $fn = {fn});", f"cam{k}")
        total += one.volume
    assert rel(mesh.volume, total) < 1e-6, (mesh.volume, total)


@pytest.mark.render
def test_insert_clamp_in_a_cam_block(tmp_path):
    """The insert clamp [hole, screw_z] (scad/wave_generator.scad, _hd_wg_insert_block): a round block
    r = 9.25 mm, 8.98 mm high, with a 5.15 mm D-bore (flat 2.075 mm from the axis) and one square 4 mm
    hole along +x at mid-height from the flat out through the rim. One closed body of genus 2 (the
    bore and the hole into it), its volume the plan's (the block's 48-gon less the D-bore, shapely)
    times the height less the hole's 4 mm x its strip between the bore and the rim, and the hole's
    floor and roof flat at screw_z -+ 2 mm."""
    shapely = pytest.importorskip("shapely")
    from shapely.geometry import Polygon, box
    fn, r, h, d, flat, hole, zc = 48, 9.25, 8.98, 5.15, 2.075, 4.0, 4.49
    wg = ROOT / "scad" / "wave_generator.scad"
    mesh, _, _ = export(tmp_path, wg, f"hd_wave_generator_cam([for (i = [0:{fn - 1}]) {r} * [cos(360 * i / {fn}), "
                        f"sin(360 * i / {fn})]], {h}, {d}, bore_flat = {flat}, clamp = [{hole}, {zc}], $fn = {fn});",
                        "insert_clamp")
    check_closed(mesh, genus=2)
    O = Polygon(circle(r, fn))
    B = Polygon(circle(0.5 * d, fn)).intersection(box(-10, -10, flat, 10))
    plan = O.difference(B)
    strip = box(0, -0.5 * hole, 100, 0.5 * hole).intersection(plan).area
    want = plan.area * h - hole * strip
    assert rel(mesh.volume, want) < 2e-4, (mesh.volume, want)
    # the hole's floor and roof: faces normal to z at screw_z -+ hole / 2, inside the strip
    c = mesh.triangles_center
    for z, sign in ((zc - 0.5 * hole, 1.0), (zc + 0.5 * hole, -1.0)):
        f = (np.abs(c[:, 2] - z) < 1e-4) & (np.abs(mesh.face_normals[:, 2] - sign) < 1e-9)
        assert f.any() and np.abs(c[f, 1]).max() < 0.5 * hole and c[f, 0].min() > flat - 1e-6, z
