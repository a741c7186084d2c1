"""What the drive carries: ratcheting, buckling, stresses, rated torque, bearing life, stiffness.

Takes a checked design (:func:`generator.design.gear_design.design_of`) and its wave
generator's hardware kind (rollers and disks are catalogue bearings, cams a rigid cam), never
the printed housing kit, so a machined design is rated the same way. docs/ratings.md derives
every row; each coefficient that is not derived is a named constant here with its source.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls

from generator.analysis.meshing import mesh_state
from generator.analysis.strain import MATERIALS, strain_summary, torsional_buckling
from generator.foundation.errors import ConfigError
from generator.kit.hardware_kinds import hardware_kind
from generator.kit.model import cup_dims
from generator.ratings.fe import CHECK_LEVEL, RATING_LEVEL, cs_ring_compliance, ring_mesh, ring_model
from generator.ratings.wave_bearing import catalogue_balls, flexible_balls

#: Poisson's ratio: steel 0.3; the printed polymers about 0.35-0.4 (datasheets), 0.35 taken.
POISSON = {"steel": 0.3, "PETG": 0.35, "nylon": 0.35, "PLA": 0.35, "TPU": 0.45}
#: Single tooth-pair stiffness per face width, steel: c' = 14 N/(mm um) (ISO 6336-1:2019, 9.3, the
#: mean value for solid spur gears of the basic rack); scaled by E / 206 GPa for other materials.
C_PRIME_STEEL = 14.0e3            # N/mm per mm face width
E_STEEL = 206.0e3                 # MPa
#: Dolan-Broghamer root stress concentration, 20 deg teeth (Dolan & Broghamer 1942, Univ. of
#: Illinois Eng. Exp. Station Bull. 335; as in Shigley's Mechanical Engineering Design, ch. 14):
#: Kt = H + (s / rho)^L (s / h)^M.
DOLAN_H, DOLAN_L, DOLAN_M = 0.18, 0.15, 0.45
#: The cup of a machined design (gear_set.manufacture = "machined"): a catalogue cup-type flexspline,
#: not the printed kit's. Length from the open end to the diaphragm CUP_LENGTH x the pitch diameter,
#: and its wall CUP_WALL x the wall under the teeth (the cup wall is turned thinner than the tooth
#: ring's). ASSUMED proportions of the CSF cup-type flexspline (docs/ratings.md: read from the
#: catalogue's outline drawings, not from a dimensioned table; the main uncertainty of buckling and
#: cup torsion). A printed design keeps the kit's cup (generator/kit/model.py cup_dims).
CUP_LENGTH, CUP_WALL = 0.8, 0.7
#: The catalogue's segment torques of the torque-twist curve, as fractions of the rated torque
#: (Harmonic Drive CSF: T1, T2 at about 1/5 and 3/5 of the rated torque across sizes 14-32).
T1_FRACTION, T2_FRACTION = 0.2, 0.6
#: Lost motion is measured at +-4 % of the rated torque (Harmonic Drive catalogue definition).
LOST_MOTION_FRACTION = 0.04
#: Teeth beyond this angle from the major axis are not loaded (the meshing zone is within it).
ZONE_DEG = 60.0
#: Defaults: the catalogue's L10 life and rated input speed.
LIFE_H, SPEED_RPM = 7000.0, 2000.0


def wave_parts(design):
    """The wave generator's parts as its hardware kind builds them (rollers, disks, cam), never the printed kit."""
    gs = design.gs
    return hardware_kind(gs.wave_class).parts(gs, design.curve)


@dataclass
class Mechanics:
    """The design's numbers and the FE responses the rows are built from."""

    gs: object
    E: float
    nu: float
    r_m: float
    t: float
    r_in: float
    r_p: float
    width: float
    teeth: np.ndarray        # loaded tooth indices (lobe at 0)
    theta: np.ndarray        # their angles [rad]
    gap: np.ndarray          # their backlash on the loaded flank [mm]
    tan_alpha: np.ndarray    # tangent of the contact pressure angle
    C: np.ndarray            # tangential compliance matrix [mm/N] at the pitch circle
    R0: np.ndarray           # radial displacement of the major axis per unit pair load [mm/N]
    k_pair: float            # tooth pair stiffness [N/mm]
    k_cup: float             # cup torsional stiffness [N mm/rad]
    cs_compliance: float     # circular spline: outward radius change at the major axis per N of lobe radial load
    depth: float             # engagement depth at the major axis [mm]
    play: float              # both flanks' smallest backlash [mm]
    elements: int
    preload: float = 0.0     # the most loaded support's radial force from the deformation alone [N]
    wg: object = None        # WaveCompliance: the wave generator's radial give at the lobe
    # Per loaded tooth (the progressive skip, docs/ratings.md "Round 3"):
    depths: np.ndarray = None     # each tooth's own engagement depth [mm] (the meshing analysis)
    R: np.ndarray = None          # FS radial displacement under tooth i per unit pair load j [mm/N] (FE)
    G_cs: np.ndarray = None       # CS root circle's outward displacement at tooth i per unit radial pair load j [mm/N] (FE)
    contact_radius: np.ndarray = None   # the contact's radius on the flexspline tooth, in its own frame [mm]
    pitch: float = math.inf       # the circular pitch 2 pi r_p / z1 [mm]: the slide of a whole tooth
    # The running skip (entry_geometry, running_skip): per edge of the engagement zone (-theta, +theta)
    entry_room: np.ndarray = None     # the entering tooth's room on the loaded flank at the CS tip circle [mm]
    entry_theta: np.ndarray = None    # where it enters (its depth 0) [rad]
    C_entry: np.ndarray = None        # (2, n): its push-back through the ring per unit pair load j [mm/N]
    C_probe: np.ndarray = None        # (n, n): the same probe at the loaded teeth's centres (checked against C)
    # tooth_forces per slide, from every engaged tooth: slide_for's stepping visits the same slides for every
    # torque (the rated torque's bisection calls it some 50 times). Not an init field, so dataclasses.replace
    # starts a copy with its own, empty cache.
    _forces: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def lobe_compliance(self, FR: float) -> float:
        """Secant radial compliance [mm/N] of what backs the lobe outside the FE tooth ring: the circular
        spline ring and the wave generator's bearings, at a lobe radial load FR [N]."""
        return self.cs_compliance + (self.wg.secant(FR) if self.wg else 0.0)


@dataclass
class WaveCompliance:
    """The wave generator's radial give at the major axis under the lobe's radial tooth load F_R [N].

    The lobe's wall moves in by u along the major axis. A support (a roller or disk bearing, or a
    ball of a cam's flexible bearing) at angle beta from the axis is compressed by u cos(beta) and
    pushes back along its normal; with equal supports, sum(k cos^2 beta) u = F_R, so the support
    nearest the axis takes dP = F_R cos(beta) / sum(cos^2 beta) on top of its preload P0 and
    u = [delta(P0 + dP) - delta(P0)] / cos(beta) + c_race dP / cos(beta): Palmgren's ball approach
    (nonlinear, generator.ratings.wave_bearing) and the race ring's bending (linear).
    """

    balls: object            # BallSet
    cos_b: float             # cos(beta) of the support nearest the axis
    cos2: float              # sum of cos^2(beta) over the lobe's supports
    P0: float                # that support's preload [N]
    per_ball: bool           # a cam's flexible bearing: the supports are its single balls

    def _delta(self, P: float) -> float:
        return self.balls.ball_deflection(P) if self.per_ball else self.balls.deflection(P)

    def deflection(self, FR: float) -> float:
        dP = max(FR, 0.0) * self.cos_b / self.cos2
        race = self.balls.race_compliance() * dP
        return (self._delta(self.P0 + dP) - self._delta(self.P0) + race) / self.cos_b

    def secant(self, FR: float) -> float:
        FR = max(FR, 1e-3)
        return self.deflection(FR) / FR


def _pressure_tangent(profile, rho):
    """tan(alpha) = rho |d psi / d rho| of the flank at radius rho (the flank normal's angle from the circle)."""
    d = 1e-4 * profile.mod
    return np.abs(rho * (profile.half_angle(rho + d) - profile.half_angle(rho - d)) / (2 * d))


def contact_tangent(state, profile, sel) -> tuple[np.ndarray, np.ndarray]:
    """(contact radius in the tooth's own frame [mm], tan of the global pressure angle) of the loaded flank
    (side 0, facing -theta) of the teeth ``sel`` in the meshing state.

    The meshing analysis's contact radius (its smallest gap) is global: the tooth is pushed out by
    w(theta) on the deformed curve. The profile's pressure angle is at the radius in the tooth's own
    frame, the global one less the tooth's radial shift (its tip on the axis, tip_r, against the
    profile's tip): tan alpha = rho |d psi / d rho| there. The tooth stands on the curve's normal,
    turned by lambda from the radius (counter-clockwise away from the major axis), and the flank's normal
    turns with it: against the global circle the side-0 flank's angle is alpha + lambda.
    """
    r_f, r_t = profile.root_radius, profile.tip_radius
    shift = state.tip_r[sel] - r_t
    rho = np.clip(np.nan_to_num(state.min_radius[sel, 0] - shift, nan=profile.pitch_radius), r_f, r_t)
    return rho, np.tan(np.arctan(_pressure_tangent(profile, rho)) + state.lam[sel])


def ring_outline(profile, z1: int, n: int = 12) -> np.ndarray:
    """The flexspline's toothed outline, undeformed: z1 copies of the profile's tooth outline (n
    points a flank), tooth 0 on -y [mm]."""
    one = profile.outline(n)
    out = []
    for k in range(z1):
        a = 2 * math.pi * k / z1 - 0.5 * math.pi
        c, s = math.cos(a), math.sin(a)
        out.append(one @ np.array([[c, s], [-s, c]]))
    return np.concatenate(out)


def wave_supports(gs, curve):
    """(theta_c, half) arcs of the inner wall the wave generator holds [rad]."""
    kind = hardware_kind(gs.wave_class).name
    t = gs.wall_thickness
    r_in = curve.r_m - 0.5 * t
    if kind == "rollers":
        return [(math.radians(a), 0.5 * t / r_in) for a in curve.wave.contacts_deg()]
    if kind == "disks":
        C = curve.wave.wrap
        return [(0.0, C), (math.pi, C)]
    # A cam presses where the ring needs an outward pressure to take its shape: the thin ring's
    # load p ~ (n^2 - 1)^2 w_n per harmonic n (Timoshenko, ring equation), positive near the major axis.
    th = np.linspace(0, 2 * math.pi, 1024, endpoint=False)
    wn = np.fft.rfft(curve.wave.w(th))
    n = np.arange(len(wn))
    p = np.fft.irfft(wn * (n ** 2 - 1.0) ** 2, len(th))
    pos = p > 0
    half = float(np.sum(pos[: len(th) // 4]) + np.sum(pos[-len(th) // 4:])) * 0.5 * (2 * math.pi / len(th))
    return [(0.0, half), (math.pi, half)]


def _probe_radial(model, U: np.ndarray, angles: np.ndarray, r: float) -> np.ndarray:
    """Radial displacement [mm] of the FE field(s) U at the points (r, angles): (len(angles), columns)."""
    k = len(angles)
    V = model.basis.probes(np.stack([r * np.cos(angles), r * np.sin(angles)])) @ U.reshape(len(U), -1)
    return V[:k] * np.cos(angles)[:, None] + V[k:] * np.sin(angles)[:, None]


def _probe_tangential(model, U: np.ndarray, angles: np.ndarray, r: float) -> np.ndarray:
    """Displacement [mm] of the FE field(s) U along the tooth loads' tangential direction, -LOADED_FACING e_t
    (:func:`flank_force`), at the points (r, angles): (len(angles), columns)."""
    k = len(angles)
    V = model.basis.probes(np.stack([r * np.cos(angles), r * np.sin(angles)])) @ U.reshape(len(U), -1)
    return -LOADED_FACING * (-V[:k] * np.sin(angles)[:, None] + V[k:] * np.cos(angles)[:, None])


#: The loaded flank of a flexspline tooth: the meshing analysis's side 0 (MeshState: "the right flank, towards
#: smaller theta"), the flank whose gaps (backlash[:, 0]), pressure angle and tilt (contact_tangent) the contact
#: problem uses. It faces -theta (LOADED_FACING = -1): the slide turns the tooth ring towards -theta against the
#: circular spline and closes those gaps, and the CS tooth pushes the flank back, towards +theta and inwards.
#: mechanics() and stress.py load the FE through flank_nodes and flank_force, so both take it from here
#: (tests/test_ratings.py::test_tooth_loads_on_the_gap_flank checks it on the placed outlines).
LOADED_SIDE, LOADED_FACING = 0, -1


def flank_nodes(mesh, r_p: float, m: float, z1: int):
    """The loaded flank's boundary vertices near the pitch circle (|r - r_p| <= 0.3 m) of the undeformed FE
    tooth centred at an angle: a function angle [rad] -> vertex indices (the LOADED_FACING half of the tooth,
    within half a pitch of its centre)."""
    bn = mesh.boundary_nodes()
    pb = mesh.p[:, bn]
    rb = np.hypot(pb[0], pb[1])
    ab = np.arctan2(pb[1], pb[0])
    band = np.abs(rb - r_p) <= 0.3 * m

    def nodes(angle):
        d = LOADED_FACING * np.angle(np.exp(1j * (ab - angle)))
        return bn[band & (d > 0) & (d < math.pi / z1)]
    return nodes


def flank_force(angle: float, tan_a: float) -> np.ndarray:
    """The circular spline's push on the loaded flank of the tooth at `angle`, per newton of its tangential part
    (global x, y): -LOADED_FACING e_t, and tan(alpha) inwards (-e_r)."""
    et = np.array([-math.sin(angle), math.cos(angle)])
    er = np.array([math.cos(angle), math.sin(angle)])
    return -LOADED_FACING * et - tan_a * er


#: Wave generator phases over one tooth's passage sampled for the entering tooth (entry_geometry).
ENTRY_PHASES = 9


def entry_geometry(gs, cs, phases: int = ENTRY_PHASES) -> dict:
    """The tooth entering the mesh at each edge of the engagement zone (-theta, +theta): its room on the
    loaded flank (side 0) where its tip crosses the circular spline's tip circle, and where that is.

    While the wave generator turns, a tooth enters the zone at an edge: its tip corners cross the CS tip
    circle (depth 0). The meshing analysis's backlash of a tooth of small depth d is the gap along the
    circle between the flanks over that depth, from the CS tip circle to the FS tip corner: as d -> 0 it is
    the distance along the CS tip circle from the FS tooth's tip corner to the CS tooth's tip corner. A ring
    wound on by more than that as the tooth arrives puts its tip corner over the CS tooth's tip instead of
    into its space. Over one tooth's passage (``phases`` wave generator angles over 360/z1 deg) the engaged
    teeth of the smallest depths at each edge give (depth, backlash); the line through the three shallowest,
    at depth 0, is the room (the gap changes smoothly along the tooth's path: docs/ratings.md, round 4).

    Returns ``{"room": [mm] (2,), "theta": [rad] (2,), "samples": per edge the (depth, backlash) used}``.
    """
    pts = {-1: [], 1: []}
    for ph in np.linspace(0.0, 360.0 / gs.z1, phases, endpoint=False):
        st = mesh_state(gs, ph, cs)
        rel = np.angle(np.exp(1j * (st.theta - st.phase)))
        for i in np.flatnonzero(st.engaged & (np.abs(rel) < 0.5 * math.pi)):
            pts[1 if rel[i] > 0 else -1].append((st.depth[i], st.backlash[i, 0], rel[i]))
    room, theta, samples = [], [], []
    for side in (-1, 1):
        if not pts[side]:          # no tooth engaged on that side: nothing enters there to land on a tip
            room.append(math.inf)
            theta.append(side * 0.25 * math.pi)
            samples.append([])
            continue
        a = np.array(sorted(pts[side]))[:3]
        fit = np.polyfit(a[:, 0], a[:, 1], 1) if len(a) >= 2 else np.array([0.0, a[0, 1]])
        tfit = np.polyfit(a[:, 0], a[:, 2], 1) if len(a) >= 2 else np.array([0.0, a[0, 2]])
        room.append(float(fit[1]))
        theta.append(float(tfit[1]))
        samples.append(a[:, :2].tolist())
    return {"room": np.array(room), "theta": np.array(theta), "samples": samples}


def mechanics(design, level: int = RATING_LEVEL) -> Mechanics:
    """Mesh the tooth ring, load it tooth by tooth, and collect the compliances."""
    gs = design.gs
    mat = gs["flexspline.material"]
    E = MATERIALS[mat]["modulus_gpa"] * 1e3
    nu = POISSON[mat]
    curve = design.curve
    prof = gs.profile
    t, r_m = gs.wall_thickness, curve.r_m
    r_in = r_m - 0.5 * t
    r_p = prof.pitch_radius
    r_f = prof.root_radius
    b = float(gs["flexspline.width"])
    m = gs.module
    z1 = gs.z1
    state = mesh_state(gs, 0.0, design.circular_spline)
    rel = np.degrees(np.angle(np.exp(1j * state.theta)))
    sel = np.flatnonzero(state.engaged & (np.abs(rel) < ZONE_DEG))
    if sel.size == 0:
        raise ConfigError("flexspline.teeth: no tooth is engaged at the major axis, so the drive carries no torque")
    gap = state.backlash[sel, 0]
    rho_c, tan_a = contact_tangent(state, prof, sel)
    left = state.backlash[state.engaged, 1]
    play = float(np.nanmin(gap) + np.nanmin(left))
    i0 = int(np.argmin(np.abs(rel)))
    depth = float(state.depth[i0]) if np.isfinite(state.depth[i0]) else float(np.nanmax(state.depth))

    h = t / level
    h_tooth = min(h, 0.9 * m / level)
    supports = wave_supports(gs, curve)
    # Rollers hold the wall on short arcs (one wall thickness), whose edges need the finer wall mesh.
    point_like = [(c, half) for c, half in supports if half * r_in <= 1.01 * t]
    mesh = ring_mesh(r_in, r_f - 1e-3 * t, ring_outline(prof, z1), h, h_tooth, refine=point_like)
    model = ring_model(mesh, r_in, r_m, b, E, nu, supports)
    # Flank vertices near the pitch circle, per FE tooth k (undeformed, at 2 pi k / z1). (A consistent P2
    # traction on the flank facets gave the same ratcheting torque within 0.6 % at levels 2-4, at a third
    # more of the model's time: docs/ratings.md.)
    loaded_nodes = flank_nodes(mesh, r_p, m, z1)
    ftheta = 2 * math.pi * np.round(state.theta[sel] * z1 / (2 * math.pi)) / z1   # the FE tooth of each
    n = len(sel)
    unit_shear = model.shear_flow(1.0)          # the reaction of a unit torque (N mm)
    dx, dy = model.basis.doflocs[0], model.basis.doflocs[1]     # x dofs even, y dofs odd (interleaved)

    def moment(f):   # the load's torque [N mm per mm of width], exact for P2 (it reproduces x and y)
        return float(np.sum(dx[0::2] * f[1::2] - dy[0::2] * f[0::2]))
    # The reaction's own discrete moment differs from -1 by the polygonal inner wall's error; normalised,
    # every load case is exactly torque-free and the weak spring against rigid rotation carries nothing
    # (unnormalised, that residual turned the ring on the weak spring: a common-mode compliance that
    # halved only with each refinement).
    unit_shear = unit_shear / (-moment(unit_shear) * b)
    rhs = np.empty((model.ndofs, n))
    for j in range(n):
        f = np.zeros(model.ndofs)
        for a in (ftheta[j], ftheta[j] + math.pi):
            # the CS pushes the tooth's loaded flank (side 0, facing -theta) back (+theta) and inwards (-r)
            f += model.point_force(loaded_nodes(a), flank_force(a, tan_a[j]))
        # the torque these loads exert, exactly (P2 reproduces x and y, so sum x f_y - y f_x is the
        # traction's moment; their points are near, not on, the pitch circle)
        T = moment(f) * b
        rhs[:, j] = f + unit_shear * T
    U = model.solve(rhs)
    # The displacement work-conjugate to each pair load, per tooth: C = b F' K^-1 F / 2, symmetric
    # positive definite (Maxwell-Betti); the reaction's work is the tooth ring's turn against the cup's end.
    nz = np.flatnonzero(np.any(rhs != 0, axis=1))      # the loads touch few dofs: the flanks and the inner wall
    C = b * (rhs[nz].T @ U[nz]) / 2
    # The radial displacement under every loaded tooth: R[i, j], tooth i's wall per unit pair load j, read
    # on the wall's mid-circle r_m at the tooth's angle (the P2 field interpolated there, a mesh-independent
    # functional) and averaged over +-1/4 pitch so that the loads' local dents on the flanks do not enter it.
    offs = np.array([-0.25, 0.0, 0.25]) * 2 * math.pi / z1
    ang = (ftheta[:, None] + offs[None, :]).ravel()
    Rm = _probe_radial(model, U, ang, r_m).reshape(n, len(offs), n).mean(axis=1)
    R0 = Rm[int(np.argmin(np.abs(np.angle(np.exp(1j * ftheta)))))]     # the major axis' row
    # c' is a pair's stiffness: both teeth's bending and their contact. The FE has the flexspline's
    # tooth; the circular spline's tooth and the contact are the other half of the pair's compliance.
    k_pair = 2 * C_PRIME_STEEL * (E / E_STEEL) * b
    cup_wall, cup_length = rating_cup(gs)
    G = E / (2 * (1 + nu))
    k_cup = G * 2 * math.pi * r_m ** 3 * cup_wall / cup_length
    cs = design.circular_spline
    rim = design.rim_width
    R_cs = cs.root_radius + 0.5 * rim
    cs_c = 0.5 * (math.pi / 4 - 2 / math.pi) * R_cs ** 3 / (E * b * rim ** 3 / 12)
    # The CS ring by finite elements (a free thick ring of the rim; fe.cs_ring_compliance), each tooth's
    # radial force spread over one CS pitch of the root circle: its thick-ring terms (+15 % at the CSF's
    # t/R = 0.3) and the lobe's spread (the teeth over +-60 deg, not one point force) are in.
    G_cs = cs_ring_compliance(cs.root_radius, rim, b, E, nu, ftheta, math.pi / gs.z2, level)
    pre = model.support_reactions(lambda a: curve.wave.w(np.mod(a, 2 * math.pi)) - (r_in - model.r_in))
    wg = wave_compliance(design, float(np.max(pre)), r_in)
    depths = np.nan_to_num(state.depth[sel], nan=0.0)
    # The running skip (docs/ratings.md, round 4): the tooth entering the mesh at each edge of the zone and
    # how far the loaded teeth push it back, unloaded, through the ring: the tangential displacement along
    # the loads' tangential direction (+e_t, flank_force) at its FE tooth's centre on the pitch circle, per
    # unit pair load j.
    ent = entry_geometry(gs, design.circular_spline)
    fe_e = 2 * math.pi * np.round(ent["theta"] * z1 / (2 * math.pi)) / z1
    C_entry = _probe_tangential(model, U, fe_e, r_p)
    # the same probe under the loaded teeth: away from a load's own dent it reads C's entries (a test)
    C_probe = _probe_tangential(model, U, ftheta, r_p)
    return Mechanics(gs, E, nu, r_m, t, r_in, r_p, b, sel, ftheta, gap, tan_a, 0.5 * (C + C.T), R0, k_pair,
                     k_cup, cs_c, depth, play, mesh.t.shape[1], float(np.max(pre)), wg,
                     depths, Rm, G_cs, rho_c, 2 * math.pi * r_p / z1, ent["room"], ent["theta"], C_entry, C_probe)


def wave_compliance(design, preload: float, r_in: float) -> WaveCompliance:
    """The wave generator's bearings as they carry the lobe (WaveCompliance), from its hardware kind.

    Rollers: the catalogue bearing's balls, the lobe's rollers at their contact angles. Disks: the
    disk bearing on the axis (custom disks: a thin-section bearing of the disk's diameter). A cam:
    the flexible bearing inside the bore (generator.ratings.wave_bearing.flexible_balls), its balls
    over the cam's contact arc each a support; the arc's preload shared as cos^2 over its balls.
    """
    gs = design.gs
    kind = hardware_kind(gs.wave_class).name
    if kind == "rollers":
        wp = wave_parts(design)
        ang = np.radians(np.array(wp.contact_deg))
        lobe = np.abs(np.cos(ang))[np.abs(np.angle(np.exp(1j * ang))) < 0.5 * math.pi]
        return WaveCompliance(catalogue_balls(wp.bearing), float(lobe.max()), float(np.sum(lobe ** 2)), preload, False)
    if kind == "disks":
        wp = wave_parts(design)
        balls = catalogue_balls(wp.bearing) if wp.bearing is not None else flexible_balls(2 * wp.radius, wp.width)
        return WaveCompliance(balls, 1.0, 1.0, preload, False)
    balls = flexible_balls(2 * r_in, float(gs["flexspline.width"]))
    half = wave_supports(gs, design.curve)[0][1]
    phi = 2 * math.pi * np.arange(balls.Z) / balls.Z
    phi = np.angle(np.exp(1j * phi))
    on = np.abs(phi) <= half
    cos2 = float(np.sum(np.cos(phi[on]) ** 2)) if on.any() else 1.0
    return WaveCompliance(balls, 1.0, cos2, preload / cos2, True)


def _axis_projection(mc: Mechanics) -> np.ndarray:
    """g_i = tan(alpha_i) cos(theta_i): tooth i's radial force along the major axis, per newton of its force."""
    return mc.tan_alpha * np.cos(mc.theta)


def _solve_contact(mc: Mechanics, slide: float, alive: np.ndarray) -> np.ndarray:
    """The contact problem over the teeth `alive` (bool mask); the others carry nothing.

    Tooth i touches when slide - gap_i - (A F)_i = 0 with F_i > 0, else F_i = 0 and the left side is
    negative (the linear complementarity problem, solved as the equivalent non-negative least squares).
    A is the work-conjugate compliance at the pitch circle:

        A = C + I / k_pair + T_a G_cs T_a + c_wg(F_ax) g g',

    C the flexspline's (FE), T_a = diag(tan alpha) (a radial give v_i opens contact i by tan alpha_i v_i
    along the circle), G_cs the circular spline ring's (FE), and the wave generator's bearings moving the
    lobe in along the major axis by c_wg(F_ax) F_ax, F_ax = g'F, g_i = tan alpha_i cos theta_i
    (tooth i's wall moves in by that times cos theta_i). c_wg is the bearings' secant at F_ax, found by
    fixed point (the balls' approach is nonlinear).
    """
    F = np.zeros(len(mc.gap))
    idx = np.flatnonzero(alive)
    rhs = slide - mc.gap[idx]
    if idx.size == 0 or not (rhs > 0).any():
        return F
    ta = mc.tan_alpha[idx]
    base = mc.C[np.ix_(idx, idx)] + np.eye(idx.size) / mc.k_pair
    if mc.G_cs is not None:
        base = base + ta[:, None] * mc.G_cs[np.ix_(idx, idx)] * ta[None, :]
        g = _axis_projection(mc)[idx]
    else:   # a Mechanics without the per-tooth matrices: the lobe's springs as one rank-one term
        base = base + mc.cs_compliance * np.outer(ta, ta)
        g = ta
    gg = np.outer(g, g)
    wg = (lambda FR: mc.wg.secant(FR)) if mc.wg else (lambda FR: 0.0)
    c = wg(0.0)
    f = np.zeros(idx.size)
    for _ in range(8):
        # min 1/2 F'AF - rhs'F, F >= 0 (A symmetric positive definite) as non-negative least squares:
        # A = L L', min |L'F - L^-1 rhs|^2.
        L = cholesky(base + c * gg, lower=True)
        f = nnls(L.T, solve_triangular(L, rhs, lower=True), maxiter=50 * idx.size)[0]
        c_new = wg(float(np.dot(g, f)))
        if abs(c_new - c) <= 1e-3 * max(c, 1e-30):
            break
        c = c_new
    F[idx] = f
    return F


def separations(mc: Mechanics, F) -> np.ndarray:
    """How far each loaded tooth has been pushed out of engagement [mm], inward positive:
    the flexspline's wall pushed in (FE, R), the circular spline's root circle pushed out (FE, G_cs, by
    the radial forces F tan alpha) and the wave generator's bearings giving along the major axis
    (the lobe in by c_wg F_ax, tooth i by that times cos theta_i)."""
    F = np.asarray(F, float)
    if mc.R is None:        # a Mechanics without the per-tooth matrices: the major axis' loss for every tooth
        fs = -float(np.dot(mc.R0, F))
        FR = float(np.sum(F * mc.tan_alpha))
        return np.full(len(F), fs + mc.lobe_compliance(FR) * FR)
    u = -(mc.R @ F)
    u = u + mc.G_cs @ (F * mc.tan_alpha)
    if mc.wg:
        u = u + np.cos(mc.theta) * mc.wg.deflection(float(np.dot(_axis_projection(mc), F)))
    return u


def _engaged(mc: Mechanics) -> np.ndarray:
    """The teeth that can carry at all: a positive engagement depth."""
    if mc.depths is None:
        return np.ones(len(mc.gap), bool)
    return mc.depths > 0


def _cascade(mc: Mechanics, slide: float, alive: np.ndarray):
    """At a slide, drop every tooth whose separation reaches its own depth and share its load out,
    until none does: (forces, the teeth still engaged)."""
    alive = alive.copy()
    depth = mc.depths if mc.depths is not None else np.full(len(mc.gap), mc.depth)
    while True:
        F = _solve_contact(mc, slide, alive)
        out = alive & (separations(mc, F) >= depth)
        if not out.any():
            return F, alive
        alive &= ~out


def tooth_forces(mc: Mechanics, slide: float, alive: np.ndarray | None = None) -> np.ndarray:
    """Tooth forces [N] (one lobe) when the tooth ring has turned by `slide` mm along the pitch circle.

    The contact problem (:func:`_solve_contact`) over the teeth that stay engaged: a tooth whose own
    separation (:func:`separations`) reaches its own engagement depth has climbed over the circular
    spline's tooth and carries nothing; its load goes to the others (:func:`_cascade`). ``alive``: start
    from these teeth (default: every tooth with an engagement depth).
    """
    if alive is not None:
        return _cascade(mc, slide, np.asarray(alive, bool))[0]
    F = mc._forces.get(slide)
    if F is None:
        F = mc._forces[slide] = _cascade(mc, slide, _engaged(mc))[0]
    return F.copy()


def torque_of(mc: Mechanics, F) -> float:
    return 2 * mc.r_p * float(np.sum(F))          # two lobes [N mm]


def twist_of(mc: Mechanics, slide: float, T: float) -> float:
    """Output twist [rad]: the tooth ring's turn plus the cup's torsion."""
    return slide / mc.r_p + T / mc.k_cup


#: The largest slide searched [mm]: beyond a tooth pitch's worth of depths no tooth is engaged.
_SLIDE_LIMIT = 20.0


def slide_for(mc: Mechanics, T: float) -> float:
    """The slide at which the teeth carry T [N mm]; beyond what they can carry, the largest slide searched."""
    # Bracket from a small slide up: past the ratcheting torque the teeth carry less again (they have
    # skipped), so a large first guess would find nothing carried. The first slide that carries T is
    # the one: on the way the carried torque may dip where a tooth of little engagement skips and
    # then rise again (the paper set's does at 1.3 N m), so a dip does not end the search; only the
    # slide limit does.
    # The step doubles, but never beyond 1/32 of the engagement depth: a longer step can jump past
    # the whole window of slides that carry T and land where the teeth have skipped.
    start = lo = float(np.min(mc.gap))
    step = 1e-4 * max(mc.depth, 1e-3)
    cap = max(mc.depth, 1e-3) / 32
    hi = lo + step
    while torque_of(mc, tooth_forces(mc, hi)) < T:
        if hi - start > min(_SLIDE_LIMIT, mc.pitch):
            return hi         # T is more than the teeth carry
        step = min(2 * step, cap)
        lo, hi = hi, hi + step
    while hi - lo > 1e-7 * max(hi, 1e-3):       # to 0.1 ppm of the slide
        mid = 0.5 * (lo + hi)
        if torque_of(mc, tooth_forces(mc, mid)) < T:
            lo = mid
        else:
            hi = mid
    return hi       # it carries T (where a tooth skips on the way the carried torque jumps: lo may not)


def radial_loss(mc: Mechanics, F) -> float:
    """How much of the engagement depth the loads take at the major axis [mm] (the tooth nearest it):
    the flexspline pushed in plus the circular spline pushed out plus the wave generator's give."""
    return float(separations(mc, F)[int(np.argmin(np.abs(np.angle(np.exp(1j * mc.theta)))))])


def skip_path(mc: Mechanics, rtol: float = 1e-4) -> list[dict]:
    """The progressive skip, as the slide grows: one entry per stretch with the same teeth engaged.

    Along a stretch the torque rises with the slide; it ends where the first of its teeth reaches its
    own engagement depth (bisection on the slide). That tooth drops out and its load goes to the others,
    which may drop out in turn at the same slide (the cascade). Entries: slide [mm], torque [N mm] at the
    stretch's end, the teeth engaged along it, the teeth left after the cascade, and whether the tooth at
    the major axis (the deepest engaged) is among those gone: then the skip has run to the major axis,
    the drive has ratcheted, and the path ends.

    The path also ends when the slide has grown by one circular pitch from the first contact
    (``Mechanics.pitch``): the tooth ring has then turned a whole tooth on the circular spline at the
    mesh, which is a skip whatever the teeth at the axis do, and the teeth that climbed out first would
    fall into the next spaces, which this model (they carry nothing more) does not follow. That last
    entry has ``wound_pitch``. Each entry's ``alive`` is its stretch's engaged teeth (:func:`path_forces`).
    """
    depth = mc.depths if mc.depths is not None else np.full(len(mc.gap), mc.depth)
    alive = _engaged(mc)
    s_lo = float(np.min(mc.gap[alive])) if alive.any() else 0.0
    s_end = s_lo + min(mc.pitch, _SLIDE_LIMIT)
    axis = int(np.argmin(np.abs(np.angle(np.exp(1j * mc.theta)))))
    path = []

    def over(s, a):
        F = _solve_contact(mc, s, a)
        return float(np.max((separations(mc, F) - depth)[a])), F

    while alive.any():
        F, alive = _cascade(mc, s_lo, alive)
        if not alive.any():
            break
        hi = min(s_lo + max(1e-3, 1e-3 * float(np.max(depth))), s_end)
        while over(hi, alive)[0] < 0:
            if hi >= s_end:       # a whole pitch wound on: the ring has skipped a tooth
                F = _solve_contact(mc, s_end, alive)
                path.append({"slide": s_end, "torque": torque_of(mc, F), "engaged": int(alive.sum()),
                             "left": int(alive.sum()), "axis_out": False, "wound_pitch": True, "alive": alive.copy()})
                return path
            hi = min(s_lo + 2 * (hi - s_lo), s_end)
        lo = s_lo
        while hi - lo > rtol * hi:
            mid = 0.5 * (lo + hi)
            if over(mid, alive)[0] < 0:
                lo = mid
            else:
                hi = mid
        F = _solve_contact(mc, lo, alive)
        n_before, along = int(alive.sum()), alive.copy()
        _, alive = _cascade(mc, hi, alive)
        path.append({"slide": lo, "torque": torque_of(mc, F), "engaged": n_before, "left": int(alive.sum()),
                     "axis_out": not alive[axis], "alive": along})
        if not alive[axis]:
            break
        s_lo = hi
    return path


def path_forces(mc: Mechanics, path: list[dict], slide: float) -> np.ndarray:
    """Tooth forces [N] at a slide as the loaded drive has them: along the progressive skip (:func:`skip_path`),
    the contact over the engaged teeth of the stretch the slide lies in; past the path's end, nothing.

    Up to the first tooth's drop this is :func:`tooth_forces`. Beyond it the two differ: tooth_forces solves
    the slide afresh with every tooth and cascades, which near the static skip can drop them all at once
    (the paper set at 1.12 mm: 0 N m, where the path carries 1781 N m with 35 teeth)."""
    for p in path:
        if slide <= p["slide"]:
            return _solve_contact(mc, slide, p["alive"])
    return np.zeros(len(mc.gap))


def running_skip(mc: Mechanics, s_max: float | None = None, path: list[dict] | None = None) -> dict:
    """The running skip: the torque [N mm] at which a tooth entering the mesh lands on the circular
    spline's tooth tip instead of in its space (docs/ratings.md, round 4).

    In a running drive every tooth enters the zone at an edge, unloaded, carried by the wound-up ring:
    at a slide s (the tooth ring's turn at the pitch circle) it has moved towards the CS tooth on its
    loaded flank by s - sum_j C_entry[e, j] F_j(s), the ring's own give under the loaded teeth's forces
    taken off (FE). It enters its space while that is less than its room (entry_geometry); at
    s - C_entry F(s) = room it lands on the tip. Per edge, the first such s (stepping up from the first
    contact as slide_for does, then bisection); the drive skips at the lower of the two edges' torques (the
    drive runs and is loaded both ways, and one of the two edges is the entering one). No slide up to a
    pitch, or before the static skip has ended the path (``s_max``, the slide of skip_path's last entry: beyond
    it the teeth carry nothing, and a tooth landing there is no skip of a loaded drive): no running skip
    (math.inf). F(s) is the loaded drive's along that path (:func:`path_forces`; ``path``: skip_path's, when
    at hand). Returns ``{"torque", "edge" (0: -theta, 1: +theta), "slide",
    "per_edge": [(torque, slide), ...]}``.
    """
    if mc.entry_room is None:
        return {"torque": math.inf, "edge": None, "slide": None, "per_edge": []}
    s0 = float(np.min(mc.gap))
    if path is None:
        path = skip_path(mc)
    if s_max is None:
        s_max = path[-1]["slide"] if path else math.inf
    s_end = min(s0 + min(mc.pitch, _SLIDE_LIMIT), s_max)

    def forces(s):
        return path_forces(mc, path, s) if path else tooth_forces(mc, s)
    per = []
    for e in range(len(mc.entry_room)):
        def short(s):
            F = forces(s)
            return mc.entry_room[e] - (s - float(mc.C_entry[e] @ F)), F
        if short(s0)[0] <= 0:      # no room even unloaded (the meshing check's interference)
            per.append((0.0, s0))
            continue
        step = 1e-4 * max(mc.depth, 1e-3)
        cap = max(mc.depth, 1e-3) / 32
        lo, hi = s0, s0 + step
        while short(hi)[0] > 0:
            if hi >= s_end:
                break
            step = min(2 * step, cap)
            lo, hi = hi, min(hi + step, s_end)
        if short(hi)[0] > 0:
            per.append((math.inf, None))
            continue
        while hi - lo > 1e-7 * max(hi, 1e-3):
            mid = 0.5 * (lo + hi)
            if short(mid)[0] > 0:
                lo = mid
            else:
                hi = mid
        per.append((torque_of(mc, forces(hi)), hi))
    e = int(np.argmin([p[0] for p in per]))
    return {"torque": per[e][0], "edge": e, "slide": per[e][1], "per_edge": per}


def running_text(mc: Mechanics, run: dict) -> str:
    """The running skip's row text: which edge, its room and slide, and that it is a lower bound."""
    if run["edge"] is None:
        return "no entering tooth in the model"
    e = run["edge"]
    edge = f"{math.degrees(mc.entry_theta[e]):+.1f} deg"
    room = mc.entry_room[e]
    if run["slide"] is None or not math.isfinite(run["torque"]):
        return f"no entering tooth lands on a tip within a pitch of slide (room {room * 1e3:.1f} um at {edge})"
    if run["torque"] <= 0:
        return (f"the tooth entering at {edge} has {room * 1e3:.1f} um of room on its loaded flank, less than the "
                f"{float(np.min(mc.gap)) * 1e3:.1f} um slide of the first contact: its tip meets the CS tooth's tip "
                f"from the first load (a lower bound; the static skip above bounds the ratcheting from above)")
    return (f"the tooth entering at {edge} lands on the CS tooth's tip: the ring wound on by "
            f"{run['slide'] * 1e3:.1f} um against its {room * 1e3:.1f} um of room (a lower bound of the "
            f"running ratcheting torque, the static skip above the upper)")


def ratcheting_torque(mc: Mechanics, path: list[dict] | None = None) -> float:
    """Output torque [N mm] the teeth carry at most along the progressive skip (:func:`skip_path`; ``path``:
    that path, when at hand) until the skip has run to the major axis or the ring has wound a whole pitch
    on: the largest torque at the end of a stretch."""
    path = skip_path(mc) if path is None else path
    return max((p["torque"] for p in path), default=0.0)


# --- the rows -----------------------------------------------------------------------------
def rating_cup(gs) -> tuple[float, float]:
    """(wall, length) of the cup [mm]: the printed kit's cup, or a machined design's catalogue cup."""
    if gs.printed:
        cup = cup_dims(gs)
        return cup.wall, cup.length
    return CUP_WALL * gs.wall_thickness, CUP_LENGTH * 2 * gs.profile.pitch_radius


def buckling_torque(design) -> float:
    """Torsional buckling of the cup [N mm]: T_b = 2 pi r^2 t tau_cr,
    tau_cr = gamma 0.747 E (t/r)^(5/4) (r/L)^(1/2) (Donnell; NASA SP-8007's gamma = 0.67)."""
    gs = design.gs
    E = MATERIALS[gs["flexspline.material"]]["modulus_gpa"] * 1e3
    t, L = rating_cup(gs)
    return torsional_buckling(E, t, design.curve.r_m, L)


def root_geometry(gs) -> dict:
    """Critical section of the flexspline tooth: thickness s at the fillet's top (r_f + rho_f), lever h from
    the tooth's tip, fillet radius rho_f = root_fillet m, and Dolan-Broghamer's Kt.

    The load at the tip is Lewis's worst case (Shigley's *Mechanical Engineering Design*, 14-1), the
    height Dolan and Broghamer's formula takes. (Round 1-3 took the pitch circle, which a profile
    shift can put below the fillet's top: the paper set's h was -0.11 mm there and its Kt 1.9e4.)"""
    prof = gs.profile
    m = gs.module
    rho = max(gs["flexspline.root_fillet"], 0.05) * m
    r_s = prof.root_radius + rho
    s = float(prof.thickness(r_s))
    h = prof.tip_radius - r_s
    kt = DOLAN_H + (s / rho) ** DOLAN_L * (s / max(h, 1e-9)) ** DOLAN_M
    return {"s": s, "h": h, "rho": rho, "kt": kt}


def stresses(mc: Mechanics, design, torque: float) -> dict:
    """Stresses at the flexspline's tooth root at an output torque [N mm] (MPa).

    tooth bending sigma_F = Kt 6 F h / (b s^2), F the most loaded tooth's force (the contact solution);
    wall bending sigma_w = Kt E eps_peak (the wave generator's deformation, generator.analysis.strain);
    torque shear tau = T / (2 pi r_m^2 t). Per input turn the root sees the deformation twice
    (fully reversed) and the tooth load twice (0 -> sigma_F): amplitude sigma_w + sigma_F / 2,
    von Mises with the steady shear: sigma_eq = sqrt(sigma_a^2 + 3 tau^2).
    """
    gs = mc.gs
    rg = root_geometry(gs)
    F = tooth_forces(mc, slide_for(mc, torque)) if torque > 0 else np.zeros(len(mc.gap))
    sig_f = rg["kt"] * 6 * float(F.max()) * rg["h"] / (mc.width * rg["s"] ** 2)
    eps = strain_summary(gs)["peak_strain_pct"] / 100
    sig_w = rg["kt"] * mc.E * eps
    tau = torque / (2 * math.pi * mc.r_m ** 2 * mc.t)
    amp = sig_w + 0.5 * sig_f
    # Beyond what the teeth carry (past the ratcheting torque) there is no contact state: no strength.
    carried = torque <= 0 or torque_of(mc, F) >= (1 - 1e-3) * torque
    return {"tooth_root_mpa": sig_f, "wall_bending_mpa": sig_w, "torque_shear_mpa": tau,
            "equivalent_amplitude_mpa": math.sqrt(amp ** 2 + 3 * tau ** 2) if carried else math.inf,
            "kt": rg["kt"], "teeth_loaded": int(np.sum(F > 0)), "max_tooth_force_n": float(F.max()),
            "carried": carried}


def fatigue_strength(material: str, cycles: float) -> float:
    """S-N: S = S_f (10^6 / N)^(1/k) [MPa] (Basquin), flat beyond 10^6 for steel (endurance limit)."""
    m = MATERIALS[material]
    n = max(cycles, 1e3)
    if m.get("endurance_limit") and n >= 1e6:
        return m["fatigue_mpa"]
    return m["fatigue_mpa"] * (1e6 / n) ** (1 / m["sn_exponent"])


def rated_torque(mc: Mechanics, design, life_h: float, speed_rpm: float) -> float:
    """The output torque [N mm] whose equivalent amplitude at the root equals the S-N strength for
    2 x speed x 60 x life cycles (0 if the deformation alone uses it up)."""
    S = fatigue_strength(mc.gs["flexspline.material"], 2 * speed_rpm * 60 * life_h)
    if stresses(mc, design, 0.0)["equivalent_amplitude_mpa"] >= S:
        return 0.0
    lo, hi = 0.0, 1e3
    while stresses(mc, design, hi)["equivalent_amplitude_mpa"] < S and hi < 1e9:
        hi *= 2
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if stresses(mc, design, mid)["equivalent_amplitude_mpa"] < S:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def bearing_life(mc: Mechanics, design, torque: float, speed_rpm: float) -> dict:
    """L10 life of the wave generator's most loaded bearing [h]: L10 = (C / P)^3 10^6 / (60 n) (ISO 281).

    P: the bearing's share of the deformation's preload (the FE ring pushed to w at the supports)
    plus its lobe's radial tooth load F_R = sum F tan(alpha) over the lobe's supports, projected on
    their direction. n: a roller turns r_in / r_roller times per input turn (it rolls on the wall);
    a disk's races turn once.
    """
    hw = hardware_kind(design.gs.wave_class).name
    if hw == "cam":
        return {"life_h": None, "why": "a cam: no rolling bearing of the catalogue (a sliding or flexible-bearing cam)"}
    wp = wave_parts(design)
    b = wp.bearing
    if b is None or b.dynamic_load is None:
        return {"life_h": None, "why": f"no dynamic load rating C in the catalogue for {b.name if b else 'custom disks'}"}
    F = tooth_forces(mc, slide_for(mc, torque))
    FR = float(np.sum(F * mc.tan_alpha))
    if hw == "rollers":
        ang = np.radians(np.array(wp.contact_deg))
        lobe = np.abs(np.angle(np.exp(1j * ang))) < 0.5 * math.pi
        cosb = float(np.mean(np.abs(np.cos(ang[lobe]))))
        share = FR / (int(lobe.sum()) * cosb)
        turns = mc.r_in / wp.radius
    else:
        share, turns = FR, 1.0
    P = mc.preload + share
    L10 = (b.dynamic_load * 1e3 / P) ** 3 * 1e6 / (60 * speed_rpm * turns)
    return {"life_h": L10, "load_n": P, "preload_n": mc.preload, "bearing": b.name, "c_kn": b.dynamic_load}


def torque_twist(mc: Mechanics, t_max: float, points: int = 40) -> np.ndarray:
    """(torque N m, twist arcmin) from the first tooth contact up to t_max [N mm]."""
    out = []
    s0 = float(np.min(mc.gap))
    for T in np.linspace(0, t_max, points + 1)[1:]:
        s = slide_for(mc, T)
        out.append((T / 1e3, (twist_of(mc, s, T) - s0 / mc.r_p) * 60 * 180 / math.pi))
    return np.array([(0.0, 0.0)] + out)


def stiffness(mc: Mechanics, t_rated: float) -> dict:
    """K1, K2, K3 [N m/rad] of the catalogue's three segments, 0-T1, T1-T2, T2-2 T2."""
    T1, T2 = T1_FRACTION * t_rated, T2_FRACTION * t_rated
    s0 = float(np.min(mc.gap)) / mc.r_p

    def phi(T):
        return twist_of(mc, slide_for(mc, T), T) - s0
    p1, p2, p3 = phi(T1), phi(T2), phi(2 * T2)
    return {"T1": T1 / 1e3, "T2": T2 / 1e3, "K1": T1 / p1 / 1e3, "K2": (T2 - T1) / (p2 - p1) / 1e3,
            "K3": T2 / (p3 - p2) / 1e3}


def lost_motion(mc: Mechanics, t_rated: float) -> float:
    """Lost motion [arcmin]: the free play of both flanks plus the twist at +-4 % of the rated torque."""
    T = LOST_MOTION_FRACTION * t_rated
    el = 2 * (twist_of(mc, slide_for(mc, T), T) - float(np.min(mc.gap)) / mc.r_p) if T > 0 else 0.0
    return (mc.play / mc.r_p + el) * 60 * 180 / math.pi


def rate(design, torque: float | None = None, speed_rpm: float = SPEED_RPM, life_h: float = LIFE_H,
         level: int = RATING_LEVEL, curve_points: int = 24) -> dict:
    """Every rating of a checked design, as JSON data (torques in N m, stresses in MPa).

    ``torque``: the output torque [N m] for the stress and bearing rows (default: the rated torque).
    """
    gs = design.gs
    mc = mechanics(design, level)
    path = skip_path(mc)
    t_r = ratcheting_torque(mc, path)
    run = running_skip(mc, path=path)
    t_b = buckling_torque(design)
    t_f = rated_torque(mc, design, life_h, speed_rpm)
    T = t_f if torque is None else torque * 1e3
    st = stresses(mc, design, T)
    beyond = f"beyond what the teeth carry: {T / 1e3:.3g} N m is above the ratcheting torque"
    if not st["carried"]:
        brg = {"life_h": None, "why": beyond}
    else:
        brg = bearing_life(mc, design, T, speed_rpm) if T > 0 else {"life_h": None, "why": "no load"}
    k = stiffness(mc, t_f) if t_f > 0 else None
    lm = lost_motion(mc, t_f)
    limits = {"ratcheting": t_r, "buckling": t_b, f"fatigue for {life_h:g} h at {speed_rpm:g} rpm": t_f}
    name = min(limits, key=limits.get)
    rows = [
        {"row": "ratcheting torque", "value": t_r / 1e3, "unit": "N m",
         "limit": f"the progressive skip at rest: each of {len(mc.gap)} teeth pushed out of its own engagement depth "
                  f"(FE ring, CS ring, bearings) until it reaches the major axis ({mc.depth:.3f} mm there); "
                  f"an upper bound of the running drive's"},
        {"row": "running skip onset", "value": None if run["edge"] is None else run["torque"] / 1e3, "unit": "N m",
         "limit": running_text(mc, run)},
        {"row": "buckling torque", "value": t_b / 1e3, "unit": "N m",
         "limit": "torsional buckling of the cup (Donnell; Timoshenko & Gere 11.12)"},
        {"row": "rated torque", "value": t_f / 1e3, "unit": "N m",
         "limit": f"tooth-root fatigue ({gs['flexspline.material']} S-N) for {life_h:g} h at {speed_rpm:g} rpm input"},
        {"row": "tooth root stress", "value": st["tooth_root_mpa"] if st["carried"] else None, "unit": "MPa",
         "limit": f"at {T / 1e3:.3g} N m, Kt {st['kt']:.2f} (Dolan-Broghamer), {st['teeth_loaded']} teeth loaded"
                  if st["carried"] else beyond},
        {"row": "wall bending stress", "value": st["wall_bending_mpa"], "unit": "MPa",
         "limit": "the wave generator's deformation at the root, Kt included"},
        {"row": "torque shear stress", "value": st["torque_shear_mpa"], "unit": "MPa", "limit": f"at {T / 1e3:.3g} N m"},
        {"row": "wave generator bearing L10", "value": brg["life_h"], "unit": "h",
         "limit": brg.get("why") or f"{brg['bearing']} (C = {brg['c_kn']:g} kN) at {brg['load_n']:.0f} N, "
                                    f"{T / 1e3:.3g} N m and {speed_rpm:g} rpm"},
    ]
    if k:
        rows += [{"row": f"torsional stiffness K{i}", "value": k[f"K{i}"], "unit": "N m/rad",
                  "limit": lim} for i, lim in ((1, f"0 to T1 = {k['T1']:.3g} N m"),
                                               (2, f"T1 to T2 = {k['T2']:.3g} N m"), (3, "above T2"))]
    else:   # the segments are fractions of the rated torque, and there is none
        rows += [{"row": f"torsional stiffness K{i}", "value": None, "unit": "N m/rad",
                  "limit": "no rated torque (the deformation alone uses up the fatigue strength)"} for i in (1, 2, 3)]
    rows.append({"row": "lost motion", "value": lm, "unit": "arcmin",
                 "limit": f"free play {mc.play * 1e3:.1f} um of both flanks, and the twist at +-4 % of the rated torque"})
    curve = torque_twist(mc, 2 * T2_FRACTION * t_f if t_f > 0 else 0.5 * t_r, curve_points)
    return {"gear_set": gs.name, "material": gs["flexspline.material"], "wave_generator": gs["wave_generator.type"],
            "rows": rows, "lowest": {"limit": name, "torque_n_m": limits[name] / 1e3},
            "lowest_line": lowest_line(name, limits),
            "torque_twist": curve.tolist(), "elements": mc.elements, "speed_rpm": speed_rpm, "life_h": life_h}


def lowest_limit(design, level: int = CHECK_LEVEL, speed_rpm: float = SPEED_RPM, life_h: float = LIFE_H) -> str:
    """``hdgear check``'s line: the lowest of ratcheting, buckling and the fatigue-rated torque, from the
    same model at the coarser CHECK_LEVEL (its difference from RATING_LEVEL in docs/ratings.md)."""
    mc = mechanics(design, level)
    limits = {"ratcheting": ratcheting_torque(mc), "buckling": buckling_torque(design),
              f"fatigue for {life_h:g} h at {speed_rpm:g} rpm": rated_torque(mc, design, life_h, speed_rpm)}
    name = min(limits, key=limits.get)
    return lowest_line(name, limits) + f" [FE level {level}]"


def lowest_line(name: str, limits: dict) -> str:
    others = ", ".join(f"{k} {v / 1e3:.3g}" for k, v in limits.items() if k != name)
    return f"lowest limit: {name} at {limits[name] / 1e3:.3g} N m at the output ({others} N m)"
