"""A careless or malicious user against the output folder, the generated files and make (issue 19).

Items 1-8 and the file items of 13: nothing outside the output folder is removed or written, a
hand edit survives a crash, make removes only what it made and keeps a folder's recipe, and no
value typed by a user reaches a generated file or a shell line as code. Each test is the issue's
reproducer; every check looks at the files themselves.
"""

from __future__ import annotations

import re

import errno
import fcntl
import hashlib
import io
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

import generator.foundation.fileio as F
from generator.config.reader import load_config
from generator.foundation.layout import scad_file
from generator.kit.build import build_model
from generator.outputs.scad import emit

from cli_util import run_cli as run
from conftest import kill_mid_commit

ROOT = Path(__file__).resolve().parents[1]
DEMO = str(ROOT / "examples" / "demo.toml")
PAPER = str(ROOT / "examples" / "paper.toml")


def snapshot(folder: Path) -> dict:
    """Every file, link and folder below `folder` (links not followed): bytes, link target or 'dir'."""
    snap = {}
    for p in sorted(folder.rglob("*")):
        rel = p.relative_to(folder).as_posix()
        snap[rel] = ("link", os.readlink(p)) if p.is_symlink() else "dir" if p.is_dir() else p.read_bytes()
    return snap


def one_line(code, err):
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and lines[0].startswith("hdgear: error: "), (code, err)
    assert "Traceback" not in err
    return lines[0]


@pytest.fixture(scope="module")
def demo_model():
    return build_model(load_config(DEMO), f"hdgear scad {DEMO} --out OUT")


@pytest.fixture
def out(tmp_path, demo_model):
    folder = tmp_path / "o"
    emit(demo_model, folder, notify=pytest.fail)
    return folder


def _sha(data: bytes) -> str:
    return "sha256:" + hashlib.sha256(data).hexdigest()


def _add_to_manifest(folder: Path, rel: str, data: bytes) -> None:
    m = json.loads((folder / F.MANIFEST).read_text())
    m["files"][rel] = {"hash": _sha(data), "by": "scad"}
    (folder / F.MANIFEST).write_text(json.dumps(m))


# --- 1. a manifest entry through a symlinked folder -------------------------------------------------
def test_a_manifest_entry_through_a_linked_folder_removes_nothing_outside(capsys, tmp_path, out):
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "keep.txt").write_bytes(b"precious\n")
    (out / "evil").symlink_to(victim)
    _add_to_manifest(out, "evil/keep.txt", b"precious\n")     # its true hash: "ours, unchanged"
    before = snapshot(out)
    line = one_line(*run(capsys, "scad", PAPER, "--out", str(out))[::2])
    assert "evil" in line and "link" in line
    assert (victim / "keep.txt").read_bytes() == b"precious\n"
    assert snapshot(out) == before


def test_confined_refuses_every_way_out(tmp_path):
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "sub").mkdir()
    (tmp_path / "d" / "link").symlink_to(tmp_path)
    (tmp_path / "d" / "file").write_text("x")
    for rel in ("../x", "/etc/passwd", "", ".", "a//b", "sub/../../x", "./a", "link/x", "link", "file/x",
                "a\0b", 3, None):
        with pytest.raises(F.OutputError):
            F.confined(tmp_path / "d", rel)
    assert F.confined(tmp_path / "d", "sub/new/file.scad") == tmp_path / "d" / "sub" / "new" / "file.scad"


# --- 2. a staging journal: confined, and only in a folder hdgear owns --------------------------------
def _journal(folder: Path, ops) -> Path:
    stage = folder / f"{F.STAGING_PREFIX}1-x"
    stage.mkdir()
    (stage / "manifest").write_text("{}")
    (stage / "journal.json").write_text(json.dumps(ops))
    return stage


def test_a_journal_naming_a_file_outside_is_refused_and_nothing_removed(capsys, tmp_path, out):
    (tmp_path / "outside.txt").write_text("mine\n")
    _journal(out, [{"rel": "../outside.txt", "action": "create", "made": []}])
    before = snapshot(out)
    line = one_line(*run(capsys, "scad", DEMO, "--out", str(out))[::2])
    assert "journal.json" in line and "../outside.txt" in line
    assert (tmp_path / "outside.txt").read_text() == "mine\n" and snapshot(out) == before


def test_a_journal_in_a_folder_hdgear_does_not_own_rolls_nothing_back(capsys, tmp_path):
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "mine.txt").write_text("mine\n")
    _journal(foreign, [{"rel": "mine.txt", "action": "create", "made": [], "put": _sha(b"mine\n")}])
    before = snapshot(foreign)
    line = one_line(*run(capsys, "scad", DEMO, "--out", str(foreign))[::2])
    assert F.MANIFEST in line
    assert snapshot(foreign) == before


# --- 3. an edited manifest: one line, no traceback, nothing removed ---------------------------------
@pytest.mark.parametrize("entry", ["../x.txt", "ABSOLUTE", "print/../../x.txt"])
def test_a_manifest_naming_a_file_outside_is_one_line(capsys, tmp_path, out, entry):
    outside = tmp_path / "x.txt"
    outside.write_bytes(b"x\n")
    _add_to_manifest(out, str(outside) if entry == "ABSOLUTE" else entry, b"x\n")
    before = snapshot(out)
    line = one_line(*run(capsys, "scad", DEMO, "--out", str(out))[::2])
    assert F.MANIFEST in line and "not a file inside the folder" in line
    assert outside.read_bytes() == b"x\n" and snapshot(out) == before


# --- 4. a hand edit made after a crash (or during a commit) is kept ----------------------------------
def test_a_hand_edit_after_a_crash_is_kept_and_named(capsys, out):
    before = {rel: (out / rel).read_bytes() for rel in json.loads((out / F.MANIFEST).read_text())["files"]}
    kill_mid_commit(out, PAPER, command="hdgear scad")
    replaced = [rel for rel, data in before.items() if (out / rel).read_bytes() != data]
    assert replaced                                   # the killed run had replaced some files already
    rel = replaced[-1]
    edited = (out / rel).read_bytes() + b"// my edit after the crash\n"
    (out / rel).write_bytes(edited)
    code, _, err = run(capsys, "scad", PAPER, "--out", str(out))
    assert code == 0 and "Traceback" not in err
    assert (out / rel).read_bytes() == edited          # today: silently lost, in 7 of 7 trials
    assert str(out / rel) in err and "kept" in err
    # the other files the killed run replaced are the paper set's now, as if it never ran
    for other in replaced[:-1]:
        assert json.loads((out / F.MANIFEST).read_text())["files"][other]["hash"] == _sha((out / other).read_bytes())


def test_an_edit_saved_during_the_commit_is_kept(capsys, out, monkeypatch):
    spacer = out / scad_file("spacer")
    real = os.link

    def link(src, dst, *a, **k):                      # the user saves while hdgear commits
        if Path(src) == spacer:
            spacer.write_bytes(spacer.read_bytes() + b"// saved during the commit\n")
        return real(src, dst, *a, **k)
    monkeypatch.setattr(F.os, "link", link)
    code, _, err = run(capsys, "scad", DEMO, "--out", str(out), "--set", "flexspline.width=12")
    monkeypatch.undo()
    assert code == 0 and spacer.read_bytes().endswith(b"// saved during the commit\n")
    assert str(spacer) in err
    # the next run sees it as the edit it is
    code, _, err = run(capsys, "scad", DEMO, "--out", str(out), "--set", "flexspline.width=12")
    assert code == 0 and "edited by hand" in err and spacer.read_bytes().endswith(b"// saved during the commit\n")


# --- 13, the files and folders: a held lock, staging names, a full disk, an empty config -------------
def test_a_held_lock_says_it_waits(out, monkeypatch):
    fd = os.open(out, os.O_RDONLY | os.O_DIRECTORY)
    fcntl.flock(fd, fcntl.LOCK_EX)
    err = io.StringIO()
    monkeypatch.setattr(sys, "stderr", err)
    done = threading.Event()

    def other():
        with F.OutputFolder(out, owner="scad"):
            done.set()
    t = threading.Thread(target=other, daemon=True)
    t.start()
    try:
        for _ in range(200):
            if "waiting" in err.getvalue():
                break
            time.sleep(0.02)
        assert not done.is_set()
        lines = err.getvalue().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"hdgear: notice: {out}: another hdgear run is writing")
    finally:
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
    t.join(30)
    assert done.is_set()


def test_a_failed_commit_names_the_users_file_not_the_staging_copy(capsys, out, monkeypatch):
    real = os.replace

    def full(src, dst):
        if F.STAGING_PREFIX in str(src) and str(dst).endswith(".scad"):
            raise OSError(errno.ENOSPC, "No space left on device", str(src), None, str(dst))
        return real(src, dst)
    monkeypatch.setattr(F.os, "replace", full)
    line = one_line(*run(capsys, "scad", DEMO, "--out", str(out), "--set", "flexspline.width=12")[::2])
    assert F.STAGING_PREFIX not in line and f"{out}/" in line and line.endswith("(No space left on device)")


def test_mesh_on_a_full_disk_names_the_file(capsys, tmp_path, monkeypatch):
    real = os.fdopen

    class Full(io.RawIOBase):
        def __init__(self, fd):
            self.f = real(fd, "wb")

        def write(self, b):
            raise OSError(errno.ENOSPC, "No space left on device")   # as write(2) raises it: no file name

        def close(self):
            self.f.close()
    monkeypatch.setattr(F.os, "fdopen", lambda fd, mode="r", *a, **k: Full(fd))
    target = tmp_path / "m.png"
    line = one_line(*run(capsys, "mesh", DEMO, "--out", str(target), "--span", "2")[::2])
    assert line == f"hdgear: error: {target}: cannot write (No space left on device)"
    assert list(tmp_path.iterdir()) == []


def test_an_empty_config_name_is_called_empty(capsys):
    line = one_line(*run(capsys, "check", "")[::2])
    assert "is a folder" not in line and "config" in line and "empty" in line


# --- 7. no value typed by a user reaches a generated file as code -------------------------------------
def _regenerate_line(folder: Path) -> str:
    lines = (folder / scad_file("spacer")).read_text().splitlines()
    return lines[lines.index(next(ln for ln in lines if ln.endswith("regenerate with:"))) + 1]


def _words_of(line: str) -> list[str]:
    """The words bash reads from the header's "regenerate with" line (hdgear itself not run)."""
    assert line.startswith("//   hdgear ")
    r = subprocess.run(["bash", "-c", "hdgear() { printf '%s\\0' hdgear \"$@\"; }; " + line[len("//   "):]],
                       capture_output=True, timeout=30)       # bytes: a \r stays a \r
    assert r.returncode == 0, r.stderr
    return r.stdout.decode("utf-8").split("\0")[:-1]


def _no_code_from(folder: Path, *pieces: str) -> None:
    """Every line of every generated .scad that holds a piece of the user's text is a comment or the
    data check's string (whose newlines are escapes): nothing the user typed is code."""
    for f in folder.rglob("*.scad"):
        for ln in f.read_text(encoding="utf-8").splitlines():
            if any(p in ln for p in pieces):
                s = ln.strip()
                assert s.startswith("//") or (s.startswith('"') and s.endswith('"));')), (f, ln)


HOSTILE = "x';$(touch {pwned});`touch {pwned}`\n#cube(300);\r\x1b[31m\u2028"


def test_a_newline_in_a_set_value_stays_in_the_comment(capsys, tmp_path):
    pwned = tmp_path / "PWNED"
    folder = tmp_path / "o"
    bad = f"wave_generator.max_deformation=1.0\n#cube(300); $(touch {pwned})"
    code, _, err = run(capsys, "scad", DEMO, "--out", str(folder), "--set", bad)
    assert code == 0, err
    _no_code_from(folder, "cube(300)")
    assert _words_of(_regenerate_line(folder)) == ["hdgear", "scad", DEMO, "--out", str(folder), "--set", bad]
    assert not pwned.exists()


def test_a_newline_in_out_and_in_the_config_name_stays_in_the_comment(capsys, tmp_path):
    pwned = tmp_path / "PWNED"
    config = tmp_path / HOSTILE.format(pwned=pwned).replace("/", "_")
    config = config.with_name(config.name + ".toml")
    config.write_bytes(Path(DEMO).read_bytes())
    folder = tmp_path / ("qq1\nqq2'" + HOSTILE.format(pwned=pwned).replace("/", "_"))
    code, _, err = run(capsys, "scad", str(config), "--out", str(folder))
    assert code == 0, err
    _no_code_from(folder, "cube(300)", "qq2")
    assert _words_of(_regenerate_line(folder)) == ["hdgear", "scad", str(config), "--out", str(folder)]
    assert not pwned.exists()


def test_hostile_text_in_every_field_is_refused_or_harmless(capsys, tmp_path):
    from generator.config.reader import schema
    pwned = tmp_path / "PWNED"
    text = HOSTILE.format(pwned=pwned)
    demo = load_config(DEMO)
    fields = [f"{sec}.{key}" for sec, keys in schema().items() for key in keys]
    assert len(fields) > 40
    accepted = 0

    def toml(v):
        return "true" if v is True else "false" if v is False else json.dumps(v) if isinstance(v, str) else repr(v)
    for i, field in enumerate(fields):
        try:
            own = toml(demo[field])
        except (KeyError, ValueError):
            own = "1"
        # a TOML string of it all; the field's own value and, after a TOML comment, a line of code
        for value in (json.dumps(text), f"{own} # $(touch {pwned});`touch {pwned}`\n#cube(300);"):
            folder = tmp_path / f"o{i}"
            code, _, err = run(capsys, "scad", DEMO, "--out", str(folder), "--set", f"{field}={value}")
            assert code in (0, 2) and "Traceback" not in err, (field, err)
            if code == 2:
                one_line(code, err)
                assert not folder.exists()
            else:
                accepted += 1
                _no_code_from(folder, "cube(300)")
    assert accepted > 20 and not pwned.exists()


def test_scad_escape_escapes_every_control_character():
    from generator.outputs.scad import scad_escape
    assert scad_escape("plain name-1 (x) \"q\" \\") == "plain name-1 (x) \"q\" \\"        # unchanged
    assert scad_escape("a\nb\tc\rd\x1b\x7f\x85\u2028") == "a\\nb\\tc\\rd\\x1b\\x7f\\u0085\\u2028"
    assert scad_escape('say "hi"\\\n', in_string=True) == 'say \\"hi\\"\\\\\\n'
    for c in map(chr, [*range(0x20), *range(0x7f, 0xa0), 0x2028, 0x2029]):
        assert c not in scad_escape(f"a{c}b") and c not in scad_escape(f"a{c}b", in_string=True)


# --- make: 5 (removes only what it made), 6 (the folder's recipe), 8 (values quoted), PARAMS ----------
FAKE_OPENSCAD = """#!/bin/sh
# A stand-in for OpenSCAD: writes its arguments into the -o file and logs the call (no render).
case "$1" in --version|--help) echo "OpenSCAD version 2021.01"; exit 0;; esac
out=""; prev=""
for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; done
printf '%s\\n' "$@" > "$out"
printf '%s\\n' "$out" >> "$FAKE_LOG"
"""


@pytest.fixture
def make(tmp_path):
    fake = tmp_path / "fake-openscad"
    fake.write_text(FAKE_OPENSCAD)
    fake.chmod(0o755)
    log = tmp_path / "fake.log"
    env = {**os.environ, "MAKEFLAGS": "", "FAKE_LOG": str(log)}

    def run_make(*args, dry=False):
        r = subprocess.run(["make", "--no-print-directory", *(["-n"] if dry else []), f"OPENSCAD={fake}", *args],
                           cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
        r.renders = log.read_text().splitlines() if log.exists() else []
        log.unlink(missing_ok=True)
        return r
    return run_make


def test_make_removes_no_file_it_did_not_make(make, tmp_path):
    config = tmp_path / "demo.toml"
    config.write_bytes(Path(DEMO).read_bytes())
    out = tmp_path / "o"
    assert make(f"CONFIG={config}", f"OUT={out}", "scad").returncode == 0
    (out / "assembly.png").write_bytes(b"my own screenshot")
    (out / "spacer.stl").write_bytes(b"x")
    os.utime(config)
    r = make(f"CONFIG={config}", f"OUT={out}", "scad")
    assert r.returncode == 0, r.stderr
    assert (out / "assembly.png").read_bytes() == b"my own screenshot" and (out / "spacer.stl").read_bytes() == b"x"
    kept = [ln for ln in r.stdout.splitlines() if ln.startswith("hdgear: notice: kept ")]
    assert "removed" not in r.stdout and len(kept) == 1
    assert str(out / "assembly.png") in kept[0] and str(out / "spacer.stl") in kept[0]


def _recipe(out: Path) -> dict:
    return json.loads((out / F.MANIFEST).read_text())["recipe"]


def test_make_out_makes_a_set_variant_again_as_that_variant(capsys, make, tmp_path):
    out = tmp_path / "out-dd"
    assert run(capsys, "scad", DEMO, "--set", "wave_generator.type=dual-disk", "--out", str(out))[0] == 0
    assert _recipe(out)["set"] == ["wave_generator.type=dual-disk"] and _recipe(out)["config"] == DEMO
    bearing = out / "hardware" / "bearing_6814.stl"
    assert bearing.is_file()
    r = make(f"OUT={out}", "scad")
    assert r.returncode == 0, r.stderr
    assert bearing.is_file() and "wave generator dual-disk" in (out / scad_file("spacer")).read_text()
    before = snapshot(out)
    r = make(f"OUT={out}", "SET=flexspline.width=12", "scad")            # another recipe: one line, nothing done
    lines = r.stderr.strip().splitlines()
    assert r.returncode != 0 and len(lines) == 1 and "RECIPE=new" in lines[0] and "dual-disk" in lines[0]
    assert snapshot(out) == before
    r = make(f"OUT={out}", f"CONFIG={DEMO}", "SET=flexspline.width=12 flexspline.profile=involute", "RECIPE=new",
             "scad")                                                      # asked for: SET passes through
    assert r.returncode == 0, r.stderr
    assert _recipe(out)["set"] == ["flexspline.width=12", "flexspline.profile=involute"]
    assert not bearing.exists() and "wave generator four-roller" in (out / scad_file("spacer")).read_text()


@pytest.mark.parametrize("value", ["a\nb", "Bob's", "x';touch PWNED;echo '", "$(touch PWNED)", "`touch PWNED`",
                                   "a;touch PWNED", 'q"uote'])
def test_make_takes_no_code_from_out_config_or_params(make, tmp_path, value):
    pwned = ROOT / "PWNED"
    for var in ("OUT", "CONFIG"):
        r = make(f"{var}={tmp_path}/{value}", "scad", dry=True)
        lines = r.stderr.strip().splitlines()
        assert r.returncode != 0 and len(lines) == 1 and f"hdgear: error: {var}=" in lines[0], r.stderr
        assert r.stdout == ""
    for var in ("PARAMS", "SET"):     # no such set; no such field: one line (a $ of make's: one line)
        r = make(f"OUT={tmp_path}/o", f"{var}={value}", "scad", dry=(var == "PARAMS"))
        lines = r.stderr.strip().splitlines()
        assert r.returncode != 0 and "hdgear: error: " in lines[0] and "Traceback" not in r.stderr, r.stderr
        # (make's own closing line: "make: ***", or "make[1]: ***" under `make test`)
        assert len(lines) == 1 or (var == "SET" and len(lines) == 2 and re.match(r"make(\[\d+\])?: \*\*\*", lines[1]))
        assert ("no parameter set of that name" in lines[0] if var == "PARAMS" and "$" not in value else True)
        assert not (tmp_path / "o").exists() or var == "SET"
    assert not pwned.exists() and not (tmp_path / "PWNED").exists()


def test_make_params_renders_only_the_parts_with_that_set(make, tmp_path):
    out = tmp_path / "o"
    spacer, housing = (out / "print" / f"{p}.stl" for p in ("spacer", "housing"))
    r = make(f"OUT={out}", str(spacer), str(housing))
    assert r.returncode == 0 and sorted(r.renders) == sorted(
        str(p.with_name(f".{p.name}.tmp.stl")) for p in (spacer, housing)), r.stderr
    name = "Bob's $(set) `x`; wide"                                     # any name a Customizer saves
    (out / "print" / "spacer.json").write_text(json.dumps(
        {"parameterSets": {name: {"outside": "12"}}, "fileFormatVersion": "1"}))
    given = name.replace("$", "$$")                                    # make's own way to write a $
    r = make(f"OUT={out}", f"PARAMS={given}", str(spacer), str(housing))
    assert r.returncode == 0, r.stderr
    assert len(r.renders) == 1 and "spacer" in r.renders[0]             # the housing has no such set
    args = spacer.read_text().splitlines()
    assert args[args.index("-P") + 1] == name and args[args.index("-p") + 1] == str(out / "print" / "spacer.json")
    assert make(f"OUT={out}", f"PARAMS={given}", str(spacer), str(housing)).renders == []    # up to date
    r = make(f"OUT={out}", str(spacer), str(housing))                   # back to the defaults: the spacer only
    assert r.returncode == 0 and len(r.renders) == 1 and "spacer" in r.renders[0]
    assert "-P" not in spacer.read_text().splitlines()


def test_the_command_line_never_names_a_staging_copy(capsys, tmp_path, monkeypatch):
    import generator.outputs.scad as S
    staged = f"{tmp_path}/o/{F.STAGING_PREFIX}1-x/new/print/spacer.scad"

    def full(*a, **k):
        raise OSError(errno.ENOSPC, "No space left on device", staged)
    monkeypatch.setattr(S, "emit", full)
    line = one_line(*run(capsys, "scad", DEMO, "--out", str(tmp_path / "o"))[::2])
    assert line == f"hdgear: error: {tmp_path}/o/print/spacer.scad: cannot write (No space left on device)"


#: make test quotes a value with a quote and a ';' and one with backquotes (each case costs a make
#: run that makes the folder's parts.mk, about 1.5 s); the other three (the marker ranges) in make test-ranges.
@pytest.mark.parametrize("value", [pytest.param(v, marks=pytest.mark.ranges) if v in ("Bob's", "a;touch PWNED", 'q"uote')
                                   else v for v in ("Bob's", "x';touch PWNED;echo '", "`touch PWNED`", "a;touch PWNED",
                                                    'q"uote')])
def test_make_quotes_the_guide_options_by_its_own_rules(make, tmp_path, value):
    r = make(f"OUT={tmp_path}/o", f"GUIDE_SIZE={value}", f"GUIDE_STEPS={value}", "guide", dry=True)
    quoted = "'" + value.replace("'", "'\\''") + "'"
    line = next(ln for ln in r.stdout.splitlines() if "generator.outputs.guide" in ln)
    assert line.endswith(f"--size {quoted} --steps {quoted}"), line
