"""One set of rings for several wave generators (``kit.wave_generators``, issue 17 item 9).

The ring set (x2, the flexspline, the circular spline, housing and motor mount) is judged here
against each listed type by an independent route: each type read as a gear set of its own
(``examples/demo.toml --set wave_generator.type=...``, no ring set machinery), swept over 72
phases against the circular spline rebuilt from the one x2 (:func:`make_circular_spline`), or
against the one conjugate ring. The default, the configured type alone, must leave every file as
it was: a list of that type alone gives the same files as no [kit] section (and
scripts/golden_outputs.py compares every file with the commit before).
"""

from __future__ import annotations

import hashlib
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from cli_util import run_cli
from generator.analysis import meshing as M
from generator.analysis.flank_gap import make_circular_spline
from generator.config.reader import load_config
from generator.design import auto_profile_shift, design_of
from generator.foundation.errors import ConfigError
from generator.geometry.wave_generators import wave_types
from generator.kit.build import build_model
from generator.kit.parts import RING_SET, SWAPPED, swapped_name
from generator.outputs.scad import render_files

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FIVE = EXAMPLES / "demo_five.toml"
TYPES = wave_types()   # the registry's: the five built in (a toy registered by another test would be here too)


def _kit(types) -> list[str]:
    return ["--set", f"kit.wave_generators={types!r}".replace("'", '"')]


# --- the field ------------------------------------------------------------------------------
@pytest.mark.parametrize("value, said", [
    ('["four-roller", "three-roller"]', "three-roller"),
    ('["four-roller", "four-roller"]', "four-roller"),
    ('[]', "[]"),
    ('"four-roller"', "four-roller"),
    ('[1]', "1"),
])
def test_a_bad_list_is_one_line_naming_the_field_and_the_types(capsys, tmp_path, value, said):
    code, out, err = run_cli(capsys, "check", str(EXAMPLES / "demo.toml"), "--set", f"kit.wave_generators={value}")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("hdgear: error: kit.wave_generators: must be a list of distinct "
                                                   "wave generator types from " + ", ".join(TYPES)), err
    assert said in err and "Traceback" not in err


def test_the_configured_type_must_be_listed(capsys):
    code, out, err = run_cli(capsys, "check", str(EXAMPLES / "demo.toml"), *_kit(["two-roller", "dual-disk"]))
    assert code == 2 and err.count("\n") == 1
    assert err.startswith("hdgear: error: kit.wave_generators: must list wave_generator.type ('four-roller')"), err


def test_default_is_the_configured_type_alone(demo):
    assert demo.wave_types == ("four-roller",) and demo.ring_set == () and demo.variants == {}
    five = load_config(FIVE)
    assert five.wave_types == tuple(TYPES) and [s["wave_generator.type"] for s in five.ring_set] == list(TYPES)
    assert set(five.variants) == set(TYPES) and five.variant("four-roller") is five


def test_one_type_listed_writes_the_same_files_as_no_kit_section(demo):
    """The default: a list of the configured type alone is the gear set without [kit], file for file."""
    one = load_config(EXAMPLES / "demo.toml", _kit(["four-roller"])[1:])
    a, b = render_files(build_model(demo)), render_files(build_model(one))
    assert a.keys() == b.keys() and all(a[k] == b[k] for k in a)


# --- the one ring set: x2, width, each type against it ---------------------------------------
@pytest.fixture(scope="module")
def five():
    return load_config(FIVE)


@pytest.fixture(scope="module")
def alone():
    """Each type as a gear set of its own: the demo with that type, no [kit] section."""
    return {t: load_config(EXAMPLES / "demo.toml", [f"wave_generator.type={t}"]) for t in TYPES}


@pytest.mark.slow
def test_x2_is_the_largest_any_type_needs(five, alone):
    own = {t: auto_profile_shift(g)["x2"] for t, g in alone.items()}
    x2 = design_of(five).circular_spline.profile_shift
    assert x2 == max(own.values())
    rule = auto_profile_shift(five)
    assert rule["decided_by"] == max(own, key=own.get) and rule["per_type"][rule["decided_by"]]["x2"] == x2
    # one face width: the widest any type needs (the dual-disk's two 10 mm bearings), one cup
    assert five["flexspline.width"] == max(g["flexspline.width"] for g in alone.values()) == 21.0
    assert {v["flexspline.width"] for v in five.variants.values()} == {21.0}
    assert len({build_model(v).cup for v in five.variants.values()}) == 1


@pytest.mark.slow
@pytest.mark.parametrize("kind", TYPES)
def test_each_type_meshes_in_the_one_ring_at_72_phases(five, alone, kind):
    """Each type's own curve against the circular spline rebuilt from the one x2: no interference and
    min_backlash kept at every one of 72 phases; and the ring the kit emits is that ring."""
    x2 = design_of(five).circular_spline.profile_shift
    g = alone[kind]
    cs = make_circular_spline(g, x2)
    s = M.sweep(g, 72, cs)
    assert not s["interference"]
    assert s["min_backlash_mm"] >= g["circular_spline.min_backlash"]
    ring = design_of(five.variant(kind)).circular_spline
    assert (ring.profile_shift, ring.backlash, ring.clearance_mm) == (cs.profile_shift, cs.backlash, cs.clearance_mm)


@pytest.mark.slow
def test_no_smaller_x2_serves_the_deciding_type(five, alone):
    """The one x2 is the smallest for the union: 1e-4 less and the type that decided keeps less than
    its target over its own sampling (x2 is found to 1e-8; the rule's target adds the emitted loss)."""
    rule = auto_profile_shift(five)
    g = alone[rule["decided_by"]]
    target = rule["target_mm"] + rule["margin_mm"]
    # the rule's 36 phases over one circular spline pitch (the mesh repeats with that period)
    phases = np.arange(36) * (360.0 / g.z2 / 36)

    def smallest(x2):
        cs = make_circular_spline(g, x2)
        return min(M.mesh_state(g, float(p), cs).to_dict()["min_backlash_mm"] for p in phases)
    assert smallest(rule["x2"] - 1e-4) < target <= smallest(rule["x2"]) + 1e-6


@pytest.mark.slow
def test_check_shows_each_type_and_passes(capsys):
    code, out, err = run_cli(capsys, "check", str(FIVE))
    assert code == 0, err
    lines = [ln for ln in out.splitlines() if ln.startswith("  ")]
    assert [ln.split()[0] for ln in lines] == list(TYPES)
    for ln in lines:
        b = float(re.search(r"smallest backlash ([\d.]+) um", ln)[1])
        assert b >= 100.0 and ln.endswith(": OK") and "peak strain" in ln
    assert out.rstrip().endswith("(any of the 5 wave generators in the one set of rings)")


@pytest.mark.slow
def test_conjugate_ring_holds_every_types_space_and_motion():
    """A conjugate ring: the union of the listed types' spaces holds each of them (checked on each
    space's own radii) and each type, swept at 72 phases against the ring as built, keeps
    min_backlash without interference."""
    sets = ["flexspline.profile=double-arc", "circular_spline.profile=conjugate"]
    five = load_config(FIVE, sets)
    ring = design_of(five).circular_spline
    union = design_of(five).conjugate_space
    for s in five.ring_set:
        own = design_of(s).conjugate_space
        r = own.rho[own.rho >= union.tip_radius]
        assert np.all(union.half_angle(r) >= own.half_angle(r) - 1e-12)
        g = load_config(EXAMPLES / "demo.toml", sets + [f"wave_generator.type={s['wave_generator.type']}",
                                                         "flexspline.width=21"])
        sw = M.sweep(g, 72, ring)
        assert not sw["interference"] and sw["min_backlash_mm"] >= g["circular_spline.min_backlash"]
    # the same ring whichever type is configured
    rows = {t: design_of(five.variant(t)).conjugate_rows.tobytes() for t in TYPES}
    assert len(set(rows.values())) == 1


# --- the files ---------------------------------------------------------------------------------
def _scad(tmp_path, capsys, kind: str) -> dict[str, str]:
    """hdgear scad on demo_five.toml with `kind` configured, from the same file name and folder name
    (the command in each header is the same), in a folder of its own: each file's hash."""
    d = tmp_path / kind
    d.mkdir()
    text = FIVE.read_text().replace('type = "four-roller"', f'type = "{kind}"', 1)
    assert f'type = "{kind}"' in text
    (d / "cfg.toml").write_text(text)
    import os
    here = os.getcwd()
    os.chdir(d)
    try:
        code, out, err = run_cli(capsys, "scad", "cfg.toml", "--out", "o")
    finally:
        os.chdir(here)
    assert code == 0, err
    return {p.relative_to(d / "o").as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in (d / "o").rglob("*") if p.is_file() and p.name != ".hdgear-manifest.json"}


@pytest.mark.slow
def test_the_ring_set_is_the_same_bytes_whichever_type_is_configured(tmp_path, capsys):
    a, b = _scad(tmp_path, capsys, "four-roller"), _scad(tmp_path, capsys, "dual-disk")
    ring = [f"print/{p}.scad" for p in RING_SET]
    each = [f"print/{swapped_name(p, t)}.scad" for t in TYPES for p in SWAPPED]
    for f in ring + each:
        assert f in a and a[f] == b[f], f
    # ... and what is not the same is the configured type's own: its wave generator, spacer, the
    # assembly, the data, the wave generator's coupons
    differ = {f for f in a if a[f] != b.get(f)}
    assert differ and not differ & set(ring + each)
    assert differ <= {"print/wave_generator.scad", "print/spacer.scad", "assembled/assembly.scad",
                      "assembled/flexspline_assembled.scad", "gear_set_points.scad", "print/coupon_bearing.scad",
                      "print/coupon_bore.scad", "parts.mk",
                      # the BOM lists the configured type's bearings and coupons first: the drive as configured
                      "bom.csv", "bom.json", "bom.md"} | {f for f in a if f.startswith("hardware/")}, differ


@pytest.mark.slow
def test_each_listed_wave_generators_parts_are_written(five):
    model = build_model(five)
    files = render_files(model)
    for t in TYPES:
        wg = files[f"print/{swapped_name('wave_generator', t)}.scad"]
        assert f": {t} wave generator" in wg.splitlines()[0]
        assert f"print/{swapped_name('spacer', t)}.scad" in files
    # the ring set's files assert the ring's check value, the data file holds it
    check = model.meta["ring_check"]
    assert f'hd_ring_check = "{check}";' in files["gear_set_points.scad"]
    for p in RING_SET:
        if "gear_set_points.scad" in files[f"print/{p}.scad"]:
            assert f'assert(hd_ring_check == "{check}"' in files[f"print/{p}.scad"]
    # every type's model has the one housing and motor mount
    assert len({(m.housing.plate_z, m.housing.cs_outside, m.housing.outside) for m in model.by_type().values()}) == 1
    # the guide's last step swaps the wave generator; assembly.scad has it
    assert "swap the wave generator" in files["assembled/assembly.scad"]
    assert "swap the wave generator" not in render_files(build_model(load_config(EXAMPLES / "demo.toml")))[
        "assembled/assembly.scad"]


@pytest.mark.slow
def test_bom_lists_each_types_wave_generator_and_bearings(capsys):
    import json
    code, out, err = run_cli(capsys, "bom", str(FIVE), "--format", "json")
    assert code == 0, err
    items = [r["item"] for r in json.loads(out)]
    for t in TYPES:
        assert f"wave generator ({t})" in items and f"spacer ({t})" in items
    assert "ball bearing 6814 (dual-disk)" in items and "ball bearing 608 (four-roller)" in items


@pytest.mark.slow
@pytest.mark.render
@pytest.mark.skipif(shutil.which("openscad") is None, reason="openscad is not on PATH")
def test_the_dual_disk_and_the_ring_render(tmp_path, five):
    """The minimum render: the dual-disk's wave generator from the five-type kit (its own bearings in the
    21 mm ring) and the circular spline's 2D profile (its ring check assert holds)."""
    from openscad_util import render
    from generator.outputs.scad import emit
    out = tmp_path / "o"
    emit(build_model(five), out)
    render(out / "print" / f"{swapped_name('wave_generator', 'dual-disk')}.scad", tmp_path / "wg.stl")
    render(out / "print" / "circular_spline.scad", tmp_path / "cs.dxf", "profile_2d=true")


@pytest.mark.slow
@pytest.mark.render
@pytest.mark.skipif(shutil.which("openscad") is None, reason="openscad is not on PATH")
def test_each_types_spacer_reads_its_own_wave_generator(tmp_path, five):
    """A listed type's spacer asserts its length against that type's wave generator file (it read the
    configured type's wave_generator.scad, so three of the five types' spacers stopped in OpenSCAD):
    its ``use <...>`` names its own type's file, and OpenSCAD evaluates each swapped file without a word."""
    from generator.outputs.scad import emit
    from generator.outputs.scad_check import _first_problem, openscad_executable
    out = tmp_path / "o"
    emit(build_model(five), out)
    exe = openscad_executable()
    for t in TYPES:
        spacer = out / "print" / f"{swapped_name('spacer', t)}.scad"
        uses = re.findall(r"^use <([^>]+)>", spacer.read_text(), re.M)
        assert f"{swapped_name('wave_generator', t)}.scad" in uses and "wave_generator.scad" not in uses, uses
        assert _first_problem(exe, spacer, tmp_path) is None, t


def test_a_type_whose_hardware_does_not_fit_is_named(capsys):
    """A given face width too narrow for a listed type's bearings: one line naming the list and the type."""
    code, out, err = run_cli(capsys, "check", str(FIVE), "--set", "flexspline.width=10")
    assert code == 2 and err.count("\n") == 1
    assert err.startswith("hdgear: error: kit.wave_generators: with the wave generator 'dual-disk', "), err


@pytest.mark.slow
def test_the_guide_renders_the_swap_step(tmp_path, five):
    """The guide's renderer takes assembly.scad's own count: 11 steps with the swap, the records' 10 without."""
    from generator.outputs.guide import step_count, steps
    (tmp_path / "five.scad").write_text(render_files(build_model(five))["assembled/assembly.scad"])
    assert step_count(tmp_path / "five.scad") == len(steps()) + 1 == len(steps(build_model(five)))
    assert steps(build_model(five))[-1].title == "swap the wave generator"
    assert step_count(tmp_path / "missing.scad") == len(steps())
