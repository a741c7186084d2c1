//////////////////////////////////////////////////////////////////////
// LibFile: circular_spline.scad
//   The circular spline of a strain wave (harmonic) gear: a rigid ring with
//   internal involute teeth.  The toothed hole is an exact involute internal
//   gear with profile shift, backlash and root clearance, built point for
//   point like the Python model `generator.involute.InternalGear.outline`
//   (same sampling, agreeing to well below 1e-3 mm), so the SCAD ring and the
//   generator's analysis describe the same part.
//   .
//   Vocabulary: `mod` (module m, mm), `teeth` (z), `pressure_angle` (deg),
//   `profile_shift` (x, positive away from the centre), `backlash` (mm along
//   the pitch circle, it **widens** the ring's tooth spaces), `clearance` (mm,
//   radial, it **enlarges** the root radius, i.e. deepens the spaces outwards),
//   `rim_width` (mm, from the root circle to the outside), `width` (face
//   width along z, mm).
//   .
//   All booleans are 2D (the toothed hole and the bolt holes are cut from the
//   outside circle in 2D), and the 3D part is a single linear_extrude(), so no
//   CGAL boolean is ever needed and even a 200+ tooth ring renders and exports
//   in well under a second.  Only OpenSCAD 2021.01 features are used.
//   This file includes involute.scad from its own folder; a folder holding the
//   two files is self-contained.
// Includes:
//   include <circular_spline.scad>
// FileGroup: hdgear
// FileSummary: Circular spline (internal involute ring gear) as points, 2D ring and 3D part.
//////////////////////////////////////////////////////////////////////

include <involute.scad>


// Section: Circular spline


// Function: hd_circular_spline_points()
// Synopsis: Closed counter-clockwise outline of the circular spline's toothed hole.
// Topics: Gears, Internal Gears, Harmonic Drive
// See Also: hd_circular_spline2d(), hd_circular_spline(), hd_space_half_angle(), hd_internal_tip_radius(), hd_internal_root_radius()
// Usage:
//   pts = hd_circular_spline_points(mod, teeth, [pressure_angle=], [profile_shift=], [backlash=], [clearance=], [flank_steps=], [space_profile=]);
// Description:
//   Returns the outline of the toothed hole of an internal involute gear as a
//   list of [x, y] points in mm, counter-clockwise about the origin.  Tooth
//   **space** k is centred on the angle 360 * k / teeth, so space 0 is centred
//   on +x and a ring tooth is centred on 180 / teeth.
//   .
//   Radii: pitch r = mod * teeth / 2, base r_b = r cos(pressure_angle), tip
//   (crest of the ring teeth, the hole's smallest radius)
//   r_a = r + mod (x - 1), root (bottom of the spaces, the largest radius)
//   r_f = r + mod (x + 1) + clearance.
//   .
//   Space width on the pitch circle e = mod (pi/2 + 2 x tan(pressure_angle)) + backlash;
//   the space half-angle at radius rho >= r_b is
//   psi(rho) = e / (2 r) + inv(pressure_angle) - inv(acos(r_b / rho)) (radians).
//   .
//   Signs: `backlash` is added to the space width, so it **widens** every tooth
//   space of the ring and thins its teeth (some libraries thicken the ring's
//   teeth here, which removes play instead of adding it); `clearance` is added
//   to the root radius, so it moves the bottom of the spaces **outwards**.
//   .
//   Per space, counter-clockwise: the -psi flank from r_a out to r_f
//   (`flank_steps` points evenly spaced in roll angle), `max(2, floor(flank_steps/4))`
//   points inside the root arc, the +psi flank from r_f back to r_a, then
//   `max(2, floor(flank_steps/2))` points inside the crest arc at r_a up to the
//   next space.  There is no root fillet: the flank meets the root circle in a
//   corner.  With the default `flank_steps = 12` a space has 33 points and the
//   outline teeth * 33 points.
//   .
//   The inputs are checked: mod > 0, teeth an integer >= 3, 0 < pressure_angle < 45,
//   backlash >= 0, clearance >= 0, flank_steps an integer >= 2, the tip radius
//   at or above the base circle, the space still open at the root and the ring
//   teeth still of positive thickness at the tip.
//   .
//   `space_profile` replaces the involute by any tooth space, e.g. one conjugate
//   to the flexspline tooth's motion (hdgear emits it as `hd_circ_space`): a
//   list of [rho, psi] rows, rho [mm] strictly increasing from the tip circle
//   (the first row) to the root circle (the last), psi [deg] the space's
//   half-angle there.  The space is built like the involute one (the -psi flank
//   from the tip out to the root, the root arc, the +psi flank back, the crest
//   arc; the same point counts for the arcs), `backlash` widens it the same way
//   (every half-angle + backlash / (2 r), r = mod * teeth / 2), and
//   `pressure_angle`, `profile_shift` and `clearance` are not used.  Checked:
//   radii increasing and > 0, the space open at the root and the ring teeth of
//   positive thickness at the tip.
// Arguments:
//   mod = module m [mm], > 0.
//   teeth = number of teeth z of the ring, an integer >= 3.
//   ---
//   pressure_angle = standard pressure angle [deg], 0 < pressure_angle < 45. Default: 20
//   profile_shift = profile shift coefficient x [-], positive away from the centre. Default: 0
//   backlash = backlash along the pitch circle [mm], >= 0; widens the tooth spaces. Default: 0
//   clearance = radial root clearance [mm], >= 0; undef means 0.25 * mod. Default: undef
//   flank_steps = points on each involute flank, an integer >= 2. Default: 12
//   space_profile = undef for the involute, or [[rho, psi], ...] rows of one tooth space (mm, deg), tip to root. Default: undef
// Example(2D): The toothed hole of a 30 tooth ring, module 2, as a polygon.
//   polygon(hd_circular_spline_points(mod = 2, teeth = 30, profile_shift = 0.5));
// Example(2D): The 33 points of each of the first three spaces (space 0 is centred on +x).
//   pts = hd_circular_spline_points(mod = 2, teeth = 30, profile_shift = 0.5);
//   for (i = [0:3 * 33 - 1]) translate(pts[i]) circle(d = 0.2, $fn = 8);
function hd_circular_spline_points(mod, teeth, pressure_angle=20, profile_shift=0, backlash=0,
                                clearance=undef, flank_steps=12, space_profile=undef) =
    assert(is_undef(space_profile)
           ? _hd_cs_check_gear(mod, teeth, pressure_angle, profile_shift, backlash, clearance,
                            flank_steps, "hd_circular_spline_points()")
           : _hd_cs_check_profile(mod, teeth, backlash, flank_steps, space_profile, "hd_circular_spline_points()"))
    let(space = is_undef(space_profile)
                ? _hd_cs_space_polar(mod, teeth, pressure_angle, profile_shift, backlash, clearance, flank_steps)
                : _hd_cs_profile_polar(mod, teeth, backlash, flank_steps, space_profile),
        pitch = 360 / teeth)
    [for (k = [0:teeth - 1], p = space)
        let(a = p[1] + k * pitch) [p[0] * cos(a), p[0] * sin(a)]];


// Function: hd_circular_spline_outer_radius()
// Synopsis: Outside radius of the circular spline's rim.
// Topics: Gears, Internal Gears, Harmonic Drive
// See Also: hd_circular_spline2d(), hd_internal_root_radius()
// Usage:
//   R = hd_circular_spline_outer_radius(mod, teeth, [profile_shift=], [clearance=], [rim_width=]);
// Description:
//   Returns the outside radius of the ring in mm: the root radius
//   r + mod (x + 1) + clearance plus `rim_width`.  The outside circle of
//   hd_circular_spline2d() is a polygon inscribed in this circle.
// Arguments:
//   mod = module m [mm], > 0.
//   teeth = number of teeth z of the ring, an integer >= 3.
//   ---
//   profile_shift = profile shift coefficient x [-]. Default: 0
//   clearance = radial root clearance [mm], >= 0; undef means 0.25 * mod. Default: undef
//   rim_width = radial rim thickness from the root circle outwards [mm], > 0; undef means 4 * mod. Default: undef
// Example(2D): The rim's outside circle around the toothed hole.
//   R = hd_circular_spline_outer_radius(mod = 2, teeth = 30, profile_shift = 0.5, rim_width = 3);
//   difference() { circle(r = R, $fn = 120); polygon(hd_circular_spline_points(2, 30, profile_shift = 0.5)); }
function hd_circular_spline_outer_radius(mod, teeth, profile_shift=0, clearance=undef, rim_width=undef) =
    assert(_hd_cs_check_rim(rim_width, "hd_circular_spline_outer_radius()"))
    hd_internal_root_radius(mod, teeth, profile_shift, clearance) + _hd_cs_rim(mod, rim_width);


// Module: hd_circular_spline2d()
// Synopsis: The circular spline as a 2D ring: outside circle minus the toothed hole.
// Topics: Gears, Internal Gears, Harmonic Drive
// See Also: hd_circular_spline(), hd_circular_spline_points(), hd_circular_spline_outer_radius()
// Usage:
//   hd_circular_spline2d(mod, teeth, [pressure_angle=], [profile_shift=], [backlash=], [clearance=], [rim_width=], [flank_steps=], [bolt_holes=], [space_profile=]);
// Description:
//   Makes one 2D shape: a ring whose hole is hd_circular_spline_points() and
//   whose outside is a circle of radius root radius + `rim_width`, optionally
//   with round bolt holes through the rim.  It is all 2D booleans (no CGAL).
//   .
//   The outside circle and the bolt holes follow `$fn`; when `$fn` is 0 the
//   outside circle gets max(2 * teeth, the count from `$fa`/`$fs`) facets and
//   each bolt hole max(24, the count from `$fa`/`$fs`) (OpenSCAD's defaults
//   alone would make a small hole a pentagon).  The outside polygon is
//   inscribed in the circle, so the rim is thinnest (by R (1 - cos(180 / n)))
//   in the middle of a facet.
//   .
//   `bolt_holes` is undef or 0 for none, or a list
//   `[count, diameter]`, `[count, diameter, circle_diameter]` or
//   `[count, diameter, circle_diameter, angle]`: `count` holes of `diameter`
//   mm, centred on a circle of `circle_diameter` mm (undef: the middle of the
//   rim, root radius + rim_width / 2) starting at `angle` degrees from +x
//   (default 0, the centre of tooth space 0) and spaced 360 / count apart.
//   Each hole must lie inside the rim (not cut the root circle or the outside)
//   and must not touch its neighbours.  Backlash and clearance have the same
//   signs as in hd_circular_spline_points(): backlash widens the spaces,
//   clearance deepens them outwards.
// Arguments:
//   mod = module m [mm], > 0.
//   teeth = number of teeth z of the ring, an integer >= 3.
//   ---
//   pressure_angle = standard pressure angle [deg], 0 < pressure_angle < 45. Default: 20
//   profile_shift = profile shift coefficient x [-], positive away from the centre. Default: 0
//   backlash = backlash along the pitch circle [mm], >= 0; widens the tooth spaces. Default: 0
//   clearance = radial root clearance [mm], >= 0; undef means 0.25 * mod. Default: undef
//   rim_width = radial rim thickness from the root circle outwards [mm], > 0; undef means 4 * mod. Default: undef
//   flank_steps = points on each involute flank, an integer >= 2. Default: 12
//   bolt_holes = undef/0 for none, or [count, diameter (mm), circle_diameter (mm, optional), angle (deg, optional)]. Default: undef
//   space_profile = undef for the involute, or one tooth space as in hd_circular_spline_points(); the root radius is then its last row's. Default: undef
// Example(2D): A 30 tooth ring, module 2.
//   hd_circular_spline2d(mod = 2, teeth = 30, profile_shift = 0.5, rim_width = 6);
// Example(2D): With backlash, extra clearance and six bolt holes.
//   hd_circular_spline2d(mod = 2, teeth = 30, profile_shift = 0.5, backlash = 0.1,
//                     clearance = 0.8, rim_width = 8, bolt_holes = [6, 3]);
// Example(2D,Big): The circular spline of the paper's drive: m = 0.8, z = 206, x = 1.20663, rim 5 mm.
//   hd_circular_spline2d(mod = 0.8, teeth = 206, pressure_angle = 20, profile_shift = 1.20663,
//                     rim_width = 5, bolt_holes = [12, 2.5]);
// Example(2D,Med,Render): A close-up of the same ring near +x (a 2D intersection): spaces, crests and a bolt hole.
//   intersection() {
//       hd_circular_spline2d(mod = 0.8, teeth = 206, pressure_angle = 20, profile_shift = 1.20663,
//                         rim_width = 5, bolt_holes = [12, 2.5]);
//       translate([81, -4]) square([10, 8]);
//   }
module hd_circular_spline2d(mod, teeth, pressure_angle=20, profile_shift=0, backlash=0,
                         clearance=undef, rim_width=undef, flank_steps=12, bolt_holes=undef, space_profile=undef) {
    assert(is_undef(space_profile)
           ? _hd_cs_check_gear(mod, teeth, pressure_angle, profile_shift, backlash, clearance,
                            flank_steps, "hd_circular_spline2d()")
           : _hd_cs_check_profile(mod, teeth, backlash, flank_steps, space_profile, "hd_circular_spline2d()"));
    assert(_hd_cs_check_rim(rim_width, "hd_circular_spline2d()"));
    rf = is_undef(space_profile) ? hd_internal_root_radius(mod, teeth, profile_shift, clearance)
                                 : space_profile[len(space_profile) - 1][0];
    R = rf + _hd_cs_rim(mod, rim_width);
    holes = _hd_cs_bolt_holes(bolt_holes, rf, R, "hd_circular_spline2d()");
    n_out = $fn > 0 ? max(3, $fn) : max(2 * teeth, _hd_cs_fragments(R));
    n_hole = _hd_cs_hole_sides(holes[1]);
    difference() {
        circle(r = R, $fn = n_out);
        polygon(hd_circular_spline_points(mod, teeth, pressure_angle, profile_shift, backlash,
                                       clearance, flank_steps, space_profile));
        if (holes[0] > 0)
            for (i = [0:holes[0] - 1])
                rotate(holes[3] + 360 * i / holes[0])
                    translate([holes[2] / 2, 0]) circle(d = holes[1], $fn = n_hole);
    }
}


// Module: hd_circular_spline()
// Synopsis: The circular spline as a 3D part: one linear_extrude() of hd_circular_spline2d().
// Topics: Gears, Internal Gears, Harmonic Drive
// See Also: hd_circular_spline2d(), hd_circular_spline_points(), hd_circular_spline_outer_radius()
// Usage:
//   hd_circular_spline(mod, teeth, [pressure_angle=], [profile_shift=], [backlash=], [clearance=], width=, [rim_width=], [bolt_holes=], [flank_steps=], [center=], [space_profile=]);
// Description:
//   Makes the ring gear as a solid of face width `width` along z: a single
//   linear_extrude() of hd_circular_spline2d(), with the bolt holes (axial,
//   through the rim) already cut in 2D, so no 3D boolean is ever needed and
//   CGAL renders and exports it quickly.  It stands on z = 0 (up to
//   z = width), or is centred on z = 0 with `center = true`.
//   .
//   Pass `width` by name: it comes after the optional gear arguments.  The
//   meaning of every other argument, and its signs (backlash widens the
//   spaces, clearance enlarges the root radius), is that of hd_circular_spline2d().
// Arguments:
//   mod = module m [mm], > 0.
//   teeth = number of teeth z of the ring, an integer >= 3.
//   ---
//   pressure_angle = standard pressure angle [deg], 0 < pressure_angle < 45. Default: 20
//   profile_shift = profile shift coefficient x [-], positive away from the centre. Default: 0
//   backlash = backlash along the pitch circle [mm], >= 0; widens the tooth spaces. Default: 0
//   clearance = radial root clearance [mm], >= 0; undef means 0.25 * mod. Default: undef
//   width = face width along z [mm], > 0. Required.
//   rim_width = radial rim thickness from the root circle outwards [mm], > 0; undef means 4 * mod. Default: undef
//   bolt_holes = undef/0 for none, or [count, diameter (mm), circle_diameter (mm, optional), angle (deg, optional)]; axial through-holes. Default: undef
//   flank_steps = points on each involute flank, an integer >= 2. Default: 12
//   center = if true, centre the part on z = 0 instead of standing on it. Default: false
//   space_profile = undef for the involute, or one tooth space as in hd_circular_spline_points(). Default: undef
// Example(3D): A 30 tooth ring, module 2, 8 mm wide, with six bolt holes.
//   hd_circular_spline(mod = 2, teeth = 30, profile_shift = 0.5, width = 8, rim_width = 8,
//                   bolt_holes = [6, 3]);
// Example(3D,Big): The paper's circular spline: m = 0.8, z = 206, x = 1.20663, 10 mm wide.
//   hd_circular_spline(mod = 0.8, teeth = 206, profile_shift = 1.20663, width = 10, rim_width = 5);
module hd_circular_spline(mod, teeth, pressure_angle=20, profile_shift=0, backlash=0, clearance=undef,
                       width, rim_width=undef, bolt_holes=undef, flank_steps=12, center=false, space_profile=undef) {
    assert(is_num(width) && width > 0,
           str("hd_circular_spline(): width must be given as a number > 0 (face width along z, mm), got ", width));
    assert(is_bool(center), str("hd_circular_spline(): center must be true or false, got ", center));
    linear_extrude(height = width, center = center)
        hd_circular_spline2d(mod = mod, teeth = teeth, pressure_angle = pressure_angle,
                          profile_shift = profile_shift, backlash = backlash, clearance = clearance,
                          rim_width = rim_width, flank_steps = flank_steps, bolt_holes = bolt_holes,
                          space_profile = space_profile);
}


// ---------------------------------------------------------------------------
// Internal helpers (not part of the public interface).

// One tooth space followed by the crest of the next ring tooth, as [radius, angle(deg)]
// pairs, space centred on angle 0. Same sampling as generator.involute.InternalGear.outline.
function _hd_cs_space_polar(mod, teeth, pressure_angle, profile_shift, backlash, clearance, flank_steps) =
    let(rb = hd_base_radius(mod, teeth, pressure_angle),
        ra = hd_internal_tip_radius(mod, teeth, profile_shift),
        rf = hd_internal_root_radius(mod, teeth, profile_shift, clearance),
        psi_b = _hd_cs_base_half_angle(mod, teeth, pressure_angle, profile_shift, backlash),
        n = flank_steps,
        rho = hd_involute_roll_radii(rb, ra, rf, n),
        psi = [for (p = rho) hd_involute_half_angle(p, rb, psi_b)],
        psi_root = hd_involute_half_angle(rf, rb, psi_b),
        psi_tip = hd_involute_half_angle(ra, rb, psi_b),
        k_root = max(2, floor(n / 4)),
        k_tip = max(2, floor(n / 2)),
        pitch = 360 / teeth,
        m = len(rho))
    concat(
        [for (i = [0:m - 1]) [rho[i], -psi[i]]],                                      // -psi flank, tip -> root
        [for (i = [1:k_root]) [rf, -psi_root + 2 * psi_root * i / (k_root + 1)]],      // root arc
        [for (i = [m - 1:-1:0]) [rho[i], psi[i]]],                                    // +psi flank, root -> tip
        [for (i = [1:k_tip]) [ra, psi_tip + (pitch - 2 * psi_tip) * i / (k_tip + 1)]]  // crest arc
    );

// One tooth space from space_profile rows [rho, psi(deg)] (tip -> root), then the crest, as
// [radius, angle(deg)] pairs like _hd_cs_space_polar(); psi widened by backlash / (2 r).
// The same points as generator.model.space_outline.
function _hd_cs_profile_polar(mod, teeth, backlash, flank_steps, rows) =
    let(widen = backlash / (mod * teeth) * 180 / PI,
        m = len(rows),
        rho = [for (q = rows) q[0]],
        psi = [for (q = rows) q[1] + widen],
        rf = rho[m - 1], ra = rho[0],
        k_root = max(2, floor(flank_steps / 4)),
        k_tip = max(2, floor(flank_steps / 2)),
        pitch = 360 / teeth)
    concat(
        [for (i = [0:m - 1]) [rho[i], -psi[i]]],                                          // -psi flank, tip -> root
        [for (i = [1:k_root]) [rf, -psi[m - 1] + 2 * psi[m - 1] * i / (k_root + 1)]],      // root arc
        [for (i = [m - 1:-1:0]) [rho[i], psi[i]]],                                        // +psi flank, root -> tip
        [for (i = [1:k_tip]) [ra, psi[0] + (pitch - 2 * psi[0]) * i / (k_tip + 1)]]        // crest arc
    );

// The checks of a space_profile ring: the gear's numbers, the rows' shape, open at the root,
// ring teeth of positive thickness at the tip.
function _hd_cs_check_profile(mod, teeth, backlash, flank_steps, rows, who) =
    assert(_hd_check_mod_teeth(mod, teeth, who))
    assert(is_num(backlash) && backlash >= 0,
           str(who, ": backlash must be a number >= 0 (mm along the pitch circle; it widens the tooth spaces), got ",
               backlash))
    assert(is_num(flank_steps) && flank_steps == floor(flank_steps) && flank_steps >= 2,
           str(who, ": flank_steps must be an integer >= 2 (points per flank), got ", flank_steps))
    assert(is_list(rows) && len(rows) >= 2
           && len([for (q = rows) if (is_list(q) && len(q) == 2 && is_num(q[0]) && is_num(q[1])) 1]) == len(rows),
           str(who, ": space_profile must be a list of at least two [radius, half-angle] rows (mm, deg), got ", rows))
    assert(rows[0][0] > 0 && len([for (i = [1:len(rows) - 1]) if (rows[i][0] <= rows[i - 1][0]) i]) == 0,
           str(who, ": space_profile's radii must be > 0 and strictly increasing from the tip circle to the root"))
    let(widen = backlash / (mod * teeth) * 180 / PI,
        psi_root = rows[len(rows) - 1][1] + widen,
        psi_tip = rows[0][1] + widen)
    assert(psi_root > 0,
           str(who, ": the tooth spaces close at the root radius ", rows[len(rows) - 1][0],
               " mm (space half-angle there ", psi_root, " deg, must be > 0)"))
    assert(psi_tip < 180 / teeth,
           str(who, ": the ring teeth come to a point before the tip radius ", rows[0][0],
               " mm (space half-angle there ", psi_tip, " deg, must be < 180/teeth = ", 180 / teeth,
               " deg); lower backlash"))
    true;

// Half-angle of a tooth space on the base circle [deg]: e / (2 r) + inv(alpha0).
function _hd_cs_base_half_angle(mod, teeth, pressure_angle, profile_shift, backlash) =
    (hd_pitch_space(mod, pressure_angle, profile_shift, backlash) / (2 * hd_pitch_radius(mod, teeth))
     + hd_involute(pressure_angle)) * 180 / PI;

function _hd_cs_rim(mod, rim_width) = is_undef(rim_width) ? 4 * mod : rim_width;

// OpenSCAD's own facet count for a circle of radius r from $fa and $fs.  The same rule as
// _hd_frag() in _hd_common.scad, kept here so that circular_spline.scad and involute.scad
// alone stay a self-contained folder.
function _hd_cs_fragments(r) = ceil(max(min(360 / $fa, r * 2 * PI / $fs), 5));

// The sides of a bolt hole of diameter d: $fn, else at least 24 (OpenSCAD's count from $fa/$fs if more).
function _hd_cs_hole_sides(d) = $fn > 0 ? max(3, $fn) : max(24, _hd_cs_fragments(d / 2));

// The width across the flats of a bolt hole of diameter d as drawn: d cos(180 / sides), its corners on
// the circle (the part files' asserts hold it against the screws that pass the rim).
function _hd_cs_hole_flats(d) = d * cos(180 / _hd_cs_hole_sides(d));

function _hd_cs_check_rim(rim_width, who) =
    assert(is_undef(rim_width) || (is_num(rim_width) && rim_width > 0),
           str(who, ": rim_width must be undef (4 * mod) or a number > 0 (mm, radial, from the root circle out), got ",
               rim_width))
    true;

// All gear checks, including the shape checks that need the radii.  mod, teeth and
// pressure_angle use involute.scad's checks; the other four keep their own, longer
// messages here (involute.scad's _hd_check_num/_backlash/_clearance/_steps word them
// more briefly, and the messages must not change).
function _hd_cs_check_gear(mod, teeth, pressure_angle, profile_shift, backlash, clearance, flank_steps, who) =
    assert(_hd_check_mod_teeth(mod, teeth, who))
    assert(_hd_check_pressure_angle(pressure_angle, who))
    assert(is_num(profile_shift), str(who, ": profile_shift must be a number (x, dimensionless), got ", profile_shift))
    assert(is_num(backlash) && backlash >= 0,
           str(who, ": backlash must be a number >= 0 (mm along the pitch circle; it widens the tooth spaces), got ",
               backlash))
    assert(is_undef(clearance) || (is_num(clearance) && clearance >= 0),
           str(who, ": clearance must be undef (0.25 * mod) or a number >= 0 (mm, radial; it enlarges the root radius), got ",
               clearance))
    assert(is_num(flank_steps) && flank_steps == floor(flank_steps) && flank_steps >= 2,
           str(who, ": flank_steps must be an integer >= 2 (points per flank), got ", flank_steps))
    let(r = hd_pitch_radius(mod, teeth),
        rb = hd_base_radius(mod, teeth, pressure_angle),
        ra = hd_internal_tip_radius(mod, teeth, profile_shift),
        rf = hd_internal_root_radius(mod, teeth, profile_shift, clearance),
        x_min = 1 - teeth * (1 - cos(pressure_angle)) / 2)
    assert(ra >= rb,
           str(who, ": tip radius r + mod*(profile_shift - 1) = ", ra, " mm is below the base radius ", rb,
               " mm (no involute there); need profile_shift >= ", x_min, " for teeth = ", teeth,
               ", or more teeth, got profile_shift = ", profile_shift))
    let(psi_b = _hd_cs_base_half_angle(mod, teeth, pressure_angle, profile_shift, backlash),
        psi_root = hd_involute_half_angle(rf, rb, psi_b),
        psi_tip = hd_involute_half_angle(ra, rb, psi_b))
    assert(psi_root > 0,
           str(who, ": the tooth spaces close before the root radius ", rf,
               " mm (space half-angle there ", psi_root,
               " deg, must be > 0); lower profile_shift or clearance, or raise backlash"))
    assert(psi_tip < 180 / teeth,
           str(who, ": the ring teeth come to a point before the tip radius ", ra,
               " mm (space half-angle there ", psi_tip, " deg, must be < 180/teeth = ", 180 / teeth,
               " deg); lower backlash or profile_shift"))
    true;

// Normalised bolt hole spec [count, diameter, circle_diameter, angle] ([0, 0, 0, 0] for none),
// checked against the rim between the root radius rf and the outside radius R.
function _hd_cs_bolt_holes(spec, rf, R, who) =
    is_undef(spec) || spec == 0 ? [0, 0, 0, 0] :
    assert(is_list(spec) && len(spec) >= 2 && len(spec) <= 4,
           str(who, ": bolt_holes must be undef, 0 or [count, diameter, circle_diameter, angle] ",
               "(the last two optional), got ", spec))
    let(count = spec[0], d = spec[1],
        cd = len(spec) >= 3 && !is_undef(spec[2]) ? spec[2] : rf + R,
        angle = len(spec) >= 4 && !is_undef(spec[3]) ? spec[3] : 0)
    assert(is_num(count) && count == floor(count) && count >= 1,
           str(who, ": bolt_holes count must be an integer >= 1, got ", count))
    assert(is_num(d) && d > 0, str(who, ": bolt_holes diameter must be a number > 0 (mm), got ", d))
    assert(is_num(cd) && cd > 0,
           str(who, ": bolt_holes circle_diameter must be a number > 0 (mm), got ", cd))
    assert(is_num(angle), str(who, ": bolt_holes angle must be a number (deg), got ", angle))
    assert(d < R - rf,
           str(who, ": bolt holes of diameter ", d, " mm do not fit in the rim, which is only ", R - rf,
               " mm wide (radius ", rf, " to ", R, " mm): use holes smaller than ", R - rf,
               " mm or a wider rim_width"))
    assert(cd / 2 - d / 2 > rf && cd / 2 + d / 2 < R,
           str(who, ": bolt holes of diameter ", d, " mm on circle_diameter ", cd,
               " mm leave the rim; need ", 2 * rf + d, " < circle_diameter < ", 2 * R - d,
               " mm (rim from radius ", rf, " to ", R, " mm)"))
    assert(count == 1 || cd * sin(180 / count) > d,
           str(who, ": ", count, " bolt holes of diameter ", d, " mm overlap on circle_diameter ", cd,
               " mm; need diameter < ", cd * sin(180 / count), " mm or fewer holes"))
    [count, d, cd, angle];
