"""What a printed part weighs: its STL's volume, the filament's density, the slicer's own figures."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from generator.kit.parts import part


#: Filament densities [g/cm^3] (typical datasheet values; profiles/rigid.ini's filament_density is PETG's).
DENSITY = {"PETG": 1.27, "PLA": 1.24, "TPU": 1.21, "nylon": 1.14, "steel": 7.85}



def binary_stl_triangles(data: bytes) -> np.ndarray | None:
    """A binary STL's triangles (m x 3 x 3 vertices, float), or None where `data` is not one (its
    header's count times 50 bytes a facet must be its length)."""
    if len(data) < 84:
        return None
    n = int(np.frombuffer(data[80:84], "<u4")[0])
    if 84 + 50 * n != len(data):
        return None
    rec = np.frombuffer(data[84:], np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), n)
    return rec["v"].astype(float)


def stl_volume(path: str | Path) -> float:
    """Enclosed volume of a closed STL mesh [mm^3]: the sum of the signed tetrahedra
    (origin, a, b, c), V = sum(a . (b x c)) / 6 (divergence theorem). Binary or ASCII STL."""
    data = Path(path).read_bytes()
    tri = binary_stl_triangles(data)
    if tri is None:
        nums = re.findall(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)
        tri = np.array(nums, float).reshape(-1, 3, 3)
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def gcode_stats(path: str | Path) -> dict | None:
    """Filament grams and print time PrusaSlicer wrote into a G-code file (None if it is not there)."""
    p = Path(path)
    if not p.is_file():
        return None
    text = p.read_text(errors="replace")[-200000:]
    g = re.search(r"^; total filament used \[g\] = ([0-9.]+)", text, re.M)
    t = re.search(r"^; estimated printing time \(normal mode\) = (.+)$", text, re.M)
    return {"grams": float(g.group(1)) if g else None, "time": t.group(1).strip() if t else None}


def part_material(model, name: str) -> str:
    """The filament printed part `name` is printed in (its record's material)."""
    return part(name).material(model)


#: PrusaSlicer's "estimated printing time" units: ``1d 2h 3m 4s`` (a unit whose count is 0 in front
#: is left out: ``2h 0m 5s``, ``59s``).
_TIME_UNITS = {"d": 86400, "h": 3600, "m": 60, "s": 1}
_TIME = re.compile(r"^\s*(?:(\d+)d\s*)?(?:(\d+)h\s*)?(?:(\d+)m\s*)?(?:(\d+)s)?\s*$")


def print_seconds(text: str) -> int:
    """Seconds of a PrusaSlicer print time ``"1d 2h 3m 4s"``: 86400 d + 3600 h + 60 m + s.

    Each unit at most once, in that order; raises ValueError for anything else (an empty
    text, a unit it does not know), so that a changed G-code format is not read as 0 s.
    """
    m = _TIME.match(text or "")
    if not m or not any(m.groups()):
        raise ValueError(f"not a PrusaSlicer print time: {text!r}")
    return sum(int(v) * _TIME_UNITS[u] for v, u in zip(m.groups(), "dhms") if v)


def format_seconds(seconds: int) -> str:
    """A time in PrusaSlicer's format: ``93784`` -> ``"1d 2h 3m 4s"`` (the leading zero units left
    out, as the slicer writes them; :func:`print_seconds` reads it back)."""
    seconds = int(round(seconds))
    parts, started = [], False
    for u, n in _TIME_UNITS.items():
        v, seconds = divmod(seconds, n)
        started = started or v > 0 or u == "s"
        if started:
            parts.append(f"{v}{u}")
    return " ".join(parts)
