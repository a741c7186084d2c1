"""The stress in the tooth ring at a torque, on the finite elements of generator/ratings/fe.py.

The same mesh, elements, supports and tooth loads as :func:`generator.ratings.rate.mechanics`
(the tooth forces from its contact solution, :func:`generator.ratings.rate.tooth_forces`), summed
into one load case: every loaded tooth's force F_j on its loaded flank (rate.flank_nodes, rate.flank_force:
tangential 1, radial tan alpha_j inwards) and on its mirror at theta + pi, the cup's shear flow that reacts their torque, and the wave
generator's deformation (its supports pushed out to w(theta), as the preload). The analysis is
linear about the circle (docs/ratings.md), so the picture is the linear superposition of the two.

Per triangle the von Mises stress of plane stress, sigma_vm = sqrt(sx^2 - sx sy + sy^2 + 3 txy^2),
from the quadratic displacement's strain at the element's quadrature points (their mean).
tests/test_report_ratings.py checks it on a plain ring under two opposite radial forces against
the thin ring's hoop stress (Roark, ring case 1: M = F R (1/pi - 1/2) and N = F/2 at 90 deg).
"""

from __future__ import annotations

import math

import numpy as np

from generator.analysis.strain import MATERIALS
from generator.ratings import rate as R
from generator.ratings.fe import RATING_LEVEL, ring_mesh, ring_model


def von_mises(model, u: np.ndarray) -> np.ndarray:
    """Plane-stress von Mises stress [MPa] per triangle of `model` (fe.RingModel) for displacement `u` [mm]
    (the mean over each element's quadrature points)."""
    E, nu = model.E, model.nu
    lam = E * nu / (1 - nu * nu)          # plane stress
    mu = E / (2 * (1 + nu))
    g = model.basis.interpolate(u).grad   # (2 components, 2 derivatives, elements, points)
    exx, eyy = g[0, 0], g[1, 1]
    exy = 0.5 * (g[0, 1] + g[1, 0])
    sx = (lam + 2 * mu) * exx + lam * eyy
    sy = lam * exx + (lam + 2 * mu) * eyy
    txy = 2 * mu * exy
    vm = np.sqrt(sx * sx - sx * sy + sy * sy + 3 * txy * txy)
    return vm.mean(axis=1)


def tooth_ring_stress(design, torque_nmm: float, level: int = RATING_LEVEL, mc=None) -> dict:
    """The tooth ring's von Mises stress at an output torque [N mm], with the wave generator's deformation.

    Returns ``{"points": (2, n) [mm], "triangles": (3, m), "von_mises": (m,) [MPa], "max_mpa",
    "max_at": (x, y), "torque_n_m", "teeth_loaded", "deformation_only_max_mpa"}``. ``mc``: the
    design's :class:`generator.ratings.rate.Mechanics` at `level`, when it is at hand already.
    """
    gs = design.gs
    mc = mc or R.mechanics(design, level)
    mat = gs["flexspline.material"]
    E = MATERIALS[mat]["modulus_gpa"] * 1e3
    prof, curve = gs.profile, design.curve
    t, r_in, r_f, m, z1 = gs.wall_thickness, mc.r_in, prof.root_radius, gs.module, gs.z1
    h = t / level
    mesh = ring_mesh(r_in, r_f - 1e-3 * t, R.ring_outline(prof, z1), h, min(h, 0.9 * m / level))
    model = ring_model(mesh, r_in, mc.r_m, mc.width, E, R.POISSON[mat], R.wave_supports(gs, curve))
    F = R.tooth_forces(mc, R.slide_for(mc, torque_nmm)) if torque_nmm > 0 else np.zeros(len(mc.gap))
    # the loaded flanks' vertices near the pitch circle and the CS's push on them, as rate.mechanics loads them
    loaded_nodes = R.flank_nodes(mesh, mc.r_p, m, z1)
    f = np.zeros(model.ndofs)
    for Fj, a0, ta in zip(F, mc.theta, mc.tan_alpha):
        if Fj <= 0:
            continue
        for a in (a0, a0 + math.pi):
            f += model.point_force(loaded_nodes(a), Fj * R.flank_force(a, ta))
    px, py = mesh.p
    ix, iy = model.vertex_dofs(np.arange(mesh.p.shape[1]))
    T = float(np.sum(px * f[iy] - py * f[ix])) * mc.width
    f += model.shear_flow(T)
    wave = model.support_offset_load(lambda a: curve.wave.w(np.mod(a, 2 * math.pi)) - (r_in - model.r_in))
    u_w = model.solve(wave)
    vm = von_mises(model, model.solve(f) + u_w)
    vm_w = von_mises(model, u_w)
    k = int(np.argmax(vm))
    cen = mesh.p[:, mesh.t].mean(axis=1)
    return {"points": mesh.p, "triangles": mesh.t, "von_mises": vm, "max_mpa": float(vm[k]),
            "max_at": (float(cen[0, k]), float(cen[1, k])), "torque_n_m": torque_nmm / 1e3,
            "teeth_loaded": int(np.sum(F > 0)), "deformation_only_max_mpa": float(vm_w.max())}
