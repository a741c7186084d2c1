"""Every parameter a placed part's file calls safe to edit keeps the assembled kit consistent (issue 17 item 8).

Each printed part that ``hdgear placements`` places has a Customizer block (tests/test_customizer.py
parses it with its slider ranges). For every number in it (the facet settings $fa and $fs aside:
see FACET_PARAMS) and two values inside its slider range (both ends; where an end is the default,
the point 10 % of the range inside it), the line is edited in the part's file as the slider
writes it, the part is rendered and the part files that ``use`` it (their asserts read its values)
are evaluated, and the edit passes when either

* OpenSCAD refuses it: an assertion, its one line naming the parameter or the part file whose
  check it is (the part files' asserts against print/kit_fits.scad, the dimensions two parts
  share), or the library module that builds the part (the library's checks of its arguments), or
* the part renders cleanly and the assembled kit, with this one part's mesh replaced, has no
  overlap beyond the designed fits (tests/test_placements.py's designed_fits and FACETS) and no part
  floats (each within TOUCH of another, all joined into one drive): the machinery of
  tests/test_placements.py on manifold3d solids, at wave generator angle 0 (a part's edit does
  not depend on the angle: the parts that turn turn rigidly).

Then the shared dimensions themselves: each number of print/kit_fits.scad edited, every placed
part that includes it rendered again, refused or consistent the same way. And ``hdgear check
--scad`` names an edit that breaks a fit.

Only the edited parts are rendered per edit; the other parts' renders and the pairs between them
are those of the demo, computed once. `make test` runs IN_MAKE_TEST (an edit refused by an assert,
one accepted and checked on the meshes), the coverage check, the self-test that the check sees a
deliberately broken fit and the check --scad test; `make test-ranges` runs every edit (marker
``ranges``).
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import numpy as np
import pytest

from generator.config.reader import load_config
from generator.foundation.layout import FITS_FILE, part_file, scad_file
from generator.kit.build import build_model
from generator.outputs.part_placements import placements
from generator.outputs.scad import emit, render_files
from conftest import EXAMPLES
from mesh_util import contact_groups, pair_report, solid
from cli_util import run_cli
from openscad_util import OPENSCAD, needs_openscad, problems, render_cached, run
from test_customizer import RANGE, customizer_params
from test_placements import FACETS, _only_flexspline, _touch, assembled, designed_fits
from tool_guard import uses

DEMO = EXAMPLES / "demo.toml"
#: Not swept: the facet settings. They are resolution, not a dimension another part meets; a
#: coarse polygon (e.g. $fa = 12: 30 sides) stands inside its circle by r (1 - cos(180 deg / n)),
#: more than a push fit's clearance (0.025 mm on the output bearing's seat), so the check on the
#: meshes would measure the facets, not the edit.
FACET_PARAMS = ("$fa", "$fs")
#: Fraction of the slider range inside an end, where that end is the default (no edit).
INSIDE = 0.10
#: What `make test` runs of the sweep: one refused by an assert, one accepted and checked on the meshes.
IN_MAKE_TEST = ("housing.lip=5", "housing.seat_wall=10")
#: Edits the sweep finds still breaking a fit, not yet refused or made consistent: none. (Strict: an
#: edit listed here fails once it is fixed, until it is taken off.) The wave generator's and the
#: spacer's own numbers are asserted against the flexspline's wall, the rollers, the hub bolts and
#: the motor shaft, or are the gear set's (the input, the carrier plate in the axial stack). Every hole
#: or pocket a placed fastener goes in is asserted against it (the ISO 4762 screw's d and head, the
#: heat-set insert's hole and length, the screw's reach below it), the knob against the rear shaft
#: and the motor's back; the load pattern's count and circle and kit_fits.scad's hub bolts, which the
#: placements take from the gear set, are not in the Customizer (not called safe to edit).
KNOWN_BROKEN: dict[str, str] = {}


def _model():
    return build_model(load_config(DEMO))


def _placed_stems(model) -> list[str]:
    """The printed parts' file stems that placements() places, in order, each once."""
    out = []
    for p in placements(model):
        stem = Path(p["file"]).stem
        if p["kind"] == "print" and stem not in out:
            out.append(stem)
    return out


def _values(value: float, lo: float, step: float, hi: float) -> list[float]:
    """Two edits inside [lo, hi]: the ends, an end equal to the default replaced by the grid point
    INSIDE of the range from it."""
    out = []
    for end, toward in ((lo, 1), (hi, -1)):
        if abs(end - value) < 1e-9:
            end = end + toward * step * max(1, round(INSIDE * (hi - lo) / step))
        out.append(round(end, 6))
    return out


def edits(files: dict[str, str], stems: list[str]) -> list[tuple[str, str, float]]:
    """(part, parameter, value) of every edit the sweep makes (see the module docstring)."""
    out = []
    for stem in stems:
        for name, value, rng, _ in customizer_params(files[scad_file(stem)]):
            if name in FACET_PARAMS or value in ("true", "false"):
                continue
            m = RANGE.match(rng or "")
            lo, a, b = float(m.group(1)), float(m.group(2)), m.group(3)
            step, hi = (a, float(b)) if b is not None else (1.0, a)
            for v in _values(float(value), lo, step, hi):
                out.append((stem, name, v))
    return out


def _cases():
    model = _model()
    out = []
    for stem, name, v in edits(render_files(model), _placed_stems(model)):
        case = f"{stem}.{name}={v:g}"
        marks = [] if case in IN_MAKE_TEST else [pytest.mark.ranges]
        if case in KNOWN_BROKEN:
            marks.append(pytest.mark.xfail(reason=KNOWN_BROKEN[case], strict=True))
        out.append(pytest.param(stem, name, v, id=case, marks=marks))
    return out


@pytest.fixture(scope="module")
@uses("render", "mesh")
def kit(tmp_path_factory):
    """The demo's placed parts rendered once, as solids at angle 0, and their pair report."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    model = _model()
    d = tmp_path_factory.mktemp("edits")
    emit(model, d)
    places = placements(model, 0.0)
    for f in sorted({p["file"] for p in places if p["kind"] == "print"}):
        render_cached(d / part_file(Path(f).stem, "scad"), d / f)
    render_cached(d / scad_file("assembly"), d / "loft_0.stl", *_only_flexspline(model, 0.0))
    drive = {"model": model, "places": {0.0: places},
             "solid": {f: solid(trimesh.load(d / f)) for f in {p["file"] for p in places}},
             "loft": {0.0: solid(trimesh.load(d / "loft_0.stl"))}}
    sol, _ = assembled(drive, 0.0)
    far = 4 * _touch(model.gear_set)
    cache = {}
    rep = pair_report(sol, far, cache, key=lambda a, b: (a, b))
    return {"dir": d, "drive": drive, "report": rep, "cache": cache, "far": far, "model": model}


def _names_of(kit, stem: str) -> set[str]:
    return {p["name"] for p in kit["drive"]["places"][0.0] if Path(p["file"]).stem == stem and p["kind"] == "print"}


def assembly_faults(kit, stem: str, mesh) -> list[str]:
    """What is wrong with the assembled kit when part `stem`'s mesh is `mesh` (a trimesh), at angle 0:
    overlaps beyond the designed fits, parts that float, parts not joined to the drive."""
    return assembly_faults_of(kit, {stem: mesh})


def assembly_faults_of(kit, meshes: dict) -> list[str]:
    """:func:`assembly_faults` with several parts' meshes replaced ({stem: trimesh})."""
    drive = kit["drive"]
    edited = {**drive, "solid": {**drive["solid"], **{part_file(s, "stl"): solid(m) for s, m in meshes.items()}}}
    sol, _ = assembled(edited, 0.0)
    moved = set().union(*(_names_of(kit, s) for s in meshes))
    rep = pair_report(sol, kit["far"], dict(kit["cache"]),
                      key=lambda a, b: None if a in moved or b in moved else (a, b))
    fits = designed_fits(kit["model"])
    faults = []
    for pair, (v, _) in rep.items():
        want, tol = fits.get(pair, fits.get(pair[::-1], (0.0, FACETS)))
        if abs(v - want) > tol:
            faults.append(f"{pair[0]} / {pair[1]}: overlap {v:.3g} mm^3 (designed {want:.3g} +- {tol:.2g})")
    touch = _touch(kit["model"].gear_set)
    groups, nearest = contact_groups(list(sol), rep, touch)
    faults += [f"{n} floats: {g:.3f} mm from {o}" for n, (o, g) in nearest.items() if g > touch]
    if len(groups) > 1:
        faults.append(f"not one drive: {groups}")
    return faults


#: The refusals seen in this run: (part, parameter, value) -> OpenSCAD's assertion line.
REFUSED: dict = {}


def _refusal(text: str) -> list[str]:
    return [ln for ln in problems(text) if ln.startswith("ERROR:")]


def refusal_line(code: int, text: str, label: str) -> str | None:
    """The line OpenSCAD refused an edit with (an assert's: anything else fails here), printed with
    `label`; None where it evaluated without a refusal."""
    errors = _refusal(text)
    if not errors and code == 0:
        return None
    first = errors[0] if errors else text.strip().splitlines()[-1]
    print(f"\n{label}: refused: {first}")
    assert "Assertion" in first, (label, first)
    return first


def edited(text: str, name: str, value: float) -> str:
    """The file's text with the Customizer line of `name` set to `value` (what the slider writes)."""
    head, sep, rest = text.partition("/* [Hidden] */")
    new, n = re.subn(rf"^{re.escape(name)} = [^;]*;", f"{name} = {value:g};", head, count=1, flags=re.M)
    assert n == 1, name
    return new + sep + rest


def dependents(folder: Path, stem: str) -> list[Path]:
    """The other part files that `use` or `include` part `stem`'s file (they check it against themselves)."""
    pat = re.compile(rf"^\s*(?:use|include)\s*<{re.escape(stem)}\.scad>", re.M)
    return sorted(f for f in (folder / "print").glob("*.scad") if f.stem != stem and pat.search(f.read_text()))


def evaluate_dependents(folder: Path, stems) -> tuple[int, str]:
    """Every other part file that reads one of `stems`' files, evaluated (their asserts against the
    edited values): the worst exit status and their output."""
    code, text = 0, ""
    for dep in sorted({d for s in stems for d in dependents(folder, s)} - {folder / scad_file(s) for s in stems}):
        c, t, _ = run(dep, folder / f"{dep.stem}.dep.csg")
        code, text = max(code, c), text + t
    return code, text


@pytest.mark.render
@pytest.mark.mesh
@pytest.mark.parametrize("stem, name, value", _cases())
def test_a_safe_edit_keeps_the_kit_consistent_or_is_refused(kit, stem, name, value):
    """The edit made in the file as a maker makes it; the part rendered, and the files that read it evaluated."""
    import trimesh
    scad = kit["dir"] / scad_file(stem)
    out = kit["dir"] / f"{stem}.{name}={value:g}.stl"
    t0 = time.perf_counter()
    original = scad.read_text()
    scad.write_text(edited(original, name, value))
    try:
        code, text, _ = run(scad, out)
        c, t = evaluate_dependents(kit["dir"], [stem])   # their asserts against this file's values
        code, text = max(code, c), text + t
    finally:
        scad.write_text(original)
    first = refusal_line(code, text, f"{stem}.{name} = {value:g}")
    if first is not None:
        message = first.split("failed:", 1)[-1]
        # one line that names the parameter, or the part file whose check it is (a part file's own
        # assert), or the library module that builds the part (the library's check of its arguments)
        assert (re.search(rf"\b{re.escape(name)}\b", message) or re.search(r"\b[a-z_]+\.scad: ", message)
                or re.search(r'"hd_[a-z0-9_]+\(\): ', message)), (stem, name, value, first)
        REFUSED[(stem, name, value)] = first
        return
    assert not problems(text), problems(text)
    faults = assembly_faults(kit, stem, trimesh.load(out))
    print(f"\n{stem}.{name} = {value:g}: rendered, the assembly checked in {time.perf_counter() - t0:.1f} s: "
          f"{'; '.join(faults) or 'consistent'}")
    assert not faults, (stem, name, value, faults)


def test_the_sweep_covers_every_placed_part_twice():
    """Each placed part's every Customizer number but the facets, twice, inside its range."""
    model = _model()
    files = render_files(model)
    stems = _placed_stems(model)
    found = edits(files, stems)
    assert {"housing", "motor_mount", "circular_spline", "output_hub", "bearing_spacer", "flexspline"} <= set(stems)
    for stem in stems:
        numbers = [(n, v, r) for n, v, r, _ in customizer_params(files[scad_file(stem)])
                   if n not in FACET_PARAMS and v not in ("true", "false")]
        mine = [(n, v) for s, n, v in found if s == stem]
        assert len(mine) == 2 * len(numbers), stem
        for n, v, r in numbers:
            m = RANGE.match(r)
            lo, hi = float(m.group(1)), float(m.group(3) or m.group(2))
            vals = [x for q, x in mine if q == n]
            assert len(set(vals)) == 2 and all(lo <= x <= hi and x != float(v) for x in vals), (stem, n, vals)
    ids = {c.id for c in _cases()} | {c.id for c in _fits_cases()}
    assert ids >= set(IN_MAKE_TEST) | set(KNOWN_BROKEN)


@pytest.mark.render
@pytest.mark.mesh
def test_the_check_sees_a_deliberately_broken_fit(kit, tmp_path):
    """The motor mount's skirt grip forced 2 mm narrower than the housing's outside (a derived value
    set with -D past the file's own check) renders, and the check finds its overlap with the housing;
    the mount moved 1 mm along the axis (the same mesh) floats off or runs into its neighbours."""
    import trimesh
    scad = kit["dir"] / scad_file("motor_mount")
    out = tmp_path / "narrow.stl"
    grip = kit["model"].housing.outside - 2.0
    code, text, _ = run(scad, out, f"grip_bore={grip!r}")
    assert code == 0 and not problems(text), text[-2000:]
    faults = assembly_faults(kit, "motor_mount", trimesh.load(out))
    print("\nnarrow grip:", faults)
    assert any(f.startswith("housing / motor_mount: overlap") for f in faults), faults
    lifted = trimesh.load(kit["dir"] / part_file("motor_mount", "stl"))
    placed = next(p for p in kit["drive"]["places"][0.0] if p["name"] == "motor_mount")
    lifted.apply_translation((0, 0, 1.0 * np.array(placed["matrix"])[2, 2]))   # along the assembled axis
    faults = assembly_faults(kit, "motor_mount", lifted)
    print("lifted mount:", faults)
    assert any("floats" in f or "not one drive" in f or "overlap" in f for f in faults), faults
    assert not assembly_faults(kit, "motor_mount", trimesh.load(kit["dir"] / part_file("motor_mount", "stl")))


@needs_openscad
def test_check_evaluates_the_folders_part_files_and_names_a_broken_fit(tmp_path, capsys):
    """`hdgear check CONFIG --scad OUT`: the generated folder evaluates cleanly (exit 0, one SCAD
    line); with housing.scad's lip edited below the bearing spacer's running gap, the file's assert
    is printed, naming both parts, and the exit status is 1; a folder that is not hdgear's is one
    error line, exit 2."""
    out = tmp_path / "demo"
    emit(_model(), out)
    code, stdout, err = run_cli(capsys, "check", str(DEMO), "--phases", "4", "--scad", str(out))
    assert code == 0 and not err and stdout.startswith("SCAD: the ") and "without an assertion or warning" in stdout
    housing = out / scad_file("housing")
    housing.write_text(edited(housing.read_text(), "lip", 5))
    code, stdout, err = run_cli(capsys, "check", str(DEMO), "--phases", "4", "--scad", str(out))
    lines = err.strip().splitlines()
    assert code == 1 and not stdout and len(lines) == 2, err
    assert lines[0].startswith(f"SCAD: {housing}: ERROR: Assertion") and "lip (5)" in lines[0] and "bearing_spacer.scad" in lines[0]
    assert lines[1].startswith("SCAD: 1 of the ")
    code, stdout, err = run_cli(capsys, "check", str(DEMO), "--scad", str(tmp_path / "nothing"))
    assert code == 2 and not stdout and err.startswith("hdgear: error: --scad: ") and err.count("\n") == 1, err


# --- the shared dimensions themselves: an edit in print/kit_fits.scad moves both parts -----------------
#: Edits of kit_fits.scad's numbers: a count by one either way, a diameter by 0.5 mm, a fit or
#: clearance 0.05 mm wider and half as wide (not 0: a printed hole is a polygon inside its circle,
#: $fa = 3 deg puts the seat's 120 sides 7 um inside it, so a line-to-line seat is a press fit of
#: 1.8 mm^3 on the meshes, which designed_fits, from the nominal circles, does not model). The output
#: bearing (kit_output_bearing) is a catalogue part: not swept; nor the lines under DERIVED (the hub
#: bolts: their screws, inserts and placements follow the gear set, so they are not called safe to edit).
FIT_LINE = re.compile(r"^(kit_[a-z_]+) = (-?[0-9.]+);", re.M)
DERIVED = "// Derived, do not edit here"


def fits_edits(text: str) -> list[tuple[str, float]]:
    out = []
    for name, value in FIT_LINE.findall(text.partition(DERIVED)[0]):
        v = float(value)
        if name.endswith("_count"):
            vals = [v - 1, v + 1] if v > 1 else [v + 1, v + 2]
        elif name.endswith(("_fit", "_clearance")):
            vals = [round(v + 0.05, 6), round(v / 2, 6)] if v > 0 else [0.05, 0.1]
        else:
            vals = [round(v - 0.5, 6), round(v + 0.5, 6)]
        out += [(name, x) for x in vals]
    return out


def _fits_cases():
    def marks(case):
        return [pytest.mark.ranges] + ([pytest.mark.xfail(reason=KNOWN_BROKEN[case], strict=True)]
                                       if case in KNOWN_BROKEN else [])
    return [pytest.param(n, v, id=f"kit_fits.{n}={v:g}", marks=marks(f"kit_fits.{n}={v:g}"))
            for n, v in fits_edits(render_files(_model())[FITS_FILE])]


def including(folder: Path) -> list[str]:
    """The placed parts' stems whose file includes kit_fits.scad."""
    pat = re.compile(r"^\s*include\s*<kit_fits\.scad>", re.M)
    return sorted(f.stem for f in (folder / "print").glob("*.scad") if pat.search(f.read_text()))


@pytest.mark.render
@pytest.mark.mesh
@pytest.mark.parametrize("name, value", _fits_cases())
def test_a_shared_dimension_moves_both_parts_or_is_refused(kit, name, value):
    """kit_fits.scad edited: every part file that includes it is rendered again (and those that use
    them evaluated); an assert refuses the edit, or the assembly with all their new meshes is
    consistent (as above)."""
    import trimesh
    fits = kit["dir"] / FITS_FILE
    original = fits.read_text()
    new, n = re.subn(rf"^{name} = [^;]*;", f"{name} = {value:g};", original, count=1, flags=re.M)
    assert n == 1
    placed = {Path(p["file"]).stem for p in kit["drive"]["places"][0.0] if p["kind"] == "print"}
    stems = [s for s in including(kit["dir"]) if s in placed]
    fits.write_text(new)
    try:
        code, text, meshes = 0, "", {}
        for stem in stems:
            out = kit["dir"] / f"{stem}.{name}={value:g}.stl"
            c, t, _ = run(kit["dir"] / scad_file(stem), out)
            code, text = max(code, c), text + t
            if c == 0 and not _refusal(t):
                meshes[stem] = out
        c, t = evaluate_dependents(kit["dir"], stems)
        code, text = max(code, c), text + t
    finally:
        fits.write_text(original)
    first = refusal_line(code, text, f"kit_fits.{name} = {value:g}")
    if first is not None:
        assert re.search(r"\b[a-z_]+\.scad: ", first.split("failed:", 1)[-1]), first
        return
    assert not problems(text), problems(text)
    faults = assembly_faults_of(kit, {s: trimesh.load(f) for s, f in meshes.items()})
    print(f"\nkit_fits.{name} = {value:g}: {', '.join(stems)} rendered: {'; '.join(faults) or 'consistent'}")
    assert not faults, (name, value, faults)


# --- the fasteners' asserts, measured at their limits -----------------------------------------------
#: (part, parameter, the edit at the assert's limit, an edit past it into the fastener): the holes and
#: pockets a placed screw, insert or shaft goes in, and the knob over the motor's back. At the limit the
#: edit renders and the assembled kit is consistent on the meshes; past it the assert refuses it, and
#: with the file's asserts turned into echoes the part renders and the meshes show what it guards.
LIMITS = [
    # the holes are polygons with their corners on the circle: at d itself their flats cut into the screw
    ("flexspline", "bolt_diameter", 3.1, 3.0),        # the ISO 4762 M3 hub bolts' d (a 32-gon at $fs = 0.3)
    ("flexspline", "bolt_diameter", 4.5, None),       # their 5.5 mm heads seat on the hub
    ("circular_spline", "bolt_diameter", 3.1, 3.0),   # the M3 x 30 screws through the rim (24-gons)
    ("motor_mount", "bolt_diameter", 3.1, 3.0),       # ... through the plate (24-gons)
    ("motor_mount", "motor_spot", 5.6, 5.5),          # the NEMA 17's M3 x 8 heads (5.5 mm) in their counterbores
    ("housing", "ledge_depth", 8.5, 7.5),             # the M3 x 30 screws reach 8 mm below the ledge's top
    ("housing", "insert_diameter", 4.0, 3.9),         # the M3 heat-set inserts, 4 mm holes
    ("output_hub", "load_hole", 4.0, 3.9),            # the load face's inserts
    ("output_hub", "load_depth", 6.2, 5.5),           # the inserts are 5.7 mm long
    ("output_hub", "hub_hole", 3.1, 3.0),             # the hub bolts through the journal
    ("knob", "height", 10.0, 11.0),                   # 0.5 mm over the NEMA 17's back
    ("knob", "bore", 5.01, 5.0),                      # the 5 mm rear shaft (a 79-gon at $fs = 0.2)
    ("knob", "bore_flat", 2.0, 1.95),                 # its flat, 2 mm from the axis
]


def _render_edit(kit, stem, text, out, dependents=True):
    """Part `stem` rendered with its file's text `text` (and the files that read it evaluated)."""
    scad = kit["dir"] / scad_file(stem)
    original = scad.read_text()
    scad.write_text(text)
    try:
        code, log, _ = run(scad, out)
        c, t = evaluate_dependents(kit["dir"], [stem]) if dependents else (0, "")
    finally:
        scad.write_text(original)
    return max(code, c), log + t


@pytest.mark.ranges
@pytest.mark.render
@pytest.mark.mesh
@pytest.mark.parametrize("stem, name, ok, bad", LIMITS, ids=[f"{s}.{n}={o:g}" for s, n, o, _ in LIMITS])
def test_a_fastener_assert_stops_where_the_meshes_meet(kit, stem, name, ok, bad):
    """The edit at the limit consistent on the meshes; past it refused, and unchecked a fault on the meshes."""
    import trimesh
    original = (kit["dir"] / scad_file(stem)).read_text()
    out = kit["dir"] / f"limit_{stem}.{name}={ok:g}.stl"
    code, text = _render_edit(kit, stem, edited(original, name, ok), out)
    assert refusal_line(code, text, f"{stem}.{name} = {ok:g}") is None and not problems(text), problems(text)
    faults = assembly_faults(kit, stem, trimesh.load(out))
    print(f"\n{stem}.{name} = {ok:g} (the limit): {'; '.join(faults) or 'consistent'}")
    assert not faults, faults
    if bad is None:
        return
    code, text = _render_edit(kit, stem, edited(original, name, bad), kit["dir"] / f"limit_{stem}.bad.csg")
    first = refusal_line(code, text, f"{stem}.{name} = {bad:g}")
    assert first is not None and f"{name} (" in first, first
    # the same edit past every assert of the file (each turned into an echo): the meshes show the fault
    unchecked = re.sub(r"\bassert\(", "echo(", edited(original, name, bad))
    out = kit["dir"] / f"limit_{stem}.{name}={bad:g}.stl"
    code, text = _render_edit(kit, stem, unchecked, out, dependents=False)
    assert code == 0 and out.exists(), text[-1500:]
    faults = assembly_faults(kit, stem, trimesh.load(out))
    print(f"{stem}.{name} = {bad:g}, unchecked: {'; '.join(faults)}")
    assert faults, (stem, name, bad)
