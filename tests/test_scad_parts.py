"""Tests of the part modules scad/flexspline.scad and scad/wave_generator.scad.

They run OpenSCAD itself (skipped when `openscad` is not on PATH):

* tests/scad/test_flexspline.scad and tests/scad/test_wave_generator.scad, the libraries'
  own unit checks (OpenSCAD asserts on the helper functions and the meshes);
* every module exports an STL (binary: OpenSCAD 2021.01's ASCII STL keeps 6 digits) with no
  WARNING/ERROR, and trimesh finds it closed: watertight, consistently wound, positive volume,
  the expected genus (Euler number), no degenerate triangles, and every flat face at the
  levels we know facing the right way (a folded triangulation would keep the volume but flip
  triangles);
* the volumes match an independent calculation from polygon areas (shapely for the toothed
  and offset outlines, the hulls and the lens; regular-polygon areas for the circles, whose
  point counts are read off the mesh);
* hd_flexspline_cup() with the paper's real 204-tooth outline (4488 points) exports in a
  second or so: the time and facet count are printed (run with -s), never asserted;
* bad inputs stop with an assert message that names the argument;
* every public item carries a complete openscad-docsgen block.

OpenSCAD 2021.01 writes assertion failures into its output and still exits 0, so the tests
read stdout, stderr and the .echo file and fail on any WARNING/ERROR/TRACE/DEPRECATED line.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")
shapely_geometry = pytest.importorskip("shapely.geometry")
Polygon = shapely_geometry.Polygon
MultiPoint = shapely_geometry.MultiPoint

ROOT = Path(__file__).resolve().parents[1]
FLEX = ROOT / "scad" / "flexspline.scad"
WAVE = ROOT / "scad" / "wave_generator.scad"

from openscad_util import OPENSCAD, problems, run  # noqa: E402

pytestmark = pytest.mark.skipif(OPENSCAD is None, reason="openscad is not on PATH")


# ------------------------------------------------------------------------------------------
# helpers


def run_openscad(scad: Path, out: Path, timeout: float = 120) -> tuple[str, float]:
    """Run ``openscad -o out scad`` (binary STL for .stl); assert exit 0; return (all text printed, seconds)."""
    code, text, dt = run(scad, out, timeout=timeout)
    assert code == 0, text
    return text, dt


def scad_list(a) -> str:
    """An [N, 2] array as an OpenSCAD list literal."""
    return "[" + ",".join(f"[{x:.10g},{y:.10g}]" for x, y in np.asarray(a, float)) + "]"


def export(tmp_path: Path, lib: Path, body: str, name: str = "part") -> tuple["trimesh.Trimesh", float, str]:
    """Export ``include <lib> body`` to a binary STL; fail on any warning; return (mesh, seconds, text)."""
    scad = tmp_path / f"{name}.scad"
    scad.write_text(f"include <{lib.as_posix()}>\n{body}\n")
    out = tmp_path / f"{name}.stl"
    text, dt = run_openscad(scad, out)
    assert not problems(text), text
    assert out.exists() and out.stat().st_size > 84, text
    return trimesh.load(str(out), force="mesh"), dt, text


def check_closed(mesh, genus: int | None = None):
    assert mesh.is_watertight, "mesh is not watertight"
    assert mesh.is_winding_consistent, "mesh winding is not consistent"
    assert mesh.volume > 0, f"volume {mesh.volume} (faces inward?)"
    assert mesh.body_count == 1
    assert float(mesh.area_faces.min()) > 1e-10, "degenerate triangles"
    if genus is not None:
        assert mesh.euler_number == 2 - 2 * genus, f"Euler number {mesh.euler_number}, genus {genus} expected"


def check_flat_faces(mesh, up=(), down=()):
    """Every triangle lying in z = level faces +z (levels in `up`) or -z (in `down`)."""
    v = mesh.vertices[mesh.faces]
    flat = np.ptp(v[:, :, 2], axis=1) < 1e-6
    nz = mesh.face_normals[:, 2]
    for levels, sign in ((up, 1.0), (down, -1.0)):
        for z in levels:
            sel = flat & np.isclose(v[:, 0, 2], z, atol=1e-5)
            assert sel.sum() > 0, f"no flat faces at z = {z}"
            assert np.all(nz[sel] * sign > 0.99), f"flat faces at z = {z} do not all face {'up' if sign > 0 else 'down'}"


def ring_count(mesh, z: float, r: float, center=(0.0, 0.0), tol: float = 2e-5) -> int:
    """Number of mesh vertices at height z on the circle of radius r about center (a polygon's point count)."""
    v = mesh.vertices
    d = np.hypot(v[:, 0] - center[0], v[:, 1] - center[1])
    return int(np.sum(np.isclose(v[:, 2], z, atol=tol) & np.isclose(d, r, atol=tol)))


def regular_area(r: float, n: int) -> float:
    return 0.5 * n * r * r * math.sin(2 * math.pi / n)


def circle(r: float, n: int, center=(0.0, 0.0)) -> np.ndarray:
    """OpenSCAD's circle(r, $fn = n): vertices at 360 i / n degrees from +x."""
    a = 2 * math.pi * np.arange(n) / n
    return np.stack([center[0] + r * np.cos(a), center[1] + r * np.sin(a)], -1)


def rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


# ------------------------------------------------------------------------------------------
# data


def tooth_outline(z: int = 30, rr: float = 20.0, rt: float = 21.5) -> np.ndarray:
    """The SCAD tests' trapezoidal z-tooth outline (5 points per tooth), counter-clockwise."""
    pts = []
    for i in range(z):
        for da, r in ((-4.5, rr), (-2, rt), (2, rt), (4.5, rr), (6, rr)):
            a = math.radians((i * 12 + da) * 30 / z)
            pts.append((r * math.cos(a), r * math.sin(a)))
    return np.array(pts)


@pytest.fixture(scope="session")
def paper():
    """The paper's gear set: undeformed and deformed (four-roller) tooth rings, 204 teeth."""
    from generator.config.reader import load_config
    from generator.geometry.outline import tooth_ring
    from generator.geometry.tooth_placement import place_teeth

    gs = load_config(ROOT / "examples" / "paper.toml")
    c0, c1 = gs.undeformed_curve(), gs.curve()
    round_ring = tooth_ring(c0, gs.tooth, place_teeth(c0, gs.z1), gs.wall_thickness, 8)
    deformed = tooth_ring(c1, gs.tooth, place_teeth(c1, gs.z1), gs.wall_thickness, 8)
    return dict(gs=gs, round=round_ring, deformed=deformed,
                inner_radius=float(np.hypot(*round_ring.inner.T).max()), root=float(gs.root_radius))


# ------------------------------------------------------------------------------------------
# independent volumes


def polar_angles(p: np.ndarray) -> np.ndarray:
    a = np.unwrap(np.arctan2(p[:, 1], p[:, 0]))
    return a


def cup_reference_volume(outline, ri, width, cl, wall, dia, hub_d, ht, bore, taper, fillet,
                         m, mh, fb, holes=None, kh=None) -> float:
    """Volume of hd_flexspline_cup() as the integral over z of its cross-section area.

    Area(z) = outer boundary - cavity + hub - bore - holes, every term a polygon area: the
    tooth ring and the taper from shapely polygons, the rings on the outline's rays (z >= zc)
    with the area factor sn = 0.5 sum sin(d theta), the regular M-gons below with
    sm = 0.5 M sin(2 pi / M), the band [zc - dz, zc] between them linear in z, the fillet a
    quarter circle of 8 segments, the bore, holes and hub edge regular polygons (counts given).
    Simpson's rule on each piece between breaks is exact for these piecewise quadratics.
    """
    rw, rh, rb = ri + wall, hub_d / 2, bore / 2
    zc, ztop, zf = cl - taper, cl + width, dia + fillet
    dz = min(0.25, (zc - zf) / 2)
    zb = zc - dz
    ang = polar_angles(outline)
    sn = 0.5 * float(np.sum(np.sin(np.diff(np.append(ang, ang[0] + 2 * math.pi)))))
    sm = 0.5 * m * math.sin(2 * math.pi / m)
    u = outline / np.hypot(outline[:, 0], outline[:, 1])[:, None]
    a_out = Polygon(outline).area
    a_cut = (regular_area(rb, fb) if rb > 0 else 0.0) + (holes[0] * regular_area(holes[1] / 2, kh) if holes else 0.0)
    t_arc = np.radians(-90 * np.arange(9) / 8)
    arc_r = ri - fillet + fillet * np.cos(t_arc)
    arc_z = zf + fillet * np.sin(t_arc)            # decreasing

    def outer(z):
        if z <= zb:
            return rw * rw * sm
        if z <= zc:
            return rw * rw * (sm + (sn - sm) * (z - zb) / dz)
        if z <= cl:
            t = (z - zc) / taper
            return Polygon((1 - t) * rw * u + t * outline).area
        return a_out

    def cavity(z):
        if z <= dia:
            return 0.0
        if z >= zc:
            return ri * ri * sn
        if z >= zb:
            return ri * ri * (sm + (sn - sm) * (z - zb) / dz)
        if z >= zf:
            return ri * ri * sm
        return sm * float(np.interp(z, arc_z[::-1], arc_r[::-1])) ** 2

    def area(z):
        return outer(z) - cavity(z) + (regular_area(rh, mh) if dia < z < ht else 0.0) - (a_cut if z < ht else 0.0)

    breaks = sorted(set([0.0, dia, ht, zb, zc, cl, ztop] + (list(arc_z) if fillet > 0 else [])))
    vol = 0.0
    for a, b in zip(breaks[:-1], breaks[1:]):
        e = 1e-9 * (b - a)
        vol += (b - a) / 6 * (area(a + e) + 4 * area(0.5 * (a + b)) + area(b - e))
    return vol


def ray_hits(poly: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Points where rays from the origin at angles `at` cross the star-shaped CCW polygon."""
    pa = polar_angles(poly)
    x = pa[0] + np.mod(at - pa[0], 2 * math.pi)
    i = np.clip(np.searchsorted(pa, x, side="right") - 1, 0, len(poly) - 1)
    p, q = poly[i], poly[(i + 1) % len(poly)]
    d = np.stack([np.cos(at), np.sin(at)], -1)
    e = q - p
    t = (d[:, 1] * p[:, 0] - d[:, 0] * p[:, 1]) / (d[:, 0] * e[:, 1] - d[:, 1] * e[:, 0])
    return p + t[:, None] * e


# ------------------------------------------------------------------------------------------
# the libraries' own SCAD unit tests


@pytest.mark.parametrize("name", ["test_flexspline", "test_wave_generator"])
@pytest.mark.render
def test_scad_unit_checks(tmp_path, name):
    text, _ = run_openscad(ROOT / "tests" / "scad" / f"{name}.scad", tmp_path / "t.echo")
    assert not problems(text), text
    assert f"{name}: all passed" in text, text


# ------------------------------------------------------------------------------------------
# flexspline


SMALL_CUPS = [
    # inner_radius, width, cup_length, cup_wall, diaphragm, hub_d, hub_t, bore, bolt_holes, fn, taper, fillet, genus
    (19, 6, 20, 1, 1.2, 16, 3, 5, (4, 2, 11), 24, 0.5, 1, 5),
    (18.5, 4, 12, 1.5, 1, 20, 2, 0, (3, 3), 20, 1.5, 2, 3),      # no bore, wall up to the root
    (19.5, 8, 30, 0.4, 0.8, 30, 4, 8, (12, 2, 20), 16, 3, 0.5, 13),
    (19, 6, 15, 1, 1, 12, 2, 4, None, 32, 0.5, 0, 1),
]


def cup_args(outline, ri, width, cl, wall, dia, hub_d, ht, bore, holes, fn, taper, fillet) -> str:
    bh = "undef" if holes is None else "[" + ", ".join(f"{h:.10g}" for h in holes) + "]"
    return (f"{scad_list(outline)}, inner_radius = {ri!r}, width = {width}, cup_length = {cl}, cup_wall = {wall}, "
            f"diaphragm = {dia}, hub_diameter = {hub_d}, hub_thickness = {ht}, bore = {bore}, "
            f"bolt_holes = {bh}, fn = {fn}, taper = {taper}, fillet = {fillet}")


def check_cup(mesh, outline, ri, width, cl, wall, dia, hub_d, ht, bore, holes, fn, taper, fillet, genus):
    check_closed(mesh, genus)
    check_flat_faces(mesh, up=(cl + width, ht, dia), down=(0.0,))
    z = mesh.vertices[:, 2]
    assert abs(z.min()) < 1e-6 and abs(z.max() - (cl + width)) < 1e-4
    # the polygon point counts, read off the mesh
    m = ring_count(mesh, 0.0, ri + wall)
    mh = ring_count(mesh, ht, hub_d / 2)
    fb = ring_count(mesh, 0.0, bore / 2) if bore > 0 else 1
    kh = None
    if holes:
        rc = (holes[2] if len(holes) > 2 else (bore + hub_d) / 2) / 2   # circle_diameter default (bore + hub_d) / 2
        kh = ring_count(mesh, 0.0, holes[1] / 2, center=(rc, 0.0))
        assert kh == fn
    assert m == min(len(outline), 720) and mh >= fn and (bore == 0 or fb == fn), (m, mh, fb)
    ref = cup_reference_volume(outline, ri, width, cl, wall, dia, hub_d, ht, bore, taper, fillet, m, mh, fb,
                               holes, kh)
    assert rel(mesh.volume, ref) < 1e-4, (mesh.volume, ref)
    return ref


@pytest.mark.parametrize("case", SMALL_CUPS, ids=lambda c: f"ri{c[0]}-holes{c[8] and c[8][0]}-bore{c[7]}")
@pytest.mark.render
def test_flexspline_cup_small(tmp_path, case):
    out = tooth_outline()
    *args, genus = case
    mesh, _, _ = export(tmp_path, FLEX, f"hd_flexspline_cup({cup_args(out, *args)});")
    check_cup(mesh, out, *args, genus)


@pytest.mark.render
def test_flexspline_cup_paper(tmp_path, paper):
    """The paper's undeformed 204-tooth ring (4488 outline points) as a printable cup."""
    out = paper["round"].outer
    args = (paper["inner_radius"], 20, 60, 0.8, 1.5, 50, 5, 20, (8, 4, 36), 48, 0.5, 1.5)
    assert args[0] + args[3] <= paper["root"]
    mesh, dt, _ = export(tmp_path, FLEX, f"hd_flexspline_cup({cup_args(out, *args)});", "paper_cup")
    ref = check_cup(mesh, out, *args, genus=9)
    print(f"\nflexspline_cup, paper (N = {len(out)}): {dt:.2f} s, {len(mesh.faces)} facets, "
          f"volume {mesh.volume:.1f} mm^3 (reference {ref:.1f}, rel {rel(mesh.volume, ref):.1e})")


@pytest.mark.render
def test_flexspline_ring(tmp_path, paper):
    for name, outer, inner in (("small", tooth_outline(), circle(19, 120)),
                               ("paper_deformed", paper["deformed"].outer, paper["deformed"].inner)):
        mesh, dt, _ = export(tmp_path, FLEX, f"hd_flexspline_ring({scad_list(outer)}, {scad_list(inner)}, width = 7);",
                             name)
        check_closed(mesh, genus=1)
        check_flat_faces(mesh, up=(7.0,), down=(0.0,))
        ref = 7 * Polygon(outer, [inner]).area
        assert rel(mesh.volume, ref) < 1e-5, (name, mesh.volume, ref)
        print(f"\nflexspline_ring, {name} (N = {len(outer)}): {dt:.2f} s, {len(mesh.faces)} facets")


def loft_body(outline, inner, round_outline, round_inner, width, cl, dia, bore=0, fn=None) -> str:
    extra = f", bore = {bore}" + (f", fn = {fn}" if fn else "")
    return (f"hd_flexspline_loft({scad_list(outline)}, {scad_list(inner)}, {scad_list(round_outline)}, "
            f"{scad_list(round_inner)}, width = {width}, cup_length = {cl}, diaphragm = {dia}{extra});")


@pytest.mark.render
def test_flexspline_loft_round_is_a_plain_cup(tmp_path, paper):
    """Undeformed input: teeth + taper + wall + diaphragm, each from polygon areas."""
    r = paper["round"]
    out, inner = r.outer, r.inner
    width, cl, dia, taper = 20, 60, 1.5, 0.5
    mesh, _, _ = export(tmp_path, FLEX, loft_body(out, inner, out, inner, width, cl, dia), "loft_round")
    check_closed(mesh, genus=0)
    check_flat_faces(mesh, up=(cl + width, dia), down=(0.0,))
    at = polar_angles(out)
    rin = ray_hits(inner, at)
    rn = np.hypot(rin[:, 0], rin[:, 1])
    wall = np.hypot(out[:, 0], out[:, 1]).min() - np.hypot(inner[:, 0], inner[:, 1]).max()
    rwall = rin * (np.minimum(rn + wall, np.hypot(out[:, 0], out[:, 1])) / rn)[:, None]
    a_in, a_w, a_out = Polygon(rin).area, Polygon(rwall).area, Polygon(out).area
    a_mid = Polygon(0.5 * (rwall + out)).area
    ref = (width * (a_out - a_in) + taper / 6 * ((a_w - a_in) + 4 * (a_mid - a_in) + (a_out - a_in))
           + (cl - taper - dia) * (a_w - a_in) + dia * a_w)
    assert rel(mesh.volume, ref) < 1e-4, (mesh.volume, ref)


@pytest.mark.render
def test_flexspline_loft_deformed(tmp_path, paper):
    d, r = paper["deformed"], paper["round"]
    for bore in (0, 20):
        mesh, dt, _ = export(tmp_path, FLEX, loft_body(d.outer, d.inner, r.outer, r.inner, 20, 60, 1.5, bore, 48),
                             f"loft_{bore}")
        check_closed(mesh, genus=1 if bore else 0)
        check_flat_faces(mesh, up=(80.0, 1.5), down=(0.0,))
        # the tooth ring at the top is the deformed ring itself
        top = Polygon(d.outer, [d.inner]).area
        v = mesh.vertices
        assert np.isclose(v[:, 2].max(), 80.0)
        assert mesh.volume > 20 * top
        print(f"\nflexspline_loft, paper deformed, bore {bore}: {dt:.2f} s, {len(mesh.faces)} facets")


# ------------------------------------------------------------------------------------------
# wave generators


def d_bore(bore: float, flat: float | None, fn: int) -> Polygon:
    c = Polygon(circle(bore / 2, fn))
    if flat is None:
        return c
    return c.intersection(Polygon([(-bore, -bore), (flat, -bore), (flat, bore), (-bore, bore)]))


@pytest.mark.render
def test_wave_generator_cam(tmp_path):
    ell = np.array([[20.6 * math.cos(a), 19.4 * math.sin(a)] for a in np.radians(np.arange(0, 360, 2))])
    cos_cam = np.array([(20 + 0.6 * math.cos(2 * a)) * np.array([math.cos(a), math.sin(a)])
                        for a in np.radians(np.arange(0, 360, 2))])
    hexagon = Polygon([(6 / math.sqrt(3) * math.cos(math.radians(30 + 60 * i)),
                        6 / math.sqrt(3) * math.sin(math.radians(30 + 60 * i))) for i in range(6)])
    cases = [
        ("d_bore", ell, "bore = 5, bore_flat = 2", d_bore(5, 2, 48), 0.0),
        ("hex", cos_cam, "bore = 0, hex = 6", hexagon, 0.0),
        ("gap", cos_cam, "bore = 5, gap = 0.3", d_bore(5, None, 48), 0.3),
    ]
    for name, prof, arg, hole, gap in cases:
        mesh, dt, _ = export(tmp_path, WAVE, f"hd_wave_generator_cam({scad_list(prof)}, width = 8, {arg}, $fn = 48);", name)
        check_closed(mesh, genus=1)
        check_flat_faces(mesh, up=(8.0,), down=(0.0,))
        body = Polygon(prof)
        if gap:
            body = body.buffer(-gap, join_style=2, mitre_limit=10)
        ref = 8 * body.difference(hole).area
        assert rel(mesh.volume, ref) < 1e-5, (name, mesh.volume, ref)


ROLLER_CENTERS = [(69.6 * math.cos(math.radians(a)), 69.6 * math.sin(math.radians(a))) for a in (30, -30, 150, 210)]


def roller_body(axle: str) -> str:
    cs = scad_list(ROLLER_CENTERS)
    return (f"hd_wave_generator_rollers({cs}, roller_diameter = 22, roller_width = 7, axle_diameter = 8, "
            f"plate_width = 4, hub_diameter = 30, bore = 8, bore_flat = 3.5, axle = \"{axle}\", $fn = 64);")


def roller_plate(holes: bool) -> Polygon:
    pts = np.concatenate([circle(15, 64)] + [circle(7.5, 64, c) for c in ROLLER_CENTERS])   # boss (8 + 22) / 2
    plate = MultiPoint([tuple(p) for p in pts]).convex_hull.difference(d_bore(8, 3.5, 64))
    if holes:
        for c in ROLLER_CENTERS:
            plate = plate.difference(Polygon(circle(4, 64, c)))
    return plate


@pytest.mark.render
def test_wave_generator_rollers_holes(tmp_path):
    mesh, dt, _ = export(tmp_path, WAVE, roller_body("hole"), "rollers_hole")
    check_closed(mesh, genus=5)
    check_flat_faces(mesh, up=(4.0,), down=(0.0,))
    ref = 4 * roller_plate(True).area
    assert rel(mesh.volume, ref) < 1e-5, (mesh.volume, ref)
    print(f"\nwave_generator_rollers, holes: {dt:.2f} s, {len(mesh.faces)} facets")


@pytest.mark.render
def test_wave_generator_rollers_pegs(tmp_path):
    mesh, dt, _ = export(tmp_path, WAVE, roller_body("peg"), "rollers_peg")
    check_closed(mesh, genus=1)
    # pegs: rotate_extrude of the (r, z) profile with 64 segments, sunk from z = 2 into the plate
    sd, ad, top, z0 = 8 + 14 / 4, 8.0, 11.5 - 2, 2.0
    ch = min(0.4, ad / 8, 7 / 4)
    prof = Polygon([(0, 0), (sd / 2, 0), (sd / 2, 4.5 - z0), (ad / 2, 4.5 - z0), (ad / 2, top - ch),
                    (ad / 2 - ch, top), (0, top)])
    # volume of a 64-segment revolution: 64 sin(2 pi / 64) * int r dA
    xs, ys = np.asarray(prof.exterior.coords).T
    first_moment = abs(np.sum((xs[:-1] + xs[1:]) * (xs[:-1] * ys[1:] - xs[1:] * ys[:-1]))) / 6
    peg = 64 * math.sin(2 * math.pi / 64) * first_moment
    overlap = regular_area(sd / 2, 64) * (4 - z0)
    ref = 4 * roller_plate(False).area + 4 * (peg - overlap)
    assert rel(mesh.volume, ref) < 1e-5, (mesh.volume, ref)
    zmax = mesh.vertices[:, 2].max()
    assert np.isclose(zmax, 11.5), zmax
    print(f"\nwave_generator_rollers, pegs: {dt:.2f} s, {len(mesh.faces)} facets")


@pytest.mark.parametrize("gap", [1.0, 0.0])
@pytest.mark.render
def test_wave_generator_disks(tmp_path, gap):
    e, dd, dw, jd, bore, flat, fn = 1.0, 42.0, 7.0, 30.0, 8.0, 3.5, 96
    mesh, dt, _ = export(tmp_path, WAVE, f"hd_wave_generator_disks([[{e}, 0], [{-e}, 0]], disk_diameter = {dd}, "
                         f"disk_width = {dw}, journal_diameter = {jd}, bore = {bore}, bore_flat = {flat}, "
                         f"gap = {gap}, $fn = {fn});", "disks")
    check_closed(mesh, genus=1)
    check_flat_faces(mesh, up=(2 * dw + gap,), down=(0.0,))
    hole = d_bore(bore, flat, fn)
    j0, j1 = Polygon(circle(jd / 2, fn, (e, 0))), Polygon(circle(jd / 2, fn, (-e, 0)))
    cl = (dd - jd) / 10
    lens = Polygon(circle(jd / 2 + cl, fn, (e, 0))).intersection(Polygon(circle(jd / 2 + cl, fn, (-e, 0))))
    if gap > 0:   # journal 0, the spacer (the lens), journal 1
        slabs = [(dw, j0), (gap, lens), (dw, j1)]
    else:
        slabs = [(dw, j0), (dw, j1)]
    ref = sum(h * p.difference(hole).area for h, p in slabs)
    assert rel(mesh.volume, ref) < 1e-4, (mesh.volume, ref)
    print(f"\nwave_generator_disks, gap {gap}: {dt:.2f} s, {len(mesh.faces)} facets")


@pytest.mark.render
def test_wave_generator_defaults_of_the_templates(tmp_path):
    """The generated SCAD may leave axle/hub/journal diameters to the defaults."""
    cs = scad_list(ROLLER_CENTERS)
    mesh, _, _ = export(tmp_path, WAVE, f"hd_wave_generator_rollers({cs}, roller_diameter = 22, roller_width = 7, "
                        "plate_width = 4, bore = 8, bore_flat = 3.2, $fn = 32);", "rollers_default")
    check_closed(mesh, genus=1)
    mesh, _, _ = export(tmp_path, WAVE, "hd_wave_generator_disks([[1, 0], [-1, 0]], disk_diameter = 42, "
                        "disk_width = 7, bore = 8, bore_flat = 3.2, $fn = 48);", "disks_default")
    check_closed(mesh, genus=1)


# ------------------------------------------------------------------------------------------
# bad inputs: the assert names the argument


OUT_SMALL = scad_list(tooth_outline())
CIRCLE_SMALL = scad_list(circle(19, 120))
GOOD_CUP = dict(inner_radius=19, width=6, cup_length=20, cup_wall=1, diaphragm=1.2, hub_diameter=16,
                hub_thickness=3, bore=5)


def cup_call(**kw) -> str:
    a = {**GOOD_CUP, **kw}
    return f"hd_flexspline_cup({OUT_SMALL}, " + ", ".join(f"{k} = {v}" for k, v in a.items()) + ");"


BAD = [
    (FLEX, cup_call(cup_wall=1.5), "inner_radius + cup_wall must be <= the smallest outline radius"),
    (FLEX, cup_call(width=0), "width must be a number > 0"),
    (FLEX, cup_call(hub_thickness=1), "hub_thickness must be a number > diaphragm"),
    (FLEX, cup_call(hub_diameter=40), "hub_diameter must be a number > bore"),
    (FLEX, cup_call(taper=30), "taper must be a number > 0"),
    (FLEX, cup_call(bolt_holes="[4, 3, 6]"), "bolt_holes circle_diameter must put the holes between"),
    (FLEX, cup_call(bolt_holes="[12, 4]"), "bolt_holes diameter must be < circle_diameter * sin(180 / count)"),
    (FLEX, f"hd_flexspline_cup([for (p = {OUT_SMALL}) [p[0], -p[1]]], 19, 6, 20, 1, 1.2, 16, 3, 5);",
     "outline must be counter-clockwise and star-shaped"),
    (FLEX, f"hd_flexspline_ring({OUT_SMALL}, {CIRCLE_SMALL}, width = -1);", "hd_flexspline_ring(): width must be"),
    (FLEX, f"hd_flexspline_loft({OUT_SMALL}, {CIRCLE_SMALL}, {scad_list(tooth_outline(24))}, {CIRCLE_SMALL}, 6, 20, 1);",
     "round_outline must have as many points as outline"),
    (WAVE, "hd_wave_generator_cam([[-5, -5], [5, -5], [5, 5], [-5, 5]], width = 3, bore = 12);",
     "the bore must lie inside the profile"),
    (WAVE, "hd_wave_generator_cam([[-5, -5], [5, -5], [5, 5], [-5, 5]], width = 3, bore = 4, bore_flat = 2.5);",
     "bore_flat must be undef or a number > 0 and < bore / 2"),
    (WAVE, "hd_wave_generator_cam([[-5, -5], [5, -5], [5, 5], [-5, 5]], width = 3, bore = 4, hex = 3);",
     "give either bore or hex"),
    (WAVE, "hd_wave_generator_rollers([[10, 0], [-10, 0], [0, 10]], 22, 7, 8, 4, 30, 8);", "the rollers overlap"),
    (WAVE, "hd_wave_generator_rollers([[40, 0]], 22, 7, 30, 4, 30, 8);", "roller_diameter must be a number > axle_diameter"),
    (WAVE, "hd_wave_generator_disks([[1, 0]], 42, 7, 30, 8);", "centers must be a list of exactly two"),
    (WAVE, "hd_wave_generator_disks([[5, 0], [-5, 0]], 42, 7, 12, 8);", "journal_diameter must be a number > 2 |center| + bore"),
]


@pytest.mark.parametrize("lib, body, message", BAD, ids=[m for _, _, m in BAD])
@pytest.mark.render
def test_bad_input_stops_with_message(tmp_path, lib, body, message):
    scad = tmp_path / "bad.scad"
    scad.write_text(f"include <{lib.as_posix()}>\n{body}\n")
    text, _ = run_openscad(scad, tmp_path / "bad.echo")
    assert "ERROR: Assertion" in text, text
    assert message in text, text
    assert not [ln for ln in text.splitlines() if ln.startswith("WARNING:")], text


# (The docsgen blocks of flexspline.scad and wave_generator.scad are checked in test_scad_library.py.)


# ------------------------------------------------------------------------------------------
# the printed kit's small parts: the spacer (wave_generator.scad)


@pytest.mark.parametrize("chamfer", [0.0, 0.4])
@pytest.mark.render
def test_wave_generator_spacer(tmp_path, chamfer):
    fn, OD, ID, L = 64, 14.0, 6.15, 40.0
    mesh, _, _ = export(tmp_path, WAVE, f"hd_wave_generator_spacer({OD}, {ID}, {L}, chamfer = {chamfer}, $fn = {fn});",
                        "spacer")
    check_closed(mesh, genus=1)
    check_flat_faces(mesh, up=(L,), down=(0.0,))
    # a revolution of the (r, z) section with fn segments: fn sin(2 pi / fn) / 2 * int r^2 dz ... by Pappus on the polygon
    prof = Polygon([(ID / 2, 0), (OD / 2 - chamfer, 0), (OD / 2, chamfer), (OD / 2, L - chamfer), (OD / 2 - chamfer, L),
                    (ID / 2, L)]) if chamfer else Polygon([(ID / 2, 0), (OD / 2, 0), (OD / 2, L), (ID / 2, L)])
    xs, ys = np.asarray(prof.exterior.coords).T
    first_moment = abs(np.sum((xs[:-1] + xs[1:]) * (xs[:-1] * ys[1:] - xs[1:] * ys[:-1]))) / 6
    ref = fn * math.sin(2 * math.pi / fn) * first_moment
    assert rel(mesh.volume, ref) < 1e-5, (mesh.volume, ref)


@pytest.mark.render
def test_wave_generator_spacer_on_a_bolted_foot(tmp_path):
    """The spacer on its foot (issue 17 item 3): one closed polyhedron with a handle per foot hole, flat
    faces up at the foot's top and the tube's end, down on the bed; its volume the (r, z) section's by
    Pappus on the fn-gon, less the holes' fn-gons through the foot; each hole where `holes` puts it
    (the section half way up the foot: the bore, and one hole per bolt centred on the circle)."""
    fn, OD, ID, L, F, t, c = 64, 14.0, 6.15, 40.0, 31.0, 3.0, 0.4
    count, hole, circle = 6, 3.4, 22.5
    mesh, _, _ = export(tmp_path, WAVE, f"hd_wave_generator_spacer({OD}, {ID}, {L}, chamfer = {c}, foot = [{F}, {t}], "
                        f"holes = [{count}, {hole}, {circle}], $fn = {fn});", "spacer_foot")
    check_closed(mesh, genus=1 + count)
    check_flat_faces(mesh, up=(t, L), down=(0.0,))
    prof = Polygon([(ID / 2, 0), (F / 2 - c, 0), (F / 2, c), (F / 2, t), (OD / 2, t), (OD / 2, L - c), (OD / 2 - c, L),
                    (ID / 2, L)])
    xs, ys = np.asarray(prof.exterior.coords).T
    first_moment = abs(np.sum((xs[:-1] + xs[1:]) * (xs[:-1] * ys[1:] - xs[1:] * ys[:-1]))) / 6
    holes = count * 0.5 * fn * (hole / 2) ** 2 * math.sin(2 * math.pi / fn) * t
    ref = fn * math.sin(2 * math.pi / fn) * first_moment - holes
    assert rel(mesh.volume, ref) < 1e-5, (mesh.volume, ref)
    # each hole: fn vertices on the bed and fn at the foot's top, all hole / 2 from its centre on the circle
    v = np.asarray(mesh.vertices)
    for i in range(count):
        a = math.radians(360.0 * i / count)
        d = np.hypot(v[:, 0] - 0.5 * circle * math.cos(a), v[:, 1] - 0.5 * circle * math.sin(a))
        near = v[d < hole / 2 + 0.05]
        assert len(near) == 2 * fn and np.allclose(d[d < hole / 2 + 0.05], hole / 2, atol=1e-4), i
        assert sorted(set(np.round(near[:, 2], 4))) == [0.0, t]


KIT_BAD = [
    (FLEX, "hd_flexspline_cup(" + OUT_SMALL + ", 19, 6, 20, 1, 1.2, 16, 3, 5, bolt_holes = [3, 100]);",
     "do not fit in the hub, whose ring between the bore and the hub edge is only 5.5 mm wide"),
    (WAVE, "hd_wave_generator_spacer(6, 8, 10);", "outside must be a number > inside"),
    (WAVE, "hd_wave_generator_spacer(14, 6, 10, chamfer = 5);", "chamfer must be"),
    (WAVE, "hd_wave_generator_spacer(14, 6, 10, foot = [12, 3]);", "foot must be undef or [diameter, thickness]"),
    (WAVE, "hd_wave_generator_spacer(14, 6, 10, chamfer = 0.4, foot = [31, 3], holes = [6, 3.4, 30]);",
     "holes must be undef, or with a foot"),
    (WAVE, "hd_wave_generator_rollers([[30, 0], [-30, 0]], 22, 7, 8, 4, 12, 0, hex = 5, bore_flat = 1);",
     "bore_flat applies to a bore"),
]


@pytest.mark.parametrize("lib, body, message", KIT_BAD, ids=[m for _, _, m in KIT_BAD])
@pytest.mark.render
def test_kit_bad_input_stops_with_message(tmp_path, lib, body, message):
    test_bad_input_stops_with_message(tmp_path, lib, body, message)


@pytest.mark.render
def test_rollers_and_disks_take_a_hex_socket(tmp_path):
    cs = scad_list(ROLLER_CENTERS)
    mesh, _, _ = export(tmp_path, WAVE, f"hd_wave_generator_rollers({cs}, roller_diameter = 22, roller_width = 7, "
                        "axle_diameter = 7.95, plate_width = 4, bore = 0, hex = 5.15, $fn = 32);", "rollers_hex")
    check_closed(mesh, genus=1)
    plate_hole = [p for p in mesh.vertices if abs(p[2]) < 1e-6 and np.hypot(p[0], p[1]) < 3.5]
    assert len(plate_hole) == 6                                    # the hexagon's corners at the bottom
    assert np.allclose(np.hypot(*np.array(plate_hole)[:, :2].T), 5.15 / math.sqrt(3), atol=1e-4)
    mesh, _, _ = export(tmp_path, WAVE, "hd_wave_generator_disks([[3.5, 0], [-3.5, 0]], disk_diameter = 90, "
                        "disk_width = 10, journal_diameter = 69.95, bore = 0, hex = 5.15, $fn = 96);", "disks_hex")
    check_closed(mesh, genus=1)
