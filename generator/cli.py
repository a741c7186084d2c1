"""hdgear: the command line. It parses, calls the library, and prints; it computes nothing itself.

Every user mistake (bad config, bad option, impossible geometry) ends in one
line on stderr, ``hdgear: error: <field>: <what is allowed>``, and exit status 2.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import re
import sys
from pathlib import Path

from generator import __version__
from generator.foundation.errors import HdgearError

EXIT_USAGE = 2
#: A file's staging copy in an output folder: `.hdgear-staging-<pid>-<random>/new/` (or old/).
_STAGED = re.compile(r"/\.hdgear-staging-[^/]*/(?:new/|old/)?")


class UserError(Exception):
    """A mistake of the user's that is not a config field (e.g. an output path)."""


# --- output helpers ----------------------------------------------------------------------
def _number(value, spec: str) -> str:
    """format(value, spec), but a value that rounds to zero never prints as -0 (e.g. -1e-17 -> 0.000)."""
    text = format(value, spec)
    if text.startswith("-") and isinstance(value, (int, float)) and not isinstance(value, bool):
        try:
            if float(text) == 0.0:
                return text[1:]
        except ValueError:
            pass
    return text


def _table(rows: list[dict], columns: list[tuple[str, str, str]]) -> str:
    """Fixed-width text table; columns are (key, heading, format)."""
    cells = [[("" if r[k] is None else _number(r[k], f)) for k, _, f in columns] for r in rows]
    heads = [h for _, h, _ in columns]
    widths = [max(len(h), *(len(c[i]) for c in cells)) if cells else len(h) for i, h in enumerate(heads)]
    left = [f == "" for _, _, f in columns]  # text columns flush left, numbers flush right
    line = lambda vals: "  ".join(v.ljust(w) if lf else v.rjust(w)  # noqa: E731
                                  for v, w, lf in zip(vals, widths, left)).rstrip()
    return "\n".join([line(heads), line(["-" * w for w in widths]), *map(line, cells)])


def _csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue().rstrip("\n")


def _json(obj) -> str:
    return json.dumps(obj, indent=2, allow_nan=False)


def _load(args, full: bool = True):
    """The gear set of the command line, its design checked (generator/design/gear_design.py): every command
    refuses the same gear sets with the same line. ``full=False`` skips only the circular
    spline's automatic x2, for the commands that never use the circular spline."""
    from generator.config.reader import load_config   # numpy: not for --version
    from generator.design.gear_design import design_of

    if args.config == "":        # Path("") is the current folder: name the mistake, not the folder
        raise UserError("config: empty; give a gear set TOML file, e.g. examples/demo.toml")
    gs = load_config(args.config, args.set or [])
    if full:
        from generator.kit.build import build_model
        build_model(gs)   # the gears, then the kit built round them and the build volume, as scad judges them
    else:
        from generator.kit.build import kit_of
        kit_of(design_of(gs)).check_geometry()   # the gears' geometry and the kit's parts round them
    return gs


_SHELL_SAFE = re.compile(r"[\w@%+=:,./-]+")
_SHELL_ESCAPES = {"\\": "\\\\", "'": "\\'", "\n": "\\n", "\t": "\\t", "\r": "\\r"}


def shell_word(text: str) -> str:
    """`text` as one word a POSIX shell (bash, zsh for $'...') reads back exactly: as it is where it is
    plain, in '...' otherwise, and as $'...' with escapes where it holds a control character (a
    newline in a --set value), so the "regenerate with" line is one line that runs what ran."""
    if _SHELL_SAFE.fullmatch(text):
        return text
    if not any(ord(c) < 0x20 or 0x7f <= ord(c) <= 0x9f or c in "\u2028\u2029" for c in text):
        return "'" + text.replace("'", "'\"'\"'") + "'"
    out = []
    for c in text:
        if c in _SHELL_ESCAPES:
            out.append(_SHELL_ESCAPES[c])
        elif ord(c) < 0x20 or ord(c) == 0x7f:
            out.append(f"\\x{ord(c):02x}")
        elif 0x80 <= ord(c) <= 0x9f or c in "\u2028\u2029":
            out.append(f"\\u{ord(c):04x}")
        else:
            out.append(c)
    return "$'" + "".join(out) + "'"


def _check_out_file(path: str, suffixes: tuple[str, ...], option: str) -> Path:
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise UserError(f"{option}: the file name must end in {' or '.join(suffixes)}, got {path!r}")
    if p.is_dir():
        raise UserError(f"{option}: {path!r} is a folder; give a file name")
    if p.parent != Path("") and not p.parent.is_dir():
        raise UserError(f"{option}: folder {str(p.parent)!r} does not exist")
    return p


def _check_out_dir(path: str, option: str = "--out") -> Path:
    """An output folder: refused at once (before any slow work) if it cannot be one.

    Whether hdgear may write into it (new, empty, or its manifest) is decided by
    :class:`generator.foundation.fileio.OutputFolder` when it writes.
    """
    if path == "":
        raise UserError(f"{option}: empty; give the output folder, e.g. {option} out/demo "
                        f"(hdgear does not write into the current folder unasked)")
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise UserError(f"{option}: {path!r} exists and is not a folder")
    for parent in p.parents:
        if parent.exists():
            if not parent.is_dir():
                raise UserError(f"{option}: {str(parent)!r} is not a folder")
            break
    return p


# --- commands ----------------------------------------------------------------------------
def cmd_perimeters(args) -> int:
    from generator.analysis.perimeters import perimeter_table
    table = perimeter_table(_load(args, full=False))
    if args.format == "json":
        print(_json(table))
        return 0
    rows = [{"type": k, **v} for k, v in table.items()]
    print(_table(rows, [("type", "wave generator", ""), ("pre_mm", "pre-deformation (mm)", ".6f"),
                        ("post_mm", "post-deformation (mm)", ".6f"), ("elongation_pct", "elongation (%)", ".5f")]))
    return 0


def cmd_teeth(args) -> int:
    gs = _load(args, full=False)
    from generator.analysis.teeth import tooth_table
    result = tooth_table(gs, method=args.method, phase_deg=args.phase)
    if args.format == "json":
        print(_json(result))
    elif args.format == "csv":
        print(_csv(result["teeth"]))
    else:
        print(f"# {gs.name}: {gs['wave_generator.type']}, {args.method}, phase {args.phase:g} deg, "
              f"perimeter {result['perimeter_mm']:.6f} mm")
        print(_table(result["teeth"], [("index", "index", "d"), ("theta_deg", "theta (deg)", ".6f"),
                                       ("x_mm", "x (mm)", ".4f"), ("y_mm", "y (mm)", ".4f"),
                                       ("lambda_deg", "lambda (deg)", ".6f")]))
    return 0


def cmd_compare(args) -> int:
    gs = _load(args, full=False)
    from generator.analysis.compare import compare_methods
    from generator.outputs.compare_plot import plot_deviations
    plot = _check_out_file(args.plot, (".png", ".svg"), "--plot") if args.plot else None
    result = compare_methods(gs)
    if plot:
        plot_deviations(result, plot)
    if args.format == "json":
        print(_json(result))
        return 0
    print(f"# {gs.name}: {gs['wave_generator.type']}, z1 = {gs.z1}, deviations from equal-arc placement")
    rows = [{"method": k, **v} for k, v in result["summary"].items()]
    print(_table(rows, [("method", "method", ""),
                        ("max_angle_deviation_deg", "max |dtheta| (deg)", ".6f"),
                        ("max_angle_at_deg", "at theta0 (deg)", ".3f"),
                        ("max_arc_deviation_mm", "max |ds| (mm)", ".6f"),
                        ("max_arc_at_deg", "at theta0 (deg)", ".3f")]))
    if plot:
        print(f"plot: {plot}")
    return 0


def cmd_scad(args) -> int:
    gs = _load(args)
    from generator.outputs.scad import emit
    from generator.kit.build import build_model
    words = ["hdgear", "scad", args.config, "--out", args.out, *(w for s in args.set or [] for w in ("--set", s))]
    command = " ".join(shell_word(w) for w in words)
    out = _check_out_dir(args.out)
    model = build_model(gs, command)
    # how the folder was made, for `make OUT=` (scripts/recipe.py): the config as given and where it is
    recipe = {"config": args.config, "config_path": str(Path(args.config).resolve()), "set": list(args.set or []),
              "version": __version__}
    files = emit(model, out, force=args.force, recipe=recipe)
    for f in files:
        print(f)
    for w in model.meta.get("warnings", []):
        print(f"hdgear: warning: {w}", file=sys.stderr)
    _say_verdict(gs)
    return 0


def cmd_bundle(args) -> int:
    from generator.outputs.bundle import write_bundles
    out = Path(args.folder)
    if not out.is_dir():
        raise UserError(f"FOLDER: {args.folder!r} is not a folder; give an output folder of `hdgear scad`, "
                        f"e.g. out/demo")
    for f in write_bundles(out, args.part or None):
        print(f)
    return 0


#: The CAD kernel's modules `hdgear step` needs (requirements-step.txt, `make step-kernel`).
STEP_KERNEL = ("build123d", "OCP")


def _step_kernel_missing() -> str | None:
    """The first of the CAD kernel's modules that is not installed, or None (before any slow work)."""
    import importlib.util
    for name in STEP_KERNEL:
        try:
            if importlib.util.find_spec(name) is None:
                return name
        except (ImportError, ValueError):
            return name
    return None


def cmd_step(args) -> int:
    out = _check_out_dir(args.out)
    gs = _load(args)          # the user's fields first, kernel or not
    missing = _step_kernel_missing()
    if missing:
        raise UserError(f"step: the CAD kernel is not installed ({missing} is missing); install it with "
                        f"`make step-kernel` (requirements-step.txt into .venv/, about a minute and 1.2 GB)")
    from generator.kit.build import build_model
    from generator.outputs.step import write
    paths, st = write(build_model(gs), out, force=args.force)
    for f in paths:
        print(f)
    for name, dev in st.fits.items():
        print(f"hdgear: {name}: flank B-spline within {dev * 1e3:.4f} um of the exact flank (sampled between "
              f"the interpolation points)", file=sys.stderr)
    return 0


def cmd_plates(args) -> int:
    out = _check_out_dir(args.out)
    if not out.is_dir():
        raise UserError(f"--out: {args.out!r} is not a folder; give the output folder of `hdgear scad` whose "
                        f"parts are rendered (make stl OUT=...), e.g. --out out/demo")
    gs = _load(args)
    if not gs.printed:
        raise UserError("gear_set.manufacture: plates are the printed kit's, and a machined gear set "
                        "(manufacture = \"machined\") has none; allowed: \"printed\"")
    from generator.kit.build import build_model
    from generator.outputs.plates import write_plates
    for f in write_plates(build_model(gs), out, force=args.force):
        print(f)
    return 0


def cmd_bom(args) -> int:
    gs = _load(args)
    if not gs.printed:
        raise UserError(f"gear_set.manufacture: {args.command} is the printed kit's, and a machined gear set "
                        f"(manufacture = \"machined\") has none; allowed: \"printed\" (hdgear scad writes a "
                        f"machined set's gears)")
    _say_verdict(gs)
    from generator.outputs.bom import bom, bom_csv, bom_json, bom_markdown
    from generator.kit.build import build_model
    rows = bom(build_model(gs))
    if args.format == "json":
        print(bom_json(rows), end="")
    elif args.format == "csv":
        print(bom_csv(rows), end="")
    elif args.format == "markdown":
        print(bom_markdown(rows), end="")
    else:
        print(f"# {gs.name}: what to print, what to buy, the tools and the electronics (optional)")
        shown = [{**r, "item": r["item"] + (" (optional)" if r["optional"] else "")} for r in rows]
        print(_table(shown, [("section", "section", ""), ("qty", "qty", "d"), ("item", "item", ""),
                             ("designation", "designation", ""), ("spec", "spec", "")]))
    return 0


def cmd_placements(args) -> int:
    gs = _load(args)
    if not gs.printed:
        raise UserError(f"gear_set.manufacture: {args.command} is the printed kit's, and a machined gear set "
                        f"(manufacture = \"machined\") has none; allowed: \"printed\" (hdgear scad writes a "
                        f"machined set's gears)")
    _say_verdict(gs)
    from generator.kit.build import build_model
    from generator.outputs.part_placements import placements
    model = build_model(gs)
    rows = placements(model, args.phase)
    if args.format == "json":
        print(_json(rows))
        return 0
    print(f"# {gs.name}: where each part sits at wave generator angle {_number(args.phase, 'g')} deg (output at "
          f"{_number(-args.phase / model.ratio, '.4f')} deg); files relative to the output folder, z = the gear axis")
    table = []
    for r in rows:
        m = r["matrix"]
        table.append({"name": r["name"], "kind": r["kind"], "file": r["file"],
                      "flip": "yes" if m[2][2] < 0 else "no", "z": m[2][3],
                      "turn": math.degrees(math.atan2(m[1][0], m[0][0])),   # also turned over: flip about x first
                      "x": m[0][3], "y": m[1][3], "on_axis": "yes" if r["on_axis"] else "no"})
    print(_table(table, [("name", "part", ""), ("kind", "kind", ""), ("file", "file", ""), ("flip", "turned over", ""),
                         ("turn", "turn (deg)", ".4f"), ("x", "x (mm)", ".3f"), ("y", "y (mm)", ".3f"),
                         ("z", "z (mm)", ".3f"), ("on_axis", "on axis", "")]))
    return 0


def cmd_backlash(args) -> int:
    gs = _load(args)
    _say_verdict(gs)
    from generator.design import mesh_state
    from generator.outputs.mesh_plot import backlash_plot
    plot = _check_out_file(args.plot, (".png", ".svg", ".pdf"), "--plot") if args.plot else None
    state = mesh_state(gs, args.phase)
    result = state.to_dict()
    if plot:
        backlash_plot(gs, plot, args.phase, state=state)
    if args.format == "json":
        print(_json(result))
        return 0
    cols = ["index", "theta_deg", "engaged", "backlash_left_mm", "backlash_right_mm", "min_radius_mm"]
    rows = [{k: r[k] for k in cols} for r in result["teeth"]]
    if args.format == "csv":
        print(_csv(rows))
        return 0
    cs = result["circular_spline"]
    print(f"# {gs.name}: {result['wave_generator']}, phase {args.phase:g} deg, {_cs_label(cs)}; "
          f"{result['engaged_count']} teeth engaged, {result['interfering_count']} interfering")
    for r in rows:
        r["engaged"] = "yes" if r["engaged"] else "no"
    print(_table(rows, [("index", "index", "d"), ("theta_deg", "theta (deg)", ".4f"), ("engaged", "engaged", ""),
                        ("backlash_left_mm", "left (mm)", ".5f"), ("backlash_right_mm", "right (mm)", ".5f"),
                        ("min_radius_mm", "at radius (mm)", ".4f")]))
    if result["min_backlash_mm"] is not None:
        print(f"smallest backlash {result['min_backlash_mm']:.5f} mm on tooth {result['min_tooth']} "
              f"({result['min_side']} flank, radius {result['min_radius_mm']:.4f} mm)")
    if plot:
        print(f"plot: {plot}")
    return 0


def _cs_label(cs: dict, fmt: str = ".6f") -> str:
    """x2 = ... for an involute circular spline; the conjugate ring's teeth otherwise."""
    from generator.design import ring_label
    return ring_label(cs, fmt)


def _say_verdict(gs) -> None:
    """One line where ``check`` would condemn the gear set's mesh: every command that builds or measures
    it says as much (the files are still written, for study)."""
    from generator.design import verdict
    line = verdict(gs)
    if line:
        print(f"hdgear: warning: hdgear check refuses this gear set: {line}", file=sys.stderr)


def cmd_check(args) -> int:
    gs = _load(args)
    if args.scad is not None:   # the folder's part files as edited: their asserts between the parts
        from generator.outputs.scad_check import evaluate
        found = evaluate(Path(args.scad))
        bad = [(f, p) for f, p in found if p is not None]
        for f, p in bad:
            print(f"SCAD: {Path(args.scad) / f}: {p}", file=sys.stderr)
        if bad:
            print(f"SCAD: {len(bad)} of the {len(found)} part files in {Path(args.scad) / 'print'} stop or warn in OpenSCAD "
                  f"(an edit that breaks a fit is refused there, naming both parts)", file=sys.stderr)
            return 1
        print(f"SCAD: the {len(found)} part files in {Path(args.scad) / 'print'} evaluate in OpenSCAD without an "
              f"assertion or warning")
    from generator.design.gear_design import design_of
    from generator.kit.build import kit_of
    advice = kit_of(design_of(gs)).material_advice()
    if advice:
        print(f"hdgear: warning: {advice}", file=sys.stderr)
    from generator.design import check
    ok, s = check(gs, args.phases)
    cs = s["circular_spline"]
    print(f"{gs.name}: {s['wave_generator']} wave generator, {_cs_label(cs)}, "
          f"{s['phases']} phases over a revolution, {s['engaged_min']}-{s['engaged_max']} teeth engaged")
    if s["min_backlash_mm"] is not None:
        print(f"smallest backlash {s['min_backlash_mm'] * 1e3:.3f} um at phase {s['min_phase_deg']:g} deg, "
              f"tooth {s['min_tooth']} (theta {s['min_theta_deg']:.3f} deg, {s['min_side']} flank, "
              f"radius {s['min_radius_mm']:.4f} mm)")
    from generator.design import mesh_verdict
    condemned = mesh_verdict(s)
    if s["engaged_max"] == 0:
        print(condemned, file=sys.stderr)
        return 1
    from generator.analysis.strain import strain_summary
    st = strain_summary(gs)
    print(f"peak bending strain {st['peak_strain_pct']:.3f} % at {st['peak_theta_deg']:.2f} deg "
          f"({st['material']}: allowable {st['allowable_pct']:.2f} %)"
          + ("" if st["ok"] else "  EXCEEDED"))
    ring_ok = _print_ring_set(gs, args.phases, _cs_label(cs))
    if not ok:
        print(condemned, file=sys.stderr)
        return 1
    if not st["ok"]:
        print("WARNING: the flexspline's bending strain exceeds the material's allowable cyclic strain",
              file=sys.stderr)
        return 1
    if not ring_ok:
        print("RING SET: a listed wave generator interferes, or keeps less than circular_spline.min_backlash, "
              "in the one set of rings", file=sys.stderr)
        return 1
    if args.rate:   # a second or two of finite elements: asked for (hdgear rate gives the whole table)
        from generator.ratings.rate import lowest_limit
        try:
            print(lowest_limit(design_of(gs)))   # hdgear rate's last line, at the coarser check level
        except HdgearError as e:
            print(f"lowest limit: not rated ({e})")
    print("OK: no tooth interferes" + (f" (any of the {len(gs.wave_types)} wave generators in the one set of rings)"
                                       if len(gs.wave_types) > 1 else ""))
    return 0


def _positive(name: str, hi: float):
    """An argparse type: a number above 0 and at most hi."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            v = math.nan
        if not (math.isfinite(v) and 0 < v <= hi):
            raise argparse.ArgumentTypeError(f"must be a number above 0 and at most {hi:g} {name}, got {text!r}")
        return v
    return parse


def _measured(path: str) -> dict:
    """A measured-figures file: TOML with numbers under [measured] named as the rows (ratcheting_torque, ...)."""
    import tomllib
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except OSError as e:
        raise UserError(f"--measured: cannot read {path!r} ({e.strerror or e})") from None
    except tomllib.TOMLDecodeError as e:
        raise UserError(f"--measured: {path!r} is not TOML ({e})") from None
    meas = data.get("measured")
    if not isinstance(meas, dict):
        raise UserError(f"--measured: {path!r} needs a [measured] table, e.g. ratcheting_torque = 12.5")
    for k, v in meas.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise UserError(f"--measured: measured.{k}: must be a number (in the row's unit), got {v!r}")
    return meas


def cmd_rate(args) -> int:
    # The design's checks only (no printed kit): a machined design is rated too.
    from generator.config.reader import load_config
    from generator.design.gear_design import design_of
    from generator.ratings.rate import rate
    from generator.ratings.table import CAVEAT, attach_measured, measured_key, table_rows
    meas = _measured(args.measured) if args.measured else {}
    gs = load_config(args.config, args.set or [])
    d = design_of(gs).check()
    r = rate(d, torque=args.torque, speed_rpm=args.speed, life_h=args.life)
    unknown = attach_measured(r, meas)
    if unknown:
        raise UserError(f"--measured: measured.{unknown[0]}: not a row; allowed: "
                        f"{', '.join(measured_key(x['row']) for x in r['rows'])}")
    arm_text = None
    if gs.printed and gs["kit.measuring"]:   # the printed kit's torque arm, at the most the drive carries (generator/ratings/arm.py)
        from generator.ratings.arm import arm_line, kit_arm
        r["torque_arm"] = kit_arm(gs, r)          # None where the kit does not build
        arm_text = arm_line(r["torque_arm"]) if r["torque_arm"] else None
    if args.format == "json":
        print(_json(r))
        return 0
    print(f"# {gs.name}: {r['material']} flexspline, {r['wave_generator']} wave generator "
          f"({r['elements']} finite elements)")
    cols = [("row", "rating", ""), ("value", "value", ""), ("unit", "unit", "")]
    if meas:
        cols.append(("measured", "measured", ""))
    print(f"# {CAVEAT}")
    print(_table(table_rows(r), cols + [("limit", "set by", "")]))
    if arm_text:
        print(arm_text)
    print(r["lowest_line"])
    return 0


def _print_ring_set(gs, phases: int, label: str) -> bool:
    """With several kit.wave_generators: one line per listed type, its backlash and strain in the one set
    of rings; True where each meshes without interference and keeps min_backlash."""
    if len(gs.wave_types) < 2:
        return True
    from generator.design import auto_profile_shift, ring_set_check
    from generator.design.gear_design import design_of
    rule = auto_profile_shift(gs) if design_of(gs).auto is not None and not design_of(gs).conjugate else None
    how = f", x2 from the {rule['decided_by']}" if rule and "decided_by" in rule else ""
    print(f"one set of rings for {len(gs.wave_types)} wave generators ({label}"
          f", width {gs['flexspline.width']:g} mm{how}):")
    good = True
    for r in ring_set_check(gs, phases):
        b = "none engaged" if r["min_backlash_mm"] is None else f"{r['min_backlash_mm'] * 1e3:.3f} um"
        verdict = "OK" if r["ok"] and r["backlash_ok"] else ("INTERFERES" if not r["ok"] else "BELOW min_backlash")
        good &= r["ok"] and r["backlash_ok"]
        print(f"  {r['type']:<12} smallest backlash {b} (min_backlash {r['target_mm'] * 1e3:g} um), "
              f"{r['engaged'][0]}-{r['engaged'][1]} teeth engaged, peak strain {r['peak_strain_pct']:.3f} % "
              f"(allowable {r['allowable_pct']:.2f} %): {verdict}")
    return good


def cmd_mesh(args) -> int:
    gs = _load(args)
    from generator.outputs.mesh_plot import mesh_picture
    out = _check_out_file(args.out, (".png", ".svg", ".pdf"), "--out")
    mesh_picture(gs, out, args.phase, args.span)
    print(out)
    return 0


def cmd_report(args) -> int:
    gs = _load(args)
    from generator.outputs.report import write_report
    out = _check_out_dir(args.out)
    result = write_report(gs, out, args.phases, force=args.force, ratings=not args.no_ratings)
    for f in result["files"]:
        print(f)
    return 0


# --- parser ------------------------------------------------------------------------------
#: What argparse takes for a negative number (not an option): also -1e6, -1.5E+3, -inf, -nan, so
#: that `--phase -1e6` parses (argparse's own pattern knows only -12 and -1.5).
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.IGNORECASE)


class _Parser(argparse.ArgumentParser):
    """argparse, but every mistake is one line: ``hdgear: error: <what>: <what is allowed>``, exit 2."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def _commands(self) -> list[str]:
        return [name for a in self._actions if isinstance(a, argparse._SubParsersAction) for name in a.choices]

    def _options(self) -> list[str]:
        return [a.option_strings[-1] for a in self._actions if a.option_strings and a.help != argparse.SUPPRESS]

    def parse_args(self, args=None, namespace=None):
        self._argv = list(sys.argv[1:] if args is None else args)
        ns, extras = self.parse_known_args(args, namespace)
        if extras:
            sub = getattr(ns, "command", None)
            where = self._subparser(sub) if sub else self
            allowed = ", ".join(where._options())
            self.error(f"{where.prog}: unknown option or extra argument {extras[0]!r}; allowed options: {allowed}")
        return ns

    def _subparser(self, name: str) -> "_Parser":
        for a in self._actions:
            if isinstance(a, argparse._SubParsersAction) and name in a.choices:
                return a.choices[name]
        return self

    def error(self, message: str):
        message = " ".join(message.split())          # argparse may wrap; we print one line
        commands = ", ".join(self._commands())
        m = re.match(r"argument (\S+): invalid choice: '?([^'\s]*)'?", message)
        if m and commands:
            message = f"command: must be one of {commands}, got {m.group(2)!r}"
        elif message.startswith("the following arguments are required:"):
            missing = message.split(":", 1)[1].strip().replace("config", "the gear set file (config)")
            # An unknown option before any command: name it (argparse only sees no command).
            known = {o for a in self._actions for o in a.option_strings}
            bogus = [t for t in getattr(self, "_argv", []) if t.startswith("-") and t.split("=", 1)[0] not in known]
            if missing.startswith("COMMAND") and commands and bogus:
                message = (f"{self.prog}: unknown option {bogus[0]!r}; allowed options: {', '.join(self._options())}; "
                           f"then a command, one of {commands}")
            elif missing.startswith("COMMAND") and commands:
                message = f"{self.prog}: missing the command, one of {commands} (e.g. hdgear check examples/demo.toml)"
            else:
                message = f"{self.prog}: missing {missing} (e.g. {self.prog} examples/demo.toml" + \
                          (" --out DIR)" if "--out" in missing else ")")
        else:
            m = re.match(r"argument ([^:]+): (.*)$", message)
            if m:
                name = m.group(1).split("/")[-1]
                message = f"{name}: {m.group(2)}"
        self.exit(EXIT_USAGE, f"hdgear: error: {message}\n")


def _choice(*values: str):
    """An argparse type: one of `values` (one line naming them all when it is not)."""
    allowed = ", ".join(values[:-1]) + f" or {values[-1]}" if len(values) > 1 else values[0]

    def parse(text: str) -> str:
        if text not in values:
            raise argparse.ArgumentTypeError(f"must be {allowed}, got {text!r}")
        return text
    return parse


def _format(*values: str) -> dict:
    return {"type": _choice(*values), "default": values[0], "metavar": "{" + ",".join(values) + "}"}


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", help="gear set TOML file, e.g. examples/paper.toml")
    p.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="override a config field, e.g. --set wave_generator.type=elliptical (repeatable)")


def _degrees(lo: float, hi: float, lo_open: bool = False):
    """An argparse type: a number of degrees in [lo, hi] (or (lo, hi])."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            v = math.nan
        if not (math.isfinite(v) and (v > lo if lo_open else v >= lo) and v <= hi):
            rng = f"above {lo:g} and up to {hi:g}" if lo_open else f"from {lo:g} to {hi:g}"
            raise argparse.ArgumentTypeError(f"must be a number of degrees {rng}, got {text!r}")
        return v
    return parse


#: Wave generator angles: any turn, within a million degrees (beyond, float turns lose precision).
_phase = _degrees(-1e6, 1e6)


def _count(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number from 1 to 3600, got {text!r}") from None
    if not 1 <= v <= 3600:
        raise argparse.ArgumentTypeError(f"must be a whole number from 1 to 3600, got {text!r}")
    return v


def build_parser() -> argparse.ArgumentParser:
    from generator.geometry.tooth_placement import METHODS   # numpy: imported here, after the --version shortcut in main()

    ap = _Parser(prog="hdgear", description="Harmonic drive gears in their assembled, deformed state.")
    ap.add_argument("--version", action="version", version=f"hdgear {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("perimeters", help="perimeter of the deformed neutral curve for all five wave generators")
    _common(p)
    p.add_argument("--format", **_format("table", "json"))
    p.set_defaults(func=cmd_perimeters)

    p = sub.add_parser("teeth", help="tooth positions and rotations on the deformed neutral curve")
    _common(p)
    p.add_argument("--method", type=_choice(*METHODS), default="equal-arc", metavar="{" + ",".join(METHODS) + "}")
    p.add_argument("--phase", type=_phase, default=0.0, metavar="DEG", help="wave generator angle (deg)")
    p.add_argument("--format", **_format("table", "csv", "json"))
    p.set_defaults(func=cmd_teeth)

    p = sub.add_parser("compare", help="compare equal-arc, exact and approximate tooth placement")
    _common(p)
    p.add_argument("--format", **_format("table", "json"))
    p.add_argument("--plot", metavar="FILE.png", help="write a plot of the deviations against theta")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("scad", help="write the OpenSCAD files of a gear set")
    _common(p)
    p.add_argument("--out", required=True, metavar="DIR",
                   help="output folder: new, empty, or one hdgear wrote (it keeps .hdgear-manifest.json there)")
    p.add_argument("--force", action="store_true",
                   help="regenerate files edited by hand too (each edited version is kept as NAME.edited.scad)")
    p.set_defaults(func=cmd_scad)

    p = sub.add_parser("bundle", help="one self-contained .scad per part (no include/use), for online customizers")
    p.add_argument("folder", metavar="FOLDER", help="an output folder of `hdgear scad` (e.g. out/demo)")
    p.add_argument("--part", action="append", metavar="NAME",
                   help="only this part (again for more); default: every part in FOLDER/parts.mk")
    p.set_defaults(func=cmd_bundle)

    p = sub.add_parser("step", help="STEP files of the gears from a CAD kernel (build123d), for CAD and CAM "
                       "(needs `make step-kernel`)")
    _common(p)
    p.add_argument("--out", required=True, metavar="DIR",
                   help="output folder: new, empty, or one hdgear wrote; the files go to DIR/step/")
    p.add_argument("--force", action="store_true",
                   help="regenerate STEP files edited by hand too (each edited version kept as NAME.edited.step)")
    p.set_defaults(func=cmd_step)

    p = sub.add_parser("plates", help="the printable parts on as few plates as fit, a PrusaSlicer project each")
    _common(p)
    p.add_argument("--out", required=True, metavar="DIR",
                   help="the output folder of `hdgear scad` with its parts rendered (make stl); "
                        "the projects go to DIR/plates/")
    p.add_argument("--force", action="store_true",
                   help="regenerate plates edited by hand too (each edited version kept as NAME.edited.3mf)")
    p.set_defaults(func=cmd_plates)

    p = sub.add_parser("bom", help="bill of materials of the printed kit: parts to print, hardware to buy")
    _common(p)
    p.add_argument("--format", **_format("table", "csv", "json", "markdown"))
    p.set_defaults(func=cmd_bom)

    p = sub.add_parser("placements", help="where every printed and bought part sits in the assembled drive "
                       "(file and 4x4 matrix)")
    _common(p)
    p.add_argument("--phase", type=_phase, default=0.0, metavar="DEG", help="wave generator angle (deg)")
    p.add_argument("--format", **_format("table", "json"))
    p.set_defaults(func=cmd_placements)

    p = sub.add_parser("backlash", help="backlash of every flexspline tooth at one wave generator angle")
    _common(p)
    p.add_argument("--phase", type=_phase, default=0.0, metavar="DEG", help="wave generator angle (deg)")
    p.add_argument("--format", **_format("table", "csv", "json"))
    p.add_argument("--plot", metavar="FILE.png", help="write a plot of the backlash per tooth")
    p.set_defaults(func=cmd_backlash)

    p = sub.add_parser("check", help="sweep a revolution; exit 1 if any tooth interferes or the wall overstrains")
    _common(p)
    p.add_argument("--phases", type=_count, default=72, metavar="N", help="wave generator angles (default 72)")
    p.add_argument("--rate", action="store_true",
                   help="also name the lowest limit of hdgear rate (its finite elements at a coarser level, ~1.5 s)")
    p.add_argument("--scad", metavar="OUT",
                   help="first evaluate the part files in OUT/print/ (hdgear scad's folder, hand edits and all) in "
                        "OpenSCAD; exit 1 if one stops on an assert (an edit that breaks a fit) or warns")
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("rate", help="what the drive carries: ratcheting, buckling, stresses, rated torque, "
                       "bearing life, stiffness, lost motion (docs/ratings.md)")
    _common(p)
    p.add_argument("--format", **_format("text", "json"))
    p.add_argument("--torque", type=_positive("N m", 1e6), default=None, metavar="N_M",
                   help="output torque for the stress and bearing rows (default: the rated torque)")
    p.add_argument("--speed", type=_positive("rpm", 1e5), default=2000.0, metavar="RPM", help="input speed (rpm)")
    p.add_argument("--life", type=_positive("h", 1e7), default=7000.0, metavar="H", help="life for the rated torque (h)")
    p.add_argument("--measured", metavar="FILE.toml", help="measured figures to print beside the predictions")
    p.set_defaults(func=cmd_rate)

    p = sub.add_parser("mesh", help="picture of the long-axis meshing region with backlash values")
    _common(p)
    p.add_argument("--out", required=True, metavar="FILE.svg|.png")
    p.add_argument("--phase", type=_phase, default=0.0, metavar="DEG")
    p.add_argument("--span", type=_degrees(0, 90, lo_open=True), default=8.0, metavar="DEG",
                   help="half-width of the window (deg), up to 90")
    p.set_defaults(func=cmd_mesh)

    p = sub.add_parser("report", help="one-page report (Markdown, HTML and figures)")
    _common(p)
    p.add_argument("--out", required=True, metavar="DIR",
                   help="output folder: new, empty, or one hdgear wrote (it keeps .hdgear-manifest.json there)")
    p.add_argument("--phases", type=_count, default=72, metavar="N")
    p.add_argument("--force", action="store_true",
                   help="regenerate report files edited by hand too (each edited version kept as NAME.edited.*)")
    p.add_argument("--no-ratings", action="store_true",
                   help="leave out hdgear rate's table and figures (their finite elements take a few seconds)")
    p.set_defaults(func=cmd_report)
    return ap


def main(argv: list[str] | None = None) -> int:
    if (sys.argv[1:] if argv is None else argv) == ["--version"]:   # answered before numpy is imported
        print(f"hdgear {__version__}")
        return 0
    parser = build_parser()
    args = parser.parse_args(argv)  # a mistake: one line and SystemExit(2)
    try:
        return args.func(args)
    except (HdgearError, UserError) as e:
        print(f"hdgear: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # e.g. `hdgear teeth ... | head`
        return 0
    except KeyboardInterrupt:  # an output folder is left as it was (generator.foundation.fileio.OutputFolder)
        print("hdgear: interrupted", file=sys.stderr)
        return 130
    except OSError as e:  # writing an output the user named: no space, no permission, ...
        # the user's file, never hdgear's staging copy of it (generator.foundation.fileio.OutputFolder)
        name = _STAGED.sub("/", str(e.filename)) if e.filename else ""
        where = f"{name}: " if name else ""
        print(f"hdgear: error: {where}cannot write ({e.strerror or e})", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
