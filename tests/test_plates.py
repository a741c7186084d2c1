"""`make plates`: the printable parts on as few plates as fit, each a PrusaSlicer project 3MF.

Fast: the arrangement of both example sets (every copy on one plate, inside the bed by the margin,
footprints the gap apart, one material a plate; the demo's 9 plates are the fewest possible, a
lower bound counted independently), and each plate's 3MF as PrusaSlicer's format has it (the
model's objects and build items, the project configuration, each object's name and own
settings), written from box meshes; the print summary's plates, their masses summing to the parts'.
Slow (PrusaSlicer's command line): every plate of the demo loaded by PrusaSlicer and written back
with the names, places and object settings it read; a plate of two copies of one part, one with
the flexspline's object settings, sliced: its G-code shows those settings in effect on that object
only (its external perimeters at 15 mm/s, 9 solid bottom layers) and the plate's configuration
in its settings comments, each object on the bed and apart from the other. `make test-plates`
(marker `plates`, not in `make test`: PrusaSlicer takes minutes on the flexspline) slices every
plate of the demo the same way and reads grams and hours into the print summary.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

from generator.config.reader import load_config
from generator.foundation import layout
from generator.foundation.fileio import OutputFolder
from generator.kit.build import build_model
from generator.kit.print_size import print_sizes
from generator.outputs import plates as P
from generator.outputs.print_mass import DENSITY
from generator.outputs.print_summary import print_summary
from generator.outputs.scad import emit
from openscad_util import render

ROOT = Path(__file__).resolve().parents[1]
PRUSA = shutil.which("prusa-slicer")
NS = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}


@pytest.fixture(scope="module", params=["demo", "paper"])
def model(request):
    return build_model(load_config(ROOT / "examples" / f"{request.param}.toml"))


def _arrangement(model):
    objects, off = P.items(model, {k: v[:2] for k, v in print_sizes(model).items()})
    bed = (model.gear_set["printing.build_x"], model.gear_set["printing.build_y"])
    return objects, off, bed, P.arrange(objects, bed)


def test_every_part_is_on_one_plate_inside_the_bed_and_apart(model):
    objects, off, (bx, by), plates = _arrangement(model)
    placed = [q for p in plates for q in p.placed]
    assert sorted(q.item.name for q in placed) == sorted(o.name for o in objects)
    assert len({o.name for o in objects}) == len(objects)
    # every copy of a part the bill of materials lists, and only steel left off
    for r in P.print_rows(model):
        stem = Path(r["file"]).stem
        n = sum(q.item.part == stem for q in placed)
        assert n == (0 if any(s.startswith(stem + " ") for s in off) else r["qty"]), stem
    assert all("(steel)" in s for s in off)
    for p in plates:
        assert {q.item.material for q in p.placed} == {p.material}
        # The skirt (skirt_distance out, one line wide) on the bed: the margin, or a plate's own closer skirt.
        rigid = P.read_ini(ROOT / "profiles" / "rigid.ini")
        skirt = float(p.settings.get("skirt_distance", rigid.get("skirt_distance", 6)))
        m = 0.0 if p.settings.get("skirts") == "0" else skirt + float(rigid["extrusion_width"])
        assert p.settings.keys() <= {"skirt_distance", "skirts"} and (not p.settings or len(p.placed) == 1)
        for q in p.placed:
            x0, y0, x1, y1 = q.box()
            assert x0 >= m and y0 >= m and x1 <= bx - m and y1 <= by - m, (q.item.name, q.box(), m)
        for a, b in itertools.combinations(p.placed, 2):
            (ax0, ay0, ax1, ay1), (bx0, by0, bx1, by1) = a.box(), b.box()
            apart = max(bx0 - ax1, ax0 - bx1, by0 - ay1, ay0 - by1)
            assert apart >= P.GAP - 1e-9, (a.item.name, b.item.name, apart)


def test_the_demo_needs_no_fewer_plates(model):
    """A lower bound, counted apart from the packing: two footprints whose shorter sides both exceed
    half the bed's usable width less the gap fit on no plate together (side by side they would need
    more than the width, in x and in y), so there are at least as many plates as such parts; and at
    least the footprints' area over the plate's."""
    objects, _, (bx, by), plates = _arrangement(model)
    usable = min(bx, by) - 2 * P.MARGIN
    exclusive = [o for o in objects if min(o.size) > (usable - P.GAP) / 2]
    area = math.ceil(sum((o.size[0] + P.GAP) * (o.size[1] + P.GAP) for o in objects)
                     / ((bx - 2 * P.MARGIN + P.GAP) * (by - 2 * P.MARGIN + P.GAP)))
    bound = max(len(exclusive), area)
    if model.gear_set.name == "demo":
        assert len(plates) == bound == 9
    else:   # the paper's: the packing finds 7 where the bound says 6 (not shown to be possible)
        assert bound == 6 and len(plates) == 7


def _box_stl(path: Path, size) -> None:
    """A closed box of ``size`` (x, y, z) standing on z = 0, centred on z, as a binary STL."""
    x, y, z = size[0] / 2, size[1] / 2, size[2]
    v = np.array([[-x, -y, 0], [x, -y, 0], [x, y, 0], [-x, y, 0], [-x, -y, z], [x, -y, z], [x, y, z], [-x, y, z]])
    faces = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5),
             (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    rec = np.zeros(len(faces), np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    rec["v"] = v[np.array(faces)]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"\0" * 80 + np.uint32(len(faces)).tobytes() + rec.tobytes())


def _box_folder(model, out: Path) -> Path:
    """An output folder as hdgear leaves it (its manifest: `hdgear scad`'s README stands in for the
    part files) whose STLs, as `make stl` renders them beside it, are boxes of the parts' print sizes."""
    with OutputFolder(out, owner="scad") as folder:
        folder.put("README.txt", "boxes for the plates' tests\n")
        folder.commit()
    for stem, size in print_sizes(model).items():
        _box_stl(out / layout.part_file(stem, "stl"), size)
    return out


@pytest.fixture
def boxes(model, tmp_path):
    """An output folder whose STLs are boxes of the parts' print sizes; its plates written."""
    out = _box_folder(model, tmp_path / "out")
    written = P.write_plates(model, out)
    return out, written


def _hdgear(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "generator.cli", *args], capture_output=True, text=True,
                          cwd=cwd, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=300)


def _tree(out: Path) -> dict:
    return {str(f.relative_to(out)): f.read_bytes() for f in sorted(out.rglob("*")) if f.is_file()}


def test_hdgear_plates_refuses_in_one_line_and_leaves_the_folder(tmp_path):
    """`hdgear plates`: a bad field, no folder, a folder without the STLs and a file hdgear did not
    write where a plate goes are each one line, exit 2, the folder as it was."""
    demo = str(ROOT / "examples" / "demo.toml")
    model = build_model(load_config(ROOT / "examples" / "demo.toml"))
    out = _box_folder(model, tmp_path / "out")
    (out / layout.PLATES_DIR).mkdir()
    (out / layout.plate_file(2)).write_bytes(b"the user's own plate")
    before = _tree(out)
    cases = [(["plates", demo, "--out", str(out), "--set", "printing.build_x=-1"], "printing.build_x: "),
             (["plates", demo, "--out", str(tmp_path / "none")], "--out: "),
             (["plates", demo, "--out", str(tmp_path)], "not rendered yet"),
             (["plates", demo, "--out", str(out)], "hdgear did not write this file")]
    for argv, says in cases:
        p = _hdgear(*argv)
        assert p.returncode == 2 and p.stderr.startswith("hdgear: error: ") and says in p.stderr, (argv, p.stderr)
        assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr, p.stderr
        assert _tree(out) == before
    (out / layout.plate_file(2)).unlink()
    p = _hdgear("plates", demo, "--out", str(out))
    assert p.returncode == 0, p.stderr
    index = json.loads((out / layout.PLATES_INDEX).read_text())
    assert p.stdout.split() == [str(out / pl["file"]) for pl in index["plates"]] + [str(out / layout.PLATES_INDEX)]
    # Its plates are the module's (the same bytes), and a plate of an earlier arrangement goes.
    again = tmp_path / "again"
    P.write_plates(model, _box_folder(model, again))
    assert {k: v for k, v in _tree(out).items() if k.startswith("plates/")} == \
        {k: v for k, v in _tree(again).items() if k.startswith("plates/")}


def _read(path: Path) -> dict:
    with zipfile.ZipFile(path) as z:
        return {n: z.read(n).decode() for n in z.namelist()}


def test_each_plate_is_a_prusaslicer_project(model, boxes):
    out, written = boxes
    index = json.loads((out / layout.PLATES_INDEX).read_text())
    rigid = P.read_ini(ROOT / "profiles" / "rigid.ini")
    flex = P.read_ini(ROOT / "profiles" / "flexspline.ini")
    assert set(flex) <= P.OBJECT_KEYS            # so the flexspline shares plates of its material
    bx, by = index["bed"]
    for plate in index["plates"]:
        files = _read(out / plate["file"])
        assert sorted(files) == ["3D/3dmodel.model", "Metadata/Slic3r_PE.config", "Metadata/Slic3r_PE_model.config",
                                 "[Content_Types].xml", "_rels/.rels"]
        root = ET.fromstring(files["3D/3dmodel.model"])
        objs = root.findall("m:resources/m:object", NS)
        items = root.findall("m:build/m:item", NS)
        assert len(objs) == len(items) == len(plate["objects"])
        conf = ET.fromstring(files["Metadata/Slic3r_PE_model.config"])
        for obj, item, cobj, want in zip(objs, items, conf.findall("object"), plate["objects"]):
            assert obj.get("id") == item.get("objectid") == cobj.get("id")
            meta = {m.get("key"): m.get("value") for m in cobj.findall("metadata")}
            assert meta.pop("name") == want["name"]
            assert meta == (flex if want["part"] == "flexspline" else {}), want["name"]
            tri = obj.findall("m:mesh/m:triangles/m:triangle", NS)
            vol = cobj.find("volume")
            assert (vol.get("firstid"), vol.get("lastid")) == ("0", str(len(tri) - 1))
            # The mesh where the build item puts it: on the bed, in its footprint, standing on z = 0.
            pts = np.array([[float(v.get(a)) for a in "xyz"] for v in obj.findall("m:mesh/m:vertices/m:vertex", NS)])
            t = np.array(item.get("transform").split(), float).reshape(4, 3)   # rows: the columns of [R | t]
            world = pts @ t[:3] + t[3]
            lo, hi = world.min(0), world.max(0)
            w, h = want["size"][::-1] if want["turned"] else want["size"]
            np.testing.assert_allclose([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2], [want["x"], want["y"]], atol=1e-3)
            np.testing.assert_allclose(hi[:2] - lo[:2], [w, h], atol=1e-3)
            assert lo[2] == pytest.approx(0, abs=1e-6) and lo[0] >= 0 and lo[1] >= 0 and hi[0] <= bx and hi[1] <= by
        cfg = dict(re.findall(r"^; (\w+) = (.*)$", files["Metadata/Slic3r_PE.config"], re.M))
        assert {k: cfg[k] for k in rigid if k not in ("filament_type", "filament_density")} == \
            {k: v for k, v in rigid.items() if k not in ("filament_type", "filament_density")}
        assert cfg["filament_type"] == P.FILAMENT_TYPE[plate["material"]]
        assert float(cfg["filament_density"]) == DENSITY[plate["material"]]
        assert cfg["gcode_label_objects"] == "1"
    assert P.MARGIN >= float(rigid.get("skirt_distance", 6)) + float(rigid["extrusion_width"])


def test_the_summary_lists_the_plates(model, boxes):
    out, _ = boxes
    index = json.loads((out / layout.PLATES_INDEX).read_text())
    text = print_summary(model, out)
    rows = [ln.split(" | ") for ln in text.splitlines() if ln.startswith("| plates/plate_")]
    assert [r[0][2:] for r in rows] == [p["file"] for p in index["plates"]]
    # The plates' solid masses sum to the parts' (each part times its quantity, steel left off).
    parts = [ln.split(" | ") for ln in text.splitlines() if ln.startswith("| ") and " | print/" in ln]
    # (the paper's bill of materials lists the torque arm and the dial, which it does not build: no mesh, "-")
    on_plates = sum(float(r[-3]) * int(r[2]) for r in parts if r[3] != "steel" and r[-3] != "-")
    total = [c.strip() for c in [ln for ln in text.splitlines() if ln.startswith("| **all plates**")][0].split("|")]
    assert float(total[4]) == pytest.approx(on_plates, abs=0.5 * len(parts) + 0.5)
    assert total[5] == "-" and text.strip().splitlines()[-1].startswith("| **all** |")
    # Sliced: grams and hours from each plate's G-code, summed.
    for n, g, t in ((1, 12.5, "1h 2m 3s"), (2, 3.0, "59s")):
        if n <= len(index["plates"]):
            g_path = out / layout.plate_gcode_file(n)
            g_path.parent.mkdir(parents=True, exist_ok=True)
            g_path.write_text(f"; total filament used [g] = {g}\n; estimated printing time (normal mode) = {t}\n")
    text = print_summary(model, out)
    total = [ln for ln in text.splitlines() if ln.startswith("| **all plates**")][0]
    assert f"| 16 (2 of {len(index['plates'])} plates sliced) | 1h 3m 2s (2 of" in total, total


# --- PrusaSlicer ---

def _render_stls(out: Path, stems) -> None:
    for stem in stems:
        render(out / layout.scad_file(stem), out / layout.part_file(stem, "stl"))


@pytest.fixture(scope="module")
def demo_plates(tmp_path_factory):
    """The demo's output folder with its real STLs (OpenSCAD) and its plates."""
    out = tmp_path_factory.mktemp("plates") / "out"
    model = build_model(load_config(ROOT / "examples" / "demo.toml"))
    emit(model, out, notify=lambda *_: None)
    _render_stls(out, [Path(r["file"]).stem for r in P.print_rows(model)])
    P.write_plates(model, out)
    return model, out


def _slice(f):
    return pytest.mark.slice(pytest.mark.skipif(PRUSA is None, reason="prusa-slicer is not installed")(f))


def _render_slice(f):
    return pytest.mark.render(_slice(f))


@_slice
def test_prusaslicer_loads_every_plate(tmp_path):
    """PrusaSlicer reads each plate of the demo (--export-3mf writes back what it loaded): the objects'
    names, their places on the bed and the flexspline's own settings are the ones written. (The parts
    as boxes of their print sizes: the loader reads no more of a mesh than its triangles.)"""
    model = build_model(load_config(ROOT / "examples" / "demo.toml"))
    out = _box_folder(model, tmp_path / "out")
    P.write_plates(model, out)
    index = json.loads((out / layout.PLATES_INDEX).read_text())
    for n, plate in enumerate(index["plates"], 1):
        back = tmp_path / f"back_{n}.3mf"
        proc = subprocess.run([PRUSA, "--loglevel=1", "--export-3mf", "-o", str(back), str(out / plate["file"])],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0 and back.is_file(), proc.stderr[-2000:]
        files = _read(back)
        conf = ET.fromstring(files["Metadata/Slic3r_PE_model.config"])
        items = ET.fromstring(files["3D/3dmodel.model"]).findall("m:build/m:item", NS)
        for cobj, item, want in zip(conf.findall("object"), items, plate["objects"]):
            meta = {m.get("key"): m.get("value") for m in cobj.findall("metadata")}
            assert meta.pop("name") == want["name"]
            assert meta == want["settings"], want["name"]
            t = np.array(item.get("transform").split(), float)
            np.testing.assert_allclose(t[9:11], [want["x"], want["y"]], atol=1e-4)
        assert len(conf.findall("object")) == len(plate["objects"])


def _objects_in_gcode(text: str) -> dict[str, dict]:
    """Per object (PrusaSlicer's "; printing object NAME" blocks): the extruding moves' x, y extent,
    the feed rates of its external perimeters above the first layer, and the layers (z) with sparse infill."""
    first_layer = float(re.search(r"^; first_layer_height = ([\d.]+)", text, re.M).group(1))
    out: dict[str, dict] = {}
    name, kind, z, feed = None, "", 0.0, None
    for line in text.splitlines():
        if line.startswith("; printing object "):
            name = line[len("; printing object "):].split(" id:")[0]
            out.setdefault(name, {"x": [], "y": [], "ext_feed": set(), "sparse_z": set()})
        elif line.startswith("; stop printing object"):
            name = None
        elif line.startswith(";TYPE:"):
            kind = line[6:]
        elif line.startswith(("G1", "G0")):
            words = dict((w[0], float(w[1:])) for w in line.split(";")[0].split()[1:] if w[0] in "XYZEF")
            z = words.get("Z", z)
            feed = words.get("F", feed)
            # (the skirt goes round every object: PrusaSlicer prints it inside the first one's block)
            if name and kind != "Skirt/Brim" and "E" in words and words["E"] > 0 and ("X" in words or "Y" in words):
                o = out[name]
                if "X" in words:
                    o["x"].append(words["X"])
                if "Y" in words:
                    o["y"].append(words["Y"])
                if kind == "External perimeter" and z > first_layer + 1e-6:   # the first layer has its own speed
                    o["ext_feed"].add(feed)
                if kind == "Internal infill":
                    o["sparse_z"].add(round(z, 3))
    return out


@_slice
def test_a_plate_slices_with_each_objects_own_settings(tmp_path):
    """Two 40 x 40 x 6 mm boxes on one plate, the first with the flexspline's object settings
    (profiles/flexspline.ini): PrusaSlicer slices it, and the G-code shows them on that box only.
    (Boxes: wide enough that PrusaSlicer gives them sparse infill, which the parts' narrow bands do not get.)"""
    _box_stl(tmp_path / "box.stl", (40.0, 40.0, 6.0))
    meshes = {"box": P.read_stl(tmp_path / "box.stl")}
    flex = P.read_ini(ROOT / "profiles" / "flexspline.ini")
    a = P.Item("box_flexspline_settings", "box", "PETG", (40.0, 40.0), flex, {})
    b = P.Item("box_plate_settings", "box", "PETG", (40.0, 40.0), {}, {})
    plate, = P.arrange([a, b], (220.0, 220.0))
    path = tmp_path / "plate.3mf"
    P.write_project(plate, meshes, path, "test plate")
    gcode = tmp_path / "plate.gcode"
    proc = subprocess.run(["bash", str(ROOT / "scripts" / "slice.sh"), str(path), str(gcode)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    text = gcode.read_text()
    settings = dict(re.findall(r"^; (\w+) = (.*)$", text, re.M))
    for k, v in P.plate_config(plate).items():     # the plate's configuration is the slicer's
        assert settings[k] == v, (k, settings[k], v)
    objs = _objects_in_gcode(text)
    assert set(objs) == {a.name, b.name}
    rigid = P.read_ini(ROOT / "profiles" / "rigid.ini")
    layer = float(rigid["layer_height"])
    # The fastest external perimeter (the cooling may slow a short layer down, never up): F900 and F1500.
    assert max(objs[a.name]["ext_feed"]) == 60 * float(flex["external_perimeter_speed"])
    assert max(objs[b.name]["ext_feed"]) == 60 * float(rigid["external_perimeter_speed"])
    # Sparse infill starts above the solid bottom layers: 9 on the first copy, 4 on the second.
    assert min(objs[a.name]["sparse_z"]) == pytest.approx((int(flex["bottom_solid_layers"]) + 1) * layer)
    assert min(objs[b.name]["sparse_z"]) == pytest.approx((int(rigid["bottom_solid_layers"]) + 1) * layer)
    _where_planned(objs, plate.placed, float(rigid["extrusion_width"]))


def _where_planned(objs: dict, placed, width: float) -> None:
    """Each object's extrusions in the G-code inside its planned footprint (half a line out at most) and
    filling it to within 2 mm (so PrusaSlicer neither moved nor re-arranged it); hence on the bed and apart."""
    for q in placed:
        x0, y0, x1, y1 = q.box()
        o = objs[q.item.name]
        got = (min(o["x"]), min(o["y"]), max(o["x"]), max(o["y"]))
        assert got[0] >= x0 - width and got[1] >= y0 - width and got[2] <= x1 + width and got[3] <= y1 + width, \
            (q.item.name, q.box(), got)
        assert got[0] <= x0 + 2 and got[1] <= y0 + 2 and got[2] >= x1 - 2 and got[3] >= y1 - 2, (q.item.name, q.box(), got)


def _warnings(args: list[str], gcode: Path) -> set[str]:
    """Slice with PrusaSlicer (the G-code written to ``gcode``) and return its warning lines, timestamps off."""
    keep = ["--dont-arrange"] if args[-1].endswith(".3mf") else []   # a project's objects stay where they are
    gcode.parent.mkdir(parents=True, exist_ok=True)
    proc = subprocess.run([PRUSA, "--loglevel=2", *keep, *args, "--export-gcode", "--output", str(gcode)],
                          capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0 and gcode.is_file(), proc.stderr[-2000:]
    return {re.sub(r"^\[[^]]*\] \[[^]]*\] ", "", ln) for ln in (proc.stdout + proc.stderr).splitlines()
            if re.search(r"\[(warning|error)\]", ln, re.I)}


@pytest.mark.plates
@_render_slice
def test_every_plate_of_the_demo_slices(demo_plates):
    """`make plates-gcode`'s run: each plate sliced by PrusaSlicer without a warning, every object on the
    bed and apart from the others, the flexspline's own settings in effect on it; the summary's grams and hours."""
    model, out = demo_plates
    index = json.loads((out / layout.PLATES_INDEX).read_text())
    rigid = P.read_ini(ROOT / "profiles" / "rigid.ini")
    flex = P.read_ini(ROOT / "profiles" / "flexspline.ini")
    bx, by = index["bed"]
    for n, plate in enumerate(index["plates"], 1):
        gcode = out / layout.plate_gcode_file(n)
        warned = _warnings([str(out / plate["file"])], gcode)
        # No warning but those PrusaSlicer gives each of its parts alone, as `make slice` slices them
        # (2.5 says "Detected non-planar Voronoi diagram" of the dial on its own too).
        if warned:
            alone = set()
            for o in plate["objects"]:
                loads = ["--load", str(ROOT / "profiles" / "rigid.ini")]
                if o["part"] == "flexspline":
                    loads += ["--load", str(ROOT / "profiles" / "flexspline.ini")]
                alone |= _warnings(loads + [str(out / layout.part_file(o["part"], "stl"))], out / "alone.gcode")
            assert warned <= alone, (plate["file"], warned - alone)
        text = gcode.read_text()
        objs = _objects_in_gcode(text)
        assert set(objs) == {o["name"] for o in plate["objects"]}
        placed = [P.Placed(P.Item(o["name"], o["part"], plate["material"], tuple(o["size"])), o["x"], o["y"], o["turned"])
                  for o in plate["objects"]]
        _where_planned(objs, placed, float(rigid["extrusion_width"]))
        boxes = {k: (min(o["x"]), min(o["y"]), max(o["x"]), max(o["y"])) for k, o in objs.items()}
        for k, (x0, y0, x1, y1) in boxes.items():
            assert 0 <= x0 and 0 <= y0 and x1 <= bx and y1 <= by, (plate["file"], k, boxes[k])
        for (ka, a), (kb, b) in itertools.combinations(boxes.items(), 2):
            assert max(b[0] - a[2], a[0] - b[2], b[1] - a[3], a[1] - b[3]) > 0, (plate["file"], ka, kb)
        for o in plate["objects"]:
            speed = flex if o["part"] == "flexspline" else rigid
            assert max(objs[o["name"]]["ext_feed"]) == 60 * float(speed["external_perimeter_speed"]), o["name"]
    text = print_summary(model, out)
    total = [c.strip() for c in [ln for ln in text.splitlines() if ln.startswith("| **all plates**")][0].split("|")]
    assert total[5] != "-" and "sliced)" not in total[5] and total[6] != "-", total
