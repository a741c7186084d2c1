"""Shared fixtures for the geometry tests: the paper's example and a spread of wave generators.

The paper (Assembly Model of Harmonic Drive Gear ...): z1 = 204, m = 0.8 mm, alpha_0 = 20 deg,
x1 = 1.01288, r_m = 81 mm, w0 = 0.955 mm, four-roller wave generator at beta = 30 deg.
"""

from __future__ import annotations

import importlib.util
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from generator.geometry.curve import NeutralCurve
from generator.geometry.involute_gear import ExternalTooth
from generator.geometry.wave_generators import DualDisk, FourRoller, make_wave, wave_class, wave_types
from generator.kit.hardware_kinds import hardware_kind

PAPER = dict(z1=204, module=0.8, pressure_angle=20.0, x1=1.01288, r_m=81.0, w0=0.955, beta_deg=30.0)

# Roller angles up to just below the pole at 43.891 deg, wrap angles up to 85 deg.
BETAS_DEG = (0.0, 7.5, 20.0, 30.0, 40.0, 43.5)
WRAPS_DEG = (0.0, 5.0, 30.0, 34.68, 60.0, 85.0)


#: The types whose shape has a parameter, spread over its range (the roller angle to just below the
#: pole, beyond the config's limit: the classes, not the config, are under test here).
SPREADS = {
    "four-roller": lambda w0, r_m: [(f"four-roller-{b:g}", FourRoller(w0, beta=math.radians(b))) for b in BETAS_DEG],
    "dual-disk": lambda w0, r_m: [(f"dual-disk-{c:g}", DualDisk(w0, wrap=math.radians(c))) for c in WRAPS_DEG],
}


def import_file(path, name: str, in_sys_modules: bool = False):
    """The Python file at `path` imported as module `name`: a test's plug-in (a toy profile, wave
    generator or part; ``in_sys_modules`` while the test runs, so its classes resolve by module
    name) or a script of scripts/."""
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    if in_sys_modules:
        sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        if in_sys_modules:
            del sys.modules[name]
        raise
    return module


def kill_mid_commit(folder, config: str, overrides=(), kill_at: int = 6, command: str | None = None) -> None:
    """``emit`` of `config` (with `overrides`) into `folder` in a child process, killed by SIGKILL
    inside its commit, after `kill_at` renames of staged files (`command`: the header's recipe)."""
    script = textwrap.dedent(f"""
        import os
        import generator.foundation.fileio as F
        from generator.config.reader import load_config
        from generator.outputs.scad import emit
        from generator.kit.build import build_model
        model = build_model(load_config({str(config)!r}, {list(overrides)!r}){", " + repr(command) if command else ""})
        real, n = os.replace, [0]
        def replace(src, dst):
            if F.STAGING_PREFIX in str(src):
                n[0] += 1
                if n[0] == {kill_at}:
                    os.kill(os.getpid(), 9)
            return real(src, dst)
        os.replace = replace
        emit(model, {str(folder)!r})
    """)
    r = subprocess.run([sys.executable, "-c", script], cwd=Path(__file__).resolve().parents[1],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == -9, r.stderr


def wave_spread(w0: float = PAPER["w0"], r_m: float = PAPER["r_m"]):
    """(id, wave) for every registered type: a spread of beta and C for the four-roller and the
    dual-disk, every other type (a new one too) at its config defaults."""
    out = []
    for kind in wave_types():
        out += SPREADS[kind](w0, r_m) if kind in SPREADS else [(kind, make_wave(kind, w0, r_m))]
    return out


def hardware_of(kind: str):
    """The hardware kind (CAM, ROLLERS, DISKS) a registered wave generator type is built with: the
    one place the tests ask, for the tests that take one type per kind or the types with bearings."""
    return hardware_kind(wave_class(kind))


def one_type_per_hardware_kind() -> tuple[str, ...]:
    """The first registered type of each hardware kind, in listing order."""
    first = {}
    for kind in wave_types():
        first.setdefault(hardware_of(kind), kind)
    return tuple(first.values())


WAVES = wave_spread()
WAVE_IDS = [k for k, _ in WAVES]
WAVE_OBJS = [w for _, w in WAVES]


#: The test layers: markers render, slice, mesh and slow, and the guard that a test which runs
#: OpenSCAD or PrusaSlicer or compares meshes carries its marker (tests/tool_guard.py).
pytest_plugins = ["tool_guard"]

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture(scope="session")
def paper():
    """The paper's gear set, examples/paper.toml (a file may define its own `paper`)."""
    from generator.config.reader import load_config
    return load_config(EXAMPLES / "paper.toml")


@pytest.fixture(scope="session")
def demo():
    """The printable demonstrator's gear set, examples/demo.toml."""
    from generator.config.reader import load_config
    return load_config(EXAMPLES / "demo.toml")


@pytest.fixture(scope="session")
def paper_curve():
    return NeutralCurve(FourRoller(PAPER["w0"], beta=math.radians(PAPER["beta_deg"])), PAPER["r_m"])


@pytest.fixture(scope="session")
def paper_tooth():
    return ExternalTooth(PAPER["module"], PAPER["z1"], PAPER["pressure_angle"], PAPER["x1"])


def _csv_path() -> Path | None:
    here = Path(__file__).resolve().parent
    for p in (os.environ.get("HDGEAR_REFERENCE_CSV"),
              here / "data" / "paper_four_roller_beta30_teeth.csv",
              Path("/work/shared/data/paper_four_roller_beta30_teeth.csv")):
        if p and Path(p).is_file():
            return Path(p)
    return None


@pytest.fixture(scope="session")
def paper_csv():
    """Columns i, orig_deg, equal_arc_deg, exact_deg, approx_deg (independently computed reference)."""
    p = _csv_path()
    if p is None:
        pytest.skip("reference CSV paper_four_roller_beta30_teeth.csv not found (tests/data/ or $HDGEAR_REFERENCE_CSV)")
    d = np.loadtxt(p, delimiter=",", comments="#")
    assert d.shape == (PAPER["z1"], 5)
    return d


#: The test files that take longest (measured CPU with rusage per file, 2026-12-22), about longest
#: first. With `make test`'s two workers and --dist loadfile a file runs on one worker; the files are
#: handed out in collection order, so these go first and the short ones fill in at the end (longest
#: first, not alphabetical: the run is not left waiting on one long file started last).
#: test_placements.py goes first: its renders of every type's printed parts (render_cached) are the
#: ones test_demo.py, test_wave_generators.py, test_kit.py and test_bundle.py then copy, so those
#: come after the other long files, when test_placements has rendered them.
LONG_FILES = ("test_placements.py", "test_profiles_cli.py", "test_design.py", "test_output_folder.py",
              "test_flank_gap_exact.py", "test_profiles_conjugate.py", "test_demo.py", "test_hostile.py",
              "test_wave_generators.py", "test_ratings.py", "test_kit.py", "test_bundle.py", "test_safe_edits.py",
              "test_analysis_compare.py")


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(LONG_FILES)}
    items.sort(key=lambda it: rank.get(it.path.name, len(LONG_FILES)))   # stable: each file's order kept


def pytest_configure(config):
    """One render cache for the whole run (tests/openscad_util.py, render_cached): made by the first
    process (make test's controller, or pytest alone), inherited by xdist's workers, removed at its end."""
    import os
    import tempfile
    from openscad_util import CACHE_ENV
    if CACHE_ENV not in os.environ:
        os.environ[CACHE_ENV] = tempfile.mkdtemp(prefix="hdgear-renders-")
        config._hdgear_render_cache = os.environ[CACHE_ENV]


def pytest_unconfigure(config):
    import shutil
    own = getattr(config, "_hdgear_render_cache", None)
    if own:
        shutil.rmtree(own, ignore_errors=True)


def rendered_demo_part(tmp_path_factory, folder: str, part: str, stl: str):
    """The demo built, its files emitted to a new folder and one part file rendered there (a
    module fixture's work): (model, the folder, the STL's path)."""
    from generator.config.reader import load_config
    from generator.foundation.layout import scad_file
    from generator.kit.build import build_model
    from generator.outputs.scad import emit
    from openscad_util import render
    model = build_model(load_config(EXAMPLES / "demo.toml"))
    out = tmp_path_factory.mktemp(folder)
    emit(model, out)
    render(out / scad_file(part), out / stl)
    return model, out, out / stl
