"""Will the flexspline survive? Peak bending strain of the wall from the change of curvature.

The wave generator bends the neutral curve from the circle (curvature 1/r_m) to the
deformed curve (curvature kappa(theta)); the wall's outer and inner fibres, t/2 from the
neutral layer, see the strain

    eps(theta) = (t / 2) (kappa(theta) - 1 / r_m)                      [-]

every half turn of the wave generator (twice per revolution, a fully reversed cycle
between the major and the minor axis). kappa is the curvature of the polar curve
Q(theta) = r_m + w(theta),

    kappa = (Q^2 + 2 Q'^2 - Q Q'') / (Q^2 + Q'^2)^(3/2),

so it needs w'' (analytic in generator.geometry.wave_generators). The roller and disk types are piecewise:
at their break points (+-beta, +-C) w'' is continuous but w''' jumps, so kappa has a kink
there; it is evaluated on both sides of every break point, where it is steepest.

This is the ring-bending strain of the tooth ring's wall only. Three things it leaves out
make a real part see more: the stress concentration at the tooth-root fillet (Kt about
1.5 to 2 for a 0.38 m fillet), the cup's coning (the wall also bends along the axis near
the diaphragm) and, for printed parts, the layer lines; hence the conservative allowables.
"""

from __future__ import annotations

import math

import numpy as np

from generator.geometry.wave_generators import wave_types

from generator.geometry.gear_set import GearSet

#: Allowable cyclic bending strain amplitude (%) of the flexspline's material, for long life
#: (10^6 cycles and more). INDICATIVE VALUES: each is a typical fatigue strength divided by a
#: typical tensile modulus from datasheets and the literature below, rounded down; printed parts
#: vary by a factor of two with the filament brand, the print orientation, temperature, infill and
#: humidity. Test your own prints before you rely on them. Fields: the allowable strain, the
#: modulus and the fatigue strength behind it (for the polymers: printed specimens, stress
#: amplitude, roughly 10^6 cycles), the sources, and a note on what else matters.
MATERIALS = {
    "steel": {
        "allowable_pct": 0.24, "modulus_gpa": 206.0, "fatigue_mpa": 500.0,
        "source": ("40CrNiMoA / AISI 4340 quenched and tempered (the usual flexspline steel), smooth "
                   "specimens: rotating-bending fatigue limit ~480-550 MPa (about half the ~1000-1100 MPa "
                   "tensile strength), E 206 GPa; e.g. ASM Handbook vol. 1, MatWeb 'AISI 4340, oil quenched "
                   "and tempered'"),
        "note": "harmonic-drive makers keep the nominal strain well below this because of the tooth roots",
        # S-N: Shigley's line from 0.9 S_ut at 10^3 cycles to S_e = 0.5 S_ut at 10^6: k = 3 / log10(1.8)
        "sn_exponent": 3 / math.log10(1.8), "endurance_limit": True,
        "sn_source": "Shigley's Mechanical Engineering Design (Budynas & Nisbett), 6-8: the S-N line from 0.9 S_ut "
                     "at 10^3 cycles to the endurance limit at 10^6, flat beyond",
    },
    "PETG": {
        "allowable_pct": 0.5, "modulus_gpa": 2.0, "fatigue_mpa": 10.0,
        "source": ("PETG copolyester, E ~2.0 GPa (e.g. Eastman Eastar 6763 datasheet; printed XY specimens "
                   "1.9-2.2 GPa); printed PETG S-N data fall to roughly 10-15 MPa amplitude by 10^6 cycles "
                   "(e.g. Polymers 16 (2024) 1868, doi:10.3390/polym16131868; reviews: Appl. Sci. 13 (2023) "
                   "904, doi:10.3390/app13020904; Shanmugam et al., Int. J. Fatigue 143 (2021) 106007)"),
        "note": "tough (yields before it breaks), Tg ~80 C, little creep at room temperature: a good flexspline",
        "sn_exponent": 10.0, "endurance_limit": False,
        "sn_source": "Basquin exponent b = -0.1 (k = 1/|b| = 10), typical of printed-polymer S-N curves in the "
                     "reviews cited above (b from about -0.07 to -0.13); no endurance limit",
    },
    "nylon": {
        "allowable_pct": 1.0, "modulus_gpa": 1.5, "fatigue_mpa": 15.0,
        "source": ("printed PA6 / PA12, moisture-conditioned: E ~0.6-1.8 GPa depending on grade and humidity, "
                   "fatigue ~15-20 MPa at 10^6 cycles (filament datasheets; the reviews cited for PETG)"),
        "note": "the best fatigue life of the common filaments, but it absorbs water and swells (fits change)",
        "sn_exponent": 10.0, "endurance_limit": False,
        "sn_source": "Basquin exponent b = -0.1 (k = 1/|b| = 10), typical of printed-polymer S-N curves in the "
                     "reviews cited above (b from about -0.07 to -0.13); no endurance limit",
    },
    "PLA": {
        "allowable_pct": 0.3, "modulus_gpa": 3.3, "fatigue_mpa": 10.0,
        "source": ("PLA, E ~3.0-3.6 GPa (e.g. NatureWorks Ingeo 4043D datasheet); printed PLA fatigue "
                   "~10-20 MPa amplitude at 10^6 cycles, strongly orientation dependent (Ezeh & Susmel, "
                   "Procedia Struct. Integrity 9 (2018) 29-36; Jerez-Mesa et al., Procedia Manuf. 13 (2017) "
                   "872-879; Afrose et al., Prog. Addit. Manuf. 1 (2016) 21-28)"),
        "note": ("brittle (2-6 % elongation at break printed) and notch sensitive, and it creeps at room "
                 "temperature (Tg ~55-60 C): a flexspline held deformed takes a permanent set. Not for the "
                 "flexspline; fine for the circular spline and the other rigid parts"),
        "sn_exponent": 10.0, "endurance_limit": False,
        "sn_source": "Basquin exponent b = -0.1 (k = 1/|b| = 10), typical of printed-polymer S-N curves in the "
                     "reviews cited above (b from about -0.07 to -0.13); no endurance limit",
    },
    "TPU": {
        "allowable_pct": 5.0, "modulus_gpa": 0.026, "fatigue_mpa": 1.3,
        "source": ("TPU 95A: E ~26 MPa, elongation at break > 500 % (e.g. Ultimaker TPU 95A datasheet); an "
                   "elastomer's fatigue is governed by strain, and several percent survive 10^6 cycles"),
        "note": "survives any deformation here, but soft teeth deflect under load: a demonstrator, not a drive",
        "sn_exponent": 10.0, "endurance_limit": False,
        "sn_source": "Basquin exponent b = -0.1 (k = 1/|b| = 10), typical of printed-polymer S-N curves in the "
                     "reviews cited above (b from about -0.07 to -0.13); no endurance limit",
    },
}


#: Torsional buckling of a thin cylinder of moderate length (Donnell 1933, NACA Report 479;
#: Timoshenko & Gere, Theory of Elastic Stability, 2nd ed., 11.12; NASA SP-8007 eq. 11 with the
#: correlation factor gamma = 1, i.e. the theoretical value): tau_cr = 0.747 E (t/r)^(5/4) (r/L)^(1/2).
DONNELL = 0.747
#: NASA SP-8007 (1968, rev. 1972), section 4.2.2: the correlation (knock-down) factor for thin
#: cylinders in torsion, gamma = 0.67, the lower bound of the tests; the same for every design.
TORSION_GAMMA = 0.67


def torsional_buckling(modulus_mpa: float, wall: float, radius: float, length: float) -> float:
    """Torsional buckling torque of a thin cylinder [N mm]: T_b = 2 pi r^2 t tau_cr,
    tau_cr = gamma 0.747 E (t/r)^(5/4) (r/L)^(1/2) (Donnell; NASA SP-8007's gamma = 0.67).

    E [MPa], wall t, mid-radius r and length L [mm]. The cup's (``hdgear rate``'s buckling row) and the
    most a drive on that cup passes on to the kit's torque arm (generator/kit/parts/measuring.py)."""
    tau = TORSION_GAMMA * DONNELL * modulus_mpa * (wall / radius) ** 1.25 * (radius / length) ** 0.5
    return 2 * math.pi * radius * radius * wall * tau


def bending_strain(gs: GearSet, kind: str | None = None, samples: int = 4096):
    """theta [rad] and eps(theta) [-] over a period, with every break point included."""
    curve = gs.curve(kind)
    base = np.linspace(0.0, math.pi, samples, endpoint=False)
    breaks = curve.wave.all_breaks()
    # Both sides of each break: w'' is continuous there, but kappa has a kink; sample it where it is steepest.
    theta = np.unique(np.concatenate([base, breaks[breaks < math.pi], np.clip(breaks - 1e-9, 0, None)]))
    eps = 0.5 * gs.wall_thickness * (curve.curvature(theta) - 1.0 / curve.r_m)
    return theta, eps


def strain_summary(gs: GearSet, kind: str | None = None) -> dict:
    """Peak |eps| and where, compared with the flexspline material's allowable cyclic strain."""
    theta, eps = bending_strain(gs, kind)
    i = int(np.argmax(np.abs(eps)))
    mat = gs["flexspline.material"]
    allow = MATERIALS[mat]["allowable_pct"]
    peak = 100.0 * abs(float(eps[i]))
    return {"wave_generator": kind or gs["wave_generator.type"], "peak_strain_pct": peak,
            "peak_theta_deg": math.degrees(float(theta[i])), "max_tension_pct": 100.0 * float(eps.max()),
            "max_compression_pct": 100.0 * float(eps.min()), "material": mat, "allowable_pct": allow,
            "source": MATERIALS[mat]["source"], "ok": peak <= allow}


def strain_table(gs: GearSet, kinds=None) -> list[dict]:
    """Peak bending strain of every wave generator type (the gear set's w0 and angles), and the
    margin (allowable / peak) for every material in MATERIALS."""
    rows = []
    for k in kinds or wave_types():
        s = strain_summary(gs, k)
        s["margins"] = {m: v["allowable_pct"] / s["peak_strain_pct"] for m, v in MATERIALS.items()}
        rows.append(s)
    return rows
