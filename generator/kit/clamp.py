"""The wave generator's set-screw clamp on the motor shaft [mm] (scad/wave_generator.scad's ``clamp``).

Sized from the wave generator's parts and the printing fields alone, so that the hardware
kinds (the roller carrier's boss hangs below its plate) and the housing both read it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from generator.foundation.catalogue import SCREWS
from generator.foundation.errors import GeometryError

#: Stock lengths of set screws (ISO 4029, cup point) [mm].
SET_SCREW_LENGTHS = (3, 4, 5, 6, 8, 10, 12, 16, 20)
#: Axial running gap between a turning and a standing part [mm].
RUN_GAP = 0.5
#: M3 heat-set insert (CNC Kitchen "standard" size): printed hole diameter and length [mm].
INSERT = {"M3": (4.0, 5.7), "M2.5": (3.6, 4.0), "M2": (3.2, 3.0), "M4": (5.6, 8.1), "M5": (6.4, 9.5)}
#: Least thread a set screw engages in its insert, in nominal diameters d (issue 17: 1.5 d).
ENGAGE_D = 1.5


@dataclass(frozen=True)
class ClampDims:
    """The wave generator's set-screw clamp [mm] (scad/wave_generator.scad, ``clamp`` and ``clamp_boss``).

    A square hole of side ``hole`` along +x through the input bore's D-flat at height ``screw_z``
    (print frame of the block it is in: the roller carrier's boss from the plate's top face, or the
    cam from its bottom face), and a slot for the nut across it, ``nut_flats`` wide and
    ``nut_width`` thick, its inner face ``nut_offset`` from the axis, open at the block's top; its
    floor nut_flats / sqrt(3) below the screw's axis (the nut's lower corner).
    ``boss`` is [diameter, height] of the roller carrier's boss (None for a cam).

    The roller carrier's boss holds a heat-set insert instead of the nut (``insert``: its hole and
    length): one square hole of side ``hole`` (the insert's hole) from the D-flat out through the
    boss's face, the insert pressed in from outside flush with the face, its inner end
    ``nut_offset`` from the axis; ``nut_flats`` and ``nut_width`` are 0 (there is no slot).
    """

    screw: str
    hole: float
    nut_flats: float
    nut_width: float
    nut_offset: float
    screw_z: float
    boss: tuple[float, float] | None
    length: int                    # the set screw's stock length
    reach: float                   # bore's reach along +x (the D-flat): where the screw's point bears
    outside: float                 # the block's outline along +x (the boss's radius, the cam's rim)
    pocket: tuple[float, float] | None = None   # dual-disk: the key pocket's end (from the axis) and width
    catch: float = RUN_GAP         # the spacer stops this short of the clamped wave generator
    insert: tuple[float, float] | None = None   # the roller carrier's heat-set insert: [hole, length]

    @property
    def scad(self) -> list[float]:
        """scad/wave_generator.scad's ``clamp``: [hole, screw_z] with an insert, else the nut clamp's five."""
        if self.insert is not None:
            return [self.hole, self.screw_z]
        return [self.hole, self.nut_flats, self.nut_width, self.nut_offset, self.screw_z]

    @property
    def insert_span(self) -> tuple[float, float] | None:
        """The insert's inner and outer end along +x from the axis [mm], or None (a nut)."""
        if self.insert is None:
            return None
        return self.nut_offset, round(self.nut_offset + self.insert[1], 4)

    @property
    def engaged(self) -> float:
        """The set screw's thread in what holds it, along +x [mm]: in the insert from its inner end to
        the screw's socket end (the screw ends inside it), or through the whole nut."""
        end = self.reach + self.length
        if self.insert is not None:
            lo, hi = self.insert_span
            return round(min(end, hi) - max(self.reach, lo), 4)
        nut_x = self.nut_offset + self.nut_width - SCREWS[self.screw].nut_height   # pulled to the slot's outer face
        return round(min(end, nut_x + SCREWS[self.screw].nut_height) - max(self.reach, nut_x), 4)


#: The key pocket of the dual-disk's clamp: longer than a 1.5 mm L key's short arm (ISO 2936: 14 mm) [mm].
KEY_POCKET = 16.0


def _circle_in(p, c, r) -> bool:
    """Is p inside the polygon OpenSCAD draws for circle(r) about c ($fa = 3, $fs = 0.3)? (its inscribed circle)"""
    n = math.ceil(max(min(360.0 / 3.0, 2 * math.pi * r / 0.3), 5))
    return math.hypot(p[0] - c[0], p[1] - c[1]) < r * math.cos(math.pi / n) - 1e-9


def _insert_clamp(sc, reach: float, wall: float, by: float, corner: float, max_d: float) -> ClampDims | None:
    """The roller carrier's boss with a heat-set insert (INSERT) pressed in radially from its face, or
    None where it cannot hold the set screw by ENGAGE_D d (the caller then gives the boss a nut).

    One square hole of the insert's side from the flat out through the boss's face, the insert flush
    with the face where the hole's sides leave it (the boss's polygon, $fa = 3, $fs = 0.3: its
    inscribed circle), its inner end a wall off the flat; the set screw the longest stock length that
    ends inside the insert, engaged ENGAGE_D d or more; the boss the smallest (0.5 mm steps) that gives
    both, narrower than `max_d` (the rollers' shoulder rings). The boss keeps the nut clamp's height, 2 (s / sqrt(3) + wall), so the axial stack round it
    (the spacer, the gauge gap) is the same with either; the insert's hole then has zc - a of wall
    above and below it. None where the insert's hole is wider than the bore."""
    ins_hole, ins_len = INSERT[sc.name]
    a = 0.5 * ins_hole
    if not a < by:
        return None
    boss_d = math.ceil(2 * (reach + wall + ins_len) / 0.5 - 1e-9) * 0.5
    if boss_d >= max_d:
        return None
    for _ in range(80):
        rb_ = 0.5 * boss_d
        nb_ = math.ceil(max(min(360.0 / 3.0, 2 * math.pi * rb_ / 0.3), 5))
        x_out = math.floor(math.sqrt((rb_ * math.cos(math.pi / nb_)) ** 2 - a * a) / 0.01 + 1e-9) * 0.01
        x_in = round(x_out - ins_len, 4)
        fit = [L for L in SET_SCREW_LENGTHS if reach + L <= x_out + 1e-9]
        if x_in >= reach + wall - 1e-9 and fit and reach + fit[-1] - x_in >= ENGAGE_D * sc.diameter - 1e-9:
            break
        boss_d += 0.5
        if boss_d >= max_d:
            return None             # (a nut's boss may still clear the rollers' shoulder rings)
    else:
        return None
    zc = round(corner + wall, 2)
    return ClampDims(sc.name, round(ins_hole, 4), 0.0, 0.0, x_in, zc, (boss_d, round(2 * zc, 4)), fit[-1],
                     round(reach, 4), round(0.5 * boss_d, 4), None, insert=(ins_hole, ins_len))


def clamp_dims(gs, wp, tip: float | None = None) -> ClampDims | None:
    """The set-screw clamp of a wave generator on a motor shaft, or None (a hex socket).

    The roller carrier gets a boss among its pegs with a heat-set insert (INSERT: 4.0 x 5.7 mm for
    M3) pressed in radially from the boss's face: a square hole of the insert's side from the flat
    out, the insert's inner end three nozzle widths off the flat, the set screw the longest stock
    length that ends inside the insert and engages it by ENGAGE_D d (1.5 d: M3 x 6, 4.78 mm, in an
    18.5 mm boss for the 5 mm D-shaft); the boss's screw axis s / sqrt(3) + a wall up, twice that
    high (the nut clamp's height, kept). Elsewhere a nut: hole d + printing.hole_clearance (3.4 mm
    for M3), slot s + c / 2 by m + c / 2 (the nut traps' allowance), three nozzle widths of wall
    between bore, slot and outside; the slot's floor nut_flats / sqrt(3) below the screw (the nut
    stands on a corner); a cam takes the clamp in its own width (screw axis at mid-width). A dual-disk's journals are
    under their bearings and the motor shaft ends inside its hub, so its set screw sits just above
    the shaft's end (`tip`: its height in the hub's print frame, from housing_kit; 0.5 mm and half
    the hole above it) and is turned from a key pocket open at the hub's end away from the motor
    (KEY_POCKET long beyond the slot's outer wall, the hole + 1 mm wide); its slot is open there
    too. The set screw is the shortest stock length that passes the whole nut by 0.5 mm from the
    flat, and it must end inside the part. A hex socket (hand crank) has no clamp. Raises
    GeometryError (naming the field) where the clamp does not fit: the limits of
    scad/wave_generator.scad's asserts, with the walls on top.
    """
    if wp.input.kind == "hex" or (wp.kind == "disks" and tip is None):
        return None
    p = gs.printing
    sc = SCREWS[p["screw"]]
    c = p["hole_clearance"]
    wall = round(3 * p["nozzle"], 4)
    hole = round(sc.diameter + c, 4)
    nf = round(sc.nut_flats + 0.5 * c, 4)
    nw = round(sc.nut_height + 0.5 * c, 4)
    reach = wp.input.flat if wp.input.flat else 0.5 * wp.input.diameter
    s0 = round(reach + wall, 4)
    s1 = s0 + nw
    # the bore as OpenSCAD draws it ($fa = 3, $fs = 0.3): its half-height, which the hole must be narrower than
    rb = 0.5 * wp.input.diameter
    nb = math.ceil(max(min(360.0 / 3.0, 2 * math.pi * rb / 0.3), 5))
    by = max(abs(rb * math.sin(2 * math.pi * i / nb)) for i in range(nb))
    # (the hole, d + c, is always narrower than the nut's slot, s + c / 2: c <= 2 < 2 (s - d) for M2 to M5)
    if not 0.5 * hole < by:
        raise GeometryError(f"printing.screw: the {sc.name} set screw's {hole:g} mm hole is wider than the "
                            f"{wp.input.diameter:g} mm input bore; allowed: a smaller printing.screw, or a larger "
                            f"wave_generator.shaft_size")
    need = math.hypot(s1 + wall, 0.5 * nf)
    corner = nf / math.sqrt(3)          # the nut stands on a corner in its slot, centred on the screw
    inner = min(math.hypot(*c_) for c_ in wp.centers) if wp.kind == "rollers" else 0.0
    sd = wp.axle + (2 * wp.radius - wp.axle) / 4 if wp.kind == "rollers" else 0.0   # the shoulder rings

    def clear_of_shoulders(boss_d):
        if not inner - 0.5 * sd > 0.5 * boss_d:
            raise GeometryError(f"wave_generator.shaft_size: the clamp's {boss_d:g} mm boss round the input reaches "
                                f"the rollers' shoulder rings ({2 * (inner - 0.5 * sd):.2f} mm free); allowed: a "
                                f"smaller shaft_size or printing.screw, or larger rollers")
    if wp.kind == "rollers":      # a heat-set insert where it holds the set screw by ENGAGE_D d, else a nut
        ins = _insert_clamp(sc, reach, wall, by, corner, 2 * (inner - 0.5 * sd))
        if ins is not None:
            clear_of_shoulders(ins.boss[0])
            return ins
    if wp.kind == "rollers":
        # no stock set screw engages the insert by ENGAGE_D d (M2: its 3 mm insert is 1.5 d long), or its
        # hole is wider than the bore (M4 in a 5 mm D-bore): the nut in a slot at the boss's free end
        boss_d = math.ceil(2 * need / 0.5 - 1e-9) * 0.5
        # the boss is at least long enough, from the flat, for the shortest stock set screw that passes the
        # nut (thin walls of a fine nozzle would leave no stock length room otherwise)
        shortest = next((L for L in SET_SCREW_LENGTHS if L >= s1 - reach + 0.5 - 1e-9), None)
        if shortest is not None:
            boss_d = max(boss_d, math.ceil(2 * (reach + shortest) / 0.5 - 1e-9) * 0.5)
        zc = round(corner + wall, 2)
        boss = (boss_d, round(2 * zc, 4))
        outside = 0.5 * boss_d
        clear_of_shoulders(boss_d)
    elif wp.kind == "disks":
        boss = None
        a = 0.5 * hole
        p0 = s1 + (s0 - reach)
        p1 = round(p0 + KEY_POCKET, 2)
        pw = round(hole + 1.0, 2)
        W, g = wp.width, wp.gap
        steps = [0.0, W, W + g] if g > 0 else [0.0, W]
        top = 2 * W + g
        zc = math.ceil((max(tip, 0.0) + 0.5 + a) / 0.05 - 1e-9) * 0.05
        for _ in range(8):   # off the layers' steps
            if all(abs(z - t) >= 0.05 for z in (zc - a, zc + a, zc + corner) for t in steps):
                break
            zc += 0.1
        zc = round(zc, 2)
        jd, rr = wp.axle, wp.radius
        cl = (2 * rr - jd) / 10
        c0, c1 = wp.centers[0], wp.centers[1]

        def inside(p, z):
            ok = _circle_in(p, c0, 0.5 * jd)
            if z > W and g > 0:
                ok = ok and _circle_in(p, c0, 0.5 * jd + cl) and _circle_in(p, c1, 0.5 * jd + cl)
            if z > W + g:
                ok = ok and _circle_in(p, c1, 0.5 * jd)
            return ok
        n = 0.5 * nf
        if not (zc + corner < top and inside((s1 + wall, n), zc + corner) and inside((s1 + wall, -n), zc + corner)
                and inside((p1 + wall, 0.5 * pw), zc + a) and inside((p1 + wall, -0.5 * pw), zc + a)):
            raise GeometryError(f"wave_generator.disk_bearing: the dual-disk hub's clamp (set screw at {zc:g} mm, "
                                f"its nut's slot and the key pocket to {p1:g} mm from the axis) does not fit in the "
                                f"{jd:g} mm journals; allowed: a larger disk_bearing, or a smaller printing.screw")
        outside = p1
    else:
        boss = None
        W = wp.width
        zc = round(0.5 * W, 4)
        rim = float(np.min(np.hypot(*wp.profile.T)))
        outside = float(np.hypot(*wp.profile[0]))   # the profile has the race gap in it already
        if not (zc - corner > 0 and zc + 0.5 * hole < W):
            raise GeometryError(f"flexspline.width: the cam's set screw and its nut's slot ({nf:g} mm across flats, "
                                f"standing on a corner at mid-width) need a cam wider than {2 * corner:.2f} mm; "
                                f"allowed: flexspline.width > {2 * corner:.2f}")
        if not need < rim:
            raise GeometryError("wave_generator.shaft_size: the cam's clamp does not fit inside the cam")
    lo = s1 - reach + 0.5
    length = next((L for L in SET_SCREW_LENGTHS if L >= lo - 1e-9), None)
    if length is None or reach + length > outside + 1e-9:
        raise GeometryError(f"printing.screw: no stock {sc.name} set screw fits the clamp: it must pass the nut "
                            f"({lo:.1f} mm from the flat) and end inside the part ({outside - reach:.1f} mm); "
                            f"allowed: another printing.screw")
    return ClampDims(sc.name, hole, nf, nw, s0, zc, boss, length, round(reach, 4), round(outside, 4),
                     (p1, pw) if wp.kind == "disks" else None)
