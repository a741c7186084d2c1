"""The gear set's printed parts: flexspline, circular spline, wave generator, spacer, and the
deformed flexspline (assembled/, for looking at)."""

from __future__ import annotations

import math

import numpy as np

from generator.foundation.layout import part_file
from generator.kit.housing import clamp_dims
from generator.kit.parts.base import GuideStep, Kind, Part, by_type_rows, row, swapped_name, with_output, with_wave
from generator.kit.parts.registry import register

#: Suggested filament for each rigid printed part.
RIGID = "PETG or PLA (stiff, printed solid or with 4+ walls)"


def petg(model) -> str:
    return "PETG"


def _box(lo, hi, height: float) -> tuple[float, float, float]:
    return (float(hi[0] - lo[0]), float(hi[1] - lo[1]), float(height))


def _circles(centers, radii) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper corner of the box round circles (centre (x, y), radius)."""
    c = np.asarray(centers, float).reshape(-1, 2)
    r = np.broadcast_to(np.asarray(radii, float), (len(c),))[:, None]
    return (c - r).min(axis=0), (c + r).max(axis=0)


def wave_generator_size(wp, clamp=None) -> tuple[float, float, float]:
    """The wave generator as printed: the roller carrier's plate is the hull of its hub and the pegs'
    bosses ((axle + roller) / 2 across, scad/wave_generator.scad), with the set-screw clamp's boss
    (``clamp.boss`` = [diameter, height] on the plate; generator.kit.housing.clamp_dims) standing among the
    pegs; the dual-disk hub is its two journals (``axle`` across) on the disks' centres; a cam is
    its profile (the clamps of the cam and the dual-disk are inside them)."""
    if wp.kind == "cam":
        p = np.asarray(wp.profile, float)
        return _box(p.min(axis=0), p.max(axis=0), wp.height)
    if wp.kind == "rollers":
        boss = 0.5 * (wp.axle + 2 * wp.radius)
        centers = np.vstack([wp.centers, [[0.0, 0.0]]])
        radii = [0.5 * boss] * len(wp.centers) + [0.5 * wp.hub_diameter]
        height = wp.height
        if clamp is not None and clamp.boss is not None:
            centers, radii = np.vstack([centers, [[0.0, 0.0]]]), radii + [0.5 * clamp.boss[0]]
            height = max(height, wp.plate + clamp.boss[1])
        return _box(*_circles(centers, radii), height)
    lo, hi = _circles(wp.centers, 0.5 * wp.axle)
    if wp.gap > 0:   # the collar between the disks: the lens where two circles of axle / 2 + collar overlap
        collar = (2 * wp.radius - wp.axle) / 10
        lo2, hi2 = _lens_box(wp.centers[0], wp.centers[1], 0.5 * wp.axle + collar)
        lo, hi = np.minimum(lo, lo2), np.maximum(hi, hi2)
    return _box(lo, hi, wp.height)


def _lens_box(c0, c1, r: float) -> tuple[np.ndarray, np.ndarray]:
    """Box round the intersection of two circles of radius r: along each axis direction u the lens
    reaches c_i + r u where that point lies in the other circle, else one of the circles' crossings."""
    c0, c1 = np.asarray(c0, float), np.asarray(c1, float)
    d = np.linalg.norm(c1 - c0)
    mid = 0.5 * (c0 + c1)
    h = math.sqrt(max(r * r - 0.25 * d * d, 0.0))
    n = np.array([-(c1 - c0)[1], (c1 - c0)[0]]) / d if d > 0 else np.array([0.0, 1.0])
    pts = [mid + h * n, mid - h * n]
    for u in np.eye(2).tolist() + (-np.eye(2)).tolist():
        for a, b in ((c0, c1), (c1, c0)):
            q = a + r * np.asarray(u)
            if np.linalg.norm(q - b) <= r + 1e-12:
                pts.append(q)
    pts = np.array(pts)
    return pts.min(axis=0), pts.max(axis=0)


register(
    Part(name="flexspline_assembled", kind=Kind.ASSEMBLED, order=0, template="flexspline_assembled.scad.j2",
         library=("tooth_ring.scad",), material=None, orientation=None, supports=None, print_size=None,
         mesh=True, profile_2d=True, placement=None, bom=None, bom_order=0, guide=(), coupons=(), machined=True),
    Part(name="flexspline", kind=Kind.PRINTED, order=10, template="flexspline.scad.j2",
         library=("tooth_ring.scad", "flexspline.scad"),
         material=lambda model: model.gear_set["flexspline.material"],
         orientation="standing on its bottom, open end up", supports="none",
         # the cup standing on its bottom, 2 r_tip across, cup length + face width high
         print_size=lambda m: (2 * m.gear_set.tooth.tip_radius, 2 * m.gear_set.tooth.tip_radius,
                               m.cup.length + m.gear_set["flexspline.width"]),
         mesh=True, profile_2d=True,
         placement=lambda m, ph: [("flexspline", "flexspline", part_file("flexspline"),
                                   with_output(m, ph) @ m.placements["flexspline"].matrix(), True)],
         bom=lambda m: [row("print", "flexspline", 1, f"flexspline.stl, {m.gear_set['flexspline.material']}",
                            "the flexible cup with the outer teeth; print upright, 3 or more perimeters so the "
                            "wall under the teeth is solid")],
         bom_order=10,
         guide=(GuideStep(50, "flexspline", ("flexspline",), ("flexspline",), alone=False, cut=True),),
         coupons=("coupon_teeth", "coupon_flex", "coupon_screw"), machined=True),
    Part(name="circular_spline", kind=Kind.PRINTED, order=20, template="circular_spline.scad.j2",
         library=("circular_spline.scad",), material=petg, orientation="flat", supports="none",
         # 2 (r_root + rim) across, the face width high
         print_size=lambda m: (2 * (m.circular_spline.root_radius + m.cs_rim_width),
                               2 * (m.circular_spline.root_radius + m.cs_rim_width), m.gear_set["flexspline.width"]),
         mesh=True, profile_2d=True,
         placement=lambda m, ph: [("circular_spline", "circular spline", part_file("circular_spline"),
                                   m.placements["circular_spline"].matrix(), True)],
         bom=lambda m: [row("print", "circular spline", 1, f"circular_spline.stl, {RIGID}",
                            "the fixed ring with the inner teeth and the mounting holes; print flat")],
         bom_order=20,
         guide=(GuideStep(70, "circular spline", ("circular_spline",), ("circular_spline",), alone=False, cut=False),),
         coupons=("coupon_teeth", "coupon_screw", "coupon_tube"), machined=True),
    Part(name="wave_generator", kind=Kind.PRINTED, order=30, template="wave_generator.scad.j2",
         library=("wave_generator.scad",), material=petg, orientation="as generated (plate or cam down)",
         supports="none",
         print_size=lambda m: wave_generator_size(m.wave_parts, clamp_dims(m.gear_set, m.wave_parts)),
         mesh=True, profile_2d=False,
         placement=lambda m, ph: [("wave_generator", "wave generator", part_file("wave_generator"),
                                   with_wave(m, ph) @ m.placements["wave_generator"].matrix(), False)],
         bom=lambda m: by_type_rows(m, lambda m, t: [row(
             "print", "wave generator", 1, f"{swapped_name('wave_generator', t) if t else 'wave_generator'}.stl, {RIGID}",
             m.wave_parts.hardware.print_use)]),
         bom_order=30, guide=(), coupons=("coupon_bore", "coupon_bearing"), machined=False),
    Part(name="spacer", kind=Kind.PRINTED, order=40, template="spacer.scad.j2",
         library=("wave_generator.scad",), material=petg, orientation="upright, its foot on the bed", supports="none",
         print_size=lambda m: (m.kit.foot_outside, m.kit.foot_outside, m.kit.spacer_length),
         mesh=True, profile_2d=False,
         placement=lambda m, ph: [("spacer", "spacer", part_file("spacer"),
                                   with_output(m, ph) @ m.placements["spacer"].matrix(), True)],
         bom=lambda m: by_type_rows(m, lambda m, t: [row(
             "print", "spacer", 1, f"{swapped_name('spacer', t) if t else 'spacer'}.stl, {RIGID}",
             ("holds the hand crank's wave generator in the tooth ring's plane" if m.wave_parts.input.kind == "hex" else
              "stops 0.5 mm short of the clamped wave generator and only catches it should the set screw slip") +
             f"; its {m.kit.foot:g} mm foot is clamped on the cup's hub under the {m.kit.foot_holes[0]} hub bolts' heads, "
             "which go through its holes and centre it: held both ways, standing or turned over; print upright, "
             "foot down")]),
         bom_order=40,
         # before the hub bolts: their heads clamp its foot
         guide=(GuideStep(60, "spacer, hub screws and grease", ("spacer", "hub_screws"), ("spacer", "hub_screws"), alone=False,
                          cut=True),),
         coupons=(), machined=False),
)
