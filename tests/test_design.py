"""One design, checked once (generator/design/gear_design.py): every command judges a gear set the same way.

Each case of issue 9 that one command accepted and another refused (or OpenSCAD asserted on)
is here: now every command refuses it with the same one line naming the field, and nothing
is written. Its accepted neighbour renders every part and the assembly in OpenSCAD without
a warning. A property test does the same over random gear sets. The generated parts assert
that gear_set_points.scad is the data they were generated with.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from generator.cli import main
from generator.outputs.scad import scad_parts
from generator.foundation.layout import scad_file
from generator.geometry.wave_generators import wave_types
from openscad_util import LoopCircles, needs_openscad, problems, run, svg_loops
from cli_util import run_cli as cli

ROOT = Path(__file__).resolve().parents[1]
DEMO = str(ROOT / "examples" / "demo.toml")
PAPER = str(ROOT / "examples" / "paper.toml")
#: The generated files that OpenSCAD evaluates (every part, the kit's included, and the assembly preview).
from generator.kit.parts.base import INPUT_ONLY, MEASURING  # noqa: E402
SCAD_FILES = scad_parts()
#: Commands that need the circular spline (all checks), and those that do not (no automatic x2).
FULL = ("check", "backlash", "bom")
GEOMETRY = ("teeth", "perimeters")




def sets(*pairs: str) -> list[str]:
    return [a for p in pairs for a in ("--set", p)]


def judge(capsys, tmp_path, config, overrides, commands=FULL) -> dict:
    """Each command's exit status and stderr, and whether `scad` wrote anything."""
    out = {c: cli(capsys, c, config, *overrides) for c in commands}
    folder = tmp_path / "out"
    out["scad"] = cli(capsys, "scad", config, "--out", str(folder), *overrides)
    out["wrote"] = folder.exists()
    return out


def evaluate_all(folder: Path, tmp_path: Path) -> dict[str, list[str]]:
    """OpenSCAD evaluates every generated file (CSG export: every assert runs); its problem lines."""
    bad = {}
    for name in SCAD_FILES:
        if not (folder / scad_file(name)).is_file():    # the measuring parts: built with kit.measuring only;
            assert name in MEASURING or name in INPUT_ONLY, name   # an input's own parts: with that input only
            continue
        code, text, _ = run(folder / scad_file(name), tmp_path / f"{name}.csg")
        if code != 0 or problems(text):
            bad[name] = problems(text) or [text[-300:]]
    return bad


# Every case of issue 9, part 1: (overrides on the demo, the field the one line names).
REFUSED = {
    "pressure angle 35: the root is wider than the pitch": (
        ["flexspline.pressure_angle=35"], "flexspline.pressure_angle: the tooth's root", True),
    "clearance 2: the spaces close before the root": (
        ["circular_spline.clearance=2"], "circular_spline.clearance: must be below", False),
    "backlash 0.999: the ring teeth come to a point": (
        ["circular_spline.backlash=0.999"], "circular_spline.backlash: must be below", False),
    "z1 = 2000, module 0.1": (
        ["flexspline.teeth=2000", "circular_spline.teeth=2002", "flexspline.module=0.1",
         "wave_generator.max_deformation=0.1"], "circular_spline.backlash: must be below", False),
    "rim 0.3 mm": (["circular_spline.rim_width=0.3"], "circular_spline.rim_width:", True),
    "rim 1e-9 mm": (["circular_spline.rim_width=1e-9"], "circular_spline.rim_width:", True),
    "wall 0.001 mm": (["flexspline.wall_thickness=0.001"], "flexspline.wall_thickness:", True),
    "wall 1e9 mm names the wall": (["flexspline.wall_thickness=1e9"], "flexspline.wall_thickness:", True),
    "neutral radius and wall contradict": (
        ["flexspline.neutral_radius=40"], "flexspline.wall_thickness: give neutral_radius or wall_thickness", True),
    "a 40 mm hex inside a 73 mm bore": (
        ["flexspline.teeth=80", "circular_spline.teeth=82", "wave_generator.shaft=\"hex\"",
         "wave_generator.shaft_size=40", "wave_generator.roller_bearing=\"auto\""], "wave_generator.shaft_size:", True),
    "z1 = 30, module 2: the assembly's loft": (
        ["flexspline.teeth=30", "circular_spline.teeth=32", "flexspline.module=2", "flexspline.material=\"TPU\"",
         "wave_generator.roller_bearing=\"auto\""], "wave_generator.max_deformation: the teeth turn", True),
    # (its 21 mm hub has no output bearing either: the spacer's foot, checked first, is what the line names;
    # the bearing's own refusal: test_no_output_bearing_under_a_small_hub)
    "z1 = 30, module 2, w0 0.8: no room for the spacer's foot under the hub bolts": (
        ["flexspline.teeth=30", "circular_spline.teeth=32", "flexspline.module=2", "flexspline.material=\"TPU\"",
         "wave_generator.roller_bearing=\"auto\"", "wave_generator.max_deformation=0.8"],
        "printing.screw: the spacer's foot under the cup's hub bolt heads", False),
    "a rim too narrow for the housing's screws": (
        ["circular_spline.rim_width=0.8"], "circular_spline.rim_width: the housing's screw holes", False),
    "odd z2 - z1": (["circular_spline.teeth=101"], "circular_spline.teeth: must be greater than flexspline.teeth by 2, 4, 6 or 8", True),
    "the demo's dual-disk on a ring narrower than its bearings (a width given)": (
        ["wave_generator.type=\"dual-disk\"", "flexspline.width=20.5"], "wave_generator.disk_bearing:", True),
    "a wrap angle below 0.01 deg": (
        ["wave_generator.type=\"dual-disk\"", "wave_generator.disk_bearing=\"none\"", "wave_generator.wrap_angle=0.005",
         "flexspline.width=21"], "wave_generator.wrap_angle:", True),
}


#: Refusals that take seconds (2000 teeth placed and checked): outside the fast layer.
SLOW_REFUSALS = {"z1 = 2000, module 0.1"}


@pytest.mark.parametrize("case", [pytest.param(c, marks=pytest.mark.slow) if c in SLOW_REFUSALS else c for c in REFUSED])
def test_every_command_refuses_with_the_same_line(capsys, tmp_path, case):
    overrides, start, geometric = REFUSED[case]
    r = judge(capsys, tmp_path, DEMO, sets(*overrides), FULL + (GEOMETRY if geometric else ()))
    lines = {c: r[c][2] for c in FULL + (GEOMETRY if geometric else ()) + ("scad",)}
    for c, (rc, out, err) in ((c, r[c]) for c in lines):
        assert rc == 2, (c, out, err)
        assert err.count("\n") == 1 and err.startswith(f"hdgear: error: {start}"), (c, err)
    assert len(set(lines.values())) == 1, lines
    assert not r["wrote"]


# Their accepted neighbours: every command accepts them, and OpenSCAD evaluates every file cleanly.
ACCEPTED = {
    "clearance just below the limit": ["circular_spline.clearance=1.0"],
    "backlash just below the limit": ["circular_spline.backlash=0.85"],
    "z1 = 40, module 2, a smaller w0": ["flexspline.teeth=40", "circular_spline.teeth=42", "flexspline.module=2",
                                        "flexspline.material=\"TPU\"", "wave_generator.roller_bearing=\"auto\"",
                                        "wave_generator.max_deformation=0.8"],
    "the dual-disk, its ring as wide as its bearings need (width \"auto\")": ["wave_generator.type=\"dual-disk\""],
}


#: The accepted neighbours that are a field's range end (just below its limit): make test-ranges
#: (marker ranges), beside tests/test_range_ends.py's; make test evaluates the other two (another
#: gear set size and material, and the dual-disk's automatic width).
NEAR_LIMITS = {"clearance just below the limit", "backlash just below the limit"}


@needs_openscad
@pytest.mark.parametrize("case", [pytest.param(c, marks=pytest.mark.ranges) if c in NEAR_LIMITS else c
                                  for c in ACCEPTED])
def test_accepted_neighbours_render_every_part(capsys, tmp_path, case):
    r = judge(capsys, tmp_path, DEMO, sets(*ACCEPTED[case]))
    for c in FULL + ("scad",):
        assert r[c][0] in (0, 1) and "error" not in r[c][2], (c, r[c][2])
    assert evaluate_all(tmp_path / "out", tmp_path) == {}


def test_both_wall_fields_agreeing_are_accepted(capsys):
    from generator.config.reader import load_config
    gs = load_config(DEMO)
    r_m = gs.neutral_radius
    rc, _, err = cli(capsys, "teeth", DEMO, *sets(f"flexspline.neutral_radius={r_m!r}"))
    assert rc == 0, err


def test_geometry_commands_stay_cheap():
    """`teeth` does not resolve the automatic x2 (it never uses the circular spline)."""
    from generator.config.reader import load_config
    from generator.design.gear_design import design_of
    d = design_of(load_config(DEMO)).check_geometry()
    assert "auto_rule" not in d.__dict__ and "circular_spline" not in d.__dict__


# --- the generated SCAD asserts that its data is its own ------------------------------------
@needs_openscad
def test_a_hand_edited_data_file_stops_every_part(capsys, tmp_path):
    folder = tmp_path / "out"
    assert cli(capsys, "scad", DEMO, "--out", str(folder))[0] == 0
    data = folder / "gear_set_points.scad"
    text = data.read_text()
    assert re.search(r"^hd_data_counts = \[100, 102, 801, \d+\];$", text, re.M)
    data.write_text(text.replace("hd_circ_teeth = 102;", "hd_circ_teeth = 104;"))
    written = [n for n in SCAD_FILES if (folder / scad_file(n)).is_file()]     # the demo's input: no crank
    readers = [n for n in written if "gear_set_points.scad" in (folder / scad_file(n)).read_text()]
    # The parts drawn from the data file; the others are plain numbers of their own (kit parts, spacer).
    assert set(readers) == set(written) - {"spacer", "housing", "motor_mount", "output_hub",
                                           "bearing_spacer", "coupon_bearing", "coupon_bore", "coupon_screw",
                                           "coupon_tube", "coupon_skirt", "torque_arm", "dial", "knob"}
    assert set(SCAD_FILES) - set(written) == {"crank"}
    for name in readers:
        code, log, _ = run(folder / scad_file(name), tmp_path / f"{name}.csg")
        assert "gear_set_points.scad does not match this file" in log and "regenerate both with: hdgear scad" in log, \
            (name, log[-500:])
    # The data of another gear set (a different check value) is refused the same way.
    other = tmp_path / "other"
    assert cli(capsys, "scad", DEMO, "--out", str(other), *sets("wave_generator.max_deformation=0.9"))[0] == 0
    shutil.copy(other / "gear_set_points.scad", data)
    code, log, _ = run(folder / scad_file("flexspline_assembled"), tmp_path / "x.csg")
    assert "gear_set_points.scad does not match this file" in log


# --- property: over random gear sets, the commands agree and what they accept renders ---------
gear_sets = st.fixed_dictionaries({
    "flexspline.teeth": st.integers(40, 160),
    "circular_spline.teeth": st.sampled_from([2, 4]),         # z2 - z1
    "flexspline.module": st.sampled_from([0.8, 1.0, 1.5, 2.0]),
    "flexspline.pressure_angle": st.sampled_from([15, 20, 20, 25, 30]),
    "flexspline.profile_shift": st.sampled_from([-0.5, 0.0, 0.5, 1.0]),
    "wave_generator.type": st.sampled_from(wave_types()),
    "wave_generator.max_deformation": st.sampled_from([0.5, 0.8, 1.0, 1.2]),          # times the module
    "circular_spline.clearance": st.sampled_from([None, 0.0, 0.25, 1.0]),               # times the module
    "circular_spline.backlash": st.sampled_from([0.0, 0.1, 0.3, 0.6]),
    "circular_spline.rim_width": st.sampled_from([None, 1.0, 3.0, 10.0]),
    "flexspline.wall_thickness": st.sampled_from([0.6, 1.2, 2.0]),
    "wave_generator.shaft": st.sampled_from(["d-shaft", "round", "hex"]),
    "flexspline.width": st.sampled_from(["20", "\"auto\""]),   # auto: m z1 / 10, or what the bearings need
})


def _overrides(g: dict) -> list[str]:
    m = g["flexspline.module"]
    z1 = g["flexspline.teeth"]
    out = [f"flexspline.teeth={z1}", f"circular_spline.teeth={z1 + g['circular_spline.teeth']}",
           f"flexspline.module={m}", f"flexspline.pressure_angle={g['flexspline.pressure_angle']}",
           f"flexspline.profile_shift={g['flexspline.profile_shift']}",
           f"wave_generator.type=\"{g['wave_generator.type']}\"", "wave_generator.disk_bearing=\"none\"",
           "wave_generator.roller_bearing=\"auto\"", "wave_generator.wrap_angle=30",
           f"wave_generator.max_deformation={g['wave_generator.max_deformation'] * m:g}",
           f"circular_spline.backlash={g['circular_spline.backlash']}",
           f"flexspline.wall_thickness={g['flexspline.wall_thickness']}",
           f"wave_generator.shaft=\"{g['wave_generator.shaft']}\"", f"flexspline.width={g['flexspline.width']}",
           # large gear sets too render here (the build volume's own refusal: test_maker_checks.py)
           "printing.build_x=2000", "printing.build_y=2000", "printing.build_z=2000"]
    if g["circular_spline.clearance"] is not None:
        out.append(f"circular_spline.clearance={g['circular_spline.clearance'] * m:g}")
    if g["circular_spline.rim_width"] is not None:
        out.append(f"circular_spline.rim_width={g['circular_spline.rim_width']}")
    return out


@needs_openscad
@settings(max_examples=12, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(g=gear_sets)
def test_commands_agree_and_what_they_accept_renders(capsys, tmp_path_factory, g):
    tmp = tmp_path_factory.mktemp("prop")
    r = judge(capsys, tmp, DEMO, sets(*_overrides(g)))
    codes = {c: r[c][0] for c in FULL + ("scad",)}
    if 2 in codes.values():
        lines = {r[c][2] for c in codes}
        assert set(codes.values()) == {2} and len(lines) == 1, (codes, lines)
        assert next(iter(lines)).count("\n") == 1 and not r["wrote"]
        return
    assert codes["scad"] == 0 and codes["bom"] == 0 and codes["backlash"] == 0, codes
    assert evaluate_all(tmp / "out", tmp) == {}, g


# --- part 4: the emitted geometry keeps the backlash the design promises ---------------------
@needs_openscad
def test_rendered_profiles_keep_the_backlash(capsys, tmp_path):
    """The circular spline and the deformed flexspline as OpenSCAD exports them (SVG, profile_2d),
    at the wave generator angle where the automatic x2 is tightest, with min_backlash = 0: the
    flanks of the critical tooth never cross, and the rendered gap is the computed one less at
    most the loss the design allows for (generator.design.gear_design.Design.emitted_backlash_loss).

    The export is moved so that the critical tooth sits at the origin: OpenSCAD writes six
    significant digits, 1e-6 mm there instead of 1e-4 mm at the pitch circle.
    """
    from generator.design import mesh_state
    from generator.config.reader import load_config
    from generator.design.gear_design import design_of
    overrides = ["circular_spline.min_backlash=0"]
    gs = load_config(PAPER, overrides)
    design = design_of(gs).check()
    cs = design.circular_spline
    # The tightest phase of the automatic rule (36 per circular spline pitch) and its tooth.
    phases = np.arange(36) * (360.0 / gs.z2 / 36)
    states = [mesh_state(gs, float(p)) for p in phases]
    j = int(np.argmin([np.nanmin(s.backlash) for s in states]))
    state, phase = states[j], float(phases[j])
    i = int(np.nanargmin(np.fmin(state.backlash[:, 0], state.backlash[:, 1])))
    computed = float(np.nanmin(state.backlash[i]))
    assert computed == pytest.approx(design.auto["min_backlash_mm"], abs=1e-6)

    folder = tmp_path / "out"
    assert cli(capsys, "scad", PAPER, "--out", str(folder), *sets(*overrides))[0] == 0
    part = (folder / scad_file("circular_spline")).read_text()
    args = {k: re.search(rf"^{k} = ([^;]+);", part, re.M).group(1)
            for k in ("backlash", "clearance", "rim_width", "flank_steps")}
    turn = 360.0 * int(state.space[i]) / gs.z2       # the tooth's space, turned onto +x
    r0 = round(cs.pitch_radius, 3)                    # ... and moved to the origin
    window = 8 * gs.module
    flex = -phase / gs.ratio
    common = (f"include <gear_set_points.scad>\nuse <lib/circular_spline.scad>\n"
              f"use <{scad_file('flexspline_assembled')}>\n"
              f"module moved() intersection() {{ square({window}, center = true); "
              f"translate([{-r0}, 0]) rotate({-turn!r}) children(); }}\n")
    probes = {
        "cs": "moved() hd_circular_spline2d(mod = hd_mod, teeth = hd_circ_teeth, pressure_angle = hd_pressure_angle, "
              "profile_shift = hd_circ_profile_shift, backlash = {backlash}, clearance = {clearance}, "
              "rim_width = {rim_width}, flank_steps = {flank_steps});".format(**args),
        "fs": f"moved() flexspline_assembled2d({phase!r}, {flex!r});",
    }
    loops = {}
    for name, body in probes.items():
        scad = folder / f"probe_{name}.scad"
        scad.write_text(common + body + "\n")
        code, log, _ = run(scad, tmp_path / f"{name}.svg")
        assert code == 0 and not problems(log), log[-800:]
        loops[name] = svg_loops(tmp_path / f"{name}.svg")
    centre = np.array([-r0, 0.0])
    gaps = []
    # The common depth, and densely just below where the computed gap is smallest (the tip corner).
    r_min = float(np.nanmin(state.min_radius[i]))
    cross_fs, cross_cs = LoopCircles(loops["fs"], centre), LoopCircles(loops["cs"], centre)
    for rho in np.concatenate([np.linspace(cs.tip_radius + 1e-3, cs.root_radius - 1e-3, 60),
                               np.linspace(r_min - 0.05, r_min - 1e-5, 40)]):
        f = cross_fs(rho)
        c = cross_cs(rho)
        f = f[np.abs(f) < math.pi / gs.z2]            # the critical tooth's flanks (one tooth in the space)
        if len(f) < 2:
            continue                                  # above its tip or below the common depth
        lo, hi = c[c < f.min()], c[c > f.max()]
        assert len(lo) and len(hi), rho
        gaps.append(rho * min(f.min() - lo.max(), hi.min() - f.max()))
    rendered = min(gaps)
    assert len(gaps) > 10
    # No overlap once rendered, with min_backlash = 0 ...
    assert rendered > 0, rendered
    # ... because the loss is real and the design's bound covers it (export resolution 2e-5 mm).
    assert rendered < computed
    assert computed - rendered <= design.emitted_backlash_loss + 2e-5, (computed, rendered)


def test_no_output_bearing_under_a_small_hub():
    """The printed kit's output bearing (housing.output_bearing) under the 21 mm hub of a 60 mm cup with
    M3 hub bolts on a 13.5 mm circle: no 68xx bore takes the journal round them, one line naming the
    gear's size; with walls too thick for the smallest bore that would take the bolts, the nozzle."""
    from generator.foundation.errors import GeometryError
    from generator.kit.housing import output_bearing
    with pytest.raises(GeometryError, match=r"^flexspline\.module: the printed kit's output bearing does not fit"):
        output_bearing((6, 3.4, 13.5), 21.0, 0.8)
    b = output_bearing((6, 3.4, 22.0), 38.0, 0.8)
    assert b.bore - 0.2 >= 22.0 + 3.4 + 1.6 and b.inner_race <= 38.0
