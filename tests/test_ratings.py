"""generator/ratings: the FE ring against the thin ring's closed form, refinement, the catalogue, the command."""

import dataclasses
import json
import math

import pytest

from generator.config.reader import load_config
from generator.design.gear_design import design_of
from generator.ratings import rate as R
from generator.ratings.fe import CHECK_LEVEL, LEVELS, RATING_LEVEL, ring_check, ring_mesh, ring_model
from generator.ratings.wave_bearing import catalogue_balls, hertz_ball_check
from pathlib import Path

from tests.cli_util import run_cli

ROOT = Path(__file__).resolve().parents[1]

#: A small PETG set (40 teeth) so that three refinement levels stay within seconds.
SMALL = ["flexspline.teeth=40", "circular_spline.teeth=42", "flexspline.width=6", "wave_generator.roller_bearing=MR105"]

SETS = [a for f in SMALL for a in ("--set", f)]


@pytest.fixture(scope="module")
def small():
    return design_of(load_config("examples/demo.toml", SMALL))


@pytest.mark.parametrize("t_over_r", [0.02, 0.05])
def test_thin_ring_closed_form(t_over_r):
    """delta = (pi/4 - 2/pi) F R^3 / (E I) within 1 % (thin ring: the FE adds the normal force and shear
    terms of order (t/R)^2, 0.3 % at t/R = 0.05)."""
    r = ring_check(R=50.0, t=50.0 * t_over_r)
    assert abs(r["ratio"] - 1) < 0.01, r


def test_preload_two_supports():
    """Pushing a plain ring out by w0 at two opposite points takes F = 2 w0 E I / ((pi/4 - 2/pi) R^3)."""
    R_, t, b, E, w0 = 50.0, 1.0, 10.0, 2000.0, 0.5
    mesh = ring_mesh(R_ - t / 2, R_ + t / 2, None, t / 3, t / 3)
    model = ring_model(mesh, R_ - t / 2, R_, b, E, 0.3, [(0.0, 0.5 * t / R_), (math.pi, 0.5 * t / R_)])
    F = model.support_reactions(lambda a: w0 + 0 * a)
    closed = 2 * w0 * E * b * t ** 3 / 12 / ((math.pi / 4 - 2 / math.pi) * R_ ** 3)
    assert F == pytest.approx([closed, closed], rel=0.01)


def test_cs_ring_thick_closed_form():
    """The circular spline's free ring (fe.cs_ring_compliance) under two opposite radial forces against Roark's
    thick ring (hoop and shear terms, table 9.2 case 1), the forces over +-0.05 rad: within 0.5 % thin
    (t/R = 0.04; measured -0.26 %) and 4 % at the CSF-17's t/R = 0.28 (measured +2.8 %: the read on the loaded
    wall takes in the local dent, +4.2 % over +-0.02 rad); and the matrix is symmetric positive definite."""
    import numpy as np
    from generator.ratings.fe import cs_ring_compliance, thick_ring_closed_form
    for R_, t, tol in ((25.0, 1.0, 0.005), (26.27, 7.47, 0.04)):
        G = cs_ring_compliance(R_ - t / 2, t, 8.6, 206e3, 0.3, np.array([0.0, 0.4, 0.9]), 0.05)
        assert G[0, 0] == pytest.approx(thick_ring_closed_form(R_, t, 8.6, 206e3, 0.3, 1.0), rel=tol)
        assert np.allclose(G, G.T) and np.all(np.linalg.eigvalsh(G) > 0)
    # the thick ring's terms are real: at t/R = 0.28 Roark's thick ring is 13 % above the thin ring's formula
    thin = 0.5 * (math.pi / 4 - 2 / math.pi) * 26.27 ** 3 / (206e3 * 8.6 * 7.47 ** 3 / 12)
    assert thick_ring_closed_form(26.27, 7.47, 8.6, 206e3, 0.3, 1.0) / thin > 1.1


def test_cs_ring_axisymmetric_columns():
    """cs_ring_compliance builds every column from one load case at 0 (the ring is axisymmetric): a load case
    solved at another angle, with fe.arc_traction's uniform traction (not the vertex hat), read at the inner
    wall's vertices 4 and 18 vertex spacings away, gives the same entries within 1 % (measured 0.1 %)."""
    import numpy as np
    from generator.ratings.fe import cs_ring_compliance, ring_mesh, ring_model
    r_root, rim, b, E, nu, half = 22.53, 7.47, 8.6, 206e3, 0.3, 0.05
    h = min(rim / 4, half * r_root)                                      # the mesh cs_ring_compliance makes
    mesh = ring_mesh(r_root, r_root + rim, None, h, h)
    model = ring_model(mesh, r_root, r_root + rim / 2, b, E, nu, free=True)
    n = int(np.sum(np.hypot(*mesh.p) < r_root * (1 + 1e-6)))          # inner-wall vertices, k 2 pi / n
    a0, a1, a2 = (2 * math.pi * k / n for k in (9, 13, 27))
    G = cs_ring_compliance(r_root, rim, b, E, nu, np.array([a0, a1, a2]), half)
    f = model.arc_traction(a0, half, 1.0) + model.arc_traction(a0 + math.pi, half, 1.0)
    u = model.solve(f)

    def ur(a):   # the mean of opposite vertices: the rigid translation cancels
        return 0.5 * sum(model.polar(u, model.nearest_vertex(r_root, x))[0] for x in (a, a + math.pi))
    assert G[1, 0] == pytest.approx(ur(a1), rel=0.01)
    assert G[2, 0] == pytest.approx(ur(a2), rel=0.01)


def _two_teeth(d1, d2):
    """A Mechanics of two teeth with gaps 0 and known compliances: A = [[2, 1], [1, 2]] mm/N (a common
    compliance 1 and each tooth's own 1), each tooth pushed out by 1 mm per N of its own force."""
    import numpy as np
    return R.Mechanics(gs=None, E=1.0, nu=0.3, r_m=10.0, t=1.0, r_in=9.5, r_p=10.0, width=1.0,
                       teeth=np.array([0, 1]), theta=np.array([0.0, 0.3]), gap=np.zeros(2),
                       tan_alpha=np.array([0.5, 0.5]), C=np.array([[2.0, 1.0], [1.0, 2.0]]), R0=np.array([-1.0, 0.0]),
                       k_pair=math.inf, k_cup=math.inf, cs_compliance=0.0, depth=d1, play=0.0, elements=0,
                       depths=np.array([d1, d2]), R=-np.eye(2), G_cs=np.zeros((2, 2)))


def test_progressive_skip_closed_form():
    """The progressive skip against the two-tooth contact solved by hand.

    Both teeth: F = A^-1 (s, s) = (s/3, s/3). Tooth 2 (depth 1) reaches its depth at s = 3, F = (1, 1), T =
    2 r_p 2 = 40 N mm. Alone, tooth 1 carries s / 2: at s = 3 it jumps to 1.5 N and is pushed out 1.5 mm.
    With depth 3 it holds until s = 6, F = 3 N: T = 60 N mm, the ratcheting torque. With depth 1.2 it goes at
    once (the cascade at s = 3): the ratcheting torque is the first stretch's 40 N mm. With a circular pitch
    of 4.5 mm the path ends there, a whole tooth wound on: 45 N mm."""
    mc = _two_teeth(3.0, 1.0)
    path = R.skip_path(mc, rtol=1e-9)
    assert [p["left"] for p in path] == [1, 0] and path[-1]["axis_out"]
    assert path[0]["slide"] == pytest.approx(3.0, rel=1e-6) and path[0]["torque"] == pytest.approx(40.0, rel=1e-6)
    assert R.ratcheting_torque(mc) == pytest.approx(60.0, rel=1e-4)
    cascade = R.skip_path(_two_teeth(1.2, 1.0), rtol=1e-9)
    assert len(cascade) == 1 and cascade[0]["left"] == 0
    assert R.ratcheting_torque(_two_teeth(1.2, 1.0)) == pytest.approx(40.0, rel=1e-4)
    # tooth_forces at a slide drops what is over its depth: at s = 4 only tooth 1 carries, 2 N
    assert R.tooth_forces(mc, 4.0) == pytest.approx([2.0, 0.0], rel=1e-6)
    # a circular pitch of 4.5 mm: the ring has wound a whole tooth on at s = 4.5, tooth 1 carrying 2.25 N,
    # before it reaches its depth (s = 6): the ratcheting torque is 2 r_p 2.25 = 45 N mm
    wound = dataclasses.replace(mc, pitch=4.5)
    assert R.skip_path(wound, rtol=1e-9)[-1]["wound_pitch"]
    assert R.ratcheting_torque(wound) == pytest.approx(45.0, rel=1e-6)
    # path_forces follows the path: with each tooth pushed out by its own force and twice the other's, both
    # carry s/3 and are out by s at first; tooth 2 (depth 1) goes at s = 1, and tooth 1 alone carries s/2 until
    # s = 6. At s = 4 the path has F = (2, 0); solved afresh (tooth_forces) both are out by 4 > 3: nothing
    import numpy as np
    coupled = dataclasses.replace(mc, R=-np.array([[1.0, 2.0], [2.0, 1.0]]))
    cpath = R.skip_path(coupled, rtol=1e-9)
    assert [p["left"] for p in cpath] == [1, 0] and cpath[0]["slide"] == pytest.approx(1.0, rel=1e-6)
    assert R.path_forces(coupled, cpath, 0.5) == pytest.approx([1 / 6, 1 / 6], rel=1e-6)
    assert R.tooth_forces(coupled, 0.5) == pytest.approx([1 / 6, 1 / 6], rel=1e-6)
    assert R.path_forces(coupled, cpath, 4.0) == pytest.approx([2.0, 0.0], rel=1e-6)
    assert R.tooth_forces(coupled, 4.0) == pytest.approx([0.0, 0.0])
    assert R.path_forces(coupled, cpath, 6.5) == pytest.approx([0.0, 0.0])


def test_running_skip_closed_form():
    """The running skip (rate.running_skip) against the two-tooth contact by hand: F = (s/3, s/3) (depths 3 and
    10: no tooth skips on the way). Edge 0, room 0.5 mm, pushed back 0.3 mm per N of each tooth's force: it
    lands on the tip at 0.5 = s - 0.3 (2 s / 3), s = 0.625 mm, T = 2 r_p (2 s / 3) = 8.333 N mm. Edge 1, room
    2 mm, no push-back: s = 2, T = 26.67 N mm. The lower, edge 0, is the drive's. A room below the first
    contact's slide is a tip contact from the first load (0 N mm); one beyond a pitch of slide, or beyond the static
    skip's end, none (inf)."""
    import numpy as np
    mc = dataclasses.replace(_two_teeth(3.0, 10.0), entry_room=np.array([0.5, 2.0]), entry_theta=np.array([-1.0, 1.0]),
                             C_entry=np.array([[0.3, 0.3], [0.0, 0.0]]), pitch=50.0)
    run = R.running_skip(mc)
    assert run["edge"] == 0 and run["slide"] == pytest.approx(0.625, rel=1e-6)
    assert run["torque"] == pytest.approx(2 * 10.0 * 2 * 0.625 / 3, rel=1e-6)
    assert run["per_edge"][1][0] == pytest.approx(2 * 10.0 * 2 * 2.0 / 3, rel=1e-6)
    assert R.running_skip(dataclasses.replace(mc, entry_room=np.array([-0.1, 2.0])))["torque"] == 0.0
    assert R.running_skip(dataclasses.replace(mc, entry_room=np.array([100.0, 100.0])))["torque"] == math.inf
    # the static skip ends the path at s = 9 (tooth 1, at the axis, reaches its depth 3 at F = 3): a landing
    # beyond it (here a path ended at 0.5 mm) is no skip of a loaded drive
    assert R.running_skip(mc)["per_edge"][1][1] < 9.0
    assert R.running_skip(mc, s_max=0.5)["torque"] == math.inf


def test_entry_room_on_the_outlines():
    """entry_geometry's room (the loaded flank's backlash of the shallowest entering teeth, extrapolated to depth 0)
    against the placed outlines: the tooth entering at the -theta edge of csf17_ratio50, its wave generator phase
    bisected to where its tip corners just cross the CS tip circle, turned on the centre towards its loaded flank
    until its sampled outline (teeth_outline) first overlaps the circular spline's (cs.outline, point-in-polygon
    both ways). The shift at the CS tip circle equals the meshing analysis's backlash there within 0.1 um, and the
    extrapolated room is within 2 % of it (measured 24.24 um and 24.10 um, 0.6 %)."""
    import numpy as np
    from matplotlib.path import Path as MPath
    from generator.analysis.meshing import mesh_state
    d = design_of(load_config("examples/csf17_ratio50.toml")).check()
    gs, cs = d.gs, d.circular_spline
    ent = R.entry_geometry(gs, cs)
    st0 = mesh_state(gs, 0.0, cs)
    k = int(np.argmin(np.abs(np.angle(np.exp(1j * (st0.theta - ent["theta"][0]))))))
    step = 360.0 / gs.z1
    lo, hi = -step, 0.0              # turning on, the teeth at the -theta edge leave: engaged at lo, not at hi
    assert np.isfinite(mesh_state(gs, lo, cs).depth[k]) and not np.isfinite(mesh_state(gs, hi, cs).depth[k])
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if np.isfinite(mesh_state(gs, mid, cs).depth[k]) else (lo, mid)
    st = mesh_state(gs, lo, cs)
    assert st.depth[k] < 1e-6
    tooth, hole = st.teeth_outline(400)[k], cs.outline()
    r_t = cs.tip_radius
    hole_path = MPath(hole)

    def overlaps(shift):
        a = -shift / r_t
        c, s_ = math.cos(a), math.sin(a)
        T = tooth @ np.array([[c, s_], [-s_, c]])
        out = ~hole_path.contains_points(T) & (np.hypot(T[:, 0], T[:, 1]) > r_t - 0.5 * gs.module)
        return bool(out.any() or MPath(T).contains_points(hole).any())
    a, b = 0.0, 0.5 * gs.module
    assert not overlaps(a) and overlaps(b)
    for _ in range(40):
        m = 0.5 * (a + b)
        a, b = (a, m) if overlaps(m) else (m, b)
    assert a == pytest.approx(st.backlash[k, 0], abs=1e-4)
    assert ent["room"][0] == pytest.approx(a, rel=0.02)


def test_pressure_angle_on_the_placed_teeth(small):
    """contact_tangent (the profile's alpha at the contact radius in the tooth's own frame, plus the tooth's tilt
    lambda) against the slope of the placed, tilted tooth outline (teeth_outline, the assembled frame) where it
    crosses the contact radius, for every loaded tooth whose contact lies on the flank (not its tip corner):
    within 8 % (measured 5.2 %; without the tilt up to 60 % off, without the frame shift 2x)."""
    import numpy as np
    from generator.analysis.meshing import mesh_state
    d = small.check()
    st = mesh_state(d.gs, 0.0, d.circular_spline)
    prof = d.gs.profile
    rel = np.degrees(np.angle(np.exp(1j * st.theta)))
    sel = np.flatnonzero(st.engaged & (np.abs(rel) < R.ZONE_DEG))
    _, tan_a = R.contact_tangent(st, prof, sel)
    out, pl = st.teeth_outline(400), st.placement()
    checked = 0
    for k, i in enumerate(sel):
        pts, P = out[i], pl.root[i]
        a0 = st.theta[i] + st.lam[i] - 0.5 * math.pi
        side0 = np.cos(a0) * (pts[:, 0] - P[0]) + np.sin(a0) * (pts[:, 1] - P[1]) > 0   # local x > 0: the -theta flank
        r = np.hypot(pts[:, 0], pts[:, 1])
        rc = st.min_radius[i, 0]
        if rc > st.tip_r[i] - 0.05 * d.gs.module:
            continue          # contact at the tip corner: no flank slope to compare
        for j in np.flatnonzero(side0[:-1] & side0[1:] & ((r[:-1] - rc) * (r[1:] - rc) <= 0)):
            dv, mid = pts[j + 1] - pts[j], 0.5 * (pts[j] + pts[j + 1])
            er = mid / np.linalg.norm(mid)
            slope = abs(dv @ np.array([-er[1], er[0]])) / abs(dv @ er)
            assert tan_a[k] == pytest.approx(slope, rel=0.08), (rel[i], tan_a[k], slope)
            checked += 1
    assert checked >= 6


def test_tooth_loads_on_the_gap_flank(small, monkeypatch):
    """The FE's tooth loads act on the flank whose gaps the contact closes: the meshing analysis's side 0, facing
    -theta. Read from the placed, tilted outlines (teeth_outline): at each loaded tooth's contact radius on its
    side-0 flank, the normal pointing into the tooth (found by point-in-polygon, not by the convention) is the
    direction the circular spline pushes it. Every FE load (recorded from RingModel.point_force as mechanics()
    applies it) must sit on its FE tooth's -theta side and point within 4 deg of that normal, each in the frame
    of its own tooth (measured: within 1.3 deg; the mirrored flank, +theta pushed towards -theta, 116-147 deg off)."""
    import numpy as np
    from matplotlib.path import Path as MPath
    from generator.analysis.meshing import mesh_state
    from generator.ratings import fe
    d = small.check()
    calls = []
    orig = fe.RingModel.point_force

    def spy(self, nodes, force):
        calls.append((self.mesh.p[:, np.atleast_1d(nodes)].mean(axis=1), np.asarray(force, float)))
        return orig(self, nodes, force)
    monkeypatch.setattr(fe.RingModel, "point_force", spy)
    mc = R.mechanics(d, CHECK_LEVEL)
    monkeypatch.undo()
    st = mesh_state(d.gs, 0.0, d.circular_spline)
    out, pl = st.teeth_outline(400), st.placement()
    checked = 0
    for k, i in enumerate(mc.teeth):
        a = mc.theta[k]
        near = [c for c in calls if abs(np.angle(np.exp(1j * (math.atan2(c[0][1], c[0][0]) - a)))) < math.pi / d.gs.z1]
        assert len(near) == 1, (k, len(near))
        P, f = near[0]
        assert np.angle(np.exp(1j * (math.atan2(P[1], P[0]) - a))) < 0, "the load is not on the tooth's -theta flank"
        et, er = np.array([-math.sin(a), math.cos(a)]), np.array([math.cos(a), math.sin(a)])
        fe_dir = math.atan2(f @ er, f @ et)
        pts, root = out[i], pl.root[i]
        rc = st.min_radius[i, 0]
        if rc > st.tip_r[i] - 0.05 * d.gs.module:
            continue          # contact at the tip corner: no flank normal
        a0 = st.theta[i] + st.lam[i] - 0.5 * math.pi
        side0 = np.cos(a0) * (pts[:, 0] - root[0]) + np.sin(a0) * (pts[:, 1] - root[1]) > 0
        r = np.hypot(pts[:, 0], pts[:, 1])
        tooth = MPath(pts)
        for j in np.flatnonzero(side0[:-1] & side0[1:] & ((r[:-1] - rc) * (r[1:] - rc) <= 0)):
            dv, mid = pts[j + 1] - pts[j], 0.5 * (pts[j] + pts[j + 1])
            n = np.array([-dv[1], dv[0]]) / np.linalg.norm(dv)
            if not tooth.contains_point(mid + 1e-3 * d.gs.module * n):
                n = -n                       # into the tooth: the circular spline's push on it
            er_c = mid / np.linalg.norm(mid)
            et_c = np.array([-er_c[1], er_c[0]])
            placed = math.atan2(n @ er_c, n @ et_c)
            assert abs(math.degrees(np.angle(np.exp(1j * (fe_dir - placed))))) < 4.0, (k, fe_dir, placed)
            checked += 1
    assert checked >= 6


def test_refinement_converges(small):
    """Three levels; from the chosen one to the next the ratcheting torque moves by under 2 % (measured 0.15 %:
    123.10 / 122.91 / 123.22 N m; round 4's mirrored flank: 61.0 / 60.7 / 60.8), and a tooth's tangential
    compliance (K1's) by under 3 % (measured 2.2 %; 1.8x before the torque's reaction was normalised to its
    discrete moment)."""
    mcs = {lv: R.mechanics(small.check(), lv) for lv in LEVELS}
    t = {lv: R.ratcheting_torque(mc) for lv, mc in mcs.items()}
    i = LEVELS.index(RATING_LEVEL)
    nxt = LEVELS[i + 1]
    assert abs(t[nxt] / t[RATING_LEVEL] - 1) < 0.02, t
    c = {lv: mc.C[0, 0] for lv, mc in mcs.items()}
    assert abs(c[nxt] / c[RATING_LEVEL] - 1) < 0.03, c


def test_compliance_is_symmetric_positive(small):
    mc = R.mechanics(small.check())
    import numpy as np
    assert np.all(np.linalg.eigvalsh(mc.C) > -1e-9 * np.max(mc.C))
    # more torque, more teeth in contact, and a stiffer drive (the curve bends up)
    c = R.torque_twist(mc, 5e3, 6)
    assert np.all(np.diff(c[:, 1]) > 0)


def test_check_level_against_rating_level(small):
    """hdgear check's coarser level: its ratcheting and fatigue-rated torques within 10 % of the rating level's
    (measured: +1.3 % on this 40-tooth set, +9.9 % on the demo, +0.3 % on the paper set; docs/ratings.md)."""
    d = small.check()
    fine, coarse = R.mechanics(d, RATING_LEVEL), R.mechanics(d, CHECK_LEVEL)
    assert R.ratcheting_torque(coarse) == pytest.approx(R.ratcheting_torque(fine), rel=0.10)
    assert R.rated_torque(coarse, d, 7000, 2000) == pytest.approx(R.rated_torque(fine, d, 7000, 2000), rel=0.10)


def test_explicit_elasticity_form():
    """The written-out plane-stress form assembles the same matrix as scikit-fem's linear_elasticity."""
    from skfem import Basis, ElementTriP2, ElementVector, asm
    from skfem.models.elasticity import linear_elasticity
    from generator.ratings.fe import _plane_elasticity
    mesh = ring_mesh(9.5, 10.5, None, 0.5, 0.5)
    basis = Basis(mesh, ElementVector(ElementTriP2()))
    a, b = asm(_plane_elasticity(1.3, 0.7), basis), asm(linear_elasticity(1.3, 0.7), basis)
    assert abs(a - b).max() < 1e-9 * abs(b).max()


def test_palmgren_against_hertz():
    """Palmgren's ball approach K (Q^2 / D_w)^(1/3) against Hertz's point contact on a 608's two grooves
    (Hamrock-Brewe): within 15 % from 10 to 1000 N (measured: Hertz 9 % above)."""
    for Q in (10.0, 100.0, 1000.0):
        r = hertz_ball_check(Q=Q)
        assert r["palmgren_mm"] == pytest.approx(r["hertz_mm"], rel=0.15)


def test_wave_compliance_secant():
    """The bearings' secant compliance falls with load (Hertz stiffens) and the approach is (2/3)-power."""
    from generator.foundation.catalogue import bearing
    bs = catalogue_balls(bearing("608"))
    assert bs.deflection(800.0) / bs.deflection(100.0) == pytest.approx(8 ** (2 / 3), rel=1e-9)
    wc = R.WaveCompliance(bs, 1.0, 1.0, 10.0, False)
    assert wc.secant(1000.0) < wc.secant(10.0)


@pytest.mark.slow   # the CSF-17-50 model, about 4 s
def test_running_skip_brackets_the_catalogue():
    """csf17_ratio50: the entering tooth's push-back probe (C_entry, the FE's tangential displacement at a tooth's
    centre) read under the loaded teeth (C_probe) is C's own entry less its radial part (tan alpha_i R_ij: C is
    work-conjugate to the tangential and radial load), within 6 % of C's largest for teeth 3 or more apart (measured
    3.2 %), so its sign and scale are C's. And the two skips bracket the catalogue's 150 N m: the running onset
    (an entering tooth's tip lands on the CS tooth's: measured 15.9 N m) below, the static skip (4288) above."""
    import numpy as np
    d = design_of(load_config("examples/csf17_ratio50.toml")).check()
    mc = R.mechanics(d)
    i, j = np.indices(mc.C.shape)
    far = np.abs(i - j) >= 3
    tangential = mc.C - (-mc.tan_alpha[:, None] * mc.R)
    assert np.max(np.abs(mc.C_probe - tangential)[far]) < 0.06 * np.max(np.abs(mc.C))
    run = R.running_skip(mc)
    assert run["torque"] < 150e3 < R.ratcheting_torque(mc)
    assert run["edge"] == 0 and mc.entry_room[0] < mc.entry_room[1]      # the loaded flank's small room at -theta


# The catalogue anchors (Harmonic Drive CSF size 17, ratio 50): the issue asks for a factor of 2.
# MEASURED (docs/ratings.md, round 5: the FE's loads on the flank the contact closes; rounds 3-4 had them on the
# mirrored flank): ratcheting (the static skip) 4288 N m (29 x 150; round 3: 2148, 14x), K1 1.62e4 (2.0 x 0.81e4,
# inside the factor by 0.3 %; round 3: 3.2x), buckling 515 (1.6 x 330). At 150 N m the tooth at the axis is pushed
# out 30 um of its 670 um depth: the in-plane radial path is ~20x too stiff to skip there. The running skip onset
# (a tooth entering on the wound-up ring lands on the CS tooth's tip) is 15.9 N m (0.11x; ratios 80 and 100:
# 0.064x, 0.073x; round 4: 0.47x), a lower bound that the row below the static skip reports. The ratcheting
# misses the factor of 2 both ways, so this stays a strict xfail (it fails as soon as the model lands within it).
@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="ratcheting: static skip 29x, running onset 0.11x the CSF-17-50 catalogue "
                                       "(K1 2.0x, just inside) (docs/ratings.md, round 5)")
def test_catalogue_factor_two():
    d = design_of(load_config("examples/csf17_ratio50.toml")).check()
    r = R.rate(d, curve_points=2)
    rows = {x["row"]: x["value"] for x in r["rows"]}
    assert 0.5 < rows["ratcheting torque"] / 150 < 2
    assert 0.5 < rows["torsional stiffness K1"] / 0.81e4 < 2


def test_rate_json_and_text(capsys):
    code, out, err = run_cli(capsys, *["rate", "examples/demo.toml", *SETS,
                              "--format", "json", "--speed", "10", "--life", "100"])
    assert code == 0, err
    r = json.loads(out)
    names = [x["row"] for x in r["rows"]]
    for want in ("ratcheting torque", "buckling torque", "rated torque", "tooth root stress", "wall bending stress",
                 "torque shear stress", "wave generator bearing L10", "torsional stiffness K1", "lost motion"):
        assert want in names
    assert r["lowest"]["torque_n_m"] == min(x["value"] for x in r["rows"]
                                           if x["row"] in ("ratcheting torque", "buckling torque", "rated torque"))
    assert r["lowest_line"].startswith("lowest limit: ")
    # the torque arm is the measuring kit's: rated only where kit.measuring builds it
    assert "torque_arm" in r      # (None where the small set's kit does not build)
    code, out, err = run_cli(capsys, *["rate", "examples/demo.toml", *SETS, "--set", "kit.measuring=false",
                              "--format", "json", "--speed", "10", "--life", "100"])
    assert code == 0 and "torque_arm" not in json.loads(out), err


def test_rate_beyond_the_ratcheting_torque(capsys):
    """A --torque above the ratcheting torque has no contact state: the stress and bearing rows say so (no 0 MPa)."""
    code, out, err = run_cli(capsys, *["rate", "examples/demo.toml", *SETS, "--torque", "5000", "--format", "json"])
    assert code == 0, err
    rows = {x["row"]: x for x in json.loads(out)["rows"]}
    assert rows["ratcheting torque"]["value"] < 5000
    for name in ("tooth root stress", "wave generator bearing L10"):
        assert rows[name]["value"] is None and "beyond what the teeth carry" in rows[name]["limit"]


def test_rate_text_measured(tmp_path, capsys):
    m = tmp_path / "m.toml"
    m.write_text("[measured]\nratcheting_torque = 12.5\n")
    code, out, err = run_cli(capsys, *["rate", "examples/demo.toml", *SETS,
                              "--measured", str(m)])
    assert code == 0, err
    line = next(ln for ln in out.splitlines() if ln.startswith("ratcheting torque"))
    assert "12.5" in line and "measured" in out and out.splitlines()[-1].startswith("lowest limit:")


@pytest.mark.parametrize("args, field", [
    (["--speed", "0"], "--speed"), (["--life", "-1"], "--life"), (["--torque", "nan"], "--torque"),
    (["--format", "xml"], "--format"), (["--measured", "nope.toml"], "--measured"),
])
def test_rate_errors(args, field, capsys):
    code, out, err = run_cli(capsys, *["rate", "examples/demo.toml", *args])
    assert code == 2 and err.startswith(f"hdgear: error: {field}") and len(err.strip().splitlines()) == 1, err


def test_rate_measured_unknown_row(tmp_path, capsys):
    m = tmp_path / "m.toml"
    m.write_text("[measured]\nwobble = 3\n")
    code, out, err = run_cli(capsys, *["rate", "examples/demo.toml", *SETS,
                              "--measured", str(m)])
    assert code == 2 and "measured.wobble" in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow   # a second or two of finite elements
def test_check_names_the_lowest_limit_when_asked(capsys):
    code, out, err = run_cli(capsys, "check", "examples/demo.toml", "--rate")
    assert code == 0, err
    lines = out.splitlines()
    assert lines[-1] == "OK: no tooth interferes" and lines[-2].startswith("lowest limit: ")
    code, out, _ = run_cli(capsys, "check", "examples/demo.toml")
    assert code == 0 and not any(ln.startswith("lowest limit") for ln in out.splitlines())


@pytest.mark.parametrize("example", ["demo", "paper", "csf17_ratio50", "csf17_ratio100"])
def test_root_section_is_below_the_load(example):
    """Dolan-Broghamer's Kt takes the load's height h above the critical section: the tooth's tip,
    above the fillet's top for every set (the pitch circle was not, on the paper set), and Kt in the
    range their photoelastic tests span for 20 deg teeth (about 1.2 to 2.5)."""
    from generator.ratings.rate import root_geometry
    gs = load_config(ROOT / "examples" / f"{example}.toml")
    rg = root_geometry(gs)
    r_s = gs.profile.root_radius + rg["rho"]
    assert rg["h"] == pytest.approx(gs.profile.tip_radius - r_s) and rg["h"] > 0
    assert 0 < rg["s"] < gs.module * math.pi        # thinner than a pitch at the root
    assert 1.2 < rg["kt"] < 2.5, rg
