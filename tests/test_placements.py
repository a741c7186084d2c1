"""`hdgear placements` on the rendered meshes: the assembled kit, for all five wave generators.

For each wave generator type the demo's parts are rendered by OpenSCAD (the files `placements`
names, once each) and the bought parts' models are the ones `hdgear scad` wrote under
hardware/. Each file is moved by its placement matrix, at wave generator angles 0, 30 and 90
deg, and checked with manifold3d (tests/mesh_util.py):

* **no two parts overlap** beyond a designed press fit: :func:`designed_fits` lists every fit
  with the overlap its dimensions give (none for the demo: its printing.seat_fit and journal_fit are a
  clearance); every other pair overlaps by less than FACETS (the meshes' polygons);
* **no part floats**: each part lies within TOUCH of another (manifold3d's ``min_gap``: the
  shortest distance between the two placed surfaces, 0 where they touch or overlap), and
  these contacts join every part into one assembly;
* every ``on_axis`` part's own file has its axis on z through the origin (its bounding box is
  centred there, and its outermost vertices lie all round one circle centred there), and its
  matrix keeps that axis on the gear axis.
* every fastener (generator.kit.parts.hardware.fasteners): its head on its face (touching, not
  into it), its thread engaged in its insert, nut, printed pilot or the motor by ENGAGE, measured
  as its designed overlap over the thread's section; nothing that turns against it within 0.4 mm;
  and a straight rod of its hex key's size and short arm's length from its socket outwards clear of
  every part in the picture at each guide step that fits it.

The flexspline is the one part a rigid placement cannot show assembled: its entry places the
printed, undeformed cup (generator/outputs/part_placements.py says why). Its assembled state here is
assembly.scad's deformed loft at the same angle (the project's model of the cup on the wave
generator), joined with the placed cup's undeformed hub; the placed cup itself is checked for
its axis and for its bolt holes lining up with the output hub's at every angle.

Every type is the demo with `--set wave_generator.type=...` alone: the dual-disk's 21 mm tooth
ring (for its two 6814 bearings) is what the demo's `flexspline.width = "auto"` gives it.
"""

from __future__ import annotations

import dataclasses
import json
import math
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from generator.foundation.catalogue import SCREWS
from generator.outputs.bom import bom
from generator.config.reader import load_config
from generator.outputs.scad import emit
from generator.kit.housing import CS_FIT, MOTOR_TIP, NEMA17
from generator.foundation.layout import part_file, scad_file
from generator.kit.build import build_model
from generator.kit.parts.base import shift
from generator.kit.parts.hardware import KEY_SHORT_ARM, fasteners
from generator.outputs.guide import steps as guide_steps
from generator.outputs.part_placements import SAGITTA, SHAFT_LENGTH, placements
from cli_util import run_cli
from conftest import EXAMPLES
from mesh_util import contact_groups, cylinder, pair_report, solid
from openscad_util import OPENSCAD, render_cached
from tool_guard import uses
from test_kit import _circle_centre

DEMO = EXAMPLES / "demo.toml"
#: The least change that builds the dual-disk from the demo today (see the module docstring).
TYPES = {"four-roller": [], "two-roller": [], "dual-disk": [], "cosine-cam": [], "elliptical": []}
PHASES = (0.0, 30.0, 90.0)
#: Overlap two placed meshes may have without a designed fit [mm^3]: where two surfaces meet, the
#: polygons of their circles (OpenSCAD's $fa/$fs, the hardware models' SAGITTA) and float32 STL
#: coordinates cross by micrometres over a contact's area (measured: at most 1.3e-4 mm^3, a
#: two-roller's bearing on the deformed wall).
FACETS = 5e-3


def _touch(gs) -> float:
    """Largest distance at which a part still counts as resting on another [mm]: the widest
    radial clearance of the fits that locate a part (half the bearing fit, half the shaft
    clearance, half the centring clearance of the circular spline and the skirt), plus 0.01 mm for the polygons."""
    return max(0.5 * abs(gs["printing.seat_fit"]), 0.5 * abs(gs["printing.journal_fit"]),
               0.5 * gs["printing.shaft_clearance"], 0.5 * gs["printing.centring_clearance"]) + 0.01


def designed_fits(model) -> dict[tuple[str, str], tuple[float, float]]:
    """The designed fits of the kit: {(part, part): (overlap [mm^3], allowed deviation [mm^3])}.

    Press fits, from the dimensions: a bearing on a printed peg or journal of diameter a (bore d)
    overlaps it by pi / 4 (a^2 - d^2) B over its width B where a > d, a bearing in a printed
    seat of diameter s (outside D) by pi / 4 (D^2 - s^2) B where s < D; a clearance fit (a <= d,
    s >= D, as the demo's printing.seat_fit = journal_fit = 0.05 mm make them) gives 0. Allowed: FACETS,
    or 2 % of a press fit's volume (the polygons of both circles).

    The dual-disk's disks touch the deformed wall over the whole wrap, |theta| <= C at 0 and 180
    deg (tests/test_demo.py: the disk circle is within 0.2 um of the theory's wall there), not
    along a line like the rollers: designed 0, allowed the contact area 2 C r_in B times the
    inner wall polygon's sagitta r_in (1 - cos(pi / N)) (N points, gear_set_points.scad's
    hd_inner_wall) plus those 0.2 um.

    Every fastener's thread (generator.kit.parts.hardware.fasteners): its shank in its insert's or
    nut's minor-diameter bore, a printed pilot or the motor's body, :func:`thread_fit`.
    """
    hk, wp = model.housing, model.wave_parts

    def press(inner, outer, width):
        v = max(0.0, math.pi / 4 * (inner ** 2 - outer ** 2)) * width
        return v, max(FACETS, 0.02 * v)
    b = hk.bearing
    fits = {("housing", "output_bearing"): press(b.outside, hk.seat, b.width),
            ("output_hub", "output_bearing"): press(hk.journal, b.bore, b.width),
            ("housing", "output_bearing_lower"): press(b.outside, hk.seat, b.width),
            ("output_hub", "output_bearing_lower"): press(hk.journal, b.bore, b.width)}
    if wp.kind != "cam":
        bore = wp.bearing.bore if wp.bearing else wp.axle
        for i in range(len(wp.centers)):
            fits[("wave_generator", f"wave_generator_bearing_{i + 1}")] = press(wp.axle, bore, wp.width)
    for f in fasteners(model, 0.0):
        if f.thread in ("insert", "nut", "printed", "motor"):
            fits[(f.holder, f.name)] = thread_fit(f)
    if wp.kind == "disks":
        r, n = model.round_inner_radius, len(model.inner)
        wrap = math.radians(model.gear_set["wave_generator.wrap_angle"])
        area = 2 * wrap * r * wp.width
        for i in range(len(wp.centers)):
            fits[("flexspline", f"wave_generator_bearing_{i + 1}")] = (0.0, area * (r * (1 - math.cos(math.pi / n)) + 2e-4))
    if hk.input_bearing is not None:
        ib = hk.input_bearing
        fits[("motor_mount", "input_bearing")] = press(ib.outside, hk.pilot, ib.width)
    return fits


def thread_fit(f) -> tuple[float, float]:
    """A fastener's designed thread overlap [mm^3] and its allowed deviation: the shank (d) in its
    holder's modelled bore b (an insert's or a nut's minor diameter, a printed pilot, 0 in the
    motor's solid body) over the thread engaged L, pi / 4 (d^2 - b^2) L; allowed FACETS or the
    polygons' share, each circle's polygon within SAGITTA of it: 2 pi (d + b) / 2 SAGITTA L."""
    d = SCREWS[f.size].diameter
    v = math.pi / 4 * (d ** 2 - f.bore ** 2) * f.engaged
    return v, max(FACETS, math.pi * (d + f.bore) * SAGITTA * f.engaged)


def _only_flexspline(model, phase: float) -> list[str]:
    """assembly.scad's defines that leave only the deformed flexspline, at wave generator angle `phase`."""
    hide = ["circular_spline", "wave_generator", "spacer", "kit"]
    if model.wave_parts.kind != "cam":
        hide.insert(2, "bearings")
    return [f"show_{q}=false" for q in hide] + ([f"wave_generator_angle={phase:g}"] if phase else [])


@pytest.fixture(scope="module", params=list(TYPES))
@uses("render", "mesh")
def drive(request, tmp_path_factory):
    """One wave generator type: its model, placements at PHASES, the files as solids, the lofts."""
    if OPENSCAD is None:
        pytest.skip("openscad is not on PATH")
    trimesh = pytest.importorskip("trimesh")
    kind = request.param
    model = build_model(load_config(DEMO, [f"wave_generator.type={kind}", *TYPES[kind]]))
    d = tmp_path_factory.mktemp(kind)
    emit(model, d)
    places = {ph: placements(model, ph) for ph in PHASES}
    printed = sorted({p["file"] for p in places[0.0] if p["kind"] == "print"})
    jobs = [(d / part_file(Path(f).stem, "scad"), d / f, ()) for f in printed]
    jobs += [(d / scad_file("assembly"), d / f"loft_{ph:g}.stl", tuple(_only_flexspline(model, ph)))
             for ph in PHASES]
    with ThreadPoolExecutor(max_workers=2) as pool:
        list(pool.map(lambda j: render_cached(j[0], j[1], *j[2]), jobs))
    meshes = {f: trimesh.load(d / f) for f in {p["file"] for p in places[0.0]}}
    return {"kind": kind, "model": model, "dir": d, "places": places, "mesh": meshes,
            "solid": {f: solid(m) for f, m in meshes.items()},
            "loft": {ph: solid(trimesh.load(d / f"loft_{ph:g}.stl")) for ph in PHASES}, "cache": {}, "report": {}}


def assembled(drive, phase: float) -> tuple[dict, dict]:
    """Every placed part at `phase` as manifold3d solids, and each part's (file, 4 x 4 matrix).

    The flexspline in its deformed state is three pieces: the loft at that angle above the
    diaphragm (the deformed wall and tooth ring), and the placed printed cup's diaphragm and hub
    (undeformed: the loft has neither the hub nor its holes)."""
    model = drive["model"]
    sol, pose = {}, {}
    for p in drive["places"][phase]:
        m = np.array(p["matrix"])
        sol[p["name"]] = drive["solid"][p["file"]].transform(m[:3])
        pose[p["name"]] = (p["file"], m)
    d = model.cup.diaphragm
    cup = sol["flexspline"]
    hub = cup ^ cylinder(model.cup.hub_thickness + 1.0, 0.5 * model.cup.hub_diameter + 1.0, 360).translate((0, 0, d))
    sol["flexspline"] = [drive["loft"][phase].trim_by_plane((0, 0, 1), d), cup.trim_by_plane((0, 0, -1), -d), hub]
    pose["flexspline"] = (("deformed", phase), np.eye(4))
    return sol, pose


def report(drive, phase: float) -> tuple[dict, dict]:
    """The parts at `phase` and :func:`mesh_util.pair_report` of them (pairs computed once per
    relative pose over the angles), within 4 TOUCH."""
    if phase not in drive["report"]:
        sol, pose = assembled(drive, phase)

        def key(a, b):
            (fa, ma), (fb, mb) = pose[a], pose[b]
            return fa, fb, tuple(np.round(np.linalg.inv(ma) @ mb, 9).ravel())
        rep = pair_report(sol, 4 * _touch(drive["model"].gear_set), drive["cache"], key)
        drive["report"][phase] = (sol, rep)
    return drive["report"][phase]


@pytest.mark.parametrize("phase", PHASES)
def test_no_overlap_beyond_the_designed_fits(drive, phase):
    sol, rep = report(drive, phase)
    fits = designed_fits(drive["model"])
    found = {pair: v for pair, (v, _) in rep.items()}
    worst = max(((v, pair) for pair, v in found.items() if pair not in fits and pair[::-1] not in fits),
                default=(0.0, None))
    print(f"\n{drive['kind']} at {phase:g} deg: {len(sol)} parts, {len(found)} pairs close enough to check; "
          f"largest overlap without a designed fit {worst[0]:.2e} mm^3 {worst[1]}")
    for pair, (want, tol) in fits.items():
        got = found.get(pair, found.get(pair[::-1], 0.0))
        print(f"  designed {pair[0]} / {pair[1]}: {got:.3e} mm^3 (designed {want:.3e}, allowed +-{tol:.1e})")
        assert abs(got - want) <= tol, (pair, got, want, tol)
    for pair, v in found.items():
        if pair not in fits and pair[::-1] not in fits:
            assert v < FACETS, (drive["kind"], phase, pair, v)


@pytest.mark.parametrize("phase", PHASES)
def test_no_part_floats(drive, phase):
    """Each part rests on another, and the contacts join all of them into one drive."""
    sol, rep = report(drive, phase)
    tol = _touch(drive["model"].gear_set)
    groups, nearest = contact_groups(list(sol), rep, tol)
    print(f"\n{drive['kind']} at {phase:g} deg: nearest neighbour of each part (touching within {tol:g} mm)")
    for name, (other, gap) in sorted(nearest.items(), key=lambda kv: -kv[1][1]):
        print(f"  {name:26s} {str(other):26s} {gap:.4f} mm")
        assert gap <= tol, (drive["kind"], phase, name, other, gap)
    assert len(groups) == 1, groups


#: What carries what [mm]: these pairs touch, within the clearance of the fit between them (the
#: output bearing's 0.025 mm radial push fit, the skirt's CS_FIT on the housing: the demo's
#: printing.centring_clearance / 2) and the polygons.
CARRIES = [("output_bearing", "housing", 0.05), ("output_bearing", "output_hub", 0.05),
           ("output_bearing_lower", "housing", 0.05), ("output_bearing_lower", "output_hub", 0.05),
           ("bearing_spacer_top", "output_bearing", 1e-3), ("bearing_spacer_middle", "output_bearing", 1e-3),
           ("bearing_spacer_middle", "output_bearing_lower", 1e-3), ("bearing_spacer_bottom", "output_bearing_lower", 1e-3),
           ("bearing_spacer_bottom", "output_hub", 1e-3), ("flexspline", "output_hub", 1e-3),
           ("spacer", "flexspline", 1e-3),
           ("circular_spline", "housing", 1e-3), ("motor_mount", "circular_spline", 1e-3),
           ("motor_mount", "housing", CS_FIT + 0.05), ("motor", "motor_mount", 1e-3), ("motor_shaft", "motor", 1e-3)]
#: ... the knob on the dual-shaft motor's rear shaft (printing.seat_fit / 2 radially, the polygons), the
#: rear shaft from the body's back (generator/kit/parts/input.py), where the input has them (INPUT_PAIRS).
INPUT_PAIRS = {"knob": [("knob", "motor_rear_shaft", 0.035), ("motor_rear_shaft", "motor", 1e-3)]}
#: ... and each mounting screw's head seated on the flange (and in its hole, clear of its wall).
CARRIES += [(f"mount_screw_{i + 1}", "housing", 1e-3) for i in range(4)]
#: ... and each roller's retainer (where the hardware kind has one): the washer on its bearing's
#: face, the screw's head on the washer (tests/test_roller_retainer.py has the pilot on the mesh).
RETAINED = [("roller_washer_{}", "wave_generator_bearing_{}", 1e-3), ("roller_screw_{}", "roller_washer_{}", 1e-3)]
#: Turning parts and the standing parts beside them keep generator.kit.housing's RUN_GAP (0.5 mm; 0.4 with the polygons).
#: The wave generator, clamped on the motor shaft, runs that far above the spacer (a catch should
#: the set screw slip); a hand crank's rests on the spacer instead (CARRIES then).
RUNS = [("flexspline", "housing"), ("output_hub", "housing"), ("wave_generator", "motor_mount"),
        ("flexspline", "motor_mount"), ("bearing_spacer_top", "housing"), ("bearing_spacer_middle", "housing"),
        ("bearing_spacer_bottom", "housing")]


@pytest.mark.parametrize("phase", PHASES)
def test_what_carries_what_touches_and_turning_parts_run_free(drive, phase):
    """The contacts the kit is designed with, pair by pair: CARRIES; each wave generator bearing on
    its peg or journal and on the deformed wall (a cam keeps printing's race_gap from it instead);
    and RUNS apart."""
    sol, rep = report(drive, phase)
    far = 4 * _touch(drive["model"].gear_set)
    wp = drive["model"].wave_parts

    def gap(a, b):
        return rep.get((a, b), rep.get((b, a), (0.0, far)))[1]
    clamped = wp.input.kind != "hex"
    pairs = list(CARRIES) + [(f"wave_generator_bearing_{i + 1}", q, 1e-3) for i in range(len(wp.centers))
                             for q in ("wave_generator", "flexspline")]
    pairs += [] if clamped else [("wave_generator", "spacer", 1e-3)]
    placed = {p["name"] for p in drive["places"][phase]}
    runs = list(RUNS)
    if "knob" in placed:      # the knob turns 0.5 mm clear of the motor's back
        pairs += INPUT_PAIRS["knob"]
        runs.append(("knob", "motor"))
    if wp.retainer is not None:
        pairs += [(a.format(i + 1), b.format(i + 1), tol) for i in range(len(wp.centers)) for a, b, tol in RETAINED]
    for a, b, tol in pairs:
        assert gap(a, b) <= tol, (drive["kind"], phase, a, b, gap(a, b))
    if wp.kind == "cam":
        g = gap("wave_generator", "flexspline")
        print(f"\n{drive['kind']} at {phase:g} deg: cam {g:.4f} mm from the deformed wall (race_gap {wp.race_gap:g})")
        assert g == pytest.approx(wp.race_gap, abs=0.005)
    for a, b in runs + ([("wave_generator", "spacer")] if clamped else []):
        assert gap(a, b) >= 0.4, (drive["kind"], phase, a, b, gap(a, b))


# --- fasteners ------------------------------------------------------------------------------------
#: Least thread engaged, in nominal diameters d, by what holds it: a heat-set insert or a thread
#: formed in a printed pilot 1.5 d (the issue's rule for threads in the printed parts; the cup's hub
#: bolts included, in the output hub's inserts); the mounting screws' thread below the flange, for
#: the maker's nut or tapped plate, 1.5 d. The one place 1.5 d cannot be had is the motor's: the
#: NEMA 17's tapped M3 holes are 4.5 mm deep (NEMA17["thread_depth"], the common 17HS motor
#: drawings' "4 x M3, depth 4.5"), and a screw stops MOTOR_TIP (0.5 mm) short of their end so that
#: it never bottoms: (4.5 - 0.5) / 3 = 1.33 d, the motor's limit (the BOM's use text says so).
ENGAGE = {"insert": 1.5, "printed": 1.5, "none": 1.5,
          "motor": (NEMA17["thread_depth"] - MOTOR_TIP) / SCREWS[NEMA17["screw"]].diameter}
#: The fasteners whose thread is a nut's, each with why it is not 1.5 d: a nut's whole height m is
#: what there is to engage (ISO 4032: m = 0.8 d for M3, as strong as its screw, ISO 898-2). The
#: roller carriers' clamp has a heat-set insert in its boss (1.58 d, ENGAGE["insert"]); the cams'
#: and the dual-disk's set screw still sits 41 mm inside the cam (turned from its rim) or under the
#: hub's journals (turned from a key pocket), where no soldering iron reaches to press an insert.
NUT_EXCEPTIONS = {"set_screw": "the cams' and the dual-disk's clamp: its set screw through one ISO 4032 nut in "
                               "the slot (0.8 d), a point's push on the D-flat, not a tensile joint; no insert can be "
                               "pressed in that deep (issue 17 item 5, open for these types)"}
#: The hardware kinds whose clamp takes a nut (NUT_EXCEPTIONS); the rollers' takes an insert.
NUT_KINDS = ("cam", "disks")


def _guide_name(name: str, fast: dict) -> str:
    """The name the guide's steps (GuideStep.fitted) give a placed part."""
    if name in fast:
        return fast[name].guide
    for prefix, guide in (("bearing_spacer_", "bearing_spacers"), ("output_bearing", "output_bearing"),
                          ("wave_generator_bearing_", "bearings"), ("roller_washer_", "bearings"),
                          ("motor_shaft", "motor"), ("input_shaft", "motor"), ("input_bearing", "motor_mount")):
        if name.startswith(prefix):
            return guide
    return name


def _present(guide: str) -> list[tuple[int, set]]:
    """For each guide step that fits `guide`: (its position, the names in the picture when it goes
    in): a step on the bench (alone), its own names up to `guide`; else every name the steps
    before fitted in the drive, and this step's up to `guide` (a step's names are in the order its
    text fits them)."""
    out, before = [], set()
    for st in guide_steps():
        if guide in st.fitted:
            mine = set(st.fitted[:st.fitted.index(guide) + 1])
            out.append((st.position, mine if st.alone else before | mine))
        if not st.alone:
            before |= set(st.fitted)
    return out


def _head(f):
    """A cap screw's head as a solid where the fastener sits (None for the rest)."""
    if not f.model.startswith("screw_"):
        return None
    sc = SCREWS[f.size]
    return cylinder(sc.head_height, 0.5 * sc.head_diameter, 96).transform(f.matrix[:3])


def _key_line(f):
    """The straight reach the fastener's key needs: a rod of the key's size s (its inscribed circle),
    from 0.01 mm off the socket's face outwards along the screw's axis, KEY_SHORT_ARM[s] long."""
    point, axis = f.socket
    arm = KEY_SHORT_ARM[f.key]
    rod = cylinder(arm - 0.01, 0.5 * f.key, 24).translate((0, 0, 0.01))
    z = axis / np.linalg.norm(axis)
    x = np.cross(z, [0.0, 1.0, 0.0] if abs(z[1]) < 0.9 else [1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    frame = np.c_[x, np.cross(z, x), z, point]
    return rod.transform(frame), arm


def fastener_measures(f, sol, present=None):
    """The measures of one placed fastener against the placed parts `sol` (name -> solid):
    ``seat`` (overlap [mm^3], gap [mm], up to 1 mm) of its head (a nut's, an insert's or a set screw's whole
    model) with the part it bears on; ``engaged`` the thread length in its holder measured on the
    meshes, the overlap over pi / 4 (d^2 - b^2) (the mounting screws': their shank below the
    flange's underside, its volume over pi / 4 d^2); ``key`` (overlap [mm^3], the part) of its key's
    reach with the parts in `present`, the largest."""
    from mesh_util import pair_report as pr
    d = SCREWS[f.size].diameter
    head = _head(f)
    seat = pr({"a": head if head is not None else sol[f.name], "b": sol[f.seat]}, 1.0)
    out = {"seat": next(iter(seat.values()), (0.0, 1.0))}
    if f.thread == "none":
        base = sol[f.seat].bounding_box()[2]          # the housing's lowest face, the flange's underside
        below = sol[f.name].trim_by_plane((0, 0, -1), -base)
        out["engaged"] = below.volume() / (math.pi / 4 * d ** 2)
    elif f.thread:
        out["engaged"] = (sol[f.name] ^ sol[f.holder]).volume() / (math.pi / 4 * (d ** 2 - f.bore ** 2))
    if f.key is not None and present is not None:
        rod, _ = _key_line(f)
        box = np.array(rod.bounding_box())

        def apart(q):
            b = np.array(q.bounding_box())
            return bool(np.any(b[:3] > box[3:]) or np.any(box[:3] > b[3:]))
        hits = [(sum((rod ^ q).volume() for q in (sol[n] if isinstance(sol[n], list) else [sol[n]]) if not apart(q)), n)
                for n in present if n != f.name]
        out["key"] = max(hits, default=(0.0, None))
    return out


def _slack(f) -> float:
    """How much shorter the measured thread length may come out than the true one [mm]: the
    polygons' share of the thread's overlap (thread_fit's allowance over pi / 4 (d^2 - b^2))."""
    d = SCREWS[f.size].diameter
    return math.pi * (d + f.bore) * SAGITTA * f.engaged / (math.pi / 4 * (d ** 2 - f.bore ** 2))


def _poses(drive) -> dict:
    """{phase: {name: 4 x 4 matrix}} of the placed parts."""
    return {ph: {p["name"]: np.array(p["matrix"]) for p in drive["places"][ph]} for ph in PHASES}


def _turns_against(poses, a: str, b: str) -> bool:
    """Do a and b move relative to each other between the PHASES?"""
    rel = [np.linalg.inv(poses[ph][a]) @ poses[ph][b] for ph in PHASES]
    return any(not np.allclose(r, rel[0], atol=1e-9) for r in rel[1:])


def test_every_fastener_seats_and_engages(drive):
    """Every placed screw, nut, insert and set screw, measured on the placed meshes (at 0 deg: each
    turns with what it sits in, test_no_fastener_runs_against_a_turning_part): its head (a nut's
    face, an insert's outside, a set screw's point) on its part, touching and not into it; its
    thread engaged in its holder by ENGAGE (a nut: through its whole height). No overlap with
    anything else is test_no_overlap_beyond_the_designed_fits' (the thread's is designed_fits')."""
    sol, _ = report(drive, 0.0)
    model = drive["model"]
    tol = _touch(model.gear_set)
    fast = {f.name: f for f in fasteners(model, 0.0)}
    lines = {}
    for f in fast.values():
        got = fastener_measures(f, sol)
        v, g = got["seat"]
        limit = tol if f.model.startswith("set_screw_") else 1e-3
        assert v < FACETS and g <= limit, (drive["kind"], f.name, f.seat, v, g)
        if f.thread:
            d = SCREWS[f.size].diameter
            # a thread in a nut is an exception the test names (NUT_EXCEPTIONS), never a silent pass
            assert f.thread != "nut" or (f.name in NUT_EXCEPTIONS and model.wave_parts.kind in NUT_KINDS), \
                (drive["kind"], f.name, "a nut's 0.8 d, not 1.5 d")
            need = SCREWS[f.size].nut_height if f.thread == "nut" else ENGAGE[f.thread] * d
            lines.setdefault(f.name.rstrip("0123456789_"), f"  {f.name:16s} on {f.seat:16s} {g:.4f} mm; {f.thread:7s} "
                             f"{got['engaged']:.3f} mm engaged ({got['engaged'] / d:.2f} d, needs {need:.2f})")
            assert got["engaged"] >= need - _slack(f), (drive["kind"], f.name, got["engaged"], need)
    print(f"\n{drive['kind']}: {len(fast)} fasteners seated (within 1e-3 mm, the set screw's point within {tol:g}); "
          f"each kind's first:\n" + "\n".join(lines.values()))


@pytest.mark.parametrize("phase", PHASES)
def test_no_fastener_runs_against_a_turning_part(drive, phase):
    """Each fastener stays with the parts it bears on and is held by (their relative pose the same
    at every angle), and whatever moves against it keeps 0.4 mm (RUN_GAP with the polygons)."""
    _, rep = report(drive, phase)
    fast = {f.name: f for f in fasteners(drive["model"], phase)}
    poses = _poses(drive)
    for f in fast.values():
        for other in (f.seat, f.holder):
            assert not other or not _turns_against(poses, f.name, other), (f.name, other)
    near = 0
    for (a, b), (v, g) in rep.items():
        if (a in fast or b in fast) and g < 0.4:
            near += 1
            assert not _turns_against(poses, a, b), (drive["kind"], phase, a, b, v, g)
    print(f"\n{drive['kind']} at {phase:g} deg: {near} pairs with a fastener within 0.4 mm, none turning")


def test_every_screw_is_reachable_by_its_key(drive):
    """At each guide step that fits a screw (the set screw: started at the wave generator,
    tightened on the motor, and in the drive after), a straight rod of its key's size and
    KEY_SHORT_ARM's length from the socket outwards along its axis misses every part in the
    picture when it goes in (the step's parts up to it; before it, the drive's parts of the steps
    before: guide_steps)."""
    sol, _ = report(drive, 0.0)
    fast = {f.name: f for f in fasteners(drive["model"], 0.0)}
    checked = 0
    for f in fast.values():
        if f.key is None:
            continue
        steps = _present(f.guide)
        assert steps, (f.name, f.guide)        # every screw goes in at some step of the guide
        for position, names in steps:
            present = [n for n in sol if _guide_name(n, fast) in names]
            v, hit = fastener_measures(f, sol, present)["key"]
            assert v < FACETS, (drive["kind"], f.name, position, hit, v)
            checked += 1
    print(f"\n{drive['kind']}: {checked} key reaches clear (ISO 2936 short arms: "
          f"{', '.join(f'{s:g} mm key {KEY_SHORT_ARM[s]:g} mm' for s in sorted({f.key for f in fast.values() if f.key}))})")


def test_a_key_reach_is_checked_against_the_picture_of_its_step():
    """_present (no render): the motor's screws go in on the bench with the mount and the motor
    only (the wave generator comes after them in the step), and with the drive's parts at the
    motor mount's step, where the wave generator again comes after them; the set screw
    is started with the wave generator alone, tightened with the motor and its screws there, and
    goes in with them all; the circular spline's screws see everything fitted before them."""
    steps = {st.position: st for st in guide_steps()}
    motor = dict(_present("motor_screws"))
    assert motor[80] == {"motor_mount", "motor", "motor_screws"}
    assert {"housing", "circular_spline", "flexspline"} <= motor[90] and "wave_generator" not in motor[90]
    setscrew = dict(_present("set_screw"))
    assert setscrew[40] == {"wave_generator", "bearings", "set_screw"}
    assert setscrew[80] == {"motor_mount", "motor", "motor_screws", "wave_generator", "bearings", "set_screw"}
    cs = dict(_present("cs_screws"))
    assert set(cs) == {90} and cs[90] >= set(steps[70].fitted) | set(steps[90].fitted) and "mount_screws" not in cs[90]


@pytest.mark.parametrize("phase", [30.0])
def test_the_spacer_is_located_on_the_cup_hub_not_on_the_shaft(drive, phase):
    """Issue 17 item 3: the spacer's foot lies on the cup's hub (its lowest point on the hub's face) under
    the hub bolts' heads, each head seated on the foot's top (the foot's thickness above the hub), each
    shank in its foot hole with the hole's clearance, (hole - d) / 2 less the polygons, so that the
    bolts centre it; the motor shaft's end, which located it before, stays clear of it by more than
    the play the bolts leave (the D-bore's clearance and more)."""
    sol, rep = report(drive, phase)
    model = drive["model"]
    k, hub = model.kit, model.cup.hub_thickness
    sp = sol["spacer"]
    assert sp.bounding_box()[2] == pytest.approx(hub, abs=1e-4)
    screws = sorted(n for n in sol if n.startswith("hub_screw_"))
    assert len(screws) == k.foot_holes[0] == model.cup.bolts[0]
    d = SCREWS[model.gear_set["printing.screw"]].diameter
    play = 0.5 * (k.foot_holes[1] - d)
    for n in screws:
        s = sol[n]
        head = s.trim_by_plane((0, 0, 1), hub + k.foot + 1e-3)            # the head, above the foot's top
        shank = s.trim_by_plane((0, 0, -1), -(hub + k.foot - 1e-3))       # the shank, through foot and hub
        ring = sp.trim_by_plane((0, 0, -1), -(hub + k.foot + 1e-3))       # the foot
        g_head, g_shank = head.min_gap(sp, 1.0), shank.min_gap(ring, 1.0)
        assert (s ^ sp).volume() < 1e-4, n
        assert g_head < 2e-3 and s.bounding_box()[5] > hub + k.foot, (n, g_head)     # seated on the foot
        assert 0.5 * play <= g_shank <= play + 1e-3, (n, g_shank, play)                # in its hole, centring it
    print(f"\n{drive['kind']}: the foot on the hub at z {sp.bounding_box()[2]:.4f}, the {len(screws)} heads on its "
          f"top, each shank {g_shank:.3f} mm from its hole ({play:g} mm radial play)")
    if "motor_shaft" in sol:      # (pair_report stops at 4 TOUCH: measured here)
        g = sp.min_gap(sol["motor_shaft"], 2.0)
        print(f"  the motor shaft {g:.3f} mm from the spacer")
        assert g >= 0.5 * (k.spacer_inside - model.gear_set["wave_generator.shaft_size"]) - 0.01, g
        assert g > play, (g, play)     # shifted by the bolts' play, it still clears the shaft


def _outermost(vertices, band=0.05):
    """The vertices within `band` of the largest radius from the z axis."""
    r = np.hypot(vertices[:, 0], vertices[:, 1])
    return vertices[r > r.max() - band]


def test_on_axis_parts_are_on_the_gear_axis(drive):
    """The file: bounding box centred on z, outermost vertices all round a circle about z. The
    matrix: z stays z (turned over or not) and the axis moves only along itself, at every angle;
    the placed mesh's box stays centred on the gear axis."""
    checked = 0
    for phase in PHASES:
        for p in drive["places"][phase]:
            if not p["on_axis"]:
                continue
            v = np.asarray(drive["mesh"][p["file"]].vertices)
            lo, hi = v.min(0), v.max(0)
            assert np.abs(0.5 * (lo + hi)[:2]).max() < 1e-3, (p["name"], lo, hi)
            rim = _outermost(v)
            sectors = np.unique(np.floor(np.degrees(np.arctan2(rim[:, 1], rim[:, 0])) % 360 / 10))
            centre, radius = _circle_centre(rim[:, :2])
            assert len(sectors) == 36 and np.hypot(*centre) < 1e-3, (p["name"], len(sectors), centre)
            assert radius == pytest.approx(0.5 * (hi - lo)[0], abs=0.01)
            m = np.array(p["matrix"])
            assert np.allclose(m[:3, 2], [0, 0, m[2, 2]]) and abs(abs(m[2, 2]) - 1) < 1e-12, p["name"]
            assert np.allclose(m[:2, 3], 0, atol=1e-12) and np.allclose(m[2, :2], 0, atol=1e-12), p["name"]
            w = v @ m[:3, :3].T + m[:3, 3]
            assert np.abs(0.5 * (w.min(0) + w.max(0))[:2]).max() < 2e-3, (p["name"], phase)
            checked += 1
    names = {p["name"] for p in drive["places"][0.0] if p["on_axis"]}
    assert {"flexspline", "circular_spline", "housing", "motor_mount", "output_hub", "output_bearing"} <= names
    print(f"\n{drive['kind']}: {len(names)} parts on the axis, checked at {len(PHASES)} angles ({checked} placements)")


def _hole_angles(man, z, radius):
    """Angles [deg] of the holes centred `radius` from the axis in the slice of `man` at height z."""
    from mesh_util import polygons
    sec = polygons(man.slice(z))
    out = []
    for poly in getattr(sec, "geoms", [sec]):
        for ring in poly.interiors:
            c = np.asarray(ring.centroid.coords)[0]
            if abs(np.hypot(*c) - radius) < 0.5:
                out.append(math.degrees(math.atan2(c[1], c[0])) % 360)
    return np.sort(out)


def _same_angles(a, b, tol=0.01) -> bool:
    """Two sets of angles [deg] are the same, each within `tol` of one of the other (modulo 360)."""
    d = np.abs((np.asarray(a)[:, None] - np.asarray(b)[None, :] + 180) % 360 - 180)
    return len(a) == len(b) and d.min(1).max() < tol and d.min(0).max() < tol


@pytest.mark.parametrize("phase", PHASES)
def test_flexspline_bolts_line_up_with_the_output_hub(drive, phase):
    """The cup and the output hub turn together: at every angle the cup's hub bolt holes stand over
    the output hub's (both found on the placed meshes), and the cup's bottom rests on the hub."""
    model = drive["model"]
    by = {p["name"]: p for p in drive["places"][phase]}
    cup = solid(drive["mesh"][by["flexspline"]["file"]], np.array(by["flexspline"]["matrix"]))
    hub = solid(drive["mesh"][by["output_hub"]["file"]], np.array(by["output_hub"]["matrix"]))
    n, _, circle = model.cup.bolts
    a = _hole_angles(cup, 0.5 * model.cup.diaphragm, 0.5 * circle)
    b = _hole_angles(hub, -1.0, 0.5 * circle)
    assert len(a) == len(b) == n, (a, b)
    assert _same_angles(a, b), (a, b)
    # and they turned with the output: the cup's own holes (its file) turned by -phase / ratio
    own = _hole_angles(solid(drive["mesh"][by["flexspline"]["file"]]), 0.5 * model.cup.diaphragm, 0.5 * circle)
    assert _same_angles(a, own - phase / model.ratio), (a, own, phase)
    assert cup.min_gap(hub, 1.0) < 1e-3


def test_placements_name_the_files_and_the_bill_of_materials(drive, capsys):
    """Every placed file is written (hardware) or rendered (print) in the output folder, every
    item is one of the BOM's, as many placed as the BOM's qty (every screw, nut, insert and the set
    screw among them); the BOM's bought parts not placed are the hand crank's hex key, the tools
    and the electronics; the CLI prints the same JSON."""
    model, d = drive["model"], drive["dir"]
    rows = bom(model, d)
    items = {r["item"]: r for r in rows}
    for p in drive["places"][0.0]:
        assert (d / p["file"]).is_file(), p["file"]
        assert p["item"] in items and items[p["item"]]["kind"] == p["kind"], p["item"]
        if p["kind"] == "print":
            assert items[p["item"]]["file"] == p["file"]
    placed = {p["item"] for p in drive["places"][0.0]}
    count = {}
    for p in drive["places"][0.0]:
        count[p["item"]] = count.get(p["item"], 0) + 1
    for r in rows:
        if r["item"] in placed:
            # the motor is three models: its body, its front shaft and its rear shaft (the knob's)
            qty = 1 if r["item"].startswith("stepper motor") else r["qty"]
            assert count[r["item"]] == qty * (3 if r["item"].startswith("stepper motor") else 1), r["item"]
        elif r["section"] == "buy":
            assert r["item"].startswith(("grease", "hex key")), r
        elif r["section"] == "print":
            assert r["item"].startswith("fit coupon"), r       # test prints, not part of the drive
        else:
            assert r["section"] in ("tools", "electronics"), r   # what assembles or drives it, not in it
    if drive["kind"] == "four-roller":
        code, out, err = run_cli(capsys, "placements", str(DEMO), "--phase", "30", "--format", "json")
        assert code == 0 and not err
        assert json.loads(out) == json.loads(json.dumps(drive["places"][30.0]))


def test_hardware_models_have_the_real_sizes(drive):
    """Each bought part's model, measured on its mesh: a bearing's outside, bore and width, the
    motor's body, pilot boss and D-shaft (the kit's NEMA 17 numbers), a screw's head and shank and
    length, a nut's flats, height and minor-diameter bore (ISO 724's D1 = d - 1.0825 P, the pitches
    of ISO 261 typed here again), an insert's outside and length, within SAGITTA."""
    from generator.foundation.catalogue import BEARINGS
    gs = drive["model"].gear_set
    for f, mesh in drive["mesh"].items():
        if not f.startswith("hardware/"):
            continue
        v = np.asarray(mesh.vertices)
        r = np.hypot(v[:, 0], v[:, 1])
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0, f
        name = f.split("/")[1].removesuffix(".stl")
        if name.startswith("bearing_"):
            b = BEARINGS[name.removeprefix("bearing_")]
            assert r.max() == pytest.approx(0.5 * b.outside, abs=1e-4) and np.ptp(v[:, 2]) == pytest.approx(b.width)
            assert 0.5 * b.bore <= r.min() + 1e-4 <= 0.5 * b.bore + SAGITTA + 2e-4
            assert mesh.volume == pytest.approx(math.pi / 4 * (b.outside ** 2 - b.bore ** 2) * b.width, rel=2e-3)
        elif name.startswith("washer_"):    # washer_<d1>x<d2>x<h>: a ring as the rollers' retainer has it
            d1, d2, h = (float(x) for x in name.removeprefix("washer_").split("x"))
            assert (d1, d2, h) == drive["model"].wave_parts.retainer.washer_dims
            assert r.max() == pytest.approx(0.5 * d2, abs=1e-4) and np.ptp(v[:, 2]) == pytest.approx(h)
            assert 0.5 * d1 <= r.min() + 1e-4 <= 0.5 * d1 + SAGITTA + 2e-4
        elif name.startswith(("screw_", "set_screw_")):   # <size>x<length>: head dk x k (none: a set screw), shank d
            size, length = name.split("_")[-1].split("x")
            sc = SCREWS[size]
            shank = v[v[:, 2] < -1e-6]
            assert np.hypot(shank[:, 0], shank[:, 1]).max() == pytest.approx(0.5 * sc.diameter, abs=1e-4), name
            assert v[:, 2].min() == pytest.approx(-float(length)), name
            head = v[v[:, 2] > 1e-6]
            if name.startswith("screw_"):
                assert np.hypot(head[:, 0], head[:, 1]).max() == pytest.approx(0.5 * sc.head_diameter, abs=1e-4)
                assert v[:, 2].max() == pytest.approx(sc.head_height), name
            else:
                assert len(head) == 0 and v[:, 2].max() == 0, name
        elif name.startswith("nut_"):       # ISO 4032: s across flats (a corner on +x), m high, bore D1
            sc = SCREWS[name.removeprefix("nut_")]
            assert v[:, 1].max() - v[:, 1].min() == pytest.approx(sc.nut_flats, abs=1e-4), name
            assert v[:, 0].max() == pytest.approx(sc.nut_flats / math.sqrt(3), abs=1e-4), name
            assert np.ptp(v[:, 2]) == pytest.approx(sc.nut_height), name
            d1 = sc.diameter - 1.0825 * {"M2": 0.4, "M2.5": 0.45, "M3": 0.5, "M4": 0.7, "M5": 0.8}[sc.name]
            assert 0.5 * d1 <= r.min() + 1e-4 <= 0.5 * d1 + SAGITTA + 2e-4, name
        elif name.startswith(("insert_", "clamp_insert_")):    # inside the printed hole's 24-gon, bore D1, the insert's length
            from generator.kit.housing import INSERT
            size = name.rpartition("_")[2]
            hole, length = INSERT[size]
            if name.startswith("clamp_"):   # the clamp's square hole: a corner on each side, within the square
                assert r.max() == pytest.approx(0.5 * hole, abs=1e-4) and np.abs(v[:, :2]).max() == pytest.approx(0.5 * hole), name
            else:
                assert r.max() == pytest.approx(0.5 * hole * math.cos(math.pi / 24), abs=1e-4), name
            assert np.ptp(v[:, 2]) == pytest.approx(length), name
        elif name == "nema17":
            assert np.ptp(v[:, 0]) == pytest.approx(NEMA17["body"]) and v[:, 2].min() == -NEMA17["pilot_height"]
            boss = v[v[:, 2] < -1e-6]
            assert np.hypot(boss[:, 0], boss[:, 1]).max() == pytest.approx(0.5 * NEMA17["pilot"], abs=1e-4)
        elif name in ("nema17_shaft", "nema17_rear_shaft"):
            size, flat = gs["wave_generator.shaft_size"], gs["wave_generator.shaft_flat"]
            assert r.max() == pytest.approx(0.5 * size, abs=1e-4) and v[:, 0].max() == pytest.approx(0.5 * size - flat)
            span = (-SHAFT_LENGTH, 0.0) if name == "nema17_shaft" else (0.0, NEMA17["rear_shaft"])
            assert (v[:, 2].min(), v[:, 2].max()) == pytest.approx(span)
            # the D-section's area: the circle less the segment beyond the flat, r^2 acos(a / r) - a sqrt(r^2 - a^2)
            rr, a = 0.5 * size, 0.5 * size - flat
            area = math.pi * rr ** 2 - (rr ** 2 * math.acos(a / rr) - a * math.sqrt(rr ** 2 - a ** 2))
            assert mesh.volume == pytest.approx(area * (span[1] - span[0]), rel=2e-3)


# A deliberate pair, not every registered type (the three mistakes cost renders; the other tests take every type).
@pytest.mark.parametrize("drive", ["four-roller", "dual-disk"], indirect=True)
def test_the_checks_see_a_misplaced_part(drive):
    """The same measures on six mistakes (four-roller and dual-disk only, to keep the time):
    the wave generator's bearings left at 0 deg while the cup is deformed for 30 deg push into its
    wall; the motor lifted 1 mm floats; the circular spline 0.5 mm off the axis runs into the
    housing's bore; and the fasteners' (below): a screw short of its seat, a screw in a running
    gap, a set screw whose key cannot reach it."""
    sol, _ = assembled(drive, 30.0)
    at0, _ = assembled(drive, 0.0)
    tol = _touch(drive["model"].gear_set)
    bearing = {"flexspline": sol["flexspline"], "stale": at0["wave_generator_bearing_1"]}
    (v, _), = pair_report(bearing, 1.0).values()
    lifted = {"motor_mount": sol["motor_mount"], "motor": sol["motor"].translate((0, 0, 1.0))}
    (_, g), = pair_report(lifted, 4 * tol).values()
    off = {"housing": sol["housing"], "circular_spline": sol["circular_spline"].translate((0.5, 0, 0))}
    (w, _), = pair_report(off, 1.0).values()
    print(f"\n{drive['kind']}: stale bearing {v:.3f} mm^3 into the wall, lifted motor {g:.3f} mm off, "
          f"circular spline off the axis {w:.3f} mm^3 into the housing")
    assert v > 100 * FACETS and g > tol and w > 100 * FACETS
    assert sorted(contact_groups(list(lifted), pair_report(lifted, 4 * tol), tol)[0]) == [["motor"], ["motor_mount"]]
    # and the fasteners' checks on three mistakes: a circular spline screw 4 mm short of its seat (its
    # head floats, and its tip, 2.3 mm past the insert when seated, leaves 1.7 mm of the insert empty); a motor screw 1.5 mm
    # below the plate's inner face (out of its counterbore and 1.5 mm further), its head in the running gap over the
    # turning wave generator; the set screw put in from the bore (its
    # socket facing the shaft), its key's reach through the shaft
    model = drive["model"]
    fast = {f.name: f for f in fasteners(model, 30.0)}
    cs = fast["cs_screw_1"]
    short = dataclasses.replace(cs, matrix=shift(0, 0, 4.0) @ cs.matrix)
    moved = {**sol, short.name: sol[short.name].translate((0, 0, 4.0))}
    got = fastener_measures(short, moved)
    assert got["seat"][1] >= 1.0 and got["engaged"] < ENGAGE["insert"] * SCREWS[cs.size].diameter, got
    ms = fast["motor_screw_1"]
    low = sol[ms.name].translate((0, 0, -1.5 - model.housing.motor_spot[1]))
    (_, run), = pair_report({"screw": low, "wave_generator": sol["wave_generator"]}, 1.0).values()
    assert run < 0.4 and _turns_against(_poses(drive), ms.name, "wave_generator"), run
    ss = fast["set_screw"]
    length = float(ss.model.rpartition("x")[2])
    backwards = dataclasses.replace(ss, matrix=ss.matrix @ shift(0, 0, -length) @ np.diag([1.0, -1.0, -1.0, 1.0]))
    key, hit = fastener_measures(backwards, sol, ["wave_generator", "motor_shaft"])["key"]
    print(f"  fasteners: a circular spline screw 4 mm short {got['seat'][1]:.3f} mm (the search's end) or more off its seat, "
          f"{got['engaged']:.2f} mm engaged; a motor screw 1.5 mm below the plate {run:.3f} mm from the turning wave generator; "
          f"the set screw put in backwards (its socket at the flat): its key's reach {key:.2f} mm^3 into {hit}")
    assert key > 100 * FACETS, (key, hit)


@pytest.mark.parametrize("shaft, parts", [("d-shaft", {"motor", "motor_shaft"}), ("round", {"input_shaft"}),
                                          ("hex", {"input_bearing"})])
def test_the_input_decides_the_bought_parts(shaft, parts, tmp_path):
    """A D-shaft: the NEMA 17's body and shafts, the knob; a round shaft: the shaft alone (the BOM's
    "round shaft"); a hex crank: the input bearing in the base, the crank and the knob. Each placed
    file is one hdgear scad wrote."""
    model = build_model(load_config(DEMO, [f"wave_generator.shaft={shaft}"]))
    names = {p["name"] for p in placements(model)}
    assert names & {"motor", "motor_shaft", "input_shaft", "input_bearing"} == parts
    # what turns it by hand (generator/kit/parts/input.py): the knob on the motor's rear shaft, or the
    # printed crank in the input bearing with the knob on it (tests/test_input.py has them on the meshes)
    assert names & {"knob", "crank", "motor_rear_shaft"} == {"d-shaft": {"knob", "motor_rear_shaft"}, "round": set(),
                                                              "hex": {"knob", "crank"}}[shaft]
    from generator.outputs.part_placements import hardware_files
    written = set(hardware_files(model))
    assert {p["file"] for p in placements(model) if p["kind"] == "buy"} == written


def test_placements_command_errors_are_one_line(capsys):
    """Bad input: one `hdgear: error:` line, exit 2; the table format prints every part."""
    for argv, field in ((["--phase", "x"], "--phase"), (["--format", "csv"], "--format"),
                        (["--set", "wave_generator.roller_angle=50"], "wave_generator.roller_angle")):
        code, out, err = run_cli(capsys, "placements", str(DEMO), *argv)
        assert code == 2 and not out and err.startswith(f"hdgear: error: {field}") and err.count("\n") == 1, err
    code, out, err = run_cli(capsys, "placements", str(DEMO))
    rows = out.splitlines()[3:]
    assert code == 0 and [r.split()[0] for r in rows] == [p["name"] for p in placements(build_model(load_config(DEMO)))]


def test_the_spacer_is_held_on_a_surface_both_ways(drive):
    """The spacer turns with the cup: held axially on a surface in any orientation means a face of
    something that turns with the cup within 0.05 mm on both sides of it along the axis. Measured on
    the placed meshes at 0 deg: the spacer moved 0.05 mm down (away from the motor) and up (towards
    it), and what it then overlaps; its free travel up, to the first part it meets, by bisection."""
    sol, _ = report(drive, 0.0)
    poses = _poses(drive)
    sp = sol["spacer"]
    pieces = {n: (m if isinstance(m, list) else [m]) for n, m in sol.items() if n != "spacer"}  # (the cup: 3 pieces)
    near = [n for n, ms in pieces.items() if min(sp.min_gap(m, 1.0) for m in ms) < 1.0]

    def hits(dz):
        s = sp.translate([0.0, 0.0, dz])
        return [n for n in near if sum((s ^ m).volume() for m in pieces[n]) > 1e-4]

    down, up = hits(-0.05), hits(0.05)
    lo, hi = 0.0, 1.0          # the free travel up (towards the motor) to the first contact
    for _ in range(20):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if hits(mid) else (mid, hi)
    first = hits(hi)
    print(f"\n{drive['kind']}: the spacer 0.05 mm down meets {down}, 0.05 mm up {up}; it travels {lo:.3f} mm up "
          f"to {first} ({'turning against it' if any(_turns_against(poses, 'spacer', n) for n in first) else 'with it'})")
    held = [n for n in down + up if not _turns_against(poses, "spacer", n)]
    assert any(not _turns_against(poses, "spacer", n) for n in down), (drive["kind"], down)
    assert any(not _turns_against(poses, "spacer", n) for n in up), (drive["kind"], up, lo, first, held)
