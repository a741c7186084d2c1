//////////////////////////////////////////////////////////////////////
// LibFile: flexspline.scad
//   The flexspline of a strain wave (harmonic) gear: a thin cup whose open
//   end carries external teeth.  Four parts: three are built from a
//   tooth-ring outline that the hdgear Python generator computes
//   (`generator.outline`), the fourth is a plain flange:
//   .
//   * hd_flexspline_cup(): the printable, undeformed cup (tooth ring, taper,
//     plain wall, diaphragm, hub with bore and bolt holes) as **one**
//     polyhedron, closed, manifold and outward facing, so OpenSCAD 2021.01
//     (CGAL) exports it as STL in about a second even for 4500 outline points.
//   * hd_flexspline_ring(): the tooth ring alone, one linear_extrude().
//   * hd_flexspline_loft(): the assembled (deformed) flexspline for preview:
//     the deformed tooth ring blending linearly in z (the cup's coning) into
//     the round wall at the diaphragm, again one polyhedron.
//   .
//   Why one polyhedron: with CGAL a single linear_extrude() of a 4500-point
//   polygon exports in 0.2 s, but the same extrusion unioned with a plain
//   cup takes over 11 s.  So no 3D boolean is ever used here.  Every ring of
//   the polyhedron has the outline's N points in the outline's angular
//   order (each outline point is mapped along its own ray from the axis onto
//   circles), consecutive rings are stitched with triangles, and the planar
//   faces that contain holes (the hub's top and the bottom, with the bore and
//   the bolt holes) are triangulated here by "zipping" nested convex loops by
//   polar angle, which is valid by construction.
//   .
//   Point ordering requirements for every outline passed in: a closed list
//   of [x, y] points (the first point is not repeated at the end),
//   counter-clockwise, star-shaped about the origin, i.e. its polar angle
//   strictly increases through exactly one turn.  The generator's
//   `RingOutline.outer` and `RingOutline.inner` satisfy this.
//   .
//   Vocabulary as in BOSL2's gears.scad and the other hdgear files: lengths
//   in mm, angles in degrees; `width` is the face width of the tooth ring
//   along z, `wall` thicknesses are radial, `bore` is a diameter.
//   Only OpenSCAD 2021.01 features are used; the file holds functions and
//   modules only (no top-level geometry), so it can be included anywhere.
//   It includes the private helpers of _hd_common.scad from its own folder.
// Includes:
//   include <flexspline.scad>
// FileGroup: hdgear
// FileSummary: Flexspline cup (one polyhedron), tooth ring, and deformed preview loft.
//////////////////////////////////////////////////////////////////////

include <_hd_common.scad>


// Section: Flexspline parts


// Module: hd_flexspline_cup()
// Synopsis: The printable, undeformed flexspline cup as one closed polyhedron.
// Topics: Gears, Harmonic Drive, Flexspline
// See Also: hd_flexspline_cup_vnf(), hd_flexspline_ring(), hd_flexspline_loft()
// Usage:
//   hd_flexspline_cup(outline, inner_radius, width, cup_length, cup_wall, diaphragm, hub_diameter, hub_thickness, bore, [bolt_holes=], [fn=], [taper=], [fillet=]);
// Description:
//   Makes the whole flexspline, standing on z = 0 with its open end up, as a
//   single polyhedron (no 3D boolean), so that it renders and exports fast:
//   .
//   * z in [cup_length, cup_length + width]: the tooth ring, `outline`
//     outside and the circle `inner_radius` inside.
//   * z in [cup_length - taper, cup_length]: a short radial taper from the
//     plain wall out to the teeth (each outline point is joined straight to
//     the wall circle along its own ray), so the teeth do not end in an
//     overhanging ledge.
//   * z in [0, cup_length - taper]: the plain cup wall, a tube from
//     `inner_radius` to `inner_radius + cup_wall`.
//   * z in [0, diaphragm]: the diaphragm closing the cup, optionally with a
//     quarter-round `fillet` (8 straight segments) in the inner corner
//     between wall and diaphragm.
//   * z in [0, hub_thickness]: the hub, a thicker boss of `hub_diameter`
//     rising inside the cup from the flat bottom, with the central `bore`
//     and the bolt holes through it.
//   .
//   The bottom (z = 0) is one flat face, so the part prints standing on it;
//   the underside of the teeth is the taper, self-supporting (45 degrees or
//   steeper) when `taper` is at least the tooth depth (tip radius minus
//   inner_radius + cup_wall).
//   From the top down to the start of the taper every ring of the
//   polyhedron has the outline's N points in the outline's order, each
//   outline point mapped along its own ray onto the circle (so the tooth
//   ring is exactly hd_flexspline_ring() of the outline and that circle).
//   Below, the plain walls, the fillet and the diaphragm edge are regular
//   polygons of M = min(N, 720) points, joined to the N-point rings over a
//   band of at most 0.25 mm just below the taper.  The bore, the hub edge
//   and the bolt holes have their own point counts (`fn`, or `$fn`, `$fa`,
//   `$fs` as usual when `fn` is undef; the hub edge gets at least that many
//   points, rounded up to a multiple of the number of sectors, and at least
//   as many as the bore).  All circles are inscribed polygons.
//   .
//   `bolt_holes` is undef or 0 for none, or `[count, diameter]`,
//   `[count, diameter, circle_diameter]` or
//   `[count, diameter, circle_diameter, angle]`: `count` axial through-holes
//   of `diameter` mm centred on a circle of `circle_diameter` mm (undef: the
//   middle of the hub, (bore + hub_diameter) / 2) starting at `angle` degrees
//   from +x (default 0) and spaced 360 / count apart.  The holes must lie in
//   the hub between the bore and the hub's edge and must not touch each
//   other.
//   .
//   For STL export prefer `--export-format binstl`: OpenSCAD 2021.01's ASCII
//   STL keeps only 6 significant digits.
// Arguments:
//   outline = the toothed outer boundary: closed list of N >= 12 [x, y] points [mm], counter-clockwise, star-shaped about the origin (polar angle strictly increasing), e.g. the generator's undeformed `RingOutline.outer`.
//   inner_radius = radius of the inner wall of the whole cup [mm], > 0.
//   width = face width of the tooth ring along z [mm], > 0.
//   cup_length = height of the cup below the tooth ring, from the bottom (z = 0) to the start of the teeth [mm], > taper and > hub_thickness.
//   cup_wall = radial thickness of the plain wall [mm], > 0; inner_radius + cup_wall must not exceed the smallest outline radius (the root radius; 1e-5 relative is tolerated for rounded literals).
//   diaphragm = axial thickness of the diaphragm (the cup's bottom) [mm], 0 < diaphragm < hub_thickness.
//   hub_diameter = outside diameter of the hub boss [mm], bore < hub_diameter < 2 * (inner_radius - fillet) * cos(180 / min(N, 720)).
//   hub_thickness = axial thickness of the hub from z = 0 [mm], diaphragm < hub_thickness < cup_length.
//   bore = diameter of the central through-bore [mm], >= 0 (0: a closed hub).
//   ---
//   bolt_holes = undef/0 for none, or [count (integer >= 1), diameter (mm), circle_diameter (mm, optional), angle (deg, optional)]. Default: undef
//   fn = number of segments of the bore and of each bolt hole, an integer >= 3; undef uses $fn/$fa/$fs. Default: undef
//   taper = axial length of the transition from the wall to the teeth [mm], 0 < taper < cup_length - hub_thickness. Default: 0.5
//   fillet = radius of the quarter-round fillet between the inner wall and the diaphragm [mm], 0 <= fillet < cup_length - taper - diaphragm. Default: 0
// Example(3D): A small 30 tooth flexspline from a simple trapezoidal tooth formula.
//   pts = [for (i = [0:29], p = [[-4.5, 20], [-2, 21.5], [2, 21.5], [4.5, 20], [6, 20]])
//              let(a = i * 12 + p[0]) p[1] * [cos(a), sin(a)]];
//   hd_flexspline_cup(pts, inner_radius = 19, width = 6, cup_length = 20, cup_wall = 1,
//                  diaphragm = 1.2, hub_diameter = 16, hub_thickness = 3, bore = 5,
//                  bolt_holes = [4, 2, 11], fn = 24, fillet = 1);
module hd_flexspline_cup(outline, inner_radius, width, cup_length, cup_wall, diaphragm, hub_diameter,
                      hub_thickness, bore, bolt_holes=undef, fn=undef, taper=0.5, fillet=0) {
    vnf = hd_flexspline_cup_vnf(outline, inner_radius, width, cup_length, cup_wall, diaphragm, hub_diameter,
                             hub_thickness, bore, bolt_holes, fn, taper, fillet);
    polyhedron(points = vnf[0], faces = vnf[1], convexity = 10);
}


// Function: hd_flexspline_cup_vnf()
// Synopsis: The points and faces of hd_flexspline_cup(), as [points, faces].
// Topics: Gears, Harmonic Drive, Flexspline
// See Also: hd_flexspline_cup(), hd_flexspline_vnf_volume()
// Usage:
//   vnf = hd_flexspline_cup_vnf(outline, inner_radius, width, cup_length, cup_wall, diaphragm, hub_diameter, hub_thickness, bore, [bolt_holes], [fn], [taper], [fillet]);
// Description:
//   Returns `[points, faces]` (a VNF in BOSL2's sense) of the polyhedron that
//   hd_flexspline_cup() draws: `points` a list of [x, y, z] in mm, `faces` a
//   list of triangles (index triples) in polyhedron() order, i.e. clockwise
//   when seen from outside.  The arguments, their units and their checks are
//   those of hd_flexspline_cup().  Useful to inspect the mesh, to compute its
//   volume with hd_flexspline_vnf_volume(), or to pass to BOSL2's vnf tools.
// Arguments:
//   outline = the toothed outer boundary: closed CCW star-shaped list of N >= 12 [x, y] points [mm].
//   inner_radius = radius of the inner wall [mm], > 0.
//   width = face width of the tooth ring [mm], > 0.
//   cup_length = height of the cup below the tooth ring [mm].
//   cup_wall = radial thickness of the plain wall [mm], > 0.
//   diaphragm = axial thickness of the diaphragm [mm].
//   hub_diameter = outside diameter of the hub [mm].
//   hub_thickness = axial thickness of the hub [mm].
//   bore = diameter of the central bore [mm], 0 for none.
//   bolt_holes = undef/0, or [count, diameter (mm), circle_diameter (mm, optional), angle (deg, optional)]. Default: undef
//   fn = segments of the bore and the bolt holes; undef uses $fn/$fa/$fs. Default: undef
//   taper = axial length of the wall-to-teeth transition [mm]. Default: 0.5
//   fillet = radius of the inner wall-to-diaphragm fillet [mm], >= 0. Default: 0
// Example(3D): The mesh of a small cup; echo its point and face counts.
//   pts = [for (i = [0:29], p = [[-4.5, 20], [-2, 21.5], [2, 21.5], [4.5, 20], [6, 20]])
//              let(a = i * 12 + p[0]) p[1] * [cos(a), sin(a)]];
//   vnf = hd_flexspline_cup_vnf(pts, 19, 6, 20, 1, 1.2, 16, 3, 5, [4, 2, 11], 24);
//   echo(len(vnf[0]), len(vnf[1]));
//   polyhedron(vnf[0], vnf[1]);
function hd_flexspline_cup_vnf(outline, inner_radius, width, cup_length, cup_wall, diaphragm, hub_diameter,
                            hub_thickness, bore, bolt_holes=undef, fn=undef, taper=0.5, fillet=0) =
    let(who = "hd_flexspline_cup()",
        ang = _hd_fs_check_outline(outline, "outline", who),
        n = len(outline),
        rmin = min([for (p = outline) norm(p)]))
    assert(_hd_pos(inner_radius), str(who, ": inner_radius must be a number > 0 (mm), got ", inner_radius))
    assert(_hd_pos(width), str(who, ": width must be a number > 0 (face width, mm), got ", width))
    assert(_hd_pos(cup_wall), str(who, ": cup_wall must be a number > 0 (mm), got ", cup_wall))
    assert(inner_radius + cup_wall <= rmin * (1 + 1e-5),   // tolerates rounded outline literals
           str(who, ": inner_radius + cup_wall must be <= the smallest outline radius (the root radius) ",
               rmin, " mm, got ", inner_radius + cup_wall))
    assert(_hd_pos(diaphragm), str(who, ": diaphragm must be a number > 0 (mm), got ", diaphragm))
    assert(_hd_pos(hub_thickness) && hub_thickness > diaphragm,
           str(who, ": hub_thickness must be a number > diaphragm (", diaphragm, " mm), got ", hub_thickness))
    assert(_hd_pos(cup_length) && cup_length > hub_thickness,
           str(who, ": cup_length must be a number > hub_thickness (", hub_thickness, " mm), got ", cup_length))
    assert(_hd_pos(taper) && taper < cup_length - hub_thickness,
           str(who, ": taper must be a number > 0 and < cup_length - hub_thickness (", cup_length - hub_thickness,
               " mm), got ", taper))
    assert(is_num(fillet) && fillet >= 0 && fillet < cup_length - taper - diaphragm && fillet < inner_radius,
           str(who, ": fillet must be a number >= 0 and < min(cup_length - taper - diaphragm, inner_radius) (",
               min(cup_length - taper - diaphragm, inner_radius), " mm), got ", fillet))
    assert(is_num(bore) && bore >= 0, str(who, ": bore must be a number >= 0 (mm; 0 for none), got ", bore))
    // the hub edge polygon must stay inside the floor's edge, a regular min(N, 720)-gon
    let(hub_max = 2 * (inner_radius - fillet) * cos(180 / min(n, 720)))
    assert(_hd_pos(hub_diameter) && hub_diameter > bore && hub_diameter < hub_max,
           str(who, ": hub_diameter must be a number > bore (", bore, " mm) and < 2 * (inner_radius - fillet) ",
               "* cos(180 / min(N, 720)) (", hub_max, " mm), got ", hub_diameter))
    assert(is_undef(fn) || (is_num(fn) && fn >= 3 && fn == floor(fn)),
           str(who, ": fn must be undef or an integer >= 3 (segments of the bore and bolt holes), got ", fn))
    let(ztop = cup_length + width,
        ri = inner_radius, rw = inner_radius + cup_wall, rh = hub_diameter / 2,
        // Rings that touch the teeth have the outline's N points on the outline's rays, from the
        // top down to the start of the taper at zc; below, the plain walls, the fillet and the
        // diaphragm edge are regular M-gons (M = min(N, 720)), joined to the N rings by a
        // polar-angle merge on the cylinder over a short band [zc - dz, zc].
        m = min(n, 720),
        zc = cup_length - taper,
        dz = min(0.25, (zc - diaphragm - fillet) / 2),
        g = [for (k = [0:m - 1]) ang[0] + 360 * k / m],
        u = [for (p = outline) p / norm(p)],
        ring_n = function(r, z) [for (e = u) [r * e[0], r * e[1], z]],
        ring_m = function(r, z) [for (a = g) [r * cos(a), r * sin(a), z]],
        outl = function(z) [for (p = outline) [p[0], p[1], z]],
        steps = fillet > 0 ? 8 : 0,
        // The cross-section profile runs counter-clockwise in the (r, z) half plane: up the
        // outside (W0, W1, N0..N2), in across the top (N2 -> N3), down the inside (N4, F0) and
        // the fillet (F1..), in across the diaphragm to the hub edge, up the hub, in across the
        // hub top to the bore, down the bore, and out across the bottom back to W0.
        // the taper starts on the wall circle, but never outside the outline (rounded literals)
        nrings = [[for (k = [0:n - 1]) let(r = min(rw, norm(outline[k]))) [r * u[k][0], r * u[k][1], zc]],
                  outl(cup_length), outl(ztop), ring_n(ri, ztop), ring_n(ri, zc)],
        frings = concat([ring_m(ri, zc - dz)],
                        [for (s = [0:steps]) let(t = -90 * s / max(steps, 1))
                            ring_m(ri - fillet + fillet * cos(t), diaphragm + fillet + fillet * sin(t))]),
        hf = _hd_fs_hub_face(bore / 2, rh, bolt_holes, fn, who),   // [2d points, local triangles, layout, hub angles]
        lay = hf[2],                                        // [bore n, corner n, hub n, hole count, hole n]
        fb = lay[0], nc = lay[1], mh = lay[2], nh = lay[3], kh = lay[4],
        hub_ang = hf[3],
        o_n = 2 * m,                                        // first N ring
        o_f = o_n + 5 * n,                                  // first inner wall / fillet M ring
        o_h = o_f + (steps + 2) * m,                        // the hub edge ring at z = diaphragm
        nb = len(hf[0]),                                    // points in one hub face block
        o_top = o_h + mh, o_bot = o_top + nb,               // the block at z = hub_thickness, at z = 0
        W0 = [for (i = [0:m - 1]) i], W1 = [for (i = [0:m - 1]) m + i],
        N = function(k) [for (i = [0:n - 1]) o_n + k * n + i],
        F = function(k) [for (i = [0:m - 1]) o_f + k * m + i],
        pts = concat(
            ring_m(rw, 0), ring_m(rw, zc - dz),
            [for (rg = nrings, p = rg) p],
            [for (rg = frings, p = rg) p],
            [for (a = hub_ang) [rh * cos(a), rh * sin(a), diaphragm]],
            [for (p = hf[0]) [p[0], p[1], hub_thickness]],
            [for (p = hf[0]) [p[0], p[1], 0]]),
        hub0 = [for (i = [0:mh - 1]) o_h + i],
        hub_t = [for (i = [0:mh - 1]) o_top + fb + nc + i], hub_b = [for (i = [0:mh - 1]) o_bot + fb + nc + i],
        hk = _hd_fs_ring_keys(hub_ang), gk = _hd_fs_ring_keys(g),   // edge-direction keys (convex loops)
        hole = function(o, j) [for (k = [0:kh - 1]) o + fb + nc + mh + j * kh + k],
        tris = concat(
            _hd_fs_strip(W0, W1),                                               // outer wall
            _hd_fs_zip(N(0), ang, W1, g),                                       // M -> N band (polar keys)
            [for (k = [0:3], t = _hd_fs_strip(N(k), N(k + 1))) t],              // taper, teeth, top, inner wall
            _hd_fs_zip(F(0), g, N(4), ang),                                     // N -> M band (polar keys)
            [for (k = [0:steps], t = _hd_fs_strip(F(k), F(k + 1))) t],          // inner wall, fillet
            _hd_fs_zip(hub0, hk, F(steps + 1), gk),                             // diaphragm floor (+z)
            _hd_fs_strip(hub0, hub_t),                                          // hub edge
            [for (t = hf[1]) [t[0] + o_top, t[1] + o_top, t[2] + o_top]],    // hub top (+z)
            bore > 0 ? _hd_fs_strip([for (i = [0:fb - 1]) o_top + i], [for (i = [0:fb - 1]) o_bot + i]) : [],  // bore
            [for (j = [0:1:nh - 1], t = _hd_fs_strip(hole(o_top, j), hole(o_bot, j))) t],      // bolt holes
            [for (t = hf[1]) [t[2] + o_bot, t[1] + o_bot, t[0] + o_bot]],    // bottom inside the hub (-z)
            [for (t = _hd_fs_zip(hub_b, hk, W0, gk)) [t[2], t[1], t[0]]])        // bottom outside the hub (-z)
    )
    [pts, [for (t = tris) [t[2], t[1], t[0]]]];   // to polyhedron() order: clockwise from outside


// Module: hd_flexspline_ring()
// Synopsis: The flexspline's tooth ring alone: one linear_extrude() of the toothed outline minus the inner wall.
// Topics: Gears, Harmonic Drive, Flexspline
// See Also: hd_flexspline_cup(), hd_flexspline_loft()
// Usage:
//   hd_flexspline_ring(outline, inner, width);
// Description:
//   Extrudes `polygon(concat(outline, inner), [outer path, inner path])`
//   from z = 0 to z = width: the tooth ring as one linear_extrude(), which
//   CGAL exports in a fraction of a second even for thousands of points.
//   Works for the undeformed and the deformed (assembled) ring alike, e.g.
//   the generator's `RingOutline.outer` and `RingOutline.inner`; the two
//   lists may have different lengths.  `inner` must lie inside `outline`.
// Arguments:
//   outline = the toothed outer boundary, closed list of >= 3 [x, y] points [mm], counter-clockwise.
//   inner = the inner wall, closed list of >= 3 [x, y] points [mm] (either orientation).
//   width = face width along z [mm], > 0.
// Example(3D): A 30 tooth ring on a circular inner wall.
//   pts = [for (i = [0:29], p = [[-4.5, 20], [-2, 21.5], [2, 21.5], [4.5, 20], [6, 20]])
//              let(a = i * 12 + p[0]) p[1] * [cos(a), sin(a)]];
//   inner = [for (i = [0:119]) 19 * [cos(3 * i), sin(3 * i)]];
//   hd_flexspline_ring(pts, inner, width = 6);
module hd_flexspline_ring(outline, inner, width) {
    who = "hd_flexspline_ring()";
    // checks as the first assignment: OpenSCAD evaluates a module's assignments before its statements
    ok = assert(_hd_is_path(outline), str(who, ": outline must be a list of at least 3 [x, y] points (mm)"))
         assert(_hd_is_path(inner), str(who, ": inner must be a list of at least 3 [x, y] points (mm)"))
         assert(_hd_pos(width), str(who, ": width must be a number > 0 (face width, mm), got ", width))
         true;
    n = len(outline);
    m = len(inner);
    linear_extrude(height = width, convexity = 4)
        polygon(points = concat(outline, inner),
                paths = [[for (i = [0:n - 1]) i], [for (i = [0:m - 1]) n + i]]);
}


// Module: hd_flexspline_loft()
// Synopsis: Preview of the assembled flexspline: the deformed tooth ring coning into the round wall, one polyhedron.
// Topics: Gears, Harmonic Drive, Flexspline, Assembly
// See Also: hd_flexspline_loft_vnf(), hd_flexspline_cup(), hd_flexspline_ring()
// Usage:
//   hd_flexspline_loft(outline, inner, round_outline, round_inner, width, cup_length, diaphragm, [cup_wall=], [taper=], [bore=], [fn=]);
// Description:
//   For assembly previews (F5); it is one closed polyhedron, so F6 and export
//   work too, but the printable part is hd_flexspline_cup().
//   .
//   The tooth ring, z in [cup_length, cup_length + width], is the DEFORMED
//   ring: `outline` outside and `inner` inside, extruded straight (the same
//   2D state the generator analyses against the circular spline).  Below it,
//   after a radial taper of length `taper`, the cup wall blends linearly in
//   z from the deformed wall at z = cup_length - taper to the ROUND wall at
//   z = diaphragm (the coning of a cup flexspline: every material point of
//   the wall moves on a straight line), and the diaphragm, z in
//   [0, diaphragm], closes the cup (with a central `bore` if > 0).
//   .
//   Material correspondence: point k of `outline` and point k of
//   `round_outline` must be the same material point (the same tooth, the
//   same flank point) in the deformed and in the undeformed state, as
//   `tooth_ring(curve, ...).outer` gives for the deformed and the undeformed
//   curve with the same placement.  The wall is then made of the rays
//   through those points: at outline point k the deformed inner wall is
//   where the ray through outline[k] crosses the polygon `inner`, the
//   deformed outer wall is cup_wall further out along that ray (but never
//   outside the outline), and likewise for the round state.
// Arguments:
//   outline = the deformed toothed outer boundary, closed list of N >= 12 [x, y] points [mm], counter-clockwise, star-shaped about the origin.
//   inner = the deformed inner wall, closed list of >= 3 [x, y] points [mm], counter-clockwise, star-shaped about the origin (any count).
//   round_outline = the undeformed toothed outline, the same N points in the same material order [mm].
//   round_inner = the undeformed inner wall, closed CCW star-shaped list of >= 3 [x, y] points [mm] (any count).
//   width = face width of the tooth ring [mm], > 0.
//   cup_length = height of the cup below the tooth ring [mm], > diaphragm + taper.
//   diaphragm = axial thickness of the diaphragm [mm], > 0.
//   ---
//   cup_wall = radial thickness of the wall [mm], > 0; undef: the wall under the root of the round ring, min|round_outline| - max|round_inner|. Default: undef
//   taper = axial length of the wall-to-teeth transition [mm], > 0. Default: 0.5
//   bore = diameter of a central hole through the diaphragm [mm], 0 for none. Default: 0
//   fn = segments of the bore, an integer >= 3; undef uses $fn/$fa/$fs. Default: undef
// Example(3D): A 30 tooth flexspline pushed into an ellipse (deformation w = 0.6 cos 2 theta).
//   tooth = [[-4.5, 20], [-2, 21.5], [2, 21.5], [4.5, 20], [6, 20]];
//   def = function(a, r) (r + 0.6 * cos(2 * a)) * [cos(a), sin(a)];
//   round = [for (i = [0:29], p = tooth) let(a = i * 12 + p[0]) p[1] * [cos(a), sin(a)]];
//   deformed = [for (i = [0:29], p = tooth) def(i * 12 + p[0], p[1])];
//   rin = [for (i = [0:119]) 19 * [cos(3 * i), sin(3 * i)]];
//   din = [for (i = [0:119]) def(3 * i, 19)];
//   hd_flexspline_loft(deformed, din, round, rin, width = 6, cup_length = 20, diaphragm = 1.2, bore = 5);
module hd_flexspline_loft(outline, inner, round_outline, round_inner, width, cup_length, diaphragm,
                       cup_wall=undef, taper=0.5, bore=0, fn=undef) {
    vnf = hd_flexspline_loft_vnf(outline, inner, round_outline, round_inner, width, cup_length, diaphragm,
                              cup_wall, taper, bore, fn);
    polyhedron(points = vnf[0], faces = vnf[1], convexity = 10);
}


// Function: hd_flexspline_loft_vnf()
// Synopsis: The points and faces of hd_flexspline_loft(), as [points, faces].
// Topics: Gears, Harmonic Drive, Flexspline, Assembly
// See Also: hd_flexspline_loft(), hd_flexspline_vnf_volume()
// Usage:
//   vnf = hd_flexspline_loft_vnf(outline, inner, round_outline, round_inner, width, cup_length, diaphragm, [cup_wall], [taper], [bore], [fn]);
// Description:
//   Returns `[points, faces]` of the polyhedron that hd_flexspline_loft() draws
//   (triangles, clockwise seen from outside, as polyhedron() wants).  The
//   arguments and their checks are those of hd_flexspline_loft().
// Arguments:
//   outline = the deformed toothed outline, N points [mm].
//   inner = the deformed inner wall [mm].
//   round_outline = the undeformed toothed outline, N points [mm].
//   round_inner = the undeformed inner wall [mm].
//   width = face width [mm].
//   cup_length = cup height below the tooth ring [mm].
//   diaphragm = diaphragm thickness [mm].
//   cup_wall = wall thickness [mm]; undef derives it from the round ring. Default: undef
//   taper = transition length [mm]. Default: 0.5
//   bore = central hole diameter [mm], 0 for none. Default: 0
//   fn = bore segments. Default: undef
// Example: Volume of a preview loft.
//   tooth = [[-4.5, 20], [-2, 21.5], [2, 21.5], [4.5, 20], [6, 20]];
//   round = [for (i = [0:29], p = tooth) let(a = i * 12 + p[0]) p[1] * [cos(a), sin(a)]];
//   rin = [for (i = [0:119]) 19 * [cos(3 * i), sin(3 * i)]];
//   echo(hd_flexspline_vnf_volume(hd_flexspline_loft_vnf(round, rin, round, rin, 6, 20, 1.2)));
function hd_flexspline_loft_vnf(outline, inner, round_outline, round_inner, width, cup_length, diaphragm,
                             cup_wall=undef, taper=0.5, bore=0, fn=undef) =
    let(who = "hd_flexspline_loft()",
        ang = _hd_fs_check_outline(outline, "outline", who),
        rang = _hd_fs_check_outline(round_outline, "round_outline", who),
        iang = _hd_fs_check_outline(inner, "inner", who, 3),
        riang = _hd_fs_check_outline(round_inner, "round_inner", who, 3),
        n = len(outline))
    assert(len(round_outline) == n,
           str(who, ": round_outline must have as many points as outline (", n, "), got ", len(round_outline)))
    assert(_hd_pos(width), str(who, ": width must be a number > 0 (face width, mm), got ", width))
    assert(_hd_pos(diaphragm), str(who, ": diaphragm must be a number > 0 (mm), got ", diaphragm))
    assert(_hd_pos(taper), str(who, ": taper must be a number > 0 (mm), got ", taper))
    assert(_hd_pos(cup_length) && cup_length > diaphragm + taper,
           str(who, ": cup_length must be a number > diaphragm + taper (", diaphragm + taper, " mm), got ", cup_length))
    let(wall = is_undef(cup_wall)
                   ? min([for (p = round_outline) norm(p)]) - max([for (p = round_inner) norm(p)])
                   : cup_wall)
    assert(_hd_pos(wall), str(who, ": cup_wall must be a number > 0 (mm), got ", wall,
                              is_undef(cup_wall) ? " (derived: round_inner reaches past the root of round_outline)" : ""))
    assert(is_num(bore) && bore >= 0, str(who, ": bore must be a number >= 0 (mm; 0 for none), got ", bore))
    assert(is_undef(fn) || (is_num(fn) && fn >= 3 && fn == floor(fn)),
           str(who, ": fn must be undef or an integer >= 3 (segments of the bore), got ", fn))
    let(ztop = cup_length + width, zc = cup_length - taper,
        din = _hd_fs_ray_hits(inner, iang, ang),          // deformed inner wall on the outline's rays
        rin = _hd_fs_ray_hits(round_inner, riang, rang),  // round inner wall on the round outline's rays
        rmin_in = min([for (p = rin) norm(p)]))
    assert(bore / 2 < rmin_in, str(who, ": bore must be < the inner wall's diameter (", 2 * rmin_in, " mm), got ", bore))
    let(dwall = [for (k = [0:n - 1]) let(r = norm(din[k]))
                    din[k] * min(r + wall, norm(outline[k])) / r],
        rwall = [for (k = [0:n - 1]) let(r = norm(rin[k])) rin[k] * min(r + wall, norm(round_outline[k])) / r],
        lift = function(l, z) [for (p = l) [p[0], p[1], z]],
        rings = [lift(rwall, 0), lift(rwall, diaphragm), lift(dwall, zc), lift(outline, cup_length),
                 lift(outline, ztop), lift(din, ztop), lift(din, zc), lift(rin, diaphragm)],
        nr = len(rings),
        R = function(k) [for (i = [0:n - 1]) k * n + i],
        fb = bore > 0 ? _hd_frag(bore / 2, fn) : 1,
        bang = [for (i = [0:fb - 1]) rang[0] + 360 * i / fb],
        o = n * nr,
        pts = concat([for (rg = rings, p = rg) p],
                     bore > 0 ? [for (a = bang) [bore / 2 * cos(a), bore / 2 * sin(a), diaphragm]] : [[0, 0, diaphragm]],
                     bore > 0 ? [for (a = bang) [bore / 2 * cos(a), bore / 2 * sin(a), 0]] : [[0, 0, 0]]),
        bt = [for (i = [0:fb - 1]) o + i], bb = [for (i = [0:fb - 1]) o + fb + i],
        tris = concat(
            [for (k = [0:nr - 2], t = _hd_fs_strip(R(k), R(k + 1))) t],
            bore > 0 ? concat(_hd_fs_zip(bt, bang, R(nr - 1), rang),
                              _hd_fs_strip(bt, bb),
                              [for (t = _hd_fs_zip(bb, bang, R(0), rang)) [t[2], t[1], t[0]]])
                     : concat([for (i = [0:n - 1]) [bt[0], (nr - 1) * n + i, (nr - 1) * n + (i + 1) % n]],
                              [for (i = [0:n - 1]) [bb[0], (i + 1) % n, i]]))
    )
    [pts, [for (t = tris) [t[2], t[1], t[0]]]];


// Function: hd_flexspline_vnf_volume()
// Synopsis: Volume enclosed by a closed triangle mesh [points, faces] in polyhedron() order.
// Topics: Geometry
// See Also: hd_flexspline_cup_vnf(), hd_flexspline_loft_vnf()
// Usage:
//   v = hd_flexspline_vnf_volume(vnf);
// Description:
//   Returns the volume [mm^3] of a closed, consistently oriented triangle
//   mesh whose faces are clockwise seen from outside (OpenSCAD's
//   polyhedron() order), by the divergence theorem:
//   -sum(p0 . (p1 x p2)) / 6.  Positive for a correctly oriented mesh.
// Arguments:
//   vnf = [points, faces]: points a list of [x, y, z] [mm], faces a list of index triples.
// Example:
//   echo(hd_flexspline_vnf_volume([[[0,0,0],[1,0,0],[0,1,0],[0,0,1]], [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]]));  // 1/6
function hd_flexspline_vnf_volume(vnf) =
    let(p = vnf[0])
    -_hd_fs_sum([for (f = vnf[1]) p[f[0]] * cross(p[f[1]], p[f[2]])]) / 6;


// Section: Internal helpers


// _hd_pos(), _hd_is_path(), _hd_frag() and _hd_bore2d() are in _hd_common.scad.

// Sum of a list of numbers (0 for an empty list), pairwise so that 10^5 terms stay fast.
function _hd_fs_sum(l, i=0, n=undef) =
    let(m = is_undef(n) ? len(l) : n)
    m == 0 ? 0 : m == 1 ? l[i] : m <= 16 ? [for (k = [i:i + m - 1]) 1] * [for (k = [i:i + m - 1]) l[k]]
           : let(h = floor(m / 2)) _hd_fs_sum(l, i, h) + _hd_fs_sum(l, i + h, m - h);

// x mod 360 in [0, 360) (x - 360 floor(x / 360) alone rounds -1e-15 up to exactly 360).
function _hd_fs_mod360(x) = let(r = x - 360 * floor(x / 360)) r >= 360 ? r - 360 : r;

// Polar angles of a closed path, unwrapped to increase from the first point's angle [deg];
// asserts that the path is a CCW loop star-shaped about the origin (angles strictly increasing,
// one turn, no point at the origin).  Returns the angle list.
function _hd_fs_check_outline(pts, name, who, nmin=12) =
    assert(_hd_is_path(pts, nmin), str(who, ": ", name, " must be a closed list of at least ", nmin,
                                        " [x, y] points (mm)"))
    assert(min([for (p = pts) norm(p)]) > 0, str(who, ": ", name, " must not pass through the origin"))
    let(a0 = atan2(pts[0][1], pts[0][0]),
        a = [for (p = pts) a0 + _hd_fs_mod360(atan2(p[1], p[0]) - a0)],
        n = len(a),
        bad = [for (k = [1:n - 1]) if (!(a[k] > a[k - 1])) k])
    assert(len(bad) == 0,
           str(who, ": ", name, " must be counter-clockwise and star-shaped about the origin (its polar angle ",
               "strictly increasing through one turn); it is not at point ", bad[0]))
    a;

// Largest index j with L[j] < x (L increasing), -1 if none.
function _hd_fs_last_lt(L, x, lo=-1, hi=undef) =
    let(h = is_undef(hi) ? len(L) : hi)
    h - lo <= 1 ? lo
    : let(m = floor((lo + h) / 2)) L[m] < x ? _hd_fs_last_lt(L, x, m, h) : _hd_fs_last_lt(L, x, lo, m);

// Largest index j with L[j] <= x (L increasing), -1 if none.
function _hd_fs_last_le(L, x, lo=-1, hi=undef) =
    let(h = is_undef(hi) ? len(L) : hi)
    h - lo <= 1 ? lo
    : let(m = floor((lo + h) / 2)) L[m] <= x ? _hd_fs_last_le(L, x, m, h) : _hd_fs_last_le(L, x, lo, m);

// Triangles joining two closed rings U and V of equal length, point i to point i, each ring
// counter-clockwise about the axis; outward (counter-clockwise seen from outside) when U comes
// before V along a cross-section profile that runs counter-clockwise in the (r, z) plane.
function _hd_fs_strip(U, V) =
    let(n = len(U))
    [for (i = [0:n - 1], t = [[U[i], U[(i + 1) % n], V[(i + 1) % n]], [U[i], V[(i + 1) % n], V[i]]]) t];

// Triangulate the planar region between two nested closed loops by merging them: A the inner
// loop, B the outer, both counter-clockwise, given as global point indices with a key per vertex
// [deg] (each key list increasing through less than one turn from its first entry, mod 360).
// Returns len(A) + len(B) triangles, counter-clockwise seen from +z.  Two kinds of keys:
//   * the direction of each vertex's incoming edge (from the previous vertex): then A edge i is
//     joined to B's support vertex in the edge's outward normal direction and vice versa, which
//     is the projection of the convex hull of the two loops lifted to parallel planes: valid
//     whenever both loops are convex and A lies strictly inside B (the cup uses only this);
//   * the polar angle of each vertex about a centre: valid when both loops are star-shaped
//     about it and B is dense compared with A (a small bore inside a ring of many points).
// Whichever keys, the triangulation is valid iff every triangle is counter-clockwise.
function _hd_fs_zip(A, aa, B, bb) =  // aa, bb: the keys
    let(n = len(A), m = len(B),
        ra = [for (i = [0:n - 1]) i == 0 ? 0 : _hd_fs_mod360(aa[i] - aa[0])],
        rbx = [for (j = [0:m - 1]) _hd_fs_mod360(bb[j] - aa[0])],
        mn = min(rbx),
        j0 = [for (j = [0:m - 1]) if (rbx[j] == mn) j][0],
        Bs = [for (j = [0:m - 1]) B[(j + j0) % m]],
        rb = [for (j = [0:m - 1]) rbx[(j + j0) % m]])
    concat(
        [for (i = [0:n - 1]) let(x = i + 1 < n ? ra[i + 1] : 360, j = _hd_fs_last_lt(rb, x))
            [A[(i + 1) % n], A[i], Bs[j < 0 ? m - 1 : j]]],
        [for (j = [0:m - 1]) let(j1 = (j + 1) % m, i = _hd_fs_last_le(ra, rb[j1]))
            [Bs[j], Bs[j1], A[i]]]);

// _hd_fs_zip(), or a fan from A's single point when A is one point (a hub without bore).
function _hd_fs_zip_or_fan(A, ka, B, kb) =
    len(A) > 1 ? _hd_fs_zip(A, ka, B, kb)
    : let(m = len(B)) [for (j = [0:m - 1]) [A[0], B[j], B[(j + 1) % m]]];

// Edge-direction keys of a loop whose vertices lie on one circle at the increasing polar angles
// `ang` [deg]: the chord from vertex k-1 to vertex k points along (ang[k-1] + ang[k]) / 2 + 90.
function _hd_fs_ring_keys(ang) =
    let(n = len(ang))
    [for (k = [0:n - 1]) (k == 0 ? ang[n - 1] - 360 + ang[0] : ang[k - 1] + ang[k]) / 2 + 90];

// Edge-direction keys of a closed 2D loop: the direction of the edge from vertex k-1 to vertex k
// [deg], unwrapped to increase from the first (strictly, for a strictly convex CCW loop).
function _hd_fs_edge_keys(p) =
    let(n = len(p),
        d = [for (k = [0:n - 1]) let(e = p[k] - p[(k + n - 1) % n]) atan2(e[1], e[0])])
    [for (x = d) d[0] + _hd_fs_mod360(x - d[0])];

// Points where the rays at polar angles `at` [deg] cross the closed star-shaped polygon `poly`
// whose unwrapped polar angles are `pa` (from _hd_fs_check_outline()).
function _hd_fs_ray_hits(poly, pa, at) =
    let(n = len(poly))
    [for (a = at)
        let(x = pa[0] + _hd_fs_mod360(a - pa[0]),
            i = max(0, _hd_fs_last_le(pa, x)),
            p = poly[i], q = poly[(i + 1) % n],
            d = [cos(a), sin(a)],
            e = q - p,
            den = d[0] * e[1] - d[1] * e[0],
            t = (d[1] * p[0] - d[0] * p[1]) / den)   // p + t e lies on the ray
        p + t * e];

// Bolt hole spec -> [count, diameter, circle radius, angle] or [0] for none; asserts the ranges.
function _hd_fs_bolt_holes(spec, rb, rh, who) =
    is_undef(spec) || spec == 0 || spec == [] ? [0]
    : assert(is_list(spec) && len(spec) >= 2 && len(spec) <= 4,
             str(who, ": bolt_holes must be undef, 0 or [count, diameter, circle_diameter, angle], got ", spec))
      let(c = spec[0], d = spec[1],
          cd = len(spec) > 2 && !is_undef(spec[2]) ? spec[2] : rb + rh,
          a = len(spec) > 3 && !is_undef(spec[3]) ? spec[3] : 0)
      assert(is_num(c) && c >= 1 && c == floor(c) && c <= 64,
             str(who, ": bolt_holes count must be an integer from 1 to 64, got ", c))
      assert(_hd_pos(d), str(who, ": bolt_holes diameter must be a number > 0 (mm), got ", d))
      assert(d < rh - rb,
             str(who, ": bolt_holes of diameter ", d, " mm do not fit in the hub, whose ring between the bore and ",
                 "the hub edge is only ", rh - rb, " mm wide: use holes smaller than ", rh - rb,
                 " mm, a smaller bore or a wider hub_diameter"))
      assert(is_num(cd) && cd / 2 - d / 2 > rb && cd / 2 + d / 2 < rh,
             str(who, ": bolt_holes circle_diameter must put the holes between the bore and the hub edge: ",
                 "bore + diameter < circle_diameter < hub_diameter - diameter (", 2 * rb + d, " to ", 2 * rh - d,
                 " mm), got ", cd))
      assert(c == 1 || d < cd * sin(180 / c),
             str(who, ": bolt_holes diameter must be < circle_diameter * sin(180 / count) (", cd * sin(180 / c),
                 " mm) so that neighbouring holes do not touch, got ", d))
      assert(is_num(a), str(who, ": bolt_holes angle must be a number (deg), got ", a))
      [c, d, cd / 2, a];

// The planar hub face between the bore (radius rb) and the hub edge (radius rh), minus the bolt
// holes, triangulated.  Returns [points2d, triangles, layout, hub_angles]:
//   points2d = bore (fb points) + sector corners (nc) + hub edge (mh) + holes (nh x kh), in that order;
//   triangles = index triples into points2d, counter-clockwise seen from +z;
//   layout = [fb, nc, mh, nh, kh]; hub_angles = polar angles of the hub edge points [deg].
// With holes the annulus is cut into nc = count * mult sectors (one hole in every mult-th) by
// rays from the axis; a convex polygon of nc corners at radius r1 separates the bore zone
// (zipped to the corners) from the sector cells; each cell (corner, hub edge arc, corner) is
// convex, so its hole is zipped to it about the hole's centre, and a cell without hole is a fan.
function _hd_fs_hub_face(rb, rh, bolt_holes, fn, who) =
    let(bh = _hd_fs_bolt_holes(bolt_holes, rb, rh, who),
        count = bh[0],
        fb = rb > 0 ? _hd_frag(rb, fn) : 1)               // bore 0: one centre point
    count == 0
    ? let(mh = max(_hd_frag(rh, fn), fb),
          bang = [for (i = [0:fb - 1]) 360 * i / fb],
          hang = [for (i = [0:mh - 1]) 360 * i / mh],
          pts = concat([for (a = bang) rb * [cos(a), sin(a)]], [for (a = hang) rh * [cos(a), sin(a)]]),
          tris = _hd_fs_zip_or_fan([for (i = [0:fb - 1]) i], _hd_fs_ring_keys(bang), [for (i = [0:mh - 1]) fb + i],
                                _hd_fs_ring_keys(hang)))
      [pts, tris, [fb, 0, mh, 0, 3], hang]
    : let(d = bh[1], rc = bh[2], phi0 = bh[3],
          h = (rb + rc - d / 2) / 2,          // distance of the corner polygon's sides from the axis
          mult = _hd_fs_sector_mult(count, h, rh, max(1, ceil(3 / count))),
          nc = count * mult, del = 180 / nc,
          r1 = h / cos(del),
          q = max(1, ceil(max(_hd_frag(rh, fn), fb) / nc)), mh = nc * q,
          kh = _hd_frag(d / 2, fn),
          s0 = phi0 - del,
          bang = [for (i = [0:fb - 1]) s0 + 360 * i / fb],
          cang = [for (c = [0:nc - 1]) s0 + 2 * del * c],
          hang = [for (i = [0:mh - 1]) s0 + 360 * i / mh],
          bore = [for (a = bang) rb * [cos(a), sin(a)]],
          corner = [for (a = cang) r1 * [cos(a), sin(a)]],
          hub = [for (a = hang) rh * [cos(a), sin(a)]],
          ob = 0, oc = fb, oh = fb + nc, oo = fb + nc + mh,
          base = concat(bore, corner, hub),
          // cell c: corner c, hub points c*q .. (c+1)*q, corner c+1 (counter-clockwise)
          cell = function(c) concat([oc + c], [for (k = [0:q]) oh + (c * q + k) % mh], [oc + (c + 1) % nc]),
          holes = [for (j = [0:count - 1])
              let(c = j * mult, ctr = rc * [cos(phi0 + 360 * j / count), sin(phi0 + 360 * j / count)],
                  loop = cell(c),
                  lp = [for (i = loop) base[i]],
                  nl = len(lp),
                  pa = _hd_fs_edge_keys(lp),                 // convex iff strictly increasing
                  ok = len([for (k = [1:nl - 1]) if (!(pa[k] > pa[k - 1])) 1]) == 0,
                  // signed distance from the hole centre to each edge line (inside: > 0)
                  clear = min([for (k = [0:nl - 1]) let(a = lp[(k + nl - 1) % nl], e = lp[k] - a)
                                   (e[0] * (ctr[1] - a[1]) - e[1] * (ctr[0] - a[0])) / norm(e)]))
              assert(ok && clear > d / 2 * (1 + 1e-6) + 1e-6,
                     str(who, ": bolt hole ", j, " (diameter ", d, " mm on circle_diameter ", 2 * rc,
                         " mm) does not fit its sector of the hub; use fewer or smaller holes, ",
                         "or move them away from the bore and the hub edge"))
              let(hang_j = [for (k = [0:kh - 1]) phi0 + 360 * j / count + 360 * k / kh])
              [ctr, loop, pa, hang_j]],
          hole_pts = [for (j = [0:count - 1], a = holes[j][3]) holes[j][0] + d / 2 * [cos(a), sin(a)]],
          tris = concat(
              _hd_fs_zip_or_fan([for (i = [0:fb - 1]) ob + i], _hd_fs_ring_keys(bang), [for (c = [0:nc - 1]) oc + c],
                             _hd_fs_ring_keys(cang)),
              [for (c = [0:nc - 1]) if (c % mult != 0) let(l = cell(c)) for (k = [1:len(l) - 2]) [l[0], l[k], l[k + 1]]],
              [for (j = [0:count - 1], t = _hd_fs_zip([for (k = [0:kh - 1]) oo + j * kh + k], _hd_fs_ring_keys(holes[j][3]),
                                                   holes[j][1], holes[j][2])) t]))
      assert(h > rb && r1 < rh, str(who, ": internal error: hub sectors (", r1, ", ", h, ")"))
      [concat(base, hole_pts), tris, [fb, nc, mh, count, kh], hang];

// Smallest sector multiplier m >= m0 whose corner radius h / cos(180 / (count m)) stays inside
// the halfway circle between h and the hub edge rh (so every cell keeps a real radial side).
function _hd_fs_sector_mult(count, h, rh, m) =
    m >= 64 || h / cos(180 / (count * m)) <= (h + rh) / 2 ? m : _hd_fs_sector_mult(count, h, rh, m + 1);
