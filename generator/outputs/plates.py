"""The printable parts on as few plates as fit, each a PrusaSlicer project (``make plates``).

:func:`arrange` lays every printed part (each copy: three bearing spacers are three objects) on
plates of ``printing.build_x`` x ``printing.build_y`` mm: each part's footprint is its STL's
bounding box on the bed (its print orientation, turned by 90 deg where that fits better), kept
:data:`GAP` mm apart and :data:`MARGIN` mm inside the bed's edges (the skirt, ``skirt_distance``
6 mm out, stays on the bed). Parts go on one plate only where one slicer setup prints them all:

- the same material (the filament is the plate's, not an object's: PrusaSlicer has one filament
  per extruder);
- a part's own profile (``profiles/flexspline.ini`` for the flexspline) becomes its object's own
  settings where PrusaSlicer has them per object (:data:`OBJECT_KEYS`: perimeters, solid layers,
  speeds, infill); a profile with any other key (a temperature, say) puts the part on plates of
  its own, with that profile in the plate's settings.

The packing is a MaxRects bin packing (Jylanki, "A Thousand Ways to Pack the Bin", 2010: best
short side fit, parts sorted by area, largest first), the fewest plates it finds; a part that
fits on no plate with the margins (only alone, nearly the bed's size) is centred alone, its skirt
drawn closer (``skirt_distance``: the room less 1 mm; no skirt with less than 2 mm).

:func:`write_project` writes one plate as a PrusaSlicer project 3MF, in the format PrusaSlicer
2.5 itself writes and reads (``src/libslic3r/Format/3mf.cpp``; checked by loading and slicing
them with its command line, ``tests/test_plates.py``): ``3D/3dmodel.model`` (the 3MF core: one
mesh object per part copy, one build item each with its place on the bed),
``Metadata/Slic3r_PE.config`` (the plate's whole print configuration, ``; key = value`` lines:
``profiles/rigid.ini``, the material's filament type and density, the part profile where it is
the plate's) and ``Metadata/Slic3r_PE_model.config`` (each object's name and its own settings).

    hdgear plates CONFIG --out OUT_DIR [--set K=V ...]   # writes OUT_DIR/plates/ (make plates)
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from generator.foundation import layout
from generator.foundation.errors import HdgearError
from generator.foundation.fileio import OutputFolder, write_atomic
from generator.kit.parts import Kind, part, parts_for, record_name
from generator.outputs.bom import bom
from generator.outputs.print_mass import (DENSITY, binary_stl_triangles, format_seconds, gcode_stats, print_seconds,
                                          stl_volume)

ROOT = Path(__file__).resolve().parents[2]
PROFILES = ROOT / "profiles"
#: The profile every plate starts from, and the part profiles on top of it (the Makefile's `make slice` rule).
BASE_PROFILE = "rigid.ini"
PART_PROFILES = {"flexspline": "flexspline.ini"}
#: Settings PrusaSlicer 2.5 keeps per object (its PrintObjectConfig and PrintRegionConfig, the
#: object list's "Add settings"): these of a part's profile become its object's own.
OBJECT_KEYS = frozenset("""
    perimeters top_solid_layers bottom_solid_layers top_solid_min_thickness bottom_solid_min_thickness
    fill_density fill_pattern top_fill_pattern bottom_fill_pattern infill_every_layers solid_infill_every_layers
    perimeter_speed external_perimeter_speed small_perimeter_speed infill_speed solid_infill_speed
    top_solid_infill_speed gap_fill_speed bridge_speed extra_perimeters thin_walls ensure_vertical_shell_thickness
    perimeter_extrusion_width external_perimeter_extrusion_width infill_extrusion_width
    solid_infill_extrusion_width top_infill_extrusion_width infill_overlap seam_position
    support_material support_material_auto support_material_threshold brim_width brim_type
    """.split())
#: PrusaSlicer's filament_type for hdgear's materials (steel is machined, on no plate).
FILAMENT_TYPE = {"PETG": "PETG", "PLA": "PLA", "TPU": "FLEX", "nylon": "NYLON"}
#: Between two parts' footprints, and between a footprint and the bed's edge [mm]: the skirt
#: (PrusaSlicer's skirt_distance, 6 mm, plus a line) goes round them all on the bed.
GAP = 5.0
MARGIN = 7.0


def read_ini(path: Path) -> dict[str, str]:
    """A PrusaSlicer .ini file's ``key = value`` lines (``#`` comments left out), in order."""
    out = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if line and not line.startswith(("#", ";")) and "=" in line:
            k, v = line.split("=", 1)
            out[k.strip()] = v.strip()
    return out


@dataclass
class Item:
    """One printed object: a part's copy with its footprint on the bed [mm]."""
    name: str                      # the object's name in the slicer: the part, or part_1, part_2, ...
    part: str                      # the part's file stem (print/<part>.stl)
    material: str
    size: tuple[float, float]      # the footprint, x and y, as the part's file lies
    object_settings: dict = field(default_factory=dict)
    plate_settings: dict = field(default_factory=dict)


@dataclass
class Placed:
    item: Item
    x: float                       # the footprint's centre on the bed [mm]
    y: float
    turned: bool                   # turned by 90 deg about z

    @property
    def extent(self) -> tuple[float, float]:
        w, h = self.item.size
        return (h, w) if self.turned else (w, h)

    def box(self) -> tuple[float, float, float, float]:
        """The footprint on the bed: x0, y0, x1, y1 [mm]."""
        w, h = self.extent
        return self.x - w / 2, self.y - h / 2, self.x + w / 2, self.y + h / 2


@dataclass
class Plate:
    material: str
    settings: dict                 # what this plate's configuration has on top of the base profile
    placed: list[Placed] = field(default_factory=list)


def items(model, sizes: dict[str, tuple[float, float]]) -> tuple[list[Item], list[str]]:
    """The objects to print (every print row of the bill of materials, each copy) with their
    footprints ``sizes[part]``, and the parts left off (not a filament: a steel flexspline)."""
    out, off = [], []
    for r in print_rows(model):
        stem = Path(r["file"]).stem
        name = record_name(stem)
        material = part(name).material(model)
        if material not in FILAMENT_TYPE:
            off.append(f"{stem} ({material})")
            continue
        profile = read_ini(PROFILES / PART_PROFILES[name]) if name in PART_PROFILES else {}
        obj = {k: v for k, v in profile.items() if k in OBJECT_KEYS}
        plate = {k: v for k, v in profile.items() if k not in OBJECT_KEYS}
        for n in range(r["qty"]):
            label = stem if r["qty"] == 1 else f"{stem}_{n + 1}"
            out.append(Item(label, stem, material, sizes[stem], obj, plate))
    return out, off


def print_rows(model) -> list[dict]:
    """The bill of materials' print rows of the parts this gear set is built with (``parts_for``: the
    torque arm and the dial only with ``[kit] measuring``), in its order."""
    made = {p.name for p in parts_for(model.gear_set, Kind.PRINTED)}
    return [r for r in bom(model, masses=False)
            if r["kind"] == "print" and record_name(Path(r["file"]).stem) in made]


def _fits(free, w, h):
    """MaxRects best short side fit: the free rectangle (x0, y0, x1, y1) that leaves the least."""
    best = None
    for r in free:
        fw, fh = r[2] - r[0], r[3] - r[1]
        if w <= fw + 1e-9 and h <= fh + 1e-9:
            key = (min(fw - w, fh - h), max(fw - w, fh - h))
            if best is None or key < best[0]:
                best = (key, r)
    return best


def _split(free, used):
    """The free rectangles once ``used`` is taken (MaxRects: each overlapped one split in up to four,
    then those inside another dropped)."""
    ux0, uy0, ux1, uy1 = used
    out = []
    for r in free:
        x0, y0, x1, y1 = r
        if ux0 >= x1 or ux1 <= x0 or uy0 >= y1 or uy1 <= y0:
            out.append(r)
            continue
        for s in ((x0, y0, ux0, y1), (ux1, y0, x1, y1), (x0, y0, x1, uy0), (x0, uy1, x1, y1)):
            if s[2] - s[0] > 1e-9 and s[3] - s[1] > 1e-9:
                out.append(s)
    return [r for i, r in enumerate(out)
            if not any(j != i and o[0] <= r[0] and o[1] <= r[1] and o[2] >= r[2] and o[3] >= r[3]
                       and (o != r or j < i) for j, o in enumerate(out))]


#: The orders the packing tries, largest first by each measure; the one with the fewest plates is kept.
_ORDERS = (lambda i: -i.size[0] * i.size[1], lambda i: -max(i.size), lambda i: -min(i.size),
           lambda i: -(i.size[0] + i.size[1]))


def arrange(objects: list[Item], bed: tuple[float, float], gap: float = GAP, margin: float = MARGIN) -> list[Plate]:
    """Every object on as few plates of ``bed`` (x, y) [mm] as the packing finds (module docstring).

    Each footprint is grown by ``gap`` / 2 on every side and packed into the bed less
    ``margin - gap / 2``: so footprints are ``gap`` apart and ``margin`` inside the edges. Objects
    of one material and plate settings are packed together, in each of :data:`_ORDERS`; the
    packing with the fewest plates is kept (the first of equals)."""
    groups: dict[tuple, list[Item]] = {}
    for it in objects:
        groups.setdefault((it.material, tuple(sorted(it.plate_settings.items()))), []).append(it)
    plates: list[Plate] = []
    for (material, settings), group in groups.items():
        tries = [_pack(sorted(group, key=lambda i: (order(i), i.name)), material, dict(settings), bed, gap, margin)
                 for order in _ORDERS]
        plates += min(tries, key=len)
    return plates


def _pack(group: list[Item], material: str, settings: dict, bed, gap: float, margin: float) -> list[Plate]:
    """MaxRects, best short side fit, the objects in the order given, each turned where that fits better."""
    bx, by = bed
    plates: list[Plate] = []
    mine: list[tuple[Plate, list]] = []
    inner = (margin - gap / 2, margin - gap / 2, bx - margin + gap / 2, by - margin + gap / 2)
    for it in group:
        w, h = it.size[0] + gap, it.size[1] + gap
        choice = None
        for plate, free in mine:
            for turned, (ww, hh) in ((False, (w, h)), (True, (h, w))):
                f = _fits(free, ww, hh)
                if f and (choice is None or f[0] < choice[0]):
                    choice = (f[0], plate, free, f[1], turned, ww, hh)
        if choice is None:
            plate, free = Plate(material, dict(settings)), [inner]
            for turned, (ww, hh) in ((False, (w, h)), (True, (h, w))):
                f = _fits(free, ww, hh)
                if f and (choice is None or f[0] < choice[0]):
                    choice = (f[0], plate, free, f[1], turned, ww, hh)
            if choice is None:     # only alone, closer to the edges than the margin: centred
                if it.size[0] > bx or it.size[1] > by:
                    raise HdgearError(f"printing.build_x, printing.build_y: {it.part} is {it.size[0]:.1f} x "
                                      f"{it.size[1]:.1f} mm, larger than the {bx:g} x {by:g} mm bed")
                plate.placed.append(Placed(it, bx / 2, by / 2, False))
                # Its skirt closer, to stay on the bed (none where there is no room for one).
                room = min(bx - it.size[0], by - it.size[1]) / 2
                plate.settings.update({"skirt_distance": f"{room - 1:.1f}"} if room >= 2 else {"skirts": "0"})
                plates.append(plate)
                mine.append((plate, []))
                continue
            plates.append(plate)
            mine.append((plate, free))
        _, plate, free, r, turned, ww, hh = choice
        used = (r[0], r[1], r[0] + ww, r[1] + hh)
        plate.placed.append(Placed(it, r[0] + ww / 2, r[1] + hh / 2, turned))
        free[:] = _split(free, used)
    return plates


# --- the PrusaSlicer project ---

def read_stl(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """A binary STL's vertices (shared, n x 3) and triangles (m x 3 indices into them)."""
    tri = binary_stl_triangles(Path(path).read_bytes())
    if tri is None:
        raise HdgearError(f"{path}: not a binary STL (make renders them so: make stl)")
    pts, tri = np.unique(tri.reshape(-1, 3), axis=0, return_inverse=True)
    return pts, tri.reshape(-1, 3)


def plate_config(plate: Plate) -> dict[str, str]:
    """A plate's whole print configuration: the base profile, the material, the part profile's plate keys."""
    cfg = read_ini(PROFILES / BASE_PROFILE)
    cfg["filament_type"] = FILAMENT_TYPE[plate.material]
    cfg["filament_density"] = f"{DENSITY[plate.material]:g}"
    cfg.update(plate.settings)
    # Each object's moves between "; printing object NAME" comments (M486 for Marlin): a maker can
    # cancel one part of a plate, and the tests find each object on the bed in the G-code.
    cfg["gcode_label_objects"] = "1"
    return cfg


def _fmt(v: float) -> str:
    return f"{v:.9g}"


def write_project(plate: Plate, meshes: dict[str, tuple[np.ndarray, np.ndarray]], path: Path, title: str) -> None:
    """Plate ``plate`` as a PrusaSlicer project 3MF at ``path`` (:func:`project_bytes`, written atomically)."""
    write_atomic(path, project_bytes(plate, meshes, title))


def project_bytes(plate: Plate, meshes: dict[str, tuple[np.ndarray, np.ndarray]], title: str) -> bytes:
    """Plate ``plate`` as a PrusaSlicer project 3MF (module docstring); ``meshes[part]`` is the part's
    mesh as it lies in its file (print orientation)."""
    model = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<model unit="millimeter" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"'
             ' xmlns:slic3rpe="http://schemas.slic3r.org/3mf/2017/06">',
             ' <metadata name="slic3rpe:Version3mf">1</metadata>',
             f' <metadata name="Title">{_xml(title)}</metadata>',
             ' <metadata name="Application">hdgear</metadata>',
             ' <resources>']
    objects = ['<?xml version="1.0" encoding="UTF-8"?>', '<config>']
    build = []
    for oid, p in enumerate(plate.placed, 1):
        pts, tri = meshes[p.item.part]
        lo, hi = pts.min(0), pts.max(0)
        # The object's own frame: its footprint's centre on z, its bottom at z = 0.
        local = pts - np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
        model.append(f'  <object id="{oid}" type="model">')
        model.append('   <mesh>\n    <vertices>')
        model.extend(f'     <vertex x="{_fmt(a)}" y="{_fmt(b)}" z="{_fmt(c)}"/>' for a, b, c in local)
        model.append('    </vertices>\n    <triangles>')
        model.extend(f'     <triangle v1="{a}" v2="{b}" v3="{c}"/>' for a, b, c in tri)
        model.append('    </triangles>\n   </mesh>\n  </object>')
        # 3MF's transform: the 3 x 4 matrix's rows m00 m01 m02 m10 ... as columns (the spec's order).
        c, s = (0.0, 1.0) if p.turned else (1.0, 0.0)
        build.append(f'  <item objectid="{oid}" transform="{_fmt(c)} {_fmt(s)} 0 {_fmt(-s)} {_fmt(c)} 0 0 0 1 '
                     f'{_fmt(p.x)} {_fmt(p.y)} 0" printable="1"/>')
        objects.append(f' <object id="{oid}" instances_count="1">')
        objects.append(f'  <metadata type="object" key="name" value={quoteattr(p.item.name)}/>')
        objects.extend(f'  <metadata type="object" key="{k}" value={quoteattr(v)}/>'
                       for k, v in p.item.object_settings.items())
        objects.append(f'  <volume firstid="0" lastid="{len(tri) - 1}">')
        objects.append(f'   <metadata type="volume" key="name" value={quoteattr(p.item.name)}/>')
        objects.append('   <metadata type="volume" key="volume_type" value="ModelPart"/>')
        objects.append('  </volume>\n </object>')
    model += [' </resources>', ' <build>'] + build + [' </build>', '</model>']
    objects.append('</config>')
    config = "; generated by hdgear (generator/outputs/plates.py)\n\n" + "".join(
        f"; {k} = {v}\n" for k, v in sorted(plate_config(plate).items()))
    content_types = ('<?xml version="1.0" encoding="UTF-8"?>\n'
                     '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">\n'
                     ' <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>\n'
                     ' <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>\n'
                     '</Types>\n')
    rels = ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">\n'
            ' <Relationship Target="/3D/3dmodel.model" Id="rel-1" '
            'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>\n'
            '</Relationships>\n')
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        # A fixed date: the same plate gives the same bytes (make rebuilds nothing that did not change).
        for name, text in (("[Content_Types].xml", content_types), ("_rels/.rels", rels),
                           ("3D/3dmodel.model", "\n".join(model) + "\n"),
                           ("Metadata/Slic3r_PE.config", config),
                           ("Metadata/Slic3r_PE_model.config", "\n".join(objects) + "\n")):
            z.writestr(zipfile.ZipInfo(name, (2020, 1, 1, 0, 0, 0)), text, zipfile.ZIP_DEFLATED)
    return buf.getvalue()


def _xml(text: str) -> str:
    return quoteattr(text)[1:-1]


def footprints(out_dir: Path, stems) -> tuple[dict, dict]:
    """Each part's mesh (its STL in the output folder) and footprint (the mesh's x and y extent)."""
    meshes, sizes = {}, {}
    for stem in stems:
        stl = out_dir / layout.part_file(stem, "stl")
        if not stl.is_file():
            raise HdgearError(f"{layout.part_file(stem, 'stl')}: not rendered yet (make stl, or make plates)")
        pts, tri = read_stl(stl)
        meshes[stem], sizes[stem] = (pts, tri), tuple(float(v) for v in (pts.max(0) - pts.min(0))[:2])
    return meshes, sizes


def write_plates(model, out_dir: str | Path, force: bool = False) -> list[Path]:
    """Arrange the printable parts of ``model`` and write ``plates/plate_N.3mf`` and ``plates/plates.json``
    (what is on each plate, for the print summary) into the output folder; the files written.

    All or nothing, through the folder's manifest (owner "plates"): a file hdgear did not write is
    never overwritten, a plate edited by hand is kept (``force``: regenerated, the edit kept beside
    it), and a plate of an earlier arrangement that is no longer one goes (make would slice it again).
    """
    out_dir = Path(out_dir)
    gs = model.gear_set
    stems = [Path(r["file"]).stem for r in print_rows(model)]
    meshes, sizes = footprints(out_dir, stems)
    objects, off = items(model, sizes)
    plates = arrange(objects, (gs["printing.build_x"], gs["printing.build_y"]))
    files = {layout.plate_file(n): project_bytes(plate, meshes, f"{gs.name}: plate {n} of {len(plates)}")
             for n, plate in enumerate(plates, 1)}
    index = {"bed": [gs["printing.build_x"], gs["printing.build_y"]], "gap": GAP, "margin": MARGIN,
             "left_off": off,
             "plates": [{"file": layout.plate_file(n), "material": p.material, "settings": p.settings,
                         "objects": [{"name": q.item.name, "part": q.item.part, "x": round(q.x, 4), "y": round(q.y, 4),
                                      "turned": q.turned, "size": [round(v, 4) for v in q.item.size],
                                      "settings": q.item.object_settings} for q in p.placed]}
                        for n, p in enumerate(plates, 1)]}
    files[layout.PLATES_INDEX] = json.dumps(index, indent=1) + "\n"
    with OutputFolder(out_dir, owner="plates", force=force) as folder:
        for rel, data in files.items():
            folder.put(rel, data)
        folder.commit()
    return [out_dir / rel for rel in files]


def summary_lines(out_dir: str | Path) -> list[str]:
    """The print summary's plates section (nothing before ``make plates``): each plate's objects, its
    solid mass (the meshes' volumes times the material's density) and, once ``make plates-gcode`` has
    sliced it, the grams and hours PrusaSlicer wrote into its G-code; the last row sums them."""
    out_dir = Path(out_dir)
    index_path = out_dir / layout.PLATES_INDEX
    if not index_path.is_file():
        return []
    index = json.loads(index_path.read_text(encoding="utf-8"))
    lines = [f"## Plates ({len(index['plates'])}, `make plates`)", "",
             f"Every printable part on {len(index['plates'])} plates of {index['bed'][0]:g} x {index['bed'][1]:g} mm "
             f"(footprints {index['gap']:g} mm apart, {index['margin']:g} mm inside the edges), each a PrusaSlicer "
             f"project with the profiles' settings, the flexspline's as its own object settings: open "
             f"`plates/plate_N.3mf` in PrusaSlicer and print. Grams and hours once `make plates-gcode` sliced them.",
             ""]
    if index["left_off"]:
        lines += [f"Not on a plate (not a filament): {', '.join(index['left_off'])}.", ""]
    lines += ["| plate | material | objects | solid mass (g) | sliced (g) | print time |", "|---|---|---|---:|---:|---|"]
    volumes: dict[str, float] = {}
    total_solid = total_g = 0.0
    seconds = n_sliced = 0
    for n, plate in enumerate(index["plates"], 1):
        mass = 0.0
        for o in plate["objects"]:
            if o["part"] not in volumes:
                volumes[o["part"]] = stl_volume(out_dir / layout.part_file(o["part"], "stl"))
            mass += volumes[o["part"]] / 1000 * DENSITY[plate["material"]]
        total_solid += mass
        st = gcode_stats(out_dir / layout.plate_gcode_file(n))
        grams = st["grams"] if st and st["grams"] is not None else None
        time = st["time"] if st and st["time"] else None
        if grams is not None and time is not None:
            total_g += grams
            seconds += print_seconds(time)
            n_sliced += 1
        names = ", ".join(o["name"] for o in plate["objects"])
        lines.append(f"| {plate['file']} | {plate['material']} | {names} | {mass:.0f} | "
                     f"{'-' if grams is None else f'{grams:.0f}'} | {time or '-'} |")
    of = len(index["plates"])
    done = "" if n_sliced in (0, of) else f" ({n_sliced} of {of} plates sliced)"
    lines.append(f"| **all plates** | | | {total_solid:.0f} | {'-' if not n_sliced else f'{total_g:.0f}{done}'} | "
                 f"{'-' if not n_sliced else format_seconds(seconds) + done} |")
    return lines + ["", "## Parts", ""]
