//////////////////////////////////////////////////////////////////////
// LibFile: coupons.scad
//   Fit-test coupons for the hdgear printed kit: small flat parts, printed
//   in minutes before the long prints, each with the fit the kit uses in the
//   middle and 0.1 mm tighter and looser beside it, so that a maker can pick
//   the printing.* allowance that fits their printer (docs/printing.md says
//   which coupon sets which field).  The variants run left to right from the
//   tightest to the loosest; the kit's own size is marked by a notch in the
//   plate's front edge.  Each coupon is one linear_extrude() of a 2D shape
//   (the plate, the bores) or one polyhedron() where its holes step (the
//   pegs on the bearing coupon, the screw coupon's nut traps): no CGAL 3D
//   boolean.  Lengths in mm.
// Includes:
//   include <coupons.scad>
// FileGroup: hdgear
// FileSummary: Fit-test coupons: bearing seats and journals, centring rings, input bore, screw hole and nut trap, teeth.
//////////////////////////////////////////////////////////////////////

include <_hd_common.scad>
use <wave_generator.scad>   // the wave generator's set-screw clamp, for hd_coupon_clamp()


// Section: Coupons


// Module: hd_coupon_plate()
// Synopsis: A plate with one hole per variant, left to right, the middle one marked by a notch.
// Topics: Harmonic Drive, Fit test
// See Also: hd_coupon_bearing(), hd_coupon_screw()
// Usage:
//   hd_coupon_plate(pitch, count, thickness, width) HOLE2D;
// Description:
//   A plate `thickness` high, `count` x `pitch` long and `width` wide, with
//   the children (a 2D hole drawn at the origin) cut at x = 0, pitch, ...;
//   `$idx` is the variant's index (0 the tightest) for the children to pick
//   their size.  A 1 mm notch in the front edge under the middle variant.
// Arguments:
//   pitch = distance between the holes [mm].
//   count = number of variants.
//   thickness = plate thickness [mm].
//   width = plate width [mm].
// Example(3D): Three 5 mm holes, 0.1 mm apart in size.
//   hd_coupon_plate(12, 3, 4, 12) circle(d = 4.9 + 0.1 * $idx, $fn = 32);
module hd_coupon_plate(pitch, count, thickness, width) {
    assert(_hd_pos(pitch) && _hd_pos(thickness) && _hd_pos(width) && count >= 1,
           "hd_coupon_plate(): pitch, thickness and width must be > 0, count >= 1");
    linear_extrude(height = thickness, convexity = 4) difference() {
        translate([-pitch / 2, -width / 2]) square([count * pitch, width]);
        for (i = [0:count - 1]) let($idx = i) translate([i * pitch, 0]) children();
        translate([floor(count / 2) * pitch, -width / 2]) rotate(45) square(1, center = true);
    }
}


// Module: hd_coupon_bearing()
// Synopsis: Bearing seats and journals at three fits: a plate with seat holes and pegs standing on it.
// Topics: Harmonic Drive, Fit test
// Usage:
//   hd_coupon_bearing(seats, journals, thickness, journal_height);
// Description:
//   A plate with one seat hole per entry of `seats` (diameters, tightest
//   first) in a row, and beside them (in a second row) one journal peg per
//   entry of `journals`, `journal_height` high.  Push the bearing into each
//   seat and onto each peg: the kit's fit is the one that holds it firmly by
//   hand.  One polyhedron (the plate with the seat holes, the pegs on it).
// Arguments:
//   seats = seat diameters [mm].
//   journals = journal (peg) diameters [mm].
//   thickness = plate thickness [mm] (the seat's depth).
//   journal_height = peg height above the plate [mm].
// Example(3D): A 608's seats (21.95, 22.05, 22.15) and pegs (7.85, 7.95, 8.05).
//   hd_coupon_bearing([21.95, 22.05, 22.15], [7.85, 7.95, 8.05], 5, 6, $fn = 48);
module hd_coupon_bearing(seats, journals, thickness, journal_height) {
    assert(len(seats) == len(journals) && len(seats) >= 1, "hd_coupon_bearing(): one journal per seat");
    n = len(seats);
    pitch = max(seats) + 4;
    row = max(journals) + 6;
    t = thickness;
    zt = thickness + journal_height;
    outline = _hd_coupon_outline([-pitch / 2, -row], [n * pitch - pitch / 2, pitch], floor(n / 2) * pitch);
    seat = [for (i = [0:n - 1]) _hd_circle_pts(seats[i] / 2, _hd_frag(seats[i] / 2), [i * pitch, pitch / 2])];
    peg = [for (i = [0:n - 1]) _hd_circle_pts(journals[i] / 2, _hd_frag(journals[i] / 2), [i * pitch, -row / 2])];
    // rings: plate 0, 1; per seat its hole at 0 and t; per peg its foot at t and its top
    rings = concat([[outline, 0], [outline, t]], [for (c = seat) each [[c, 0], [c, t]]],
                   [for (c = peg) each [[c, t], [c, zt]]]);
    off = _hd_offsets([for (r = rings) r[0]]);
    loop = function(r) _hd_ring_loop(rings, off, r);
    _hd_polyhedron(rings, concat(
        [_hd_flip(_hd_face(loop(0), [for (i = [0:n - 1]) loop(2 + 2 * i)])),
         _hd_face(loop(1), concat([for (i = [0:n - 1]) loop(3 + 2 * i)], [for (i = [0:n - 1]) loop(2 + 2 * n + 2 * i)]))],
        [for (i = [0:n - 1]) loop(3 + 2 * n + 2 * i)[0]],                                   // the pegs' tops
        _hd_wall(off[0], off[1], len(outline)),
        [for (i = [0:n - 1]) each _hd_wall(off[2 + 2 * i], off[3 + 2 * i], len(seat[i]), hole=true)],
        [for (i = [0:n - 1]) each _hd_wall(off[2 + 2 * n + 2 * i], off[3 + 2 * n + 2 * i], len(peg[i]))]));
}


// Module: hd_coupon_screw()
// Synopsis: Screw clearance holes with nut traps at three sizes.
// Topics: Harmonic Drive, Fit test
// Usage:
//   hd_coupon_screw(holes, nut_flats, thickness, nut_depth);
// Description:
//   A plate with one clearance hole per entry of `holes` and under each a
//   hexagonal nut trap of the matching `nut_flats` (across flats), `nut_depth`
//   deep, open on the bed face, as in the kit's output hub (each hole smaller
//   than its trap).  The screw should pass freely; the nut should press in
//   and not turn.  One polyhedron.
// Arguments:
//   holes = hole diameters [mm].
//   nut_flats = nut trap sizes across flats [mm], one per hole.
//   thickness = plate thickness [mm].
//   nut_depth = nut trap depth [mm] (< thickness).
// Example(3D): M3: holes 3.3, 3.4, 3.5 and traps 5.6, 5.7, 5.8.
//   hd_coupon_screw([3.3, 3.4, 3.5], [5.6, 5.7, 5.8], 5, 2.6, $fn = 32);
module hd_coupon_screw(holes, nut_flats, thickness, nut_depth) {
    assert(len(holes) == len(nut_flats) && nut_depth < thickness, "hd_coupon_screw(): one trap per hole, nut_depth < thickness");
    ok = assert(len([for (i = [0:len(holes) - 1]) if (!(holes[i] < nut_flats[i])) 1]) == 0,
                "hd_coupon_screw(): each hole must be smaller than its nut trap (across flats)");
    n = len(holes);
    pitch = max(nut_flats) + 5;
    outline = _hd_coupon_outline([-pitch / 2, -pitch / 2], [n * pitch - pitch / 2, pitch / 2], floor(n / 2) * pitch);
    trap = [for (i = [0:n - 1]) _hd_circle_pts(nut_flats[i] / sqrt(3), 6, [i * pitch, 0], 30)];
    hole = [for (i = [0:n - 1]) _hd_circle_pts(holes[i] / 2, _hd_frag(holes[i] / 2), [i * pitch, 0])];
    // rings: plate 0, 1; per variant the trap at 0 and nut_depth, the hole at nut_depth and thickness
    rings = concat([[outline, 0], [outline, thickness]],
                   [for (i = [0:n - 1]) each [[trap[i], 0], [trap[i], nut_depth], [hole[i], nut_depth], [hole[i], thickness]]]);
    off = _hd_offsets([for (r = rings) r[0]]);
    loop = function(r) _hd_ring_loop(rings, off, r);
    _hd_polyhedron(rings, concat(
        [_hd_flip(_hd_face(loop(0), [for (i = [0:n - 1]) loop(2 + 4 * i)])),
         _hd_face(loop(1), [for (i = [0:n - 1]) loop(5 + 4 * i)])],
        [for (i = [0:n - 1]) _hd_flip(_hd_face(loop(3 + 4 * i), [loop(4 + 4 * i)]))],       // the traps' ceilings
        _hd_wall(off[0], off[1], len(outline)),
        [for (i = [0:n - 1]) let(r = 2 + 4 * i) each concat(_hd_wall(off[r], off[r + 1], 6, hole=true),
                                                              _hd_wall(off[r + 2], off[r + 3], len(hole[i]), hole=true))]));
}


// Module: hd_coupon_bore()
// Synopsis: Input bores (D-bores or hexagon sockets) at three sizes.
// Topics: Harmonic Drive, Fit test
// Usage:
//   hd_coupon_bore(bores, thickness, [bore_flats=], [hexes=]);
// Description:
//   A plate with one input hole per variant: a bore of `bores[i]` with a
//   D-flat at `bore_flats[i]` from the centre, or with `hexes` a hexagon
//   socket of `hexes[i]` across flats.  The motor shaft (or the hex key)
//   should slide in without play and without force.
// Arguments:
//   bores = bore diameters [mm] (ignored with hexes).
//   thickness = plate thickness [mm].
//   ---
//   bore_flats = undef, or the D-flats' distances from the centre [mm]. Default: undef
//   hexes = undef, or hexagon sockets across flats [mm]. Default: undef
// Example(3D): 5 mm D-shaft bores.
//   hd_coupon_bore([5.05, 5.15, 5.25], 6, bore_flats = [2.025, 2.075, 2.125], $fn = 32);
module hd_coupon_bore(bores, thickness, bore_flats=undef, hexes=undef) {
    n = is_undef(hexes) ? len(bores) : len(hexes);
    size = is_undef(hexes) ? max(bores) : max(hexes) * 1.16;
    hd_coupon_plate(size + 6, n, thickness, size + 6)
        _hd_bore2d(is_undef(hexes) ? bores[$idx] : 0, is_undef(bore_flats) ? undef : bore_flats[$idx],
                   is_undef(hexes) ? undef : hexes[$idx]);
}


// Module: hd_coupon_rings()
// Synopsis: Bearing seats and journals at their real sizes: short rings side by side, one polyhedron.
// Topics: Harmonic Drive, Fit test
// See Also: hd_coupon_band_ring()
// Usage:
//   hd_coupon_rings(rings, height, wall, flange, flange_height, hole_min);
// Description:
//   One short ring per entry [x, y, diameter, kind, variant, facets] of `rings`, centred at [x, y]: kind 0
//   a seat (a hole of `diameter` in a ring of `wall`), kind 1 a journal (a peg of `diameter` on a
//   flange `flange` wider and `flange_height` high, hollow with `wall` where its hole would be at
//   least `hole_min` across).  Each ring's outer edge (a seat's wall, a journal's flange: never a
//   fitting surface) carries `variant` notches (1 the tightest).  The rings are separate bodies of
//   one polyhedron (no CGAL boolean); they must stay 0.5 mm apart.  The fitting circle (a seat's
//   hole, a journal's peg) has `facets` corners (undef: _hd_frag()'s), those of the part's own
//   circle, starting at 180 deg as rotate_extrude()'s: a ring of a part's size is its polygon.
// Arguments:
//   rings = [[x, y, diameter, kind, variant, facets], ...] [mm].
//   height = height of the rings [mm].
//   wall = a seat ring's wall, a hollow journal's wall [mm].
//   flange = how far a journal's flange reaches out of the peg [mm].
//   flange_height = the flange's height [mm] (the bearing stops on it).
//   hole_min = a hollow journal's smallest hole [mm].
// Example(3D): A 6806 seat and a 608 peg.
//   hd_coupon_rings([[24, 24, 42.05, 0, 2, 120], [60, 24, 7.95, 1, 2, 120]], 5, 3, 2, 1.2, 6, $fn = 64);
module hd_coupon_rings(rings, height, wall, flange, flange_height, hole_min) {
    who = "hd_coupon_rings()";
    n = len(rings);
    ext = function(r) r[2] / 2 + (r[3] == 0 ? wall : flange);
    hole = function(r) r[3] == 0 ? r[2] : r[2] - 2 * wall >= hole_min ? r[2] - 2 * wall : 0;
    ok = assert(n >= 1 && _hd_pos(height) && _hd_pos(wall) && _hd_pos(flange) && _hd_pos(flange_height)
                && flange_height < height, str(who, ": height, wall, flange > 0 and 0 < flange_height < height"))
         assert(len([for (r = rings) if (!(_hd_pos(r[2]) && (r[3] == 0 || r[3] == 1) && r[4] >= 1)) 1]) == 0,
                str(who, ": each ring is [x, y, diameter > 0, kind 0 or 1, variant >= 1]"))
         assert(len([for (i = [0:1:n - 2], j = [i + 1:1:n - 1])
                        if (norm([rings[i][0] - rings[j][0], rings[i][1] - rings[j][1]]) < ext(rings[i]) + ext(rings[j]) + 0.5) 1]) == 0,
                str(who, ": two rings closer than 0.5 mm: a diameter (seat_N, journal_N) beyond what the layout leaves room for"));
    outline = function(r, v, c) _hd_coupon_marked_circle(r, v, c);
    fits = function(r) let(f = len(r) > 5 ? r[5] : undef) _hd_circle_pts(r[2] / 2, _hd_frag(r[2] / 2, f), c = [r[0], r[1]], a0=180);
    function layers(r) = let(c = [r[0], r[1]], h = hole(r), rh = h / 2)
        r[3] == 0 ? let(o = outline(ext(r), r[4], c), i = fits(r))
                    [[o, 0], [o, height], [i, 0], [i, height]]
        : let(f = outline(ext(r), r[4], c), pg = fits(r))
          concat([[f, 0], [f, flange_height], [pg, flange_height], [pg, height]],
                 h > 0 ? [[_hd_circle_pts(rh, _hd_frag(rh), c), 0], [_hd_circle_pts(rh, _hd_frag(rh), c), height]] : []);
    per = [for (r = rings) layers(r)];
    start = [for (k = 0, o = 0; k < n; o = o + len(per[k]), k = k + 1) o];
    all = [for (l = per) each l];
    off = _hd_offsets([for (l = all) l[0]]);
    loop = function(q) _hd_ring_loop(all, off, q);
    m = function(q) len(all[q][0]);
    faces = [for (k = [0:n - 1]) let(s = start[k], nl = len(per[k])) each
        rings[k][3] == 0
        ? concat([_hd_flip(_hd_face(loop(s), [loop(s + 2)])), _hd_face(loop(s + 1), [loop(s + 3)])],
                 _hd_wall(off[s], off[s + 1], m(s)), _hd_wall(off[s + 2], off[s + 3], m(s + 2), hole=true))
        : concat(nl == 6 ? [_hd_flip(_hd_face(loop(s), [loop(s + 4)])), _hd_face(loop(s + 3), [loop(s + 5)])]
                         : [_hd_flip(loop(s)[0]), loop(s + 3)[0]],
                 [_hd_face(loop(s + 1), [loop(s + 2)])],                     // the flange's top
                 _hd_wall(off[s], off[s + 1], m(s)), _hd_wall(off[s + 2], off[s + 3], m(s + 2)),
                 nl == 6 ? _hd_wall(off[s + 4], off[s + 5], m(s + 4), hole=true) : [])];
    _hd_polyhedron(all, faces);
}


// Module: hd_coupon_clamp()
// Synopsis: The wave generator's set-screw clamp round the input bore at three bores: round blocks side by side.
// Topics: Harmonic Drive, Fit test
// See Also: hd_coupon_rings(), hd_wave_generator_cam()
// Usage:
//   hd_coupon_clamp(bores, bore_flats, radius, height, clamp, [gap=]);
// Description:
//   One round block of `radius` and `height` per entry of `bores`, centred at x = 0, 2 radius +
//   gap, ..., each with the input bore bores[i] (a D-bore with bore_flats[i]) and the set-screw
//   clamp `clamp` = [hole, nut_flats, nut_width, nut_offset, screw_z] as hd_wave_generator_cam()
//   cuts it: a square hole along +x through the flat and a slot for the nut, open at the top; or
//   the insert clamp [hole, screw_z] as hd_wave_generator_rollers() cuts it: one square hole for a
//   heat-set insert from the flat out through the rim.
//   Block i carries i + 1 notches on its rim (at 98 deg and on, clear of the slot).  One
//   polyhedron of separate bodies.
// Arguments:
//   bores = input bore diameters [mm].
//   bore_flats = undef, or the D-flats' distances from the centre [mm], one per bore.
//   radius = the blocks' radius [mm].
//   height = the blocks' height [mm].
//   clamp = [hole, nut_flats, nut_width, nut_offset, screw_z], or [hole, screw_z] for an insert [mm].
//   ---
//   gap = space between two blocks [mm]. Default: 3
// Example(3D): A 5 mm D-shaft's clamps with an M3 set screw.
//   hd_coupon_clamp([5.05, 5.15, 5.25], [2.025, 2.075, 2.125], 7.5, 7.0, [3.4, 5.7, 2.6, 3.275, 3.5], $fn = 48);
module hd_coupon_clamp(bores, bore_flats, radius, height, clamp, gap=3) {
    who = "hd_coupon_clamp()";
    n = len(bores);
    ok = assert(n >= 1 && _hd_pos(radius) && _hd_pos(height) && is_num(gap) && gap > 0,
                str(who, ": radius, height and gap must be > 0, one bore at least"))
         assert(is_undef(bore_flats) || len(bore_flats) == n, str(who, ": one bore_flat per bore"));
    pitch = 2 * radius + gap;
    O = [for (i = [0:n - 1]) _hd_coupon_marked_circle(radius, i + 1, [0, 0])];
    B = [for (i = [0:n - 1]) _hd_bore_loop(bores[i], is_undef(bore_flats) ? undef : bore_flats[i])];
    oks = [for (i = [0:n - 1]) _hd_wg_check_clamp(clamp, O[i], B[i], 0, height, who)];
    blocks = [for (i = [0:n - 1]) _hd_wg_clamp_of(O[i], B[i], 0, height, clamp)];
    counts = [for (b = blocks) len([for (r = b[0], p = r[0]) 1])];
    base = [for (k = 0, o = 0; k < n; o = o + counts[k], k = k + 1) o];
    _hd_polyhedron([for (i = [0:n - 1], r = blocks[i][0]) [[for (p = r[0]) p + [i * pitch, 0]], r[1]]],
                   [for (i = [0:n - 1], f = blocks[i][1]) [for (j = f) j + base[i]]]);
}


// Module: hd_coupon_band_ring()
// Synopsis: A short ring whose bore steps through three sizes, tightest at the bed: a centring fit's coupon.
// Topics: Harmonic Drive, Fit test
// See Also: hd_coupon_rings()
// Usage:
//   hd_coupon_band_ring(bores, outside, band);
// Description:
//   A body of revolution `outside` across, `len(bores) * band` high, whose bore is bores[0] from
//   the bed up to `band`, bores[1] above it, and so on (each larger than the one below, so no band
//   overhangs).  A part pushed in from the top goes down to the tightest band that takes it.
//   Rings at rotate_extrude()'s points for the outside's facet count, as hd_housing() and
//   hd_motor_mount() build their bores: the kit's band is the part's own polygon.
// Arguments:
//   bores = bore diameters, from the bed up, increasing [mm].
//   outside = outside diameter [mm].
//   band = height of each band [mm].
// Example(3D): The demo's housing tube at centring clearance 0.1, 0.2 and 0.3 mm.
//   hd_coupon_band_ring([125.38, 125.48, 125.58], 128.68, 2);
module hd_coupon_band_ring(bores, outside, band) {
    nb = len(bores);
    ok = assert(nb >= 1 && _hd_pos(band) && is_num(outside) && max(bores) < outside && min(bores) > 0,
                str("hd_coupon_band_ring(): need 0 < bores < outside and band > 0, got ", bores, ", ", outside, ", ", band))
         assert(len([for (i = [1:1:nb - 1]) if (!(bores[i] > bores[i - 1])) 1]) == 0,
                str("hd_coupon_band_ring(): the bores must grow from the bed up (no band overhangs), got ", bores));
    top = nb * band;
    // counter-clockwise in (r, z): the bed, the outside, the top, down the bore's steps
    profile = concat([[bores[0] / 2, 0], [outside / 2, 0], [outside / 2, top]],
                     [for (i = [nb - 1:-1:0]) each concat([[bores[i] / 2, (i + 1) * band]], i > 0 ? [[bores[i] / 2, i * band]] : [])]);
    n = _hd_frag(outside / 2);
    rings = _hd_revolve_rings(profile, n);
    off = _hd_offsets([for (r = rings) r[0]]);
    np = len(profile);
    _hd_polyhedron(rings, [for (i = [0:np - 1]) each _hd_wall(off[i], off[(i + 1) % np], n)]);
}


// Section: Internal helpers


// The coupons' plate outline, counter-clockwise: the rectangle from lo to hi with the notch
// that marks the kit's own variant, a 1 mm square turned 45 deg centred at x = notch on the
// front edge (y = lo[1]) -- the outline of hd_coupon_plate()'s 2D difference.
function _hd_coupon_outline(lo, hi, notch) =
    let(h = sqrt(2) / 2)
    [lo, [notch - h, lo[1]], [notch, lo[1] + h], [notch + h, lo[1]], [hi[0], lo[1]], hi, [lo[0], hi[1]]];

// A circle's outline (counter-clockwise, _hd_frag(r) points about c) with v notches 0.8 mm deep: the
// vertices nearest 98, 106, 114, ... deg pulled in (off the bounding box's extremes at 0, 90, 180 deg).
function _hd_coupon_marked_circle(r, v, c) =
    let(m = _hd_frag(r), pts = _hd_circle_pts(r, m, c), marks = [for (j = [0:1:v - 1]) round((98 + 8 * j) / 360 * m) % m])
    [for (i = [0:m - 1]) len([for (k = marks) if (k == i) 1]) > 0 ? c + (pts[i] - c) * (r - 0.8) / r : pts[i]];
