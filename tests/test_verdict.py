"""One verdict (issue 19, items 9-11 and the field items of 13): what ``check`` condemns, every command
says; what a field's range admits, OpenSCAD builds or ``check`` refuses in one line naming the field.

Each case is a reproducer from the issue that failed before: ``scad``, ``bom`` and ``backlash`` built a
set ``check`` condemned without a word; a D-flat of 1e-9 mm passed every command and then stopped
OpenSCAD's wave generator on its assert; a 5000-character name passed ``check`` and ``scad`` and then
broke ``bom``; a nozzle, a face width and a fine nozzle were blamed on the wrong field; the documented
minimum ``root_fillet = 0`` was always refused; a profile shift given for a conjugate ring was ignored.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cli_util import run_cli
from openscad_util import needs_openscad, problems, run

ROOT = Path(__file__).resolve().parents[1]
DEMO = str(ROOT / "examples" / "demo.toml")


def one_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln]
    assert len(lines) == 1, err
    return lines[0]


# --- item 9: check condemns, so every command says so --------------------------------------------
@pytest.mark.slow   # seconds: a 72-phase sweep per command
@pytest.mark.parametrize("override, verdict", [
    ("circular_spline.profile_shift=-1", "INTERFERENCE: 100 teeth interfere at 72 phases"),
    ("wave_generator.max_deformation=1e-9", "NO MESH: no flexspline tooth reaches"),
])
def test_what_check_condemns_every_command_says(capsys, tmp_path, override, verdict):
    code, _, err = run_cli(capsys, "check", DEMO, "--set", override)
    assert code == 1 and verdict in err
    for argv in (("scad", DEMO, "--out", str(tmp_path / "o")), ("bom", DEMO), ("backlash", DEMO),
                 ("placements", DEMO)):
        code, _, err = run_cli(capsys, *argv, "--set", override)
        assert code == 0, err    # still built, for study
        warned = [ln for ln in err.splitlines() if "hdgear check refuses this gear set" in ln]
        assert len(warned) == 1 and verdict in warned[0], err


def test_a_sound_set_gets_no_verdict_line(capsys):
    code, _, err = run_cli(capsys, "bom", DEMO)
    assert code == 0 and "refuses" not in err


# --- item 10: a D-flat that rounds onto the bore's radius -----------------------------------------
@pytest.mark.parametrize("flat", ["1e-9", "4e-5", "5e-5"])
def test_a_flat_that_rounds_away_is_refused_in_one_line(capsys, flat):
    for cmd in ("check", "teeth", "scad"):
        argv = (cmd, DEMO, "--set", f"wave_generator.shaft_flat={flat}") + (("--out", "/nonexistent/x") if cmd == "scad" else ())
        code, _, err = run_cli(capsys, *argv)
        assert code == 2 and one_line(err).startswith(
            "hdgear: error: wave_generator.shaft_flat: must be 0 (a round shaft) or at least 0.0001 mm"), err


@needs_openscad
@pytest.mark.parametrize("flat", ["1e-4", "0"])
def test_the_smallest_flat_allowed_builds_in_openscad(capsys, tmp_path, flat):
    out = tmp_path / "o"
    code, _, err = run_cli(capsys, "scad", DEMO, "--set", f"wave_generator.shaft_flat={flat}", "--out", str(out))
    assert code == 0, err
    for part in ("print/wave_generator.scad", "assembled/assembly.scad"):
        rc, text, _ = run(out / part, tmp_path / (Path(part).stem + ".csg"))
        assert rc == 0 and not problems(text), text


# --- item 11: a name bom cannot use is refused by every command -----------------------------------
def test_a_name_too_long_for_a_folder_is_refused_by_check_too(capsys):
    for cmd in ("check", "bom", "teeth"):
        code, _, err = run_cli(capsys, cmd, DEMO, "--set", "gear_set.name=" + "a" * 5000)
        assert code == 2 and one_line(err).startswith(
            "hdgear: error: gear_set.name: must be letters, digits, '-' and '_', at most 100 of them"), err
    code, _, err = run_cli(capsys, "teeth", DEMO, "--set", "gear_set.name=" + "a" * 100)
    assert code == 0, err


# --- item 13: the field to change is the one named ------------------------------------------------
@pytest.mark.parametrize("override, field, says", [
    ("printing.nozzle=1.5", "printing.nozzle", "a nozzle of at most 1.23 mm"),   # the 608s' retainers
    ("flexspline.width=999", "flexspline.width", "a width of at most 27.0 mm, got 999"),
    ("flexspline.root_fillet=0", "flexspline.root_fillet", "must be above 0 and up to 0.6"),
    ("circular_spline.profile_shift=0.5", "circular_spline.profile_shift", "a conjugate ring has no profile shift"),
])
def test_each_refusal_names_the_field_to_change(capsys, override, field, says):
    extra = ("--set", "flexspline.profile=s-tooth") if "profile_shift" in override else ()
    code, _, err = run_cli(capsys, "check", DEMO, "--set", override, *extra)
    line = one_line(err)
    assert code == 2 and line.startswith(f"hdgear: error: {field}:") and says in line, err


def test_a_fine_nozzle_gets_a_boss_long_enough_for_a_stock_set_screw(capsys):
    # printing.nozzle = 0.1: thin walls left no stock length between the nut and the boss's rim
    code, _, err = run_cli(capsys, "check", DEMO, "--set", "printing.nozzle=0.1")
    assert code == 0, err
    from generator.config.reader import load_config
    from generator.kit.build import build_model
    cl = build_model(load_config(DEMO, ["printing.nozzle=0.1"])).housing.clamp
    # the insert (the rollers' clamp) 3 nozzle widths off the flat, the set screw ending inside it, 1.5 d engaged
    assert cl.insert is not None and cl.nut_offset >= cl.reach + 0.3 - 1e-9
    assert cl.reach + cl.length <= cl.insert_span[1] + 1e-9 and cl.engaged >= 1.5 * 3.0 - 1e-9
    # (the default nozzle's boss is unchanged: scripts/golden_outputs.py, every generated file the same)
