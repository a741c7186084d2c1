"""The wave generator's set-screw clamp, checked on the rendered STL (OpenSCAD 2021.01 + manifold3d).

For the four-roller (a boss among the pegs, its set screw in a heat-set insert pressed into the
boss's face) and the cosine cam (the clamp in the cam's own width, a nut in a slot) of
examples/demo.toml: the part is one closed manifold of genus 3 (the bore, the screw's hole and the
nut's slot; genus 2 with the insert: the bore and the insert's hole), its volume is the unclamped
part's (rendered with ``-D clamp=false``) plus the boss minus the voids computed with shapely from
the same polygons, and an M3 set screw (a cylinder along the hole's axis) and the nut (a
hexagonal prism standing on a corner in its slot) or the insert (a cylinder of its hole's
diameter, flush with the boss's face) fit in the voids without touching the part.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from generator.config.reader import load_config
from generator.outputs.scad import emit
from generator.foundation.layout import scad_file
from generator.kit.build import build_model
from conftest import one_type_per_hardware_kind

from mesh_util import _m3, solid
from openscad_util import render
from tool_guard import uses

ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]

trimesh = pytest.importorskip("trimesh")
shapely = pytest.importorskip("shapely")
from shapely.geometry import Polygon, box  # noqa: E402


def frag(r, fa=3.0, fs=0.3):
    return int(math.ceil(max(min(360.0 / fa, 2 * math.pi * r / fs), 5)))


def circle(r, c=(0.0, 0.0)):
    n = frag(r)
    return [(c[0] + r * math.cos(2 * math.pi * i / n), c[1] + r * math.sin(2 * math.pi * i / n)) for i in range(n)]


@pytest.fixture(scope="module", params=one_type_per_hardware_kind())   # the clamp is the hardware kind's
@uses("render")
def clamped(request, tmp_path_factory):
    kind = request.param
    extra = ["flexspline.width=21"] if kind == "dual-disk" else []
    model = build_model(load_config(ROOT / "examples" / "demo.toml", [f"wave_generator.type={kind}"] + extra))
    out = tmp_path_factory.mktemp(kind)
    emit(model, out)
    render(out / scad_file("wave_generator"), out / "wg.stl")
    render(out / scad_file("wave_generator"), out / "bare.stl", "clamp=false")
    return kind, model, trimesh.load(out / "wg.stl"), trimesh.load(out / "bare.stl")


@pytest.mark.mesh
def test_one_closed_manifold_of_genus_three(clamped):
    kind, model, mesh, bare = clamped
    m3 = _m3()
    man = solid(mesh)
    assert man.status() == m3.Error.NoError and mesh.is_watertight and mesh.is_winding_consistent
    cl = model.housing.clamp
    # bore + screw hole + nut slot; with an insert bore + the insert's hole
    assert man.genus() == (2 if cl.insert else 3), man.genus()
    assert solid(bare).genus() == 1               # the bare part: the bore only


def test_volume_is_the_bare_part_plus_boss_minus_the_voids(clamped):
    kind, model, mesh, bare = clamped
    cl, wp = model.housing.clamp, model.wave_parts
    hole = wp.input
    B = Polygon(circle(0.5 * hole.diameter)).intersection(box(-10, -10, hole.flat, 10))
    a, n = 0.5 * cl.hole, 0.5 * cl.nut_flats
    s0, s1 = cl.nut_offset, cl.nut_offset + cl.nut_width
    R = box(s0, -n, s1, n) if not cl.insert else Polygon()   # the insert's hole has no slot
    roof = cl.screw_z + cl.nut_flats / math.sqrt(3)
    floor = cl.screw_z - cl.nut_flats / math.sqrt(3)
    if cl.pocket:   # dual-disk: the slot (to its roof) and the key pocket (to the hole's top) open at z = 0
        p0 = s1 + (s0 - hole.flat)
        P = box(p0, -0.5 * cl.pocket[1], cl.pocket[0], 0.5 * cl.pocket[1])
        extra = 0.0
        strips = box(0, -a, s0, a).difference(B).area + box(s1, -a, p0, a).area
        voids = R.area * roof + P.area * (cl.screw_z + a) + 2 * a * strips
    else:
        if cl.boss:
            O = Polygon(circle(0.5 * cl.boss[0]))
            h = cl.boss[1]
            extra = h * O.difference(B).area
        else:
            O = Polygon(wp.profile)
            h = wp.width
            extra = 0.0
        strips = box(0, -a, 1000, a).intersection(O).difference(B).difference(R).area
        voids = R.area * (h - floor) + 2 * a * strips
    want = bare.volume + extra - voids
    assert mesh.volume == pytest.approx(want, rel=2e-4), (mesh.volume, want)
    assert voids > 0 and (not cl.boss or extra > 0)


@pytest.mark.mesh
def test_the_set_screw_and_the_nut_fit_in_their_voids(clamped):
    kind, model, mesh, bare = clamped
    m3 = _m3()
    cl, wp = model.housing.clamp, model.wave_parts
    z = (wp.plate if cl.boss else 0.0) + cl.screw_z
    part = solid(mesh)
    # z' (a solid's own axis) -> +x, its x -> y, its y -> z, then moved by t
    def along_x(m, t):
        return m.transform(np.array([[0.0, 0.0, 1.0, t[0]], [1.0, 0.0, 0.0, t[1]], [0.0, 1.0, 0.0, t[2]]]))

    # the M3 set screw (3 mm) from the D-flat outwards, its stock length, along +x at the screw's height
    screw = along_x(m3.Manifold.cylinder(float(cl.length), 1.5, -1.0, 48), (cl.reach, 0.0, z))
    assert screw.volume() > 30.0
    assert (part ^ screw).volume() < 1e-6
    # the nut: 5.5 mm across flats, 2.4 mm thick, flats against the slot's sides, a corner down,
    # centred on the screw's axis, 0.1 mm from the slot's inner face
    def nut(flats):
        r = flats / math.sqrt(3)
        hexagon = [(r * math.cos(math.radians(90 + 60 * i)), r * math.sin(math.radians(90 + 60 * i))) for i in range(6)]
        return along_x(m3.Manifold.extrude(m3.CrossSection([hexagon]), 2.4), (cl.nut_offset + 0.1, 0.0, z))

    if cl.insert:
        # the heat-set insert: a cylinder of its hole's diameter from its inner end to the boss's face
        lo, hi = cl.insert_span
        def insert(dia):
            return along_x(m3.Manifold.cylinder(hi - lo, 0.5 * dia, -1.0, 48), (lo, 0.0, z))
        assert (part ^ insert(cl.insert[0])).volume() < 1e-6
        # and it is the hole that holds it: one 0.4 mm larger (its knurl) melts into the part all round
        assert (part ^ insert(cl.insert[0] + 0.4)).volume() > 1.0
        # flush with the face: inside the boss's polygon, which it would leave 0.05 mm further out
        O = Polygon(circle(0.5 * cl.boss[0]))
        a = 0.5 * cl.insert[0]
        assert box(lo, -a, hi, a).within(O) and not box(lo, -a, hi + 0.05, a).within(O)
        # the set screw ends inside it, engaged 1.5 d or more
        assert lo <= cl.reach + cl.length <= hi and cl.engaged >= 1.5 * 3.0 - 1e-9 and lo > cl.reach
        return
    assert (part ^ nut(5.5)).volume() < 1e-6
    # and it is the slot that holds it: a nut 0.4 mm larger across flats than the slot hits the part
    assert (part ^ nut(cl.nut_flats + 0.4)).volume() > 1e-3


def test_the_motor_shaft_reaches_the_set_screw(clamped):
    """The screw's hole, found on the placed mesh (its floor: up-facing faces at the hole's bottom
    beside the bore), lies above the end of the NEMA 17's 24 mm shaft in the assembly."""
    kind, model, mesh, bare = clamped
    cl, hk = model.housing.clamp, model.housing
    P = model.placements["wave_generator"].matrix()
    z0 = (model.wave_parts.plate if cl.boss else 0.0) + cl.screw_z
    v = mesh.vertices[mesh.faces]
    c = v.mean(axis=1)
    up = mesh.face_normals[:, 2] > 0.999 if not P[2, 2] < 0 else mesh.face_normals[:, 2] < -0.999
    hole_floor = up & (np.abs(c[:, 2] - (z0 - 0.5 * cl.hole if not P[2, 2] < 0 else z0 + 0.5 * cl.hole)) < 1e-3) \
        & (c[:, 0] > 0) & (c[:, 0] < (cl.outside if cl.insert else cl.nut_offset)) & (np.abs(c[:, 1]) < 0.5 * cl.hole)
    assert hole_floor.any()
    placed = (P[:3, :3] @ c[hole_floor].T).T + P[:3, 3]
    lowest = placed[:, 2].min()
    assert lowest >= hk.shaft_tip_z + 0.5 - 1e-6, (lowest, hk.shaft_tip_z)
    assert placed[:, 2].max() <= hk.plate_z + hk.plate     # and below the motor's face


@pytest.mark.mesh
def test_the_clamps_walls_are_two_nozzle_widths(clamped):
    """Measured on the mesh's sections: along the line y = 0.3 mm beside the nut (a horizontal
    section) the walls from the slot to the bore's flat and to the outline (or the key pocket), and
    across the slot's closed end (an axial section at y = 0.3 mm) its floor or roof, each at least
    two nozzle widths (test_demo's axial sections leave the clamp's corner to this test)."""
    from shapely.geometry import LineString
    from mesh_util import polygons
    kind, model, mesh, bare = clamped
    cl, wp = model.housing.clamp, model.wave_parts
    need = 2 * model.gear_set["printing.nozzle"]
    man = solid(mesh)
    base = wp.plate if cl.boss else 0.0
    zc = base + cl.screw_z
    corner = cl.nut_flats / math.sqrt(3)
    mid = cl.nut_offset + 0.5 * cl.nut_width

    def pieces(geom, line):
        cut = geom.intersection(line)
        parts = getattr(cut, "geoms", [cut])
        return sorted((min(c.coords[0][k], c.coords[-1][k]), max(c.coords[0][k], c.coords[-1][k]))
                      for c in parts if c.length > 1e-9 for k in [0 if line.coords[0][1] == line.coords[1][1] else 1])

    def run_at(runs, x):
        return next(b - a for a, b in runs if a - 1e-9 <= x <= b + 1e-9)

    if cl.insert:
        # the insert's hole: measured on an axial section in the plane y = 0.3 mm at the insert's
        # middle, the boss's wall under and over it (the insert's knurl melts into them)
        lo, hi = cl.insert_span
        sec = polygons(man.translate([0.0, -0.3, 0.0]).rotate([90.0, 0.0, 0.0]).slice(0.0))
        flip = sec.bounds[1] < -1e-6
        runs = pieces(sec, LineString([(0.5 * (lo + hi), -500), (0.5 * (lo + hi), 500)]))
        runs = sorted((-b, -a) for a, b in runs) if flip else runs
        a = 0.5 * cl.hole
        under, over = run_at(runs, zc - a - 0.01), run_at(runs, zc + a + 0.01)
        print(f"\n{kind}: the insert's hole {cl.hole:g} mm at z {zc:g}: {under:.3f} mm of boss under it, {over:.3f} over it")
        # under it the boss stands on the plate (the section runs on into it), over it the boss's top
        assert under >= cl.screw_z - a - 1e-6 and over == pytest.approx(cl.boss[1] - cl.screw_z - a, abs=1e-6)
        assert min(under, over) >= need
        return
    # beside the nut, off the screw's hole (below it for the dual-disk, whose slot opens at z = 0)
    z = zc - 0.5 * (0.5 * cl.hole + corner) if cl.pocket else zc + 0.5 * (0.5 * cl.hole + corner)
    runs = pieces(polygons(man.slice(float(z))), LineString([(-200, 0.3), (200, 0.3)]))
    inner = run_at(runs, cl.nut_offset - 0.01)
    outer = run_at(runs, cl.nut_offset + cl.nut_width + 0.01)
    assert inner == pytest.approx(cl.nut_offset - cl.reach, abs=1e-6) and inner >= need
    assert outer >= need
    if cl.pocket:
        assert outer == pytest.approx(cl.nut_offset - cl.reach, abs=1e-6)      # the wall to the key pocket
    else:
        assert outer == pytest.approx(cl.outside - cl.nut_offset - cl.nut_width, abs=0.05)
    # the slot's closed end: an axial section in the plane y = 0.3 mm, cut along x = mid
    sec = polygons(man.translate([0.0, -0.3, 0.0]).rotate([90.0, 0.0, 0.0]).slice(0.0))
    flip = sec.bounds[1] < -1e-6            # the section's second coordinate is -z
    runs = pieces(sec, LineString([(mid, -500), (mid, 500)]))
    runs = sorted((-b, -a) for a, b in runs) if flip else runs
    if cl.pocket:
        end = run_at(runs, zc + corner + 0.01)      # the roof above the nut's upper corner
    else:
        end = run_at(runs, zc - corner - 0.01)      # the floor under the nut's lower corner
    assert end >= need, end


@pytest.mark.parametrize("sets, field", [
    (["wave_generator.type=cosine-cam", "flexspline.width=6.5"], "flexspline.width"),   # the nut's slot needs 6.58 mm
    (["printing.screw=M5"], "printing.screw"),                                            # a 5.4 mm hole in a 5.15 mm bore
])
def test_check_refuses_a_clamp_that_does_not_fit_with_one_line(capsys, tmp_path, sets, field):
    from cli_util import run_cli
    out = tmp_path / "out"
    code, _, err = run_cli(capsys, "check", str(ROOT / "examples" / "demo.toml"), *[a for s in sets for a in ("--set", s)])
    assert code == 2 and err.count("\n") == 1 and err.startswith(f"hdgear: error: {field}: "), err
    code, _, err = run_cli(capsys, "scad", str(ROOT / "examples" / "demo.toml"), "--out", str(out),
                           *[a for s in sets for a in ("--set", s)])
    assert code == 2 and err.startswith(f"hdgear: error: {field}: ") and not out.exists()


@pytest.mark.render
@pytest.mark.mesh
def test_a_cam_just_wide_enough_renders(tmp_path):
    """The other side of the limit: at 6.6 mm (> 2 x 5.7 / sqrt(3)) hdgear builds it and OpenSCAD renders it."""
    model = build_model(load_config(ROOT / "examples" / "demo.toml",
                                    ["wave_generator.type=cosine-cam", "flexspline.width=6.6"]))
    emit(model, tmp_path / "o")
    render(tmp_path / "o" / scad_file("wave_generator"), tmp_path / "wg.stl")
    assert solid(trimesh.load(tmp_path / "wg.stl")).genus() == 3


@pytest.mark.skipif(__import__("shutil").which("prusa-slicer") is None, reason="prusa-slicer is not installed")
@pytest.mark.slice
def test_the_clamped_part_slices_without_a_warning(clamped, tmp_path):
    """PrusaSlicer with profiles/rigid.ini, as `make slice` does (scripts/slice.sh fails on a warning):
    the square hole's roof is a short bridge, the slot and the pocket open upwards or onto the bed."""
    import subprocess
    kind, model, mesh, bare = clamped
    stl, out = tmp_path / "wg.stl", tmp_path / "wg.gcode"
    mesh.export(stl)
    proc = subprocess.run(["bash", str(ROOT / "scripts" / "slice.sh"), str(stl), str(out),
                           str(ROOT / "profiles" / "rigid.ini")], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0 and out.is_file(), proc.stdout + proc.stderr
