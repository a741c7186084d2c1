"""One-page meshing report of a gear set: Markdown plus figures, and the same page as HTML.

The page is built as a list of blocks (heading, paragraph, table, image, list) and
rendered twice, to Markdown and to a small self-contained HTML file, so no Markdown
package is needed. The folder is written all or nothing (generator.foundation.fileio.OutputFolder).
"""

from __future__ import annotations

import html
import math
import re
import sys
from pathlib import Path

from generator.foundation.fileio import OutputFolder
from generator import design as GD
from generator.analysis import meshing as M
from generator.analysis.strain import MATERIALS, strain_table
from generator.design.profile_pairs import compare_pairs
from generator.analysis.compare import compare_methods
from generator.outputs.mesh_plot import backlash_distribution_plot, mesh_picture
from generator.analysis.perimeters import perimeter_table
from generator.outputs.compare_plot import plot_deviations
from generator.outputs.rating_plot import stress_plot, torque_twist_plot
from generator.design.gear_design import design_of
from generator.kit.build import build_model
from generator.kit.output_load import output_capacity
from generator.kit.parts import part
from generator.ratings import rate as RT
from generator.ratings.arm import arm_line, kit_arm
from generator.ratings.fe import CHECK_LEVEL
from generator.ratings.stress import tooth_ring_stress
from generator.ratings.table import CAVEAT, table_rows


# --------------------------------------------------------------------------------------
# Blocks -> Markdown / HTML
# --------------------------------------------------------------------------------------
def _cell(c) -> str:
    """A table cell for Markdown: pipes escaped."""
    return str(c).replace("|", "\\|")


def _md(blocks) -> str:
    out = []
    for b in blocks:
        kind = b[0]
        if kind in ("h1", "h2", "h3"):
            out.append("#" * int(kind[1]) + " " + b[1])
        elif kind == "p":
            out.append(b[1])
        elif kind == "ul":
            out.append("\n".join(f"- {x}" for x in b[1]))
        elif kind == "img":
            out.append(f"![{b[2]}]({b[1]})")
        elif kind == "table":
            head, rows, align = b[1], b[2], b[3] if len(b) > 3 else None
            align = align or ["l"] + ["r"] * (len(head) - 1)
            sep = ["---:" if a == "r" else ":---" for a in align]
            lines = ["| " + " | ".join(_cell(h) for h in head) + " |", "| " + " | ".join(sep) + " |"]
            lines += ["| " + " | ".join(_cell(c) for c in r) + " |" for r in rows]
            out.append("\n".join(lines))
    return "\n\n".join(out) + "\n"


def _inline(text: str) -> str:
    t = html.escape(text, quote=False)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    t = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", t)
    t = re.sub(r"(?<![*\w])\*([^*]+)\*(?!\w)", r"<em>\1</em>", t)
    return t


CSS = """body{font-family:system-ui,-apple-system,Segoe UI,sans-serif;max-width:1100px;margin:2em auto;
padding:0 1em;color:#222;line-height:1.45}table{border-collapse:collapse;margin:.6em 0 1.2em}
th,td{border:1px solid #ccc;padding:.25em .6em}th{background:#f0f3f7}td.r{text-align:right}
img{max-width:100%;border:1px solid #ddd;margin:.4em 0}code{background:#f4f4f4;padding:0 .2em}
h1{border-bottom:2px solid #1f4e79}h2{color:#1f4e79;margin-top:1.6em}"""


def _html(blocks, title: str) -> str:
    out = [f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
           f"<style>{CSS}</style></head><body>"]
    for b in blocks:
        kind = b[0]
        if kind in ("h1", "h2", "h3"):
            out.append(f"<{kind}>{_inline(b[1])}</{kind}>")
        elif kind == "p":
            out.append(f"<p>{_inline(b[1])}</p>")
        elif kind == "ul":
            out.append("<ul>" + "".join(f"<li>{_inline(x)}</li>" for x in b[1]) + "</ul>")
        elif kind == "img":
            out.append(f"<p><img src=\"{html.escape(b[1])}\" alt=\"{html.escape(b[2])}\"></p>")
        elif kind == "table":
            head, rows, align = b[1], b[2], b[3] if len(b) > 3 else None
            align = align or ["l"] + ["r"] * (len(head) - 1)
            t = ["<table><thead><tr>" + "".join(f"<th>{_inline(h)}</th>" for h in head) + "</tr></thead><tbody>"]
            for r in rows:
                t.append("<tr>" + "".join(f"<td class=\"{a}\">{_inline(str(c))}</td>" for c, a in zip(r, align))
                         + "</tr>")
            t.append("</tbody></table>")
            out.append("".join(t))
    out.append("</body></html>\n")
    return "\n".join(out)


# --------------------------------------------------------------------------------------
# The report
# --------------------------------------------------------------------------------------
def _f(v, nd=4, unit=""):
    if v is None:
        return "\u2013"
    if isinstance(v, float) and not math.isfinite(v):
        return "\u2013"
    return f"{v:.{nd}f}{unit}"


def _um(v_mm, nd=1):
    return "\u2013" if v_mm is None else f"{v_mm * 1e3:.{nd}f}"


def _output_stage_blocks(model) -> list:
    """The output stage's allowed axial force and tilting moment (generator.kit.output_load; the formulas
    in docs/printing.md, "What the output carries")."""
    hk = model.housing
    c = output_capacity(model, part("housing").material(model))
    b = hk.bearing
    rated = c["c0_kn"] is not None
    out = [("h2", "Output stage: allowed axial force and tilting moment"),
           ("p", (f"Two {b.describe()} bearings either side of the housing's {hk.shoulder:g} mm shoulder, centres "
                 f"L = {c['spacing_mm']:g} mm apart; a pull on the output is held by the upper bearing on the "
                 f"shoulder, a push by the lower one. Static limits, the smaller governs: the bearings' catalogue "
                 f"rating (C0 = {c['c0_kn']:g} kN, F_a = 0.25 C0, M = C0 L / s0 with s0 = {c['s0']:g}) and"
                 if rated else
                 f"Two {b.describe()} bearings either side of the housing's {hk.shoulder:g} mm shoulder, centres "
                 f"L = {c['spacing_mm']:g} mm apart. The {b.name} has no sourced C0 in the catalogue, so the only "
                 f"limits are") + " " +
                 f"the printed seats' at {c['material']}'s fatigue strength σ = {c['sigma_mpa']:g} MPa: "
                 f"F_a = σ min(shoulder {c['shoulder_area_mm2']:.1f} mm², spacers {c['spacer_area_mm2']:.1f} mm²), "
                 f"M = σ j B L (journal j = {hk.journal:g} mm, B = {b.width:g} mm). Formulas: docs/printing.md, "
                 f"\"What the output carries\"."),
           ("table", ["load", "bearings", "printed seats", "web", "allowed", "governed by"], [
               ["axial force [N]", f"{c['bearing_axial_n']:.0f}" if rated else "–", f"{c['seat_axial_n']:.0f}",
                f"{c['web_axial_n']:.0f}", f"**{c['axial_n']:.0f}**", c["governs_axial"]],
               ["tilting moment [N m]", f"{c['bearing_moment_nm']:.1f}" if rated else "–",
                f"{c['seat_moment_nm']:.1f}", f"{c['web_moment_nm']:.1f}", f"**{c['moment_nm']:.1f}**",
                c["governs_moment"]]],
            ["l", "r", "r", "r", "r", "l"]),
           ("p", f"The web: the housing's {c['web_mm'][2]:g} mm base as an annular plate (E = {c['modulus_mpa']:g} MPa) "
                 f"guided at the bearings' boss (r = {c['web_mm'][0]:.1f} mm) and clamped at the mounting screws "
                 f"(r = {c['web_mm'][1]:.1f} mm); its limit is the force that lifts the output by the wave "
                 f"generator's {c['run_gap_mm']:g} mm running gap or bends it to σ. At the allowed "
                 f"{c['axial_n']:.0f} N it deflects {c['web_deflection_mm']:.3f} mm at {c['web_stress_mpa']:.1f} MPa. "
                 f"Under a tilting moment (the boss tilting as a rigid disc) its stiffness is "
                 f"{c['web_tilt_stiffness_nm_per_mrad']:.2f} N m/mrad: {c['web_tilt_mrad']:.2f} mrad at the allowed "
                 f"{c['moment_nm']:.1f} N m; its limit is the moment that bends it to σ."),
           ("p", f"Load bolts: {hk.load_bolts[0]} x {hk.load_screw} heat-set inserts on {hk.load_bolts[2]:g} mm in "
                 f"blind holes {hk.load_depth:g} mm deep: a load screw may reach at most {hk.load_screw_max:g} mm into "
                 f"the hub. Mounting: {hk.mount_holes[0]} x {hk.mount_screw} through the housing's flange on a "
                 f"{hk.mount_square:g} mm square.")]
    return out


def write_report(gs, out_dir, phases: int = 72, figure_format: str = "png", force: bool = False,
                 notify=None, ratings: bool = True) -> dict:
    """Write ``report.md``, ``report.html`` and the figures to ``out_dir``; return what was found.

    Figures: ``mesh.<fmt>`` (long-axis region), ``backlash_distribution.<fmt>`` (five
    wave generators), ``placement_deviation.png`` (the placement methods); with ``ratings``
    (``hdgear rate``'s table, its finite elements: a few seconds), ``torque_twist.<fmt>`` and
    ``tooth_ring_stress.<fmt>`` (the von Mises stress at the rated torque).

    The folder is an :class:`~generator.foundation.fileio.OutputFolder`, written all or nothing: a run
    that fails (the gears do not mesh, a full disk) leaves it as it was, and a folder it
    created is removed again. A report file edited by hand is kept, with a notice to
    ``notify`` (default: stderr); ``force`` regenerates it and keeps the edit as a backup.

    Returns JSON data ``{"files": [...], "x2": {...}, "sweep": {...sans per_phase},
    "wave_generators": [rows], "most_uniform": {...}, "perimeters": {...},
    "strain": [peak bending strain per wave generator], "placement": {...}, "warnings": [...]}``.
    """
    fmt = figure_format.lower().lstrip(".")
    names = ["report.md", "report.html", f"mesh.{fmt}", f"backlash_distribution.{fmt}", "placement_deviation.png"]
    if ratings:
        names += [f"torque_twist.{fmt}", f"tooth_ring_stress.{fmt}"]
    with OutputFolder(out_dir, owner="report", force=force) as folder:
        folder.check(names)  # refuse a folder in the way now, not after a minute of sweeps
        result = _build_report(gs, folder, phases, fmt, ratings)
        folder.commit()
    if notify is None:
        notify = lambda text: print(f"hdgear: notice: {text}", file=sys.stderr)  # noqa: E731
    for text in folder.notices:
        notify(text)
    result["out_dir"] = str(out_dir)
    return result


def _ratcheting_margins(gs, rating: dict) -> list[dict]:
    """The ratcheting torque over the rated torque for each listed wave generator type (``[kit]
    wave_generators``; else the configured one, from `rating`). The other types at hdgear check's
    coarser FE level (generator.ratings.fe.CHECK_LEVEL; +1.3 to +9.9 % from the rating level, docs/ratings.md round 5)."""
    v = {r["row"]: r["value"] for r in rating["rows"]}
    out = [{"type": gs["wave_generator.type"], "ratcheting_n_m": v["ratcheting torque"],
            "rated_n_m": v["rated torque"], "level": "rating"}]
    for kind in gs.wave_types:
        if kind == gs["wave_generator.type"]:
            continue
        d = design_of(gs.variant(kind)).check()
        mc = RT.mechanics(d, CHECK_LEVEL)
        out.append({"type": kind, "ratcheting_n_m": RT.ratcheting_torque(mc) / 1e3,
                    "rated_n_m": RT.rated_torque(mc, d, rating["life_h"], rating["speed_rpm"]) / 1e3,
                    "level": f"check ({CHECK_LEVEL})"})
    for r in out:
        r["margin"] = r["ratcheting_n_m"] / r["rated_n_m"] if r["rated_n_m"] > 0 else None
    return out


def _ratings_blocks(gs, folder: OutputFolder, fmt: str, files: list) -> tuple[list, dict]:
    """The report's "What the drive carries": hdgear rate's table (the same rows, generator.ratings.table),
    the torque-twist curve, the tooth ring's stress at the rated torque, the ratcheting margin per type."""
    design = design_of(gs).check()
    rating = RT.rate(design)
    B: list = [("h2", "What the drive carries (`hdgear rate`)")]
    B.append(("p", f"{CAVEAT[0].upper()}{CAVEAT[1:]}. Defaults of `hdgear rate`: {rating['life_h']:g} h at "
                   f"{rating['speed_rpm']:g} rpm input; the stress and bearing rows at the rated torque."))
    B.append(("table", ["rating", "value", "unit", "set by"],
              [[x["row"], x["value"], x["unit"], x["limit"]] for x in table_rows(rating)], ["l", "r", "l", "l"]))
    t_rated = next(x["value"] for x in rating["rows"] if x["row"] == "rated torque") * 1e3
    t_ratchet = next(x["value"] for x in rating["rows"] if x["row"] == "ratcheting torque") * 1e3
    lines = [rating["lowest_line"]]
    # the printed kit's torque arm (docs/printing.md, "Measure your drive"); None where the kit does not build
    arm = kit_arm(gs, rating) if gs.printed and gs["kit.measuring"] else None
    if arm:
        lines.append(arm_line(arm))
    B.append(("ul", lines))
    tt = f"torque_twist.{fmt}"
    with folder.staging_path(tt) as path:
        torque_twist_plot(rating, path)
    files.append(tt)
    B.append(("p", "The torque-twist curve at the output from the first tooth contact (the free play left out), "
                   "with the catalogue's three straight segments K1, K2, K3 between T1 and T2 (1/5 and 3/5 of the "
                   "rated torque)."))
    B.append(("img", tt, "torque-twist curve"))
    field = tooth_ring_stress(design, t_rated if t_rated > 0 else 0.25 * t_ratchet)
    st = f"tooth_ring_stress.{fmt}"
    with folder.staging_path(st) as path:
        stress_plot(field, path)
    files.append(st)
    B.append(("p", f"The tooth ring's von Mises stress at {field['torque_n_m']:.3g} N m "
                   f"({'the rated torque' if t_rated > 0 else 'a quarter of the ratcheting torque: no rated torque'}), "
                   f"{field['teeth_loaded']} teeth loaded per lobe, with the wave generator's deformation: the "
                   f"finite elements of `generator/ratings/fe.py` (plane stress, the face width as thickness), "
                   f"{field['triangles'].shape[1]} triangles. Largest {field['max_mpa']:.3g} MPa at "
                   f"({field['max_at'][0]:.1f}, {field['max_at'][1]:.1f}) mm; the deformation alone "
                   f"{field['deformation_only_max_mpa']:.3g} MPa."))
    B.append(("img", st, "tooth ring stress"))
    margins = _ratcheting_margins(gs, rating)
    B.append(("p", "The ratcheting margin: the torque at which the teeth skip over the rated torque, per wave "
                   "generator type" + (" listed in `[kit] wave_generators`" if len(margins) > 1 else "") + "."))
    B.append(("table", ["wave generator", "ratcheting torque [N m]", "rated torque [N m]", "margin", "FE level"],
              [[m["type"] + (" (configured)" if m["type"] == gs["wave_generator.type"] else ""),
                f"{m['ratcheting_n_m']:.4g}", f"{m['rated_n_m']:.4g}",
                "\u2013" if m["margin"] is None else f"{m['margin']:.3g}", m["level"]] for m in margins],
              ["l", "r", "r", "r", "l"]))
    return B, {"rows": rating["rows"], "lowest_line": rating["lowest_line"], "torque_twist": rating["torque_twist"],
               "stress": {k: field[k] for k in ("max_mpa", "max_at", "torque_n_m", "teeth_loaded",
                                                 "deformation_only_max_mpa")},
               "ratcheting_margins": margins, "torque_arm": arm}


def _build_report(gs, folder: OutputFolder, phases: int, fmt: str, ratings: bool = True) -> dict:
    """The report's content, staged into `folder` (figures first, then the two pages)."""
    warnings: list[str] = []
    files: list[str] = []
    cs = GD.circular_spline(gs)
    conj = not isinstance(cs, M.InternalGear)   # a ring conjugate to the flexspline tooth's motion
    ps = gs["circular_spline.profile_shift"]
    auto = GD.auto_profile_shift(gs) if isinstance(ps, str) and not conj else None
    # For an explicit x2, the radial-clearance rule's x2 for comparison (auto reports it itself).
    sw_radial = (M.sweep(gs, phases, cs=M.make_circular_spline(gs, gs.radial_clearance_shift))
                 if auto is None and not conj else None)
    pairs = compare_pairs(gs, phases)
    cmp = M.compare_wave_generators(gs, 0.0, cs=cs)
    rows = cmp["rows"]
    # Each wave generator against this circular spline over a revolution (the configured one's is `sw`).
    rev = {r["wave_generator"]: M.sweep(gs, phases, cs=cs, kind=r["wave_generator"]) for r in rows}
    sw = rev[gs["wave_generator.type"]]

    st = cmp["states"].get(gs["wave_generator.type"]) or M.mesh_state(gs, 0.0, cs=cs)
    mesh_png = Path(f"mesh.{fmt}")
    with folder.staging_path(mesh_png.name) as path:
        mesh_picture(gs, path, 0.0, state=st)
    files.append(mesh_png.name)
    dist_png = Path(f"backlash_distribution.{fmt}")
    with folder.staging_path(dist_png.name) as path:
        backlash_distribution_plot(gs, path, cmp=cmp)
    files.append(dist_png.name)

    perim = perimeter_table(gs)
    placement = compare_methods(gs)
    with folder.staging_path("placement_deviation.png") as path:
        plot_deviations(placement, path)
    files.append("placement_deviation.png")

    f, g = gs.values["flexspline"], gs.values["wave_generator"]
    t = gs.tooth
    B: list = [("h1", f"Meshing report: gear set `{gs.name}`")]
    B.append(("p", f"Harmonic drive in its assembled state: {g['type']} wave generator, circular spline fixed, "
                   f"ratio {gs.ratio:g}:1 (the flexspline turns against the wave generator). "
                   f"Teeth placed by the equal-arc rule. Backlash is circumferential, along circles across the "
                   f"common tooth depth (CS tip circle to FS tip), per flank; see `docs/meshing.md`."))
    B.append(("h2", "Gear set"))
    wg = gs.wave_class.label(g)
    x2_txt = ("\u2013 (conjugate)" if conj else f"{cs.profile_shift:.5f}" + (" (auto)" if auto else " (given)"))
    fs_kind = f"{f['pressure_angle']:g}°" if f["profile"] == "involute" else f["profile"]
    cs_kind = f"conjugate to the {f['profile']} teeth" if conj else f"{cs.pressure_angle:g}°"
    cs_pitch = 0.5 * cs.mod * cs.teeth
    cs_fit = (f"{cs.clearance:g} / {gs['circular_spline.backlash']:g}" if conj
              else f"{cs.clearance_mm:g} / {cs.backlash:g}")
    B.append(("table", ["", "flexspline", "circular spline"], [
        ["teeth", gs.z1, gs.z2],
        ["module / pressure angle or profile", f"{gs.module:g} mm / {fs_kind}", f"{cs.mod:g} mm / {cs_kind}"],
        ["profile shift", f"{f['profile_shift']:g}", x2_txt],
        ["pitch / tip / root radius [mm]", f"{t.pitch_radius:.4f} / {t.tip_radius:.4f} / {t.root_radius:.4f}",
         f"{cs_pitch:.4f} / {cs.tip_radius:.4f} / {cs.root_radius:.4f}"],
        ["neutral radius r_m / wall t [mm]", f"{gs.neutral_radius:g} / {gs.wall_thickness:.4f}", "\u2013"],
        ["clearance / backlash allowance [mm]", "\u2013", cs_fit],
        ["wave generator", f"{wg}, w0 = {gs.max_deformation:g} mm", "\u2013"],
    ], ["l", "r", "r"]))

    B.append(("h2", "Circular spline profile shift and interference"))
    xr = gs.radial_clearance_shift
    if conj:
        B.append(("p", f"The circular spline's spaces are conjugate to the {f['profile']} teeth's motion on the "
                       f"{g['type']} wave generator (the envelope of the tooth over a revolution, "
                       f"`docs/tooth-profiles.md`), widened by min_backlash plus the emitted geometry's loss, "
                       f"{cs.min_backlash * 1e3:.3f} µm ({gs['circular_spline.widening']}), and by the backlash "
                       f"allowance {gs['circular_spline.backlash']:g} mm along the pitch circle."))
    elif auto:
        B.append(("p", f"Radial-clearance rule x2 = x1 + w0/m − (z2 − z1)/2 = **{xr:.5f}**: smallest backlash over a "
                       f"revolution **{auto['min_backlash_radial_mm'] * 1e3:.2f} µm** "
                       f"({'interference' if auto['min_backlash_radial_mm'] < 0 else 'clear'}). "
                       f"The automatic rule raises x2 by {auto['raised']:.5f} to **{auto['x2']:.5f}**, where the "
                       f"smallest backlash is {auto['min_backlash_mm'] * 1e3:.3f} µm "
                       f"(target `circular_spline.min_backlash` = {auto['target_mm'] * 1e3:g} µm)."))
    else:
        rb = sw_radial["min_backlash_mm"]
        B.append(("p", f"x2 = {cs.profile_shift:.5f} is given. For comparison the radial-clearance rule gives "
                       f"x2 = {xr:.5f} (smallest backlash {_um(rb, 2)} µm over a revolution)."))
    if sw["engaged_max"] == 0:
        raise M.MeshingError(f"circular_spline.profile_shift: with {M.cs_text(cs, 4)} no flexspline tooth reaches "
                             "the circular spline's teeth at any phase (the gears do not mesh); use \"auto\"")
    verdict = "**interference**" if sw["interference"] else "no interference"
    B.append(("p", f"Sweep of {sw['phases']} wave generator phases: {verdict}; smallest backlash "
                   f"**{_um(sw['min_backlash_mm'], 3)} µm** at φ = {sw['min_phase_deg']:g}°, tooth {sw['min_tooth']} "
                   f"(θ = {sw['min_theta_deg']:.2f}°, {sw['min_theta_from_major_deg']:+.2f}° from the major axis, {sw['min_side']} flank, r = {_f(sw['min_radius_mm'], 3)} mm"
                   f"; FS tip radius on the major axis {t.tip_radius + gs.max_deformation:.3f} mm); "
                   f"{sw['engaged_min']}–{sw['engaged_max']} of {gs.z1} teeth engaged; "
                   f"{sw['interfering_count']} interfering tooth-phase pairs, max. penetration "
                   f"{_um(sw['max_penetration_mm'], 2)} µm."))
    B.append(("img", mesh_png.name, "long-axis region"))
    ring = GD.ring_set_check(gs, phases) if len(gs.wave_types) > 1 else []
    if ring:
        how = (f"x2 = {cs.profile_shift:.5f}, the largest any listed type's automatic rule needs (the "
               f"{auto['decided_by']}'s)" if auto and "decided_by" in auto else
               "the union of every listed type's conjugate space" if conj else f"x2 = {cs.profile_shift:.5f} (given)")
        B.append(("h2", "One set of rings for the listed wave generators"))
        B.append(("p", f"`kit.wave_generators` lists {len(ring)} types; one flexspline ({gs['flexspline.width']:g} mm "
                       f"face width), one circular spline ({how}), housing and motor mount serve them all, and a swap "
                       f"is the wave generator, its bearings and its spacer. Each type swept over {phases} phases "
                       f"against that one ring; the strain is its own curve's."))
        B.append(("table", ["wave generator", "smallest backlash [µm]", "min_backlash [µm]", "teeth engaged",
                            "peak strain [%]", "allowable [%]", "verdict"],
                  [[r["type"] + (" (configured)" if r["type"] == g["type"] else ""), _um(r["min_backlash_mm"], 3),
                    f"{r['target_mm'] * 1e3:g}", f"{r['engaged'][0]}–{r['engaged'][1]}", f"{r['peak_strain_pct']:.4f}",
                    f"{r['allowable_pct']:g}", "OK" if r["ok"] and r["backlash_ok"] and r["strain_ok"] else
                    ("interferes" if not r["ok"] else "below min_backlash" if not r["backlash_ok"] else "overstrained")]
                   for r in ring], ["l", "r", "r", "r", "r", "r", "l"]))

    B.append(("h2", "Tooth profiles compared (the same gear set, each ring as hdgear scad builds it)"))
    B.append(("p", f"Each pair measured by the profile-generic evaluator (`generator/analysis/profile_meshing.py`) on the "
                   f"{g['type']} wave generator: at the major axis (φ = 0) and over {phases} phases. \"Near contact\":"
                   f" teeth within min_backlash + 5 µm = {(gs['circular_spline.min_backlash'] + 0.005) * 1e3:g} µm;"
                   f" \"near own\": within 5 µm of the pair's own smallest backlash at φ = 0."))
    prow = []
    for r in pairs["rows"]:
        q = r["backlash0_mm"]
        prow.append([r["pair"], r["engaged0"], r["contact0"], r["own0"], f"{r['contact_min']}–{r['contact_max']}",
                     " / ".join(_um(v, 1) for v in q), _um(r["min_backlash_mm"], 3), _um(r["max_penetration_mm"], 3)])
    B.append(("table", ["pair", "engaged at φ = 0", "near contact at φ = 0", "near own at φ = 0",
                        f"near contact over {phases} phases", "backlash at φ = 0: min / 25 / 50 / 75 % / max [µm]",
                        "smallest over a revolution [µm]", "worst interference [µm]"], prow,
              ["l", "r", "r", "r", "r", "r", "r", "r"]))
    B.append(("ul", pairs["findings"]))

    B.append(("h2", "Wave generators compared (same w0, same circular spline, φ = 0)"))
    head = ["wave generator", "engaged teeth", "engaged arc per lobe [°]", "min backlash [µm]",
            "mean backlash [µm]", "spread 0–7° [µm]", "spread zone [µm]", "λ max [°]", "teeth ≤ 10 µm per lobe",
            "min over a revolution [µm]"]
    body = []
    for r in rows:
        k = r["wave_generator"]
        st_k = cmp["states"][k]
        near = int(((st_k.backlash_min <= 0.010) & st_k.engaged).sum() // 2)
        body.append([k, r["engaged_teeth"], _f(r["engaged_arc_deg"], 1), _um(r["min_backlash_mm"], 2),
                     _um(r["mean_backlash_mm"], 1), _um(r["spread_0_7_mm"], 2), _um(r["spread_zone_mm"], 1),
                     _f(r["lambda_max_deg"], 3), near, _um(rev[k]["min_backlash_mm"], 2)])
    B.append(("table", head, body))
    best7 = cmp["most_uniform"]["near_major_axis"]
    bestz = cmp["most_uniform"]["zone"]
    by = {r["wave_generator"]: r for r in rows}
    worst7 = max(rows, key=lambda r: r["spread_0_7_mm"] if r["spread_0_7_mm"] is not None else -1)["wave_generator"]
    bad = [k for k in rev if rev[k]["interference"]]
    text = (f"Per tooth the governing backlash is the smaller of its two flanks. In the long-axis region (0–7°) "
            f"the most uniform backlash comes from the **{best7}** wave generator (spread "
            f"{_um(by[best7]['spread_0_7_mm'], 2)} µm), the least uniform from the **{worst7}** "
            f"({_um(by[worst7]['spread_0_7_mm'], 2)} µm). Over the whole engaged zone (±"
            f"{0.5 * by[best7]['engaged_arc_deg']:.0f}°, where the FS tip lies beyond the CS tip circle) the spread is "
            f"set by the large gaps away from the major axis (≈ 0.2 mm at ±45°); it is smallest for the "
            f"**{bestz}** ({_um(by[bestz]['spread_zone_mm'], 1)} µm), which says little about the working teeth.")
    text += (" The paper calls the four-roller type the most uniform and the two-roller the least: "
             + ("these numbers agree near the major axis" if best7 == "four-roller" and worst7 == "two-roller"
                else "these numbers do not reproduce that ranking near the major axis")
             + (", but not over the whole zone." if bestz != "four-roller" else "."))
    if "two-roller" in by:
        text += (" The paper also finds the two-roller relatively even over 0–7°; here it has the largest spread "
                 "there." if worst7 == "two-roller" else "")
    if bad:
        text += (f" With this circular spline (x2 chosen for the {g['type']} type) the "
                 f"{', '.join(bad)} wave generator{'s' if len(bad) > 1 else ''} would interfere at some phase: "
                 f"x2 must be resolved for the wave generator actually used.")
    B.append(("p", text))
    B.append(("img", dist_png.name, "backlash distribution"))

    strains = strain_table(gs)
    mat = gs["flexspline.material"]
    allow = MATERIALS[mat]["allowable_pct"]
    B.append(("h2", "Bending strain of the flexspline"))
    B.append(("p", f"Peak bending strain of the wall, ε = (t/2)(κ(θ) − 1/r_m) from the curvature of the neutral "
                   f"curve (t = {gs.wall_thickness:.3f} mm), against the allowable cyclic strain of "
                   f"{mat}, {allow:g} % (indicative; `generator/analysis/strain.py`)."))
    B.append(("table", ["wave generator", "peak [%]", "at θ [°]", "tension [%]", "compression [%]", f"margin ({mat})"],
              [[r["wave_generator"] + (" (configured)" if r["wave_generator"] == g["type"] else ""),
                f"{r['peak_strain_pct']:.4f}", f"{r['peak_theta_deg']:.1f}", f"{r['max_tension_pct']:.4f}",
                f"{r['max_compression_pct']:.4f}", f"{r['margins'][mat]:.1f}"] for r in strains]))
    mine = next(r for r in strains if r["wave_generator"] == g["type"])
    if not mine["ok"]:
        warnings.append(f"the flexspline's peak bending strain {mine['peak_strain_pct']:.3f} % exceeds the {mat} "
                        f"allowable {allow:g} %")

    model = build_model(gs)
    if model.housing is not None:       # a printed kit: what its output stage may carry
        B += _output_stage_blocks(model)
    rated = None
    if ratings:
        blocks, rated = _ratings_blocks(gs, folder, fmt, files)
        B += blocks

    B.append(("h2", "Neutral-curve perimeter"))
    B.append(("table", ["wave generator", "before [mm]", "after [mm]", "elongation [%]"],
              [[k, f"{v['pre_mm']:.3f}", f"{v['post_mm']:.3f}", f"{v['elongation_pct']:.4f}"]
               for k, v in perim.items()]))
    B.append(("h2", f"Placement methods ({placement['wave_generator']}), against equal-arc"))
    prow = []
    for m, d in placement["deviation"].items():
        a, s, lam = d["max_angle"], d["max_arc"], d["max_lambda"]
        prow.append([m, f"{a['abs']:.5f} (tooth {a['tooth']}, θ0 = {a['theta0_deg']:.2f}°)",
                     f"{s['abs']:.4f}", f"{lam['abs']:.5f}"])
    B.append(("table", ["method", "largest Δθ [°]", "largest Δs along the curve [mm]", "largest Δλ [°]"], prow))
    B.append(("img", "placement_deviation.png", "placement deviation"))
    if warnings:
        B.append(("h2", "Warnings"))
        B.append(("ul", warnings))

    md = _md(B)
    folder.put("report.md", md)
    files.insert(0, "report.md")
    folder.put("report.html", _html(B, f"hdgear report: {gs.name}"))
    files.insert(1, "report.html")
    return {"files": files,
            "x2": auto or ({"x2": None, "conjugate": True} if conj else {"x2": cs.profile_shift, "x2_radial": xr}),
            "profile_pairs": {k: v for k, v in pairs.items()},
            "sweep": {k: v for k, v in sw.items() if k != "per_phase"},
            "wave_generators": [dict(r, min_backlash_revolution_mm=rev[r["wave_generator"]]["min_backlash_mm"],
                                     interferes=rev[r["wave_generator"]]["interference"]) for r in rows],
            "most_uniform": cmp["most_uniform"], "perimeters": perim,
            "strain": [{k: v for k, v in r.items() if k != "source"} for r in strains],
            "placement": ({m: {k: d[k] for k in ("max_angle", "max_arc", "max_lambda")}
                           for m, d in placement["deviation"].items()}),
            "ring_set": ring, "ratings": rated, "warnings": warnings}
