"""Tooth profiles through every command (issue 10): config, design, check, the emitted ring.

* today's involute outputs are unchanged: the generated .scad of both examples hash to what
  the code before flexspline.profile existed wrote (tests/data/involute_golden.json,
  scripts/involute_golden.py), with and without the profile fields spelled out;
* bad profile input is one ``hdgear: error: <field>: ...`` line, exit 2;
* ``hdgear check`` passes for double-arc and S teeth with their conjugate rings on the paper
  set and the demo, for all five wave generators;
* the generic sweep (generator/analysis/flank_gap.py's arrays) and the independent evaluator
  (generator/analysis/profile_meshing.py) agree on a profile pair;
* the emitted, rounded data (the ring's rows as circular_spline.scad builds its hole, the
  deformed flexspline as tooth_ring.scad builds it) do not overlap at 72 phases.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from generator.cli import main
from generator.config.reader import load_config
from generator.foundation.layout import scad_file
from generator.geometry.wave_generators import wave_types
from cli_util import run_cli as _cli

ROOT = Path(__file__).resolve().parents[1]
PAPER, DEMO = str(ROOT / "examples" / "paper.toml"), str(ROOT / "examples" / "demo.toml")
sys.path.insert(0, str(ROOT / "scripts"))




@pytest.mark.slow
def test_involute_outputs_unchanged():
    import involute_golden
    golden = json.loads((ROOT / "tests" / "data" / "involute_golden.json").read_text())
    assert involute_golden.hashes() == golden
    spelled = involute_golden.hashes(["flexspline.profile=involute", "circular_spline.profile=involute"])
    assert spelled == golden


@pytest.mark.parametrize("override, field", [
    ("flexspline.profile=cycloid", "flexspline.profile: must be involute, double-arc, s-tooth"),
    ("circular_spline.profile=rack", "circular_spline.profile: must be involute, conjugate"),
    ("s_tooth.addendum=1.2", "s_tooth.addendum: addendum must be > 0 and below 2 k n"),
    ("double_arc.convex_radius=0", "double_arc.convex_radius: must be above 0"),
])
def test_profile_errors_are_one_line(capsys, override, field):
    prof = "s-tooth" if override.startswith("s_tooth") else "double-arc"
    code, out, err = _cli(capsys, "check", PAPER, "--set", f"flexspline.profile={prof}", "--set", override)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(f"hdgear: error: {field}"), err


def test_involute_ring_for_other_teeth_is_refused(capsys):
    code, _, err = _cli(capsys, "teeth", PAPER, "--set", "flexspline.profile=double-arc",
                        "--set", "circular_spline.profile=involute")
    assert code == 2 and err.count("\n") == 1
    assert err.startswith("hdgear: error: circular_spline.profile: must be \"conjugate\" for double-arc"), err


def test_profile_parameters_reach_the_tooth():
    gs = load_config(PAPER, ["flexspline.profile=double-arc", "double_arc.convex_radius=1.2",
                             "double_arc.thickness=1.4"])
    assert gs.tooth is gs.profile and gs.profile.convex_radius == 1.2 and gs.profile.thickness_ref == 1.4
    assert gs.cs_profile == "conjugate"
    st = load_config(PAPER, ["flexspline.profile=s-tooth", "s_tooth.scale=0.48"]).profile
    assert st.scale == 0.48 and st.tooth_difference == 2
    # The strain check and the wall read the profile's root radius.
    assert load_config(PAPER, ["flexspline.profile=s-tooth"]).root_radius == pytest.approx(st.root_radius)


#: The (example, profile) pairs make test checks with all five wave generators: both examples, each
#: profile at least once; the other three pairs (the same checks on another example) carry the
#: marker `ranges` and run in `make test-ranges`.
CHECKED_IN_MAKE_TEST = {(PAPER, "s-tooth"), (DEMO, "double-arc"), (DEMO, "involute")}


@pytest.mark.parametrize("example, profile", [
    pytest.param(e, p, marks=() if (e, p) in CHECKED_IN_MAKE_TEST else pytest.mark.ranges)
    for p in ("double-arc", "s-tooth", "involute") for e in (PAPER, DEMO)])
@pytest.mark.slow
def test_check_passes_for_every_wave_generator(capsys, example, profile):
    """hdgear check passes, with the profile's conjugate ring, for every wave generator type.
    make test runs CHECKED_IN_MAKE_TEST; make test-ranges the other pairs."""
    for kind in wave_types():
        code, out, err = _cli(capsys, "check", example, "--set", f"flexspline.profile={profile}",
                              "--set", "circular_spline.profile=conjugate",
                              "--set", f"wave_generator.type={kind}")
        assert code == 0 and "OK: no tooth interferes" in out, (kind, out, err)
        assert f"conjugate to the {profile} teeth" in out


@pytest.mark.slow
def test_generic_sweep_agrees_with_the_profile_evaluator():
    """Two implementations of the backlash along circles, on the design's conjugate ring."""
    from generator.design import sweep
    from generator.design.gear_design import design_of
    from generator.analysis.profile_meshing import sweep_pair
    gs = load_config(PAPER, ["flexspline.profile=s-tooth"])
    d = design_of(gs).check()
    s = sweep(gs, 24)
    r = sweep_pair(gs, d.profile, d.circular_spline, 24, curve=d.curve)
    assert s["engaged_min"] == int(r.engaged.sum(1).min()) and s["engaged_max"] == int(r.engaged.sum(1).max())
    assert s["min_backlash_mm"] == pytest.approx(r.summary(0.005)["min_backlash_mm"], abs=2e-5)
    # and the ring keeps min_backlash on the exact teeth
    assert s["min_backlash_mm"] >= gs["circular_spline.min_backlash"]


def _segments(pts):
    import shapely
    return shapely.linestrings(np.stack([pts, np.roll(pts, -1, axis=0)], 1))


def _emitted_pair(example, profile, kind="four-roller"):
    """The gear set, its design, and the emitted ring's hole as circular_spline.scad builds it (points)."""
    from generator.design.gear_design import design_of
    from generator.kit.build import build_model
    from generator.kit.model import space_outline
    gs = load_config(example, [f"flexspline.profile={profile}", "circular_spline.profile=conjugate",
                               f"wave_generator.type={kind}"])
    m = build_model(gs)
    d = design_of(gs)
    places = d._decimals[0]
    hole = space_outline(m.cs_space, gs.z2, gs.module, round(gs["circular_spline.backlash"], places),
                         gs["flexspline.points_per_flank"])
    return gs, d, hole


def _nearest_radius(loop: np.ndarray) -> float:
    """The smallest distance from the origin to the closed polyline's segments [mm]."""
    a = loop
    d = np.roll(loop, -1, axis=0) - a
    dd = np.einsum("ij,ij->i", d, d)
    s = np.clip(-np.einsum("ij,ij->i", a, d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    return float(np.hypot(*(a + s[:, None] * d).T).min())


def boundary_gap(hole: np.ndarray, ring: np.ndarray, hole_tree=None, hole_polygon=None) -> float:
    """Smallest distance between the hole's and the ring's boundaries, negative unless the ring lies
    inside the hole with no crossing [mm] (segment trees: both directions, vertex to segment)."""
    import shapely
    from shapely.geometry import Polygon
    rs = _segments(ring)
    th = hole_tree or shapely.STRtree(_segments(hole))
    poly = hole_polygon if hole_polygon is not None else Polygon(hole)
    shapely.prepare(poly)
    if len(th.query(rs, predicate="intersects")[0]) or not shapely.contains_xy(poly, ring[:, 0], ring[:, 1]).all():
        return -1.0
    # Nearest neighbours within a bound only (a bounded search is fast), the bound growing until
    # some are found. A vertex nearer to the origin than the tree's segments come, less the bound,
    # has none within it (|p| >= |q| - cap for q on a segment): left out of that bound's search.
    def nearest(tree, pts, r_min=-np.inf):
        r = np.hypot(pts[:, 0], pts[:, 1])
        for cap in (0.02, 0.3, 3.0):
            near = pts[r >= r_min - cap - 1e-9]
            d = tree.query_nearest(shapely.points(near), max_distance=cap, return_distance=True)[1]
            if len(d):
                return d.min()
        return tree.query_nearest(shapely.points(pts), return_distance=True)[1].min()

    d1 = nearest(th, ring, _nearest_radius(hole))
    # Hole vertices farther out than the ring's highest point plus d1 cannot be nearer.
    near = hole[np.hypot(hole[:, 0], hole[:, 1]) <= np.hypot(ring[:, 0], ring[:, 1]).max() + d1]
    d2 = [nearest(shapely.STRtree(rs), near)] if len(near) else [d1]
    return float(min(d1, np.min(d2)))


# The paper's S tooth at all 72 angles (its closest pair, 17 s) is make test-ranges'; make test checks it at
# every 6th angle (12 of them, the 0 deg pair among them).
@pytest.mark.parametrize("example, profile, step", [pytest.param(PAPER, "s-tooth", 1, marks=pytest.mark.ranges),
                                                    (PAPER, "s-tooth", 6), (DEMO, "double-arc", 2), (DEMO, "involute", 2)])
@pytest.mark.slow
def test_emitted_data_does_not_overlap_at_72_phases(example, profile, step):
    """The hole circular_spline.scad builds from the emitted rows, and the deformed flexspline
    tooth_ring.scad builds from the emitted profile and table, at the check's 72 wave generator
    angles (every `step`-th of them: all 72 for the paper's S tooth, the closest pair, every 10 deg
    for the demo's): the ring lies inside the hole with at least min_backlash between their
    boundaries (normal distance, never more than the gap along a circle)."""
    import shapely
    from shapely.geometry import Polygon
    gs, d, hole = _emitted_pair(example, profile)
    assert Polygon(hole).is_valid
    tree, poly = shapely.STRtree(_segments(hole)), Polygon(hole)
    b = gs["circular_spline.min_backlash"]
    gaps = [boundary_gap(hole, d._emitted_ring(5.0 * k), tree, poly) for k in range(0, 72, step)]
    assert min(gaps) >= b, (min(gaps), b)
    # The involute check of the same kind cannot pass by construction: a ring turned by half a
    # pitch of the circular spline overlaps it.
    turned = d._emitted_ring(0.0) @ np.array([[np.cos(np.pi / gs.z2), np.sin(np.pi / gs.z2)],
                                               [-np.sin(np.pi / gs.z2), np.cos(np.pi / gs.z2)]])
    assert boundary_gap(hole, turned, tree, poly) < 0


# --- what OpenSCAD renders -------------------------------------------------------------------
@pytest.mark.parametrize("example, profile, angles", [
    # make test-ranges (marker ranges): in make test, the paper's S-tooth export is compared with the
    # model, tooth by tooth to 0.3 um, by test_flank_gap_exact.py::test_backlash_matches_the_openscad_export
    # [s-tooth/conjugate], and every file of a conjugate gear set evaluated by the two demo cases here
    pytest.param(PAPER, "s-tooth", (0.0, 95.0), marks=pytest.mark.ranges),
    (DEMO, "double-arc", (37.5, 212.5)),
    (DEMO, "involute", tuple(5.0 * k for k in range(0, 72, 9)))])
@pytest.mark.render
def test_rendered_conjugate_parts(capsys, tmp_path, example, profile, angles):
    """Every generated file of a conjugate gear set evaluates in OpenSCAD with every assert, and the
    circular spline and the deformed flexspline as OpenSCAD exports them (profile_2d SVG) do not
    overlap at the given wave generator angles (eight, 45 deg apart, for the demo's involute teeth in
    their truncated conjugate ring): their boundaries at least min_backlash apart, as the emitted
    data say to 1 um (the SVG's six digits: 0.05 um at these radii). The emitted data's gap at all
    72 phases is test_emitted_data_does_not_overlap_at_72_phases's: the render agreeing with the
    data at these angles is what carries it over to the export."""
    from openscad_util import OPENSCAD, render, svg_loops
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    from test_design import evaluate_all
    folder = tmp_path / "out"
    assert _cli(capsys, "scad", example, "--out", str(folder), "--set", f"flexspline.profile={profile}",
                "--set", "circular_spline.profile=conjugate")[0] == 0
    assert "space_profile = hd_circ_space" in (folder / scad_file("circular_spline")).read_text()
    bad = evaluate_all(folder, tmp_path)
    assert {k: v for k, v in bad.items() if v} == {}
    gs, d, hole_py = _emitted_pair(example, profile)
    render(folder / scad_file("circular_spline"), tmp_path / "cs.svg", "profile_2d=true")
    hole = max(svg_loops(tmp_path / "cs.svg"), key=len)           # the toothed hole (the rim's circle is coarse)
    assert abs(np.hypot(*hole.T).min() - np.hypot(*hole_py.T).min()) < 1e-4
    b = gs["circular_spline.min_backlash"]
    for angle in angles:
        render(folder / scad_file("flexspline_assembled"), tmp_path / "fs.svg", "profile_2d=true",
               f"wave_generator_angle={angle}")
        outer = max(svg_loops(tmp_path / "fs.svg"), key=lambda p: np.hypot(*p.T).max())
        gap = boundary_gap(hole, outer)
        assert gap >= b, (angle, gap, b)
        assert gap == pytest.approx(boundary_gap(hole_py, d._emitted_ring(angle)), abs=1e-3), angle


@pytest.mark.slow
def test_demo_involute_conjugate_report(capsys, tmp_path):
    """hdgear report on the demo's involute/conjugate gear set: the four pairs side by side, none
    refused (the involute teeth's ring is truncated to a printable land, not refused)."""
    code, out, err = _cli(capsys, "report", DEMO, "--out", str(tmp_path / "r"), "--set", "circular_spline.profile=conjugate",
                          "--no-ratings")     # the ratings section: tests/test_report_ratings.py
    assert code == 0, err
    text = (tmp_path / "r" / "report.md").read_text()
    for pair in ("involute/involute", "involute/conjugate", "double-arc/conjugate", "s-tooth/conjugate"):
        assert f"| {pair} |" in text
    assert "cannot be built" not in text


@pytest.mark.slow
def test_no_land_is_one_line(capsys):
    """A ring whose CS tooth has the printable land nowhere (a 1.5 mm nozzle: 3 mm lands on 1 mm
    teeth) is one error line, exit 2. (On a cam: the rollers' pegs would stop first, too thin for a
    retainer's screw with 3 mm of wall round it.)"""
    code, out, err = _cli(capsys, "check", DEMO, "--set", "circular_spline.profile=conjugate",
                          "--set", "printing.nozzle=1.5", "--set", "wave_generator.type=cosine-cam")
    assert code == 2 and out == "" and err.count("\n") == 1, err
    assert err.startswith("hdgear: error: circular_spline.backlash: conjugate: the circular spline tooth"), err
