"""Everything the SCAD emission needs, computed once from a gear set (numbers only, no files).

:func:`build_model` turns a :class:`~generator.config.reader.GearSet` into plain data:
the tooth profile in its local frame, the placement table that lets OpenSCAD
place the teeth for any wave generator angle, the inner wall, the circular
spline's parameters, and the wave generator's parts. :mod:`generator.outputs`
writes it out; it computes nothing itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from generator.geometry.gear_set import GearSet
from generator.geometry.curve import NeutralCurve
from generator.geometry.involute_gear import InternalGear
from generator.foundation.catalogue import SCREWS
from generator.geometry.tooth_placement import TABLE_ROWS_PER_TOOTH, placement_table  # noqa: F401 (re-exported)
from generator.kit.dims import InputBore, Placement3D, input_bore  # noqa: F401 (re-exported)
from generator.kit.hardware_kinds import (
    hardware_kind,
    DISK_GAP,
    ROLLER_GAP,
    ROLLER_PLATE,
    ROLLER_SHOULDER,
    ROLLERS,
    WaveGeneratorParts,
)



@dataclass(frozen=True)
class CupDims:
    """Default proportions of the printable flexspline cup [mm] (all editable in flexspline.scad)."""

    length: float
    wall: float
    diaphragm: float
    hub_diameter: float
    hub_thickness: float
    bore: float
    bolts: tuple[int, float, float]   # count, hole diameter, bolt circle diameter
    taper: float = 0.5                # wall-to-teeth transition: 45 deg when it is the tooth depth


def cup_dims(gs: GearSet) -> CupDims:
    """Cup proportions from the pitch diameter D: length 0.6 D (a longer cup cones less), a wall
    as thick as the wall under the teeth, a diaphragm 1.5 walls (at least 1.2 mm, printable),
    a hub of 0.35 D, 6 bolts on the circle between bore and hub edge: clearance holes for
    printing.screw where they fit with two nozzle widths of wall around them, else holes of
    6% of the hub. The taper under the teeth is as deep as the teeth (the overhang is 45 deg,
    printable without supports)."""
    D = 2 * gs.tooth.pitch_radius
    t = gs.wall_thickness
    dia = max(1.2, 1.5 * t)
    hub = round(0.35 * D, 1)
    bore = round(max(3.0, 0.1 * D), 1)
    circle = round(0.5 * (bore + hub), 1)
    p = gs.printing
    screw = SCREWS[p["screw"]]
    hole = round(screw.diameter + p["hole_clearance"], 2)
    wall = 2 * p["nozzle"]
    if not (0.5 * circle - 0.5 * hole - 0.5 * bore >= wall and 0.5 * hub - 0.5 * circle - 0.5 * hole >= wall):
        hole = round(min(5.5, max(2.0, 0.06 * hub)), 1)
    taper = round(math.ceil((gs.tooth.tip_radius - gs.tooth.root_radius) * 20) / 20 + 0.05, 2)
    return CupDims(round(0.6 * D), round(t, 4), round(dia, 2), hub, round(3 * dia, 2), bore,
                   (6, hole, circle), taper)


#: The spacer's foot under the cup's hub bolts' heads [mm]: sixteen 0.2 mm layers, stiff enough to
#: spread a head's clamp over the hub; the hub bolts are one stock length longer for it
#: (generator.kit.housing.kit_screws adds it to their grip). For the demo's M3 x 40 it leaves their
#: tips 0.5 mm inside the output hub's load face, 0.2 mm more than the 0.3 mm the rule keeps, so a
#: foot printed a layer thin or thick still keeps the rule and the 1.5 d in the inserts.
SPACER_FOOT = 3.2
#: The foot's rim outside the heads [mm], and its edge inside the cup hub's edge (the hub's
#: fillet into the diaphragm starts there).
FOOT_RIM = 1.5


@dataclass(frozen=True)
class KitDims:
    """The spacer between the cup's hub and the wave generator [mm] (the rest of the printed kit
    is generator.kit.housing's HousingKit).

    spacer : the tube's outside and inside diameter and its length (from the cup's hub up to the
             wave generator, the foot included); the foot it stands on (diameter, thickness),
             clamped on the hub by the hub bolts' heads through its holes (count, hole, circle:
             the cup's own, kit_fits.scad's kit_hub_bolt_count and kit_hub_bolt_circle)
    """

    spacer_outside: float
    spacer_inside: float
    spacer_length: float
    foot_outside: float = 0.0
    foot: float = 0.0
    foot_holes: tuple = (0, 0.0, 0.0)


@dataclass(frozen=True)
class GearModel:
    gear_set: GearSet
    z1: int
    z2: int
    ratio: float
    perimeter: float
    tooth_local: np.ndarray          # (n, 2) one tooth, local frame
    table: np.ndarray                # (k, 4) rows u_deg, dt_deg, lambda_deg, Q_mm
    inner: np.ndarray                # inner wall, wave generator frame
    round_inner_radius: float
    round_outline: np.ndarray        # undeformed toothed boundary
    circular_spline: InternalGear    # or a ConjugateSpace (circular_spline.profile = "conjugate")
    cs_rim_width: float
    cs_bolts: tuple[int, float]      # mounting holes through the rim: count, diameter (mm)
    wave_parts: WaveGeneratorParts
    cup: CupDims
    kit: KitDims | None = None
    placements: dict = field(default_factory=dict)   # part -> Placement3D in the assembly
    screw: object = None                             # generator.foundation.catalogue.Screw
    housing: object = None                           # generator.kit.housing.HousingKit
    coupons: dict = field(default_factory=dict)      # generator.kit.housing.coupon_dims
    meta: dict = field(default_factory=dict)
    #: A conjugate ring's space as emitted: rows [radius (mm), half-angle (deg)] from the tip
    #: circle to the root circle, without the ring's backlash (the SCAD library adds it); else None.
    cs_space: np.ndarray | None = None
    #: With several kit.wave_generators: the same kit built round each other listed type (type ->
    #: GearModel; the same rings, its own wave generator and spacer); else empty.
    variants: dict = field(default_factory=dict)

    @property
    def inner_min_radius(self) -> float:
        """The deformed inner wall's smallest radius (at the minor axis) [mm]: what turns inside the
        flexspline stays within it."""
        return float(np.min(np.hypot(self.inner[:, 0], self.inner[:, 1])))

    def by_type(self) -> dict:
        """Every listed wave generator type's model, in kit.wave_generators' order (this one for its own)."""
        gs = self.gear_set
        return {t: self if t == gs["wave_generator.type"] else self.variants[t] for t in gs.wave_types}


def roller_centers(gs: GearSet, curve: NeutralCurve, diameter: float) -> tuple[np.ndarray, tuple[float, ...]]:
    """Centres of rollers of outside `diameter` touching the inner wall at the theory's contacts
    (:meth:`generator.kit.hardware_kinds.Rollers.centers`)."""
    return ROLLERS.centers(gs, curve, diameter)


def wave_generator_parts(gs: GearSet, curve: NeutralCurve) -> WaveGeneratorParts:
    """Cam profile, roller or disk centres touching the flexspline's inner wall where the theory says:
    the configured type's hardware kind builds them (:meth:`generator.kit.hardware_kinds.HardwareKind.parts`).

    Rollers and disks are standard bearings (generator.foundation.catalogue): their centres are computed
    for the bearing's outside diameter. A dual-disk with ``disk_bearing = "none"`` keeps the
    theory's disk (the circle through the wall at 0 and +-C) of whatever size it is.
    """
    return hardware_kind(gs.wave_class).parts(gs, curve)


def mounting_holes(root_radius: float, rim: float, hole: float | None = None, wall: float = 0.0) -> tuple[int, float]:
    """Default mounting holes through a rim: about one per 30 mm of circumference, 4 to 24.

    Their diameter is `hole` (a screw's clearance hole) where it leaves `wall` on either side
    in the rim, else 45% of the rim (at most 5.5 mm, an M5 clearance hole)."""
    circle = 2 * math.pi * (root_radius + 0.5 * rim)
    count = int(min(24, max(4, round(circle / 30.0))))
    if hole is not None and hole + 2 * wall <= rim:
        return count, round(hole, 2)
    return count, round(min(5.5, 0.45 * rim), 1)


def kit_dims(gs: GearSet, cup: CupDims, wp: WaveGeneratorParts, spacer_length: float) -> KitDims:
    """The spacer's sizes: a tube inside the hub bolts' heads, as wide as they allow (at most
    14 mm), holding the wave generator in the tooth ring's plane, on a foot clamped on the cup's
    hub under those heads (issue 17 item 3: held on a surface both ways in any orientation, centred
    by the bolts through its holes, not by the motor shaft's end).

    The foot is SPACER_FOOT thick and reaches FOOT_RIM outside the heads (circle + head + 2 FOOT_RIM
    across) or to the hub's edge less FOOT_RIM, whichever is smaller; its holes are the cup hub's
    (cup.bolts). It prints on the bed, the tube up: no overhang. build.Kit.check_spacer refuses a
    hub too small for the heads on the foot.
    """
    p = gs.printing
    screw = SCREWS[p["screw"]]
    room = 2 * (0.5 * cup.bolts[2] - 0.5 * screw.head_diameter - 0.5)
    inside = round(wp.input.radius * 2 + 1.0, 2)
    outside = round(min(14.0, room), 2)
    if outside - inside < 4 * p["nozzle"]:
        outside = round(inside + 4 * p["nozzle"], 2)
    foot_outside = round(min(cup.bolts[2] + screw.head_diameter + 2 * FOOT_RIM, cup.hub_diameter - 2 * FOOT_RIM), 2)
    return KitDims(outside, inside, round(spacer_length, 3), foot_outside, SPACER_FOOT, tuple(cup.bolts))


def part_placements(gs: GearSet, cup: CupDims, wp: WaveGeneratorParts) -> tuple[dict, float]:
    """Where each printed part sits in the assembly (see :class:`Placement3D`); the cup's bottom at z = 0.

    Returns the placements by part name, and the height of the wave generator's lowest point
    near the axis (where the spacer ends).

    The circular spline and the cam cover the tooth ring, z from the cup length L to L + width.
    The roller carrier is turned over (pegs down) with the bearings' mid-plane on the tooth
    ring's. The dual-disk hub is centred on the tooth ring (build_model refuses bearings wider
    than the ring). The spacer stands on the cup's hub, up to the wave generator's lowest point
    near the axis.
    """
    L, W = cup.length, gs["flexspline.width"]
    wg, bottom = wp.hardware.placement(gs, wp, L, W)
    return {
        "flexspline": Placement3D(False, 0.0),
        "circular_spline": Placement3D(False, L),
        "wave_generator": wg,
        "spacer": Placement3D(False, cup.hub_thickness),
    }, bottom


def emitted_space(design) -> np.ndarray:
    """The conjugate space for scad/circular_spline.scad's ``space_profile``, as emitted
    (:attr:`generator.design.gear_design.Design.conjugate_rows`): rows [rho (mm), psi (deg)], tip to root."""
    return design.conjugate_rows


def space_outline(space: np.ndarray, teeth: int, mod: float, backlash: float, flank_steps: int) -> np.ndarray:
    """The toothed hole scad/circular_spline.scad builds from a ``space_profile`` (its _cs_profile_polar), [mm].

    Each space: the -psi flank from the tip to the root, ``max(2, n // 4)`` points of the root
    arc, the +psi flank back to the tip, ``max(2, n // 2)`` points of the crest arc; psi widened
    by backlash / (2 r) (r = m z / 2, as the involute ring's), spaces centred at 360 k / z deg.
    """
    rho, psi = space[:, 0], space[:, 1] + np.degrees(backlash / (mod * teeth))
    pitch = 360.0 / teeth
    k_root, k_tip = max(2, flank_steps // 4), max(2, flank_steps // 2)
    ir, it = np.arange(1, k_root + 1), np.arange(1, k_tip + 1)
    r = np.concatenate([rho, np.full(k_root, rho[-1]), rho[::-1], np.full(k_tip, rho[0])])
    a = np.concatenate([-psi, -psi[-1] + 2 * psi[-1] * ir / (k_root + 1), psi[::-1],
                        psi[0] + (pitch - 2 * psi[0]) * it / (k_tip + 1)])
    A = np.radians(a[None, :] + pitch * np.arange(teeth)[:, None]).ravel()
    R = np.tile(r, teeth)
    return np.stack([R * np.cos(A), R * np.sin(A)], -1)


def data_check(z1: int, z2: int, *data) -> str:
    """Check value of a gear set's emitted data: the first 12 hex digits of the SHA-256 of its
    counts and numbers (rounded to 1e-9, so that the last bits of a float do not matter).

    gear_set_points.scad carries it, and every generated part asserts it.
    """
    import hashlib
    h = hashlib.sha256(f"{z1} {z2}".encode())
    for item in data:
        if isinstance(item, InternalGear):
            item = [item.profile_shift, item.backlash, item.clearance_mm]
        elif isinstance(item, WaveGeneratorParts):
            item = np.concatenate([np.ravel(item.centers), np.ravel(item.profile if item.profile is not None else []),
                                   [item.radius]])
        h.update(np.round(np.asarray(item, float), 9).tobytes())
    return h.hexdigest()[:12]
