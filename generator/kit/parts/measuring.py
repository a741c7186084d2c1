"""Measure the drive: a torque arm on the output hub and a dial on the housing (docs/printing.md,
"Measure your drive"; scad/measuring.scad, templates/torque_arm.scad.j2 and dial.scad.j2).

* The **torque arm** is one flat plate bolted to the output hub's load face with the hub's own load
  pattern (screws into the hub's heat-set inserts). A bar along +x has load holes at stated radii
  (every :data:`HOLE_PITCH` mm where a hook's wire clears the dial) for a hanging load or a luggage
  scale's hook: torque = force x radius. Its strength at the drive's ratcheting torque is
  :func:`generator.ratings.arm.arm_strength`. A pointer along +y ends in a **head** on the dial's rim
  radius whose outer face carries the **vernier**: :data:`VERNIER` grooves over :data:`VERNIER` - 1
  main divisions, so the reading resolves ``MAIN_PITCH / VERNIER`` (2 arcmin).
* The **dial** is a ring pushed over the rim of the housing's mounting flange (:data:`DIAL_GRIP` mm
  of it, at the output end) that reaches down past the flange's face to :data:`GAP` above the arm, spokes to a rim with the **main scale**: a
  groove every :data:`MAIN_PITCH` degree, deeper every 5 and 10. The rim's grooves and the arm's head's
  stand on one cylinder, one above the other across the gap, read from the side like a caliper's
  vernier (no parallax).

Both are one flat extrusion each (no 3D boolean: fast renders), print flat without supports, and
every size is read from the model's numbers (the output hub's load pattern and face, the housing's
outside diameter and web, the printer's bed), so a change there moves these parts with it.
"""

from __future__ import annotations

import math

from dataclasses import dataclass

from generator.analysis.strain import MATERIALS, torsional_buckling
from generator.foundation.catalogue import SCREW_LENGTHS, SCREWS
from generator.foundation.errors import GeometryError
from generator.foundation.layout import part_file
from generator.kit.dims import Placement3D
from generator.kit.housing import INSERT
from generator.kit.parts.base import GuideStep, Kind, Part, row, with_output
from generator.kit.parts.gears import RIGID, petg
from generator.kit.parts.registry import register

#: The most torque the arm is built for [N m], a demonstrator drive's: the demo's predicted static
#: ratcheting torque, 152.6 N m (`hdgear rate examples/demo.toml`, docs/ratings.md), rounded up to the next
#: 10 N m. A larger drive's arm would need a plate thicker than any stock screw reaches through (the paper
#: set's cup buckles at 10 kN m): it is built for this and `hdgear rate` says WEAK where the drive passes
#: on more. A smaller cup's arm is sized for that cup (:func:`arm_torque`).
ARM_TORQUE = 160.0
#: Tensile yield strength of PETG printed flat, loaded along the layers [MPa]: 47 +- 2 MPa
#: (Prusament PETG technical data sheet, ISO 527-1/-2, horizontally printed specimens).
PETG_YIELD = 47.0
#: The least margin (yield / stress) the arm has at its design torque, :func:`arm_torque` (a held load creeps).
ARM_MARGIN = 2.0
#: The arm's least plate thickness [mm] (an M3 x 25 into the inserts). The torque bends the plate in its
#: own plane (the layers' plane, the strong one), so thickness counts once and width squared, and the
#: bolts bear on it: :func:`arm_section` sizes both from :func:`arm_torque` and ARM_MARGIN.
ARM_THICKNESS = 20.0
#: The pointer's width as a fraction of the load bar's.
POINTER_WIDTH = 0.5
#: Load holes every HOLE_PITCH mm from 2 HOLE_PITCH out, LOAD_HOLE across (an S-hook, a luggage
#: scale's hook), where HOOK mm of wire round the hole clears the dial (inside its bore or beyond its rim).
HOLE_PITCH, LOAD_HOLE, HOOK = 25.0, 6.5, 4.0
#: Material kept beyond the last hole [mm].
HOLE_EDGE = 6.0
#: The dial: how far it grips the housing's flange, the gap between it and the arm, and how far its rim
#: stays inside the printer's bed [mm] (a brim, and room to take it off).
DIAL_GRIP, GAP, BED_MARGIN = 4.0, 0.3, 10.0
#: The dial's walls: round the bore, the rim band, and SPOKES spokes of SPOKE width [mm].
DIAL_WALL, RIM_BAND, SPOKES, SPOKE = 3.0, 5.0, 12, 6.0
#: The main scale: a groove every MAIN_PITCH deg; the vernier: VERNIER grooves over VERNIER - 1 of them.
MAIN_PITCH, VERNIER = 1.0, 30
#: Grooves: width, and radial depth of a plain, a 5th and a 10th groove (main scale; the vernier's 0, 5, 10, ...) [mm].
GROOVE_WIDTH = 0.6
GROOVE_DEPTH = (0.6, 1.2, 2.0)
#: The arm's head under the vernier: radial depth [mm], and its angle beyond the vernier's ends [deg].
HEAD_DEPTH, HEAD_MARGIN = 8.0, 2.0


@dataclass(frozen=True)
class MeasuringDims:
    """The torque arm's and the dial's dimensions [mm, deg], from the model (:func:`measuring_dims`)."""

    pad: float                          # the arm's round pad: the output hub's load disc diameter
    thickness: float                    # the arm's plate
    width: float                        # the bar's width
    reach: float                        # the bar's end, from the axis
    pointer: float                      # the pointer's width (along +y, to the head)
    load_holes: tuple[float, ...]       # the load holes' radii
    load_hole: float                    # their diameter
    bolts: tuple[int, float, float]     # count, clearance hole, circle: the hub's load pattern
    centre: float                       # centre hole (clears the output hub's centre bore), 0 for none
    screw: str                          # the screws into the hub's inserts
    screw_length: int
    dial_bore: float                    # the dial's bore: a push fit on the housing's flange
    dial_outside: float                 # its rim: the main scale's cylinder
    dial_height: float
    z_dial: float                       # the dial's lower face (GAP above the arm), assembly frame
    z_arm: float                        # the arm's lower face (the output hub's load face less the plate)
    vernier_span: float                 # the vernier's length [deg]: VERNIER - 1 main divisions
    head_span: float                    # the head sector's full angle [deg]

    @property
    def rim(self) -> float:
        return 0.5 * self.dial_outside

    # the scales' constants, for the templates
    pitch = MAIN_PITCH
    vernier = (VERNIER, MAIN_PITCH * (VERNIER - 1) / VERNIER)
    groove = (GROOVE_WIDTH, *GROOVE_DEPTH)
    head_depth = HEAD_DEPTH
    dial_walls = (DIAL_WALL, RIM_BAND, SPOKES, SPOKE)
    gap, grip = GAP, DIAL_GRIP

    @property
    def resolution_arcmin(self) -> float:
        """What the vernier resolves: one main division over VERNIER [arcmin]."""
        return MAIN_PITCH / VERNIER * 60.0


def _screw_length(size: str, grip: float, insert_length: float) -> int:
    """The shortest stock screw through the arm's `grip` that engages 0.7 to 1 insert length."""
    for L in SCREW_LENGTHS:
        if 0.7 * insert_length - 1e-9 <= L - grip <= insert_length + 1e-9:
            return L
    raise ValueError(f"no stock {size} screw takes {grip:g} mm of arm into a {insert_length:g} mm insert")


def arm_section(torque_nmm: float, r0: float, R: float, n: int, circle: float, d: float,
                thickness: float | None = None) -> tuple[float, float]:
    """(thickness h, width w) [mm] the arm needs to hold `torque_nmm` with ARM_MARGIN against PETG_YIELD
    (generator/ratings/arm.py's two sections, solved for the section):

    * the bolts' holes bear F_b / (d h) with F_b = 2 T / (n d_b): h = ARM_MARGIN 2 T / (n d_b d sigma_y);
    * the bar's root bends 6 M / (h w^2) with M = T (1 - r0 / R): w = sqrt(6 M ARM_MARGIN / (h sigma_y)).

    h is at least ARM_THICKNESS. The plate's final thickness goes up to where a stock screw engages its
    insert (:func:`_arm_thickness`); ``thickness``: that plate, at which w is then taken (measuring_dims)."""
    h = thickness or max(ARM_THICKNESS, ARM_MARGIN * 2 * torque_nmm / (n * circle * d * PETG_YIELD))
    w = math.sqrt(6 * torque_nmm * (1 - r0 / R) * ARM_MARGIN / (h * PETG_YIELD))
    return h, w


def arm_torque(model) -> float:
    """The torque the arm is sized for [N mm]: the cup's torsional buckling torque
    (:func:`generator.analysis.strain.torsional_buckling` on the kit's cup, `hdgear rate`'s buckling
    row), at most ARM_TORQUE. A drive on this cup passes on no more than its buckling torque, whatever
    its teeth carry: a buckled cup folds and carries less. `hdgear rate` checks the arm at the lower of
    the ratcheting and buckling torques (generator/ratings/arm.py drive_limit) and says WEAK where it
    is under the margin (a drive above ARM_TORQUE)."""
    gs = model.gear_set
    E = MATERIALS[gs["flexspline.material"]]["modulus_gpa"] * 1e3
    return min(ARM_TORQUE * 1e3, torsional_buckling(E, model.cup.wall, gs.neutral_radius, model.cup.length))


def _arm_thickness(size: str, insert_length: float, least: float = ARM_THICKNESS) -> float:
    """The arm's plate: `least`, or the next 0.5 mm up that a stock screw takes into the insert; one
    line naming kit.measuring where no stock screw is that long."""
    t = math.ceil(2 * least - 1e-9) / 2
    while not any(0.7 * insert_length - 1e-9 <= L - t <= insert_length + 1e-9 for L in SCREW_LENGTHS):
        t += 0.5
        if t > SCREW_LENGTHS[-1]:
            raise GeometryError(f"kit.measuring: the torque arm needs a plate of {least:.1f} mm, thicker than the "
                                f"longest stock {size} screw ({SCREW_LENGTHS[-1]} mm) reaches through into its insert; "
                                f"set kit.measuring = false")
    return t


def measuring_dims(model) -> MeasuringDims:
    """The torque arm and the dial round the model's output hub and housing (module docstring)."""
    hk, gs = model.housing, model.gear_set
    p = gs.printing
    bed = min(gs["printing.build_x"], gs["printing.build_y"])
    n, _, circle = hk.load_bolts
    clear = SCREWS[hk.load_screw].diameter + p["hole_clearance"]
    # on the flange's rim: the mounting screws' heads and the tube stay free inside the bore
    dial_bore = round(hk.flange_outside + p["seat_fit"], 3)
    # as wide as the bed lets it, but round the housing at least (else the build-volume check names the bed)
    dial_outside = round(max(bed - 2 * BED_MARGIN, dial_bore + 2 * (DIAL_WALL + RIM_BAND) + 10.0), 1)
    rim = 0.5 * dial_outside
    # the bar as long as the bed lets it lie along x (the pad reaches back by half the load disc);
    # a hook's wire round a hole must clear the dial: inside its bore's wall, or beyond its rim
    reach_max = gs["printing.build_x"] - BED_MARGIN - 0.5 * hk.load_disc
    room = 0.5 * LOAD_HOLE + HOOK
    holes = tuple(r for r in (HOLE_PITCH * k for k in range(2, 40))
                  if r + 0.5 * LOAD_HOLE + HOLE_EDGE <= reach_max and (r + room < 0.5 * dial_bore or r - room > rim))
    reach = holes[-1] + 0.5 * LOAD_HOLE + HOLE_EDGE if holes else rim
    # the section from the margin at the cup's buckling torque (arm_torque, arm_section), the bar no wider
    # than the pad it leaves
    T, d = arm_torque(model), SCREWS[hk.load_screw].diameter
    r0, R = 0.5 * hk.load_disc, max(holes) if holes else reach
    thickness = _arm_thickness(hk.load_screw, INSERT[hk.load_screw][1], arm_section(T, r0, R, n, circle, d)[0])
    z_arm = hk.z_load - thickness
    z_dial = hk.z_load + GAP
    w = arm_section(T, r0, R, n, circle, d, thickness)[1]
    width = min(math.ceil(10 * w - 1e-9) / 10, hk.load_disc)
    return MeasuringDims(
        pad=hk.load_disc, thickness=thickness, width=width, reach=round(reach, 2),
        pointer=round(POINTER_WIDTH * width, 1), load_holes=holes, load_hole=LOAD_HOLE, bolts=(n, round(clear, 2), circle),
        centre=round(hk.centre_bore + 2 * p["hole_clearance"], 2) if hk.centre_bore > 0 else 0.0,
        screw=hk.load_screw, screw_length=_screw_length(hk.load_screw, thickness, INSERT[hk.load_screw][1]),
        dial_bore=dial_bore, dial_outside=dial_outside, dial_height=round(hk.z_web + DIAL_GRIP - z_dial, 3),
        z_dial=round(z_dial, 4), z_arm=round(z_arm, 4), vernier_span=(VERNIER - 1) * MAIN_PITCH,
        head_span=(VERNIER - 1) * MAIN_PITCH + 2 * HEAD_MARGIN)


def arm_print_size(model) -> tuple[float, float, float]:
    """The arm as it lies on the bed: in x from the pad's or the head's back (the head's corners at
    rim sin(head_span / 2)) to the bar's reach; in y from the pad's back to the head at the dial's rim."""
    md = measuring_dims(model)
    back = max(0.5 * md.pad, md.rim * math.sin(math.radians(0.5 * md.head_span)))
    return (back + md.reach, 0.5 * md.pad + md.rim, md.thickness)


def _arm_use(md: MeasuringDims) -> str:
    holes = ", ".join(f"{r:g}" for r in md.load_holes)
    return (f"bolts to the output hub's load face; load holes at {holes} mm from the axis (torque = force x "
            f"radius); its pointer's vernier reads the dial to {md.resolution_arcmin:g} arcmin; print flat")


register(
    Part(name="torque_arm", kind=Kind.PRINTED, order=86, template="torque_arm.scad.j2", library=("measuring.scad",),
         material=petg, orientation="flat", supports="none", print_size=arm_print_size,
         mesh=True, profile_2d=False,
         placement=lambda m, ph: [("torque_arm", "torque arm", part_file("torque_arm"),
                                   # not a body of revolution (on_axis False), though it turns about the axis
                                   with_output(m, ph) @ Placement3D(False, measuring_dims(m).z_arm).matrix(), False)],
         bom=lambda m: [row("print", "torque arm", 1, f"torque_arm.stl, {RIGID}", _arm_use(measuring_dims(m))),
                        row("buy", f"socket head cap screw {m.housing.load_screw} x {measuring_dims(m).screw_length}",
                            m.housing.load_bolts[0], "socket head cap screw (DIN 912), steel 8.8 or stainless A2",
                            f"torque arm onto the output hub's load inserts, through {measuring_dims(m).thickness:g} mm",
                            designation=f"ISO 4762 {m.housing.load_screw} x {measuring_dims(m).screw_length}")],
         bom_order=86,
         guide=(GuideStep(105, "torque arm and dial", ("torque_arm", "arm_screws", "dial"),
                          ("torque_arm", "arm_screws", "dial"), alone=False, cut=False),),
         coupons=("coupon_bearing", "coupon_screw"), machined=False),
    Part(name="dial", kind=Kind.PRINTED, order=87, template="dial.scad.j2", library=("measuring.scad",),
         material=petg, orientation="flat", supports="none",
         print_size=lambda m: (measuring_dims(m).dial_outside, measuring_dims(m).dial_outside,
                               measuring_dims(m).dial_height),
         mesh=True, profile_2d=False,
         placement=lambda m, ph: [("dial", "dial", part_file("dial"),
                                   Placement3D(False, measuring_dims(m).z_dial).matrix(), True)],
         bom=lambda m: [row("print", "dial", 1, f"dial.stl, {RIGID}",
                            f"pushed over the rim of the housing's flange, down to {GAP:g} mm above the torque arm: the main "
                            f"scale ({MAIN_PITCH:g} deg grooves on its rim) the arm's vernier reads; print flat")],
         bom_order=87, guide=(), coupons=("coupon_bearing",), machined=False),
)
