"""STEP files of the gears, from a CAD kernel (build123d on OpenCASCADE), for CAD and CAM.

``hdgear step CONFIG --out OUT`` (``make step``) writes ``OUT/step/``:

* ``flexspline.step``: the flexspline cup with its teeth as machined (undeformed), the shape of
  ``print/flexspline.scad`` (scad/flexspline.scad's ``hd_flexspline_cup``) with exact surfaces;
* ``circular_spline.step``: the circular spline (``print/circular_spline.scad``);
* ``assembly.step``: the drive at wave-generator angle 0 (the circular spline, the flexspline's
  tooth ring deformed as ``assembled/flexspline_assembled.scad``, the wave generator's rollers or
  cam), each part a named solid.

Tooth flanks are B-spline curves interpolated through the exact flank points with the exact
tangents there (OCC's ``GeomAPI_Interpolate`` through build123d's ``Edge.make_spline``), and
extruded along the axis: each flank face is a B-spline-based surface of linear extrusion, not
facets. The number of interpolation points is doubled until the fit, measured by sampling the
exact flank between the interpolation points, lies within :data:`FIT_TOLERANCE`
(:func:`fitted_flank` says the measured figure). Tip, root and crest lands are exact circular
arcs; the circular spline's involute space is ``InternalGear.space_half_angle`` (its tangent
in closed form, :func:`cs_flank_points`).

The flexspline's deformed tooth ring in the assembly is the paper's: each tooth the same fitted
tooth, carried by one rigid transform to its root point on the deformed neutral curve (equal arc
length, turned by lambda: :func:`generator.geometry.tooth_placement.place_teeth`); its inner wall
a periodic B-spline through the inner wall's points (``GearModel.inner``).

* ``wave_generator.step``: a cam type's cam profile extruded, or the bearings of a roller or disk
  type (:func:`wave_generator_solids`);
* ``output_hub.step``: the printed kit's output hub from its record's dimensions (:func:`output_hub_solid`).

Kit parts that are SCAD polyhedra of the printed kit (the roller carrier, the housing, ...) get no
STEP here: they are built point for point in OpenSCAD, and a STEP is written only for a part that
is a true solid of the same shape.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
from build123d import Compound, Edge, Face, Location, Plane, Solid, Vector, Wire, export_step
from OCP.BRep import BRep_Tool
from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
from OCP.gp import gp_Pnt

from generator.design.gear_design import design_of
from generator.foundation.fileio import OutputFolder
from generator.geometry.curve import TWO_PI
from generator.geometry.tooth_placement import place_teeth
from generator.kit.model import GearModel

#: The STEP files' folder in the output folder.
STEP_DIR = "step"
#: Bound on the B-spline flank's distance from the exact flank [mm] (1 um).
FIT_TOLERANCE = 1e-3
#: The fit is refined until it is this far inside FIT_TOLERANCE (the margin for the STEP's own rounding).
FIT_TARGET = 0.1 * FIT_TOLERANCE
#: Exact points sampled between two interpolation points to measure the fit.
FIT_PROBES = 7
#: Knot spans of one B-spline edge: a flank is a chain of such edges (G1 at the joins, through the
#: same exact points and tangents). OCC's mass properties (a fixed Gauss order per edge and face,
#: what CAD programs on OCC report) are off by 0.35 % on one 32-span flank's prism and by 7e-5
#: with 4-span edges (one tooth of the demo, measured against the face's area times its height).
SPANS = 4
#: A fixed STEP header time stamp: the same model gives the same bytes (make's timestamps stay meaningful).
STAMP = datetime(2000, 1, 1, tzinfo=timezone.utc)


# --- the flanks, fitted ---------------------------------------------------------------------------

@dataclass(frozen=True)
class FlankFit:
    """One flank's interpolation: points, tangents (unit) and the measured fit [mm]."""

    points: np.ndarray      # (n, 2) gear frame
    tangents: np.ndarray    # (n, 2)
    deviation: float        # largest distance of the exact flank's probes from the B-spline [mm]
    #: Where the flank has corners: one edge per (points, tangents) piece, the pieces meeting in a
    #: point with each its own tangent; None: one smooth chain (_splines).
    segments: tuple | None = None

    def edges(self, z: float = 0.0, mirror: bool = False, reverse: bool = False) -> list[Edge]:
        return _splines(self.points, self.tangents, z, mirror, reverse)

    def chain(self, z: float = 0.0, flip_y: bool = False, reverse: bool = False) -> list[Edge]:
        """The flank's edges at height z, mirrored in the x axis where `flip_y`, run backwards where `reverse`."""
        f = np.array([1.0, -1.0]) if flip_y else np.array([1.0, 1.0])
        if self.segments is None:
            return _splines(self.points * f, self.tangents * f, z, reverse=reverse)
        segs = self.segments[::-1] if reverse else self.segments
        return [_spline(p * f, t * f, z, reverse=reverse) for p, t in segs]


def _splines(points, tangents, z=0.0, mirror=False, reverse=False, periodic=False) -> list[Edge]:
    """The B-spline edges through `points` with their `tangents`, :data:`SPANS` spans each (closed
    round to the first point where `periodic`)."""
    p, t = np.asarray(points, float), np.asarray(tangents, float)
    if periodic:
        p, t = np.concatenate([p, p[:1]]), np.concatenate([t, t[:1]])
    if mirror:
        p, t = p * [-1.0, 1.0], t * [-1.0, 1.0]
    if reverse:
        p, t = p[::-1], -t[::-1]
    n = len(p) - 1
    pieces = max(1, round(n / SPANS))
    cuts = np.unique(np.round(np.linspace(0, n, pieces + 1)).astype(int))
    return [_spline(p[i:j + 1], t[i:j + 1], z) for i, j in zip(cuts[:-1], cuts[1:])]


def _spline(points, tangents, z=0.0, mirror=False, reverse=False) -> Edge:
    p, t = np.asarray(points, float), np.asarray(tangents, float)
    if mirror:
        p, t = p * [-1.0, 1.0], t * [-1.0, 1.0]
    if reverse:
        p, t = p[::-1], -t[::-1]
    return Edge.make_spline([Vector(x, y, z) for x, y in p], tangents=[Vector(x, y, 0) for x, y in t],
                            scale=True)


def _deviation(edges: list[Edge], exact: np.ndarray) -> float:
    """Largest distance of the points `exact` (n, 2), at z = 0, from the chain of edges [mm]
    (OCC's projection onto each edge's curve, the nearest edge's)."""
    curves = [BRep_Tool.Curve_s(e.wrapped, 0.0, 1.0) for e in edges]
    # each edge's box, 10 um wider than its ends and control points reach: a point farther than the
    # bound from every box is projected onto all edges (so the answer never depends on the boxes)
    boxes = []
    for e in edges:
        bb = e.bounding_box()
        boxes.append((bb.min.X - 0.01, bb.min.Y - 0.01, bb.max.X + 0.01, bb.max.Y + 0.01))
    boxes = np.array(boxes)
    worst = 0.0
    for x, y in exact:
        near = np.flatnonzero((boxes[:, 0] <= x) & (x <= boxes[:, 2]) & (boxes[:, 1] <= y) & (y <= boxes[:, 3]))
        best = math.inf
        for i in near:
            proj = GeomAPI_ProjectPointOnCurve(gp_Pnt(float(x), float(y), 0.0), curves[i])
            if proj.NbPoints():
                best = min(best, proj.LowerDistance())
        if best > 0.01:         # not within any box's margin: every edge
            for c in curves:
                proj = GeomAPI_ProjectPointOnCurve(gp_Pnt(float(x), float(y), 0.0), c)
                if proj.NbPoints():
                    best = min(best, proj.LowerDistance())
        worst = max(worst, best)
    return worst


def fitted_flank(flank, start: int = 16, limit: int = 1024) -> FlankFit:
    """The interpolation of a flank within :data:`FIT_TARGET`.

    ``flank(s)`` gives (points (n, 2), unit tangents (n, 2)) at parameters s in [0, 1] (root to
    tip, or tip to root for a space). The spline goes through ``n`` equally spaced s with their
    tangents; between every two of them :data:`FIT_PROBES` exact points are projected onto it, and
    ``n`` doubles until the largest distance is below :data:`FIT_TARGET`.
    """
    n = start
    while True:
        s = np.linspace(0.0, 1.0, n + 1)
        p, t = flank(s)
        probes = (s[:-1, None] + np.diff(s)[:, None] * (np.arange(1, FIT_PROBES + 1) / (FIT_PROBES + 1))).ravel()
        dev = _deviation(_splines(p, t), flank(probes)[0])
        if dev <= FIT_TARGET or n >= limit:
            if dev > FIT_TOLERANCE:
                raise RuntimeError(f"the flank's B-spline stays {dev * 1e3:.3f} um from the exact flank "
                                   f"with {n + 1} points (allowed {FIT_TOLERANCE * 1e3:g} um)")
            return FlankFit(p, t, dev)
        n *= 2


def cs_flank_points(cs, r_lo: float, r_hi: float):
    """The circular spline's +psi flank, from radius r_lo (the tip circle) to r_hi (the root circle).

    Returns ``flank(s)`` for :func:`fitted_flank`: points rho (cos psi, sin psi) with
    psi = ``cs.space_half_angle(rho)`` and rho = r_lo + s (r_hi - r_lo), space 0 centred on +x,
    and unit tangents d/drho = (cos psi, sin psi) + rho psi' (-sin psi, cos psi), where
    psi' = -sqrt(rho^2 / r_b^2 - 1) / rho above the base circle (d inv(phi) / drho = tan(phi) / rho,
    phi = acos(r_b / rho)) and 0 below it (the radial piece).
    """
    rb = cs.base_radius

    def flank(s):
        rho = r_lo + np.asarray(s, float) * (r_hi - r_lo)
        psi = cs.space_half_angle(rho)
        dpsi = np.where(rho > rb, -np.sqrt(np.maximum(rho * rho / rb**2 - 1.0, 0.0)) / rho, 0.0)
        c, sn = np.cos(psi), np.sin(psi)
        p = np.stack([rho * c, rho * sn], -1)
        t = np.stack([c - rho * dpsi * sn, sn + rho * dpsi * c], -1)
        return p, t / np.linalg.norm(t, axis=1)[:, None]
    return flank


# --- edges and wires --------------------------------------------------------------------------------

def _arc(r: float, a0: float, a1: float, z: float = 0.0, cx=0.0, cy=0.0) -> Edge:
    """The arc of radius r from polar angle a0 to a1 [rad], counter-clockwise when a1 > a0."""
    if a1 < a0:
        return _arc(r, a1, a0, z, cx, cy).reversed()
    mid = 0.5 * (a0 + a1)
    pts = [Vector(cx + r * math.cos(a), cy + r * math.sin(a), z) for a in (a0, mid, a1)]
    return Edge.make_three_point_arc(*pts)


def _rotate2(p: np.ndarray, a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.asarray(p, float) @ np.array([[c, s], [-s, c]])


def _polar(p) -> float:
    return math.atan2(p[1], p[0])


class Tooth:
    """The flexspline tooth, fitted once: its right flank's spline and the tip arc, gear frame (axis +y)."""

    def __init__(self, profile):
        self.profile = profile
        self.fit = fitted_flank(profile.flank_points)
        self.tip_radius = float(profile.tip_radius)
        self.root_radius = float(profile.root_radius)

    def edges(self, z: float, turn: float = 0.0, shift=(0.0, 0.0)) -> list[Edge]:
        """Right flank, tip arc, left flank (counter-clockwise about the gear centre), the tooth's axis
        turned from +y by `turn` [rad] about the origin and then moved by `shift` [mm]."""
        loc = Location((shift[0], shift[1], 0.0), (0, 0, 1), math.degrees(turn))
        right = self.fit.edges(z)
        left = self.fit.edges(z, mirror=True, reverse=True)
        a = _polar(self.fit.points[-1])
        tip = _arc(self.tip_radius, a, math.pi - a, z)
        return [e.moved(loc) for e in (*right, tip, *left)]


def round_teeth_wire(tooth: Tooth, teeth: int, z: float) -> tuple[Wire, list[float]]:
    """The undeformed toothed outline at height z: tooth k's axis at 2 pi k / z1 (hd_round_placements),
    neighbouring teeth joined by the root circle's arc. Returns the wire and the polar angles of its
    edges' first vertices (increasing), for the taper's matching wire."""
    edges = []
    pitch = TWO_PI / teeth
    a_root = _polar(tooth.fit.points[0])       # the right root point's polar angle, axis at +y
    for k in range(teeth):
        turn = k * pitch - 0.5 * math.pi
        edges += tooth.edges(z, turn)
        r1 = math.pi - a_root + turn
        nxt = a_root + (k + 1) * pitch - 0.5 * math.pi
        if nxt - r1 > 1e-9:
            edges.append(_arc(tooth.root_radius, r1, nxt, z))
    angles = np.unwrap([math.atan2(e.position_at(0).Y, e.position_at(0).X) for e in edges])
    return Wire(edges), list(angles)


def _closed_curve(points) -> Wire:
    """A closed smooth curve through the points (the inner wall, a cam): B-spline edges of
    :data:`SPANS` spans, the tangents the central differences of the points (a C1 curve; a point
    list, not a formula, is all the model has of it)."""
    p = np.asarray(points, float)
    t = np.roll(p, -1, axis=0) - np.roll(p, 1, axis=0)
    return Wire(_splines(p, t / np.linalg.norm(t, axis=1)[:, None], periodic=True))


def _circle_wire_at(r: float, angles: list[float], z: float) -> Wire:
    """A full circle of radius r split at the polar angles `angles` (increasing, within one turn)."""
    a = list(angles) + [angles[0] + TWO_PI]
    return Wire([_arc(r, a[i], a[i + 1], z) for i in range(len(angles))])


def _prism(wire: Wire, h: float, holes: list | None = None) -> Solid:
    """The face bounded by `wire` (less `holes`) extruded by h along +z."""
    return Solid.extrude(Face(wire, holes or []), (0, 0, h))


def _one_solid(shape, name: str) -> Solid:
    solids = shape.solids()
    if len(solids) != 1:
        raise RuntimeError(f"{name}: the kernel made {len(solids)} solids, not one")
    s = solids[0]
    s.label = name
    return s


# --- the parts ----------------------------------------------------------------------------------------

def flexspline_solid(model: GearModel, tooth: Tooth) -> Solid:
    """The cup of scad/flexspline.scad's hd_flexspline_cup (fillet 0) with the template's sizes
    (``GearModel.cup``): the plain wall (radius inner + cup_wall) up to cup_length - taper, the
    taper (a ruled surface from that circle to the toothed outline at cup_length, point for point
    on the same polar angle, as the SCAD rings), the teeth up to cup_length + width, the inner
    wall, the diaphragm, the hub with its bore and bolt holes."""
    gs, cup = model.gear_set, model.cup
    width = float(gs["flexspline.width"])
    ri = float(model.round_inner_radius)
    rw = ri + float(cup.wall)
    zc = float(cup.length - cup.taper)
    ztop = float(cup.length) + width
    top, angles = round_teeth_wire(tooth, model.z1, float(cup.length))
    # One ruled loft through four sections, no boolean: the wall (circle to circle), the taper
    # (circle to teeth, each edge to the edge on the same polar angles) and the teeth (teeth to teeth).
    sections = [_circle_wire_at(rw, angles, 0.0), _circle_wire_at(rw, angles, zc), top,
                round_teeth_wire(tooth, model.z1, ztop)[0]]
    outer = Solid.make_loft(sections, ruled=True)
    # the cavity: the inner wall down to the diaphragm, round the hub boss
    cavity = Solid.make_cylinder(ri, ztop + 1.0 - cup.diaphragm, Plane.XY.offset(cup.diaphragm))
    boss = Solid.make_cylinder(0.5 * cup.hub_diameter, cup.hub_thickness)
    cut = cavity.cut(boss)
    if cup.bore > 0:
        cut = cut.fuse(Solid.make_cylinder(0.5 * cup.bore, ztop + 2.0, Plane.XY.offset(-1.0)))
    count, d, circle = cup.bolts
    for k in range(int(count)):
        a = TWO_PI * k / count
        c = 0.5 * circle
        cut = cut.fuse(Solid.make_cylinder(0.5 * d, cup.hub_thickness + 2.0,
                                           Plane((c * math.cos(a), c * math.sin(a), -1.0))))
    return _one_solid(outer.cut(cut), "flexspline")


def circular_spline_outline(model: GearModel, z: float) -> tuple[Wire, FlankFit]:
    """The circular spline's toothed hole at height z (space k centred on 2 pi k / z2, as
    scad/circular_spline.scad): per space the -psi flank out to the root circle, the root arc,
    the +psi flank in, the crest arc to the next space."""
    cs = model.circular_spline
    if model.cs_space is not None:
        raise NotImplementedError("the conjugate circular spline's STEP is not written yet")
    r_a, r_f = float(cs.tip_radius), float(cs.root_radius)
    fit = fitted_flank(cs_flank_points(cs, r_a, r_f))
    psi_a, psi_f = float(cs.space_half_angle(r_a)), float(cs.space_half_angle(r_f))
    teeth = cs.teeth
    pitch = TWO_PI / teeth
    edges = []
    for k in range(teeth):
        a = k * pitch
        loc = Location((0, 0, 0), (0, 0, 1), math.degrees(a))
        # the -psi flank is the +psi flank mirrored in the x axis (tip to root: its own direction)
        minus = fit.chain(z, flip_y=True)
        plus = fit.chain(z, reverse=True)
        edges += [e.moved(loc) for e in (*minus, _arc(r_f, -psi_f, psi_f, z), *plus)]
        edges.append(_arc(r_a, a + psi_a, a + pitch - psi_a, z))
    return Wire(edges), fit


def circular_spline_solid(model: GearModel, z0: float = 0.0) -> tuple[Solid, FlankFit]:
    """scad/circular_spline.scad's hd_circular_spline: the outside circle (root radius + rim_width)
    minus the toothed hole and the mounting holes (on the rim's middle circle, the first at +x),
    extruded over the face width from z0."""
    cs = model.circular_spline
    width = float(model.gear_set["flexspline.width"])
    hole, fit = circular_spline_outline(model, z0)
    # the root circle the rim stands on: a conjugate space's last row (circular_spline.scad's _root)
    root = float(model.cs_space[-1, 0]) if model.cs_space is not None else float(cs.root_radius)
    R = root + float(model.cs_rim_width)
    count, d = model.cs_bolts
    inner = [hole]
    c = 0.5 * (R + root)
    for k in range(int(count)):
        a = TWO_PI * k / count
        inner.append(Wire([Edge.make_circle(0.5 * d, Plane((c * math.cos(a), c * math.sin(a), z0)))]))
    return _one_solid(_prism(Wire([Edge.make_circle(R, Plane.XY.offset(z0))]), width, inner), "circular_spline"), fit


def deformed_ring_solid(model: GearModel, tooth: Tooth, phase: float = 0.0) -> Solid:
    """assembled/flexspline_assembled.scad at wave-generator angle 0: the fitted tooth carried to each
    root point on the deformed neutral curve and turned by lambda (equal arc length), neighbouring
    teeth joined by the root chord as there, the inner wall a periodic B-spline through its points."""
    gs = model.gear_set
    pl = place_teeth(gs.curve(), model.z1, phase=phase)
    r_m = float(gs.neutral_radius)
    edges = []
    first = last = None
    for k in range(model.z1):
        turn = float(pl.axis_angle[k]) - 0.5 * math.pi
        # local frame: the gear frame moved by -r_m along y, then turned and carried to the root point
        es = [e.moved(Location((0, -r_m, 0))) for e in tooth.edges(0.0)]
        es = [e.moved(Location((float(pl.root[k][0]), float(pl.root[k][1]), 0), (0, 0, 1), math.degrees(turn)))
              for e in es]
        if last is not None:
            edges.append(Edge.make_line(last, es[0].position_at(0)))
        first = first or es[0].position_at(0)
        edges += es
        last = es[-1].position_at(1)
    edges.append(Edge.make_line(last, first))
    wall = _closed_curve(model.inner)
    h = float(gs["flexspline.width"])
    return _one_solid(_prism(Wire(edges), h, [wall]), "flexspline")


def rollers_solids(model: GearModel) -> list[Solid]:
    """The wave generator's rollers at angle 0: each bearing's outer race as a cylinder of its
    radius, over its width, centred on the tooth ring's mid-plane (the bought bearings; the printed
    carrier is a SCAD polyhedron, see the module's docstring)."""
    wp = model.wave_parts
    width = float(model.gear_set["flexspline.width"])
    h = float(wp.width)
    out = []
    for i, (x, y) in enumerate(np.asarray(wp.centers, float)):
        s = Solid.make_cylinder(float(wp.radius), h, Plane((float(x), float(y), 0.5 * (width - h))))
        s.label = f"{'disk' if wp.kind == 'disks' else 'roller'}_{i + 1}"
        out.append(s)
    return out


def cam_solid(model: GearModel) -> Solid:
    """A cam wave generator's disk: the cam profile (a periodic B-spline through its points)
    over the tooth ring's face width."""
    wp = model.wave_parts
    wire = _closed_curve(wp.profile)
    return _one_solid(_prism(wire, float(model.gear_set["flexspline.width"])), "wave_generator")


def wave_generator_solids(model: GearModel) -> list[Solid]:
    """``step/wave_generator.step``: what of the wave generator is a true solid of its shape.

    A cam type: the cam profile (the deformed inner wall moved in by the race gap, ``wp.profile``)
    as a periodic B-spline through its points, extruded over the face width: the outline to cut or
    machine a cam from, without the printed part's bore and clamp. A roller or disk type: its
    bought bearings' outer races at angle 0, as in the assembly. The printed roller carrier and
    the disks' eccentric hub get none (the README says why)."""
    wp = model.wave_parts
    if wp.profile is not None:
        return [cam_solid(model)]
    return rollers_solids(model)


def output_hub_solid(model: GearModel) -> Solid:
    """lib/housing.scad's hd_output_hub from the record's dimensions (``GearModel.housing``), with
    exact circles where the SCAD has polygons: the load disc (diameter load_disc, load_thickness
    high, its load face at z = 0) and the journal on it (the output bearing's bore less the
    journal fit, up to the flexspline's hub), less the centre bore, the hub bolts' insert holes
    (through the disc) and their holes (through the journal) at 360 k / n deg, and the blind load
    holes (load_depth from the load face, capped by the journal where they lie under it) at
    180 / n + 360 k / n deg, as output_hub.scad calls it."""
    hk = model.housing
    lt = float(hk.load_thickness)
    zt = lt + float(-hk.z_load - hk.load_thickness)          # output_hub.scad's journal_height on the disc
    journal = float(hk.journal)
    nh, hole, hub_circle = hk.hub_bolts
    nl, load_hole, load_circle = hk.load_bolts
    capped = load_circle / 2 < journal / 2
    lz = lt if capped else float(hk.load_depth or lt)
    body = Solid.make_cylinder(0.5 * float(hk.load_disc), lt).fuse(
        Solid.make_cylinder(0.5 * journal, zt - lt, Plane.XY.offset(lt)))
    cuts = []
    if hk.centre_bore > 0:
        cuts.append(Solid.make_cylinder(0.5 * float(hk.centre_bore), zt + 2.0, Plane.XY.offset(-1.0)))
    for k in range(int(nh)):
        a = TWO_PI * k / nh
        c = (0.5 * hub_circle * math.cos(a), 0.5 * hub_circle * math.sin(a))
        cuts.append(Solid.make_cylinder(0.5 * float(hk.hub_insert[0]), lt + 1.0, Plane((c[0], c[1], -1.0))))
        cuts.append(Solid.make_cylinder(0.5 * float(hole), zt - lt + 1.0, Plane((c[0], c[1], lt))))
    for k in range(int(nl)):
        a = math.pi / nl + TWO_PI * k / nl
        c = (0.5 * load_circle * math.cos(a), 0.5 * load_circle * math.sin(a))
        cuts.append(Solid.make_cylinder(0.5 * float(load_hole), lz + 1.0, Plane((c[0], c[1], -1.0))))
    cut = cuts[0]
    for c in cuts[1:]:
        cut = cut.fuse(c)
    return _one_solid(body.cut(cut), "output_hub")


# --- files --------------------------------------------------------------------------------------------

def step_bytes(shape, tmp: Path) -> bytes:
    export_step(shape, tmp, timestamp=STAMP)
    return tmp.read_bytes()


@dataclass
class StepSet:
    """Every STEP file's shape, by file name, and the measured flank fits [mm]."""

    shapes: dict
    fits: dict


def step_shapes(model: GearModel) -> StepSet:
    """The shapes of every STEP file (file name in step/ -> shape) and the flank fits."""
    design = design_of(model.gear_set)
    tooth = Tooth(design.profile)
    flex = flexspline_solid(model, tooth)
    cs, cs_fit = circular_spline_solid(model)
    ring = deformed_ring_solid(model, tooth)
    parts = [cs.moved(Location()), ring]
    parts[0].label = "circular_spline"
    wp = model.wave_parts
    if wp.profile is not None:
        parts.append(cam_solid(model))
    elif len(wp.centers):
        parts += rollers_solids(model)
    assembly = Compound(children=parts, label="assembly")
    shapes = {"flexspline.step": flex, "circular_spline.step": cs, "assembly.step": assembly}
    wg = wave_generator_solids(model)
    if wg:
        shapes["wave_generator.step"] = wg[0] if len(wg) == 1 else Compound(children=wg, label="wave_generator")
    if model.housing is not None:
        shapes["output_hub.step"] = output_hub_solid(model)
    return StepSet(shapes, {"flexspline": tooth.fit.deviation, "circular_spline": cs_fit.deviation})


def step_names(model: GearModel) -> list[str]:
    """The files of ``step/`` that :func:`step_shapes` makes for this model, without making them."""
    wp = model.wave_parts
    names = ["flexspline.step", "circular_spline.step", "assembly.step"]
    if wp.profile is not None or len(wp.centers):
        names.append("wave_generator.step")
    if model.housing is not None:
        names.append("output_hub.step")
    return names


def write(model: GearModel, out_dir: str | Path, force: bool = False) -> tuple[list[Path], StepSet]:
    """Write ``step/*.step`` into the output folder, all or nothing (its manifest, owner "step");
    return the paths and the shapes with their fits. A file in the way that hdgear did not write
    stops it before the kernel starts (a minute for the demo); a kernel failure leaves the folder
    as it was."""
    out = Path(out_dir)
    with OutputFolder(out, owner="step", force=force) as folder:
        folder.check(f"{STEP_DIR}/{name}" for name in step_names(model))
        st = step_shapes(model)
        with tempfile.TemporaryDirectory(prefix="hdgear-step-") as tmp:
            files = {f"{STEP_DIR}/{name}": step_bytes(shape, Path(tmp) / name) for name, shape in st.shapes.items()}
        for rel, data in files.items():
            folder.put(rel, data)
        folder.commit()
    return [out / rel for rel in files], st
