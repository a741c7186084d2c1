"""Write a gear model out as OpenSCAD files (jinja2 templates), all or nothing. Computes no geometry.

The output folder is self-contained: the hand-written library files the
generated files use are copied beside them, so the folder renders anywhere.
"""

from __future__ import annotations

import functools
import math
import posixpath
import re
import sys
from pathlib import Path

import jinja2
import numpy as np

from generator.foundation import layout
from generator.foundation.fileio import OutputFolder
from generator.kit.model import GearModel
from generator.foundation.catalogue import SCREWS
from generator.kit.housing import INSERT, LEDGE_TIP, MOTOR_TIP, NEMA17
from generator.kit.parts.hardware import minor_diameter
from generator.kit.parts.input import crank_dims, knob_dims
from generator.kit.parts.measuring import measuring_dims
from generator.kit.parts import (RING_SET, SWAPPED, Kind, guide_steps, part, parts, parts_for, swapped_files,
                                 swapped_name)
from generator.outputs.bom import bom_files
from generator.outputs.part_placements import HOLE_SIDES, hardware_files

ROOT = Path(__file__).resolve().parents[2]
TEMPLATES = ROOT / "templates"
LIBRARY = ROOT / "scad"

#: The gear set's numbers, included by every file that needs them.
DATA_FILE = layout.DATA_FILE
_INCLUDE = re.compile(r"^[ \t]*(?:use|include)[ \t]*<([^>\n]+)>", re.M)


def scad_parts(gs=None) -> tuple[str, ...]:
    """Every part with a generated .scad file (printed and assembled), in listing order (generator/kit/parts/);
    with a gear set, those it is built with (a machined set's: the gears alone)."""
    ps = parts(Kind.PRINTED, Kind.ASSEMBLED) if gs is None else parts_for(gs, Kind.PRINTED, Kind.ASSEMBLED)
    return tuple(p.name for p in ps)


def library_files(gs=None) -> tuple[str, ...]:
    """The SCAD library files the output folder needs, sorted: those the parts' records name (the gear
    set's parts, :func:`scad_parts`), and what those include or use in turn (read from the files in scad/)."""
    todo = [f for p in (parts() if gs is None else parts_for(gs)) for f in p.library]
    seen: set[str] = set()
    while todo:
        f = todo.pop()
        if f not in seen:
            seen.add(f)
            todo += _INCLUDE.findall((LIBRARY / f).read_text())
    return tuple(sorted(seen))


def make_fragment(extra: tuple[str, ...] = (), gs=None) -> str:
    """``parts.mk``, the Makefile's part lists (its ``-include``), from the part records (and `extra`
    printed files: each listed wave generator's parts, :func:`generator.kit.parts.swapped_files`)."""
    def names(ps):
        return " ".join([p.name for p in ps] + (list(extra) if ps and ps[0].kind is Kind.PRINTED else []))
    def of(*kinds):
        return parts(*kinds) if gs is None else parts_for(gs, *kinds)
    made = [p for p in of(Kind.ASSEMBLED) if p.mesh]
    return ("# The part lists for the Makefile, written by `hdgear scad` from the part records\n"
            "# (generator/kit/parts/): do not edit, they are written again.\n"
            f"PRINTS := {names(of(Kind.PRINTED))}\n"
            f"ASSEMBLED := {names(of(Kind.ASSEMBLED))}\n"
            f"ASSEMBLED_MESHES := {names(made)}\n"
            f"LIBFILES := {' '.join(library_files(gs))}\n"
            f"PROFILES := {' '.join(sorted(p.name for p in of() if p.profile_2d))}\n"
            # the dimensions two printed parts share: every part's render needs it (a printed kit's only)
            f"FITS := {layout.FITS_FILE if gs is None or gs.printed else ''}\n")

def _decimals(precision: float) -> int:
    return max(0, int(round(-math.log10(precision))))


def format_number(v: float, decimals: int) -> str:
    """A number rounded to `decimals` places, without trailing zeros or '-0'.

    A NaN or infinity is a bug upstream; refuse it rather than write it into a file.
    """
    if not math.isfinite(v):
        raise ValueError(f"refusing to emit a non-finite number ({v}) into SCAD")
    s = f"{float(v):.{decimals}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


class Escaped(str):
    """Text fit for a generated file as it is: made by :func:`scad_escape` or by our own formatters."""


#: Characters that would end a `//` comment or a string's line, or hide in one: every C0 control,
#: DEL, and the C1 and Unicode line breaks.
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]")
_STRING_ESCAPES = {"\n": "\\n", "\t": "\\t", "\r": "\\r"}


def scad_escape(text, in_string: bool = False) -> Escaped:
    r"""The one way a value typed by a user (a path, a --set, a name) reaches a generated file.

    In a ``//`` comment (``in_string=False``) every control character and line break is written
    as its escape (``\n``, ``\t``, ``\r``, ``\x1b``, ``\u2028``), so the comment cannot end early
    and the rest become code; in a ``"..."`` string (``in_string=True``) ``\`` and ``"`` are escaped
    too, with OpenSCAD's own string escapes. Text without such characters is unchanged.
    """
    text = str(text)
    if in_string:
        text = text.replace("\\", "\\\\").replace('"', '\\"')

    def esc(m):
        c = m[0]
        if c in _STRING_ESCAPES:
            return _STRING_ESCAPES[c]
        return f"\\x{ord(c):02x}" if ord(c) < 0x80 else f"\\u{ord(c):04x}"
    return Escaped(_CONTROL.sub(esc, text))


def _finalize(value):
    """Every `{{ }}` of a template: a text with a control character that no escaping or formatter
    made is a value that escaped :func:`scad_escape`: refuse it rather than write it."""
    if isinstance(value, str) and not isinstance(value, Escaped) and _CONTROL.search(value):
        raise ValueError(f"refusing to write a control character into SCAD unescaped: {value[:60]!r}")
    return value


def format_rows(rows, decimals, per_line: int = 6, indent: str = "    ") -> str:
    """An OpenSCAD list of lists, a few rows per line (decimals: one int or one per column)."""
    rows = np.asarray(rows, float)
    cols = rows.shape[1]
    decs = [decimals] * cols if isinstance(decimals, int) else list(decimals)
    items = ["[" + ", ".join(format_number(r[j], decs[j]) for j in range(cols)) + "]" for r in rows]
    lines = [", ".join(items[i:i + per_line]) for i in range(0, len(items), per_line)]
    return Escaped("[\n" + ",\n".join(indent + ln for ln in lines) + "\n]")


def slider_step(v: float, preferred: float, decimals: int = 4) -> str:
    """A Customizer slider step that holds the default v: `preferred` if v lies on its grid
    (from 0), else the coarsest power of ten below it that does (a slider moves a default that
    is off its grid as soon as it is touched)."""
    finer = sorted({m * 10.0 ** -k for m in (5, 2, 1) for k in range(0, decimals + 1)}, reverse=True)
    steps = [preferred] + [st for st in finer if st < preferred]
    for st in steps:
        q = v / st
        if abs(q - round(q)) < 1e-6:
            return format_number(st, decimals + 1)
    return format_number(10.0 ** -decimals, decimals + 1)


@functools.lru_cache(maxsize=1)
def _env() -> jinja2.Environment:
    """The template environment, built once per process (templates are compiled on first use)."""
    # a record's template is a name in templates/ or an absolute path (a part defined outside the package)
    loader = jinja2.ChoiceLoader([jinja2.FileSystemLoader(str(TEMPLATES)), jinja2.FileSystemLoader("/")])
    env = jinja2.Environment(loader=loader, undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                             finalize=_finalize)
    env.filters["num"] = lambda v, d=4: format_number(v, d)
    env.filters["rows"] = format_rows
    env.filters["step"] = lambda v, preferred, d=4: slider_step(v, preferred, d)
    env.filters["comment"] = scad_escape                                  # a user's text in a // comment
    env.filters["scad_string"] = lambda v: scad_escape(v, in_string=True)   # ... in a "..." string
    return env


def render_files(model: GearModel) -> dict[str, str]:
    """Render every generated file's text, keyed by its path in the output folder (generator.foundation.layout).

    Each file's ``use <...>`` and ``include <...>`` lines are relative to its own folder: ``lib``
    (the library's folder, with a trailing ``/``), ``data_path`` (the gear set's numbers) and
    ``scad_of(part)`` (another part's source) are given per file.
    """
    gs = model.gear_set
    prec = gs["output.precision"]
    d = _decimals(prec)
    # Angles get enough digits that their arc at the neutral radius is below precision / 10.
    da = max(d, int(math.ceil(-math.log10(math.degrees(prec / 10 / gs.neutral_radius)))))
    ctx = {"m": model, "gs": gs, "d": d, "da": da, "precision": prec, "data_file": DATA_FILE,
           "wp": model.wave_parts, "cs": model.circular_spline, "hk": model.housing,
           "coupons": model.coupons, "guide_steps": guide_steps(model), "measuring": measuring_dims,
           "screws": SCREWS, "inserts": INSERT, "minor": minor_diameter, "nema17": NEMA17, "motor_tip": MOTOR_TIP,
           "ledge_tip": LEDGE_TIP, "hole_sides": HOLE_SIDES,
           "knob": knob_dims, "crank": crank_dims}
    env = _env()
    out = {DATA_FILE: env.get_template("gear_set_points.scad.j2").render(**ctx, ring_part=False)}
    if gs.printed:   # the dimensions two printed parts share, which both include
        out[layout.FITS_FILE] = env.get_template("kit_fits.scad.j2").render(**ctx, ring_part=True)
    for name in scad_parts(gs):
        rel = layout.scad_file(name)
        out[rel] = env.get_template(part(name).template).render(**ctx, **_here(rel, name in RING_SET))
    # With several kit.wave_generators: each listed type's wave generator and spacer, from its own model,
    # with its own type's data (gear_set_points_<type>.scad: its placement table and inner wall)
    for stem, (name, m) in swapped_files(model).items():
        rel = layout.scad_file(stem)
        t = m.gear_set["wave_generator.type"]
        data = type_data_file(t)
        own = {**ctx, "m": m, "gs": m.gear_set, "wp": m.wave_parts, "hk": m.housing, "coupons": m.coupons,
               "data_file": data}
        if data not in out:
            out[data] = env.get_template("gear_set_points.scad.j2").render(**own, ring_part=False)
        out[rel] = env.get_template(part(name).template).render(**own, **_here(rel, False, data, t))
    return out


def type_data_file(kind: str) -> str:
    """The data file of a listed wave generator type's own parts (``gear_set_points_two_roller.scad``)."""
    return f"{posixpath.splitext(DATA_FILE)[0]}_{kind.replace('-', '_')}.scad"


def _here(rel: str, ring_part: bool, data: str = DATA_FILE, kind: str | None = None) -> dict:
    """A file's own context: its paths to the library, the data and the other parts; whether it is
    one of the ring set's (:data:`generator.kit.parts.RING_SET`). A listed wave generator type's own
    file (``kind``) reads that type's swapped parts (``spacer_dual_disk`` reads ``wave_generator_dual_disk``)."""
    def scad_of(part: str) -> str:
        stem = swapped_name(part, kind) if kind is not None and part in SWAPPED else part
        return layout.relative(rel, layout.scad_file(stem))
    return {"lib": layout.relative(rel, layout.LIBRARY_DIR) + "/", "data_path": layout.relative(rel, data),
            "scad_of": scad_of, "ring_part": ring_part,
            "fits_path": layout.relative(rel, layout.FITS_FILE)}


_USE_LINE = re.compile(rb"^(?P<head>[ \t]*(?:use|include)[ \t]*<)(?P<path>[^>\n]+)(?P<tail>>)", re.M)


def relocated(text: bytes, old_rel: str, new_rel: str, moved: dict[str, str]) -> bytes:
    """A file's text moved from ``old_rel`` to ``new_rel`` in the output folder, its ``use <...>`` and
    ``include <...>`` lines pointing at the same files as before (``moved``: old path -> new path
    of every generated file; paths no generated file had stay as they are)."""
    old_dir = posixpath.dirname(old_rel)

    def repl(m):
        target = posixpath.normpath(posixpath.join(old_dir, m["path"].decode("utf-8", "surrogateescape")))
        if target not in moved:
            return m[0]
        new = layout.relative(new_rel, moved[target]).encode("utf-8", "surrogateescape")
        return m["head"] + new + m["tail"]
    return _USE_LINE.sub(repl, text)


def emit(model: GearModel, out_dir: str | Path, force: bool = False, notify=None,
         recipe: dict | None = None) -> list[Path]:
    """Write all files (and the library) to out_dir, all or nothing; return their paths.

    The folder is an :class:`~generator.foundation.fileio.OutputFolder`: hdgear writes only into a
    new or empty folder or one whose manifest says it wrote it, and overwrites only files
    it wrote and nobody edited since. A file edited by hand is kept, with a notice passed
    to ``notify`` (default: printed to stderr); ``force`` regenerates it and moves the
    edited version to ``name.edited.scad``. Files whose text did not change are not
    rewritten, so make's timestamps stay meaningful (an STL is rebuilt only when its inputs
    really changed). Any error leaves the folder exactly as it was. ``recipe`` (the config,
    every --set, the hdgear version) goes into the folder's manifest, for ``make OUT=``.
    """
    files = render_files(model)  # any error here happens before the folder is touched
    gs = model.gear_set
    for lib in library_files(gs):  # beside the parts, in lib/: the folder renders anywhere
        files[layout.library_file(lib)] = (LIBRARY / lib).read_bytes()
    files[layout.MAKE_FILE] = make_fragment(tuple(swapped_files(model)), gs)   # the Makefile's part lists (its -include)
    if gs.printed:   # the printed kit's bought parts (their models) and its BOM; a machined set has neither
        for m in (model.by_type().values() if model.variants else (model,)):   # each listed type's bearings too
            files.update(hardware_files(m))
        files.update(bom_files(model))          # what to print, buy and have: CSV, JSON, Markdown
    command = model.meta.get("command", "") if isinstance(model.meta, dict) else ""
    # A folder of the flat layout (every part's .scad at the top, before print/ and assembled/):
    # each part's file moves to its new place, an edit with it (its use/include lines set for
    # the new folder), and the Customizer's parameter sets beside it follow it.
    flat = {layout.flat_file(p): layout.scad_file(p) for p in scad_parts(gs)}
    if layout.FITS_FILE in files:   # beside the parts, as they include it (no hdgear of that layout wrote it, but it moves along)
        flat[layout.flat_file(posixpath.splitext(posixpath.basename(layout.FITS_FILE))[0])] = layout.FITS_FILE
    moved = {**flat, **{rel: rel for rel in files if rel not in flat.values()}}
    dangling: list[str] = []

    def adapt(text: bytes, former: str, name: str) -> bytes:
        """An edited file of the flat layout, moved: its paths set; a path to nothing is said."""
        new = relocated(text, old_rel=former, new_rel=name, moved=moved)
        for m in _USE_LINE.finditer(new):
            path = m["path"].decode("utf-8", "surrogateescape")
            target = posixpath.normpath(posixpath.join(posixpath.dirname(name), path))
            if target not in files and not (Path(out_dir) / target).is_file():
                why = (" (the kit's output hub replaced the output flange)"
                       if posixpath.basename(target) == "output_flange.scad" else "")
                dangling.append(f"{Path(out_dir) / name}: your edit's `{m[0].decode('utf-8', 'replace').strip()}` "
                                f"names a file that is not in the folder{why}, so OpenSCAD will not find it; take "
                                f"that line and what uses it out, or start again from a fresh file with --force")
        return new
    with OutputFolder(out_dir, owner="scad", command=command, force=force, recipe=recipe) as folder:
        for name, text in files.items():
            former = next((old for old, new in flat.items() if new == name), None)
            folder.put(name, text, former=former,
                       adapt=None if former is None else functools.partial(adapt, former=former, name=name))
        for old, new in flat.items():
            if folder.moving(old):
                folder.move_along(posixpath.splitext(old)[0] + ".json", posixpath.splitext(new)[0] + ".json")
        folder.commit()
    if notify is None:
        notify = lambda text: print(f"hdgear: notice: {text}", file=sys.stderr)  # noqa: E731
    for text in folder.notices + ([] if force else dangling):
        notify(text)
    return [Path(out_dir) / name for name in files]
