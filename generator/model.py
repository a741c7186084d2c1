"""Everything the SCAD emission needs, computed once from a gear set (numbers only, no files).

:func:`build_model` turns a :class:`~generator.config.GearSet` into plain data:
the tooth profile in its local frame, the placement table that lets OpenSCAD
place the teeth for any wave generator angle, the inner wall, the circular
spline's parameters, and the wave generator's parts. :mod:`generator.emit`
writes it out; it computes nothing itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .config import GearSet
from .curve import TWO_PI, NeutralCurve
from .involute import InternalGear
from .bearings import ROLLER_PREFERENCE, SCREWS, Bearing, bearing
from .hardware import bearing_center, disk_circle, rollers_fit
from .outline import GeometryError, local_tooth
from .placement import ToothPlacer

#: Rows of the placement table per flexspline tooth. Linear interpolation between rows
#: is then accurate to ~1e-6 mm for the paper's gear set (see tests/test_model.py).
TABLE_ROWS_PER_TOOTH = 8


@dataclass(frozen=True)
class InputBore:
    """The wave generator's input: a (D-)bore for a motor shaft or a hex socket for a crank [mm].

    ``diameter`` is the bore with the shaft clearance (0 for a hex), ``flat`` the distance
    from the centre to a D-bore's flat (None for a round bore or a hex), ``hex`` the socket's
    size across flats with the clearance (None for a bore).
    """

    kind: str
    diameter: float
    flat: float | None
    hex: float | None

    @property
    def radius(self) -> float:
        """Radius of the circle around the hole (a hexagon's corners) [mm]."""
        return self.hex / math.sqrt(3) if self.hex else 0.5 * self.diameter


def input_bore(gs: GearSet) -> InputBore:
    """The input hole from wave_generator.shaft, shaft_size, shaft_flat and printing.shaft_clearance."""
    g, c = gs.values["wave_generator"], gs["printing.shaft_clearance"]
    size = g["shaft_size"]
    if g["shaft"] == "hex":
        return InputBore("hex", 0.0, None, round(size + c, 4))
    d = round(size + c, 4)
    if g["shaft"] == "d-shaft" and g["shaft_flat"] > 0:
        # the flat is shaft_flat deep: centre to flat = size / 2 - flat, plus half the clearance
        return InputBore("d-shaft", d, round(0.5 * size - g["shaft_flat"] + 0.5 * c, 4), None)
    return InputBore("round", d, None, None)


@dataclass(frozen=True)
class WaveGeneratorParts:
    """What the wave generator's SCAD needs.

    kind : 'cam' (elliptical, cosine-cam), 'rollers' (four-, two-roller) or 'disks' (dual-disk)
    profile : closed cam profile (mm), for cams: the inner wall offset inwards by race_gap
    centers : roller or disk centres (mm); their radius in ``radius`` (a bearing's outside diameter / 2)
    contact_deg : the contact angles on the inner wall where the theory puts them (deg)
    width : axial width of the cam, or of one bearing (mm)
    bore : input bore diameter (mm; 0 for a hex socket), ``input`` the whole input hole
    bearing : the standard bearing the rollers or disks are (None: a cam, or custom disks)
    axle : diameter of the printed pegs or journals the bearings sit on (bore - bearing_fit)
    plate : roller carrier plate thickness; gap : axial gap between the two disks (mm)
    shoulder : height of the spacer ring under each roller (mm)
    hub_diameter : roller carrier hub diameter (mm)
    race_gap : cams: radial gap to the flexspline (mm)
    """

    kind: str
    profile: np.ndarray | None
    centers: np.ndarray
    radius: float
    contact_deg: tuple[float, ...]
    width: float
    bore: float
    input: InputBore | None = None
    bearing: Bearing | None = None
    axle: float = 0.0
    plate: float = 0.0
    gap: float = 0.0
    shoulder: float = 0.0
    hub_diameter: float = 0.0
    race_gap: float = 0.0

    @property
    def height(self) -> float:
        """Height of the printed part as it lies on the bed [mm]."""
        if self.kind == "cam":
            return self.width
        if self.kind == "rollers":
            return self.plate + self.shoulder + self.width
        return 2 * self.width + self.gap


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


@dataclass(frozen=True)
class KitDims:
    """The printed kit around the gears: output flange, spacer, circular spline flange [mm].

    output_flange : diameter, thickness, nut trap across flats and depth, pointer length
        (from the axis) and width
    spacer : outside and inside diameter, length (from the cup's hub up to the wave generator)
    """

    flange_diameter: float
    flange_thickness: float
    nut_flats: float
    nut_depth: float
    pointer_radius: float
    pointer_width: float
    spacer_outside: float
    spacer_inside: float
    spacer_length: float


@dataclass(frozen=True)
class Placement3D:
    """How a printed part sits in the assembly: mirrored about the x axis (z -> -z, y -> -y)
    when ``flip``, then raised by ``z`` [mm]. The assembly's z = 0 is the cup's bottom."""

    flip: bool
    z: float

    def matrix(self) -> np.ndarray:
        """4 x 4 transform from the part's print frame to the assembly frame."""
        m = np.eye(4)
        if self.flip:
            m[1, 1] = m[2, 2] = -1.0
        m[2, 3] = self.z
        return m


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
    screw: object = None                             # generator.bearings.Screw
    housing: object = None                           # generator.kit.HousingKit
    coupons: dict = field(default_factory=dict)      # generator.kit.coupon_dims
    meta: dict = field(default_factory=dict)
    #: A conjugate ring's space as emitted: rows [radius (mm), half-angle (deg)] from the tip
    #: circle to the root circle, without the ring's backlash (the SCAD library adds it); else None.
    cs_space: np.ndarray | None = None


def placement_table(curve: NeutralCurve, teeth: int, method: str = "equal-arc",
                    rows_per_tooth: int = TABLE_ROWS_PER_TOOTH) -> np.ndarray:
    """Table of the placement as a function of the relative material angle u.

    Rows [u, t - u, lambda, Q(t)] in degrees, degrees, degrees, mm for u uniformly
    over [-180, 180], where t is the deformed angle of a tooth whose material angle
    from the major axis is u.
    """
    k = rows_per_tooth * teeth
    u = np.linspace(-math.pi, math.pi, k + 1)
    t, lam = ToothPlacer(curve, teeth).relative_angles(u, method)
    return np.stack([np.degrees(u), np.degrees(t - u), np.degrees(lam), curve.Q(t)], -1)


def circular_spline_of(gs: GearSet) -> InternalGear:
    """The circular spline with its profile shift resolved (:attr:`generator.design.Design.circular_spline`)."""
    from .design import design_of
    return design_of(gs).circular_spline


#: Roller carrier plate thickness and the height of the spacer ring under each bearing [mm].
ROLLER_PLATE = 4.0
ROLLER_SHOULDER = 0.5
#: Axial gap between the two bearings of a dual-disk wave generator [mm].
DISK_GAP = 1.0
#: Radial clearance kept between a roller and its neighbours or the input bore [mm].
ROLLER_GAP = 0.5


def _contacts_deg(kind: str, curve: NeutralCurve) -> list[float]:
    beta = math.degrees(curve.wave.beta)
    return sorted({round(b % 360, 12) for b in (beta, -beta, 180 - beta, 180 + beta)})


def roller_centers(gs: GearSet, curve: NeutralCurve, diameter: float) -> tuple[np.ndarray, tuple[float, ...]]:
    """Centres of rollers of outside `diameter` touching the inner wall at the theory's contacts.

    Four-roller: +-beta and 180 +- beta; two-roller: 0 and 180 (beta = 0). Each centre is on
    the wall's inward normal at the contact angle, diameter / 2 from the wall
    (:func:`generator.hardware.bearing_center`).
    """
    contacts = _contacts_deg(gs["wave_generator.type"], curve)
    c = np.array([bearing_center(curve.wave, curve.r_m, gs.wall_thickness, math.radians(a), diameter)
                  for a in contacts])
    return c, tuple(contacts)


def pick_roller_bearing(gs: GearSet, curve: NeutralCurve, bore: float) -> Bearing:
    """The configured roller bearing, or for "auto" the first of ROLLER_PREFERENCE that fits."""
    name = gs["wave_generator.roller_bearing"]
    r_in = curve.r_m - 0.5 * gs.wall_thickness
    names = ROLLER_PREFERENCE if name == "auto" else (name,)
    why = {}
    for n in names:
        b = bearing(n)
        if name == "auto" and b.outside > 0.6 * r_in:
            why[n] = f"{b.outside:g} mm is more than 60% of the inner radius {r_in:.1f} mm"
            continue
        centers, _ = roller_centers(gs, curve, b.outside)
        err = rollers_fit(centers, b.outside, bore, ROLLER_GAP)
        if err is None:
            return b
        why[n] = err
    raise GeometryError(f"wave_generator.roller_bearing: no bearing fits ({'; '.join(f'{k}: {v}' for k, v in why.items())})")


def wave_generator_parts(gs: GearSet, curve: NeutralCurve) -> WaveGeneratorParts:
    """Cam profile, roller or disk centres touching the flexspline's inner wall where the theory says.

    Rollers and disks are standard bearings (generator.bearings): their centres are computed
    for the bearing's outside diameter. A dual-disk with ``disk_bearing = "none"`` keeps the
    theory's disk (the circle through the wall at 0 and +-C) of whatever size it is.
    """
    t = gs.wall_thickness
    kind = gs["wave_generator.type"]
    width = gs["flexspline.width"]
    hole = input_bore(gs)
    fit = gs["printing.bearing_fit"]
    half_t = -0.5 * t
    if kind in ("elliptical", "cosine-cam"):
        gap = gs["wave_generator.race_gap"]
        theta = np.linspace(0, TWO_PI, 720, endpoint=False)
        prof = curve.offset(theta, np.full(theta.shape, half_t - gap))
        return WaveGeneratorParts("cam", prof, np.zeros((0, 2)), 0.0, (), width, hole.diameter, hole,
                                  race_gap=gap)
    if kind in ("four-roller", "two-roller"):
        b = pick_roller_bearing(gs, curve, 2 * hole.radius)
        centers, contacts = roller_centers(gs, curve, b.outside)
        hub = round(max(4 * hole.radius, 2 * hole.radius + 6.0), 2)
        return WaveGeneratorParts("rollers", None, centers, 0.5 * b.outside, contacts, b.width, hole.diameter,
                                  hole, b, round(b.bore - fit, 4), ROLLER_PLATE, 0.0, ROLLER_SHOULDER, hub)
    # dual-disk: each disk is the circle centred on the major axis through the wall at 0 and at +-C.
    C = curve.wave.wrap
    e, radius = disk_circle(gs.max_deformation, curve.r_m, t, C)
    name = gs["wave_generator.disk_bearing"]
    centers = np.array([[e, 0.0], [-e, 0.0]])
    if name == "none":
        # Custom disks: two layers and their gap exactly span the tooth ring. Their journal is a
        # thin-section bearing's bore (0.7 of the outside), wide enough around the input bore.
        journal = round(max(0.7 * 2 * radius, 2 * abs(e) + 2 * hole.radius + 4.0), 4)
        return WaveGeneratorParts("disks", None, centers, radius, (0.0, math.degrees(C)), 0.5 * (width - DISK_GAP),
                                  hole.diameter, hole, None, journal, 0.0, DISK_GAP)
    b = bearing(name)
    journal = round(b.bore - fit, 4)
    if journal / 2 <= e + hole.radius + 2 * gs["printing.nozzle"]:
        raise GeometryError(f"wave_generator.disk_bearing: the {b.name}'s bore ({b.bore:g} mm) is too small for "
                            f"an eccentric journal around the input (eccentricity {e:.2f} mm)")
    return WaveGeneratorParts("disks", None, centers, 0.5 * b.outside, (0.0, math.degrees(C)), b.width,
                              hole.diameter, hole, b, journal, 0.0, DISK_GAP)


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
    """Output flange and spacer sizes.

    The output flange clamps the cup's hub from below: as wide as the hub, nut traps for
    printing.screw on the bolt circle (open to the bed), a pointer that shows the output
    turning. The spacer is a tube standing on the hub inside the bolt heads, as wide as
    they allow (at most 14 mm), holding the wave generator in the tooth ring's plane.
    """
    p = gs.printing
    screw = SCREWS[p["screw"]]
    nut_flats = round(screw.nut_flats + 0.5 * p["hole_clearance"], 2)
    nut_depth = round(screw.nut_height + 0.2, 2)
    thickness = round(max(4.0, nut_depth + max(2.0, 2 * p["nozzle"]) + 0.4), 1)
    pitch_d = 2 * gs.tooth.pitch_radius
    room = 2 * (0.5 * cup.bolts[2] - 0.5 * screw.head_diameter - 0.5)
    inside = round(wp.input.radius * 2 + 1.0, 2)
    outside = round(min(14.0, room), 2)
    if outside - inside < 4 * p["nozzle"]:
        outside = round(inside + 4 * p["nozzle"], 2)
    return KitDims(cup.hub_diameter, thickness, nut_flats, nut_depth, round(0.42 * pitch_d, 1),
                   round(max(4.0, 0.06 * pitch_d), 1), outside, inside, round(spacer_length, 3))


def part_placements(gs: GearSet, cup: CupDims, wp: WaveGeneratorParts,
                    flange_thickness: float) -> tuple[dict, float]:
    """Where each printed part sits in the assembly (see :class:`Placement3D`); the cup's bottom at z = 0.

    Returns the placements by part name, and the height of the wave generator's lowest point
    near the axis (where the spacer ends).

    The circular spline and the cam cover the tooth ring, z from the cup length L to L + width.
    The roller carrier is turned over (pegs down) with the bearings' mid-plane on the tooth
    ring's. The dual-disk hub is centred on the tooth ring (build_model refuses bearings wider
    than the ring). The output flange is under the cup, the spacer on the cup's hub, up to the
    wave generator's lowest point near the axis.
    """
    L, W = cup.length, gs["flexspline.width"]
    mid = L + 0.5 * W
    if wp.kind == "cam":
        wg, bottom = Placement3D(False, L), L
    elif wp.kind == "rollers":
        top = mid + wp.plate + wp.shoulder + 0.5 * wp.width   # the plate's top face, turned over
        from .kit import clamp_dims                           # the set-screw clamp's boss hangs below the plate
        cl = clamp_dims(gs, wp)
        wg, bottom = Placement3D(True, top), top - wp.plate - (cl.boss[1] if cl else 0.0)
    else:
        z0 = mid - 0.5 * wp.height
        wg, bottom = Placement3D(False, z0), z0
    return {
        "flexspline": Placement3D(False, 0.0),
        "circular_spline": Placement3D(False, L),
        "wave_generator": wg,
        "output_flange": Placement3D(False, -flange_thickness),
        "spacer": Placement3D(False, cup.hub_thickness),
    }, bottom


def build_model(gs: GearSet, command: str = "") -> GearModel:
    """Compute every number the generated SCAD files need, from the gear set's checked design.

    Raises the design's one-line error (:meth:`generator.design.Design.check`) where the gear
    set cannot be built.
    """
    from .design import design_of
    design = design_of(gs).check()
    curve = design.curve
    n = gs["flexspline.points_per_flank"]
    local = local_tooth(gs.tooth, curve.r_m, n)
    table = placement_table(curve, gs.z1)
    # The rings the design checked: the round outline, and the deformed ring's inner wall in
    # the wave generator's frame at phase 0 (the one the SCAD rotates with the wave generator).
    round_ring, inner = design.rings["undeformed"], design.rings["deformed"].inner
    cs = design.circular_spline
    rim = design.rim_width
    bolts = design.mounting_holes(cs.root_radius)
    cup = design.cup
    wp = design.wave_parts
    screw = SCREWS[gs.printing["screw"]]
    flange_t = kit_dims(gs, cup, wp, 0.0).flange_thickness
    places, bottom = part_placements(gs, cup, wp, flange_t)
    # a clamped wave generator (every type on a motor shaft) keeps a running gap above the spacer,
    # which then only catches it should the set screw slip; a hand crank's rests on it
    from .kit import RUN_GAP
    kit = kit_dims(gs, cup, wp, bottom - cup.hub_thickness - (RUN_GAP if wp.input.kind != "hex" else 0.0))
    warnings = design.warnings(cup, kit, cs.root_radius + rim)
    space = emitted_space(design) if design.conjugate else None
    from . import __version__
    model = GearModel(
        gear_set=gs, z1=gs.z1, z2=gs.z2, ratio=gs.ratio, perimeter=curve.perimeter,
        tooth_local=local, table=table, inner=inner,
        round_inner_radius=curve.r_m - 0.5 * gs.wall_thickness,
        round_outline=round_ring.outer, circular_spline=cs, cs_rim_width=rim, cs_bolts=bolts,
        wave_parts=wp, cup=cup, kit=kit, placements=places, screw=screw,
        meta={"version": __version__, "command": command, "warnings": warnings,
              "data_check": data_check(gs.z1, gs.z2, local, table, inner, cs if space is None else space, wp)},
        cs_space=space,
    )
    # The printed kit around the gears (housing, motor mount, output hub, coupons) is sized from
    # the gears' numbers; generator.kit raises the one-line error where it cannot be built.
    from .kit import coupon_dims, housing_kit
    coupons = coupon_dims(model)
    # A tooth coupon's variant whose ring the library would refuse (e.g. less backlash beside a
    # deep clearance: the spaces close) is left out; the kit's own value always fits.
    t = coupons["teeth"]
    keep = [i for i, b in enumerate(t["backlash"]) if design.circular_spline_fits(b)]
    coupons["teeth"] = {**t, "values": [t["values"][i] for i in keep], "backlash": [t["backlash"][i] for i in keep]}
    return replace(model, housing=housing_kit(model), coupons=coupons)


def emitted_space(design) -> np.ndarray:
    """The conjugate space for scad/circular_spline.scad's ``space_profile``, as emitted
    (:attr:`generator.design.Design.conjugate_rows`): rows [rho (mm), psi (deg)], tip to root."""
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
