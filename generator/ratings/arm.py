"""The torque arm's strength at the drive's ratcheting torque (generator/kit/parts/measuring.py).

The arm is loaded in its own plane: a force F = T / R at a load hole of radius R (a hanging
load with the output's axis level, or a luggage scale pulled square to the arm). Two sections:

* **The bar's root**, where it leaves the pad (r0 = pad / 2): in-plane bending of a rectangle of
  width w (in the plane) and thickness h, M = F (R - r0) = T (1 - r0 / R), the largest at the
  farthest hole, sigma = 6 M / (h w^2) (Euler-Bernoulli; Timoshenko & Goodier's end-loaded
  cantilever has exactly this sigma_xx away from the ends; tests/test_measuring.py checks it
  against plane-stress finite elements).
* **The bolts' holes**: the torque goes into the hub through n bolts on the circle d_b, each
  F_b = 2 T / (n d_b) (equal shares: a rigid pad), bearing on the arm's hole over d x h,
  sigma_br = F_b / (d h) (the projected-area bearing stress, e.g. Shigley ch. 8).

Both are set against PETG's tensile yield. The arm holds the ratcheting torque with a margin
(yield / stress) of at least :data:`MARGIN`: a held load creeps, and layer adhesion is weaker
than the filament (the in-plane load runs along the layers, their strong direction).
"""

from __future__ import annotations

from generator.foundation.catalogue import SCREWS
from generator.foundation.errors import HdgearError
from generator.kit.build import build_model
from generator.kit.parts.measuring import ARM_MARGIN, PETG_YIELD, measuring_dims

#: PETG_YIELD: tensile yield strength of PETG printed flat, loaded along the layers [MPa], 47 +- 2 MPa
#: (Prusament PETG technical data sheet, ISO 527-1/-2, horizontally printed specimens); the same
#: figure for PLA-printed arms is higher (about 60), so PETG's is the one taken. The kit sizes the arm
#: with it (generator/kit/parts/measuring.py arm_section); here it is checked at the drive's own torque.
#: The least margin (yield / stress) the arm should have at the ratcheting torque: the kit's ARM_MARGIN.
MARGIN = ARM_MARGIN
#: Standard gravity [m/s^2], for the hanging load in kg.
G = 9.80665


def drive_limit(rating: dict) -> tuple[float, str]:
    """The most output torque [N mm] the drive passes on to the arm, and what sets it: the lower of
    its ratcheting torque (the teeth skip) and its cup's buckling torque (the cup folds and carries
    less), from ``rate``'s rows. The arm never sees more than that, so it is checked there."""
    rows = {x["row"]: x["value"] for x in rating["rows"]}
    t, name = min((rows["ratcheting torque"], "ratcheting"), (rows["buckling torque"], "buckling"))
    return t * 1e3, name


def arm_strength(model, torque_nmm: float, limit: str = "ratcheting") -> dict:
    """The arm at an output torque [N mm] (the drive's limit, :func:`drive_limit`, named by ``limit``):
    stresses [MPa], margins, loads per hole.

    Returns ``{"torque_n_m", "limit", "bar_root_mpa", "bolt_bearing_mpa", "margin", "ok", "yield_mpa",
    "holes": [{"radius_mm", "force_n", "kg"}]}``; the margin is yield over the larger stress.
    """
    md = measuring_dims(model)
    r0 = 0.5 * md.pad
    R = max(md.load_holes) if md.load_holes else md.reach
    M = torque_nmm * (1 - r0 / R)
    bar = 6 * M / (md.thickness * md.width ** 2)
    n, _, circle = md.bolts
    Fb = 2 * torque_nmm / (n * circle)
    bearing = Fb / (SCREWS[md.screw].diameter * md.thickness)
    margin = PETG_YIELD / max(bar, bearing)
    return {"torque_n_m": torque_nmm / 1e3, "limit": limit, "bar_root_mpa": bar, "bolt_bearing_mpa": bearing, "bolt_force_n": Fb,
            "margin": margin, "ok": margin >= MARGIN, "yield_mpa": PETG_YIELD,
            "holes": [{"radius_mm": r, "force_n": torque_nmm / r, "kg": torque_nmm / r / G} for r in md.load_holes]}


def kit_arm(gs, rating: dict) -> dict | None:
    """The printed kit's torque arm of gear set `gs` at the most its drive passes on (:func:`drive_limit` of
    ``rate``'s `rating`), as :func:`arm_strength`; None where the kit does not build (the gears are rated
    all the same; `hdgear check` names the kit's field). For a kit built with kit.measuring."""
    try:
        model = build_model(gs)
    except HdgearError:
        return None
    return arm_strength(model, *drive_limit(rating))


def arm_line(a: dict) -> str:
    """``hdgear rate``'s line for a printed kit's torque arm."""
    holes = ", ".join(f"{h['kg']:.3g} kg at {h['radius_mm']:g} mm" for h in a["holes"])
    verdict = "OK" if a["ok"] else f"WEAK (below the margin {MARGIN:g}: widen the bar in torque_arm.scad)"
    return (f"torque arm at the {a['limit']} torque {a['torque_n_m']:.3g} N m: bar root {a['bar_root_mpa']:.3g} MPa, "
            f"bolt holes {a['bolt_bearing_mpa']:.3g} MPa against PETG's {a['yield_mpa']:g} MPa yield, margin "
            f"{a['margin']:.2f}: {verdict}; the drive {'ratchets' if a['limit'] == 'ratcheting' else 'buckles'} with {holes}")
