"""`hdgear bundle` (`make bundle`): one self-contained .scad per part, for online customizers.

Checked: every bundle of both example sets is ASCII, has no include/use (not even in a comment),
keeps the part's Customizer block as it is and first (the same parameters, test_customizer's
parser), and shows no other file's Customizer tab; OpenSCAD itself is the oracle of the inlining
rules (a toy folder whose files clash in every way the rules cover echoes the same values from its
part and from its bundle); two small parts' bundles, copied alone into an empty folder, render to
the STL of the part's own file (volume and bounding box), without a warning; every part's bundle
of the demo evaluates to the same CSG tree as its part; what cannot be inlined safely is refused
in one line.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from generator.config.reader import load_config
from generator.foundation import layout
from generator.foundation.errors import HdgearError
from generator.kit.build import build_model
from generator.outputs.bundle import bundle_parts, bundle_text, tokens, write_bundles
from generator.outputs.print_mass import stl_volume
from generator.outputs.scad import emit
from openscad_util import needs_openscad, problems, render, render_cached, run
from test_customizer import customizer_params

ROOT = Path(__file__).resolve().parents[1]
INCLUDE_LINE = re.compile(r"\b(include|use)\s*<")


def _folder(tmp_path_factory, name: str) -> Path:
    out = tmp_path_factory.mktemp(f"bundle-{name}") / "out"
    emit(build_model(load_config(ROOT / "examples" / f"{name}.toml")), out, notify=lambda *_: None)
    write_bundles(out)
    return out


@pytest.fixture(scope="module")
def demo_out(tmp_path_factory):
    return _folder(tmp_path_factory, "demo")


@pytest.fixture(scope="module", params=["demo", "paper"])
def out(request, tmp_path_factory, demo_out):
    return demo_out if request.param == "demo" else _folder(tmp_path_factory, request.param)


def test_every_part_has_one_ascii_file_without_include_or_use(out):
    names = bundle_parts(out)
    assert "flexspline" in names and "assembly" in names
    assert sorted(p.stem for p in (out / layout.BUNDLE_DIR).glob("*.scad")) == sorted(names)
    for name in names:
        text = (out / layout.bundle_file(name)).read_text(encoding="utf-8")
        assert text.isascii(), name
        assert not [t for t in tokens(text) if t.kind == "incl"], name     # none OpenSCAD would follow
        assert not INCLUDE_LINE.search(text), f"{name}: {INCLUDE_LINE.search(text).group()} in a comment"
        # It reaches something: the part's own file uses or includes at least one other.
        assert INCLUDE_LINE.search((out / layout.scad_file(name)).read_text()), name


def test_the_customizer_block_is_the_parts_and_first(out):
    for name in bundle_parts(out):
        part = (out / layout.scad_file(name)).read_text(encoding="utf-8")
        text = (out / layout.bundle_file(name)).read_text(encoding="utf-8")
        assert customizer_params(text) == customizer_params(part), name
        assert customizer_params(text), name
        head = part.split("/* [Hidden] */", 1)[0]
        assert text.startswith(head + "/* [Hidden] */"), name
        # No module or function before the block's end (Thingiverse and MakerWorld read up to the first),
        # and no inlined file starts a Customizer tab of its own after it.
        assert not re.search(r"^\s*(module|function)\s", head, re.M), name
        assert re.findall(r"/\*\s*\[[^\]]*\]\s*\*/", text) == re.findall(r"/\*\s*\[[^\]]*\]\s*\*/", part), name


# --- the inlining rules, with OpenSCAD as the oracle ---

TOY = {
    "parts.mk": "PRINTS := part\nASSEMBLED :=\n",
    "data.scad": "d_size = 3;\n",
    # included by two library files: written once
    "lib/common.scad": "function twice(x) = 2 * x;\nmodule block(s) { cube(s); }\n",
    "lib/shapes.scad": "include <common.scad>\nmodule shapes_row(n) { for (i = [0 : n - 1]) translate([i * 4, 0, 0]) block(twice(1)); }\n",
    "lib/rings.scad": "include <common.scad>\nuse <shapes.scad>\nmodule ring(r) { shapes_row(1); cylinder(r = r, h = twice(1)); }\n",
    # used by the part: its variable `width`, its function `size` and its $fa clash with the part's;
    # its top-level assert and cube are not run under `use`; its `$vpd` sets no view.
    "print/other.scad": ("/* [Other] */\n// its own width\nwidth = 7; // [1:1:10]\n$fa = 6;\n/* [Hidden] */\n"
                         "include <../data.scad>\nuse <../lib/rings.scad>\n$vpd = 100;\n"
                         "function size() = width + d_size;\nfunction other_size() = size() * 10;\n"
                         "module other_ring() { ring(width); }\n"
                         "assert(width == 7);\ncube(100);\n"),
    "print/part.scad": ("// toy part\n/* [Part] */\n// width\nwidth = 2; // [1:1:10]\n/* [Detail] */\n// facets\n"
                        "$fa = 6; // [1:1:12]\n/* [Hidden] */\ninclude <../data.scad>\nuse <../lib/shapes.scad>\n"
                        "use <other.scad>\nfunction size() = width;\n"
                        "echo(size = size(), other = other_size(), width = width, d = d_size);\n"
                        "shapes_row(width);\ntranslate([0, 20, 0]) other_ring();\n"),
}


def _toy(tmp_path: Path, files: dict) -> Path:
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    return tmp_path


@needs_openscad
def test_openscad_reads_the_bundle_as_it_reads_the_files(tmp_path):
    out = _toy(tmp_path / "toy", TOY)
    write_bundles(out)
    alone = tmp_path / "alone"
    alone.mkdir()
    shutil.copy(out / "bundle/part.scad", alone / "part.scad")
    echoes, csgs = [], []
    for scad in (out / "print/part.scad", alone / "part.scad"):
        code, text, _ = run(scad, scad.with_suffix(".csg"))
        assert code == 0 and not problems(text), text
        echoes.append([ln for ln in text.splitlines() if ln.startswith("ECHO:")])
        csgs.append(scad.with_suffix(".csg").read_text())
    # The part's width and size stay the part's, the used file's its own (7 + 3, times 10).
    assert echoes[0] == ['ECHO: size = 2, other = 100, width = 2, d = 3'], echoes[0]
    assert echoes[1] == echoes[0]
    assert csgs[1] == csgs[0]
    assert "cube(size = [100, 100, 100]" not in csgs[1]          # the used file's own statements did not run
    text = (out / "bundle/part.scad").read_text()
    assert text.count("function twice(") == 1                    # the twice-included file once
    assert "other__width = 7" in text and "function other__size()" in text


def test_a_rename_that_would_be_unsafe_is_refused(tmp_path):
    # `width` is also a parameter in other.scad: renaming its top-level one there cannot be done blindly.
    files = dict(TOY)
    files["print/other.scad"] = files["print/other.scad"].replace("function size() = width + d_size;",
                                                                  "function size(width = 1) = width + d_size;")
    out = _toy(tmp_path, files)
    with pytest.raises(HdgearError, match=r"print/other\.scad: .*variable width .*local name"):
        write_bundles(out)
    assert not (out / layout.BUNDLE_DIR).exists()


def test_a_used_files_own_facets_are_refused_where_they_differ(tmp_path):
    files = dict(TOY)
    files["print/other.scad"] = files["print/other.scad"].replace("$fa = 6;", "$fa = 2;")
    out = _toy(tmp_path, files)
    with pytest.raises(HdgearError, match=r"print/other\.scad: sets \$fa = 2.*print/part\.scad sets 6"):
        write_bundles(out)
    # Where no module of it is called from outside, its $fa reaches nothing: no refusal.
    files["print/part.scad"] = files["print/part.scad"].replace("translate([0, 20, 0]) other_ring();\n", "")
    write_bundles(_toy(tmp_path / "b", files))


def test_the_command_line(tmp_path, demo_out):
    cli = [sys.executable, "-m", "generator.cli", "bundle"]
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    p = subprocess.run(cli + [str(tmp_path / "none")], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and p.stderr.startswith("hdgear: error: FOLDER: ") and p.stderr.count("\n") == 1, p.stderr
    p = subprocess.run(cli + [str(tmp_path)], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and "not an output folder of `hdgear scad`" in p.stderr and p.stderr.count("\n") == 1
    before = sorted(demo_out.rglob("*"))
    stamp = (demo_out / layout.bundle_file("spacer")).stat().st_mtime_ns
    p = subprocess.run(cli + [str(demo_out), "--part", "spacer", "--part", "nope"], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and p.stderr.startswith("hdgear: error: --part: 'nope' is not a part of ")
    assert sorted(demo_out.rglob("*")) == before
    assert (demo_out / layout.bundle_file("spacer")).stat().st_mtime_ns == stamp
    p = subprocess.run(cli + [str(demo_out), "--part", "spacer"], capture_output=True, text=True, env=env)
    assert p.returncode == 0 and p.stdout.strip() == str(demo_out / layout.bundle_file("spacer"))
    assert (demo_out / layout.bundle_file("spacer")).stat().st_mtime_ns == stamp   # unchanged: not written again


# --- the real parts, rendered ---

def _bbox(stl: Path) -> np.ndarray:
    data = stl.read_bytes()
    n = int(np.frombuffer(data[80:84], "<u4")[0])
    rec = np.frombuffer(data[84:84 + 50 * n], np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), n)
    pts = rec["v"].reshape(-1, 3).astype(float)
    return np.array([pts.min(0), pts.max(0)])


@needs_openscad
@pytest.mark.parametrize("name", ["spacer", "coupon_teeth"])
def test_a_bundle_alone_renders_the_parts_mesh(name, demo_out, tmp_path):
    """spacer.scad uses two other part files (renamed variables, their asserts left out), coupon_teeth.scad
    includes the gear set's data and uses two library files; each bundle alone in an empty folder."""
    shutil.copy(demo_out / layout.bundle_file(name), tmp_path / f"{name}.scad")
    assert [p.name for p in tmp_path.iterdir()] == [f"{name}.scad"]
    render(tmp_path / f"{name}.scad", tmp_path / "bundle.stl")           # exit 0, no warning
    render_cached(demo_out / layout.scad_file(name), tmp_path / "part.stl")   # the demo's part: test_placements' render
    v_part, v_bundle = stl_volume(tmp_path / "part.stl"), stl_volume(tmp_path / "bundle.stl")
    assert v_part > 100 and abs(v_bundle - v_part) <= 1e-9 * v_part, (v_part, v_bundle)
    np.testing.assert_array_equal(_bbox(tmp_path / "bundle.stl"), _bbox(tmp_path / "part.stl"))


@needs_openscad
def test_every_bundle_evaluates_to_its_parts_csg(demo_out, tmp_path):
    """Every part's bundle of the demo (the assembly too), alone in a folder: the same CSG tree as the
    part's own file (OpenSCAD's evaluation of it: every primitive, transform and polyhedron point), no warning."""
    for name in bundle_parts(demo_out):
        folder = tmp_path / name
        folder.mkdir()
        shutil.copy(demo_out / layout.bundle_file(name), folder / f"{name}.scad")
        render(folder / f"{name}.scad", folder / "bundle.csg")
        render(demo_out / layout.scad_file(name), folder / "part.csg")
        assert (folder / "bundle.csg").read_text() == (folder / "part.csg").read_text(), name


def test_comments_become_ascii_and_code_outside_ascii_is_refused(tmp_path):
    files = dict(TOY)
    files["print/other.scad"] = "// 45\u00b0 \u00d7 2 \u2014 see use <x.scad>\n" + files["print/other.scad"]
    text = bundle_text(_toy(tmp_path / "a", files), "part")
    assert text.isascii() and "// 45 deg x 2 -- see use x.scad" in text
    files["print/other.scad"] += 'echo("\u00b5m");\nfunction label() = "\u00b5m";\n'
    with pytest.raises(HdgearError, match="would not be ASCII"):
        bundle_text(_toy(tmp_path / "b", files), "part")


@needs_openscad
def test_an_edited_parameter_acts_in_the_bundle_as_in_the_part(demo_out, tmp_path):
    """What a customizer does: set parameters (here on the command line, -D) and render. The bundle's
    parameters are the part's, so the same values give the same CSG tree, and not the default's."""
    shutil.copy(demo_out / layout.bundle_file("circular_spline"), tmp_path / "circular_spline.scad")
    edits = ("width=14", "backlash=0.1", "$fa=6")
    render(tmp_path / "circular_spline.scad", tmp_path / "bundle.csg", *edits)
    render(demo_out / layout.scad_file("circular_spline"), tmp_path / "part.csg", *edits)
    render(demo_out / layout.scad_file("circular_spline"), tmp_path / "default.csg")
    assert (tmp_path / "bundle.csg").read_text() == (tmp_path / "part.csg").read_text()
    assert (tmp_path / "part.csg").read_text() != (tmp_path / "default.csg").read_text()


def test_a_call_from_an_included_file_to_a_renamed_function_is_refused(tmp_path):
    # part.scad includes helper.scad and uses other.scad and lib/sizes.scad, both of which define
    # size(): one is renamed, and helper.scad's call of size() (through the part's uses; helper.scad
    # may be included elsewhere too) is refused rather than guessed.
    files = dict(TOY)
    files["print/helper.scad"] = "function helper() = other_only() + 1;\n"
    files["print/other.scad"] += "function other_only() = size();\n"
    files["print/part.scad"] = files["print/part.scad"].replace("use <other.scad>\n", "use <other.scad>\ninclude <helper.scad>\n")
    write_bundles(_toy(tmp_path / "a", files))     # other_only is not renamed: fine
    files["print/helper.scad"] = "function helper() = size() + 1;\n"
    files["print/part.scad"] = files["print/part.scad"].replace("function size() = width;\n", "").replace(
        "echo(size = size(), ", "echo(")
    files["print/part.scad"] = files["print/part.scad"].replace("use <other.scad>\n", "use <other.scad>\nuse <../lib/sizes.scad>\n")
    files["lib/sizes.scad"] = "function size() = 99;\n"
    with pytest.raises(HdgearError, match=r"print/helper\.scad: calls function size of"):
        write_bundles(_toy(tmp_path / "b", files))
