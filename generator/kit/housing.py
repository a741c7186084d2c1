"""The gearbox around the gears: housing, motor mount, output bearing and output hub [mm].

Computed from a :class:`~generator.kit.model.GearModel` (numbers only, no files). One axis by
construction: every part that carries another registers on a cylinder of the part below it,
so the motor, the circular spline and the output bearing share the housing's axis:

* the **housing** is one body of revolution (printed web down): a thin outer tube whose bore
  is the circular spline's outside diameter plus ``printing.centring_clearance``, a ledge with heat-set inserts
  that the circular spline's mounting holes bolt onto, and at the output end a web with the
  output bearing's seat (the bearing's outer race sits on the web's lip);
* the **motor mount** is a plate with the NEMA 17 pattern and the pilot boss's hole, on a
  skirt that presses the circular spline onto the ledge and grips the housing tube's outside;
  with ``shaft = "hex"`` the same plate holds an input bearing for the hand crank instead;
* the **output hub** is a journal in the two output bearings' bores on a load disc with the
  load bolt pattern (blind insert holes from the load face); the cup's hub bolts onto it with
  the cup's six screws through the journal into heat-set inserts in the load disc (each pressed
  in from the load face up to its hole's ceiling, so the screw's pull bears on that step), and
  three printed **bearing spacers** clamp both inner races between hub and load disc;
* the **output stage** is a pair of the same thin-section bearings either side of the housing's
  shoulder (its lip): the upper one (``output_bearing``) sits on the shoulder from inside, the
  lower one (``output_bearing_lower``) against it from below. The inner races are clamped at the
  shoulder's own spacing, so a pull on the output is held by the upper bearing's outer race on
  the shoulder, a push by the lower one's: retained both ways by a shoulder, not by a press fit,
  and the pair (centres ``bearing.width + SHOULDER`` apart) carries a tilting moment;
* the **mounting flange** round the housing's base (the output side, flat on the bed) has
  ``kit.mount_screw`` through-holes on a square whose side is a multiple of 20 mm (two 2020 or
  2040 rails that far apart, or four holes drilled in a plate), the heads on the flange's top,
  reachable beside the tube with the motor on.

The assembly frame is model.placements': z = 0 is the flexspline cup's bottom, z up towards
the wave generator and the motor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from generator.foundation.catalogue import BEARINGS, SCREW_LENGTHS, SCREWS, Bearing, bearing
from generator.foundation.errors import GeometryError
from generator.kit.clamp import INSERT, KEY_POCKET, RUN_GAP, SET_SCREW_LENGTHS, ClampDims, clamp_dims  # noqa: F401 (re-exported)
from generator.kit.dims import Placement3D
from generator.kit.model import GearModel, part_placements, wave_generator_parts

#: NEMA 17 face (NEMA ICS 16): M3 holes on a 31 mm square, a 22 mm pilot boss 2 mm high, a 5 mm shaft
#: 24 mm long from the face (the common stepper's; the pilot boss included). The dual-shaft motor the
#: kit's knob needs (generator/kit/parts/input.py): the common 40 mm body (34 to 48 mm are sold) and a
#: rear shaft of at least 10 mm from the body's back (dual-shaft 17HS motors: 10 to 24 mm). Its
#: tapped holes' thread_depth: the common 17HS motor drawings' "4 x M3, depth 4.5" (the motor screws'
#: 1.33 d, not the kit's 1.5 d, is this limit: tests/test_placements.py ENGAGE).
NEMA17 = {"hole_square": 31.0, "screw": "M3", "pilot": 22.0, "pilot_height": 2.0, "shaft": 5.0,
          "body": 42.3, "thread_depth": 4.5, "shaft_length": 24.0, "body_length": 40.0, "rear_shaft": 10.0}
#: Radial clearance of the centring fits (circular spline in the housing tube, skirt on the tube) by
#: default [mm]: printing.centring_clearance (diametral) defaults to twice it.
CS_FIT = 0.1
#: The cup's bottom turns over the housing's web: the bearing spacers keep this much between them.
SPACER = 3.5
#: Thickness of the housing's web (the bearing lip), its tube wall and the output bearing's seat ring [mm].
WEB = 3.0
TUBE_WALL = 1.6
SEAT_WALL = 2.4
#: How far the bearing's lip reaches in over the outer race [mm] (the outer ring is thicker than this).
LIP = 2.0
#: Depth of the ledge the circular spline sits on, and its 45 deg support cone below [mm].
LEDGE = 9.0
#: Room kept under the circular spline's screws' tips in the ledge's blind insert holes, so that a
#: screw clamps with its head and never bottoms on the hole's floor [mm].
LEDGE_TIP = 0.5
#: Motor plate thickness; the room kept above the wave generator for the motor screws' heads [mm].
PLATE = 5.0
#: How far short of the NEMA 17's tapped holes' end (NEMA17 thread_depth, 4.5 mm) a motor screw
#: stops, so that it never bottoms and clamps the plate [mm]: 4.0 mm of M3 thread, 1.33 d, is the
#: most the motor's holes allow (the issue's 1.5 d would be 4.5 mm, the whole hole).
MOTOR_TIP = 0.5
#: The hand crank's input base: the lip on its outer face that the input bearing's outer race sits
#: against (LIP over the race, this thick), so the wave generator pushing up through the crank's
#: collar and the inner race cannot push the bearing out of its seat [mm].
INPUT_LIP = 1.5
#: Load disc of the output hub: least thickness [mm] (more where the blind load holes or the hub
#: bolts' screws need it).
LOAD_DISC = 6.0
#: Least thread of the cup's hub bolts in their heat-set inserts, in nominal diameters d (issue 17:
#: every thread in a printed part's insert or nut engaged by 1.5 d; a 5.7 mm M3 insert holds 1.9 d).
HUB_ENGAGE = 1.5
#: Floor left under the output hub's blind load holes: three 0.4 mm layers [mm].
LOAD_FLOOR = 1.2
#: Room past a load insert's end in its blind hole: a load screw reaching the insert's end still
#: stops this far above the hole's floor (the insert's length is the most thread a load screw may
#: put into the hub) [mm].
LOAD_TIP = 0.5
#: The housing's shoulder between the two output bearings: as thick as a bearing spacer, so that the
#: middle spacer clamps the inner races exactly the shoulder's thickness apart (no float, no preload).
SHOULDER = SPACER
#: Mounting flange round the housing's base, one plate with the web under the tube: thickness (8 mm
#: keeps the web's deflection under the output's rated axial force a fraction of RUN_GAP and its
#: bending stress under PETG's fatigue strength: generator.kit.output_load); the bolt square's side
#: is a multiple of MOUNT_PITCH (the T-slot pitch of 2020/2040 extrusions) [mm].
FLANGE = 8.0
MOUNT_PITCH = 20.0


@dataclass(frozen=True)
class ScrewSpec:
    """One kind of screw of the kit: its stack (what it clamps) checked against its length [mm]."""

    item: str
    qty: int
    size: str
    length: int
    grip: float              # clamped parts' thickness
    engage: tuple[float, float]   # least and most thread length beyond the grip that works
    use: str


@dataclass(frozen=True)
class HousingKit:
    """Every dimension of the housing kit [mm] and where its parts sit (assembly frame)."""

    bearing: Bearing                  # the output bearing
    seat: float                       # seat bore diameter (bearing OD + printing.seat_fit)
    journal: float                    # output hub journal (bearing bore - printing.journal_fit)
    lip: float                        # web bore diameter (the lip over the outer race)
    cs_outside: float                 # circular spline outside diameter
    bolt_circle: float                # circular spline mounting holes: circle diameter
    bolt_count: int
    insert: tuple[float, float]       # ledge hole: insert hole diameter and insert length (or the tapped hole, 1.5 d)
    tube_bore: float                  # housing tube bore: cs_outside + printing.centring_clearance
    outside: float                    # housing outside diameter
    ledge_bore: float                 # ledge inner diameter (clears the deformed cup)
    z_web: float                      # housing's lowest face (the web's bottom), assembly frame
    z_bearing: float                  # the output bearing's lower face
    z_ledge: float                    # the ledge's top face = the circular spline's lower face
    ledge_depth: float                # depth of the ledge and of its insert holes
    z_tube_top: float                 # the housing tube's top
    z_cs_top: float                   # the circular spline's top face (the skirt presses on it)
    # motor mount
    plate_z: float                    # motor plate's lower face (assembly frame)
    plate: float                      # plate thickness
    skirt_bore: float                 # skirt's inner diameter where it presses on the circular spline
    skirt_outside: float
    grip_bore: float                  # the skirt's bore round the housing tube: outside + printing.centring_clearance
    skirt_grip: float                 # how far the skirt reaches down over the housing tube
    pilot: float                      # pilot hole (NEMA 17 boss + hole_clearance), or input bearing seat
    motor_holes: tuple[float, float]  # hole square, hole diameter (0 for the hand crank base)
    input_bearing: Bearing | None     # hand crank: the input bearing in the base plate
    # output hub
    hub_bolts: tuple[int, float, float]   # the cup's hub bolts: count, hole, circle
    hub_insert: tuple[float, float]   # their heat-set inserts: hole (through the load disc) and insert length
    load_disc: float                  # load disc diameter
    load_thickness: float
    z_load: float                     # load disc's lower face (the load face)
    load_bolts: tuple[int, float, float]  # load pattern: count, insert hole, circle diameter
    load_screw: str
    centre_bore: float
    spacer_outside: float             # bearing spacers: the inner race's land
    spacer_inside: float
    spacer_height: float
    ledge_tapped: bool = False        # True: no room for inserts, the screws thread into the ledge's holes
    screws: tuple[ScrewSpec, ...] = ()
    placements: dict = field(default_factory=dict)
    seat_wall: float = SEAT_WALL      # the housing's wall round the output bearing's seat
    clamp: ClampDims | None = None    # the wave generator's set-screw clamp on the motor shaft
    # the output stage's second bearing and the mounting flange
    z_bearing_lower: float = 0.0      # the lower output bearing's lower face (= z_web: flush with the base)
    shoulder: float = SHOULDER        # the shoulder (lip) between the two output bearings
    flange: float = FLANGE            # mounting flange thickness
    flange_outside: float = 0.0       # mounting flange diameter
    mount_screw: str = "M4"           # kit.mount_screw
    mount_holes: tuple[int, float, float] = (4, 0.0, 0.0)   # count, through-hole, circle diameter (square's diagonal)
    mount_square: float = 0.0         # the holes' square side
    load_depth: float = 0.0           # the output hub's blind load holes: depth from the load face
    load_screw_max: float = 0.0       # most thread a load screw may put into the hub, from the load face
    screw_axis_z: float = 0.0         # the clamp's set screw axis, assembly frame
    shaft_tip_z: float = 0.0          # the motor shaft's end (NEMA17 shaft_length below the motor's face)
    shaft_flat: float = 0.0           # how far the shaft's D-flat must run from its end (the D-bore it enters)
    input_lip: tuple[float, float] | None = None   # hand crank: the input seat's lip (hole, thickness) on the outer face
    motor_spot: tuple[float, float] = (0.0, 0.0)   # the motor screws' counterbores in the plate's inner face: diameter, depth

    @property
    def output_axis_height(self) -> float:
        return self.z_bearing + 0.5 * self.bearing.width

    @property
    def bearing_spacing(self) -> float:
        """Distance between the two output bearings' centres [mm]: the lever of a tilting moment."""
        return round(self.bearing.width + self.shoulder, 4)

    @property
    def run_gap(self) -> float:
        """The running gap between turning and standing parts (generator.kit.clamp.RUN_GAP) [mm]."""
        return RUN_GAP

    @property
    def load_floor(self) -> float:
        """The floor under the output hub's blind load holes [mm]."""
        return round(self.load_thickness - self.load_depth, 4)

    @property
    def mount_bolt(self):
        """The mounting screw's catalogue sizes (:class:`~generator.foundation.catalogue.Screw`)."""
        return SCREWS[self.mount_screw]

    @property
    def mount_spec(self) -> ScrewSpec:
        """The mounting screws (the last of :attr:`screws`)."""
        return next(s for s in self.screws if s.use.startswith("mounting"))


def output_bearing(hub_bolts: tuple[int, float, float], hub_diameter: float, wall: float) -> Bearing:
    """The smallest 68xx thin-section bearing whose bore takes a journal around the cup's hub bolts.

    The journal (bore - fit) must hold the bolt holes with `wall` (two nozzle widths) to its surface;
    the inner race's land d + (D - d) / 4 (where the spacers press) must lie under the cup's hub, so
    that the hub clamps it. Where no bearing fits, the field named is the one to change: the nozzle
    when a bearing would fit with thinner walls, else the gear's size.
    """
    _, hole, circle = hub_bolts
    need = circle + hole + 2 * wall
    table = sorted((b for b in BEARINGS.values() if b.series.startswith("68")), key=lambda b: b.bore)
    for b in table:
        if b.bore - 0.2 >= need and b.inner_race <= hub_diameter:
            return b
    under = [b for b in table if b.inner_race <= hub_diameter and b.bore - 0.2 >= circle + hole]
    if under:   # the walls round the bolt holes are what does not fit: at most this nozzle
        nozzle_max = (under[-1].bore - 0.2 - circle - hole) / 4
        raise GeometryError(f"printing.nozzle: the printed kit's output bearing does not fit: its journal's walls of "
                            f"two nozzle widths ({wall:g} mm) round the cup's hub bolts need a bore of {need:.1f} mm, "
                            f"more than the {under[-1].name}'s {under[-1].bore:g} mm under the cup's {hub_diameter:g} "
                            f"mm hub; allowed: a nozzle of at most {math.floor(nozzle_max * 100) / 100:g} mm, or a "
                            f"larger pitch diameter (module x teeth)")
    # The hub is 0.35 of the pitch diameter (generator.kit.model.cup_dims): only a larger gear makes room.
    raise GeometryError(f"flexspline.module: the printed kit's output bearing does not fit: no thin-section (68xx) "
                        f"bearing has a bore of {need:.1f} mm or more with its inner race under the cup's "
                        f"{hub_diameter:g} mm hub; allowed: a larger pitch diameter (module x teeth), or a smaller "
                        f"printing.screw for the hub bolts")


def wave_generator_top(gs, cup) -> float:
    """The highest point of a gear set's wave generator in the assembly [mm] (towards the motor)."""
    wp = wave_generator_parts(gs, gs.curve())
    wg = part_placements(gs, cup, wp)[0]["wave_generator"]
    return wg.z if wg.flip else wg.z + wp.height


def housing_kit(model: GearModel) -> HousingKit:
    """Dimensions of the housing kit from the gear model (see the module docstring for the layout)."""
    gs = model.gear_set
    p = gs.printing
    wp, cup, kit = model.wave_parts, model.cup, model.kit
    screw = SCREWS[p["screw"]]
    wall = 2 * p["nozzle"]
    seat_fit, journal_fit = p["seat_fit"], p["journal_fit"]   # bearing seats (holes), journals (pegs)
    clear = p["hole_clearance"]
    cs = model.circular_spline
    rf = cs.root_radius
    R = rf + model.cs_rim_width
    bolt_circle = rf + R                        # circular_spline.scad's default circle: mid-rim
    n_cs, hole_cs = model.cs_bolts
    insert = INSERT[screw.name]
    L, W = cup.length, gs["flexspline.width"]
    # The ledge's top is the tooth ring's lower end, where the cup's taper under the teeth begins:
    # it clears the deformed tooth tips (w0 outside the round ones) by 0.5 mm.
    cup_out = gs.tooth.tip_radius + gs.max_deformation
    ledge_bore = round(2 * (cup_out + 0.5), 2)
    tapped = False
    if 0.5 * bolt_circle - 0.5 * insert[0] - 0.5 * ledge_bore < wall:
        # A narrow rim: no room for an insert, the screws form their own thread in a printed hole of
        # 0.85 d (a common thread-forming pilot in PETG), engaged over at least 1.5 d.
        tapped = True
        insert = (round(0.85 * screw.diameter, 2), round(1.5 * screw.diameter, 2))
        if 0.5 * bolt_circle - 0.5 * insert[0] - 0.5 * ledge_bore < wall:
            raise GeometryError(f"circular_spline.rim_width: the housing's screw holes ({insert[0]:g} mm) on the "
                                f"{bolt_circle:.1f} mm circle need {wall:g} mm of ledge outside the flexspline's "
                                f"{ledge_bore:.1f} mm clearance: widen the rim")
    centring = p["centring_clearance"]          # diametral: the tube round the circular spline, the skirt round the tube
    tube_bore = round(2 * R + centring, 2)
    outside = round(tube_bore + 2 * TUBE_WALL, 2)

    b = output_bearing(cup.bolts, cup.hub_diameter, wall)
    seat = round(b.outside + seat_fit, 3)            # a firm push fit on the outer race (printed holes shrink)
    journal = round(b.bore - journal_fit, 3)
    lip = round(b.outside - 2 * LIP, 2)
    # two output bearings either side of the shoulder, the lower one flush with the housing's base
    z_bearing_top = -SPACER
    z_bearing = z_bearing_top - b.width
    z_lower = z_bearing - SHOULDER - b.width
    z_web = z_lower
    z_load_top = z_web - SPACER                 # the lower spacer spans the running gap under the base
    insert_load = INSERT[screw.name]
    load_depth = round(insert_load[1] + LOAD_TIP, 2)      # the insert, and room for the screw's tip past it
    load_thickness = round(max(LOAD_DISC, load_depth + LOAD_FLOOR), 2)
    # the cup's hub bolts reach through the journal into inserts whose top is the disc's top (the
    # pocket's ceiling): the shortest stock screw with HUB_ENGAGE d in the insert; the disc is made
    # thicker where that screw's tip would leave its load face (0.3 mm of it kept under the tip).
    # Their heads clamp the spacer's foot on the cup's hub: the foot is in their grip.
    hub_insert = INSERT[screw.name]
    hub_grip = kit.foot + cup.hub_thickness + (0.0 - z_load_top)
    hub_len = next((L_ for L_ in SCREW_LENGTHS if L_ >= hub_grip + HUB_ENGAGE * screw.diameter - 1e-9), None)
    if hub_len is None:
        raise GeometryError(f"printing.screw: no stock {screw.name} length reaches {HUB_ENGAGE:g} d into the output "
                            f"hub's inserts through the {hub_grip:.1f} mm hub stack (the longest is "
                            f"{SCREW_LENGTHS[-1]} mm); allowed: a smaller printing.screw, or a smaller gear")
    load_thickness = round(max(load_thickness, hub_insert[1], hub_len - hub_grip + 0.3), 2)
    z_load = z_load_top - load_thickness
    if SPACER < RUN_GAP:
        raise GeometryError("internal: the lower bearing spacer must span a running gap")

    # the circular spline sits on the ledge at the tooth ring's height; the tube stops 0.2 mm below
    # its top face, so the motor mount's skirt always presses the circular spline, not the tube.
    z_ledge = model.placements["circular_spline"].z
    z_cs_top = z_ledge + W
    z_tube_top = z_cs_top - 0.2
    # The motor plate clears the wave generator's highest point by the motor screws' heads.
    # With several kit.wave_generators the plate clears the highest of them: one motor mount for all.
    wg = model.placements["wave_generator"]
    wg_top = max(wave_generator_top(g, cup) for g in gs.variants.values()) if gs.variants else \
        (wg.z if wg.flip else wg.z + wp.height)
    plate_z = round(max(z_cs_top, wg_top) + RUN_GAP + screw.head_height + 0.5, 2)
    skirt_bore = round(bolt_circle + hole_cs + 2 * wall, 2)
    grip_bore = round(outside + centring, 4)
    skirt_outside = round(grip_bore + 2 * TUBE_WALL, 2)
    skirt_grip = 4.0
    hex_input = wp.input.kind == "hex"
    if hex_input:
        ib = bearing("608")
        pilot = round(ib.outside + seat_fit, 3)
        # the bearing flush with the plate's inner face, on a lip at its outer face
        plate = max(PLATE, ib.width + INPUT_LIP)
        input_lip = (round(ib.outside - 2 * LIP, 2), round(plate - ib.width, 4))
        motor_holes = (0.0, 0.0)
    else:
        ib, input_lip = None, None
        pilot = round(NEMA17["pilot"] + clear, 2)
        plate = PLATE
        motor_holes = (NEMA17["hole_square"], round(SCREWS[NEMA17["screw"]].diameter + clear, 2))
    motor_spot = (0.0, 0.0)
    if not hex_input:
        # the longest stock screw that stops MOTOR_TIP short of the motor's holes' end, its head sunk in a
        # counterbore so that it reaches exactly that far (no stock M3 is plate + 4 mm = 9 mm long)
        m3 = SCREWS[NEMA17["screw"]]
        reach = NEMA17["thread_depth"] - MOTOR_TIP
        L_m = max(L_ for L_ in SCREW_LENGTHS if L_ <= plate + reach + 1e-9)
        depth = round(plate + reach - L_m, 2)
        if depth > 0:
            motor_spot = (round(m3.head_diameter + clear, 2), depth)

    # output hub: the load pattern is on a circle outside the bearing's lip, inserts from the load face
    load_disc = round(max(lip + 2 * (insert_load[0] + 2 * wall) + 2.0, 0.6 * b.outside + 30.0), 1)
    load_disc = min(load_disc, round(tube_bore - 4.0, 1))
    load_circle = round(load_disc - insert_load[0] - 2 * (wall + 1.0), 1)
    centre_bore = wp.input.diameter if not hex_input else 0.0
    # 0.3 mm over the journal, or over the bore where the journal is thinner (printing.journal_fit > 0):
    # a journal pressed into the bore (journal_fit < -0.3 mm) would otherwise run into the spacers
    spacer_in = round(max(b.bore, journal) + 0.3, 2)
    spacer_out = round(b.inner_race, 2)
    if spacer_out - spacer_in < 2 * wall - 1e-9:
        spacer_out = round(spacer_in + 2 * wall, 2)

    # the mounting flange: kit.mount_screw through-holes on a square of a whole number of T-slot
    # pitches, each head clear of the housing tube (1 mm) and of the motor mount's skirt (0.5 mm), so
    # that a screw goes in straight from above and its key reaches it with the motor on
    ms = SCREWS[gs["kit.mount_screw"]]
    r_min = max(0.5 * outside + 0.5 * ms.head_diameter + 1.0, 0.5 * skirt_outside + 0.5 * ms.head_diameter + 0.5)
    square = MOUNT_PITCH * math.ceil(round(math.sqrt(2) * r_min / MOUNT_PITCH, 9))
    mount_circle = round(square * math.sqrt(2), 4)
    mount_hole = round(ms.diameter + clear, 2)
    flange_outside = round(mount_circle + ms.head_diameter + 4.0, 1)

    screws = kit_screws(model, screw, cup, b, plate, plate_z, z_cs_top, W, n_cs, insert, z_load_top, z_load,
                        load_thickness, ms, motor_spot[1])
    # the set-screw clamp: where its axis and the motor shaft's end are in the assembly
    tip_z = round(plate_z + plate - NEMA17["shaft_length"], 4) if not hex_input else 0.0
    clamp = None if hex_input else clamp_dims(gs, wp, None if wg.flip else tip_z - wg.z)
    axis_z, flat_len = 0.0, 0.0
    if clamp is not None:
        axis_z = round(wg.z - (wp.plate + clamp.screw_z) if wg.flip else wg.z + clamp.screw_z, 4)
        bore_top = wg.z if wg.flip else wg.z + wp.height     # the D-bore's end towards the motor
        flat_len = round(bore_top - tip_z, 2)
    places = {
        "housing": Placement3D(False, z_web),
        # printed plate down (the motor's face on the bed), turned over onto the housing
        "motor_mount": Placement3D(True, plate_z + plate),
        "output_hub": Placement3D(False, z_load),
        "bearing_spacer_top": Placement3D(False, z_bearing_top),
        "bearing_spacer_middle": Placement3D(False, z_bearing - SHOULDER),
        "bearing_spacer_bottom": Placement3D(False, z_load_top),
    }
    k = HousingKit(
        bearing=b, seat=seat, journal=journal, lip=lip, cs_outside=round(2 * R, 4), bolt_circle=round(bolt_circle, 4),
        bolt_count=n_cs, insert=insert, tube_bore=tube_bore, outside=outside, ledge_bore=ledge_bore,
        z_web=z_web, z_bearing=z_bearing, z_ledge=z_ledge, ledge_depth=LEDGE, z_tube_top=z_tube_top, z_cs_top=z_cs_top,
        plate_z=plate_z, plate=plate, skirt_bore=skirt_bore, skirt_outside=skirt_outside, grip_bore=grip_bore,
        skirt_grip=skirt_grip,
        pilot=pilot, motor_holes=motor_holes, motor_spot=motor_spot, input_bearing=ib,
        hub_bolts=cup.bolts, hub_insert=hub_insert, load_disc=load_disc, load_thickness=load_thickness, z_load=z_load,
        load_bolts=(4, insert_load[0], load_circle), ledge_tapped=tapped, load_screw=screw.name, centre_bore=centre_bore,
        spacer_outside=spacer_out, spacer_inside=spacer_in, spacer_height=SPACER, screws=screws,
        clamp=clamp, screw_axis_z=axis_z, shaft_tip_z=tip_z, shaft_flat=flat_len,
        z_bearing_lower=z_lower, shoulder=SHOULDER, flange=FLANGE, flange_outside=flange_outside,
        mount_screw=ms.name, mount_holes=(4, mount_hole, mount_circle), mount_square=square,
        load_depth=load_depth, load_screw_max=round(load_depth - LOAD_TIP, 2),
        placements=places, input_lip=input_lip)
    check_fits(k, model)
    return k


def kit_screws(model, screw, cup, b, plate, plate_z, z_cs_top, W, n_cs, insert, z_load_top, z_load, load_thickness,
               mount, spot=0.0):
    """Every screw of the kit with its length, each checked against the stack it goes through."""
    out = []

    def pick(grip, lo, hi, what):
        for L in SCREW_LENGTHS:
            if grip + lo <= L <= grip + hi:
                return L
        if what == "circular spline stack" and grip + lo > SCREW_LENGTHS[-1]:
            # the stack, not the screw, is what is wrong: the tooth ring's width is in its grip
            w_max = SCREW_LENGTHS[-1] - lo - (grip - W)
            raise GeometryError(f"flexspline.width: the circular spline stack is {grip:.1f} mm thick, more than the "
                                f"longest stock {screw.name} screw ({SCREW_LENGTHS[-1]} mm) holds with {lo:.1f} mm of "
                                f"thread beyond it; allowed: a width of at most {w_max:.1f} mm, got {W:g}")
        field, name = ("kit.mount_screw", mount.name) if what == "mounting flange" else ("printing.screw", screw.name)
        raise GeometryError(f"{field}: no stock {name} length fits the {what} (grip {grip:.1f} mm, "
                            f"{lo:.1f} to {hi:.1f} mm of thread beyond it)")

    # circular spline: motor plate + air + circular spline, into the ledge's inserts (at least 70 % of the
    # insert engaged, at most to 0.5 mm above the insert hole's floor)
    grip = (plate_z + plate) - (z_cs_top - W)
    lo, hi = 0.7 * insert[1], LEDGE - LEDGE_TIP     # a tapped hole: insert[1] is 1.5 d
    out.append(ScrewSpec(f"socket head cap screw {screw.name} x {pick(grip, lo, hi, 'circular spline stack')}",
                         n_cs, screw.name, pick(grip, lo, hi, ""), grip, (lo, hi),
                         "motor mount and circular spline onto the housing's inserts"))
    # cup hub to output hub: the spacer's foot + hub + journal, into the load disc's inserts (their top
    # is the disc's top): at least HUB_ENGAGE d in the insert, the tip 0.3 mm inside the load face
    # (housing_kit sized the disc)
    grip = model.kit.foot + cup.hub_thickness + (0.0 - z_load_top)
    lo, hi = HUB_ENGAGE * screw.diameter, load_thickness - 0.3
    out.append(ScrewSpec(f"socket head cap screw {screw.name} x {pick(grip, lo, hi, 'hub stack')}", cup.bolts[0],
                         screw.name, pick(grip, lo, hi, ""), grip, (lo, hi),
                         "flexspline hub onto the output hub, heads on the spacer's foot inside the cup, into the load disc's inserts"))
    if model.wave_parts.input.kind != "hex":
        # the heads in `spot` deep counterbores: the thread reaches the motor's holes' depth less MOTOR_TIP
        # (4.0 of 4.5 mm, 1.33 d: the motor's limit), never onto the hole's end (0.3 mm)
        m3 = SCREWS[NEMA17["screw"]]
        lo, hi = NEMA17["thread_depth"] - MOTOR_TIP, NEMA17["thread_depth"] - 0.3
        L = pick(plate - spot, lo, hi, "NEMA 17 face")
        out.append(ScrewSpec(f"socket head cap screw {m3.name} x {L}", 4, m3.name, L, round(plate - spot, 4), (lo, hi),
                             f"NEMA 17 onto the motor mount (heads under the plate, in {spot:g} mm counterbores; "
                             f"{lo:g} mm into the motor's {NEMA17['thread_depth']:g} mm deep holes, "
                             f"{lo / m3.diameter:.2f} d: the motor's limit, {MOTOR_TIP:g} mm short of their end)"))
    # mounting: through the flange into the maker's plate (tapped) or a T-nut, 1.5 d to 3 d of thread
    # (the stock lengths 12, 16, 20 leave no M3 between 1.5 d and 2.5 d beyond an 8 mm flange)
    lo, hi = 1.5 * mount.diameter, 3.0 * mount.diameter
    L = pick(FLANGE, lo, hi, "mounting flange")
    out.append(ScrewSpec(f"socket head cap screw {mount.name} x {L}", 4, mount.name, L, FLANGE, (lo, hi),
                         "mounting: the housing's flange onto a plate (tapped, or nuts under it) or T-nuts in "
                         "2020/2040 slots, heads on the flange"))
    return tuple(out)


def check_fits(k: HousingKit, model: GearModel) -> None:
    """Geometric checks that keep the kit buildable (raise GeometryError naming the cause)."""
    wall = 2 * model.gear_set["printing.nozzle"]
    if 0.5 * k.journal - 0.5 * (k.hub_bolts[2] + k.hub_bolts[1]) < wall - 1e-9:
        raise GeometryError("internal: the output hub's journal is too thin around the hub bolts")
    # hd_housing() and hd_motor_mount() (scad/housing.scad) assert these; the same limits here, so that
    # a gear set every command accepts renders (the design's property test renders random ones).
    if not (k.lip < k.seat and 0.5 * k.seat + k.seat_wall < 0.5 * k.ledge_bore):
        raise GeometryError(f"flexspline.module: the output bearing's {k.seat:g} mm seat and its {k.seat_wall:g} mm wall "
                            f"reach the {k.ledge_bore:g} mm ledge bore round the cup; allowed: a larger pitch "
                            f"diameter (module x teeth)")
    if not (k.z_ledge - k.z_web - k.ledge_depth - 0.5 * (k.tube_bore - k.ledge_bore) > k.z_bearing - k.z_web
            and k.z_ledge < k.z_tube_top):
        raise GeometryError(f"flexspline.module: the housing's ledge for the circular spline and its support cone "
                            f"({0.5 * (k.tube_bore - k.ledge_bore):.2f} mm deep) do not fit above the output "
                            f"bearing's web; allowed: a larger gear (a longer cup)")
    if not (0.5 * (k.bolt_circle - k.insert[0]) > 0.5 * k.ledge_bore and
            0.5 * (k.bolt_circle + k.insert[0]) < 0.5 * k.tube_bore):
        raise GeometryError(f"circular_spline.rim_width: the housing's {k.insert[0]:g} mm screw holes on the "
                            f"{k.bolt_circle:g} mm circle do not lie in its ledge ({k.ledge_bore:g} to "
                            f"{k.tube_bore:g} mm); allowed: a wider rim")
    if not 0.5 * k.bolt_circle + 0.5 * model.cs_bolts[1] < 0.5 * k.skirt_bore:
        raise GeometryError(f"circular_spline.rim_width: the circular spline's {model.cs_bolts[1]:g} mm bolt holes on the "
                            f"{k.bolt_circle:g} mm circle reach out of the motor mount's {k.skirt_bore:g} mm skirt; "
                            f"allowed: a narrower rim, or a smaller printing.screw")
    if k.motor_holes[0] and not k.motor_holes[0] / math.sqrt(2) - 0.5 * k.motor_holes[1] > 0.5 * k.pilot:
        raise GeometryError("wave_generator.shaft: the motor's screw holes reach its pilot hole")
    # hd_output_hub() (scad/housing.scad) asserts these four; the same limits here, on the user's fields.
    screw = model.gear_set["printing.screw"]
    pocket = 0.5 * k.hub_bolts[2] + 0.5 * k.hub_insert[0]   # the hub bolts' insert holes' outer edge
    if not pocket < 0.5 * k.journal:
        raise GeometryError(f"printing.screw: the {screw} insert holes of the flexspline's hub bolts ({k.hub_insert[0]:g} "
                            f"mm on the {k.hub_bolts[2]:g} mm circle) reach out of the output hub's "
                            f"{k.journal:g} mm journal; allowed: a smaller printing.screw, or a larger gear")
    if not k.hub_insert[1] <= k.load_thickness + 1e-9:
        raise GeometryError("internal: the hub bolts' inserts are longer than the load disc is thick")
    if not k.hub_bolts[1] < k.hub_insert[0]:    # the insert stops at its hole's ceiling, the journal's face
        most = k.hub_insert[0] - SCREWS[screw].diameter - 0.01
        raise GeometryError(f"printing.hole_clearance: the flexspline's hub bolt holes ({k.hub_bolts[1]:g} mm) are not "
                            f"narrower than the output hub's insert holes under them ({k.hub_insert[0]:g} mm), so the "
                            f"inserts have nothing to stop on; allowed: at most {math.floor(most * 100) / 100:g} mm, "
                            f"got {model.gear_set['printing.hole_clearance']:g}")
    if not (0.5 * (k.load_bolts[2] - k.load_bolts[1]) > pocket and
            0.5 * (k.load_bolts[2] + k.load_bolts[1]) < 0.5 * k.load_disc):
        raise GeometryError(f"printing.screw: the output hub's {k.load_bolts[0]} load bolt holes "
                            f"({k.load_bolts[1]:g} mm on the {k.load_bolts[2]:g} mm circle) do not fit between the "
                            f"hub bolts' insert holes and the {k.load_disc:g} mm load disc's edge; allowed: a smaller "
                            f"printing.screw, or a larger gear")
    # hd_output_hub() builds a load hole through the disc beside the journal or blind under it, not across its edge
    if not (0.5 * (k.load_bolts[2] - k.load_bolts[1]) > 0.5 * k.journal
            or 0.5 * (k.load_bolts[2] + k.load_bolts[1]) < 0.5 * k.journal):
        raise GeometryError(f"printing.screw: the output hub's {k.load_bolts[0]} load bolt holes ({k.load_bolts[1]:g} mm "
                            f"on the {k.load_bolts[2]:g} mm circle) cross the edge of its {k.journal:g} mm journal; "
                            f"allowed: a smaller printing.screw, or a larger gear")
    if not 0.5 * k.centre_bore < 0.5 * k.hub_bolts[2] - 0.5 * k.hub_insert[0]:
        raise GeometryError(f"wave_generator.shaft_size: the output hub's {k.centre_bore:g} mm centre bore reaches the "
                            f"{screw} insert holes on the {k.hub_bolts[2]:g} mm circle; allowed: a smaller input")
    if k.clamp is not None and not k.screw_axis_z - 0.5 * k.clamp.hole >= k.shaft_tip_z + 0.5:
        raise GeometryError(f"wave_generator.type: the NEMA 17's {NEMA17['shaft_length']:g} mm shaft ends at "
                            f"z = {k.shaft_tip_z:g} mm, short of the wave generator's set screw (its hole from "
                            f"{k.screw_axis_z - 0.5 * k.clamp.hole:g} mm); allowed: a narrower flexspline.width, or "
                            f"another wave generator type")
    if k.spacer_outside > model.cup.hub_diameter + 1e-9:
        raise GeometryError("internal: the bearing spacer reaches beyond the cup's hub")
    # hd_housing() asserts the flange's holes lie in the flange outside the tube; the same limit here
    n, hole, circle = k.mount_holes
    if not (0.5 * (circle - hole) > 0.5 * k.outside and 0.5 * (circle + hole) < 0.5 * k.flange_outside):
        raise GeometryError(f"kit.mount_screw: the {k.mount_screw} mounting holes on the {circle:g} mm circle do not "
                            f"lie in the housing's {k.flange_outside:g} mm flange outside its tube")
    # the output hub passes through the mounting plate's hole: the blind load holes end inside the disc
    if not k.load_depth + LOAD_FLOOR <= k.load_thickness + 1e-9:
        raise GeometryError("internal: the output hub's blind load holes reach through the load disc")


#: The step between a coupon's variants [mm]: the kit's allowance, and this much tighter and looser.
COUPON_STEP = 0.1
#: The bearing coupon's rings (scad/coupons.scad, hd_coupon_rings()) [mm]: the wall of a seat ring and of a
#: hollow journal (the housing's seat wall), the journals' flange and its height (the bearing stops on it),
#: the rings' height, the gap between two rings on the plate (room for the Customizer's ranges: each
#: diameter +-0.5 mm, the wall up to 3.2 mm, and 0.5 mm to spare), and the smallest hole that makes a
#: journal hollow (a smaller one stays solid).
RING_WALL, RING_FLANGE, RING_FLANGE_HEIGHT, RING_HEIGHT, RING_GAP, RING_HOLE_MIN = SEAT_WALL, 2.0, 1.2, 4.0, 3.0, 6.0
#: The centring coupons' rings (hd_coupon_band_ring()): each of the three bands' height, the skirt ring's wall [mm].
BAND_HEIGHT = 2.0


#: The facet rule of the parts' templates ($fa [deg], $fs [mm] in templates/<part>.scad.j2): a coupon's ring
#: is drawn with the facets its part's circle has, so that the two are the same polygon.
PART_FACETS = {"housing": (3.0, 0.5), "motor_mount": (3.0, 0.5), "output_hub": (3.0, 0.3), "wave_generator": (3.0, 0.3)}


def scad_facets(r: float, part: str) -> int:
    """OpenSCAD's number of facets of a circle of radius r [mm] in `part` ($fn = 0):
    ceil(max(min(360 / $fa, 2 pi r / $fs), 5)) (OpenSCAD's get_fragments_from_r)."""
    fa, fs = PART_FACETS[part]
    return int(math.ceil(max(min(360.0 / fa, 2 * math.pi * r / fs), 5)))


def _ring_extent(kind: str, d: float) -> float:
    """Radius of a bearing coupon ring's outline on the bed [mm]: a seat's wall, a journal's flange."""
    return 0.5 * d + (RING_WALL if kind == "seat" else RING_FLANGE)


def _ring_hole(kind: str, d: float) -> float:
    """Hole diameter of a bearing coupon ring [mm]: a seat's bore; a journal's, its wall RING_WALL (0: solid)."""
    if kind == "seat":
        return d
    hole = d - 2 * RING_WALL
    return round(hole, 4) if hole >= RING_HOLE_MIN else 0.0


def bearing_fits(model: GearModel) -> list[dict]:
    """Every bearing seat and journal of the kit at its real size, as the parts are built [mm].

    Seats (holes, the bearing's outside D + printing.seat_fit): the housing's output bearing seat
    (HousingKit.seat) and the hand crank's input bearing seat (HousingKit.pilot). Journals (pegs,
    the bore d - printing.journal_fit): the output hub's (HousingKit.journal) and every listed wave
    generator's pegs or disk journals (WaveGeneratorParts.axle). The same size in two parts is one
    fit, naming both. Seats first, then journals, each largest first.
    """
    hk = model.housing
    # each with the facets of the circle its part draws: the housing's body of revolution takes its
    # outside's (hd_housing()), the rollers' pegs their shoulder ring's (_hd_wg_peg_carrier())
    found = [("seat", hk.bearing, hk.seat, "the housing's output bearing seat", scad_facets(0.5 * hk.outside, "housing"))]
    if hk.input_bearing is not None:
        found.append(("seat", hk.input_bearing, hk.pilot, "the input base's bearing seat",
                      scad_facets(0.5 * hk.pilot, "motor_mount")))
    found.append(("journal", hk.bearing, hk.journal, "the output hub's journal", scad_facets(0.5 * hk.journal, "output_hub")))
    by_type = model.by_type() if model.variants else {model.gear_set["wave_generator.type"]: model}
    for kind, m in by_type.items():
        wp = m.wave_parts
        if wp.bearing is not None:
            what = "pegs" if wp.kind == "rollers" else "journal"
            r = 0.5 * (wp.axle + (2 * wp.radius - wp.axle) / 4) if wp.kind == "rollers" else 0.5 * wp.axle
            found.append(("journal", wp.bearing, wp.axle, f"the {kind} wave generator's {what}",
                          scad_facets(r, "wave_generator")))
    fits: dict[tuple, dict] = {}
    for kind, b, size, where, facets in found:
        key = (kind, b.name, round(size, 4), facets)
        if key in fits:
            if where not in fits[key]["where"]:
                fits[key]["where"].append(where)
            continue
        fits[key] = {"kind": kind, "bearing": b, "size": round(size, 4), "where": [where],
                     "field": f"printing.{kind}_fit", "facets": facets}
    return sorted(fits.values(), key=lambda f: (f["kind"] != "seat", -f["size"]))


def _bearing_coupon(model: GearModel) -> dict:
    """The bearing coupon: three rings per fit of :func:`bearing_fits`, laid in rows on the bed [mm].

    A fit of size s (the part's own) with field value f gets s and s -+ 0.1 mm, tightest first: a
    seat s - 0.1, s, s + 0.1 (f - 0.1, f, f + 0.1: holes grow with f), a journal s + 0.1, s, s - 0.1
    (pegs shrink with f). The rings go left to right, a fit's three in one row where they fit one,
    a new row where the next would pass the bed's longer side (printing.build_x or build_y), rows
    from y = 0 up, each row's centres on one line; ``rings`` are
    [x, y, diameter, kind (0 seat, 1 journal), variant (1 tightest, 2 the kit's, 3 loosest), the
    facets of its part's circle, its Customizer name].
    """
    gs = model.gear_set
    p = gs.printing
    step = COUPON_STEP
    limit = max(p["build_x"], p["build_y"])
    fits, blocks, count = [], [], {"seat": 0, "journal": 0}
    for f in bearing_fits(model):
        sign = 1.0 if f["kind"] == "seat" else -1.0
        a = p[f"{f['kind']}_fit"]
        sizes = [round(f["size"] + sign * k * step, 4) for k in (-1, 0, 1)]
        count[f["kind"]] += 1
        names = [f"{f['kind']}_{count[f['kind']]}_{k + 1}" for k in range(3)]   # the Customizer's seat_1_2, ...
        fits.append({**f, "bearing": f["bearing"].describe(), "values": [round(a + k * step, 4) for k in (-1, 0, 1)],
                     "sizes": sizes, "names": names, "holes": [_ring_hole(f["kind"], d) for d in sizes]})
        blocks.append([(f["kind"], d, k + 1, names[k], f["facets"]) for k, d in enumerate(sizes)])
    rows, x, y, row_r, width = [], 0.0, 0.0, 0.0, 0.0
    placed = []
    for block in blocks:
        # a fit's three rings stay in one row where they fit one: a new row for the block
        span = sum(2 * _ring_extent(kind, d) for kind, d, _, _, _ in block) + 2 * RING_GAP
        for i, (kind, d, k, name, facets) in enumerate(block):
            r = _ring_extent(kind, d)
            if placed and (x + 2 * r > limit or (i == 0 and x + span > limit and span <= limit)):
                y += 2 * row_r + RING_GAP      # a new row above the last
                x, row_r = 0.0, 0.0
                rows.append(len(placed))
            row_r = max(row_r, r)
            placed.append([x + r, y, d, 0 if kind == "seat" else 1, k, r, name, facets])
            width = max(width, x + 2 * r)
            x += 2 * r + RING_GAP
    # every row's rings on one line: centre y at the row's largest radius
    starts = [0] + rows + [len(placed)]
    out = []
    for a, b in zip(starts[:-1], starts[1:]):
        rr = max(q[5] for q in placed[a:b])
        out += [[q[0], q[1] + rr, q[2], q[3], q[4], q[7], q[6]] for q in placed[a:b]]
    height = max(q[1] + _ring_extent("seat" if q[3] == 0 else "journal", q[2]) for q in out)
    return {"field": "printing.seat_fit and printing.journal_fit", "values": fits[0]["values"], "fits": fits,
            "height": RING_HEIGHT, "wall": RING_WALL, "flange": RING_FLANGE, "flange_height": RING_FLANGE_HEIGHT,
            "hole_min": RING_HOLE_MIN,
            "rings": [[round(v, 4) if isinstance(v, float) else v for v in q] for q in out],
            "size": (round(width, 4), round(height, 4), RING_HEIGHT)}


def _centring_coupons(model: GearModel) -> tuple[dict, dict]:
    """The centring coupons, each one ring at the real size with three bands of bore [mm].

    ``tube``: the housing tube (outside HousingKit.outside) whose bore steps, from the bed up, through
    the circular spline's outside + c - 0.1, + c and + c + 0.1 (c: printing.centring_clearance; the
    middle band is HousingKit.tube_bore): the circular spline, pushed in from the top, goes down to
    the tightest band that takes it. ``skirt``: the motor mount's skirt ring (wall TUBE_WALL) whose bore
    steps the same way round the housing's outside (the middle band is HousingKit.grip_bore), tried
    on the tube coupon's outside.
    """
    hk = model.housing
    c = model.gear_set["printing.centring_clearance"]
    step = COUPON_STEP
    values = [round(c - step, 4), round(c, 4), round(c + step, 4)]   # below 0: a band the mate cannot enter
    dv = [round(v - c, 4) for v in values]
    tube = {"field": "printing.centring_clearance", "values": values,
            "bores": [round(hk.tube_bore + e, 4) for e in dv], "outside": hk.outside,
            "mate": f"the circular spline ({hk.cs_outside:g} mm outside)", "band": BAND_HEIGHT}
    skirt = {"field": "printing.centring_clearance", "values": values,
             "bores": [round(hk.grip_bore + e, 4) for e in dv], "outside": round(hk.grip_bore + dv[-1] + 2 * TUBE_WALL, 4),
             "mate": f"coupon_tube's outside ({hk.outside:g} mm, the housing's)", "band": BAND_HEIGHT}
    return tube, skirt


def _clamp_coupon(model: GearModel) -> dict | None:
    """The bore coupon's set-screw clamp: the wave generator's own (HousingKit.clamp) in a round block [mm].

    The square hole, the nut's slot and its offset from the axis are the clamp's (ClampDims); with
    the roller carrier's heat-set insert, its square hole alone. The block is the roller carrier's boss (ClampDims.boss) where there is one; round a cam's or the
    dual-disk hub's clamp it is the boss the rollers' rule gives: the slot's floor 3 nozzle widths
    above the bed, the screw's axis the nut's corner s / sqrt(3) above it, as high again above the
    axis; the radius holds the slot's outer corners and the set screw from the flat, 3 nozzle widths
    round them. None where the input has no clamp (a hex socket).
    """
    cl = model.housing.clamp
    if cl is None:
        return None
    if cl.boss is not None:
        radius, height, zc = 0.5 * cl.boss[0], cl.boss[1], cl.screw_z
    else:
        wall = 3 * model.gear_set["printing.nozzle"]
        zc = round(cl.nut_flats / math.sqrt(3) + wall, 2)
        height = round(2 * zc, 4)
        need = max(math.hypot(cl.nut_offset + cl.nut_width + wall, 0.5 * cl.nut_flats), cl.reach + cl.length)
        radius = math.ceil(2 * need / 0.5 - 1e-9) * 0.25
    return {"scad": [cl.hole, zc] if cl.insert else [cl.hole, cl.nut_flats, cl.nut_width, cl.nut_offset, zc],
            "radius": round(radius, 4), "height": round(height, 4), "screw": cl.screw, "length": cl.length,
            "gap": RING_GAP, "insert": cl.insert}


def coupon_dims(model: GearModel) -> dict:
    """The fit-test coupons' variants, tightest first, the kit's own in the middle [mm].

    Each coupon tries one printing.* allowance at its value a and at a -+ COUPON_STEP (never
    below 0): ``bearing`` (printing.seat_fit and journal_fit: every bearing seat and journal of the
    kit at its real size, :func:`_bearing_coupon`), ``tube`` and ``skirt`` (printing.centring_clearance:
    the circular spline in the housing tube, the skirt round the tube, :func:`_centring_coupons`),
    ``bore`` (printing.shaft_clearance: the input bore d + c, its D-flat at d / 2 - flat + c / 2, each
    in a block with the wave generator's set-screw clamp, :func:`_clamp_coupon`; or a hex socket s + c), ``screw`` (printing.hole_clearance: holes d + h, nut traps s + h / 2) and
    ``teeth`` (printing.tooth_backlash b per flank: the circular spline's spaces widened by 2 b) and
    ``flex`` (the flexspline's tooth ring alone, to flex on the real wave generator against the teeth
    coupon's sectors). Needs the model's housing (:func:`housing_kit`).
    """
    gs = model.gear_set
    p = gs.printing
    step = COUPON_STEP

    def around(a):
        return [max(0.0, round(a - step, 4)), round(a, 4), round(a + step, 4)]

    g = gs.values["wave_generator"]
    sc = SCREWS[p["screw"]]
    tb = p["tooth_backlash"] if p["tooth_backlash"] is not None else 0.5 * gs["circular_spline.backlash"]
    tube, skirt = _centring_coupons(model)
    out = {
        "bearing": _bearing_coupon(model),
        "screw": {"field": "printing.hole_clearance", "values": around(p["hole_clearance"]),
                  "holes": [round(sc.diameter + c, 4) for c in around(p["hole_clearance"])],
                  "nut_flats": [round(sc.nut_flats + 0.5 * c, 4) for c in around(p["hole_clearance"])],
                  "nut_depth": round(sc.nut_height + 0.2, 2), "screw": sc.name},
        "teeth": {"field": "printing.tooth_backlash", "values": around(tb),
                  "backlash": [round(2 * v, 4) for v in around(tb)]},
    }
    cs = around(p["shaft_clearance"])
    size = g["shaft_size"]
    if g["shaft"] == "hex":
        out["bore"] = {"field": "printing.shaft_clearance", "values": cs, "hexes": [round(size + c, 4) for c in cs],
                       "bores": None, "flats": None, "clamp": None}
    else:
        flats = ([round(0.5 * size - g["shaft_flat"] + 0.5 * c, 4) for c in cs]
                 if g["shaft"] == "d-shaft" and g["shaft_flat"] > 0 else None)
        out["bore"] = {"field": "printing.shaft_clearance", "values": cs, "bores": [round(size + c, 4) for c in cs],
                       "flats": flats, "hexes": None, "clamp": _clamp_coupon(model)}
    out["tube"], out["skirt"] = tube, skirt
    # the flexspline's own tooth ring, as short as the tooth ring is wide: on the real wave generator
    # it flexes as the cup's open end does; coupon_teeth's circular spline sectors mesh with it
    out["flex"] = {"field": "printing.tooth_backlash", "values": [round(tb, 4)], "width": gs["flexspline.width"],
                   "material": gs["flexspline.material"]}
    return out
