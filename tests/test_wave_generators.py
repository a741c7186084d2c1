"""The registry of wave generator types (generator/geometry/wave_generators/), and every type built from the demo.

* A type is one class in one module: its config name, its own fields (validated and worded
  by the configuration), w and its derivatives, and its hardware kind. A toy type written
  to a temporary module here is picked up by the configuration (the type check, the message
  listing the allowed types, its own field's range), by the model (a cam from its curve),
  by the analyses and by OpenSCAD, without another edit; removed again, it is refused.
* Every type builds from examples/demo.toml with ``--set wave_generator.type=...`` alone
  (issue 8): check, scad and bom accept it, and every generated part and the assembly
  evaluate in OpenSCAD without a warning; every distinct part is rendered to a watertight
  STL. Parts whose evaluated CSG tree is the same as one already rendered (the kit parts
  that do not depend on the type) are not rendered again: OpenSCAD's render is a function
  of that tree.
"""

from __future__ import annotations

import hashlib
import math
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from cli_util import run_cli
from generator.config import reader as C
from generator.config.reader import ConfigError, load_config
from generator.outputs.scad import scad_parts
from generator.foundation.layout import scad_file
from generator.kit.build import build_model
from generator.geometry.wave_generators import BUILTIN_TYPES, registry, unregister, wave_class, wave_types
from generator.kit.hardware_kinds import CAM, DISKS, ROLLERS, hardware_kind
from openscad_util import OPENSCAD, needs_openscad, problems, render, render_cached, run
from conftest import import_file

ROOT = Path(__file__).resolve().parents[1]
DEMO = str(ROOT / "examples" / "demo.toml")
PAPER = str(ROOT / "examples" / "paper.toml")

TOY = '''
"""A cosine cam with a third harmonic: w = w0 (cos 2t + a cos 6t) / (1 + a)."""
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from generator.geometry.wave_generators import Param, WaveGenerator, register


@register
@dataclass(frozen=True)
class Harmonic(WaveGenerator):
    a: float = 0.05
    name: ClassVar[str] = "toy-harmonic"
    params: ClassVar = (Param("harmonic", 0.05, "a, the share of cos 6 theta", range=(0, 0.1, False, False, ""),
                              attr="a"),)
    hardware: ClassVar = "cam"
    shape_param: ClassVar[str] = "harmonic"

    def _w(self, t):
        return self.w0 * (np.cos(2 * t) + self.a * np.cos(6 * t)) / (1 + self.a)

    def _dw(self, t):
        return self.w0 * (-2 * np.sin(2 * t) - 6 * self.a * np.sin(6 * t)) / (1 + self.a)

    def _d2w(self, t):
        return self.w0 * (-4 * np.cos(2 * t) - 36 * self.a * np.cos(6 * t)) / (1 + self.a)
'''


@pytest.fixture
def toy(tmp_path):
    """The toy type, registered from a module outside the package for the test's duration."""
    path = tmp_path / "toy_wave.py"
    path.write_text(textwrap.dedent(TOY))
    module = import_file(path, "toy_wave", in_sys_modules=True)
    try:
        yield module.Harmonic
    finally:
        unregister("toy-harmonic")
        del sys.modules["toy_wave"]


def test_the_five_types_and_their_hardware():
    # Pins the five built-in (paper) types on purpose: the other parametrised tests take wave_types().
    assert wave_types() == BUILTIN_TYPES == ("four-roller", "two-roller", "dual-disk", "cosine-cam", "elliptical")
    kinds = {k: hardware_kind(wave_class(k)) for k in wave_types()}
    assert kinds == {"four-roller": ROLLERS, "two-roller": ROLLERS, "dual-disk": DISKS, "cosine-cam": CAM,
                     "elliptical": CAM}
    # one module per type in the package folder
    folder = ROOT / "generator" / "geometry" / "wave_generators"
    for k in wave_types():
        assert wave_class(k).__module__ == f"generator.geometry.wave_generators.{k.replace('-', '_')}"
        assert (folder / f"{k.replace('-', '_')}.py").is_file()
    # the configuration's fields are the classes' own, with their ranges and wording
    section = C.schema()["wave_generator"]
    for k in wave_types():
        cls = wave_class(k)
        for p in cls.params + hardware_kind(cls).params:
            assert section[p.name].default == p.default and section[p.name].doc == p.description
    assert section["roller_angle"].allowed.startswith("at least 0 and below 40.7065 deg")
    assert section["type"].allowed == "four-roller, two-roller, dual-disk, cosine-cam, elliptical"


@pytest.mark.render
def test_a_new_type_is_one_file(toy, capsys, tmp_path):
    # its own formulas: the derivatives against central differences (the registry does not check them)
    w = toy(0.8, a=0.07)
    t = np.linspace(0.01, 2 * math.pi, 997)
    h = 1e-5
    assert np.max(np.abs(w.dw(t) - (w.w(t + h) - w.w(t - h)) / (2 * h))) < 1e-8
    assert np.max(np.abs(w.d2w(t) - (w.dw(t + h) - w.dw(t - h)) / (2 * h))) < 1e-8
    assert w.w(0.0) == pytest.approx(0.8) and w.w(0.5 * math.pi) == pytest.approx(-0.8)

    # the configuration: the type, its field and their messages
    assert "toy-harmonic" in wave_types()
    code, _, err = run_cli(capsys, "teeth", DEMO, "--set", "wave_generator.type=toy")
    assert code == 2 and err == ("hdgear: error: wave_generator.type: must be four-roller, two-roller, dual-disk, "
                                 "cosine-cam, elliptical, toy-harmonic, got 'toy'\n")
    code, _, err = run_cli(capsys, "teeth", DEMO, "--set", "wave_generator.type=toy-harmonic",
                           "--set", "wave_generator.harmonic=0.2")
    assert code == 2 and err == "hdgear: error: wave_generator.harmonic: must be 0 to 0.1, got 0.2\n"
    gs = load_config(DEMO, ["wave_generator.type=toy-harmonic", "wave_generator.harmonic=0.08"])
    assert gs.wave() == toy(1.0, a=0.08) and gs["flexspline.width"] == 10.0   # a cam follows the ring

    # the model: a cam whose profile is the toy's inner wall moved in by the race gap, checked here
    # from the curve's points alone (normals by differences of the point curve, not the derivatives)
    wp = build_model(gs).wave_parts
    assert wp.kind == "cam" and wp.hardware is CAM
    th = np.linspace(0, 2 * math.pi, 720, endpoint=False)
    q = gs.neutral_radius + gs.wave().w(th)
    P = np.stack([q * np.cos(th), q * np.sin(th)], -1)
    dq = 1e-6
    ahead = (gs.neutral_radius + gs.wave().w(th + dq))[:, None] * np.stack([np.cos(th + dq), np.sin(th + dq)], -1)
    behind = (gs.neutral_radius + gs.wave().w(th - dq))[:, None] * np.stack([np.cos(th - dq), np.sin(th - dq)], -1)
    tangent = (ahead - behind) / np.linalg.norm(ahead - behind, axis=1)[:, None]
    normal = np.stack([tangent[:, 1], -tangent[:, 0]], -1)     # outward for a counter-clockwise curve
    expect = P - (0.5 * gs.wall_thickness + gs["wave_generator.race_gap"]) * normal
    assert np.max(np.hypot(*(wp.profile - expect).T)) < 1e-6

    # the analyses list it; every command takes it
    from generator.analysis.perimeters import perimeter_table
    assert list(perimeter_table(gs))[-1] == "toy-harmonic"
    for command in ("check", "bom"):
        code, out, err = run_cli(capsys, command, DEMO, "--set", "wave_generator.type=toy-harmonic")
        assert code == 0, (command, err)
    if OPENSCAD is not None:
        out = tmp_path / "out"
        assert run_cli(capsys, "scad", DEMO, "--out", str(out), "--set", "wave_generator.type=toy-harmonic")[0] == 0
        text, _ = render(out / scad_file("wave_generator"), tmp_path / "toy.stl")
        assert "toy-harmonic wave generator" in (out / scad_file("wave_generator")).read_text()


def test_a_removed_type_is_refused(toy):
    load_config(DEMO, ["wave_generator.type=toy-harmonic"])
    unregister("toy-harmonic")
    try:
        with pytest.raises(ConfigError, match=r"^wave_generator.type: must be four-roller, two-roller, dual-disk, "
                                              r"cosine-cam, elliptical, got 'toy-harmonic'$"):
            load_config(DEMO, ["wave_generator.type=toy-harmonic"])
        with pytest.raises(ConfigError, match=r"^wave_generator.harmonic: unknown"):
            load_config(DEMO, ["wave_generator.harmonic=0.05"])
    finally:
        registry.register(toy)   # for the fixture's own unregister


def test_a_type_needs_a_hardware_kind_and_a_free_name():
    from generator.geometry.wave_generators import FourRoller, WaveGenerator
    with pytest.raises(TypeError, match="no hardware kind"):
        registry.register(type("Bare", (WaveGenerator,), {"name": "bare"}))
    with pytest.raises(ValueError, match="registered already"):
        registry.register(type("Twin", (FourRoller,), {}))


# ------------------------------------------------------------------------------------------
# flexspline.width = "auto"


def test_auto_width_is_a_tenth_of_the_pitch_diameter_or_what_the_bearings_need():
    for kind in wave_types():
        gs = load_config(DEMO, [f"wave_generator.type={kind}"])
        need = {"four-roller": 7.0, "two-roller": 7.0, "dual-disk": 10.0 + 1.0 + 10.0}.get(kind, 0.0)  # 608; 6814s
        assert gs["flexspline.width"] == max(10.0, need), kind     # m z1 / 10 = 1 mm x 100 / 10
    # the paper's set: 0.8 mm x 204 / 10 = 16.32, up to the 0.5 mm grid
    assert load_config(PAPER, ["flexspline.width=\"auto\""])["flexspline.width"] == 16.5
    # a width given is kept, and checked
    assert load_config(DEMO, ["wave_generator.type=dual-disk", "flexspline.width=25"])["flexspline.width"] == 25.0
    with pytest.raises(ConfigError, match=r'^flexspline.width: must be above 0 and below 1000 mm, or "auto", got'):
        load_config(DEMO, ["flexspline.width=\"wide\""])


def test_auto_disk_bearing_is_the_narrowest_that_fits():
    from generator.foundation.catalogue import BEARINGS, bearing
    from generator.geometry.wall_contact import disk_circle, disk_diameter_range
    gs = load_config(DEMO, ["wave_generator.type=dual-disk", "wave_generator.disk_bearing=auto"])
    b = bearing(gs["wave_generator.disk_bearing"])
    w0, r_m, t = gs.max_deformation, gs.neutral_radius, gs.wall_thickness
    lo, hi = disk_diameter_range(w0, r_m, t)
    # every bearing of the table a wrap angle can make the disks of is at least as wide
    assert b.width == min(c.width for c in BEARINGS.values() if lo <= c.outside <= hi)
    # its diameter fixed the wrap angle: the disk through the wall at 0 and +-C is the bearing
    assert gs.wrap_angle_source == b.name
    assert 2 * disk_circle(w0, r_m, t, math.radians(gs["wave_generator.wrap_angle"]))[1] == pytest.approx(b.outside)
    m = build_model(gs)
    assert m.wave_parts.bearing == b and gs["flexspline.width"] == 2 * b.width + m.wave_parts.gap
    # with a wrap angle given, "auto" cannot choose: one line says what to give
    with pytest.raises(ConfigError, match=r'^wave_generator.disk_bearing: "auto" picks the bearing .* wrap_angle = 25 '):
        load_config(DEMO, ["wave_generator.type=dual-disk", "wave_generator.disk_bearing=auto",
                           "wave_generator.wrap_angle=25"])
    # the paper's flexspline wants disks of 153.6 to 157.9 mm: the table has none, so "auto" says so
    with pytest.raises(ConfigError, match=r"^wave_generator.disk_bearing: no bearing of the table .* 153.59 to 157.92"):
        load_config(PAPER, ["wave_generator.type=dual-disk", "wave_generator.disk_bearing=auto",
                            "wave_generator.wrap_angle=\"auto\""])
    # for another type "auto" is no mistake: the wrap angle only serves the comparisons
    other = load_config(PAPER, ["wave_generator.disk_bearing=auto", "wave_generator.wrap_angle=\"auto\""])
    assert other["wave_generator.disk_bearing"] == "none" and other["wave_generator.wrap_angle"] == 30.0


# ------------------------------------------------------------------------------------------
# issue 8: every type from the demo alone


@needs_openscad
def test_every_type_builds_from_the_demo_alone(capsys, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    csg_seen: dict[str, tuple[str, str]] = {}
    jobs = []
    for kind in wave_types():
        overrides = ("--set", f"wave_generator.type={kind}")
        for command in ("check", "bom"):
            code, out, err = run_cli(capsys, command, DEMO, *overrides)
            assert code == 0 and err == "", (kind, command, err)
        folder = tmp_path / kind
        code, out, err = run_cli(capsys, "scad", DEMO, "--out", str(folder), *overrides)
        assert code == 0, (kind, err)
        # every file evaluates without a warning (all asserts run); the distinct printable parts render
        for name in scad_parts(load_config(DEMO, [f"wave_generator.type={kind}"])):   # the demo's: no hand crank
            code, text, _ = run(folder / scad_file(name), tmp_path / f"{kind}-{name}.csg")
            assert code == 0 and not problems(text), (kind, name, problems(text) or text[-500:])
            if name == "assembly":
                continue
            key = hashlib.sha256((tmp_path / f"{kind}-{name}.csg").read_bytes()).hexdigest()
            if key not in csg_seen:
                csg_seen[key] = (kind, name)
                jobs.append((kind, name, folder / scad_file(name), tmp_path / f"{kind}-{name}.stl"))
    # render_cached: the printed parts of each type are test_placements.py's (and the kit parts
    # test_kit.py's), rendered once in a test run
    with ThreadPoolExecutor(max_workers=2) as pool:
        list(pool.map(lambda j: render_cached(j[2], j[3]), jobs))
    for kind, name, _, stl in jobs:
        mesh = trimesh.load(stl)
        assert mesh.is_watertight and mesh.volume > 0, (kind, name)
    rendered = {(k, n) for k, n, _, _ in jobs}
    print(f"\n{len(jobs)} of {len(wave_types()) * (len(scad_parts(load_config(DEMO))) - 1)} parts rendered "
          f"(the others have the CSG tree of one rendered)")
    # each type's own parts were rendered for it: the wave generator, and the rings on its curve
    for kind in wave_types():
        for name in ("wave_generator", "flexspline_assembled"):
            assert (kind, name) in rendered, (kind, name)
