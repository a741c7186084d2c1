"""Running OpenSCAD from the tests: one helper for every test file that renders.

OpenSCAD 2021.01 prints warnings and assertion failures but may still exit 0 (and an
``-o x.echo`` export writes them into the .echo file), so every run collects stdout,
stderr and the echo file, and :func:`problems` finds the lines that make a run bad.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

OPENSCAD = shutil.which("openscad")


def needs_openscad(test):
    """Decorator: the test renders (marker `render`, hence `slow`) and is skipped without openscad."""
    return pytest.mark.render(pytest.mark.skipif(OPENSCAD is None, reason="openscad is not on PATH")(test))


#: Lines of OpenSCAD's output that make a run fail.
PROBLEM_PREFIXES = ("WARNING:", "ERROR:", "TRACE:", "DEPRECATED:")


def run(scad: Path, out: Path, *defines: str, timeout: float = 180) -> tuple[int, str, float]:
    """``openscad [-D d ...] -o out scad`` in scad's folder (binary STL for .stl).

    Returns (exit code, everything printed plus the .echo file, seconds).
    """
    cmd = [OPENSCAD]
    for d in defines:
        cmd += ["-D", d]
    if Path(out).suffix == ".stl":
        cmd += ["--export-format", "binstl"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd + ["-o", str(out), str(scad)], cwd=Path(scad).parent, capture_output=True,
                          text=True, timeout=timeout)
    dt = time.perf_counter() - t0
    text = proc.stdout + proc.stderr
    if Path(out).suffix == ".echo" and Path(out).exists():
        text += Path(out).read_text()
    return proc.returncode, text, dt


def problems(text: str) -> list[str]:
    """The warning, error, trace and deprecation lines of an OpenSCAD run."""
    return [ln for ln in text.splitlines() if ln.startswith(PROBLEM_PREFIXES)]


def render(scad: Path, out: Path, *defines: str, timeout: float = 180) -> tuple[str, float]:
    """Run OpenSCAD and assert a clean run: exit 0, the output written, no problem line."""
    code, text, dt = run(scad, out, *defines, timeout=timeout)
    assert code == 0 and Path(out).exists(), text[-2000:]
    bad = problems(text)
    assert not bad, bad
    return text, dt


#: Renders of this test run by what went in: (the .scad file's bytes, its data file's, the defines, the format).
_RENDERED: dict = {}
#: A folder the test run's processes share (make test's xdist workers: tests/conftest.py sets it), where
#: render_cached keeps its renders for the other workers too; unset, the cache is this process's.
CACHE_ENV = "HDGEAR_TEST_RENDER_CACHE"


def _command_of(text: bytes) -> bytes:
    """The command a generated file's header says regenerates it (b"" if none is given): the
    line after "regenerate with:" in the first lines, as ``//   hdgear scad ... --out DIR``."""
    lines = text.split(b"\n")[:10]
    for i, line in enumerate(lines[:-1]):
        if line.endswith(b"regenerate with:") and lines[i + 1].startswith(b"//   "):
            return lines[i + 1][len(b"//   "):].strip()
    return b""


def _render_key(scad: Path, defines, suffix: str) -> str:
    """The render's identity: the file's text, the data file and the shared dimensions beside it,
    and the defines, each text without the command that made it (the header's regenerate line
    and the data check's message name the command and the output folder, not the geometry: a part
    emitted by ``hdgear scad ... --out A`` renders as the same part emitted by ``emit(model, B)``)."""
    import hashlib
    here = Path(scad).parent
    text = Path(scad).read_bytes()
    command = _command_of(text)

    def own(data: bytes) -> bytes:
        return data.replace(command, b"") if command else data
    text = own(text)
    h = hashlib.sha256(b"\n".join(line for line in text.split(b"\n")[:8] if not line.startswith(b"//   hdgear "))
                       + b"\n".join(text.split(b"\n")[8:]))
    for name in ("gear_set_points.scad", "../gear_set_points.scad", "kit_fits.scad"):
        f = here / name
        h.update(own(f.read_bytes()) if f.is_file() else b"-")
    h.update(repr((defines, suffix)).encode())
    return h.hexdigest()


def render_cached(scad: Path, out: Path, *defines: str, timeout: float = 180) -> tuple[str, float]:
    """:func:`render`, but a file whose text (the command that made it aside), data file, shared
    dimensions (kit_fits.scad) and defines were rendered before in this test run, by this process
    or another of it (CACHE_ENV), is copied from that render instead (the library files are this
    checkout's, the same for every render). Returns what that render returned."""
    import json
    import os
    key = _render_key(scad, defines, Path(out).suffix)
    if key in _RENDERED and Path(_RENDERED[key][0]).is_file():
        shutil.copyfile(_RENDERED[key][0], out)
        return _RENDERED[key][1]
    shared = os.environ.get(CACHE_ENV)
    mesh, meta = (Path(shared) / f"{key}{Path(out).suffix}", Path(shared) / f"{key}.json") if shared else (None, None)
    if mesh is not None and meta.is_file() and mesh.is_file():
        shutil.copyfile(mesh, out)
        result = tuple(json.loads(meta.read_text()))
    else:
        result = render(scad, out, *defines, timeout=timeout)
        if mesh is not None:    # written whole, then renamed: another worker never reads half a file
            tmp = mesh.with_name(f"{mesh.name}.{os.getpid()}")
            shutil.copyfile(out, tmp)
            os.replace(tmp, mesh)
            meta.with_name(f"{meta.name}.{os.getpid()}").write_text(json.dumps(list(result)))
            os.replace(meta.with_name(f"{meta.name}.{os.getpid()}"), meta)
    _RENDERED[key] = (str(out), result)
    return result


def svg_loops(path: Path) -> list[np.ndarray]:
    """The closed loops of an OpenSCAD SVG export, in OpenSCAD's frame (the SVG's y is flipped)."""
    d = " ".join(re.findall(r'\bd="([^"]+)"', Path(path).read_text()))
    return [np.array([[float(a), -float(b)] for a, b in re.findall(r"(-?[\d.e+-]+),(-?[\d.e+-]+)", part)])
            for part in re.split(r"[Mm]", d) if part.strip()]


def loop_crossings(loops, centre, rho) -> np.ndarray:
    """Polar angles about `centre` where the loops' edges cross the circle of radius rho [rad]
    (for many circles about one centre, :class:`LoopCircles` computes each edge's part once)."""
    return LoopCircles(loops, centre)(rho)


class LoopCircles:
    """The loops' edges about `centre`, ready for :meth:`__call__`: the polar angles where they
    cross a circle of radius rho [rad], as :func:`loop_crossings` finds them.

    Each edge a -> b (a + s d, d = b - a, 0 <= s < 1) crosses |x| = rho where
    s^2 |d|^2 + 2 s a.d + |a|^2 - rho^2 = 0. |d|^2, a.d and |a|^2 do not depend on rho: computed
    here once for every edge of every loop. A call solves only the edges whose distance range
    from the centre (nearest point of the segment to its farther end) holds rho, with a margin of
    1e-7 rho + 1e-9 mm so that rounding drops no edge the quadratic would accept (same formula,
    same hits as solving every edge).
    """

    def __init__(self, loops, centre):
        centre = np.asarray(centre, float)
        if not len(loops):
            self._n = 0
            return
        a = np.concatenate([p - centre for p in loops])
        b = np.concatenate([np.roll(p, -1, axis=0) - centre for p in loops])
        d = b - a
        A, B, C0 = np.einsum("ij,ij->i", d, d), 2 * np.einsum("ij,ij->i", a, d), np.einsum("ij,ij->i", a, a)
        # the segment's nearest point to the centre: s* = -a.d / |d|^2 clipped to [0, 1]
        s_near = np.clip(-B / (2 * np.where(A > 0, A, 1)), 0.0, 1.0)
        r_lo = np.hypot(*(a + s_near[:, None] * d).T)
        r_hi = np.maximum(np.hypot(*a.T), np.hypot(*b.T))
        order = np.argsort(r_lo, kind="stable")
        self._a, self._d, self._A, self._B, self._C0 = a[order], d[order], A[order], B[order], C0[order]
        self._r_lo, self._r_hi = r_lo[order], r_hi[order]
        self._n = len(a)

    def __call__(self, rho) -> np.ndarray:
        if not self._n:
            return np.zeros(0)
        tol = 1e-7 * rho + 1e-9
        k = np.searchsorted(self._r_lo, rho + tol, side="right")       # edges coming nearer than rho
        sel = np.flatnonzero(self._r_hi[:k] >= rho - tol)             # ... and reaching beyond it
        a, d, A, B = self._a[sel], self._d[sel], self._A[sel], self._B[sel]
        C = self._C0[sel] - rho ** 2
        disc = B * B - 4 * A * C
        ok = (disc >= 0) & (A > 0)
        out = []
        for sign in (-1.0, 1.0):
            s = np.where(ok, (-B + sign * np.sqrt(np.maximum(disc, 0))) / (2 * np.where(A > 0, A, 1)), -1)
            hit = ok & (s >= 0) & (s < 1)
            q = a[hit] + s[hit, None] * d[hit]
            out.append(np.arctan2(q[:, 1], q[:, 0]))
        return np.concatenate(out)
