"""Where each generated file lives inside a gear set's output folder.

One place for the folder layout, so the bill of materials, the print summary, ``hdgear
placements`` and the Makefile name the same file.  Paths are relative to the output folder,
with ``/`` as separator.
"""

from __future__ import annotations

#: Files that show the drive assembled and deformed: for looking at, never for a slicer.
ASSEMBLED_PARTS = ("flexspline_assembled", "assembly")


def part_file(part: str, ext: str = "stl") -> str:
    """The output-folder-relative path of part ``part``'s ``.ext`` file (e.g. ``housing.stl``)."""
    return f"{part}.{ext}"


#: Folder of the bought parts' simple models (bearings, the motor) that ``hdgear scad`` writes
#: for ``hdgear placements``: for looking at and for checks, never for a slicer.
HARDWARE_DIR = "hardware"


def hardware_file(name: str, ext: str = "stl") -> str:
    """The output-folder-relative path of bought part ``name``'s model (e.g. ``hardware/bearing_608.stl``)."""
    return f"{HARDWARE_DIR}/{name}.{ext}"
