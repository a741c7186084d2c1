"""The kit built round a checked design, and its judgement: every command's one verdict.

:func:`build_model` is the one way to a :class:`~generator.kit.model.GearModel`: the design
judges the gears (:mod:`generator.design`), then this module builds the wave generator's
parts, the cup, the spacer and the printed kit from the design's numbers, and judges what it
built (:class:`Kit`). Nothing here asks the design to judge itself again.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import cached_property

import numpy as np

from generator import __version__
from generator.analysis.strain import strain_summary
from generator.design.gear_design import HOLE_MIN_MM, design_of
from generator.foundation.catalogue import SCREWS
from generator.foundation.errors import ConfigError, GeometryError
from generator.foundation.memo import OncePer
from generator.geometry.gear_set import GearSet
from generator.geometry.outline import local_tooth
from generator.geometry.tooth_placement import placement_table
from generator.kit.clamp import RUN_GAP
from generator.kit.dims import Placement3D, input_bore
from generator.kit.housing import coupon_dims, housing_kit
from generator.kit.model import (FOOT_RIM, GearModel, cup_dims, data_check, emitted_space, kit_dims, mounting_holes,
                                 part_placements, wave_generator_parts)
from generator.kit.print_size import ORIENTATION, print_sizes
from generator.kit.parts.base import MEASURING

class Kit:
    """The parts round one design's gears: the wave generator's parts, the cup, the input; their checks."""

    def __init__(self, design):
        self.design = design
        self.gs = design.gs
        self._checked_geometry = False

    @cached_property
    def input_bore(self):
        return input_bore(self.gs)

    @cached_property
    def wave_parts(self):
        return wave_generator_parts(self.gs, self.design.curve)

    @cached_property
    def cup(self):
        return cup_dims(self.gs)

    def mounting_holes(self, root_radius: float) -> tuple[int, float]:
        """Mounting holes through the circular spline's rim (count 0: the rim is too narrow for any)."""
        p = self.gs.printing
        count, d = mounting_holes(root_radius, self.design.rim_width, SCREWS[p["screw"]].diameter + p["hole_clearance"],
                                  2 * p["nozzle"])
        return (count, d) if d >= HOLE_MIN_MM else (0, 0.0)



    def check_geometry(self) -> "Kit":
        """The wave generator's parts inside the flexspline and round the input, the rim, the cup's hub
        and the spacer (after the design's :meth:`~generator.design.gear_design.Design.check_geometry`)."""
        if self._checked_geometry:
            return self
        self.design.check_geometry()
        self._check_input()
        wp = self.wave_parts   # raises GeometryError where no bearing fits
        self._check_wave_parts(wp)
        if self.gs.printed:   # the printer's rules and the printed cup and spacer: a printed kit's only
            self._check_rim()
            cup = self.cup
            _, bottom = part_placements(self.gs, cup, wp)
            self.check_kit(cup, kit_dims(self.gs, cup, wp, bottom - cup.hub_thickness))
        self._checked_geometry = True
        return self

    def _check_input(self):
        """A D-bore's flat as the files write it (to output.precision) must stay inside the bore's radius:
        hd_wave_generator_*() assert bore_flat < bore / 2. A flat below a step of the precision rounds away."""
        hole, gs = self.input_bore, self.gs
        if hole.flat is None:
            return
        d = max(0, int(round(-math.log10(gs["output.precision"]))))
        step = 10.0 ** -d

        def fits(flat_depth: float) -> bool:   # input_bore's centre-to-flat, as written, inside the radius
            g = gs.values["wave_generator"]
            centre = 0.5 * g["shaft_size"] - flat_depth + 0.5 * gs["printing.shaft_clearance"]
            return round(round(centre, 4), d) < 0.5 * round(hole.diameter, d) - 0.5 * step
        given = gs["wave_generator.shaft_flat"]
        if not fits(given):
            least = next(k * step for k in range(1, 1000) if fits(k * step))
            raise ConfigError(f"wave_generator.shaft_flat: must be 0 (a round shaft) or at least {least:g} mm: a "
                              f"{given:g} mm flat leaves the D-bore's flat at its radius "
                              f"({round(hole.flat, d):g} of {0.5 * round(hole.diameter, d):g} mm) as the files "
                              f"write them to {step:g} mm, got {given:g}")

    def _check_wave_parts(self, wp):
        """The wave generator inside the flexspline and the input hole inside the wave generator: its
        hardware kind's checks (:meth:`generator.kit.hardware_kinds.HardwareKind.check`)."""
        inner = self.design.rings["deformed"].inner
        r_in = float(np.min(np.hypot(inner[:, 0], inner[:, 1])))
        wp.hardware.check(self.design, wp, r_in)

    def check_kit(self, cup, kit):
        """The cup's hub as flexspline_cup() asserts it, and the spacer's wall (the output hub that bolts
        to the cup's hub is generator.kit.housing's, checked there)."""
        count, hole, circle = cup.bolts
        rc = 0.5 * circle
        # The cup's hub: holes between the bore and the hub's edge, apart from each other.
        if not (rc - 0.5 * hole > 0.5 * cup.bore and rc + 0.5 * hole < 0.5 * cup.hub_diameter
                and hole < circle * math.sin(math.pi / count)):
            raise GeometryError(f"printing.screw: {count} {hole:g} mm holes on the {circle:g} mm bolt circle do not fit "
                                f"the flexspline's {cup.hub_diameter:g} mm hub round its {cup.bore:g} mm bore; allowed: "
                                f"a smaller screw, or a larger gear")
        hole_r = self.input_bore.radius
        if not kit.spacer_outside > kit.spacer_inside:
            raise GeometryError(f"wave_generator.shaft_size: the spacer round the {2 * hole_r:.2f} mm input has no "
                                f"wall left inside the screw heads")
        # The foot under the hub bolts' heads: each head on it with a nozzle width to spare, the
        # foot on the hub (kit_dims keeps FOOT_RIM inside the hub's edge where it can).
        wall = 2 * self.gs["printing.nozzle"]
        head = SCREWS[self.gs["printing.screw"]].head_diameter
        if not kit.foot_outside >= circle + head + wall - 1e-9:
            raise GeometryError(f"printing.screw: the spacer's foot under the cup's hub bolt heads ({head:g} mm on the "
                                f"{circle:g} mm circle, a nozzle width outside them) needs {circle + head + wall:g} mm, "
                                f"more than the {kit.foot_outside:g} mm the flexspline's {cup.hub_diameter:g} mm hub "
                                f"keeps ({FOOT_RIM:g} mm inside its edge); allowed: a smaller printing.screw or "
                                f"printing.nozzle, or a larger gear")

    def _check_rim(self):
        gs = self.gs
        rim = self.design.rim_width
        wall = 2 * gs["printing.nozzle"]
        if rim < wall:
            raise ConfigError(f"circular_spline.rim_width: must be at least two nozzle widths ({wall:g} mm, "
                              f"printing.nozzle), got {rim:g}")


    def warnings(self, cup, kit, cs_radius: float) -> list[str]:
        """Overstrain, a flexspline material the guide advises against, walls thinner than two
        nozzle widths, a rim too narrow for mounting holes. (A part larger than the build volume
        is an error: :meth:`check_build_volume`.)"""
        gs = self.gs
        out = []
        st = strain_summary(gs)
        if not st["ok"]:
            out.append(f"the flexspline's peak bending strain {st['peak_strain_pct']:.3f} % exceeds the "
                       f"{st['material']} allowable {st['allowable_pct']:.2f} % (generator/analysis/strain.py)")
        if not gs.printed:   # a machined set: the printer's walls, material advice and rim holes do not apply
            return out
        wall = 2 * gs["printing.nozzle"]
        for what, v in (("flexspline wall under the teeth", gs.wall_thickness), ("cup wall", cup.wall),
                        ("diaphragm", cup.diaphragm)):
            if v < wall - 1e-9:
                out.append(f"the {what} is {v:.3f} mm, thinner than two nozzle widths ({wall:g} mm)")
        advice = self.material_advice()
        if advice:
            out.append(advice)
        if self.mounting_holes(self.design.circular_spline.root_radius)[0] == 0:
            out.append(f"the circular spline's {self.design.rim_width:g} mm rim (circular_spline.rim_width) is too narrow "
                       f"for mounting holes of at least {HOLE_MIN_MM:g} mm: it has none")
        return out


    # --- what a maker is told before printing: the build volume, the flexspline's material ----------
    def check_build_volume(self, sizes: dict) -> None:
        """Refuse a gear set with a printable part larger than the build volume (printing.build_x, _y, _z).

        ``sizes``: each part's (x, y, z) as it lies on the bed [mm]
        (:func:`generator.kit.print_size.print_sizes`). A part fits when z <= build_z and its footprint
        fits the bed either way round (a slicer turns it by 90 deg): the longer side along the
        longer bed axis, the shorter along the shorter. One line names the first field that is too
        small, the largest part that needs more and its size (and the other fields too small), so
        one change makes every part fit.
        """
        gs = self.gs
        bed = {"printing.build_x": gs["printing.build_x"], "printing.build_y": gs["printing.build_y"]}
        (long_f, long_v), (short_f, short_v) = sorted(bed.items(), key=lambda kv: -kv[1])
        limits = {long_f: long_v, short_f: short_v, "printing.build_z": gs["printing.build_z"]}
        need = {}   # field -> (largest size it must hold, the part)
        for part, (x, y, z) in sizes.items():
            for f, v in ((long_f, max(x, y)), (short_f, min(x, y)), ("printing.build_z", z)):
                if v > limits[f] + 1e-9 and v > need.get(f, (0.0, ""))[0]:
                    need[f] = (v, part)
        if not need:
            return
        field = next(f for f in ("printing.build_x", "printing.build_y", "printing.build_z") if f in need)
        v, part = need[field]
        x, y, z = sizes[part]
        also = "".join(f"; {f} too: at least {_mm_up(w)} mm for the {p.replace('_', ' ')}"
                       for f, (w, p) in need.items() if f != field)
        optional = "; kit.measuring = false leaves the torque arm and dial out" if part in MEASURING else ""
        raise ConfigError(f"{field}: must be at least {_mm_up(v)} mm for the {part.replace('_', ' ')} "
                          f"({_mm_up(x)} x {_mm_up(y)} x {_mm_up(z)} mm as printed, "
                          f"{ORIENTATION.get(part, 'as generated')}{also}{optional}), got {limits[field]:g}")

    def material_advice(self) -> str | None:
        """The line for a flexspline material the guide advises against (PLA; docs/printing.md,
        Materials), with the reason; None for the others."""
        gs = self.gs
        if gs["flexspline.material"] != "PLA":
            return None
        st = strain_summary(gs)
        margin = st["allowable_pct"] / st["peak_strain_pct"]
        return (f"flexspline.material: PLA is advised against for the flexspline (docs/printing.md, Materials): "
                f"its margin of {margin:.1f} on the nominal bending strain is {margin / 2:.1f} to {margin / 1.5:.1f} "
                f"at the tooth roots (x1.5 to 2), it cracks without warning, and it creeps at room temperature "
                f"into a permanent oval; print it in PETG or TPU 95A")




def _mm_up(v: float) -> str:
    """A size in mm for a message, rounded up to 0.01 mm (so that the value named fits)."""
    return f"{math.ceil(v * 100 - 1e-6) / 100:g}"


#: The kit round a design, built once per Design object.
kit_of: "OncePer" = OncePer(Kit)


def _variant_model(gs: GearSet, command: str) -> GearModel:
    """Another listed type's kit round the one ring set; its refusal names the list and the type."""
    try:
        return build_model(gs, command, variants=False)
    except (ConfigError, GeometryError) as e:
        raise type(e)(f"kit.wave_generators: with the wave generator {gs['wave_generator.type']!r}, {e}") from None


def build_model(gs: GearSet, command: str = "", variants: bool = True) -> GearModel:
    """Compute every number the generated SCAD files need, from the gear set's checked design, and judge
    the kit built round it.

    The design judges the gears (:meth:`generator.design.gear_design.Design.check`); this builds
    the wave generator's parts, the cup and the printed kit from the design's numbers and then
    judges what it built (:class:`Kit`: parts inside the flexspline, walls, fits, the build
    volume), each refusal one line naming the field.

    With several ``kit.wave_generators`` the other listed types' kits are built too (``variants``;
    their rings are this one's: :attr:`GearSet.ring_set`), and the data gets a second check value
    ``ring_check`` of what the ring set's files read (the tooth, the round ring, the circular
    spline), the same for every listed type.
    """
    design = design_of(gs)
    kit = kit_of(design)
    # the same order of checks as ever: the gears' geometry, the kit's parts round them, then x2
    design.check_geometry()
    kit.check_geometry()
    design.check()
    curve = design.curve
    n = gs["flexspline.points_per_flank"]
    local = local_tooth(gs.tooth, curve.r_m, n)
    table = placement_table(curve, gs.z1)
    # The rings the design checked: the round outline, and the deformed ring's inner wall in
    # the wave generator's frame at phase 0 (the one the SCAD rotates with the wave generator).
    round_ring, inner = design.rings["undeformed"], design.rings["deformed"].inner
    cs = design.circular_spline
    rim = design.rim_width
    bolts = kit.mounting_holes(cs.root_radius)
    cup = kit.cup
    wp = kit.wave_parts
    screw = SCREWS[gs.printing["screw"]]
    places, bottom = part_placements(gs, cup, wp)
    # a clamped wave generator (every type on a motor shaft) keeps a running gap above the spacer,
    # which then only catches it should the set screw slip; a hand crank's rests on it
    spacer = kit_dims(gs, cup, wp, bottom - cup.hub_thickness - (RUN_GAP if wp.input.kind != "hex" else 0.0))
    warnings = kit.warnings(cup, spacer, cs.root_radius + rim)
    space = emitted_space(design) if design.conjugate else None
    model = GearModel(
        gear_set=gs, z1=gs.z1, z2=gs.z2, ratio=gs.ratio, perimeter=curve.perimeter,
        tooth_local=local, table=table, inner=inner,
        round_inner_radius=curve.r_m - 0.5 * gs.wall_thickness,
        round_outline=round_ring.outer, circular_spline=cs, cs_rim_width=rim, cs_bolts=bolts,
        wave_parts=wp, cup=cup, kit=spacer, placements=places, screw=screw,
        meta={"version": __version__, "command": command, "warnings": warnings,
              "data_check": data_check(gs.z1, gs.z2, local, table, inner, cs if space is None else space, wp)},
        cs_space=space,
    )
    if len(gs.wave_types) > 1:
        model.meta["ring_check"] = data_check(gs.z1, gs.z2, local, round_ring.outer, [gs.neutral_radius],
                                              cs if space is None else space)
        if variants:
            model = replace(model, variants={t: _variant_model(gs.variant(t), command)
                                             for t in gs.wave_types if t != gs["wave_generator.type"]})
    if not gs.printed:   # a machined set: the gears alone, no printed kit, no build volume
        return model
    # The printed kit around the gears (housing, motor mount, output hub, coupons) is sized from
    # the gears' numbers; generator.kit.housing raises the one-line error where it cannot be built.
    model = replace(model, housing=housing_kit(model))
    coupons = coupon_dims(model)   # from the housing's own seat, journal and tube numbers
    # A tooth coupon's variant whose ring the library would refuse (e.g. less backlash beside a
    # deep clearance: the spaces close) is left out; the kit's own value always fits.
    t = coupons["teeth"]
    keep = [i for i, b in enumerate(t["backlash"]) if design.circular_spline_fits(b)]
    coupons["teeth"] = {**t, "values": [t["values"][i] for i in keep], "backlash": [t["backlash"][i] for i in keep]}
    model = replace(model, coupons=coupons)
    # every printable part must fit the build volume (one line naming the field, before a file is written)
    kit.check_build_volume(print_sizes(model))
    return model
