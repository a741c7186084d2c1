"""The rows of ``hdgear rate``'s table as text: one function for the command line and the report.

:func:`generator.ratings.rate.rate` computes the rows; here they get their printed form, and the
names a ``--measured`` file gives them (``ratcheting_torque``, ``bearing_life``, ...).
"""

from __future__ import annotations

#: A row's name in a --measured file is its own with spaces as underscores, but for these.
_RENAMED = {"wave_generator_bearing_L10": "bearing_life"}

#: The warning above the table: what the model is checked against, and where it misses.
#: The factors are docs/ratings.md's round-5 measurements on the three csf17_* sets (FE level 2).
CAVEAT = ("the model is checked against the thin ring and by refinement; against the Harmonic Drive CSF-17 "
          "catalogue its static skip over-predicts the ratcheting torque 15-29x and its running skip onset "
          "under-predicts it 9.5-16x (the two bracket the catalogue's), and K1 is 2.0x too stiff: read "
          "docs/ratings.md before relying on these figures")


def measured_key(row: str) -> str:
    """The name of rating `row` in a ``[measured]`` table (``"ratcheting torque"`` -> ``ratcheting_torque``)."""
    key = row.replace(" ", "_")
    return _RENAMED.get(key, key)


def attach_measured(rating: dict, measured: dict) -> list[str]:
    """Put each ``measured`` figure on its row (``row["measured"]``, None where none); return the
    names in ``measured`` that are no row (the caller says which are allowed)."""
    keys = {row["row"]: measured_key(row["row"]) for row in rating["rows"]}
    for row in rating["rows"]:
        row["measured"] = measured.get(keys[row["row"]])
    return sorted(set(measured) - set(keys.values()))


def table_rows(rating: dict) -> list[dict]:
    """The rows as text: ``{"row", "value", "unit", "measured", "limit"}`` (4 significant digits; "-"
    for no value, "" for no measured figure)."""
    return [{"row": x["row"], "value": "-" if x["value"] is None else f"{x['value']:.4g}", "unit": x["unit"],
             "measured": "" if x.get("measured") is None else f"{x['measured']:.4g}", "limit": x["limit"]}
            for x in rating["rows"]]


def markdown_table(rating: dict) -> str:
    """The rows as a Markdown table (rating, value, unit, set by): the README's demo table
    (scripts/readme_tables.py) and the report's, from :func:`table_rows`."""
    lines = ["| rating | value | unit | set by |", "| :--- | ---: | :--- | :--- |"]
    lines += [f"| {x['row']} | {x['value']} | {x['unit']} | {x['limit'].replace('|', chr(92) + '|')} |"
              for x in table_rows(rating)]
    return "\n".join(lines)
