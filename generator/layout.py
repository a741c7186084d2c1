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
