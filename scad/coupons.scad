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
// FileSummary: Fit-test coupons: bearing seat and journal, input bore, screw hole and nut trap, teeth.
//////////////////////////////////////////////////////////////////////

include <_hd_common.scad>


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


// Section: Internal helpers


// The coupons' plate outline, counter-clockwise: the rectangle from lo to hi with the notch
// that marks the kit's own variant, a 1 mm square turned 45 deg centred at x = notch on the
// front edge (y = lo[1]) -- the outline of hd_coupon_plate()'s 2D difference.
function _hd_coupon_outline(lo, hi, notch) =
    let(h = sqrt(2) / 2)
    [lo, [notch - h, lo[1]], [notch, lo[1] + h], [notch + h, lo[1]], [hi[0], lo[1]], hi, [lo[0], hi[1]]];
