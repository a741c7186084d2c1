"""The output folder belongs to hdgear, and a failed run changes nothing (issue 9, part 2).

`hdgear scad` and `hdgear report` keep a manifest (.hdgear-manifest.json) of what they wrote;
they never overwrite a file they did not write, keep a file edited by hand (with a one-line
notice; --force moves the edit to NAME.edited.scad), and change the folder all or nothing.
Every check compares the files themselves, byte for byte and by modification time.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import generator.foundation.fileio as F
from generator.cli import main
from generator.config.reader import load_config
from generator.outputs.scad import emit, library_files, relocated, scad_parts
from generator.foundation.layout import FITS_FILE, flat_file, part_file, scad_file
from generator.kit.build import build_model

from openscad_util import needs_openscad, render
from cli_util import run_cli as run
from conftest import kill_mid_commit

ROOT = Path(__file__).resolve().parents[1]
DEMO = str(ROOT / "examples" / "demo.toml")
PAPER = str(ROOT / "examples" / "paper.toml")
EXPECTED = {*(scad_file(p) for p in scad_parts() if p != "crank"),   # the demo's d-shaft input: no hand crank
            "parts.mk", "gear_set_points.scad", "print/kit_fits.scad",
            *(f"lib/{f}" for f in library_files()), "bom.csv", "bom.json", "bom.md",
            # the bought parts' models for `hdgear placements`: the output bearings, the rollers, the motor and its two
            # shafts, the mounting screws, the rollers' screws and washers; every other fastener: the circular
            # spline's and the torque arm's (M3 x 30), the cup's hub bolts through the spacer's foot (M3 x 40), the motor's (M3 x 8), the
            # inserts, the clamp's insert and its set screw
            *(f"hardware/{f}.stl" for f in ("bearing_6806", "bearing_608", "nema17", "nema17_shaft", "nema17_rear_shaft",
                                            "screw_M4x16", "screw_M3x6", "washer_3.2x9x0.8", "screw_M3x30",
                                            "screw_M3x8", "screw_M3x40", "insert_M3", "clamp_insert_M3",
                                            "set_screw_M3x6"))}
#: A change that rewrites most files (the data, every part that shows the width, ...).
CHANGE = ["flexspline.width=12"]




def snapshot(folder: Path) -> dict:
    """Every file and folder below `folder`: bytes and modification time (ns), or 'dir'."""
    snap = {}
    for p in sorted(folder.rglob("*")):
        rel = p.relative_to(folder).as_posix()
        snap[rel] = "dir" if p.is_dir() else (p.read_bytes(), p.stat().st_mtime_ns)
    return snap


@pytest.fixture(scope="module")
def demo_models():
    gs = load_config(DEMO)
    command = f"hdgear scad {DEMO} --out OUT"
    return build_model(gs, command), build_model(load_config(DEMO, CHANGE), command)


@pytest.fixture
def out(tmp_path, demo_models):
    """A folder hdgear wrote (the demo), with files a user and make added beside."""
    folder = tmp_path / "demo"
    emit(demo_models[0], folder, notify=pytest.fail)
    (folder / part_file("circular_spline", "stl")).write_bytes(b"solid x\nendsolid x\n")   # make's, not hdgear's
    (folder / ".stamp").write_bytes(b"")
    return folder


def scad(capsys, folder, *extra):
    return run(capsys, "scad", DEMO, "--out", str(folder), *extra)


def one_line(code, err):
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and lines[0].startswith("hdgear: error: "), (code, err)
    assert "Traceback" not in err
    return lines[0]


# --- the manifest --------------------------------------------------------------------------------
def test_manifest_lists_every_written_file_with_its_hash(out):
    m = json.loads((out / F.MANIFEST).read_text(encoding="utf-8"))
    assert m["format"] == 1 and set(m["files"]) == EXPECTED
    for rel, entry in m["files"].items():
        assert entry["by"] == "scad"
        assert entry["hash"] == "sha256:" + hashlib.sha256((out / rel).read_bytes()).hexdigest()
    assert not [p for p in out.iterdir() if p.name.startswith(F.STAGING_PREFIX)]


def test_unchanged_files_are_not_rewritten(out, demo_models, tmp_path):
    """make relies on it: an STL is rendered again only when its own inputs changed."""
    before = snapshot(out)
    emit(demo_models[0], out, notify=pytest.fail)
    after = snapshot(out)
    assert {k: v for k, v in after.items() if k != F.MANIFEST} == {k: v for k, v in before.items() if k != F.MANIFEST}
    emit(demo_models[1], out, notify=pytest.fail)
    changed = {k for k, v in snapshot(out).items() if before.get(k) != v} - {F.MANIFEST}
    assert {scad_file("flexspline"), scad_file("circular_spline")} <= changed
    assert not any(k.startswith("lib/") for k in changed) and changed < EXPECTED
    assert (out / part_file("circular_spline", "stl")).read_bytes() == b"solid x\nendsolid x\n"


# --- folders it did not write ---------------------------------------------------------------------
def test_refuses_the_hand_written_library(capsys, tmp_path, monkeypatch):
    """`--out scad` inside the project used to overwrite the library (here: a copy of it)."""
    shutil.copytree(ROOT / "scad", tmp_path / "scad")
    monkeypatch.chdir(tmp_path)
    before = snapshot(tmp_path)
    line = one_line(*scad(capsys, "scad")[::2])
    assert "'scad' is not empty" in line and F.MANIFEST in line
    assert snapshot(tmp_path) == before


def test_refuses_another_sets_library_copies(capsys, out):
    """`--out out/demo/lib` used to destroy the demo's lib/ copies."""
    before = snapshot(out)
    line = one_line(*scad(capsys, out / "lib")[::2])
    assert "inside" in line and str(out) in line
    assert snapshot(out) == before
    # also where lib/ is empty or gone: it is still where the demo's files go
    shutil.rmtree(out / "lib")
    line = one_line(*scad(capsys, out / "lib")[::2])
    assert "inside" in line and not (out / "lib").exists()


def test_refuses_the_current_folder_by_an_empty_name(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    line = one_line(*run(capsys, "scad", DEMO, "--out", "")[::2])
    assert "--out: empty" in line and list(tmp_path.iterdir()) == []
    line = one_line(*run(capsys, "report", PAPER, "--out", "", "--phases", "2")[::2])
    assert "--out: empty" in line and list(tmp_path.iterdir()) == []


def test_refuses_a_folder_with_files_of_someone_else(capsys, tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("my notes\n")
    before = snapshot(tmp_path)
    line = one_line(*scad(capsys, folder)[::2])
    assert "notes.txt" in line and "not empty" in line
    assert snapshot(tmp_path) == before


def test_a_folder_of_an_older_hdgear_is_refused_with_the_way_out(capsys, out):
    (out / F.MANIFEST).unlink()                      # as an hdgear from before the manifest left it
    before = snapshot(out)
    line = one_line(*scad(capsys, out)[::2])
    assert "from before its manifest" in line and "make clean" in line
    assert snapshot(out) == before


def test_an_empty_folder_is_taken(capsys, tmp_path):
    (tmp_path / "empty").mkdir()
    code, _, err = scad(capsys, tmp_path / "empty")
    assert code == 0 and err == "" and (tmp_path / "empty" / F.MANIFEST).exists()


def test_an_unreadable_manifest_stops_the_run(capsys, out):
    (out / F.MANIFEST).write_bytes(b"\xff\xfe not json")
    before = snapshot(out)
    line = one_line(*scad(capsys, out)[::2])
    assert F.MANIFEST in line and "not a manifest hdgear can read" in line
    assert snapshot(out) == before


# --- hand edits ------------------------------------------------------------------------------------
def _edit(path: Path, old: str, new: str) -> bytes:
    """The file with its first line `old` (a whole line: "width = " is also the end of "rim_width = ") set to `new`."""
    text = path.read_text(encoding="utf-8")
    assert f"\n{old}" in text
    path.write_text(text.replace(f"\n{old}", f"\n{new}", 1), encoding="utf-8")
    return path.read_bytes()


def _width_line(path: Path) -> str:
    return next(ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.startswith("width = "))


def test_a_hand_edit_is_kept_with_a_notice_and_force_moves_it_aside(capsys, out):
    cs = out / scad_file("circular_spline")
    old_width = _width_line(cs)
    edited = _edit(cs, old_width, "width = 15;")
    # a TOML change: everything else follows it; the edited file stays, with one line saying so
    code, _, err = scad(capsys, out, "--set", CHANGE[0])
    assert code == 0 and cs.read_bytes() == edited
    assert _width_line(out / scad_file("flexspline")).startswith("width = 12;")
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"hdgear: notice: {cs}: edited by hand")
    assert "--force" in lines[0] and "circular_spline.edited.scad" in lines[0]
    # again: still kept, still said
    code, _, err = scad(capsys, out, "--set", CHANGE[0])
    assert code == 0 and cs.read_bytes() == edited and "edited by hand" in err
    # --force: regenerated, and the edit is where the line says
    code, _, err = scad(capsys, out, "--set", CHANGE[0], "--force")
    backup = cs.with_name("circular_spline.edited.scad")
    assert code == 0 and backup.read_bytes() == edited
    assert _width_line(cs).startswith("width = 12;")
    assert f"your version is now {backup}" in err and len(err.strip().splitlines()) == 1
    # the backup is the user's now: never touched again; a second forced edit gets its own name
    _edit(cs, "width = 12;", "width = 16;")
    code, _, err = scad(capsys, out, "--force")
    assert code == 0 and backup.read_bytes() == edited
    assert "width = 16;" in cs.with_name("circular_spline.edited-2.scad").read_text()
    m = json.loads((out / F.MANIFEST).read_text())
    assert not [f for f in m["files"] if "edited" in f]


def test_a_garbage_file_in_the_folder_is_no_traceback(capsys, out):
    """Bytes that are not UTF-8 where a generated file was used to raise UnicodeDecodeError."""
    garbage = b"\xff\xfe\x00\x81 not a scad file"
    (out / scad_file("spacer")).write_bytes(garbage)     # hdgear's file, overwritten by someone
    code, _, err = scad(capsys, out, "--set", CHANGE[0])
    assert code == 0 and "spacer.scad: edited by hand" in err and "Traceback" not in err
    assert (out / scad_file("spacer")).read_bytes() == garbage


def test_customizer_parameter_sets_survive_regeneration(capsys, out):
    sets = {"parameterSets": {"long": {"length": "80"}}, "fileFormatVersion": "1"}
    (out / part_file("spacer", "json")).write_text(json.dumps(sets, indent=4))
    before = (out / part_file("spacer", "json")).read_bytes(), (out / part_file("spacer", "json")).stat().st_mtime_ns
    for extra in (["--set", CHANGE[0]], ["--force"], []):
        code, _, err = scad(capsys, out, *extra)
        assert code == 0 and err == ""
        assert ((out / part_file("spacer", "json")).read_bytes(), (out / part_file("spacer", "json")).stat().st_mtime_ns) == before


def test_files_no_longer_generated_are_removed_unless_edited(capsys, out):
    m = json.loads((out / F.MANIFEST).read_text())
    for name, text in (("old_part.scad", b"// made by an older hdgear\n"), ("old_edited.scad", b"// mine now\n")):
        (out / name).write_bytes(text)
        m["files"][name] = {"hash": F.content_hash(b"// made by an older hdgear\n"), "by": "scad"}
    (out / F.MANIFEST).write_text(json.dumps(m))
    code, _, err = scad(capsys, out)
    assert code == 0 and not (out / "old_part.scad").exists()
    assert (out / "old_edited.scad").read_bytes() == b"// mine now\n"
    assert "old_edited.scad: no longer generated, and edited by hand: kept" in err
    assert {"old_part.scad", "old_edited.scad"}.isdisjoint(json.loads((out / F.MANIFEST).read_text())["files"])


# --- a folder of the flat layout (every part's .scad at the top, before print/ and assembled/) ----------
def flat_folder(folder: Path, model) -> None:
    """What the hdgear before print/ and assembled/ wrote: every part's .scad at the top, its
    use/include lines (lib/..., gear_set_points.scad, flexspline.scad) relative to the top, and
    its manifest. Made from today's files by the inverse move."""
    emit(model, folder, notify=pytest.fail)
    names = scad_parts(model.gear_set)
    back = {scad_file(p): flat_file(p) for p in names}
    back[FITS_FILE] = flat_file("kit_fits")    # included by the parts, so beside them (scad.emit moves it along)
    moved = {**back, **{rel: rel for rel in EXPECTED if rel not in back}}
    m = json.loads((folder / F.MANIFEST).read_text())
    for new, old in back.items():
        text = relocated((folder / new).read_bytes(), old_rel=new, new_rel=old, moved=moved)
        (folder / old).write_bytes(text)
        (folder / new).unlink()
        del m["files"][new]
        m["files"][old] = {"hash": F.content_hash(text), "by": "scad"}
    for d in ("print", "assembled"):
        (folder / d).rmdir()
    (folder / F.MANIFEST).write_text(json.dumps(m))


@pytest.fixture
def flat(tmp_path, demo_models):
    """A flat-layout demo folder with a hand edit, Customizer sets and an STL make rendered there."""
    folder = tmp_path / "flat"
    flat_folder(folder, demo_models[0])
    _edit(folder / "circular_spline.scad", _width_line(folder / "circular_spline.scad"), "width = 15;")
    (folder / "spacer.json").write_text('{"parameterSets": {"long": {"outside": "12"}}, "fileFormatVersion": "1"}')
    (folder / "spacer.stl").write_bytes(b"solid x\nendsolid x\n")   # make's: the Makefile removes it
    return folder


@needs_openscad
def test_the_flat_folder_is_what_the_flat_layout_rendered(tmp_path, flat):
    """The fabricated flat folder is a working one: its edited part renders where it is."""
    render(flat / "circular_spline.scad", tmp_path / "cs.stl")


def test_a_flat_layout_folder_moves_into_print_and_assembled_keeping_the_edit(capsys, flat, tmp_path):
    edited = (flat / "circular_spline.scad").read_bytes()
    sets = (flat / "spacer.json").read_bytes()
    code, _, err = scad(capsys, flat)
    assert code == 0, err
    cs = flat / scad_file("circular_spline")
    lines = err.strip().splitlines()
    assert lines == [
        f"hdgear: notice: {flat / 'circular_spline.scad'}: edited by hand, in the folder's earlier layout: moved to "
        f"{cs} (its use/include lines now point from there) and kept as it is, not regenerated; "
        f"`hdgear scad {DEMO} --out {flat} --force` regenerates it and keeps your version as circular_spline.edited.scad",
        f"hdgear: notice: {flat / 'spacer.json'}: moved to {flat / part_file('spacer', 'json')}, beside the part it "
        f"belongs to"], lines
    # the edit moved with only its use/include lines changed, to the same files seen from print/
    old, new = edited.decode().splitlines(), cs.read_text().splitlines()
    changed = [(a, b) for a, b in zip(old, new) if a != b]
    assert len(old) == len(new) and _width_line(cs) == "width = 15;"
    assert changed == [("include <gear_set_points.scad>  // the gear set's numbers, computed by hdgear",
                        "include <../gear_set_points.scad>  // the gear set's numbers, computed by hdgear"),
                       ("use <lib/circular_spline.scad>", "use <../lib/circular_spline.scad>")]
    assert (flat / part_file("spacer", "json")).read_bytes() == sets and not (flat / "spacer.json").exists()
    # nothing of the flat layout's .scad is left at the top; the manifest lists the new places only
    top = sorted(p.name for p in flat.iterdir() if p.is_file() and not p.name.startswith("."))
    assert top == ["bom.csv", "bom.json", "bom.md", "gear_set_points.scad", "parts.mk", "spacer.stl"]
    assert set(json.loads((flat / F.MANIFEST).read_text())["files"]) == EXPECTED
    # the moved edit is an edit like any other: kept on the next run, with the usual line
    code, _, err = scad(capsys, flat)
    assert code == 0 and cs.read_bytes() != edited and _width_line(cs).startswith("width = 15;")
    assert err.strip().splitlines() == [ln for ln in err.strip().splitlines() if "edited by hand, so kept" in ln]
    assert len(err.strip().splitlines()) == 1 and str(cs) in err


@needs_openscad
def test_the_moved_edit_renders_from_print(capsys, flat, tmp_path):
    """What the user gets: OpenSCAD renders the moved file with the user's width."""
    import trimesh
    assert scad(capsys, flat)[0] == 0
    render(flat / scad_file("circular_spline"), tmp_path / "cs.stl")
    assert trimesh.load(tmp_path / "cs.stl").extents[2] == pytest.approx(15, abs=1e-3)


def test_a_moved_edit_that_uses_a_file_no_longer_written_says_so(capsys, flat):
    """The flat layout's flexspline.scad read the output flange (`use <output_flange.scad>`), which
    is gone: the moved edit keeps the line (it is the user's), and one more line says what to do."""
    fs = flat / "flexspline.scad"
    fs.write_bytes(fs.read_bytes() + b"use <output_flange.scad>   // hdgear_output_flange_bolts()\n")
    code, _, err = scad(capsys, flat)
    lines = err.strip().splitlines()
    assert code == 0 and len(lines) == 4, lines     # circular_spline and flexspline moved, spacer.json, this
    assert lines[-1] == (f"hdgear: notice: {flat / scad_file('flexspline')}: your edit's `use <output_flange.scad>` names a file that is not in the folder (the kit's output "
                         f"hub replaced the output flange), so OpenSCAD will not find it; take that line and what "
                         f"uses it out, or start again from a fresh file with --force")
    assert b"\nuse <output_flange.scad>" in (flat / scad_file("flexspline")).read_bytes()


def test_a_flat_layout_folder_with_force_keeps_the_edit_as_edited_scad(capsys, flat):
    edited = (flat / "circular_spline.scad").read_bytes()
    code, _, err = scad(capsys, flat, "--force")
    cs = flat / scad_file("circular_spline")
    backup = cs.with_name("circular_spline.edited.scad")
    assert code == 0 and f"your version is now {backup}, and the file is regenerated as {cs}" in err
    assert _width_line(cs) != _width_line(backup) == "width = 15;"
    assert b"use <../lib/circular_spline.scad>" in backup.read_bytes() and backup.read_bytes() != edited
    assert not (flat / "circular_spline.scad").exists()
    assert "print/circular_spline.edited.scad" not in json.loads((flat / F.MANIFEST).read_text())["files"]


def test_a_flat_layout_folder_with_a_file_in_the_way_changes_nothing(capsys, flat):
    (flat / "print").mkdir()
    (flat / scad_file("circular_spline")).write_text("// mine\n")
    before = snapshot(flat)
    line = one_line(*scad(capsys, flat)[::2])
    assert f"{flat / scad_file('circular_spline')}: hdgear did not write this file" in line
    assert snapshot(flat) == before


@pytest.mark.parametrize("fail_at", [2, 13])
def test_a_failure_while_upgrading_puts_the_flat_folder_back(capsys, flat, monkeypatch, fail_at):
    before = snapshot(flat)
    real, moves = os.replace, []

    def flaky(src, dst, *a, **k):
        if F.STAGING_PREFIX in str(src) and f"{os.sep}new{os.sep}" in str(src):
            moves.append(dst)
            if len(moves) == fail_at:
                raise OSError(errno.ENOSPC, "No space left on device", str(dst))
        return real(src, dst, *a, **k)

    monkeypatch.setattr(F.os, "replace", flaky)
    code, _, err = scad(capsys, flat)
    monkeypatch.undo()
    assert code == 2 and "No space left on device" in err and len(moves) == fail_at
    assert {k: v if v == "dir" else v[0] for k, v in snapshot(flat).items()} == \
           {k: v if v == "dir" else v[0] for k, v in before.items()}


# --- all or nothing ------------------------------------------------------------------------------------
def _foreign_spacer(out):
    m = json.loads((out / F.MANIFEST).read_text())
    del m["files"][scad_file("spacer")]                # hdgear never wrote this spacer.scad
    (out / F.MANIFEST).write_text(json.dumps(m))
    (out / scad_file("spacer")).write_bytes(b"\x00\xff garbage \x81")
    return "spacer.scad: hdgear did not write this file"


def _lib_is_a_file(out):
    shutil.rmtree(out / "lib")
    (out / "lib").write_bytes(b"a plain file\n")
    return "lib: a file hdgear did not write is in the way"


def _spacer_is_a_folder(out):
    (out / scad_file("spacer")).unlink()
    (out / scad_file("spacer")).mkdir()
    (out / scad_file("spacer") / "inside.txt").write_text("x")
    return "spacer.scad: a folder is in the way"


@pytest.mark.parametrize("spoil", [_foreign_spacer, _lib_is_a_file, _spacer_is_a_folder])
def test_something_in_the_way_changes_nothing(capsys, out, spoil):
    needle = spoil(out)
    before = snapshot(out)
    line = one_line(*scad(capsys, out, "--set", CHANGE[0])[::2])
    assert needle in line
    assert snapshot(out) == before      # today 6 to 8 files were rewritten before the error


def test_a_full_disk_while_staging_changes_nothing(capsys, out, monkeypatch):
    before = snapshot(out)
    real_open, calls = open, []

    def full(path, mode="r", *a, **k):
        if "w" in mode and F.STAGING_PREFIX in str(path):
            calls.append(path)
            if len(calls) == 5:
                raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real_open(path, mode, *a, **k)

    monkeypatch.setattr(F, "open", full, raising=False)
    line = one_line(*scad(capsys, out, "--set", CHANGE[0])[::2])
    target = Path(calls[-1]).relative_to(next(Path(calls[-1]).parents[i] for i in range(5)
                                               if Path(calls[-1]).parents[i].name == "new"))
    assert f"{out / target}: cannot write (No space left on device)" in line and F.STAGING_PREFIX not in line
    assert snapshot(out) == before


@pytest.mark.parametrize("fail_at", ["first", "third", "manifest"])
def test_a_failure_while_moving_into_place_is_rolled_back(capsys, out, monkeypatch, fail_at):
    before = snapshot(out)
    real, moves = os.replace, []

    def flaky(src, dst, *a, **k):
        if F.STAGING_PREFIX in str(src) and (f"{os.sep}new{os.sep}" in str(src) or Path(src).name == "manifest"):
            moves.append(Path(dst).name)
            if (fail_at == "first" and len(moves) == 1 or fail_at == "third" and len(moves) == 3
                    or fail_at == "manifest" and Path(dst).name == F.MANIFEST):
                raise OSError(errno.ENOSPC, "No space left on device", str(dst))
        return real(src, dst, *a, **k)

    monkeypatch.setattr(F.os, "replace", flaky)
    code, _, err = scad(capsys, out, "--set", CHANGE[0])
    monkeypatch.undo()
    assert code == 2 and "No space left on device" in err
    assert len(moves) == {"first": 1, "third": 3}.get(fail_at, len(moves))
    if fail_at == "manifest":
        assert len(moves) >= 4 and moves[-1] == F.MANIFEST   # every file was in place already
    # the same bytes everywhere (a replaced file is put back as it was), nothing added
    assert {k: v if v == "dir" else v[0] for k, v in snapshot(out).items()} == \
           {k: v if v == "dir" else v[0] for k, v in before.items()}


@pytest.mark.slow
def test_a_run_killed_mid_commit_is_rolled_back_by_the_next(tmp_path, out):
    """SIGKILL between two renames: the next run finds the journal and puts the old files back."""
    before = snapshot(out)
    kill_mid_commit(out, DEMO, CHANGE, kill_at=4)
    mixed = snapshot(out)
    stale = [k for k in mixed if k.startswith(F.STAGING_PREFIX) and "/" not in k]
    assert len(stale) == 1                                             # killed inside its commit
    changed = [k for k in before if before[k] != "dir" and mixed.get(k, ("",))[0] != before[k][0]]
    assert changed                                                     # some files were already new
    (out / "print" / ".spacer.scad.abcd1234.tmp").write_bytes(b"half a file")   # write_atomic's, killed
    (out / ".notes.abcd1234.tmp").write_bytes(b"not ours")
    with F.OutputFolder(out, owner="scad"):                            # the next run, at its start
        pass
    now = snapshot(out)
    assert not (out / "print" / ".spacer.scad.abcd1234.tmp").exists() and (out / ".notes.abcd1234.tmp").exists()
    del now[".notes.abcd1234.tmp"]
    assert {k: v if v == "dir" else v[0] for k, v in now.items()} == \
           {k: v if v == "dir" else v[0] for k, v in before.items()}


@pytest.mark.slow
def test_concurrent_runs_leave_a_consistent_folder(out):
    hdgear = Path(sys.executable).with_name("hdgear")
    runs = [subprocess.Popen([str(hdgear), "scad", DEMO, "--out", str(out), "--set", f"flexspline.width={w}"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True) for w in (12, 14)]
    errs = [p.communicate(timeout=300)[1] for p in runs]
    # the run that waits for the other's lock says so, in one line (issue 19): nothing else is said
    waiting = f"hdgear: notice: {out}: another hdgear run is writing this folder; waiting"
    assert [p.returncode for p in runs] == [0, 0], errs
    assert all(e == "" or (e.startswith(waiting) and e.count("\n") == 1) for e in errs), errs
    m = json.loads((out / F.MANIFEST).read_text())["files"]
    for rel, entry in m.items():
        assert F.content_hash((out / rel).read_bytes()) == entry["hash"], rel
    assert _width_line(out / scad_file("flexspline")).split(";")[0] in ("width = 12", "width = 14")


@pytest.mark.skipif(os.geteuid() != 0 or not shutil.which("mount"), reason="a real full disk needs a tmpfs (root)")
@pytest.mark.slow
def test_a_really_full_disk_changes_nothing(capsys, tmp_path, demo_models):
    disk = tmp_path / "disk"
    disk.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(disk)], capture_output=True).returncode:
        pytest.skip("cannot mount a tmpfs here")
    try:
        folder = disk / "demo"
        emit(demo_models[0], folder, notify=pytest.fail)
        before = snapshot(folder)
        free = shutil.disk_usage(disk).free
        (disk / "fill").write_bytes(b"\0" * max(0, free - 30 * 1024))   # 30 kB left: less than one run needs
        line = one_line(*scad(capsys, folder, "--set", CHANGE[0])[::2])
        assert "No space left on device" in line and str(folder) in line and F.STAGING_PREFIX not in line
        assert snapshot(folder) == before
        # a report: the error names the file, and the folder it made is gone again
        line = one_line(*run(capsys, "report", PAPER, "--out", str(disk / "rep"), "--phases", "2")[::2])
        assert f"{disk / 'rep'}/" in line and "No space left" in line and not (disk / "rep").exists()
    finally:
        subprocess.run(["umount", str(disk)], check=False)


# --- the report's folder ------------------------------------------------------------------------------
@pytest.mark.slow
def test_a_failing_report_leaves_no_empty_folder(capsys, tmp_path):
    r = tmp_path / "a" / "r"
    code, _, err = run(capsys, "report", PAPER, "--out", str(r), "--phases", "2",
                       "--set", "circular_spline.profile_shift=4")
    assert code == 2 and "do not mesh" in err and not (tmp_path / "a").exists()


@pytest.mark.slow
def test_a_failing_report_keeps_the_last_one(capsys, tmp_path):
    r = tmp_path / "r"
    assert run(capsys, "report", PAPER, "--out", str(r), "--phases", "2", "--no-ratings")[0] == 0
    before = snapshot(r)
    assert {"report.md", "report.html", "mesh.png", F.MANIFEST} <= set(before)
    code, _, _ = run(capsys, "report", PAPER, "--out", str(r), "--phases", "2", "--set", "circular_spline.profile_shift=4")
    assert code == 2 and snapshot(r) == before


@pytest.mark.slow
def test_report_disk_full_names_the_file(capsys, tmp_path, monkeypatch):
    import generator.outputs.report as R

    def full(gs, path, *a, **k):
        raise OSError(errno.ENOSPC, "No space left on device", str(path))   # as write_atomic raises it

    monkeypatch.setattr(R, "mesh_picture", full)
    r = tmp_path / "r"
    line = one_line(*run(capsys, "report", PAPER, "--out", str(r), "--phases", "2")[::2])
    assert line == f"hdgear: error: {r / 'mesh.png'}: cannot write (No space left on device)"
    assert not r.exists()


def test_report_refuses_a_folder_it_did_not_write(capsys, tmp_path):
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "report.md").write_text("my own report\n")
    line = one_line(*run(capsys, "report", PAPER, "--out", str(tmp_path / "r"), "--phases", "2")[::2])
    assert "not empty" in line and (tmp_path / "r" / "report.md").read_text() == "my own report\n"


@pytest.mark.slow
def test_report_and_scad_share_a_folder(capsys, out):
    assert run(capsys, "report", DEMO, "--out", str(out), "--phases", "2", "--no-ratings")[0] == 0
    m = json.loads((out / F.MANIFEST).read_text())["files"]
    assert m["report.md"]["by"] == "report" and m[scad_file("spacer")]["by"] == "scad"
    code, _, err = scad(capsys, out, "--set", CHANGE[0])      # scad leaves the report's files alone
    assert code == 0 and err == "" and (out / "report.md").exists()
    assert "report.md" in json.loads((out / F.MANIFEST).read_text())["files"]


# --- make PARAMS=name: OpenSCAD's own parameter sets, in a real render -------------------------------------
@needs_openscad
def test_make_applies_a_customizer_parameter_set(tmp_path):
    import trimesh
    out = tmp_path / "demo"
    env = {**os.environ, "MAKEFLAGS": ""}

    def make(*args):
        return subprocess.run(["make", "--no-print-directory", f"OUT={out}", *args], cwd=ROOT, env=env,
                              capture_output=True, text=True, timeout=600)

    stl = out / part_file("spacer", "stl")
    r = make(str(stl))
    assert r.returncode == 0, r.stderr
    default = float(next(ln for ln in (out / scad_file("spacer")).read_text().splitlines()
                         if ln.startswith("foot_outside = ")).split("=")[1].split(";")[0])
    assert trimesh.load(stl).extents[0] == pytest.approx(default, abs=0.02)
    # the file OpenSCAD 2021.01's Customizer saves beside spacer.scad (the foot's outside diameter is free
    # within its slider; the length is held by an assert to what the cup and the wave generator need)
    (out / part_file("spacer", "json")).write_text(json.dumps(
        {"parameterSets": {"wide spacer": {"foot_outside": "33"}}, "fileFormatVersion": "1"}, indent=4))
    r = make("PARAMS=wide spacer", str(stl))
    assert r.returncode == 0, r.stderr
    assert default != 33 and trimesh.load(stl).extents[0] == pytest.approx(33, abs=0.02)
    assert "spacer.stl" not in make("PARAMS=wide spacer", str(stl)).stdout       # up to date
    r = make("PARAMS=wde", str(stl))                                             # a typo: one line
    assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1
    assert "PARAMS=wde: no parameter set of that name" in r.stderr and "wide spacer" in r.stderr
    r = make(str(stl))                                                           # back to the defaults
    assert r.returncode == 0 and trimesh.load(stl).extents[0] == pytest.approx(default, abs=0.02)
    # a regeneration (the TOML changed) keeps the parameter set file
    saved = (out / part_file("spacer", "json")).read_bytes()
    r = make(f"CONFIG={DEMO}", "scad", "-W", DEMO)
    assert r.returncode == 0, r.stderr
    assert (out / part_file("spacer", "json")).read_bytes() == saved
