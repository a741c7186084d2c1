#!/usr/bin/env python3
"""Rebuild tests/data/bosl2_public_names.txt from a local BOSL2 checkout.

BOSL2 (https://github.com/BelfrySCAD/BOSL2) is on no package registry, so the list of its public
names that tests/test_scad_coexistence.py checks our names against is checked in; this script
refreshes it.  The test itself never needs BOSL2.

Usage::

    git clone https://github.com/BelfrySCAD/BOSL2 /tmp/BOSL2
    python scripts/bosl2_names.py /tmp/BOSL2            # rewrites tests/data/bosl2_public_names.txt
    python scripts/bosl2_names.py /tmp/BOSL2 --keep-existing   # also keep names already listed
    python scripts/bosl2_names.py /tmp/BOSL2 --check    # exit 1 if the checked-in list lacks a name

What counts as a public name of a file (the same rule the checked-in list was made with):

* a top-level (column 0) ``function NAME(`` or ``module NAME(``;
* a docsgen header ``// Function: NAME(``, ``// Module: NAME(``, ``// Function&Module: NAME(``,
  ``// Constant: NAME`` and the names on its ``// Alias:`` / ``// Aliases:`` lines;
* except names starting with ``_`` (BOSL2's private helpers) or ``$`` (special variables such as
  ``$slop``: a ``$`` name is no function or module and cannot be one of ours).

Internal docsgen blocks (``/// Function: _name()``) start with three slashes and are skipped, and so
are definitions nested inside a module (indented), which are local to it in OpenSCAD.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "tests" / "data" / "bosl2_public_names.txt"

#: The files std.scad includes, then the other library files BOSL2 documents as a LibFile.
STD_FILES = [
    "version.scad", "constants.scad", "transforms.scad", "distributors.scad", "miscellaneous.scad",
    "color.scad", "attachments.scad", "beziers.scad", "shapes3d.scad", "shapes2d.scad", "drawing.scad",
    "masks3d.scad", "masks2d.scad", "math.scad", "paths.scad", "lists.scad", "comparisons.scad",
    "linalg.scad", "trigonometry.scad", "vectors.scad", "affine.scad", "coords.scad", "geometry.scad",
    "regions.scad", "strings.scad", "skin.scad", "vnf.scad", "utility.scad", "partitions.scad",
    "structs.scad", "rounding.scad",
]
OTHER_FILES = [
    "gears.scad", "screws.scad", "screw_drive.scad", "threading.scad", "bottlecaps.scad",
    "nema_steppers.scad", "ball_bearings.scad", "linear_bearings.scad", "joiners.scad", "hinges.scad",
    "sliders.scad", "modular_hose.scad", "polyhedra.scad", "knurling.scad", "cubetruss.scad",
    "walls.scad", "wiring.scad", "nurbs.scad", "isosurface.scad", "fnliterals.scad", "hooks.scad",
    "turtle3d.scad", "tripod_mounts.scad", "builtins.scad", "bosl1compat.scad",
]
LIBFILES = STD_FILES + OTHER_FILES

NAME = r"[A-Za-z_$][A-Za-z0-9_]*"
DEF = re.compile(rf"^(?:function|module)\s+({NAME})\s*\(", re.M)
HEADER = re.compile(rf"^//\s*(?:Function&Module|Function|Module|Constant)\s*:\s*({NAME})", re.M)
ALIAS = re.compile(r"^//\s*Alias(?:es)?\s*:\s*(.+)$", re.M)


def public(name: str) -> bool:
    return not name.startswith(("_", "$"))


def names_in_text(text: str) -> set[str]:
    """The public names one BOSL2 file defines or documents (see the module docstring)."""
    found = set(DEF.findall(text)) | set(HEADER.findall(text))
    for line in ALIAS.findall(text):
        found |= {m for m in re.findall(NAME, line)}
    return {n for n in found if public(n)}


def file_commit(checkout: Path, name: str) -> str:
    """The last commit that touched `name` in a git checkout, or '-' if it is no git checkout."""
    try:
        out = subprocess.run(["git", "-C", str(checkout), "log", "-1", "--format=%H", "--", name],
                             capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "-"
    return out or "-"


def collect(checkout: Path) -> tuple[set[str], list[tuple[str, str, int]]]:
    """All public names of the LibFiles, and (file, commit, count) for each file read."""
    names: set[str] = set()
    sources = []
    for f in LIBFILES:
        path = checkout / f
        if not path.exists():
            print(f"bosl2_names: note: {f} is not in {checkout}, skipped", file=sys.stderr)
            continue
        found = names_in_text(path.read_text(encoding="utf-8", errors="replace"))
        names |= found
        sources.append((f, file_commit(checkout, f), len(found)))
    return names, sources


def read_list(path: Path) -> set[str]:
    lines = [ln.strip() for ln in path.read_text().splitlines()] if path.exists() else []
    return {ln for ln in lines if ln and not ln.startswith("#")}


def render(names: set[str], header: list[str]) -> str:
    return "".join(f"# {h}\n" if h else "#\n" for h in header) + "".join(f"{n}\n" for n in sorted(names))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkout", type=Path, help="a local clone of https://github.com/BelfrySCAD/BOSL2")
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--keep-existing", action="store_true",
                    help="keep the names already in the list (a name BOSL2 dropped is still worth avoiding)")
    ap.add_argument("--check", action="store_true", help="only report names the list lacks; exit 1 if any")
    args = ap.parse_args(argv)
    if not (args.checkout / "std.scad").exists():
        print(f"bosl2_names: error: checkout: {args.checkout} has no std.scad (not a BOSL2 checkout)",
              file=sys.stderr)
        return 2
    names, sources = collect(args.checkout)
    old = read_list(args.out)
    if args.check:
        missing = sorted(names - old)
        for n in missing:
            print(n)
        print(f"bosl2_names: {len(names)} names in the checkout, {len(missing)} not in {args.out}",
              file=sys.stderr)
        return 1 if missing else 0
    if args.keep_existing:
        names |= old
    header = [
        "Public function, module and constant names of BOSL2 (https://github.com/BelfrySCAD/BOSL2),",
        "for tests/test_scad_coexistence.py: no public name of the hdgear SCAD library may be one of them.",
        f"Written by scripts/bosl2_names.py on {_dt.date.today().isoformat()} from a checkout; refresh with",
        "`python scripts/bosl2_names.py <BOSL2 checkout>` (see that script for the extraction rule).",
        "Files read (file, last commit touching it, names found):",
        *[f"  {f} {c} {k}" for f, c, k in sources],
    ]
    args.out.write_text(render(names, header))
    print(f"bosl2_names: wrote {len(names)} names from {len(sources)} files to {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
