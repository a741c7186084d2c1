"""The bill of materials a maker orders from (issue 17 item 7) and the print summary's total time.

One row per item (the cams' M3 x 25 and the hand crank's 608 are one row each), a designation on
every bought row, the tools derived from the screws the kit uses (a changed ``printing.screw``
changes the key), the optional electronics as their own section, the CSV, JSON and Markdown
``hdgear scad`` writes beside the parts (the CSV reads back to the JSON's rows), and the print
summary's total from PrusaSlicer's ``1d 2h 3m 4s``.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

from cli_util import run_cli
from generator.config.reader import load_config
from generator.foundation import layout
from generator.foundation.catalogue import SCREWS, SET_SCREW_KEY, SOCKET_KEY
from generator.geometry.wave_generators import wave_types
from generator.kit.build import build_model
from generator.kit.parts.base import SECTIONS
from generator.kit.parts.hardware import fasteners
from generator.outputs.bom import bom, bom_csv, bom_files, bom_from_csv, bom_json, bom_markdown, merged
from generator.outputs.print_mass import format_seconds, print_seconds
from generator.outputs.print_summary import print_summary
from generator.outputs.scad import emit

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "demo.toml"
#: The variants whose BOMs differ: each wave generator type, the hand crank, a round shaft, M2.5 screws.
VARIANTS = [[f"wave_generator.type={t}"] for t in wave_types()] + [
    ["wave_generator.shaft=hex"], ["wave_generator.type=two-roller", "wave_generator.shaft=hex"],
    ["wave_generator.shaft=round"], ["printing.screw=M2.5"]]


def model_of(*sets: str):
    return build_model(load_config(DEMO, list(sets)))


@pytest.fixture(scope="module")
def demo():
    m = model_of()
    return m, bom(m)


def by_item(rows) -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for r in rows:
        out.setdefault(r["item"], []).append(r)
    return out


def expected_keys(model) -> dict[float, set[str]]:
    """The hex keys the kit needs, from the model's screws (not from the BOM's text): a socket key
    (ISO 4762) for every socket head cap screw of the housing kit, a set screw key (ISO 4029) for
    the clamp's set screw."""
    keys: dict[float, set[str]] = {}
    for s in model.housing.screws:
        keys.setdefault(SOCKET_KEY[s.size], set()).add(f"ISO 4762 {s.size} x {s.length}")
    cl = model.housing.clamp
    if cl is not None:
        keys.setdefault(SET_SCREW_KEY[cl.screw], set()).add(f"ISO 4029 {cl.screw} x {cl.length}")
    return keys


def tool_keys(rows) -> dict[float, str]:
    return {float(r["item"].split()[2]): r["use"] for r in rows
            if r["section"] == "tools" and r["item"].startswith("hex key ")}


def check_rows(model, rows):
    """What every BOM must be: one row per item and spec, a designation on every bought row,
    the sections in order, a key for every screw head."""
    seen = [(r["item"], r["spec"]) for r in rows]
    assert len(seen) == len(set(seen)), [s for s in seen if seen.count(s) > 1]
    seen = [(r["section"], r["item"]) for r in rows]
    assert len(seen) == len(set(seen)), [s for s in seen if seen.count(s) > 1]
    for r in rows:
        assert r["section"] in SECTIONS and r["kind"] == ("print" if r["section"] == "print" else "buy"), r
        assert r["qty"] >= 1, r
        if r["kind"] == "buy":
            assert r["designation"].strip() and r["file"] is None and r["mass_g"] is None, r
    order = [SECTIONS.index(r["section"]) for r in rows]
    assert order == sorted(order)
    want = expected_keys(model)
    have = tool_keys(rows)
    assert set(have) == set(want), (have, want)
    for size, screws in want.items():
        assert all(s in have[size] for s in screws), (size, have[size], screws)
    # the optional rows are exactly the electronics, and they are there with a motor only
    assert {r["section"] for r in rows if r["optional"]} <= {"electronics"}
    assert all(r["optional"] for r in rows if r["section"] == "electronics")
    motor = model.wave_parts.input.kind == "d-shaft"
    assert any(r["section"] == "electronics" for r in rows) == motor
    if motor:
        items = {r["item"] for r in rows if r["section"] == "electronics"}
        assert {"stepper driver", "power supply"} <= items


def test_the_demo_bom(demo):
    model, rows = demo
    check_rows(model, rows)
    d = {r["item"]: r for r in rows}
    # the designations a maker orders by
    assert d["socket head cap screw M3 x 30"]["designation"] == "ISO 4762 M3 x 30"
    # the clamp's set screw is held by a heat-set insert in the roller carrier's boss, not a nut (issue 17:
    # 1.5 d engaged): no nut to buy, one insert more
    assert not any(r["item"].startswith("hex nut") for r in rows)
    assert d["set screw M3 x 6"]["designation"] == "ISO 4029 M3 x 6"
    assert "4.755 mm (1.58 d)" in d["set screw M3 x 6"]["use"] and "clamp boss" in d["heat-set insert M3"]["use"]
    assert d["ball bearing 6806"]["designation"].startswith("ISO 15 61806-2RS")
    assert d["ball bearing 608"]["designation"] == "ISO 15 608-2RS"
    assert d["heat-set insert M3"]["designation"] == "heat-set insert M3 x 5.7"
    assert "NEMA 17" in d["stepper motor NEMA 17 (or any 5 mm D-shaft)"]["designation"]
    # a dual-shaft motor: the knob (generator/kit/parts/input.py) is on its rear shaft
    assert "dual shaft, 5 mm D-shaft front and rear (24 mm front, 10 mm or more rear)" in \
        d["stepper motor NEMA 17 (or any 5 mm D-shaft)"]["designation"]
    # the tools: M3 socket heads take 2.5 mm, the M3 set screw 1.5 mm, the M4 mounting screws 3 mm; the
    # iron for the 23 inserts (12 in the ledge, 6 for the hub bolts, 4 in the load face, 1 in the clamp's boss); the wave generator's gauge is the gap the model leaves under the motor plate
    assert sorted(tool_keys(rows)) == [1.5, 2.5, 3.0]
    assert d["socket head cap screw M4 x 16"]["designation"] == "ISO 4762 M4 x 16"
    assert d["socket head cap screw M4 x 16"]["qty"] == 4 and "flange" in d["socket head cap screw M4 x 16"]["use"]
    assert "at most 5.7 mm into the hub" in d["heat-set insert M3"]["use"]
    assert "23 M3 heat-set inserts" in d["soldering iron"]["use"]
    # as many inserts to buy as the placements put in the kit (generator.kit.parts.hardware.fasteners)
    placed = [f for f in fasteners(model, 0.0) if "insert_" in f.model]
    assert d["heat-set insert M3"]["qty"] == len(placed) == 23
    wg, hk = model.placements["wave_generator"], model.housing
    gap = hk.plate_z - (wg.z if wg.flip else wg.z + model.wave_parts.height)
    assert gap == pytest.approx(4.0) and d["height gauge 4 mm"]["section"] == "tools"
    assert d["grease"]["section"] == "tools"
    # every quantity the kit's records give is in the BOM (the merge loses none): screws, inserts
    n_screws = sum(s.qty for s in hk.screws)
    # (and the torque arm's 4 into the output hub's load inserts, generator/kit/parts/measuring.py)
    arm = model.housing.load_bolts[0]
    # (and one M3 x 6 holding each of the four rollers on its peg, generator.kit.hardware_kinds.peg_retainer)
    rollers = len(model.wave_parts.centers)
    assert sum(r["qty"] for r in rows if r["item"].startswith("socket head cap screw")) == n_screws + arm + rollers
    assert n_screws == 12 + 6 + 4 + 4 and arm == 4 and rollers == 4
    assert d["socket head cap screw M3 x 6"]["qty"] == 4 and d["washer M3 (3.2 x 9 x 0.8)"]["qty"] == 4


def test_the_key_follows_printing_screw():
    """M2.5 screws: the housing kit's socket heads take a 2 mm key, the clamp's set screw 1.3 mm;
    the NEMA 17's M3 screws keep their 2.5 mm key; kit.mount_screw = M5 takes a 4 mm key."""
    model = model_of("printing.screw=M2.5", "kit.mount_screw=M5")
    rows = bom(model)
    check_rows(model, rows)
    assert sorted(tool_keys(rows)) == [1.3, 2.0, 2.5, 4.0]
    assert "ISO 4762 M3 x 8" in tool_keys(rows)[2.5] and "ISO 4029 M2.5" in tool_keys(rows)[1.3]


def test_key_sizes_fit_their_heads():
    """The catalogue's key sizes against the screws' own sizes (a second source for the table):
    a socket key's corners (s / cos 30 deg across) inside the head, a set screw's inside its thread,
    and both grow with the thread."""
    for name, sc in SCREWS.items():
        assert SOCKET_KEY[name] / 0.8660254 < sc.head_diameter - 1.0, name
        assert SET_SCREW_KEY[name] / 0.8660254 < sc.diameter, name
    for table in (SOCKET_KEY, SET_SCREW_KEY):
        sizes = [table[n] for n in sorted(table, key=lambda n: float(n[1:]))]
        assert sizes == sorted(sizes) and len(set(sizes)) == len(sizes)


@pytest.mark.slow
@pytest.mark.parametrize("sets", VARIANTS, ids=lambda s: ",".join(s))
def test_every_variant_bom(sets):
    model = model_of(*sets)
    check_rows(model, bom(model))


def test_the_hand_crank_lists_the_608_once():
    rows = bom(model_of("wave_generator.shaft=hex"))
    (r,) = by_item(rows)["ball bearing 608"]
    assert r["qty"] == 1 + 4 and r["use"].startswith("1: the input bearing") and "4: the wave generator's rollers" in r["use"]
    # no motor: no NEMA screws, no set screw, no electronics, no gauge; the crank is printed (no 5 mm key to buy)
    assert not any(r["section"] == "electronics" or r["item"].startswith(("set screw", "height gauge")) for r in rows)
    assert sorted(tool_keys(rows)) == [2.5, 3.0]
    assert "hex key 5 mm" not in by_item(rows)
    assert by_item(rows)["crank"][0]["section"] == "print" and by_item(rows)["knob"][0]["section"] == "print"


def test_the_paper_lists_its_m3_x_40_once():
    """With a 23 mm face width the paper's circular spline screws and hub screws are both M3 x 40: one row
    of 18 + 6 (the demo's cams had M3 x 25 twice before the output stage took two bearings and its hub
    screws grew; at the paper's own 20 mm they were both M3 x 35 until the hub screws took the spacer's
    foot into their grip)."""
    model = build_model(load_config(ROOT / "examples" / "paper.toml", ["flexspline.width=23"]))
    qty = {s.use: s.qty for s in model.housing.screws if s.item == "socket head cap screw M3 x 40"}
    assert sorted(qty.values()) == [6, 18]
    (r,) = by_item(bom(model))["socket head cap screw M3 x 40"]
    assert r["qty"] == 24 and all(f"{q}: {u}" in r["use"] for u, q in qty.items())
    assert "the cam's rim" in by_item(bom(model_of("wave_generator.type=cosine-cam")))["grease"][0]["use"]


def test_merged_sums_and_joins():
    rows = [{"section": "buy", "kind": "buy", "item": "nut", "qty": q, "designation": "ISO 4032 M3", "spec": "s",
             "use": u, "optional": False, "file": None, "mass_g": None} for q, u in ((2, "a"), (3, "b"), (4, "c"))]
    other = {**rows[0], "item": "washer", "designation": "ISO 7089 3"}
    out = merged([rows[0], other, rows[1], rows[2]])
    assert [r["item"] for r in out] == ["nut", "washer"]
    assert out[0]["qty"] == 9 and out[0]["use"] == "2: a; 3: b; 4: c" and out[1] == other
    assert rows[0]["qty"] == 2          # the input rows are left as they were


def test_csv_json_and_markdown_carry_the_same_rows(demo, capsys):
    model, rows = demo
    assert bom_from_csv(bom_csv(rows)) == rows == json.loads(bom_json(rows))
    # through the command line, as a maker runs it
    code, out_csv, err = run_cli(capsys, "bom", str(DEMO), "--format", "csv")
    assert code == 0 and not err
    code, out_json, _ = run_cli(capsys, "bom", str(DEMO), "--format", "json")
    assert bom_from_csv(out_csv) == json.loads(out_json)
    assert {r["section"] for r in json.loads(out_json)} == set(SECTIONS)
    md = bom_markdown(rows)
    for r in rows:
        assert f"| {r['item']}" in md and (r["kind"] == "print" or r["designation"] in md)
    code, table, _ = run_cli(capsys, "bom", str(DEMO))
    assert code == 0 and "electronics" in table and "ISO 4762 M3 x 30" in table and "(optional)" in table


def test_scad_writes_the_bom_into_the_output_folder(demo, tmp_path):
    model, _ = demo
    emit(model, tmp_path, notify=pytest.fail)
    manifest = json.loads((tmp_path / ".hdgear-manifest.json").read_text())
    assert set(layout.BOM_FILES) <= set(manifest["files"])
    files = bom_files(model)
    for name in layout.BOM_FILES:
        assert (tmp_path / name).read_text() == files[name]
    rows = json.loads((tmp_path / "bom.json").read_text())
    assert rows == bom_from_csv((tmp_path / "bom.csv").read_text()) == bom(model, masses=False)
    assert all("mass_g" not in r for r in rows)
    assert "## Tools and supplies" in (tmp_path / "bom.md").read_text()


@pytest.mark.parametrize("text, seconds", [
    ("1h 2m 3s", 3723), ("2d 0h 1m 5s", 2 * 86400 + 65), ("59s", 59), ("1d 2h 3m 4s", 93784),
    ("23m 8s", 1388), ("6h 53m 12s", 24792), ("0s", 0)])
def test_print_time_parser(text, seconds):
    assert print_seconds(text) == seconds
    assert format_seconds(seconds) == text


@pytest.mark.parametrize("text", ["", "1x", "2h 1d", "3m 4", "1:02:03", "h"])
def test_print_time_parser_refuses_what_it_cannot_read(text):
    with pytest.raises(ValueError):
        print_seconds(text)


def test_print_time_round_trip():
    """format_seconds then print_seconds is the identity (a second path through the units)."""
    rng = random.Random(17)
    for s in [0, 1, 59, 60, 3599, 3600, 86399, 86400] + [rng.randrange(0, 10 * 86400) for _ in range(500)]:
        text = format_seconds(s)
        assert print_seconds(text) == s
        d, rest = divmod(s, 86400)
        assert (f"{d}d " in text) == (d > 0) and text.endswith(f"{s % 60}s")


def _gcode(path: Path, grams: float, time: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"G1 X0\n; total filament used [g] = {grams}\n; estimated printing time (normal mode) = {time}\n")


def test_print_summary_sums_the_print_times(demo, tmp_path):
    model, rows = demo
    printed = [r for r in rows if r["kind"] == "print"]
    last = lambda text: text.strip().splitlines()[-1]   # noqa: E731
    # nothing sliced: "-"
    assert last(print_summary(model, tmp_path)).endswith("| - | - |")
    # two parts sliced, the bearing spacer (printed three times) one of them
    _gcode(tmp_path / layout.gcode_file("housing"), 100.0, "1d 2h 3m 4s")
    _gcode(tmp_path / layout.gcode_file("bearing_spacer"), 2.0, "5m 30s")
    total = 93784 + 3 * 330
    line = last(print_summary(model, tmp_path))
    assert f"| {format_seconds(total)} (2 of {len(printed)} parts sliced; the rest: -) |" in line
    assert f"| 106 (2 of {len(printed)} parts sliced; the rest: -) |" in line
    # all sliced: the sum, each part times its quantity
    rng = random.Random(3)
    want = grams = 0
    for r in printed:
        s = rng.randrange(60, 40000)
        g = rng.randrange(1, 300)
        want += s * r["qty"]
        grams += g * r["qty"]
        _gcode(tmp_path / layout.gcode_file(Path(r["file"]).stem), float(g), format_seconds(s))
    text = print_summary(model, tmp_path)
    assert last(text).endswith(f"| {grams} | {format_seconds(want)} |"), last(text)
    # each part's own row shows its G-code's grams and time; no STL yet: no solid mass, said as "-"
    body = [ln.split(" | ") for ln in text.splitlines() if ln.startswith("| ") and "print/" in ln]
    assert len(body) == len(printed) and all(c[-3] == "-" and c[-2] != "-" and c[-1] != "- |" for c in body)
    assert last(text).startswith("| **all** | | | | | | - |")


@pytest.mark.slow   # five models built: 4 s
def test_each_listed_wave_generator_has_its_clamps_rows():
    """kit.wave_generators (examples/demo_five.toml): each type's clamp is what its part file holds, so
    its own rows: a roller carrier's set screw M3 x 6 and its heat-set insert, a cam's or the
    dual-disk's M3 x 5 and its nut; the inserts' common row keeps the drive's 22 and the iron counts
    the carriers' two too, as many as the placements of all five types put in."""
    model = build_model(load_config(ROOT / "examples" / "demo_five.toml"))
    d = {r["item"]: r for r in bom(model)}
    for t, m in model.by_type().items():
        cl = m.housing.clamp
        assert d[f"set screw M3 x {cl.length} ({t})"]["designation"] == f"ISO 4029 M3 x {cl.length}"
        held = f"heat-set insert M3 ({t})" if cl.insert else f"hex nut M3 ({t})"
        assert d[held]["qty"] == 1, (t, held)
        assert (cl.insert is not None) == (m.wave_parts.kind == "rollers") and cl.engaged >= (4.5 if cl.insert else 2.4)
    assert "hex nut M3" not in d and d["heat-set insert M3"]["qty"] == 22
    clamp_inserts = sum(1 for m in model.by_type().values() for f in fasteners(m, 0.0) if f.name == "clamp_insert")
    assert clamp_inserts == 2 and f"{22 + clamp_inserts} M3 heat-set inserts" in d["soldering iron"]["use"]
