"""The input you turn (generator/kit/parts/input.py, issue 17 item 4): the knob on the dual-shaft
NEMA 17's rear shaft, and the hand crank's input shaft with the wave generator held axially.

Fast: the knob's numbers against the fields by hand (the bore the shaft plus printing.seat_fit, the
flat half of it further out, 1 d or more of shaft in it), the BOM's dual-shaft motor, the parts only
with their inputs; the wave generator's axial float in each input from the kit's numbers (the
crank's: the stack of wave generator, collar and input bearing against the spacer), the rollers on
the tooth ring over it. Renders (about 0.1 s each): on the mesh the knob's bore is the D it should
be, the placed knob sits on the placed rear shaft's model with the fit's clearance and no overlap,
the flat turns it (the shaft turned 3 deg inside it overlaps it); the hand crank's float measured on
the placed meshes (how far the wave generator and the crank rise off the spacer before the collar
meets the input bearing); the SCAD refuses a flat the shaft cannot drive and a collar that floats.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from generator.config.reader import load_config
from generator.foundation.layout import scad_file
from generator.kit.build import build_model
from generator.kit.housing import NEMA17
from generator.kit.parts import names, parts_for
from generator.kit.parts.hardware import wave_generator_bearings
from generator.kit.parts.input import CRANK_PLAY, axial_hold, crank_dims, knob_dims
from generator.outputs.bom import bom
from generator.outputs.part_placements import hardware_files, placements
from generator.outputs.scad import emit
from mesh_util import pair_report, polygons, solid
from openscad_util import render, run
from tool_guard import uses
from conftest import rendered_demo_part

ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "demo.toml"


def test_the_knob_fits_the_rear_shaft_by_its_fields():
    model = build_model(load_config(DEMO, ["printing.seat_fit=0.1"]))
    k = knob_dims(model)
    # by hand: 5 mm shaft + 0.1 mm; its 0.5 mm flat 2.0 mm from the axis + 0.05 mm
    assert (k.bore, k.bore_flat) == (5.1, 2.05)
    # the motor's back: the plate's outer face (the motor's face) plus the 40 mm body
    assert k.z_back == pytest.approx(model.housing.plate_z + model.housing.plate + 40.0)
    # the shortest rear shaft (10 mm) in it over 9.5 mm: more than 1 d of the 5 mm shaft
    assert k.engaged == pytest.approx(9.5) and k.engaged >= model.gear_set["wave_generator.shaft_size"]
    (pl,) = [p for p in placements(model, 30.0) if p["name"] == "knob"]
    m = np.array(pl["matrix"])
    # turned over, turning with the input, its lower face (the print's top, z = height) 0.5 mm above the back
    assert m[2, 2] == -1 and (m @ [0, 0, k.height, 1])[2] == pytest.approx(k.z_back + 0.5)
    assert np.allclose(m[:2, :2] @ np.diag([1, -1]), [[math.cos(math.radians(30)), -math.sin(math.radians(30))],
                                                       [math.sin(math.radians(30)), math.cos(math.radians(30))]])


def test_the_bom_has_a_dual_shaft_motor_and_the_knob():
    rows = {r["item"]: r for r in bom(build_model(load_config(DEMO)))}
    assert "dual shaft" in rows["stepper motor NEMA 17 (or any 5 mm D-shaft)"]["designation"]
    assert rows["knob"]["file"] == "print/knob.stl" and rows["knob"]["qty"] == 1


@pytest.mark.parametrize("shaft, has", [("d-shaft", {"knob"}), ("round", set()), ("hex", {"knob", "crank"})])
def test_the_input_decides_knob_and_crank(shaft, has):
    model = build_model(load_config(DEMO, [f"wave_generator.shaft={shaft}"]))
    assert {p.name for p in parts_for(model.gear_set)} & {"knob", "crank"} == has
    assert {p["name"] for p in placements(model)} & {"knob", "crank"} == has
    assert {r["item"] for r in bom(model)} & {"knob", "crank"} == has
    assert ("hardware/nema17_rear_shaft.stl" in hardware_files(model)) == (shaft == "d-shaft")
    assert {"knob", "crank"} <= set(names())      # registered all the same


# (the dual-disk with a hex input is refused on main already: its bearing coupon needs a 238 mm bed)
@pytest.mark.parametrize("kind", ["four-roller", "two-roller", "cosine-cam"])
def test_the_hand_cranks_wave_generator_floats_only_the_crank_play(kind):
    """The stack from the spacer up, from the kit's numbers: the wave generator rests on the spacer's
    top, the collar on the wave generator's top, the input bearing on the base's lip flush with its
    inner face (plate_z): what is left between the collar and the inner race is the float. The
    rollers (or the cam, or the disks) stay on the tooth ring when it is all taken up."""
    model = build_model(load_config(DEMO, ["wave_generator.shaft=hex", f"wave_generator.type={kind}"]))
    hk, wp, c = model.housing, model.wave_parts, crank_dims(model)
    wg = model.placements["wave_generator"]
    top = wg.z if wg.flip else wg.z + wp.height
    spacer_top = model.placements["spacer"].z + model.kit.spacer_length      # standing on its foot on the hub
    # the wave generator's extent at the axis is the spigot's: the socket filled over its depth (>= 0.8 d)
    assert top - spacer_top == pytest.approx(c.spigot) and c.spigot >= 0.8 * c.hex
    # the input bearing's lower face, placed: on the lip, the plate's inner face
    (ib,) = [p for p in placements(model) if p["name"] == "input_bearing"]
    assert np.array(ib["matrix"])[2, 3] == pytest.approx(hk.plate_z)
    assert hk.plate - hk.input_lip[1] == pytest.approx(hk.input_bearing.width)
    gap = hk.plate_z - (top + c.collar_height)
    hold = axial_hold(model)
    assert gap == pytest.approx(CRANK_PLAY) == pytest.approx(hold["float"]) and hold["catch"] is None
    # the journal reaches through the bearing, the stub through the lip into the knob
    assert top + c.collar_height + c.journal_length == pytest.approx(hk.plate_z + hk.input_bearing.width)
    k = knob_dims(model)
    assert c.z + c.length == pytest.approx(k.placement.z - k.gap)
    # the wave generator lifted by its float keeps what deforms the cup on the tooth ring [L, L + W]: the
    # bearings (their print-frame faces moved by the placement), or a cam (which spans the ring) on all
    # of it but the float
    L, W = model.cup.length, model.gear_set["flexspline.width"]
    m = wg.matrix()
    if wp.kind == "cam":
        spans = [sorted((m @ [0, 0, 0, 1])[2] + np.array([0.0, (m @ [0, 0, wp.height, 1])[2] - m[2, 3]]))]
    else:
        spans = [sorted([(m @ [x, y, z, 1])[2], (m @ [x, y, z + wp.width, 1])[2]])
                 for x, y, z in wave_generator_bearings(model)]
    for lo, hi in spans:
        print(f"\n{kind}: z {lo:.2f} to {hi:.2f} on the ring {L:g} to {L + W:g}, lifted {gap:.2f} mm")
        if wp.kind == "cam":
            assert min(hi + gap, L + W) - max(lo + gap, L) >= W - gap - 1e-9
        else:
            assert L <= lo and hi + gap <= L + W + 1e-9


def test_a_clamped_wave_generator_is_held_by_its_set_screw_both_ways():
    model = build_model(load_config(DEMO))
    hold = axial_hold(model)
    assert hold["float"] == 0 and "set screw" in hold["down"] and "set screw" in hold["up"]
    # should it slip: the spacer 0.5 mm below, the motor plate the gauge's 4 mm above (the guide's step 8)
    assert hold["catch"] == (0.5, 4.0)


@pytest.fixture(scope="module")
@uses("render", "mesh")
def knob(tmp_path_factory):
    trimesh = pytest.importorskip("trimesh")
    model, out, stl = rendered_demo_part(tmp_path_factory, "knob", "knob", "knob.stl")
    return model, trimesh.load(stl), trimesh.load(out / "hardware" / "nema17_rear_shaft.stl"), out


@pytest.mark.mesh
def test_the_bore_on_the_mesh_is_the_d_of_the_fields(knob):
    model, mesh, _, _ = knob
    k = knob_dims(model)
    sec = polygons(solid(mesh).slice(0.5 * k.height))
    (hole,) = sec.interiors
    from shapely.geometry import Polygon
    h = np.asarray(hole.coords)
    r = np.hypot(h[:, 0], h[:, 1])
    # the flat: the hole's largest x; the round part: its points' radius ($fs = 0.2: polygon corners on the circle)
    assert h[:, 0].max() == pytest.approx(k.bore_flat, abs=1e-3)
    assert r[h[:, 0] < k.bore_flat - 1e-3].max() == pytest.approx(0.5 * k.bore, abs=1e-3)
    # the D's area (circle less the segment beyond the flat) within the polygon's 1 %
    R, a = 0.5 * k.bore, k.bore_flat
    area = math.pi * R ** 2 - (R ** 2 * math.acos(a / R) - a * math.sqrt(R ** 2 - a ** 2))
    assert Polygon(h).area == pytest.approx(area, rel=0.01)
    assert mesh.bounds[1][2] - mesh.bounds[0][2] == pytest.approx(k.height)


@pytest.mark.mesh
def test_the_knob_sits_on_the_rear_shaft_and_the_flat_turns_it(knob):
    model, mesh, shaft, _ = knob
    k = knob_dims(model)
    by = {p["name"]: np.array(p["matrix"]) for p in placements(model, 30.0)}
    kn = solid(mesh, by["knob"])
    sh = solid(shaft, by["motor_rear_shaft"])
    (vol, gap), = pair_report({"knob": kn, "shaft": sh}, 1.0).values()
    print(f"\nknob on the rear shaft: {vol:.2e} mm^3 overlap, {gap:.4f} mm apart (seat_fit / 2 = "
          f"{0.5 * model.gear_set['printing.seat_fit']:g})")
    assert vol < 1e-4 and gap == pytest.approx(0.5 * model.gear_set["printing.seat_fit"], abs=0.005)
    # the shaft turned 3 deg in the knob runs its flat's edge into the bore's flat: the D carries the torque
    turned = solid(shaft, by["motor_rear_shaft"] @ np.array(
        [[math.cos(0.0524), -math.sin(0.0524), 0, 0], [math.sin(0.0524), math.cos(0.0524), 0, 0], [0, 0, 1, 0],
         [0, 0, 0, 1]]))
    (vol3, _), = pair_report({"knob": kn, "shaft": turned}, 1.0).values()
    assert vol3 > 0.05, vol3
    # and the rear shaft's engaged length, measured: the overlap of the two along z
    lo, hi = max(kn.bounding_box()[2], sh.bounding_box()[2]), min(kn.bounding_box()[5], sh.bounding_box()[5])
    assert hi - lo == pytest.approx(k.engaged, abs=1e-3) and k.z_back + NEMA17["rear_shaft"] == pytest.approx(hi)


@pytest.mark.render
def test_the_knob_refuses_a_flat_the_shaft_cannot_drive(knob):
    _, _, _, out = knob
    code, text, _ = run(out / scad_file("knob"), out / "bad.stl", "bore_flat=2.55")
    assert code != 0 and "knob.scad: bore_flat = 2.55 mm must be less than the motor shaft's radius" in text


@pytest.fixture(scope="module")
@uses("render", "mesh")
def crank(tmp_path_factory):
    trimesh = pytest.importorskip("trimesh")
    model = build_model(load_config(DEMO, ["wave_generator.shaft=hex"]))
    out = tmp_path_factory.mktemp("crank")
    emit(model, out)
    meshes = {}
    for name in ("crank", "wave_generator", "spacer", "motor_mount", "knob"):
        render(out / scad_file(name), out / f"{name}.stl")
        meshes[name] = trimesh.load(out / f"{name}.stl")
    return model, meshes, out


@pytest.mark.mesh
def test_the_hand_cranks_float_measured_on_the_meshes(crank):
    """Placed as `hdgear placements` places them: the wave generator on the spacer, the crank in it
    and in the 608; lifting both together, bisected to 1 um, the first height at which the crank meets
    the input bearing is the float; the crank's journal in the bearing's bore and the knob on the stub
    keep their fits' clearance; the collar rests on the wave generator; nothing overlaps."""
    import trimesh
    model, meshes, out = crank
    by = {p["name"]: p for p in placements(model, 30.0)}
    ib = trimesh.load(out / by["input_bearing"]["file"]) if (out / by["input_bearing"]["file"]).is_file() else None
    assert ib is not None
    sol = {n: solid(meshes[n], np.array(by[n]["matrix"])) for n in meshes}
    sol["input_bearing"] = solid(ib, np.array(by["input_bearing"]["matrix"]))
    rep = pair_report(sol, 1.0)

    def gap(a, b):
        return rep.get((a, b), rep.get((b, a), (0.0, 1.0)))
    for pair in rep:
        assert rep[pair][0] < 5e-3, (pair, rep[pair])
    assert gap("wave_generator", "spacer")[1] < 1e-3 and gap("crank", "wave_generator")[1] < 1e-3
    assert gap("crank", "input_bearing")[1] == pytest.approx(0.5 * model.gear_set["printing.journal_fit"], abs=0.005)
    assert gap("knob", "crank")[1] == pytest.approx(0.5 * model.gear_set["printing.seat_fit"], abs=0.005)
    assert gap("knob", "motor_mount")[1] >= 0.45     # the knob turns clear of the base

    def hits(dz):
        moved = (sol["crank"] + sol["wave_generator"]).translate((0, 0, dz))
        return (moved ^ sol["input_bearing"]).volume() > 1e-6
    lo, hi = 0.0, 1.0
    assert not hits(lo) and hits(hi)
    while hi - lo > 1e-3:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if hits(mid) else (mid, hi)
    print(f"\nhand crank: the wave generator and the crank rise {hi:.3f} mm off the spacer before the collar "
          f"meets the 608 (CRANK_PLAY {CRANK_PLAY:g})")
    assert hi == pytest.approx(CRANK_PLAY, abs=2e-3)


@pytest.mark.parametrize("size, boss", [(5, 3.5), (6, 5.0)])
def test_the_hex_socket_is_deepened_by_a_boss_on_the_peg_side(size, boss):
    """By hand: the roller carrier's 4 mm plate and a boss of 1.5 s - 4 mm (s the hex size) make the
    socket 1.5 s deep; the boss is the hub's max(4 r, 2 r + 6) across (r = (s + 0.15) / sqrt(3), the
    socket's corner), the spacer ends under it (shorter by the boss than under the bare plate) and
    the crank's spigot is the socket's depth."""
    from generator.kit.hardware_kinds import ROLLER_PLATE
    hexed = ["wave_generator.shaft=hex", f"wave_generator.shaft_size={size}"]
    model = build_model(load_config(DEMO, hexed))
    wp, c = model.wave_parts, crank_dims(model)
    r = (size + 0.15) / math.sqrt(3)
    assert wp.socket_boss == pytest.approx((round(max(4 * r, 2 * r + 6), 2), boss))
    assert c.spigot == pytest.approx(ROLLER_PLATE + boss) and c.spigot == pytest.approx(1.5 * size)
    wg = model.placements["wave_generator"]
    assert c.z == pytest.approx(wg.z - ROLLER_PLATE - boss)        # the spigot's end on the spacer's top
    assert model.cup.hub_thickness + model.kit.spacer_length == pytest.approx(c.z)
    assert build_model(load_config(DEMO)).wave_parts.socket_boss is None      # a D-bore: the clamp's boss instead


@pytest.mark.mesh
def test_the_hex_socket_is_one_and_a_half_keys_deep_and_the_spigot_fills_it(crank):
    """The crank's 5 mm hex spigot in the roller carrier's socket (generator.kit.hardware_kinds.
    socket_boss), on the placed meshes: the carrier's material round the axis (within the hub's
    radius) spans the socket's depth, measured from its vertices, 1.5 hex sizes (7.5 mm: the 4 mm
    plate and the 3.5 mm boss on its peg side; it was the plate's 4 mm, 0.8 d); the spacer's top
    meets its lower end; at five heights over it the crank's section is the hexagon (area
    sqrt(3) / 2 s^2 within 1 %) inside the carrier's hexagonal hole."""
    from shapely.geometry import Point
    model, meshes, _ = crank
    by = {p["name"]: p for p in placements(model, 0.0)}
    c, wp = crank_dims(model), model.wave_parts
    sol = {n: solid(meshes[n], np.array(by[n]["matrix"])) for n in ("crank", "wave_generator", "spacer")}
    v = np.asarray(meshes["wave_generator"].vertices)
    v = (np.array(by["wave_generator"]["matrix"]) @ np.c_[v, np.ones(len(v))].T).T[:, :3]
    near = v[np.hypot(v[:, 0], v[:, 1]) < 0.5 * wp.hub_diameter + 1e-6]
    depth = near[:, 2].max() - near[:, 2].min()
    s = model.gear_set["wave_generator.shaft_size"]
    print(f"\nhex socket: {depth:.3f} mm deep ({depth / s:.2f} x the {s:g} mm key; spigot {c.spigot:g} mm), "
          f"boss {wp.socket_boss}")
    assert depth == pytest.approx(1.5 * s, abs=1e-3) and depth == pytest.approx(c.spigot, abs=1e-3)
    assert near[:, 2].min() == pytest.approx(c.z, abs=1e-3)          # the spigot's end, on the spacer's top
    assert pair_report({"a": sol["spacer"], "b": sol["wave_generator"]}, 1.0)[("a", "b")][1] < 1e-3
    hexagon = math.sqrt(3) / 2 * s ** 2
    for f in (0.05, 0.25, 0.5, 0.75, 0.95):
        z = float(c.z + f * depth)
        spigot = polygons(sol["crank"].slice(z)).intersection(Point(0, 0).buffer(0.5 * wp.hub_diameter))
        hole = polygons(sol["wave_generator"].slice(z)).intersection(Point(0, 0).buffer(0.5 * wp.hub_diameter))
        assert spigot.area == pytest.approx(hexagon, rel=0.01), (z, spigot.area)
        assert len(hole.interiors) == 1 and spigot.intersection(hole).area < 1e-3, z


@pytest.mark.render
def test_the_crank_refuses_a_collar_that_floats_or_presses(crank):
    model, _, out = crank
    c = crank_dims(model)
    for h in (c.room + 0.1, c.room - 0.6):
        code, text, _ = run(out / scad_file("crank"), out / "bad.stl", f"collar_height={h:g}")
        assert code != 0 and "crank.scad: collar_height = " in text, text[-500:]


#: A small printed set (D = 60 mm: a 0.2 mm nozzle and M2 screws let its output bearing fit) whose
#: cup hub (21 mm) is narrower than the heads' circle plus two FOOT_RIMs: the spacer's foot stops at the
#: hub's edge less FOOT_RIM.
SMALL = ['wave_generator.roller_bearing="auto"', 'printing.screw="M2"', "printing.nozzle=0.2",
         "flexspline.teeth=100", "circular_spline.teeth=102", "flexspline.module=0.6"]


def test_a_hub_too_small_for_the_heads_on_the_foot_is_refused_in_one_line(capsys):
    """The same small set with a 0.4 mm nozzle: the M2 heads on the 13.5 mm circle and a nozzle width
    outside them need 13.5 + 3.8 + 0.8 = 18.1 mm of foot, the 21 mm hub keeps 18 mm (FOOT_RIM inside its
    edge): one `hdgear: error:` line naming printing.screw, exit 2, nothing written."""
    from cli_util import run_cli
    args = [a for s in SMALL if not s.startswith("printing.nozzle") for a in ("--set", s)]
    code, out, err = run_cli(capsys, "bom", str(DEMO), *args, "--set", "printing.nozzle=0.4", "--format", "csv")
    assert code == 2 and not out and err.count("\n") == 1, err
    assert err.startswith("hdgear: error: printing.screw: the spacer's foot") and "needs 18.1 mm" in err and "18 mm" in err


@pytest.mark.render
@pytest.mark.mesh
@uses("render", "mesh")
def test_a_small_cups_spacer_foot_stays_on_its_hub(tmp_path):
    """kit_dims: the foot reaches FOOT_RIM outside the hub bolts' heads, or the hub's edge less FOOT_RIM
    where the hub is narrower; the heads still lie on it with a nozzle width to spare. On the rendered
    spacer (as it prints, the foot on the bed): its volume is the section's by Pappus times the
    polygon's area factor n sin(2 pi / n) / (2 pi) (OpenSCAD's n for the foot's radius), less the
    holes' polygons through the foot; the foot's section has the bore and one hole per hub bolt, the
    tube's the bore alone."""
    from generator.foundation.catalogue import SCREWS
    from generator.kit.model import FOOT_RIM
    model = build_model(load_config(DEMO, SMALL))
    k, p, cup = model.kit, model.gear_set["printing.nozzle"], model.cup
    head = SCREWS["M2"].head_diameter
    assert cup.bolts[2] + head + 2 * FOOT_RIM > cup.hub_diameter - 2 * FOOT_RIM      # the hub, not the rim, sets it
    assert k.foot_outside == pytest.approx(cup.hub_diameter - 2 * FOOT_RIM)
    assert k.foot_outside >= cup.bolts[2] + head + 2 * p and k.foot_holes == cup.bolts
    emit(model, tmp_path)
    stl = tmp_path / "spacer.stl"
    render(tmp_path / scad_file("spacer"), stl)
    import trimesh
    mesh = trimesh.load(stl)
    ro, ri, rf, L, t = 0.5 * k.spacer_outside, 0.5 * k.spacer_inside, 0.5 * k.foot_outside, k.spacer_length, k.foot
    c = min(p, round(0.5 * (k.spacer_outside - k.spacer_inside) - p, 1))   # the template's chamfer
    ring = lambda a, b, z: math.pi * (b * b - a * a) * z
    pappus = (ring(ri, rf, t) + ring(ri, ro, L - t)
              - 2 * math.pi * (rf - c / 3) * c * c / 2 - 2 * math.pi * (ro - c / 3) * c * c / 2)
    frag = lambda r: math.ceil(max(min(360 / 3, 2 * math.pi * r / 0.3), 5))
    poly = lambda r, n: 0.5 * n * r * r * math.sin(2 * math.pi / n)
    n, hn = frag(rf), max(12, frag(0.5 * k.foot_holes[1]))
    exact = pappus * n * math.sin(2 * math.pi / n) / (2 * math.pi) - k.foot_holes[0] * poly(0.5 * k.foot_holes[1], hn) * t
    assert mesh.is_watertight and mesh.volume == pytest.approx(exact, rel=1e-4), (mesh.volume, exact)
    assert mesh.bounds[0][2] == pytest.approx(0.0, abs=1e-6) and mesh.bounds[1][2] == pytest.approx(L, abs=1e-4)
    foot = polygons(solid(mesh).slice(0.5 * t))
    tube = polygons(solid(mesh).slice(0.5 * (t + L)))
    assert foot.geom_type == "Polygon" and len(foot.interiors) == 1 + k.foot_holes[0]
    assert tube.geom_type == "Polygon" and len(tube.interiors) == 1
