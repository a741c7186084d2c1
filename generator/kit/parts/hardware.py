"""The bought parts of the kit: bearings, the input (a dual-shaft motor or a shaft; the hand crank is
printed, generator/kit/parts/input.py), screws, nuts, the
clamp's set screw, heat-set inserts; the tools and the optional electronics. Their BOM rows, each
bought one with the designation a maker orders it by, and where the placed ones sit (their simple
models are written by generator.outputs.part_placements.hardware_files).

The hex keys and the soldering iron are not listed here: generator.outputs.bom derives them from
the screws and inserts the BOM's rows name, so they follow every screw of the kit."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from generator.foundation.catalogue import SCREWS, SET_SCREW_KEY, SOCKET_KEY
from generator.foundation.layout import hardware_file
from generator.kit.housing import INSERT, NEMA17
from generator.kit.parts.measuring import measuring_dims
from generator.kit.parts.base import (GuideStep, Kind, Part, by_type_rows, row, shift, with_output,
                                      with_wave)
from generator.kit.parts.registry import register

#: ISO 261 coarse thread pitch P by thread [mm].
PITCH = {"M2": 0.4, "M2.5": 0.45, "M3": 0.5, "M4": 0.7, "M5": 0.8, "M6": 1.0}
#: Short arm l2 of an L-shaped hex key by its size s [mm]: the standard type of JIS B 4648:2008 (the
#: ISO 2936 series; its table as Miki Pulley's technical data reproduce it), the longest short arms of
#: the key standards (DIN 911 and ANSI B18.3.2M give 14 mm for 1.5 mm): the least straight reach a key
#: needs from a socket outwards to be turned by its long arm.
KEY_SHORT_ARM = {0.9: 11.0, 1.3: 13.0, 1.5: 15.5, 2.0: 18.0, 2.5: 20.5, 3.0: 23.0, 4.0: 29.0, 5.0: 33.0}


def minor_diameter(size: str) -> float:
    """The internal thread's basic minor diameter D1 = d - 1.0825 P (ISO 724) [mm]: the bore of a
    nut's or an insert's model, so that a screw's shank (at d) overlaps it by exactly its thread."""
    return round(SCREWS[size].diameter - 1.0825 * PITCH[size], 4)


@dataclass(frozen=True)
class Fastener:
    """One placed fastener: a screw, a nut, a heat-set insert or the clamp's set screw.

    ``model`` is its hardware model (generator.outputs.part_placements): a screw's head underside
    (a set screw's socket end) at the model's z = 0, its shank along -z; a nut's or an insert's
    faces at z = 0 and its height. ``matrix``: model frame -> assembly at the phase.
    ``seat``: the placed part its head (a nut's face, a set screw's point) bears on; ``holder``:
    the placed part that holds its thread and how (``thread``: "insert", "nut", "printed" (formed
    in a printed pilot), "motor" (the NEMA 17's tapped hole), "none" (the maker's plate or T-nut);
    for nuts and inserts, "" ), ``bore``: the holder's modelled bore at the thread (a nut's or an
    insert's minor diameter, a printed pilot, 0 for the motor's solid body), ``engaged``: the
    thread length in the holder from the kit's numbers [mm]. ``key``: its hex key's size [mm]
    (None for a nut or an insert); ``guide``: the guide's name for it (GuideStep.fitted, assembly.scad's
    ``fitted``: every step that lists it puts it in or turns it); ``record``: the part record that
    places it (:func:`_fasteners_place`)."""

    name: str
    item: str
    model: str
    matrix: np.ndarray
    size: str
    seat: str
    holder: str
    thread: str
    bore: float
    engaged: float
    key: float | None
    guide: str
    record: str

    @property
    def socket(self) -> tuple[np.ndarray, np.ndarray] | None:
        """Where its key goes in: (the socket's centre on its outer face, the outward unit axis),
        assembly frame; None for a nut or an insert."""
        if self.key is None:
            return None
        k = SCREWS[self.size].head_height if self.model.startswith("screw_") else 0.0
        m = self.matrix
        return m[:3, :3] @ np.array([0.0, 0.0, k]) + m[:3, 3], m[:3, :3] @ np.array([0.0, 0.0, 1.0])


#: Turned over about x (a head on a face looking down, a nut's model upside down).
_FLIP = np.diag([1.0, -1.0, -1.0, 1.0])
#: Model z along the assembly's +x (a set screw and its nut in the clamp along the print frame's +x).
_ALONG_X = np.array([[0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


def _polar(r: float, deg: float, z: float) -> np.ndarray:
    a = math.radians(deg)
    return shift(r * math.cos(a), r * math.sin(a), z)


def fasteners(m, ph: float) -> list[Fastener]:
    """Every fastener of the kit where it sits at wave generator angle `ph` (deg), from the kit's
    numbers (generator/kit/housing.py, clamp.py, hardware_kinds.PegRetainer), each at the hole the
    part's template draws it in (scad/housing.scad's angles):

    * the circular spline's screws: heads on the motor plate's top, 360 i / n from +x, into the
      ledge's inserts (flush with the ledge's top; tapped: formed in the ledge's pilot);
    * the cup's hub bolts: heads on the spacer's foot on the cup's hub inside the cup, 360 i / n,
      through the foot, the hub and the output
      hub into its heat-set inserts, each pressed in from the load face up to its hole's ceiling
      (the disc's top), which the screw pulls it against; turning with the output;
    * the NEMA 17's screws: heads in the motor plate's counterbores (HousingKit.motor_spot), on the
      31 mm square, into the motor;
    * the mounting screws: heads on the flange, 45 + 360 i / n, through it (the maker's thread);
    * the load face's inserts: flush with it, 180 / n + 360 i / n, turning with the output;
    * the clamp's set screw: along the wave generator's +x, its point on the D-flat, in the roller
      carrier's heat-set insert (flush with the boss's face) or through its nut, which the
      tightened screw pulls against the slot's outer face; turning with the input;
    * the rollers' screws: heads on their washers (PegRetainer), turning with the input.
    """
    hk, wp, gs = m.housing, m.wave_parts, m.gear_set
    size = gs["printing.screw"]
    sc, d1 = SCREWS[size], minor_diameter(size)
    out: list[Fastener] = []
    specs = {s.use: s for s in hk.screws}

    def spec(prefix):
        return next(s for u, s in specs.items() if u.startswith(prefix))

    # the circular spline's screws into the ledge
    cs = spec("motor mount and circular spline")
    n = hk.bolt_count
    top = hk.plate_z + hk.plate
    for i in range(n):
        a = 360.0 * i / n
        below = cs.length - (top - hk.z_ledge)          # the shank below the ledge's top
        if hk.ledge_tapped:
            holder, thread, bore, engaged = "housing", "printed", hk.insert[0], below
        else:
            holder, thread, bore, engaged = f"ledge_insert_{i + 1}", "insert", d1, min(below, hk.insert[1])
            out.append(Fastener(f"ledge_insert_{i + 1}", f"heat-set insert {size}", f"insert_{size}",
                                _polar(0.5 * hk.bolt_circle, a, hk.z_ledge - hk.insert[1]), size, "housing", "", "",
                                0.0, 0.0, None, "inserts", "inserts"))
        out.append(Fastener(f"cs_screw_{i + 1}", cs.item, f"screw_{size}x{cs.length}",
                            _polar(0.5 * hk.bolt_circle, a, top), size, "motor_mount", holder, thread, bore,
                            round(engaged, 4), SOCKET_KEY[size], "cs_screws", "screws"))
    # the cup's hub bolts and their inserts (in the output hub's model: the inserts are pressed in at step 1)
    hb = spec("flexspline hub")
    nh, _, circle = hk.hub_bolts
    out_turn = with_output(m, ph)
    ceiling = hk.z_load + hk.load_thickness
    ins_z = ceiling - hk.hub_insert[1]
    for i in range(nh):
        a = 360.0 * i / nh
        out.append(Fastener(f"hub_insert_{i + 1}", f"heat-set insert {size}", f"insert_{size}",
                            out_turn @ _polar(0.5 * circle, a, ins_z), size, "output_hub", "", "",
                            0.0, 0.0, None, "inserts", "inserts"))
        head_z = m.cup.hub_thickness + m.kit.foot      # on the spacer's foot, which it clamps on the hub
        tip = head_z - hb.length                       # the insert's thread from its top to the tip, or all of it
        engaged = ceiling - max(ins_z, tip)
        out.append(Fastener(f"hub_screw_{i + 1}", hb.item, f"screw_{size}x{hb.length}",
                            out_turn @ _polar(0.5 * circle, a, head_z), size, "spacer" if m.kit.foot else "flexspline",
                            f"hub_insert_{i + 1}", "insert", d1, round(engaged, 4), SOCKET_KEY[size], "hub_screws",
                            "screws"))
    # the NEMA 17's screws, heads under the plate (where the motor is placed: not with a round shaft)
    if hk.motor_holes[0] > 0 and input_parts(m)[0] and any(u.startswith("NEMA 17") for u in specs):
        ns = spec("NEMA 17")
        half = 0.5 * hk.motor_holes[0]
        for i, (x, y) in enumerate(((half, half), (-half, half), (-half, -half), (half, -half))):
            out.append(Fastener(f"motor_screw_{i + 1}", ns.item, f"screw_{ns.size}x{ns.length}",
                                shift(x, y, hk.plate_z + hk.motor_spot[1]) @ _FLIP, ns.size, "motor_mount", "motor",
                                "motor", 0.0, round(ns.length - ns.grip, 4), SOCKET_KEY[ns.size], "motor_screws",
                                "screws"))
    # the mounting screws: heads on the flange, the thread beyond it is the maker's
    ms = hk.mount_spec
    nm, _, mc = hk.mount_holes
    for i in range(nm):
        out.append(Fastener(f"mount_screw_{i + 1}", ms.item, f"screw_{ms.size}x{ms.length}",
                            _polar(0.5 * mc, 45.0 + 360.0 * i / nm, hk.z_web + hk.flange), ms.size, "housing", "",
                            "none", 0.0, round(ms.length - ms.grip, 4), SOCKET_KEY[ms.size], "mount_screws",
                            "mount_screws"))
    # the load face's inserts (the load's screws are the maker's)
    nl, _, lc = hk.load_bolts
    for i in range(nl):
        out.append(Fastener(f"load_insert_{i + 1}", f"heat-set insert {hk.load_screw}", f"insert_{hk.load_screw}",
                            out_turn @ _polar(0.5 * lc, 180.0 / nl + 360.0 * i / nl, hk.z_load), hk.load_screw,
                            "output_hub", "", "", 0.0, 0.0, None, "inserts", "inserts"))
    # the torque arm's screws (kit.measuring), heads under the arm, into the load inserts
    if gs["kit.measuring"]:
        md = measuring_dims(m)
        for i in range(nl):
            out.append(Fastener(f"arm_screw_{i + 1}", f"socket head cap screw {md.screw} x {md.screw_length}",
                                f"screw_{md.screw}x{md.screw_length}",
                                out_turn @ _polar(0.5 * lc, 180.0 / nl + 360.0 * i / nl, md.z_arm) @ _FLIP, md.screw,
                                "torque_arm", f"load_insert_{i + 1}", "insert", minor_diameter(md.screw),
                                round(min(md.screw_length - md.thickness, INSERT[md.screw][1]), 4),
                                SOCKET_KEY[md.screw], "arm_screws", "arm_screws"))
    # the clamp's set screw and its heat-set insert (the roller carrier's boss) or nut, turning with the wave generator
    cl = hk.clamp
    if cl is not None:
        wave = with_wave(m, ph)
        shaft = "motor_shaft" if input_parts(m)[0] else "input_shaft"
        end = cl.reach + cl.length
        if cl.insert is not None:
            # pressed in flush with the boss's face: its inner end at ClampDims.insert_span[0]
            lo, _ = cl.insert_span
            out.append(Fastener("clamp_insert", f"heat-set insert {cl.screw}", f"clamp_insert_{cl.screw}",
                                wave @ shift(lo, 0.0, hk.screw_axis_z) @ _ALONG_X, cl.screw, "wave_generator", "", "",
                                0.0, 0.0, None, "set_screw", "inserts"))
            holder, thread = "clamp_insert", "insert"
        else:
            nut_x = cl.nut_offset + cl.nut_width - SCREWS[cl.screw].nut_height
            out.append(Fastener("clamp_nut", f"hex nut {cl.screw}", f"nut_{cl.screw}",
                                wave @ shift(nut_x, 0.0, hk.screw_axis_z) @ _ALONG_X, cl.screw, "wave_generator", "", "",
                                0.0, 0.0, None, "set_screw", "nuts"))
            holder, thread = "clamp_nut", "nut"
        out.append(Fastener("set_screw", f"set screw {cl.screw} x {cl.length}", f"set_screw_{cl.screw}x{cl.length}",
                            wave @ shift(end, 0.0, hk.screw_axis_z) @ _ALONG_X, cl.screw, shaft, holder, thread,
                            minor_diameter(cl.screw), cl.engaged, SET_SCREW_KEY[cl.screw], "set_screw", "set_screw"))
    # the rollers' screws on their washers (the washers are placed by roller_retainers)
    rt = wp.retainer
    if rt is not None:
        carrier = with_wave(m, ph) @ m.placements["wave_generator"].matrix()
        h = rt.washer_dims[2]
        for i, (x, y, z) in enumerate(wave_generator_bearings(m)):
            out.append(Fastener(f"roller_screw_{i + 1}", f"socket head cap screw {rt.screw} x {rt.length:g}",
                                f"screw_{rt.screw}x{rt.length:g}", carrier @ shift(x, y, z + wp.width + h), rt.screw,
                                f"roller_washer_{i + 1}", "wave_generator", "printed", rt.pilot, rt.engagement,
                                SOCKET_KEY[rt.screw], "bearings", "roller_retainers"))
    return out


def _fasteners_place(record: str):
    """The placement function of a fastener record: its fasteners (:func:`fasteners`) as placed files."""
    def place(m, ph):
        return [(f.name, f.item, hardware_file(f.model), f.matrix, False) for f in fasteners(m, ph) if f.record == record]
    return place


def _bought(name: str, order: int, bom, bom_order: int, placement=None, guide=()) -> Part:
    return Part(name=name, kind=Kind.BOUGHT, order=order, template=None, library=(), material=None,
                orientation=None, supports=None, print_size=None, mesh=False, profile_2d=False,
                placement=placement, bom=bom, bom_order=bom_order, guide=guide, coupons=(), machined=False)


def input_parts(model) -> tuple[str | None, str | None]:
    """The input's bought parts: (motor body item or None, shaft item or None) for the placements."""
    g = model.gear_set.values["wave_generator"]
    if g["shaft"] == "hex":
        return None, None
    if g["shaft"] == "d-shaft":
        return f"stepper motor NEMA 17 (or any {g['shaft_size']:g} mm D-shaft)", None
    return None, f"round shaft {g['shaft_size']:g} mm"


def wave_generator_bearings(model) -> list[tuple[float, float, float]]:
    """Where each wave generator bearing's lower face centre is, in the wave generator's print frame
    [mm] (as assembly.scad's wave_generator_bearings()): rollers on their pegs above the plate and
    the shoulder, disks stacked with the gap between them."""
    wp = model.wave_parts
    if wp.kind == "rollers":
        return [(float(c[0]), float(c[1]), wp.plate + wp.shoulder) for c in wp.centers]
    if wp.kind == "disks":
        return [(float(c[0]), float(c[1]), i * (wp.width + wp.gap)) for i, c in enumerate(wp.centers)]
    return []


def _face(hk) -> float:
    """The motor mount's outer face (turned over: its print bed side) in the assembly [mm]."""
    return hk.plate_z + hk.plate


def bearing_row(b, qty: int, use: str) -> dict:
    """A deep-groove ball bearing's row: ordered by its ISO 15 designation, sealed (-2RS).

    The 68xx names are the trade's for ISO 15's 618xx thin-section series (same d x D x B,
    generator.foundation.catalogue), so their designation names both."""
    iso = f"618{b.name[2:]}" if b.series == "68xx thin section" else b.name
    return row("buy", f"ball bearing {b.name}", qty, f"deep-groove ball bearing, {b.bore:g} x {b.outside:g} x "
               f"{b.width:g} mm (d x D x B), sealed -2RS or shielded -ZZ", use,
               designation=f"ISO 15 {iso}-2RS" + (f" (sold as {b.name}-2RS)" if iso != b.name else ""))


def _output_bearing_row(m):
    return [bearing_row(m.housing.bearing, 2,
                        "the output bearings, either side of the housing's shoulder: outer races in the housing, "
                        "inner races on the output hub")]


def _wave_bearing_rows(m):
    """The hardware kind's rows (generator.kit.hardware_kinds), its standard bearing by its designation."""
    wp, out = m.wave_parts, []
    for r in wp.hardware.bom_rows(wp):
        if wp.bearing is not None and r["item"] == f"ball bearing {wp.bearing.name}":
            out.append(bearing_row(wp.bearing, r["qty"], r["use"]))
        elif r.get("designation"):    # the kind's fasteners (the rollers' screws and washers)
            out.append(row(**r))
        else:   # no standard bearing (a custom disk): what it must be is its designation
            out.append(row(**{"designation": f"custom: {r['spec']}", **r}))
    return out


def _output_bearing_place(m, ph):
    b, hk = m.housing.bearing, m.housing
    return [("output_bearing", f"ball bearing {b.name}", hardware_file(f"bearing_{b.name}"), shift(0, 0, hk.z_bearing),
             True),
            ("output_bearing_lower", f"ball bearing {b.name}", hardware_file(f"bearing_{b.name}"),
             shift(0, 0, hk.z_bearing_lower), True)]


def _wave_bearings_place(m, ph):
    wp = m.wave_parts
    if wp.kind == "cam":
        return []
    item, model_name = ((f"ball bearing {wp.bearing.name}", f"bearing_{wp.bearing.name}") if wp.bearing
                        else ("bearing (custom)", "disk_custom"))
    carrier = with_wave(m, ph) @ m.placements["wave_generator"].matrix()
    return [(f"wave_generator_bearing_{i + 1}", item, hardware_file(model_name), carrier @ shift(x, y, z), False)
            for i, (x, y, z) in enumerate(wave_generator_bearings(m))]


def _retainers_place(m, ph):
    """The rollers' retainers (generator.kit.hardware_kinds.PegRetainer): a washer on each bearing's
    face away from the plate, the screw's head on the washer (:func:`fasteners`), turning with the carrier."""
    wp, rt = m.wave_parts, m.wave_parts.retainer
    if rt is None:
        return []
    d1, d2, h = rt.washer_dims
    carrier = with_wave(m, ph) @ m.placements["wave_generator"].matrix()
    screws = _fasteners_place("roller_retainers")(m, ph)
    out = []
    for i, (x, y, z) in enumerate(wave_generator_bearings(m)):
        out.append((f"roller_washer_{i + 1}", f"washer {rt.screw} ({d1:g} x {d2:g} x {h:g})",
                    hardware_file(f"washer_{d1:g}x{d2:g}x{h:g}"), carrier @ shift(x, y, z + wp.width), False))
        out.append(screws[i])
    return out


def _input_bearing_row(m):
    ib = m.housing.input_bearing
    if ib is None:
        return []
    return [bearing_row(ib, 1, "the input bearing in the base, on its lip: the crank's journal turns in it")]


def _input_bearing_place(m, ph):
    ib = m.housing.input_bearing   # hand crank: the input bearing on the base's lip, flush with its inner face
    if ib is None:
        return []
    return [("input_bearing", f"ball bearing {ib.name}", hardware_file(f"bearing_{ib.name}"),
             shift(0, 0, _face(m.housing) - m.housing.input_lip[1] - ib.width), True)]


def _drive_row(m):
    gs, inp, hk = m.gear_set, m.wave_parts.input, m.housing
    size = gs["wave_generator.shaft_size"]
    if inp.kind == "hex":     # the hand crank is printed: the crank and its knob (generator/kit/parts/input.py)
        return []
    if inp.kind == "d-shaft":
        spec = f"{size:g} mm D-shaft, flat {gs['wave_generator.shaft_flat']:g} mm deep"
        if hk.clamp is not None:
            spec += (f", shaft {NEMA17['shaft_length']:g} mm from the face with its flat at least "
                     f"{hk.shaft_flat:g} mm from the end")
        spec += (f"; {NEMA17['screw']} holes on a {NEMA17['hole_square']:g} mm square, {NEMA17['pilot']:g} mm "
                 f"pilot boss; dual shaft: a rear {size:g} mm D-shaft at least {NEMA17['rear_shaft']:g} mm long from "
                 f"the body's back ({NEMA17['body_length']:g} mm body) for the knob")
        return [row("buy", "stepper motor NEMA 17 (or any 5 mm D-shaft)", 1, spec,
                    "drives the wave generator; the knob on its rear shaft turns it by hand",
                    designation=f"NEMA 17 stepper, 1.8 deg, dual shaft, {size:g} mm D-shaft front and rear "
                                f"({NEMA17['shaft_length']:g} mm front, {NEMA17['rear_shaft']:g} mm or more rear)")]
    return [row("buy", f"round shaft {size:g} mm", 1, "steel or a motor shaft", "drives the wave generator",
                designation=f"round shaft {size:g} mm (ground steel rod, e.g. a linear shaft, or a motor's shaft)")]


def _drive_place(m, ph):
    motor, shaft = input_parts(m)
    face = _face(m.housing)
    if motor:
        round_shaft = not m.gear_set["wave_generator.shaft_flat"] > 0
        # the dual-shaft motor's rear shaft (the knob's, generator/kit/parts/input.py) from the body's back
        return [("motor", motor, hardware_file("nema17"), shift(0, 0, face), False),
                ("motor_shaft", motor, hardware_file("nema17_shaft"), with_wave(m, ph) @ shift(0, 0, face), round_shaft),
                ("motor_rear_shaft", motor, hardware_file("nema17_rear_shaft"),
                 with_wave(m, ph) @ shift(0, 0, face + NEMA17["body_length"]), round_shaft)]
    if shaft:
        return [("input_shaft", shaft, hardware_file("round_shaft"), with_wave(m, ph) @ shift(0, 0, face), True)]
    return []


def _screw_rows(m):
    # each length checked against its stack in generator/kit/housing.py; the stack goes with the use,
    # so that two uses of one screw are one row to order (generator.outputs.bom merges them)
    return [row("buy", s.item, s.qty, "socket head cap screw (DIN 912), steel 8.8 or stainless A2",
                f"{s.use}, through {s.grip:g} mm, {s.length - s.grip:g} mm beyond (needs {s.engage[0]:.1f} to "
                f"{s.engage[1]:.1f})", designation=f"ISO 4762 {s.size} x {s.length}")
            for s in m.housing.screws]


def _nut(size: str, qty: int, use: str) -> dict:
    n = SCREWS[size]
    return row("buy", f"hex nut {size}", qty, f"hex nut (DIN 934), {n.nut_flats:g} mm across flats, "
               f"{n.nut_height:g} mm high", use, designation=f"ISO 4032 {size}")


def _clamp_nut(m) -> int:
    """1 when the wave generator's clamp takes a nut of the kit's screw size, else 0 (a heat-set insert: _insert_rows)."""
    cl = m.housing.clamp
    return 1 if cl is not None and cl.insert is None and cl.screw == m.screw.name else 0


def _clamp_insert(m) -> int:
    """1 when the wave generator's clamp takes a heat-set insert of the load face's size, else 0."""
    cl = m.housing.clamp
    return 1 if cl is not None and cl.insert is not None and cl.screw == m.housing.load_screw else 0


def _one_type(m) -> bool:
    """One wave generator type (else each listed type's clamp is in its own rows, _set_screw_rows)."""
    return len(m.gear_set.wave_types) < 2


def _nut_rows(m):
    # the cup's hub bolts go into inserts (_insert_rows): the clamp's nut is the kit's only nut
    if not (_one_type(m) and _clamp_nut(m)):
        return []
    return [_nut(m.screw.name, 1, "in the wave generator's clamp")]


def _set_screw_rows(m):
    # each listed wave generator type's clamp (kit.wave_generators): a roller carrier's insert and
    # M3 x 6, a cam's nut and M3 x 5 are different rows to order
    return by_type_rows(m, lambda mm, t: _clamp_rows(mm, t is None))


def _clamp_rows(m, alone: bool):
    # the clamp's set screw, its length checked in generator.kit.clamp.clamp_dims: from the D-flat it
    # ends inside the part and engages the roller carrier's insert by 1.5 d, or passes the whole nut
    # by 0.5 mm or more; with one type its nut or insert joins the nuts' or the inserts' row
    cl = m.housing.clamp
    if cl is None:
        return []
    end = cl.reach + cl.length
    d = SCREWS[cl.screw].diameter
    where = "the boss" if cl.boss else "the hub" if cl.pocket else "the cam"
    if cl.insert is not None:
        lo, hi = cl.insert_span
        use = ("fixes the wave generator on the motor shaft, on its D-flat (the clamp); turned in through the "
               f"boss's heat-set insert, it engages it {cl.engaged:g} mm ({cl.engaged / d:.2f} d) and ends "
               f"{hi - end:.2f} mm inside the insert's outer end")
    else:
        use = ("fixes the wave generator on the motor shaft, on its D-flat (the clamp); from the D-flat it passes "
               f"the nut by {end - cl.nut_offset - cl.nut_width:.2f} mm and ends "
               + ((f"{2 * cl.nut_offset + cl.nut_width - cl.reach - end:.2f} mm short of the key pocket"
                   if 2 * cl.nut_offset + cl.nut_width - cl.reach - end > 0.005 else "flush with the key pocket")
                  if cl.pocket else f"{cl.outside - end:.2f} mm inside {where}")
               + f" (one ISO 4032 nut: {cl.engaged:g} mm, {cl.engaged / d:.2f} d)")
    out = [row("buy", f"set screw {cl.screw} x {cl.length}", 1, "hexagon socket set screw, cup point (DIN 916)",
               use, designation=f"ISO 4029 {cl.screw} x {cl.length}")]
    if cl.insert is not None and not (alone and _clamp_insert(m)):
        spec, designation = _insert_item(cl.screw)
        out.append(row("buy", f"heat-set insert {cl.screw}", 1, spec, f"in {CLAMP_INSERT_AT})",
                       designation=designation))
    if cl.insert is None and not (alone and _clamp_nut(m)):
        out.append(_nut(cl.screw, 1, f"in the wave generator's clamp: the slot open at {where}'s "
                        f"{'top face' if not cl.pocket else 'end away from the motor'}"))
    return out


#: Where the clamp's heat-set insert goes (its BOM rows, alone or merged with the kit's inserts).
CLAMP_INSERT_AT = "the wave generator's clamp boss (pressed in radially from the boss's face, flush with it"


def _insert_item(size: str) -> tuple[str, str]:
    """A heat-set insert's BOM description and designation, from INSERT's printed hole and length."""
    hole, length = INSERT[size]
    return f"brass, knurled, {length:g} mm long, for a {hole:g} mm printed hole", f"heat-set insert {size} x {length:g}"


def _insert_rows(m):
    hk = m.housing
    n_ledge = 0 if hk.ledge_tapped else hk.bolt_count
    nh = hk.hub_bolts[0]
    hb = next(s for s in hk.screws if s.use.startswith("flexspline hub"))
    engaged = min(hk.hub_insert[1], hb.length - hb.grip)
    # the hub bolts' inserts are the load face's (one size: printing.screw), so one row; the clamp's too
    ci = _clamp_insert(m) if _one_type(m) else 0
    cl = hk.clamp
    clamp_use = (f", 1 in {CLAMP_INSERT_AT}; "
                 f"the set screw engages it {cl.engaged:g} mm, {cl.engaged / m.screw.diameter:.2f} d)") if ci else ""
    spec, designation = _insert_item(hk.load_screw)
    return [row("buy", f"heat-set insert {hk.load_screw}", n_ledge + nh + hk.load_bolts[0] + ci, spec,
                (f"{n_ledge} in the housing's ledge, " if n_ledge else "") +
                f"{nh} in the output hub's hub bolt holes (pressed in from the load face up to the holes' ceiling, "
                f"{hk.load_thickness - hk.hub_insert[1]:g} mm below the load face; the cup's screws engage "
                f"{engaged:g} mm, {engaged / m.screw.diameter:.2f} d), "
                f"{hk.load_bolts[0]} in the output hub's load face (blind holes: a load screw reaches at most "
                f"{hk.load_screw_max:g} mm into the hub, so its length is at most what it clamps + {hk.load_screw_max:g} mm)"
                + clamp_use,
                designation=designation)]


def gauge_gap(m) -> float | None:
    """The gap between the wave generator's face and the motor plate's lower face [mm] where the
    wave generator is clamped on the motor's shaft (the guide sets it with a gauge), else None:
    plate_z - (the carrier's top: its z, or z + height where it stands upright)."""
    if m.housing.clamp is None:
        return None
    wg = m.placements["wave_generator"]
    return round(m.housing.plate_z - (wg.z if wg.flip else wg.z + m.wave_parts.height), 2)


def _tool_rows(m):
    out = []
    gap = gauge_gap(m)
    if gap is not None:
        out.append(row("buy", f"height gauge {gap:g} mm", 1, f"anything {gap:g} mm thick and straight, laid across "
                       f"the motor plate's face: a {gap:g} mm drill's shank, or a hex key of that size",
                       f"sets the wave generator {gap:g} mm below the motor plate before its set screw is tightened",
                       designation=f"gauge {gap:g} mm (a {gap:g} mm drill's shank)", section="tools"))
    cam = m.wave_parts.kind == "cam"
    out.append(row("buy", "grease", 1, "PTFE or lithium grease, plastic-safe (no mineral-oil solvent)",
                   "teeth, the inner wall of the flexspline, the spacer's top" +
                   (", the cam's rim: it slides in the flexspline" if cam else ""),
                   designation="PTFE grease NLGI 2 (plastic-safe)", section="tools"))
    out.append(row("buy", "caliper", 1, "0-150 mm, 0.01 mm reading",
                   "measures the fit coupons, the bearing seats and the shaft's flat",
                   designation="vernier or digital caliper 150 mm", section="tools"))
    return out


def _electronics_rows(m):
    """What drives the NEMA 17 (optional: the shaft also turns by hand); none for a hand crank or a shaft."""
    if m.wave_parts.input.kind != "d-shaft":
        return []
    return [
        row("buy", "stepper driver", 1, "StepStick carrier; motor supply 8-35 V (A4988) or 4.75-29 V (TMC2209); "
            "set its current limit to the motor's rated current", "drives the NEMA 17 from STEP/DIR signals",
            designation="A4988 or TMC2209 stepper driver carrier", section="electronics", optional=True),
        row("buy", "STEP/DIR controller", 1, "any board that makes step pulses: an Arduino Uno with a CNC "
            "shield, or a 3D printer's board", "tells the driver how far and how fast to turn",
            designation="microcontroller board with a StepStick socket", section="electronics", optional=True),
        row("buy", "power supply", 1, "12 to 24 V DC, 2 A or more, within the driver's range",
            "powers the driver and the motor", designation="12-24 V DC power supply, 2 A",
            section="electronics", optional=True),
        row("buy", "capacitor", 1, "electrolytic, across the driver's motor supply, close to it",
            "keeps the driver's supply from spiking", designation="electrolytic capacitor 100 uF 35 V",
            section="electronics", optional=True),
    ]


# The BOM lists what to buy after what to print: the housing kit's hardware (200s), then the gear
# set's (300s: the wave generator's bearings, the input).
register(
    _bought("output_bearing", 100, _output_bearing_row, 200, _output_bearing_place,
            (GuideStep(20, "output bearing", ("output_bearing",), ("output_bearing",), alone=False, cut=True),)),
    _bought("wave_generator_bearings", 110, lambda m: by_type_rows(m, lambda m, t: _wave_bearing_rows(m)), 300,
            _wave_bearings_place,
            (GuideStep(40, "wave generator", ("wave_generator", "bearings", "set_screw"), ("bearings", "set_screw"),
                       alone=True, cut=False),)),
    # the rollers' screws and washers: their rows are the hardware kind's (among the bearings'), here where they sit
    _bought("roller_retainers", 115, lambda m: [], 301, _retainers_place),
    _bought("input_bearing", 120, _input_bearing_row, 210, _input_bearing_place),
    _bought("drive", 130, _drive_row, 310, _drive_place,
            # clamped on the motor's shaft on the bench, then all three go in together
            (GuideStep(80, "wave generator on the motor", ("motor_mount", "motor", "motor_screws", "wave_generator",
                                                           "bearings", "set_screw"),
                       ("wave_generator", "bearings", "motor", "motor_screws", "set_screw"), alone=True, cut=False),)),
    _bought("screws", 140, _screw_rows, 220, _fasteners_place("screws")),
    # the mounting screws' rows are among the screws' (kit_screws); here only where they sit
    _bought("mount_screws", 145, lambda m: [], 221, _fasteners_place("mount_screws")),
    _bought("nuts", 150, _nut_rows, 230, _fasteners_place("nuts")),
    _bought("set_screw", 160, _set_screw_rows, 240, _fasteners_place("set_screw")),
    _bought("inserts", 170, _insert_rows, 250, _fasteners_place("inserts")),
    # the torque arm's screws' row is the arm's (generator/kit/parts/measuring.py); here where they sit
    _bought("arm_screws", 175, lambda m: [], 251, _fasteners_place("arm_screws")),
    # then the tools (400s; generator.outputs.bom adds the hex keys and the soldering iron) and the
    # optional electronics (500s)
    _bought("tools", 180, _tool_rows, 400),
    _bought("electronics", 190, _electronics_rows, 500),
)
