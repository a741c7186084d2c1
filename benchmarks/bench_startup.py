"""Benchmark: how long the fast commands take from a cold process (issue 11's targets).

Run as ``.venv/bin/python benchmarks/bench_startup.py [--runs N]``. Each command runs as a
subprocess (wall time, best of N), beside two floors measured in the same run: the bare
interpreter (``python -c pass``) and the interpreter importing numpy, which every geometry
command needs. Targets: ``hdgear --version`` under 0.1 s; ``hdgear teeth`` and ``hdgear
perimeters`` under 0.3 s. ``scipy`` is reported too: the fast commands must not import it
(its import alone costs 0.2-0.5 s).

Prints each figure beside its floor and target, PASS/FAIL, and always exits 0 (the machine is
shared and noisy: rerun on a quiet machine before believing a FAIL).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = str(ROOT / ".venv" / "bin" / "python")
EXE = str(ROOT / ".venv" / "bin" / "hdgear")
PAPER = str(ROOT / "examples" / "paper.toml")


def wall(cmd: list[str], runs: int) -> float:
    best = float("inf")
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True)
        best = min(best, time.perf_counter() - t)
    return best


def imports_scipy(args: list[str]) -> bool:
    r = subprocess.run([PY, "-X", "importtime", "-m", "generator.cli", *args], capture_output=True, text=True)
    return any(line.rsplit("|", 1)[-1].strip().startswith("scipy") for line in r.stderr.splitlines())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    # What a user runs: the byte code cached (make's install does this; PYTHONDONTWRITEBYTECODE
    # would otherwise make every run compile the package again, ~60 ms).
    subprocess.run([PY, "-m", "compileall", "-q", str(ROOT / "generator")], check=True)
    bare = wall([PY, "-c", "pass"], args.runs)
    numpy = wall([PY, "-c", "import numpy"], args.runs)
    print(f"bench_startup: best of {args.runs}; floors: python -c pass {bare * 1e3:.0f} ms, "
          f"python -c 'import numpy' {numpy * 1e3:.0f} ms")
    for cmd, target, floor, floor_name in [(["--version"], 0.10, bare, "python"),
                                           (["teeth", PAPER], 0.30, numpy, "numpy"),
                                           (["perimeters", PAPER], 0.30, numpy, "numpy")]:
        t = wall([EXE, *cmd], args.runs)
        sci = "imports scipy" if len(cmd) > 1 and imports_scipy(cmd) else "no scipy"
        print(f"  hdgear {cmd[0]:<11} {t * 1e3:6.0f} ms  = {t / floor:4.2f} x the {floor_name} floor;  "
              f"target < {target * 1e3:.0f} ms: {'PASS' if t < target else 'FAIL'};  {sci}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
