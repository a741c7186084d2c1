"""Where every part of the kit sits in the assembled drive, as data, and the bought parts' models.

:func:`placements` lists, for a wave generator angle (the phase), every printed part and every
bought part that has a shape worth checking, each as ``{"name", "item", "kind", "file",
"matrix", "on_axis"}``:

* ``file`` is a mesh relative to the output folder: a printed part's STL (as ``make`` renders it,
  in print orientation) or a bought part's simple model that ``hdgear scad`` writes under
  ``hardware/`` (:func:`hardware_files`);
* ``matrix`` is the 4 x 4 row-major transform from that file's frame to the assembled frame
  (z = the gear axis, z = 0 the flexspline cup's bottom, as generator.kit.model.part_placements):
  the print orientation's flip and lift (:class:`generator.kit.model.Placement3D`), then a turn about
  z: the phase for what turns with the wave generator, ``-phase / ratio`` for what turns with the
  output (the circular spline stands), as ``assembly.scad`` animates them;
* ``on_axis`` is true for the bodies of revolution about the gear axis (holes, teeth and nut
  pockets aside): their file has its own axis on z through the origin, and the matrix keeps that
  axis on the gear axis.

The flexspline's entry is the **printed cup, undeformed** (``flexspline.stl``, what the maker
prints and bolts to the output hub). In the drive the wave generator deforms its tooth ring
radially by w(theta - phase), up to w0; no rigid transform of one file can show that (the teeth
also slide along the deformed curve as the phase changes), so the matrix is exact for the cup's
hub and diaphragm and says where the cup's axis and bolt holes are. The deformed state is
``assembly.scad``'s (``hd_flexspline_loft``), rendered at the phase; the tests check the
assembly with it (tests/test_placements.py).

Every fastener is placed (generator.kit.parts.hardware.fasteners: where each sits, what its head
bears on, what holds its thread and how far, its key and its guide step): the circular spline's
screws and the ledge's heat-set inserts, the cup's hub bolts and their nuts, the NEMA 17's
screws, the mounting screws, the load face's inserts, the torque arm's screws (with
``kit.measuring``), the clamp's set screw and its nut, and the rollers' screws and washers;
tests/test_placements.py checks each on the placed meshes (seated, thread engaged, clear of what
turns against it, reachable by its key). Not placed: the hand crank's hex key, and the BOM's
tools (grease among them) and electronics, which are not in the drive.

The hardware models are closed triangle meshes made here (numpy, binary STL, the same bytes on
every run): a bearing is a ring of its bore, outside diameter and width (generator.foundation.catalogue); the
NEMA 17 is its square body with the pilot boss (generator.kit.housing.NEMA17), and its D-shafts (the
front one into the wave generator, the dual-shaft motor's rear one under the knob) separate models
because the shafts turn with the wave generator while the body stands; a socket
head cap screw is its head and its shank at the nominal d, a set screw its shank; a nut (a
hexagonal prism) and a heat-set insert (a ring, inside the printed hole's 24-gon) have the
thread's minor diameter D1 = d - 1.0825 P as their bore, so that a screw overlaps its nut or
insert by its thread alone, pi / 4 (d^2 - D1^2) per mm engaged (a printed pilot, by
pi / 4 (d^2 - p^2); the motor's tapped holes are not modelled: pi / 4 d^2): the designed overlap is
explicit, and the thread's length is measured from it. Every
circle is a polygon with at most SAGITTA between it and the true circle, drawn inside the
material's nominal envelope: outer circles inscribed, holes circumscribed, so a model never
reaches beyond the real part's surface.
"""

from __future__ import annotations

import math
import struct

import numpy as np

from generator.foundation.catalogue import SCREWS
from generator.foundation.layout import hardware_file
from generator.kit.housing import INSERT, NEMA17
from generator.kit.parts import Kind, parts
from generator.kit.parts.hardware import fasteners, input_parts, minor_diameter

#: Body length of the NEMA 17 model [mm]: the common 40 mm size (34 to 48 mm are sold).
MOTOR_LENGTH = NEMA17["body_length"]
#: Shaft length from the mounting face [mm]: NEMA 17 motors have 24 mm (the boss's 2 mm included).
SHAFT_LENGTH = 24.0
#: Largest distance between a model's polygon and the circle it stands for [mm].
SAGITTA = 0.005


# --- meshes ------------------------------------------------------------------------------------
def segments(radius: float, sagitta: float = SAGITTA) -> int:
    """Sides of a regular polygon whose edges stay within `sagitta` of a circle of `radius` [mm].

    An edge of a polygon of n sides on a circle of radius r is r (1 - cos(pi / n)) from it at
    its middle: n = ceil(pi / acos(1 - s / r)), rounded up to a multiple of 4 (the model is then
    symmetric about x and y), at least 16.
    """
    n = math.ceil(math.pi / math.acos(1.0 - min(sagitta / radius, 1.0)))
    return max(16, 4 * math.ceil(n / 4))


def circle_loop(radius: float, n: int, outside: bool = False) -> np.ndarray:
    """n points counter-clockwise from +x on a circle (``outside``: the polygon around it) [mm]."""
    a = 2 * math.pi * np.arange(n) / n
    r = radius / math.cos(math.pi / n) if outside else radius
    return np.stack([r * np.cos(a), r * np.sin(a)], -1)


def d_loop(radius: float, flat: float, n: int) -> np.ndarray:
    """A D-shaft's section: the circle of `radius` with x <= `flat` (a flat on +x), counter-clockwise."""
    alpha = math.acos(flat / radius)
    k = max(4, math.ceil(n * (1 - alpha / math.pi)))
    a = alpha + (2 * math.pi - 2 * alpha) * np.arange(k + 1) / k
    return np.stack([radius * np.cos(a), radius * np.sin(a)], -1)


def extrude(outer: np.ndarray, z0: float, z1: float, hole: np.ndarray | None = None):
    """A prism from z0 to z1 over a star-shaped counter-clockwise loop, optionally with a hole of as
    many points (also counter-clockwise). Returns (vertices (n, 3), triangles (m, 3)), the
    triangles counter-clockwise seen from outside."""
    k = len(outer)
    if hole is not None and len(hole) != k:
        raise ValueError("the hole needs as many points as the outline")
    inner = hole if hole is not None else np.zeros((1, 2))   # no hole: the caps are fans round the centre
    m = len(inner)
    v = np.concatenate([np.c_[outer, np.full(k, z0)], np.c_[outer, np.full(k, z1)],
                        np.c_[inner, np.full(m, z0)], np.c_[inner, np.full(m, z1)]])
    i = np.arange(k)
    j = (i + 1) % k
    ob, obj, ot, otj = i, j, k + i, k + j                    # outline: bottom and top, this point and the next
    f = [np.stack([ob, obj, otj], 1), np.stack([ob, otj, ot], 1)]          # outside wall
    if hole is None:
        cb, ct = np.full(k, 2 * k), np.full(k, 2 * k + 1)
        f += [np.stack([ct, ot, otj], 1), np.stack([cb, obj, ob], 1)]
    else:
        ib, ibj, it, itj = 2 * k + i, 2 * k + j, 3 * k + i, 3 * k + j
        f += [np.stack([ib, itj, ibj], 1), np.stack([ib, it, itj], 1),     # the hole's wall, facing the axis
              np.stack([ot, otj, itj], 1), np.stack([ot, itj, it], 1),     # top
              np.stack([ob, ibj, obj], 1), np.stack([ob, ib, ibj], 1)]     # bottom
    return v, np.concatenate(f)


def join(*meshes):
    """Several closed meshes as one (separate shells)."""
    vs, fs, n = [], [], 0
    for v, f in meshes:
        vs.append(v)
        fs.append(f + n)
        n += len(v)
    return np.concatenate(vs), np.concatenate(fs)


def stl_bytes(mesh, name: str) -> bytes:
    """A binary STL of the mesh: an 80-byte header naming it, then each triangle's unit normal and
    corners as little-endian float32 (the same bytes for the same mesh)."""
    v, f = mesh
    tri = np.asarray(v, float)[np.asarray(f)]
    nrm = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    rec = np.zeros(len(tri), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]))
    rec["n"], rec["v"] = nrm, tri
    header = f"hdgear hardware model: {name}".encode("ascii")[:80].ljust(80, b" ")
    return header + struct.pack("<I", len(tri)) + rec.tobytes()


def bearing_mesh(bore: float, outside: float, width: float):
    """A ball bearing as a ring, z from 0 to its width, its axis on z [mm]."""
    n = segments(0.5 * outside)
    return extrude(circle_loop(0.5 * outside, n), 0.0, width, circle_loop(0.5 * bore, n, outside=True))


def motor_body_mesh():
    """A NEMA 17's body and pilot boss: the mounting face at z = 0, the body above, the boss below
    (2 mm, around the shaft's hole); the shaft's axis is z [mm]."""
    half = 0.5 * NEMA17["body"]
    square = np.array([[half, -half], [half, half], [-half, half], [-half, -half]])
    body = extrude(square, 0.0, MOTOR_LENGTH)
    n = segments(0.5 * NEMA17["pilot"])
    boss = extrude(circle_loop(0.5 * NEMA17["pilot"], n), -NEMA17["pilot_height"], 0.0,
                   circle_loop(0.5 * NEMA17["shaft"], n, outside=True))
    return join(body, boss)


def shaft_mesh(diameter: float, flat: float | None):
    """A motor shaft from the mounting face (z = 0) down to -SHAFT_LENGTH; with `flat` (depth of the
    D-flat [mm]) its flat is on +x, as the wave generator's D-bore's (scad/_hd_common.scad)."""
    r = 0.5 * diameter
    n = segments(r)
    loop = d_loop(r, r - flat, n) if flat else circle_loop(r, n)
    return extrude(loop, -SHAFT_LENGTH, 0.0)


def rear_shaft_mesh(diameter: float, flat: float | None):
    """A dual-shaft motor's rear shaft from the body's back (z = 0) up to NEMA17["rear_shaft"], its
    D-flat (if any) on +x like the front shaft's [mm]."""
    v, f = shaft_mesh(diameter, flat)
    v = v.copy()
    v[:, 2] = -v[:, 2] * NEMA17["rear_shaft"] / SHAFT_LENGTH
    return v, f[:, ::-1]      # mirrored in z: the triangles turned back to face outwards


def screw_mesh(diameter: float, head_diameter: float, head_height: float, length: float):
    """A socket head cap screw as two cylinders: the head from z = 0 (its underside, the face it
    seats on) up to its height, the shank from z = 0 down to -length [mm]."""
    n_head, n = segments(0.5 * head_diameter), segments(0.5 * diameter)
    return join(extrude(circle_loop(0.5 * head_diameter, n_head), 0.0, head_height),
                extrude(circle_loop(0.5 * diameter, n), -length, 0.0))


def hex_loop(flats: float, n: int) -> np.ndarray:
    """A hexagon `flats` across flats, a corner on +x, as n points (a multiple of 6: each side cut
    into n / 6 pieces) counter-clockwise, so that it can take a round hole of n points [mm]."""
    k = n // 6
    corners = circle_loop(flats / math.sqrt(3), 6)
    t = np.arange(k) / k
    return np.concatenate([corners[i] + t[:, None] * (corners[(i + 1) % 6] - corners[i]) for i in range(6)])


def nut_mesh(flats: float, height: float, bore: float):
    """A hex nut (ISO 4032) as a hexagonal prism, a corner on +x, z from 0 to its height, with a
    round bore of the thread's minor diameter `bore` (so a screw's shank at d overlaps it by its
    thread alone) [mm]."""
    n = 6 * math.ceil(segments(0.5 * bore) / 6)
    return extrude(hex_loop(flats, n), 0.0, height, circle_loop(0.5 * bore, n, outside=True))


#: Sides of the polygon OpenSCAD draws a printed screw or insert hole with (scad/housing.scad:
#: _hd_circle_pts(r, 24), corners on the circle).
HOLE_SIDES = 24


def insert_mesh(hole: float, length: float, bore: float):
    """A heat-set insert as a ring, z from 0 to its length: outside the circle inscribed in the
    printed hole's 24-gon (the knurls melt into the wall; the model rests on it without
    overlapping), its bore the thread's minor diameter `bore` [mm]."""
    r = 0.5 * hole * math.cos(math.pi / HOLE_SIDES)
    n = segments(r)
    return extrude(circle_loop(r, n), 0.0, length, circle_loop(0.5 * bore, n, outside=True))


def square_insert_mesh(hole: float, length: float, bore: float):
    """The clamp's heat-set insert in its square hole of side `hole` (scad/wave_generator.scad's
    insert clamp) as a ring, z from 0 to its length: outside the hole's inscribed circle, a corner
    on each side's normal (segments() gives a multiple of 4), so it rests on the four sides without
    overlapping them; its bore the thread's minor diameter `bore` [mm]."""
    n = segments(0.5 * hole)
    return extrude(circle_loop(0.5 * hole, n), 0.0, length, circle_loop(0.5 * bore, n, outside=True))


def set_screw_mesh(diameter: float, length: float):
    """A set screw (ISO 4029) as a cylinder: its socket end at z = 0, its point at -length [mm]."""
    return extrude(circle_loop(0.5 * diameter, segments(0.5 * diameter)), -length, 0.0)


# --- which bought parts, and their files ----------------------------------------------------------
def _bought_models(model) -> dict[str, tuple]:
    """Hardware model name -> mesh, for the bought parts this gear set's kit uses."""
    hk, wp, gs = model.housing, model.wave_parts, model.gear_set
    out = {}
    for b in (hk.bearing, wp.bearing, hk.input_bearing):
        if b is not None:
            out[f"bearing_{b.name}"] = bearing_mesh(b.bore, b.outside, b.width)
    if wp.kind == "disks" and wp.bearing is None:    # disk_bearing = "none": the theory's disks
        out["disk_custom"] = bearing_mesh(wp.axle, 2 * wp.radius, wp.width)
    rt = wp.retainer                                    # the rollers' washers, if any
    if rt is not None:
        d1, d2, h = rt.washer_dims
        out[f"washer_{d1:g}x{d2:g}x{h:g}"] = bearing_mesh(d1, d2, h)
    for f in fasteners(model, 0.0):                     # every screw, nut, insert and the set screw
        sc = SCREWS[f.size]
        length = float(f.model.rpartition("x")[2]) if "x" in f.model else None   # screw_M3x30: 30 mm under the head
        if f.model.startswith("set_screw_"):
            out[f.model] = set_screw_mesh(sc.diameter, length)
        elif f.model.startswith("screw_"):
            out[f.model] = screw_mesh(sc.diameter, sc.head_diameter, sc.head_height, length)
        elif f.model.startswith("nut_"):
            out[f.model] = nut_mesh(sc.nut_flats, sc.nut_height, minor_diameter(f.size))
        elif f.model.startswith("clamp_insert_"):         # the clamp's, in its square hole
            out[f.model] = square_insert_mesh(INSERT[f.size][0], INSERT[f.size][1], minor_diameter(f.size))
        else:                                           # insert_<size>
            out[f.model] = insert_mesh(INSERT[f.size][0], INSERT[f.size][1], minor_diameter(f.size))
    motor, shaft = input_parts(model)
    g = gs.values["wave_generator"]
    if motor:
        out["nema17"] = motor_body_mesh()
        out["nema17_shaft"] = shaft_mesh(g["shaft_size"], g["shaft_flat"] if g["shaft_flat"] > 0 else None)
        out["nema17_rear_shaft"] = rear_shaft_mesh(g["shaft_size"], g["shaft_flat"] if g["shaft_flat"] > 0 else None)
    elif shaft:
        out["round_shaft"] = shaft_mesh(g["shaft_size"], None)
    return out


def hardware_files(model) -> dict[str, bytes]:
    """The bought parts' models as binary STL, keyed by their output-folder-relative path."""
    return {hardware_file(name): stl_bytes(mesh, name) for name, mesh in _bought_models(model).items()}


# --- placements ----------------------------------------------------------------------------------
def placements(model, phase_deg: float = 0.0) -> list[dict]:
    """Every placed part of the kit at wave generator angle `phase_deg` (see the module docstring):
    each part record's ``placement`` (generator/kit/parts/), in listing order.

    The wave generator (and the motor's shaft, and the bearings it carries) turns by the phase;
    the flexspline, the output hub, the bearing spacers and the spacer on the cup's hub turn by
    -phase / ratio; the circular spline, the housing, the motor mount, the output bearing and the
    motor's body stand.
    """
    out = []
    for p in parts():
        if p.placement is None:
            continue
        for name, item, file, matrix, on_axis in p.placement(model, phase_deg):
            m = [[round(float(x), 12) + 0.0 for x in r] for r in matrix]
            out.append({"name": name, "item": item, "kind": "buy" if p.kind is Kind.BOUGHT else "print",
                        "file": file, "matrix": m, "on_axis": on_axis})
    return out
