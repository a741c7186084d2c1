"""One record per part of the kit: everything the outputs need to know about it, in one place.

A :class:`Part` is a frozen dataclass with no defaults: a record that leaves a field out is a
``TypeError`` where it is written (at import time of its module), and :meth:`Part.__post_init__`
refuses a field of the wrong sort for the part's :class:`Kind` (a printed part without a print
orientation, a bought part with a template, ...), so no output falls back to a silent default.

Facts of the output layer (the template's file name, the guide step's wording) are plain data
here; the functions (material, print size, placement, BOM rows) take the
:class:`generator.kit.model.GearModel` and compute from its numbers only.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from generator.geometry.wave_generators import wave_types


class Kind(enum.Enum):
    """What a maker does with a part."""
    PRINTED = "print"       # a file in print/, laid as it prints, rendered to STL and 3MF
    ASSEMBLED = "assembled"  # a file in assembled/: the drive assembled and deformed, never for a slicer
    BOUGHT = "buy"          # hardware: BOM rows, and a simple model where it is placed


@dataclass(frozen=True)
class GuideStep:
    """One numbered step of the assembly guide (docs/printing.md; assembly.scad's ``step``).

    ``position`` orders the steps (the guide numbers them 1, 2, ... in that order); ``fitted``:
    the names assembly.scad draws that this step puts in; ``lit``: those shown in colour (the rest
    grey); ``alone``: a subassembly on the bench, shown by itself; ``cut``: the front half cut
    away to see inside the housing.
    """
    position: int
    title: str
    fitted: tuple[str, ...]
    lit: tuple[str, ...]
    alone: bool
    cut: bool


#: A placed file: (placement name, BOM item, output-folder-relative mesh, 4 x 4 matrix, on the gear axis).
Placed = tuple[str, str, str, np.ndarray, bool]


@dataclass(frozen=True)
class Part:
    """A part of the kit (every field required; ``None`` or ``()`` say "has none" explicitly).

    name         the part's file stem (``print/<name>.scad``) or, bought, its record name
    kind         :class:`Kind`
    order        listing order of files, make's lists, print sizes and placements (low first)
    template     the Jinja template (a name in templates/, or an absolute path); None when bought
    library      the SCAD library files (scad/) the template uses directly; the outputs add what
                 those include
    material     model -> filament name (printed), else None
    orientation  how it lies on the bed (printed), else None
    supports     what support it needs on the bed ("none"), printed only
    print_size   model -> (x, y, z) as it lies on the bed [mm] (printed), else None
    mesh         make renders it to STL (the printed parts and the deformed flexspline)
    profile_2d   its .scad can export a 2D profile (``-D profile_2d=true``: make dxf)
    placement    (model, phase_deg) -> list of :data:`Placed`, or None where it is not placed
    bom          model -> rows ``{"kind", "item", "qty", "spec", "use"}`` (maybe none), or None
    bom_order    position of its rows in the BOM (what to print first, then what to buy)
    guide        the guide steps that fit it
    coupons      the fit coupons (part names) that tune its fits
    machined     made for a machined gear set too (gear_set.manufacture): the gears themselves; the
                 printed kit's parts are a printed gear set's only
    """
    name: str
    kind: Kind
    order: int
    template: str | None
    library: tuple[str, ...]
    material: Callable | None
    orientation: str | None
    supports: str | None
    print_size: Callable | None
    mesh: bool
    profile_2d: bool
    placement: Callable | None
    bom: Callable | None
    bom_order: int
    guide: tuple[GuideStep, ...]
    coupons: tuple[str, ...]
    machined: bool

    def __post_init__(self):
        def need(ok: bool, what: str):
            if not ok:
                kind = self.kind.name.lower() if isinstance(self.kind, Kind) else repr(self.kind)
                raise TypeError(f"part {self.name!r} ({kind}): {what}")
        need(isinstance(self.name, str) and self.name.isidentifier(), "name must be an identifier")
        need(isinstance(self.kind, Kind), "kind must be a Kind")
        need(isinstance(self.order, int) and isinstance(self.bom_order, int), "order and bom_order must be ints")
        need(isinstance(self.library, tuple) and all(isinstance(f, str) and f.endswith(".scad") for f in self.library),
             "library must be a tuple of .scad file names")
        need(isinstance(self.guide, tuple) and all(isinstance(s, GuideStep) for s in self.guide),
             "guide must be a tuple of GuideStep")
        need(isinstance(self.coupons, tuple) and all(isinstance(c, str) for c in self.coupons),
             "coupons must be a tuple of part names")
        need(self.placement is None or callable(self.placement), "placement must be a function or None")
        need(self.bom is None or callable(self.bom), "bom must be a function or None")
        need(isinstance(self.machined, bool), "machined must be True or False")
        printed = self.kind is Kind.PRINTED
        need((self.template is None) == (self.kind is Kind.BOUGHT), "a file part needs a template, a bought one none")
        need(callable(self.material) == printed, "material: a function of the model exactly for a printed part")
        need(isinstance(self.orientation, str) == printed, "orientation: a text exactly for a printed part")
        need(isinstance(self.supports, str) == printed, "supports: a text exactly for a printed part")
        need(callable(self.print_size) == printed, "print_size: a function of the model exactly for a printed part")
        need(not printed or self.mesh, "a printed part is rendered to STL (mesh=True)")
        need(not (self.kind is Kind.BOUGHT and (self.mesh or self.profile_2d or self.library)),
             "a bought part has no mesh, profile or library of its own")
        need(not printed or self.bom is not None, "a printed part needs its BOM row")


#: With several kit.wave_generators: the parts of the one set of rings, the same files whichever listed
#: type is configured (their data assert the ring's check value, generator.kit.build.build_model) ...
RING_SET = ("flexspline", "circular_spline", "housing", "motor_mount", "output_hub", "bearing_spacer", "coupon_screw",
            "coupon_teeth", "coupon_tube", "coupon_skirt", "coupon_flex", "torque_arm", "dial", "knob")
#: The parts that measure the drive, built only with kit.measuring = true (generator/kit/parts/measuring.py).
MEASURING = ("torque_arm", "dial")
#: The parts of some inputs only (wave_generator.shaft): the knob on a dual-shaft motor's rear D-shaft
#: or on the crank, the hand crank's input shaft in its bearing (generator/kit/parts/input.py).
INPUT_ONLY = {"knob": ("d-shaft", "hex"), "crank": ("hex",)}
#: ... and the parts a swap changes: each listed type gets its own file of each, ``<part>_<type>``.
SWAPPED = ("wave_generator", "spacer")


#: ... and the guide's step for it, after the others: the motor mount with the motor and the wave
#: generator comes off (the reverse of "wave generator on the motor" and "motor mount"), the wave
#: generator is pulled off the shaft, the hub screws are undone and its spacer lifted off the cup's
#: hub (the cup stays in mesh, on the output hub); another listed type's spacer goes on under the
#: same screws, its wave generator (its bearings on it) on the shaft, and the mount goes back on.
SWAP_STEP = GuideStep(110, "swap the wave generator", ("spacer", "hub_screws", "wave_generator", "bearings"),
                      ("spacer", "hub_screws", "wave_generator", "bearings"), alone=False, cut=True)


def swapped_name(part: str, kind: str) -> str:
    """The file stem of a swapped part for wave generator type `kind` (``wave_generator_two_roller``)."""
    return f"{part}_{kind.replace('-', '_')}"


def record_name(stem: str) -> str:
    """The part record a file stem belongs to: a swapped part's per-type file (``spacer_dual_disk``)
    is its part's (``spacer``); any other stem is its own."""
    for p in SWAPPED:
        if stem.startswith(p + "_") and stem[len(p) + 1:].replace("_", "-") in wave_types():
            return p
    return stem


def swapped_files(model) -> dict[str, tuple[str, object]]:
    """Every swapped part's file per listed wave generator type: stem -> (the part's record name, the
    type's model); empty with one type (its wave generator is print/wave_generator.scad alone)."""
    if len(model.gear_set.wave_types) < 2:
        return {}
    return {swapped_name(p, t): (p, m) for t, m in model.by_type().items() for p in SWAPPED}


def by_type_rows(model, rows: Callable) -> list[dict]:
    """A swapped part's or a wave generator's bearings' BOM rows: ``rows(model)`` with one type, else
    ``rows(m, t)`` of every listed type's model, the item named with its type (``wave generator
    (dual-disk)``), each pointing at that type's file (:func:`swapped_name`)."""
    if len(model.gear_set.wave_types) < 2:
        return rows(model, None)
    out = []
    for t, m in model.by_type().items():
        out += [{**r, "item": f"{r['item']} ({t})"} for r in rows(m, t)]
    return out


#: The BOM's sections, in the order it lists them: what to print, the kit's hardware to buy, the
#: tools to put it together with, and the electronics to drive the motor (optional).
SECTIONS = ("print", "buy", "tools", "electronics")


def row(kind: str, item: str, qty, spec: str, use: str, designation: str = "", section: str | None = None,
        optional: bool = False) -> dict:
    """One BOM row.

    kind         "print" or "buy" (what a maker does with it)
    designation  what to order it by: the standard's name and size (``ISO 4762 M3 x 30``); every
                 bought row has one (tests/test_bom.py)
    section      one of :data:`SECTIONS` (default: the kind's own, "print" or "buy")
    optional     the kit works without it (the electronics: the input can be turned by hand)
    """
    section = kind if section is None else section
    if kind not in ("print", "buy") or section not in SECTIONS or (kind == "print") != (section == "print"):
        raise ValueError(f"BOM row {item!r}: kind {kind!r} and section {section!r} (sections: {', '.join(SECTIONS)})")
    return {"section": section, "kind": kind, "item": item, "qty": int(qty), "designation": designation,
            "spec": spec, "use": use, "optional": bool(optional)}


def turn(deg: float) -> np.ndarray:
    """4 x 4 rotation about z by `deg` (counter-clockwise)."""
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    return m


def shift(x: float, y: float, z: float) -> np.ndarray:
    """4 x 4 translation by (x, y, z) [mm]."""
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def with_wave(model, phase_deg: float) -> np.ndarray:
    """The turn of what turns with the wave generator: the phase."""
    return turn(phase_deg)


def with_output(model, phase_deg: float) -> np.ndarray:
    """The turn of what turns with the output: -phase / ratio (the circular spline stands)."""
    return turn(-phase_deg / model.ratio)
