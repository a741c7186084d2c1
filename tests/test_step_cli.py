"""`hdgear step CONFIG --out DIR`: the user's mistakes, each one line and exit 2, nothing written.

Cheap (in `make test`): a bad field and an --out that is a file are refused before the kernel is
asked for, and a missing CAD kernel (build123d hidden from the import system, as on a machine
without `make step-kernel`) says how to install it, before any slow work. With the kernel installed (marker `step`), a file hdgear did not write where a STEP file
goes is refused before the kernel starts, the folder as it was. Writing the files themselves is
tests/test_step.py's.
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

from generator.foundation.fileio import OutputFolder

ROOT = Path(__file__).resolve().parents[1]
DEMO = str(ROOT / "examples" / "demo.toml")
#: Runs the command line with the CAD kernel's modules made unimportable (None in sys.modules).
NO_KERNEL = ("import sys; sys.modules.update(build123d=None, OCP=None); from generator.cli import main; "
             "sys.exit(main(sys.argv[1:]))")


def _run(argv, hide_kernel=False):
    head = [sys.executable, "-c", NO_KERNEL] if hide_kernel else [sys.executable, "-m", "generator.cli"]
    return subprocess.run(head + argv, capture_output=True, text=True, cwd=ROOT, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def _one_line(p, says):
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert p.stderr.startswith("hdgear: error: ") and p.stderr.count("\n") == 1, p.stderr
    assert says in p.stderr and "Traceback" not in p.stderr, p.stderr


def test_a_missing_kernel_says_how_to_install_it(tmp_path):
    p = _run(["step", DEMO, "--out", str(tmp_path / "out")], hide_kernel=True)
    _one_line(p, "`make step-kernel`")
    assert "build123d" in p.stderr and not (tmp_path / "out").exists()


def test_bad_input_is_one_line(tmp_path):
    (tmp_path / "file").write_text("mine\n")
    for argv, says in ((["step", DEMO], "missing --out"),
                       (["step", DEMO, "--out", str(tmp_path / "file")], "--out: "),
                       (["step", DEMO, "--out", str(tmp_path / "out"), "--set", "flexspline.width=-3"],
                        "flexspline.width: ")):
        _one_line(_run(argv, hide_kernel=True), says)   # the field is judged first, kernel or not
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


@pytest.mark.step
@pytest.mark.skipif(importlib.util.find_spec("build123d") is None, reason="the CAD kernel: make step-kernel")
def test_a_file_hdgear_did_not_write_is_refused_before_the_kernel_starts(tmp_path):
    out = tmp_path / "out"
    with OutputFolder(out, owner="scad") as folder:
        folder.put("README.txt", "an hdgear folder\n")
        folder.commit()
    (out / "step").mkdir()
    (out / "step" / "flexspline.step").write_text("the user's own model\n")
    before = {str(f): f.read_bytes() for f in out.rglob("*") if f.is_file()}
    p = _run(["step", DEMO, "--out", str(out)])
    _one_line(p, "hdgear did not write this file")
    assert {str(f): f.read_bytes() for f in out.rglob("*") if f.is_file()} == before
