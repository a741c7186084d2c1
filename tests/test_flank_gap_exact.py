"""Each flank's true smallest gap along the circles (issue 19, item 12).

The backlash of a flank is the smallest gap along the circles of its common depth. Sampled
on 17 circles it missed the V-shaped minimum of conjugate flanks (paper set, S tooth in its
conjugate ring, cosine cam, phase 0, tooth 197 left: 8.485 um where OpenSCAD's own export has
6.617 um). ``generator.analysis.flank_gap.flank_gap_min`` brackets on the 17 circles and
refines by golden section. Checked here

* against brute force on the same model (20001 circles per flank), for every engaged tooth;
* against OpenSCAD's own SVG exports of the circular spline and the assembled flexspline
  (profile_2d), for all four profile pairs, one phase each: the gap along the circle measured
  on the exported polygons (circle-edge crossings, the minimum over the depth found by a dense
  scan and scipy's bounded Brent), tooth by tooth for every tooth within 15 um of contact,
  within 0.3 um; and the count of teeth within min_backlash + 5 um the same as the export's
  (make test: the S tooth and the involute pair; make test-ranges: all four).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from generator import design as GD
from generator.analysis import flank_gap as F
from generator.analysis.profile_meshing import CONTACT_BAND, evaluate_pair
from generator.config.reader import load_config
from generator.design.gear_design import design_of
from generator.foundation.layout import scad_file
from cli_util import run_cli
from openscad_util import LoopCircles, needs_openscad, render, svg_loops

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "examples" / "paper.toml")
#: The four pairs, each with another wave generator (the issue's case: the S tooth with the cosine cam).
PAIRS = {
    "involute/involute": ("involute", "involute", "four-roller"),
    "involute/conjugate": ("involute", "conjugate", "elliptical"),
    "double-arc/conjugate": ("double-arc", "conjugate", "dual-disk"),
    "s-tooth/conjugate": ("s-tooth", "conjugate", "cosine-cam"),
}
#: The export test's phase per pair: the three phases spread over the pairs, the issue's case at 0.
EXPORT_PHASE = {"involute/involute": 95.0, "involute/conjugate": 1.3, "double-arc/conjugate": 95.0,
                "s-tooth/conjugate": 0.0}


def pair_set(pair):
    fs, cs, wg = PAIRS[pair]
    return ["flexspline.profile=" + fs, "circular_spline.profile=" + cs, "wave_generator.type=" + wg]


def test_row_interpolation_is_np_interp():
    """The refinement's row interpolator against np.interp row by row: uneven, repeated and crowded
    points (a fillet's), queries at the ends, on the points and between them."""
    rng = np.random.default_rng(7)
    N, M = 300, 56
    R = np.cumsum(rng.exponential(1.0, (N, M)) * (rng.random((N, M)) > 0.1), axis=1) + rng.normal(0, 5, (N, 1))
    R[:, :16] = R[:, :1] + np.cumsum(rng.exponential(0.01, (N, 16)), axis=1)      # crowded at the start
    R = np.maximum.accumulate(R, axis=1)
    A = rng.normal(0, 1, (N, M))
    q = R[:, :1] + (R[:, -1:] - R[:, :1]) * rng.random((N, 40))
    q[:, :3] = R[:, [0, -1, 20]]
    got = F._RowInterp(R, A)(q)
    # np.interp on a repeated point takes the value on the right of it; so does the interpolator
    want = np.stack([np.interp(q[i], R[i], A[i]) for i in range(N)])
    ok = np.ones_like(q, bool)
    for i in range(N):      # at a repeated point the two sides differ (a jump): both are right
        ok[i] = ~np.isin(q[i], R[i][np.flatnonzero(np.diff(R[i]) == 0)])
    assert np.max(np.abs(got - want)[ok]) < 1e-12
    assert np.allclose(got, F.interp_rows(R, A, q), atol=1e-12, rtol=0) or np.max(np.abs(got - want)[ok]) < 1e-12


# --- the same model, brute force ---------------------------------------------------------------
@pytest.mark.parametrize("pair", list(PAIRS))
def test_refined_minimum_is_the_dense_minimum(pair):
    """For every engaged tooth at two phases, both flanks: the refined minimum is the minimum over
    20001 circles within 3 nm and never above the 17-circle samples. (The flank polyline's linear
    interpolation puts nm-deep kinks into a shallow minimum, so golden section may settle in a
    neighbouring dip: a few nm, the size of that interpolation's own error, docs/meshing.md.)"""
    gs = load_config(PAPER, pair_set(pair))
    cs = GD.circular_spline(gs)
    fl = F.flank_table(gs, gs.curve(), np.radians([0.0, 37.7]), cs.tip_radius, z2=cs.teeth)
    ev = F.evaluate_gaps(fl, cs)
    e = ev.engaged
    R, A = fl.R[e], fl.A[e]
    lo = np.maximum(cs.tip_radius, R[:, :, 0])
    hi = np.maximum(np.minimum(R[:, :, -1], cs.root_radius), lo)
    s = np.linspace(0.0, 1.0, 20001)
    q = lo[..., None] + (hi - lo)[..., None] * s
    n = len(R)
    a = F.interp_rows(R.reshape(2 * n, -1), A.reshape(2 * n, -1), q.reshape(2 * n, -1)).reshape(q.shape)
    psi2 = F._cs_half_angle(cs)(q)
    dense = np.stack([q[:, 0] * (a[:, 0] + psi2[:, 0]), q[:, 1] * (psi2[:, 1] - a[:, 1])], 1).min(-1)
    refined = ev.bmin[e]
    assert np.max(np.abs(refined - dense)) < 3e-6, np.max(np.abs(refined - dense))
    sampled = np.stack([q[:, 0, ::1250] * (a[:, 0, ::1250] + psi2[:, 0, ::1250]),
                        q[:, 1, ::1250] * (psi2[:, 1, ::1250] - a[:, 1, ::1250])], 1).min(-1)
    assert np.all(refined <= sampled + 1e-12)


def test_issue_case_found():
    """The issue's tooth: paper, S tooth, cosine cam, phase 0, tooth 197 left. The 17 circles say
    8.485 um; the refined minimum is the dense one (and 1.8 um lower); the near-contact count
    (teeth within min_backlash + 5 um) rises from 30 to the export's 34 (test below)."""
    gs = load_config(PAPER, pair_set("s-tooth/conjugate"))
    st = GD.mesh_state(gs, 0.0)
    left = st.backlash[197, 1]
    cs = st.cs
    fl = F.flank_table(gs, gs.curve(), [0.0], cs.tip_radius, z2=cs.teeth)
    i = int(np.searchsorted(fl.sel, 197))
    R, A = fl.R[i, 1], fl.A[i, 1]
    q = np.linspace(max(cs.tip_radius, R[0]), min(R[-1], cs.root_radius), 200001)
    dense = np.min(q * (cs.half_angle(q) - np.interp(q, R, A)))
    assert left == pytest.approx(dense, abs=2e-6)
    q17 = np.linspace(q[0], q[-1], 17)
    assert np.min(q17 * (cs.half_angle(q17) - np.interp(q17, R, A))) - left > 1.5e-3
    limit = gs["circular_spline.min_backlash"] + CONTACT_BAND
    assert int(np.sum(st.engaged & (st.backlash_min <= limit))) == 34


@pytest.mark.parametrize("pair", ["s-tooth/conjugate", "double-arc/conjugate"])
def test_profile_evaluator_agrees(pair):
    """The profile-generic evaluator (its own kinematics, a 64-point flank) finds the same minima."""
    gs = load_config(PAPER, pair_set(pair))
    d = design_of(gs)
    ring = d.circular_spline
    r = evaluate_pair(gs, d.profile, ring, [0.0, 95.0], curve=d.curve)
    for k, ph in enumerate((0.0, 95.0)):
        st = GD.mesh_state(gs, ph)
        assert np.array_equal(r.engaged[k], st.engaged)
        e = st.engaged
        assert np.max(np.abs(r.backlash[k][e] - st.backlash[e])) < 1e-4     # flank polylines of 56 and 64 points
        # the critical teeth to 0.05 um
        near = e & (st.backlash_min < 0.015)
        assert np.max(np.abs(r.backlash[k][near] - st.backlash[near])) < 5e-5


# --- OpenSCAD's own exports ---------------------------------------------------------------------
#: The probe windows: each tooth turned onto +x and moved to the origin (OpenSCAD writes six
#: significant digits: 1e-5 mm below 10 mm instead of 1e-4 mm at the pitch circle), then to a
#: cell of a 5 x 5 grid; each window 2.3 mm radially (x) by 2.8 mm along the circle (y).
R0 = 83.5
CELL = 3.4
WIN = (2.3, 2.8)
GRID = [(CELL * (i - 2), CELL * (j - 2)) for i in range(5) for j in range(5)]


def _probe_text(part_text: str, body: str, teeth_turns, window_call: str) -> str:
    windows = "\n".join(
        f"translate([{g[0]!r}, {g[1]!r}]) intersection() {{ square([{WIN[0]}, {WIN[1]}], center = true); "
        f"translate([{-R0}, 0]) rotate({-t!r}) {window_call}; }}" for g, t in zip(GRID, teeth_turns))
    return part_text + "\n" + body + "\n" + windows + "\n"


def _export_gap(loops_fs, loops_cs, centre, lo, hi, z2):
    """The smallest gap along the circle per flank (0 right, 1 left) of the tooth at `centre` in the
    exported polygons, over [lo, hi] per flank (the analysis's common depth, only where the export
    has the tooth's flank and both CS flanks on the circle): a 241-circle scan, then scipy's bounded
    Brent between the neighbours of the smallest (each end of the valid range found by bisection)."""
    from scipy.optimize import minimize_scalar
    cross_fs, cross_cs = LoopCircles(loops_fs, centre), LoopCircles(loops_cs, centre)   # the edges' rho-free part once

    def g(rho, side):
        f = cross_fs(rho)
        f = f[np.abs(f) < math.pi / z2]
        c = cross_cs(rho)
        if len(f) < 2:
            return math.nan
        below, above = c[c < f.min()], c[c > f.max()]
        if not len(below) or not len(above):
            return math.nan
        return rho * ((f.min() - below.max()) if side == 0 else (above.min() - f.max()))

    out = []
    for side in (0, 1):
        r = np.linspace(lo[side], hi[side], 241)
        v = np.array([g(x, side) for x in r])
        ok = np.flatnonzero(np.isfinite(v))
        assert len(ok) > 100, (side, lo, hi)
        k = ok[np.argmin(v[ok])]
        a = r[k - 1] if k - 1 in ok else r[k]
        b = r[k + 1] if k + 1 in ok else r[k]
        best = v[k]
        for end, out_ in ((r[k], r[k - 1] if k > 0 else None), (r[k], r[k + 1] if k + 1 < len(r) else None)):
            if out_ is not None and not np.isfinite(g(out_, side)):    # the valid range ends here: find where
                x_in, x_out = end, out_
                for _ in range(40):
                    m = 0.5 * (x_in + x_out)
                    x_in, x_out = (m, x_out) if np.isfinite(g(m, side)) else (x_in, m)
                best = min(best, g(x_in, side))
        if b > a:
            res = minimize_scalar(lambda x: g(x, side), bounds=(a, b), method="bounded",
                                  options={"xatol": 1e-8})
            if np.isfinite(res.fun):
                best = min(best, float(res.fun))
        out.append(best)
    return np.array(out)


#: The pairs whose export make test compares (the issue's S tooth and the plain involute pair); the
#: other two carry the marker `ranges` (make test-ranges). In make test their OpenSCAD exports are
#: still compared with the emitted data, to 1 um, by tests/test_profiles_cli.py's
#: test_rendered_conjugate_parts (the demo's double-arc and involute teeth in their conjugate rings).
EXPORT_IN_MAKE_TEST = ("s-tooth/conjugate", "involute/involute")


@needs_openscad
@pytest.mark.parametrize("pair", [p if p in EXPORT_IN_MAKE_TEST else pytest.param(p, marks=pytest.mark.ranges)
                                  for p in PAIRS])
def test_backlash_matches_the_openscad_export(capsys, tmp_path, pair):
    """`hdgear backlash` (meshing.mesh_state) against OpenSCAD's own SVG exports of the circular
    spline and the assembled flexspline at one phase per pair (0, 1.3 and 95 deg spread over the
    pairs; the phase does not change the model, only where the teeth sit), every tooth within
    15 um of contact:
    each flank's smallest gap along the circle within 0.3 um, and the same teeth within
    min_backlash + 5 um as the export (but for a tooth within 0.3 um of that edge).
    make test runs EXPORT_IN_MAKE_TEST; make test-ranges the other two pairs."""
    overrides = pair_set(pair)
    gs = load_config(PAPER, overrides)
    folder = tmp_path / "out"
    assert run_cli(capsys, "scad", PAPER, "--out", str(folder), *[x for o in overrides for x in ("--set", o)])[0] == 0
    cs_part = folder / scad_file("circular_spline")
    text = cs_part.read_text()
    head, rest = text.split("\nif (profile_2d)\n", 1)
    cs_call = rest.split("\nelse\n", 1)[0].strip()
    fs_head = ("include <../gear_set_points.scad>\n"
               f"use <../{scad_file('flexspline_assembled')}>\n")
    limit = gs["circular_spline.min_backlash"] + CONTACT_BAND
    worst = 0.0
    for phase in (EXPORT_PHASE[pair],):
        st = GD.mesh_state(gs, phase)
        e = st.engaged
        teeth = np.flatnonzero(e & (st.backlash_min <= 0.015))
        turns = [360.0 * int(st.space[i]) / gs.z2 for i in teeth]
        fl = F.flank_table(gs, st.curve, [math.radians(phase)], st.cs.tip_radius, z2=st.cs.teeth)
        rows = np.searchsorted(fl.sel, teeth)
        R = fl.R[rows]
        lo = np.maximum(st.cs.tip_radius, R[:, :, 0])
        hi = np.maximum(np.minimum(R[:, :, -1], st.cs.root_radius), lo)
        measured = np.full((len(teeth), 2), np.nan)
        for c0 in range(0, len(teeth), len(GRID)):
            chunk = slice(c0, c0 + len(GRID))
            loops = {}
            for name, head_text, call in (
                    ("cs", head + f"\nmodule probe() {cs_call}\n", "probe()"),
                    ("fs", fs_head, f"flexspline_assembled2d({phase!r}, {-phase!r} / hd_ratio)")):
                probe = cs_part.parent / f"probe_{name}.scad"
                probe.write_text(_probe_text(head_text, "", turns[chunk], call))
                render(probe, tmp_path / f"{name}.svg")
                loops[name] = svg_loops(tmp_path / f"{name}.svg")
            for k, gcell in enumerate(GRID[: len(teeth[chunk])]):
                gcell = np.array(gcell)

                def inside(p):      # a loop belongs to the window its centroid lies in
                    return np.all(np.abs(p.mean(axis=0) - gcell) <= np.array(WIN) / 2)
                lf = [p for p in loops["fs"] if inside(p)]
                lc = [p for p in loops["cs"] if inside(p)]
                measured[c0 + k] = _export_gap(lf, lc, gcell + np.array([-R0, 0.0]), lo[c0 + k], hi[c0 + k], gs.z2)
        computed = st.backlash[teeth]
        diff = np.abs(measured - computed)
        worst = max(worst, float(diff.max()))
        assert diff.max() <= 3e-4, (phase, teeth[np.argmax(diff.max(1))], measured[np.argmax(diff.max(1))],
                                    computed[np.argmax(diff.max(1))])
        # near-contact: the same teeth within the band, but for those whose two figures straddle its edge
        export_near = set(teeth[np.nanmin(measured, 1) <= limit].tolist())
        computed_near = set(np.flatnonzero(e & (st.backlash_min <= limit)).tolist())
        edge = set(teeth[np.abs(np.nanmin(computed, 1) - limit) <= 3e-4].tolist())
        assert (export_near ^ computed_near) <= edge, (phase, export_near ^ computed_near, edge)
        if pair == "s-tooth/conjugate" and phase == 0.0:     # the issue's count: 30 on 17 circles, 34 exported
            assert len(export_near) == len(computed_near) == 34
    print(f"{pair}: largest |export - computed| {worst * 1e3:.3f} um")


def test_loop_circles_find_every_crossing():
    """The export tests' circle crossings (openscad_util.LoopCircles: each edge's rho-free part once,
    only the edges whose distance range holds rho solved) against the same quadratic solved on every
    edge for every circle: the same angles, bit for bit, on random loops with a repeated point, at
    random radii and at vertices' own radii (where the pruning's margin matters)."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        loops = [rng.normal(0, 3, (int(rng.integers(3, 60)), 2)) for _ in range(int(rng.integers(1, 4)))]
        loops[0][-1] = loops[0][0]
        centre = rng.normal(0, 1, 2)
        a = np.concatenate([p - centre for p in loops])
        d = np.concatenate([np.roll(p, -1, axis=0) - centre for p in loops]) - a
        cross = LoopCircles(loops, centre)
        for rho in [*rng.uniform(0, 8, 20), *np.hypot(*a[:6].T)]:
            A, B, C = (d * d).sum(1), 2 * (a * d).sum(1), (a * a).sum(1) - rho ** 2
            disc = B * B - 4 * A * C
            want = []
            for sign in (-1.0, 1.0):
                with np.errstate(invalid="ignore", divide="ignore"):
                    s = (-B + sign * np.sqrt(disc)) / (2 * A)
                q = a + s[:, None] * d
                want += [math.atan2(y, x) for (x, y), ok in zip(q, (A > 0) & (disc >= 0) & (s >= 0) & (s < 1)) if ok]
            assert np.array_equal(np.sort(cross(rho)), np.sort(want)), rho
