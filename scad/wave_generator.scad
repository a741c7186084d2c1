//////////////////////////////////////////////////////////////////////
// LibFile: wave_generator.scad
//   Printable wave generators for the hdgear strain wave (harmonic) gears.
//   The hdgear Python generator computes the geometry (cam profile, roller
//   or disk centres and sizes) from the gear set and passes the numbers in;
//   these modules only turn them into parts:
//   .
//   * hd_wave_generator_cam(): an elliptical or cosine cam from its 2D profile
//     (the plug inside a flexible thin-section bearing, or a plain cam the
//     flexspline slides on), minus an input bore with an optional D-flat, or
//     a hexagon socket for a hand crank.  One linear_extrude() of a 2D
//     difference.
//   * hd_wave_generator_rollers(): the carrier of a roller (e.g. four-roller)
//     wave generator: a plate covering the roller axles, with press-fit pegs
//     for the bearings (or through-holes for metal axles).  The bearings are
//     shown in preview only, as `%` ghosts.
//   * hd_wave_generator_disks(): the eccentric hub of a dual-disk wave
//     generator: two eccentric journals, one per axial layer, for the two
//     bearings whose outer races are the disks, with a spacer collar
//     between them.  The bearings are `%` ghosts.
//   * every one of them optionally with a set-screw clamp (`clamp`): a square
//     hole through the bore's D-flat and a slot for the screw's nut, in the
//     cam's own width, in a boss among the roller carrier's pegs, or beside a
//     key pocket at the dual-disk hub's end away from the motor; still one
//     polyhedron (slabs whose loops share their vertices).
//   * hd_wave_generator_spacer(): a plain (optionally chamfered) tube for the
//     axial stack, e.g. between the flexspline's hub and the wave
//     generator.  One extrusion (or rotate_extrude()).
//   .
//   Render cost (OpenSCAD 2021.01): no part uses a 3D boolean, which CGAL
//   would spend about 0.5 s on per solid.  The cam, the hole-type roller
//   plate and the spacer are one extrusion each; the peg-type roller carrier
//   and the disk hub are one polyhedron each, built by the private helpers
//   of _hd_common.scad (horizontal faces with keyhole bridges around their
//   holes, vertical walls).  Each renders in about 0.1 s, within 2x of the
//   same mesh written out as one literal polyhedron (`make bench`).
//   .
//   Lengths in mm, angles in degrees.  The bore shape is shared by the
//   three wave generator modules (the spacer has a plain `inside` diameter):
//   a circle of diameter `bore`; with `bore_flat`, a D-bore cut
//   flat at distance `bore_flat` from the centre on the +x side (a motor
//   shaft's flat); circles follow `$fn`, `$fa`, `$fs`.  The file holds
//   functions and modules only, so it can be included anywhere; it includes
//   the private helpers of _hd_common.scad from its own folder.
// Includes:
//   include <wave_generator.scad>
// FileGroup: hdgear
// FileSummary: Printable wave generators: cam, roller carrier, dual-disk eccentric hub.
//////////////////////////////////////////////////////////////////////

include <_hd_common.scad>


// Section: Wave generators


// Module: hd_wave_generator_cam()
// Synopsis: A cam wave generator from its 2D profile, minus a (D-)bore or a hexagon socket; one extrusion.
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_bore2d(), hd_wave_generator_cam_wall()
// Usage:
//   hd_wave_generator_cam(profile, width, bore, [bore_flat=], [hex=], [gap=], [clamp=]);
// Description:
//   Extrudes `profile` (the cam's closed outline, e.g. an ellipse or the
//   cosine cam r = r0 + w0 cos(2 theta) computed by the generator) from
//   z = 0 to z = width, with a through-hole at the origin: the input bore
//   (a circle, or a D-bore with `bore_flat`), or instead, with `hex`, a
//   hexagon socket of that size across flats (two flats parallel to the x
//   axis) for a hex key or a hand crank.  It is one linear_extrude() of a 2D
//   difference, so it renders in a fraction of a second.
//   .
//   With `gap` > 0 the profile is first offset inwards by `gap` (a 2D
//   offset(delta = -gap)): the radial room for a printed race, a
//   thin-section bearing, or a running clearance to the flexspline.
//   .
//   The hole must lie inside the profile with some material around it; the
//   module asserts that the thinnest wall between hole and (offset) profile,
//   hd_wave_generator_cam_wall(profile, bore, bore_flat, hex) - gap, is positive.
//   .
//   With `clamp` the cam clamps itself onto the motor shaft: a square hole for
//   a set screw along +x at height screw_z, from the bore's D-flat out to the
//   cam's rim, through a slot for the screw's nut (open at the top face, its
//   floor under the nut's lower corner, 2 nut_flats / (2 sqrt(3)) below the
//   screw).  The part is then one polyhedron of four slabs whose loops share
//   their vertices (no 3D boolean); the hole's flat roof is a short bridge.
// Arguments:
//   profile = the cam's closed outline, a list of >= 3 [x, y] points [mm] around the origin.
//   width = axial width of the cam [mm], > 0.
//   bore = diameter of the input bore [mm], > 0; 0 or undef when `hex` is given.
//   ---
//   bore_flat = undef for a round bore, or the distance from the bore centre to the D-flat [mm], 0 < bore_flat < bore / 2. Default: undef
//   hex = undef, or the size across flats of a hexagon socket [mm], > 0, used instead of the bore. Default: undef
//   gap = inward offset of the profile [mm], >= 0. Default: 0
//   clamp = undef, or the set-screw clamp [hole, nut_flats, nut_width, nut_offset, screw_z] [mm] (or [hole, screw_z]: a heat-set insert's square hole through the rim, as hd_wave_generator_rollers()): the square hole's side, the nut slot's width and thickness, its inner face's distance from the axis (more than the bore's reach along +x), the screw axis's height (the slot inside the cam). Default: undef
// Example(3D): A cam clamped on a 5 mm D-shaft with an M3 set screw and nut.
//   ell = [for (i = [0:179]) [20.6 * cos(2 * i), 19.4 * sin(2 * i)]];
//   hd_wave_generator_cam(ell, width = 8, bore = 5.15, bore_flat = 2.075, clamp = [3.4, 5.7, 2.6, 3.3, 4], $fn = 48);
// Example(3D): An elliptical cam, semi-axes 20.6 and 19.4 mm, with a 5 mm D-bore (flat at 2 mm).
//   ell = [for (i = [0:179]) [20.6 * cos(2 * i), 19.4 * sin(2 * i)]];
//   hd_wave_generator_cam(ell, width = 8, bore = 5, bore_flat = 2, $fn = 48);
// Example(3D): A cosine cam with a 6 mm hexagon socket for a hand crank.
//   cam = [for (i = [0:179]) let(a = 2 * i) (20 + 0.6 * cos(2 * a)) * [cos(a), sin(a)]];
//   hd_wave_generator_cam(cam, width = 8, bore = 0, hex = 6);
module hd_wave_generator_cam(profile, width, bore, bore_flat=undef, hex=undef, gap=0, clamp=undef) {
    who = "hd_wave_generator_cam()";
    // checks as assignments: OpenSCAD evaluates a module's assignments before its statements
    ok = assert(_hd_is_path(profile), str(who, ": profile must be a closed list of at least 3 [x, y] points (mm)"))
         assert(_hd_pos(width), str(who, ": width must be a number > 0 (mm), got ", width))
         assert(is_num(gap) && gap >= 0, str(who, ": gap must be a number >= 0 (mm, inward offset), got ", gap))
         _hd_wg_check_bore(bore, bore_flat, hex, who);
    wall = hd_wave_generator_cam_wall(profile, bore, bore_flat, hex) - gap;
    ok2 = assert(wall > 0, str(who, ": the ", is_undef(hex) ? "bore" : "hex socket", " must lie inside the profile; ",
                               "the thinnest wall around it is ", wall, " mm")) true;
    if (is_undef(clamp))
        linear_extrude(height = width, convexity = 4)
            difference() {
                if (gap > 0) offset(delta = -gap) polygon(profile); else polygon(profile);
                hd_wave_generator_bore2d(bore, bore_flat, hex);
            }
    else {   // the clamp runs through the cam itself: one polyhedron of its slabs
        O = _hd_wg_offset(profile, gap);
        B = _hd_bore_loop(bore, bore_flat, hex);
        ok3 = _hd_wg_check_clamp(clamp, O, B, 0, width, who);
        blk = _hd_wg_clamp_of(O, B, 0, width, clamp);
        _hd_polyhedron(blk[0], blk[1]);
    }
}


// Module: hd_wave_generator_rollers()
// Synopsis: Carrier plate of a roller wave generator with press-fit pegs (or axle holes) for the bearings.
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_roller_span(), hd_wave_generator_cam(), hd_wave_generator_disks()
// Usage:
//   hd_wave_generator_rollers(centers, roller_diameter, roller_width, axle_diameter, plate_width, hub_diameter, bore, [bore_flat=], [axle=], [shoulder=], [shoulder_diameter=], [boss_diameter=], [hex=], [clamp=], [clamp_boss=], [pilot=], [peg_recess=], [socket_boss=]);
//   hd_wave_generator_rollers(centers, roller_diameter=, roller_width=, plate_width=, bore=, [bore_flat=], ...);   // axle and hub from the defaults
// Description:
//   The rollers (ball bearings whose outer races roll on the flexspline's
//   inner wall) sit at the 2D `centers`, e.g. the four centres at +-beta
//   about the major axis of a four-roller wave generator.  The carrier is a
//   plate, z in [0, plate_width]: the 2D hull of the hub (a circle of
//   `hub_diameter`) and a boss of `boss_diameter` under each roller, minus
//   the input bore.  The plate stays inside the rollers' footprint, so it
//   cannot touch the flexspline.
//   .
//   With `pilot` each peg gets a screw hole on its axis and ends `peg_recess`
//   below the bearing's face: a screw with a washer over the bore holds the
//   bearing on, its inner race clamped on the shoulder ring.
//   .
//   With `axle = "peg"` (the default) each roller sits on a peg of
//   `axle_diameter` (the bearing's bore: add your printer's press-fit
//   allowance to it), standing on a `shoulder` mm high spacer ring of
//   `shoulder_diameter` that touches only the bearing's inner race, with a
//   small lead-in chamfer on top.  Plate and pegs are one polyhedron, the
//   same mesh as the plate's extrusion unioned with one rotate_extrude() per
//   peg, made without a 3D union (about 0.1 s).  With `axle = "hole"` the
//   plate instead gets through-holes of `axle_diameter` for metal pins or
//   screws (use a washer of `shoulder` mm under each bearing) and the part
//   is a single extrusion (a fraction of a second).
//   .
//   The bearings are drawn in preview only, as `%` ghosts, at z in
//   hd_wave_generator_roller_span(): from plate_width + shoulder up by
//   roller_width.
// Arguments:
//   centers = the roller centres, a list of >= 1 [x, y] points [mm]; the rollers must not overlap each other.
//   roller_diameter = outer diameter of each roller (bearing) [mm], > axle_diameter.
//   roller_width = axial width of each roller [mm], > 0.
//   axle_diameter = diameter of the pegs, or of the axle holes [mm], > 0 (the bearing's bore); undef: roller_diameter / 3.
//   plate_width = axial thickness of the carrier plate [mm], > 0.
//   hub_diameter = diameter of the plate's central hub [mm], > bore; undef: max(2 * bore, bore + 6).
//   bore = diameter of the input bore [mm], > 0.
//   ---
//   bore_flat = undef for a round bore, or the distance from the bore centre to the D-flat [mm], 0 < bore_flat < bore / 2. Default: undef
//   axle = "peg" for printed press-fit pegs, "hole" for through-holes for metal axles. Default: "peg"
//   shoulder = height of the spacer between the plate and each bearing [mm], >= 0 (a printed ring with pegs, a washer with holes). Default: 0.5
//   shoulder_diameter = diameter of the spacer ring [mm], between axle_diameter and roller_diameter; undef: axle_diameter + (roller_diameter - axle_diameter) / 4 (inside a bearing's inner race). Default: undef
//   boss_diameter = diameter of the plate around each axle [mm], > axle_diameter and <= roller_diameter; undef: (axle_diameter + roller_diameter) / 2. Default: undef
//   hex = undef, or the size across flats of a hexagon socket [mm] used instead of the bore (give bore = 0), e.g. for a hex key as a hand crank. Default: undef
//   clamp = undef, or the set-screw clamp in a boss round the bore on the plate's peg side (axle = "peg"), screw_z from the plate's top face: [hole, nut_flats, nut_width, nut_offset, screw_z] as in hd_wave_generator_cam(), or [hole, screw_z] for a heat-set insert: one square hole of side `hole` (the insert's printed hole) along +x from the bore's D-flat out through the boss's face, where the insert is pressed in flush and the set screw turned in through it. Default: undef
//   clamp_boss = [diameter, height] of that boss [mm], clear of the shoulder rings; needed with clamp. Default: undef
//   pilot = undef, or [diameter, depth] of a screw's pilot hole down each peg's axis from its end [mm] (axle = "peg"): a screw and a washer over the bore hold the bearing on. Default: undef
//   peg_recess = how far each peg ends below its bearing's face [mm], in [0, roller_width), so that washer clamps the inner race on the shoulder. Default: 0
//   socket_boss = undef, or [diameter, height] of a plain boss round the input hole on the plate's peg side (axle = "peg", no clamp) [mm], clear of the rollers: a hand crank's hex socket plate_width + height deep. Default: undef
// Example(3D): Four 608 bearings (8 x 22 x 7 mm) at +-30 degrees about the major axis.
//   cs = [for (a = [30, -30, 150, 210]) 40 * [cos(a), sin(a)]];
//   hd_wave_generator_rollers(cs, roller_diameter = 22, roller_width = 7, axle_diameter = 8,
//                          plate_width = 4, hub_diameter = 24, bore = 8, bore_flat = 3.5, $fn = 48);
// Example(3D): The same carrier with holes for 3 mm pins.
//   cs = [for (a = [30, -30, 150, 210]) 40 * [cos(a), sin(a)]];
//   hd_wave_generator_rollers(cs, 10, 4, 3, 3, 20, 5, axle = "hole", $fn = 32);
module hd_wave_generator_rollers(centers, roller_diameter, roller_width, axle_diameter, plate_width, hub_diameter,
                              bore, bore_flat=undef, axle="peg", shoulder=0.5, shoulder_diameter=undef,
                              boss_diameter=undef, hex=undef, clamp=undef, clamp_boss=undef, pilot=undef,
                              peg_recess=0, socket_boss=undef) {
    who = "hd_wave_generator_rollers()";
    ad = is_undef(axle_diameter) && is_num(roller_diameter) ? roller_diameter / 3 : axle_diameter;
    hole_r = _hd_wg_hole_r(bore, hex);   // radius of the circle around the input hole
    hd = is_undef(hub_diameter) && is_num(hole_r) ? max(4 * hole_r, 2 * hole_r + 6) : hub_diameter;
    // checks as assignments: OpenSCAD evaluates a module's assignments before its statements
    ok = assert(_hd_is_path(centers, 1), str(who, ": centers must be a list of at least one [x, y] point (mm)"))
         assert(_hd_pos(ad), str(who, ": axle_diameter must be a number > 0 (mm), got ", ad))
         assert(is_num(roller_diameter) && roller_diameter > ad,
                str(who, ": roller_diameter must be a number > axle_diameter (", ad, " mm), got ",
                    roller_diameter))
         assert(_hd_pos(roller_width), str(who, ": roller_width must be a number > 0 (mm), got ", roller_width))
         assert(_hd_pos(plate_width), str(who, ": plate_width must be a number > 0 (mm), got ", plate_width))
         assert(_hd_wg_check_bore(bore, bore_flat, hex, who))
         assert(is_num(hd) && hd > 2 * hole_r,
                str(who, ": hub_diameter must be a number > the input hole (", 2 * hole_r, " mm), got ", hd))
         assert(axle == "peg" || axle == "hole", str(who, ": axle must be \"peg\" or \"hole\", got ", axle))
         assert(is_num(shoulder) && shoulder >= 0, str(who, ": shoulder must be a number >= 0 (mm), got ", shoulder))
         assert(is_num(peg_recess) && peg_recess >= 0 && peg_recess < roller_width,
                str(who, ": peg_recess must be a number in [0, roller_width) (mm), got ", peg_recess))
         assert(is_undef(pilot) || (axle == "peg" && is_list(pilot) && len(pilot) == 2 && _hd_pos(pilot[0])
                                    && pilot[0] < ad - 0.8 && _hd_pos(pilot[1])
                                    && pilot[1] < plate_width + shoulder + roller_width - peg_recess - 0.4),
                str(who, ": pilot must be [diameter < axle_diameter - 0.8, depth < the peg's end height - 0.4] ",
                    "(mm, a peg's screw hole, axle = \"peg\"), got ", pilot))
         true;
    sd = is_undef(shoulder_diameter) ? ad + (roller_diameter - ad) / 4 : shoulder_diameter;
    bd = is_undef(boss_diameter) ? (ad + roller_diameter) / 2 : boss_diameter;
    n = len(centers);
    closest = n < 2 ? undef : min([for (i = [0:n - 2], j = [i + 1:n - 1]) norm(centers[i] - centers[j])]);
    inner = min([for (c = centers) norm(c)]);
    ok2 = assert(is_num(sd) && sd > ad && sd < roller_diameter,
                 str(who, ": shoulder_diameter must be a number between axle_diameter (", ad,
                     " mm) and roller_diameter (", roller_diameter, " mm), got ", sd))
          assert(is_num(bd) && bd > ad && bd <= roller_diameter,
                 str(who, ": boss_diameter must be a number > axle_diameter (", ad,
                     " mm) and <= roller_diameter (", roller_diameter, " mm), got ", bd))
          assert(n < 2 || closest >= roller_diameter,
                 str(who, ": the rollers overlap: the closest centers are ", closest,
                     " mm apart, less than roller_diameter ", roller_diameter, " mm"))
          assert(inner - roller_diameter / 2 > hole_r,
                 str(who, ": every roller must clear the bore: |center| - roller_diameter / 2 must be > bore / 2 (",
                     hole_r, " mm), got ", inner - roller_diameter / 2))
          true;
    ok3 = is_undef(clamp) ? true
          : assert(axle == "peg", str(who, ": a clamp needs axle = \"peg\" (the boss stands among the pegs)"))
            assert(is_list(clamp_boss) && len(clamp_boss) == 2 && _hd_pos(clamp_boss[0]) && _hd_pos(clamp_boss[1]),
                   str(who, ": clamp_boss must be [diameter, height] (mm, > 0) with a clamp, got ", clamp_boss))
            assert(inner - sd / 2 > clamp_boss[0] / 2,
                   str(who, ": the clamp's boss (", clamp_boss[0], " mm) must clear the rollers' shoulder rings: ",
                       "at most ", 2 * (inner - sd / 2), " mm"))
            _hd_wg_check_clamp(clamp, _hd_circle_pts(clamp_boss[0] / 2, _hd_frag(clamp_boss[0] / 2)),
                               _hd_bore_loop(bore, bore_flat, hex), 0, clamp_boss[1], who);
    ok4 = is_undef(socket_boss) ? true
          : assert(axle == "peg" && is_undef(clamp),
                   str(who, ": a socket_boss needs axle = \"peg\" and no clamp (the clamp has its own boss)"))
            assert(is_list(socket_boss) && len(socket_boss) == 2 && _hd_pos(socket_boss[0]) && _hd_pos(socket_boss[1]),
                   str(who, ": socket_boss must be undef or [diameter, height] (mm, > 0), got ", socket_boss))
            assert(socket_boss[0] / 2 > hole_r,
                   str(who, ": the socket's boss (", socket_boss[0], " mm) must be wider than the input hole (",
                       2 * hole_r, " mm)"))
            assert(inner - roller_diameter / 2 > socket_boss[0] / 2,
                   str(who, ": the socket's boss (", socket_boss[0], " mm) must clear the rollers beside it: ",
                       "less than ", 2 * inner - roller_diameter, " mm"));
    span = hd_wave_generator_roller_span(plate_width, roller_width, shoulder);
    if (axle == "peg")
        _hd_wg_peg_carrier(centers, ad, plate_width, hd, bd, sd, [span[0], span[1] - peg_recess], roller_width, bore,
                           bore_flat, hex, clamp, clamp_boss, pilot, socket_boss);
    else   // the plate with axle holes: one extrusion of a 2D difference
        linear_extrude(height = plate_width, convexity = 4)
            difference() {
                hull() {
                    circle(d = hd);
                    for (c = centers) translate(c) circle(d = bd);
                }
                hd_wave_generator_bore2d(bore, bore_flat, hex);
                for (c = centers) translate(c) circle(d = ad);
            }
    for (c = centers) %translate([c[0], c[1], span[0]])
        linear_extrude(height = roller_width)
            difference() { circle(d = roller_diameter); circle(d = ad); }
}


// Module: hd_wave_generator_disks()
// Synopsis: Eccentric hub of a dual-disk wave generator: two eccentric journals, one per axial layer.
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_disk_layers(), hd_wave_generator_rollers(), hd_wave_generator_cam()
// Usage:
//   hd_wave_generator_disks(centers, disk_diameter, disk_width, journal_diameter, bore, [bore_flat=], [gap=], [collar=], [hex=], [clamp=], [clamp_pocket=]);
//   hd_wave_generator_disks(centers, disk_diameter=, disk_width=, bore=, [bore_flat=], ...);   // journal from the default
// Description:
//   A dual-disk wave generator pushes the flexspline out with two disks
//   (the outer races of two bearings) whose centres are offset from the
//   input axis in opposite directions along the major axis; each disk works
//   in its own axial layer.  This module makes the printable eccentric hub:
//   .
//   * layer 0, z in [0, disk_width]: a journal (the bearing seat) of
//     `journal_diameter` centred at centers[0];
//   * a spacer, z in [disk_width, disk_width + gap]: the lens where the
//     two circles of radius journal_diameter / 2 + collar about the two
//     centres overlap; it touches only the bearings' inner races, holding
//     them apart by `gap`;
//   * layer 1, z in [disk_width + gap, 2 disk_width + gap]: a journal
//     centred at centers[1];
//   .
//   all minus the input bore (with an optional D-flat) at the origin.  The
//   part is one polyhedron of the three stacked cross-sections (no 3D
//   boolean), so it renders in well under 0.1 s.  The bearings (disks) are
//   `%` ghosts of `disk_diameter` at hd_wave_generator_disk_layers().
// Arguments:
//   centers = the two disk centres [[x0, y0], [x1, y1]] [mm], e.g. [[e, 0], [-e, 0]] for eccentricity e.
//   disk_diameter = outer diameter of each disk (bearing) [mm], > journal_diameter.
//   disk_width = axial width of each disk and its journal [mm], > 0.
//   journal_diameter = diameter of the eccentric journals (the bearings' bore) [mm]; each journal must contain the bore: |center| + bore / 2 < journal_diameter / 2; undef: max(0.7 * disk_diameter, 2 max|center| + bore + 4) (a thin-section bearing's bore).
//   bore = diameter of the input bore [mm], > 0.
//   ---
//   bore_flat = undef for a round bore, or the distance from the bore centre to the D-flat [mm], 0 < bore_flat < bore / 2. Default: undef
//   gap = axial gap between the two bearings, filled by the spacer collar [mm], >= 0. Default: 1
//   collar = radial height of the spacer above the journals [mm], >= 0; undef: (disk_diameter - journal_diameter) / 10, inside a bearing's inner race. Default: undef
//   hex = undef, or the size across flats of a hexagon socket [mm] used instead of the bore (give bore = 0). Default: undef
//   clamp = undef, or the set-screw clamp [hole, nut_flats, nut_width, nut_offset, screw_z] as in hd_wave_generator_cam(), its nut slot open at z = 0 (the journals are under the bearings): the hole runs from the D-flat through the slot and a wall as thick as the slot's inner one into a key pocket open at z = 0. Default: undef
//   clamp_pocket = [end, width] of that key pocket [mm] (end: its outer end's distance from the axis); needed with clamp. Default: undef
// Example(3D): Two 6806 bearings (30 x 42 x 7 mm) on journals offset by 1 mm.
//   hd_wave_generator_disks([[1, 0], [-1, 0]], disk_diameter = 42, disk_width = 7,
//                        journal_diameter = 30, bore = 8, bore_flat = 3.5, $fn = 96);
module hd_wave_generator_disks(centers, disk_diameter, disk_width, journal_diameter, bore, bore_flat=undef, gap=1,
                            collar=undef, hex=undef, clamp=undef, clamp_pocket=undef) {
    who = "hd_wave_generator_disks()";
    hole_r = _hd_wg_hole_r(bore, hex);
    jd = !is_undef(journal_diameter) ? journal_diameter
         : is_num(disk_diameter) && is_num(hole_r) && _hd_is_path(centers, 2)
           ? max(0.7 * disk_diameter, 2 * max(norm(centers[0]), norm(centers[1])) + 2 * hole_r + 4) : undef;
    // checks as assignments: OpenSCAD evaluates a module's assignments before its statements
    ok = assert(_hd_is_path(centers, 2) && len(centers) == 2,
                str(who, ": centers must be a list of exactly two [x, y] points (mm), got ", centers))
         assert(_hd_pos(disk_width), str(who, ": disk_width must be a number > 0 (mm), got ", disk_width))
         assert(_hd_wg_check_bore(bore, bore_flat, hex, who))
         assert(is_num(jd) && jd / 2 > max(norm(centers[0]), norm(centers[1])) + hole_r,
                str(who, ": journal_diameter must be a number > 2 |center| + bore (",
                    2 * max(norm(centers[0]), norm(centers[1])) + 2 * hole_r,
                    " mm) so that each journal contains the bore, got ", jd))
         assert(is_num(disk_diameter) && disk_diameter > jd,
                str(who, ": disk_diameter must be a number > journal_diameter (", jd, " mm), got ",
                    disk_diameter))
         assert(is_num(gap) && gap >= 0, str(who, ": gap must be a number >= 0 (mm), got ", gap))
         true;
    cl = is_undef(collar) ? (disk_diameter - jd) / 10 : collar;
    ok2 = assert(is_num(cl) && cl >= 0 && jd / 2 + cl < disk_diameter / 2,
                 str(who, ": collar must be a number >= 0 and < (disk_diameter - journal_diameter) / 2 (",
                     (disk_diameter - jd) / 2, " mm), got ", cl)) true;
    lay = hd_wave_generator_disk_layers(disk_width, gap);
    n = _hd_frag(jd / 2);
    j0 = _hd_circle_pts(jd / 2, n, centers[0]);
    j1 = _hd_circle_pts(jd / 2, n, centers[1]);
    // the spacer: the lens where the two collar circles overlap (a 2D intersection of convex loops)
    nc = _hd_frag(jd / 2 + cl);
    ca = _hd_circle_pts(jd / 2 + cl, nc, centers[0]);
    cb = _hd_circle_pts(jd / 2 + cl, nc, centers[1]);
    lens = _hd_wg_lens(ca, cb, centers[0], centers[1], jd / 2 + cl, nc);
    // one polyhedron of the stacked cross-sections (no CGAL union): journal 0, the spacer,
    // journal 1; each loop holds the points where it crosses its neighbours
    x0 = gap > 0   // [edge of j0, t, edge of the other, u, point]
         ? _hd_wg_crossings_at(j0, lens, [for (p = j0) _hd_in_ngon(p, centers[0], jd / 2 + cl, nc)
                                                       && _hd_in_ngon(p, centers[1], jd / 2 + cl, nc)])
         : _hd_wg_crossings_at(j0, j1, [for (p = j0) _hd_in_ngon(p, centers[1], jd / 2, n)]);
    x1 = gap > 0 ? _hd_wg_crossings_at(lens, j1, [for (p = lens) _hd_in_ngon(p, centers[1], jd / 2, n)]) : [];
    first = _hd_insert(j0, [for (x = x0) [x[0], x[1], x[4]]]);
    last = _hd_insert(j1, [for (x = gap > 0 ? x1 : x0) [x[2], x[3], x[4]]]);
    layers = concat([[first, 0, lay[0][1]]],
                    gap > 0 ? [[_hd_insert(lens, concat([for (x = x0) [x[2], x[3], x[4]]], [for (x = x1) [x[0], x[1], x[4]]])),
                                lay[0][1], lay[1][0]]] : [],
                    [[last, lay[1][0], lay[1][1]]]);
    if (is_undef(clamp))
        _hd_layer_stack(layers, _hd_bore_loop(bore, bore_flat, hex));
    else {
        ml = _hd_merge_layers(layers);
        B = _hd_bore_loop(bore, bore_flat, hex);
        ok3 = _hd_wg_check_disk_clamp(clamp, clamp_pocket, ml, B, who);
        _hd_wg_disk_clamp(ml, B, clamp, clamp_pocket,
                          gap > 0 ? [[for (x = x0) x[4]], [for (x = x1) x[4]]] : [[for (x = x0) x[4]]]);
    }
    for (i = [0:1]) %translate([centers[i][0], centers[i][1], lay[i][0]])
        linear_extrude(height = disk_width)
            difference() { circle(d = disk_diameter); circle(d = jd); }
}


// Module: hd_wave_generator_bore2d()
// Synopsis: The 2D input hole shared by the wave generators: round bore, D-bore, or hexagon socket.
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_cam(), hd_wave_generator_rollers(), hd_wave_generator_disks()
// Usage:
//   hd_wave_generator_bore2d(bore, [bore_flat], [hex]);
// Description:
//   A circle of diameter `bore` at the origin; with `bore_flat`, the part
//   of it beyond x = bore_flat cut away (a D-bore, the flat on the +x side);
//   with `hex`, instead a regular hexagon of `hex` across flats (flats
//   parallel to the x axis).  Circles follow `$fn`, `$fa`, `$fs`.
// Arguments:
//   bore = diameter of the bore [mm], > 0 (ignored when hex is given).
//   bore_flat = undef, or the distance from the centre to the flat [mm], 0 < bore_flat < bore / 2. Default: undef
//   hex = undef, or the size across flats of a hexagon [mm], > 0. Default: undef
// Example(2D): A 5 mm D-bore with its flat 2 mm from the centre.
//   hd_wave_generator_bore2d(5, 2, $fn = 48);
module hd_wave_generator_bore2d(bore, bore_flat=undef, hex=undef) {
    _hd_bore2d(bore, bore_flat, hex);
}


// Function: hd_wave_generator_cam_wall()
// Synopsis: Thinnest wall between a cam profile and its bore or hexagon socket.
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_cam()
// Usage:
//   wall = hd_wave_generator_cam_wall(profile, bore, [bore_flat], [hex]);
// Description:
//   Returns the smallest distance [mm] from the origin to the profile's
//   edges minus the radius of the hole's circumcircle (bore / 2, or
//   hex / sqrt(3) for a hexagon socket; a D-flat only removes material from
//   the hole, so it is ignored): a lower bound of the thinnest wall.
//   Negative when the hole breaks through the profile.
// Arguments:
//   profile = the cam's closed outline, a list of [x, y] points [mm].
//   bore = bore diameter [mm] (ignored when hex is given).
//   bore_flat = distance from centre to flat [mm], or undef. Default: undef
//   hex = hexagon across flats [mm], or undef. Default: undef
// Example:
//   ell = [for (i = [0:179]) [20.6 * cos(2 * i), 19.4 * sin(2 * i)]];
//   echo(hd_wave_generator_cam_wall(ell, 5));   // about 19.4 - 2.5
function hd_wave_generator_cam_wall(profile, bore, bore_flat=undef, hex=undef) =
    let(n = len(profile),
        d = min([for (i = [0:n - 1]) _hd_wg_seg_dist([0, 0], profile[i], profile[(i + 1) % n])]))
    d - (is_undef(hex) ? bore / 2 : hex / sqrt(3));


// Function: hd_wave_generator_roller_span()
// Synopsis: Axial span [z0, z1] of the rollers of hd_wave_generator_rollers().
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_rollers()
// Usage:
//   span = hd_wave_generator_roller_span(plate_width, roller_width, [shoulder]);
// Description:
//   The rollers stand on the spacer above the plate: z0 = plate_width +
//   shoulder, z1 = z0 + roller_width [mm].  z1 is also the height of the
//   pegs' tops, so the part's total height.  Use it to place the carrier so
//   the rollers cover the flexspline's tooth ring.
// Arguments:
//   plate_width = plate thickness [mm].
//   roller_width = roller width [mm].
//   shoulder = spacer height [mm]. Default: 0.5
// Example:
//   echo(hd_wave_generator_roller_span(4, 7));   // [4.5, 11.5]
function hd_wave_generator_roller_span(plate_width, roller_width, shoulder=0.5) =
    [plate_width + shoulder, plate_width + shoulder + roller_width];


// Function: hd_wave_generator_disk_layers()
// Synopsis: Axial spans [[z0, z1], [z2, z3]] of the two layers of hd_wave_generator_disks().
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_disks()
// Usage:
//   lay = hd_wave_generator_disk_layers(disk_width, [gap]);
// Description:
//   Layer 0 (the disk at centers[0]) spans z in [0, disk_width], layer 1
//   (centers[1]) spans [disk_width + gap, 2 disk_width + gap] [mm].
// Arguments:
//   disk_width = width of each disk [mm].
//   gap = axial gap between the disks [mm]. Default: 1
// Example:
//   echo(hd_wave_generator_disk_layers(7, 1));   // [[0, 7], [8, 15]]
function hd_wave_generator_disk_layers(disk_width, gap=1) =
    [[0, disk_width], [disk_width + gap, 2 * disk_width + gap]];


// Module: hd_wave_generator_spacer()
// Synopsis: A spacer tube for the axial stack (e.g. between the flexspline's hub and the wave generator), with an optional bolted foot; one polyhedron or extrusion.
// Topics: Harmonic Drive, Wave Generator
// See Also: hd_wave_generator_rollers(), hd_wave_generator_disks(), hd_wave_generator_cam()
// Usage:
//   hd_wave_generator_spacer(outside, inside, length, [chamfer=], [foot=], [holes=]);
// Description:
//   A tube of `outside` and `inside` diameter standing on z = 0, `length`
//   mm tall, printed upright.  In a printed harmonic drive it stands on the
//   flexspline's hub and holds the wave generator at the tooth ring's
//   height; the shaft (if any) passes through it freely.  With `chamfer` > 0
//   the outer edge of both ends is cut at 45 degrees, so the first layer's
//   elephant foot does not make it bind.
//   With `foot` = [diameter, thickness] the tube stands on a flange of that
//   diameter and thickness (z in [0, thickness]; the chamfer then cuts the
//   flange's bottom edge and the tube's top edge), and `holes` = [count,
//   diameter, circle] are cut through the flange at 360 i / count degrees
//   from +x on that circle: the hub's own bolts go through them, their heads
//   clamp the flange on the hub, so the spacer is held on the hub both ways
//   and centred by the bolts, not by a shaft.  Printed as placed, the
//   flange on the bed.  One polyhedron (the flange's faces with their holes
//   one face polygon each, bridged radially, _hd_keyhole()): no 3D boolean.
// Arguments:
//   outside = outside diameter of the tube [mm], > inside.
//   inside = inside diameter [mm], >= 0 (0: a solid rod; > 0 with a foot).
//   length = length along z, the foot included [mm], > 0.
//   ---
//   chamfer = 45-degree chamfer on the outer edges [mm], >= 0 and < min(length / 2, (outside - inside) / 2) (with a foot: < its thickness too). Default: 0
//   foot = undef, or [diameter, thickness]: outside < diameter, 0 < thickness < length [mm]. Default: undef
//   holes = with a foot: undef, or [count, diameter, circle]: count >= 1, each hole between the tube and the foot's edge (less the chamfer), apart from its neighbours [mm]. Default: undef
// Example(3D): A 14 x 6 mm spacer, 40 mm long, with 0.4 mm chamfers.
//   hd_wave_generator_spacer(14, 6, 40, chamfer = 0.4, $fn = 64);
// Example(3D): On a 31 mm foot 3 mm thick, six 3.4 mm holes on a 22.5 mm circle.
//   hd_wave_generator_spacer(14, 6.15, 40, chamfer = 0.4, foot = [31, 3], holes = [6, 3.4, 22.5]);
module hd_wave_generator_spacer(outside, inside, length, chamfer=0, foot=undef, holes=undef) {
    who = "hd_wave_generator_spacer()";
    ok = assert(is_num(inside) && inside >= 0, str(who, ": inside must be a number >= 0 (mm), got ", inside))
         assert(is_num(outside) && outside > inside,
                str(who, ": outside must be a number > inside (", inside, " mm), got ", outside))
         assert(_hd_pos(length), str(who, ": length must be a number > 0 (mm), got ", length))
         assert(is_num(chamfer) && chamfer >= 0 && chamfer < min(length / 2, (outside - inside) / 2),
                str(who, ": chamfer must be a number >= 0 and < min(length / 2, (outside - inside) / 2) (",
                    min(length / 2, (outside - inside) / 2), " mm), got ", chamfer))
         assert(is_undef(foot) || (is_list(foot) && len(foot) == 2 && is_num(foot[0]) && foot[0] > outside
                                   && _hd_pos(foot[1]) && foot[1] < length && chamfer < foot[1] && inside > 0),
                str(who, ": foot must be undef or [diameter, thickness] with diameter > outside (", outside,
                    " mm), chamfer (", chamfer, " mm) < thickness < length (", length, " mm) and inside > 0, got ", foot))
         assert(is_undef(holes) || (!is_undef(foot) && is_list(holes) && len(holes) == 3 && is_num(holes[0])
                                    && holes[0] >= 1 && holes[0] == round(holes[0]) && _hd_pos(holes[1]) && _hd_pos(holes[2])
                                    && holes[2] / 2 - holes[1] / 2 > outside / 2 + 1e-6
                                    && holes[2] / 2 + holes[1] / 2 < foot[0] / 2 - chamfer - 1e-6
                                    && (holes[0] == 1 || holes[1] < holes[2] * sin(180 / holes[0]) - 1e-6)),
                str(who, ": holes must be undef, or with a foot [count, diameter, circle]: each hole outside the tube (",
                    outside, " mm) and inside the foot (", foot[0], " mm less the chamfer), apart from its neighbours, got ",
                    holes))
         true;
    ro = outside / 2;
    ri = inside / 2;
    if (!is_undef(foot)) {
        rf = foot[0] / 2;
        t = foot[1];
        c = chamfer;
        // (r, z) counter-clockwise: the foot's bottom, its edge (chamfered), its top out to the tube,
        // the tube (chamfered at its top end), the bore down
        profile = _hd_chain(concat([[ri, 0]], c > 0 ? [[rf - c, 0], [rf, c]] : [[rf, 0]], [[rf, t], [ro, t]],
                                   c > 0 ? [[ro, length - c], [ro - c, length]] : [[ro, length]], [[ri, length]]));
        np = len(profile);
        bot = 1;                    // the ring of the foot's bottom face's outer edge
        top = c > 0 ? 3 : 2;        // the ring of the foot's top face's outer edge (its inner edge: top + 1)
        n = _hd_frag(rf);           // rotate_extrude() takes the widest radius's facet count
        count = is_undef(holes) ? 0 : holes[0];
        hn = is_undef(holes) ? 0 : max(12, _hd_frag(holes[1] / 2));
        hl = [for (i = [0:1:count - 1]) let(a = 360 * i / count)
                 _hd_circle_pts(holes[1] / 2, hn, holes[2] / 2 * [cos(a), sin(a)], a)];
        rings = concat(_hd_revolve_rings(profile, n), [for (h = hl) each [[h, 0], [h, t]]]);
        off = _hd_offsets([for (r = rings) r[0]]);
        idx = function(r) [for (i = [0:len(rings[r][0]) - 1]) off[r] + i];
        // The foot's two faces, each one polygon with its holes bridged in (_hd_keyhole): every bolt
        // hole from its outermost point (its loop's first, at the hole's own angle) out to the edge's
        // nearest vertex, the bore out to the edge along a ring ray half way between two holes (the
        // rings share their angles, 180 + 360 k / n): short, radial, apart. Known bridges, so none is
        // searched for (_hd_face() would take longer than the whole spacer).
        near = function(a) round(_hd_mod360(a - 180) * n / 360) % n;
        kb = near(count > 0 ? 180 / count : 0);
        face = function(edge, bore, h0) _hd_keyhole(idx(edge),
            concat([[idx(bore), kb, kb]], [for (j = [0:1:count - 1]) [idx(h0 + 2 * j), 0, near(360 * j / count)]]));
        _hd_polyhedron(rings, concat(
            [for (i = [0:np - 1]) if (i != 0 && i != top) each _hd_wall(off[i], off[(i + 1) % np], n)],
            [_hd_flip(face(bot, 0, np)), face(top, top + 1, np + 1)],
            [for (j = [0:1:count - 1]) each _hd_wall(off[np + 2 * j], off[np + 2 * j + 1], hn, hole=true)]));
    } else if (chamfer > 0)
        rotate_extrude(convexity = 2)
            polygon([[ri, 0], [ro - chamfer, 0], [ro, chamfer], [ro, length - chamfer], [ro - chamfer, length],
                     [ri, length]]);
    else
        linear_extrude(height = length, convexity = 2)
            difference() { circle(r = ro); if (ri > 0) circle(r = ri); }
}


// Section: Internal helpers


// _hd_pos(), _hd_is_path() and _hd_bore2d() are in _hd_common.scad.

// The peg carrier of hd_wave_generator_rollers() as one polyhedron (no CGAL union): the plate
// (the hull of the hub circle and the bosses, minus the input hole) and on it, per roller, a
// shoulder ring of diameter sd up to span[0] and a peg of diameter ad up to span[1] with a
// lead-in chamfer.  The same mesh as the plate's linear_extrude() unioned with one
// rotate_extrude() per peg: the same circle points (rotate_extrude()'s start at 180 deg), the
// same faces.
// span = [the shoulder's top, the peg's end]; pilot = undef or [diameter, depth] of a screw hole down each peg's axis.
module _hd_wg_peg_carrier(centers, ad, pw, hd, bd, sd, span, rw, bore, bore_flat, hex, clamp=undef, clamp_boss=undef,
                          pilot=undef, socket_boss=undef) {
    n = len(centers);
    ch = min(0.4, ad / 8, rw / 4);                     // lead-in chamfer
    hull_pts = _hd_hull(concat(_hd_circle_pts(hd / 2, _hd_frag(hd / 2)),
                               [for (c = centers) each _hd_circle_pts(bd / 2, _hd_frag(bd / 2), c)]));
    ca = [for (c = centers) _hd_ang(c)];
    // the bore's bridge leaves through the middle of the widest gap between the rollers
    sa = [for (x = _hd_sort([for (a = ca) [a, a]])) x[0]];
    gaps = [for (i = [0:n - 1]) [_hd_mod360(sa[(i + 1) % n] - sa[i]) + (n == 1 ? 360 : 0), sa[i]]];
    wide = max([for (g = gaps) g[0]]);
    g0 = [for (g = gaps) if (g[0] == wide) g][0];
    ab = g0[1] + g0[0] / 2;
    rays = _hd_with_rays(hull_pts, concat([ab], ca));
    O = rays[0];
    B0 = _hd_bore_loop(bore, bore_flat, hex);
    clamped = !is_undef(clamp);
    // a plain boss round the input hole (a hand crank's hex socket made deeper), no clamp in it
    plain = !clamped && !is_undef(socket_boss);
    bossed = clamped || plain;
    // the clamp's (or the socket's) boss stands on the plate round the bore, among the pegs: [diameter, height]
    OB = clamped ? _hd_circle_pts(clamp_boss[0] / 2, _hd_frag(clamp_boss[0] / 2))
         : plain ? _hd_circle_pts(socket_boss[0] / 2, _hd_frag(socket_boss[0] / 2)) : [];
    L = clamped ? _hd_wg_clamp_loops(OB, B0, clamp[0] / 2, clamp[0] / 2, 0, 0) : [];   // B with the hole's sides
    B = clamped ? L[1] : B0;
    np = _hd_frag(sd / 2);                             // rotate_extrude() takes the widest radius
    sh = span[0] > pw;                                 // a shoulder ring stands on the plate
    ph = !is_undef(pilot);
    peg_rings = [for (c = centers) each concat(
        sh ? [[_hd_circle_pts(sd / 2, np, c, 180), pw], [_hd_circle_pts(sd / 2, np, c, 180), span[0]]] : [],
        [[_hd_circle_pts(ad / 2, np, c, 180), sh ? span[0] : pw], [_hd_circle_pts(ad / 2, np, c, 180), span[1] - ch],
         [_hd_circle_pts(ad / 2 - ch, np, c, 180), span[1]]],
        // the pilot hole: its mouth in the peg's end, its floor below
        ph ? [[_hd_circle_pts(pilot[0] / 2, np, c, 180), span[1]], [_hd_circle_pts(pilot[0] / 2, np, c, 180),
                                                                    span[1] - pilot[1]]] : [])];
    k = (sh ? 5 : 3) + (ph ? 2 : 0);                   // rings per peg
    kt = sh ? 5 : 3;                                   // the rings up to the peg's end
    rings0 = concat([[O, 0], [O, pw], [B, 0], [B, pw]], peg_rings);
    off0 = _hd_offsets([for (r = rings0) r[0]]);
    nv = off0[len(rings0) - 1] + len(rings0[len(rings0) - 1][0]);
    blk = clamped ? _hd_wg_clamp_of(OB, B0, pw, pw + clamp_boss[1], clamp, base=nv, bottom=false)
          : plain ? _hd_wg_plain_boss(OB, B0, pw, pw + socket_boss[1], nv, ab) : [[], []];
    rings = concat(rings0, blk[0]);
    off = _hd_offsets([for (r = rings) r[0]]);
    nO = len(O); nB = len(B);
    idx = function(r) [for (i = [0:len(rings[r][0]) - 1]) off[r] + i];
    ub = [cos(ab), sin(ab)];
    vb = _hd_extreme(B, ub);
    feet = [for (i = [0:n - 1]) let(r = 4 + k * i, u = centers[i] / norm(centers[i]))
                [idx(r), _hd_extreme(rings[r][0], u), rays[1][1 + i]]];
    bottom = _hd_keyhole(idx(0), [[idx(2), vb, rays[1][0]]]);
    nr0 = len(rings0);   // the boss's foot (ring nr0, its outline at pw) replaces the bore on the plate's top
    top = _hd_keyhole(idx(1), concat([bossed ? [idx(nr0), _hd_extreme(rings[nr0][0], ub), rays[1][0]]
                                             : [idx(3), vb, rays[1][0]]], feet));
    pegs = [for (i = [0:n - 1]) let(r = 4 + k * i) each concat(
        sh ? concat(_hd_wall(off[r], off[r + 1], np),
                    [let(u = centers[i] / norm(centers[i]), v = _hd_extreme(rings[r + 2][0], u))
                     _hd_keyhole(idx(r + 1), [[idx(r + 2), v, v]])]) : [],
        _hd_wall(off[r + kt - 3], off[r + kt - 2], np), _hd_wall(off[r + kt - 2], off[r + kt - 1], np),
        ph ? let(u = centers[i] / norm(centers[i]), v = _hd_extreme(rings[r + kt][0], u))
             [_hd_keyhole(idx(r + kt - 1), [[idx(r + kt), v, v]]), idx(r + kt + 1)]
           : [idx(r + kt - 1)],
        ph ? _hd_wall(off[r + kt + 1], off[r + kt], np, hole=true) : [])];
    _hd_polyhedron(rings, concat([[for (i = [len(bottom) - 1:-1:0]) bottom[i]], top],
                                 _hd_wall(off[0], off[1], nO), _hd_wall(off[2], off[bossed ? nr0 + 1 : 3], nB, hole=true),
                                 pegs, blk[1]));
}

// A plain boss on a plate (the rollers' hex socket made deeper): rings [O at z0, B at z1, O at z1]
// from global index `base`, and its faces: O's wall from z0 to z1 and the top's annulus between O
// and the hole B, bridged along the direction `ab` (deg).  Its foot (O at z0) is a hole in the
// plate's top face and the hole's wall runs from the plate's bed face to B at z1 (the caller's).
function _hd_wg_plain_boss(O, B, z0, z1, base, ab) =
    let(rings = [[O, z0], [B, z1], [O, z1]],
        off = [for (o = _hd_offsets([for (r = rings) r[0]])) base + o],
        ix = function(r) [for (i = [0:len(rings[r][0]) - 1]) off[r] + i],
        u = [cos(ab), sin(ab)])
    [rings, concat([_hd_keyhole(ix(2), [[ix(1), _hd_extreme(B, u), _hd_extreme(O, u)]])],
                   _hd_wall(off[0], off[2], len(O)))];

// The lens where two convex loops a and b (the circle(r) n-gons about ca and cb) overlap, their 2D
// intersection(): a's run of points inside b, the crossing where a leaves b, b's run inside a and
// the crossing where b leaves a.  Each run is found by a closed-form inside test (_hd_in_ngon), the
// two crossings on the edges where the runs end, so no sort is needed; _hd_by_angle() of all the
// candidates, as generic as slow, where the loops do not cross twice (one inside the other).
function _hd_wg_lens(a, b, ca, cb, r, n) =
    let(ia = [for (p = a) _hd_in_ngon(p, cb, r, n)], ib = [for (p = b) _hd_in_ngon(p, ca, r, n)],
        ra = _hd_wg_run_of(ia), rb = _hd_wg_run_of(ib))
    is_undef(ra) || is_undef(rb)
    ? _hd_by_angle(concat([for (i = [0:len(a) - 1]) if (ia[i]) a[i]], [for (i = [0:len(b) - 1]) if (ib[i]) b[i]],
                          _hd_crossings(a, b)))
    : let(na = len(a), nb = len(b),
          // a enters b on its edge ra[0] - 1 where b leaves a (its edge rb[1]), and the other way round
          x1 = _hd_wg_xing(a[(ra[0] + na - 1) % na], a[ra[0]], b[rb[1]], b[(rb[1] + 1) % nb]),
          x2 = _hd_wg_xing(a[ra[1]], a[(ra[1] + 1) % na], b[(rb[0] + nb - 1) % nb], b[rb[0]]))
      _hd_dedup(concat([x1], [for (i = _hd_wg_run(ra[0], ra[1], 1, na)) a[i]], [x2],
                       [for (i = _hd_wg_run(rb[0], rb[1], 1, nb)) b[i]]));

// [first, last] index of the one cyclic run of true in a list of booleans, or undef (none, all,
// or more than one run).
function _hd_wg_run_of(f) =
    let(n = len(f), st = [for (i = [0:n - 1]) if (f[i] && !f[(i + n - 1) % n]) i],
        en = [for (i = [0:n - 1]) if (f[i] && !f[(i + 1) % n]) i])
    len(st) == 1 && len(en) == 1 ? [st[0], en[0]] : undef;

// Where segment p-q crosses the line through r-s.
function _hd_wg_xing(p, q, r, s) = let(e = q - p, f = s - r) p + _hd_cross(r - p, f) / _hd_cross(e, f) * e;

// _hd_crossings_at(a, b) for a loop a whose points' insideness in b is known (ins): only the edges
// of a where it changes can cross b, so only those are tried (each against the edges of b over its
// polar angles).  The generic search where the count does not come out as the changes.
function _hd_wg_crossings_at(a, b, ins) =
    let(n = len(a), m = len(b), wb = _hd_unwrap(b),
        edges = [for (i = [0:n - 1]) if (ins[i] != ins[(i + 1) % n]) i],
        hits = [for (i = edges)
                    let(p = a[i], e = a[(i + 1) % n] - p, j0 = _hd_edge_at(b, _hd_ang(p), wb),
                        j1 = _hd_edge_at(b, _hd_ang(a[(i + 1) % n]), wb), span = (j1 - j0 + m) % m)
                    for (k = [0:span]) let(j = (j0 + k) % m, q = b[j], f = b[(j + 1) % m] - q, den = _hd_cross(e, f))
                        if (abs(den) > 1e-12)
                            let(t = _hd_cross(q - p, f) / den, u = _hd_cross(q - p, e) / den)
                            if (t >= 0 && t < 1 && u >= 0 && u < 1) [i, t, j, u, p + t * e]])
    len(hits) == len(edges) ? hits : _hd_crossings_at(a, b);

// Is q inside (or on) the regular n-gon of circumradius r about c drawn as circle(r) (vertex 0
// at angle 0)?  Inside iff its distance along the normal of the edge of its own sector is at
// most the apothem; the 2D intersection() of two such polygons keeps exactly these vertices.
function _hd_in_ngon(q, c, r, n) =
    let(v = q - c, a = _hd_ang(v), s = 360 / n, m = (floor(a / s) + 0.5) * s)
    norm(v) * cos(a - m) <= r * cos(s / 2) + 1e-9;

// Radius of the circle around the input hole: bore / 2, or a hexagon's corner radius.
function _hd_wg_hole_r(bore, hex) = is_undef(hex) ? (is_num(bore) ? bore / 2 : undef) : hex / sqrt(3);

// Distance from point c to the segment a-b [mm].
function _hd_wg_seg_dist(c, a, b) =
    let(e = b - a, l2 = e * e, t = l2 > 0 ? max(0, min(1, (c - a) * e / l2)) : 0)
    norm(a + t * e - c);

// Checks the bore / bore_flat / hex arguments shared by the modules; returns true.
function _hd_wg_check_bore(bore, bore_flat, hex, who) =
    is_undef(hex)
    ? assert(_hd_pos(bore), str(who, ": bore must be a number > 0 (mm), got ", bore))
      assert(is_undef(bore_flat) || (is_num(bore_flat) && bore_flat > 0 && bore_flat < bore / 2),
             str(who, ": bore_flat must be undef or a number > 0 and < bore / 2 (", bore / 2,
                 " mm; the distance from the bore centre to the flat), got ", bore_flat))
      true
    : assert(_hd_pos(hex), str(who, ": hex must be undef or a number > 0 (mm across flats), got ", hex))
      assert(is_undef(bore) || bore == 0,
             str(who, ": give either bore or hex, not both (got bore = ", bore, ", hex = ", hex, ")"))
      assert(is_undef(bore_flat), str(who, ": bore_flat applies to a bore, not to a hex socket"))
      true;


// ---------------------------------------------------------------------------------------------
// The set-screw clamp: a block of the part (z from z0 to z1, outline O, input hole B) with a
// square set-screw hole along +x at height zc (side 2a, through the bore's D-flat to the
// outline) and a slot for the screw's nut across it (x from s0 to s1, |y| <= n), open at the
// block's top face z1 so that the nut drops in.  Built from four slabs whose loops share their
// vertices exactly (one polyhedron, no CGAL boolean):
//   [z0, zc - c]: O minus B;   [zc - c, zc - a]: O minus B minus the slot (c = 2 n / sqrt(3): the
//   nut stands on a corner, its flats against the slot's sides, centred on the screw);
//   [zc - a, zc + a]: one loop: O, in along the hole to the slot, round it, on to B, round B
//   and back out (the region is C-shaped);   [zc + a, z1]: O minus B minus the slot.
// The square hole's flat roof is a 2a bridge (3.4 mm for M3), which prints without supports.

// Where the horizontal line y = yl crosses loop l on the +x side: [edge index, t, point] of the
// crossing farthest along +x.
function _hd_wg_line_hit(l, yl) =
    let(n = len(l),
        hits = [for (i = [0:n - 1]) let(p = l[i], q = l[(i + 1) % n])
                    if ((p[1] - yl) * (q[1] - yl) <= 0 && p[1] != q[1])
                        let(t = (yl - p[1]) / (q[1] - p[1]), x = p[0] + t * (q[0] - p[0]))
                        if (x > 0 && t < 1) [i, t, [x, yl]]],
        xm = max([for (h = hits) h[2][0]]))
    [for (h = hits) if (h[2][0] == xm) h][0];

// Index in l of the point closest to p.
function _hd_wg_index_of(l, p) = let(d = [for (q = l) norm(q - p)], m = min(d)) [for (k = [0:len(d) - 1]) if (d[k] == m) k][0];

// The clamp's loops: [O2, B2, R, iOp, iOm, iBp, iBm]: O and B with the points where the hole's
// sides y = +-a cross them inserted (their indices iOp / iOm, iBp / iBm), and the slot R
// (counter-clockwise, 8 points: its corners and where the hole's sides meet its faces).
function _hd_wg_clamp_loops(O, B, a, n, s0, s1) =
    let(hO = [_hd_wg_line_hit(O, a), _hd_wg_line_hit(O, -a)],
        hB = [_hd_wg_line_hit(B, a), _hd_wg_line_hit(B, -a)],
        O2 = _hd_dedup(_hd_insert(O, hO)), B2 = _hd_dedup(_hd_insert(B, hB)),
        R = [[s0, -n], [s1, -n], [s1, -a], [s1, a], [s1, n], [s0, n], [s0, a], [s0, -a]])
    [O2, B2, R, _hd_wg_index_of(O2, hO[0][2]), _hd_wg_index_of(O2, hO[1][2]),
     _hd_wg_index_of(B2, hB[0][2]), _hd_wg_index_of(B2, hB[1][2])];

// Indices from i to j stepping by s (+1 or -1) round a loop of n points, both ends included.
function _hd_wg_run(i, j, s, n) = let(c = (s > 0 ? j - i : i - j) + n) [for (k = [0:c % n]) (i + s * k + n * 2) % n];

// Wall triangles between two index lists of the same loop (counter-clockwise: facing out).
function _hd_wg_wall_idx(lo, hi) =
    let(n = len(lo)) [for (i = [0:n - 1]) let(j = (i + 1) % n) each [[lo[i], lo[j], hi[j]], [lo[i], hi[j], hi[i]]]];

// The clamp block as [rings, faces] (faces counter-clockwise seen from outside, indices from
// `base`): rings O2, B2 at z0; O2, B2, R at zc - n, zc - a, zc + a and z1.  The top face (z1) is
// O2 minus B2 and the slot; with bottom = true also the bottom face (z0, O2 minus B2), else the
// caller closes z0 (O2 at z0 is then the outline of the block's foot, B2 at z0 the bore's ring).
// ab: polar angle [deg] of the keyhole bridges from B2 to O2 (clear of the hole on +x).
function _hd_wg_clamp_block(O, B, z0, z1, zc, a, n, s0, s1, base=0, bottom=true, ab=180) =
    let(L = _hd_wg_clamp_loops(O, B, a, n, s0, s1), O2 = L[0], B2 = L[1], R = L[2],
        iOp = L[3], iOm = L[4], iBp = L[5], iBm = L[6],
        nO = len(O2), nB = len(B2), lv = [z0, zc - 2 * n / sqrt(3), zc - a, zc + a, z1],   // the nut's lower corner on the slot's floor
        rings = concat([[O2, z0], [B2, z0]], [for (k = [1:4]) each [[O2, lv[k]], [B2, lv[k]], [R, lv[k]]]]),
        off = [for (o = _hd_offsets([for (r = rings) r[0]])) base + o],
        // ring numbers: O2 at level k: 0 (k = 0) or 3k - 1; B2: 1 or 3k; R: 3k + 1 (k >= 1)
        oR = function(k) k == 0 ? 0 : 3 * k - 1, bR = function(k) k == 0 ? 1 : 3 * k, rR = function(k) 3 * k + 1,
        ix = function(r) [for (i = [0:len(rings[r][0]) - 1]) off[r] + i],
        at = function(r, list) [for (i = list) off[r] + i],
        // the C-shaped loop of the hole's slab at level k
        cl = function(k) concat(at(oR(k), _hd_wg_run(iOp, iOm, 1, nO)), at(rR(k), [2, 1, 0, 7]),
                                at(bR(k), _hd_wg_run(iBm, iBp, -1, nB)), at(rR(k), [6, 5, 4, 3])),
        // the hole's floor and roof between B and the slot, and between the slot and O
        inner = function(k) concat(at(rR(k), [7, 6]), at(bR(k), _hd_wg_run(iBp, iBm, -1, nB))),
        outer = function(k) concat(at(rR(k), [2]), at(oR(k), _hd_wg_run(iOm, iOp, 1, nO)), at(rR(k), [3])),
        u = [cos(ab), sin(ab)], vb = _hd_extreme(B2, u), vo = _hd_extreme(O2, u),
        vr = 3,   // the slot's bridge leaves from its corner [s1, a] to O2's point where y = a
        top = _hd_keyhole(ix(oR(4)), [[ix(bR(4)), vb, vo], [ix(rR(4)), vr, iOp]]),
        bot = _hd_keyhole(ix(oR(0)), [[ix(bR(0)), vb, vo]]),
        rev = function(f) [for (i = [len(f) - 1:-1:0]) f[i]],
        faces = concat(
            [top], bottom ? [rev(bot)] : [],
            [ix(rR(1))],                                           // the slot's floor, facing up
            [inner(2), outer(2)], [rev(inner(3)), rev(outer(3))],  // the hole's floor and roof
            // O2 and B2 in one band from z0 to the hole (no face meets them at the slot's floor)
            _hd_wall(off[oR(0)], off[oR(2)], nO), _hd_wall(off[oR(3)], off[oR(4)], nO),
            _hd_wall(off[bR(0)], off[bR(2)], nB, hole=true), _hd_wall(off[bR(3)], off[bR(4)], nB, hole=true),
            [for (k = [1, 3]) each _hd_wall(off[rR(k)], off[rR(k + 1)], 8, hole=true)],
            _hd_wg_wall_idx(cl(2), cl(3))))
    [rings, faces];

// The insert clamp (clamp = [hole, screw_z]): the block (z0 to z1, outline O, input hole B) with one
// square hole of side 2a along +x at height zc, from the bore's D-flat out through the outline, for
// a heat-set insert pressed in from outside, flush with the outline, and the set screw turned in
// through it.  Three slabs whose loops share their vertices: [z0, zc - a]: O minus B;
// [zc - a, zc + a]: one C-shaped loop (O, in along the hole to B, round B, back out);
// [zc + a, z1]: O minus B.  The hole's flat roof is a 2a bridge (4 mm for an M3 insert).
// Returns [rings, faces] as _hd_wg_clamp_block().
function _hd_wg_insert_block(O, B, z0, z1, zc, a, base=0, bottom=true, ab=180) =
    let(L = _hd_wg_clamp_loops(O, B, a, a, 0, 0), O2 = L[0], B2 = L[1],
        iOp = L[3], iOm = L[4], iBp = L[5], iBm = L[6],
        nO = len(O2), nB = len(B2),
        // rings: O2 at z0, zc - a, zc + a, z1 (0, 2, 4, 6), B2 likewise (1, 3, 5, 7)
        rings = [for (z = [z0, zc - a, zc + a, z1]) each [[O2, z], [B2, z]]],
        off = [for (o = _hd_offsets([for (r = rings) r[0]])) base + o],
        ix = function(r) [for (i = [0:len(rings[r][0]) - 1]) off[r] + i],
        at = function(r, list) [for (i = list) off[r] + i],
        cl = function(k) concat(at(2 * k, _hd_wg_run(iOp, iOm, 1, nO)), at(2 * k + 1, _hd_wg_run(iBm, iBp, -1, nB))),
        // the hole's floor (level 1) and roof (level 2) between B and O
        fl = function(k) concat(at(2 * k, _hd_wg_run(iOm, iOp, 1, nO)), at(2 * k + 1, _hd_wg_run(iBp, iBm, -1, nB))),
        u = [cos(ab), sin(ab)], vb = _hd_extreme(B2, u), vo = _hd_extreme(O2, u),
        rev = function(f) [for (i = [len(f) - 1:-1:0]) f[i]],
        top = _hd_keyhole(ix(6), [[ix(7), vb, vo]]),
        bot = _hd_keyhole(ix(0), [[ix(1), vb, vo]]),
        faces = concat(
            [top], bottom ? [rev(bot)] : [],
            [fl(1), rev(fl(2))],
            _hd_wall(off[0], off[2], nO), _hd_wall(off[4], off[6], nO),
            _hd_wall(off[1], off[3], nB, hole=true), _hd_wall(off[5], off[7], nB, hole=true),
            _hd_wg_wall_idx(cl(1), cl(2))))
    [rings, faces];

// Either clamp in a block from z0 to z1: the nut clamp [hole, nut_flats, nut_width, nut_offset,
// screw_z] (_hd_wg_clamp_block) or the insert clamp [hole, screw_z] (_hd_wg_insert_block); screw_z
// from z0.
function _hd_wg_clamp_of(O, B, z0, z1, clamp, base=0, bottom=true, ab=180) =
    len(clamp) == 2 ? _hd_wg_insert_block(O, B, z0, z1, z0 + clamp[1], clamp[0] / 2, base, bottom, ab)
    : _hd_wg_clamp_block(O, B, z0, z1, z0 + clamp[4], clamp[0] / 2, clamp[1] / 2, clamp[3], clamp[3] + clamp[2],
                         base, bottom, ab);

// Checks the clamp arguments against the block they go into; returns true.  clamp = [hole, nut
// across flats, nut slot width, slot's inner face from the axis, screw axis height]; O the block's
// outline, B the input hole, [z0, z1] its span.
function _hd_wg_check_clamp(clamp, O, B, z0, z1, who) =
    is_list(clamp) && len(clamp) == 2 ? _hd_wg_check_insert_clamp(clamp, O, B, z0, z1, who)
    : _hd_wg_check_nut_clamp(clamp, O, B, z0, z1, who);

// The insert clamp [hole, screw_z] against its block: the hole narrower than the bore, inside the
// block's height; returns true.
function _hd_wg_check_insert_clamp(clamp, O, B, z0, z1, who) =
    assert(_hd_pos(clamp[0]) && _hd_pos(clamp[1]),
           str(who, ": clamp must be undef, [hole, nut_flats, nut_width, nut_offset, screw_z] or [hole, screw_z], all numbers > 0 (mm), got ", clamp))
    let(a = clamp[0] / 2, zc = z0 + clamp[1], by = max([for (p = B) abs(p[1])]))
    assert(a < by, str(who, ": the insert's hole (", 2 * a, " mm) must be narrower than the bore (", 2 * by, " mm)"))
    assert(zc - a > z0 && zc + a < z1,
           str(who, ": screw_z must leave the insert's hole inside the part: between ", a, " and ", z1 - z0 - a,
               " mm, got ", clamp[1]))
    true;

function _hd_wg_check_nut_clamp(clamp, O, B, z0, z1, who) =
    let(ok = is_list(clamp) && len(clamp) == 5 && len([for (c = clamp) if (!_hd_pos(c)) 1]) == 0)
    assert(ok, str(who, ": clamp must be undef or [hole, nut_flats, nut_width, nut_offset, screw_z], all numbers > 0 (mm), got ", clamp))
    let(a = clamp[0] / 2, n = clamp[1] / 2, s0 = clamp[3], s1 = clamp[3] + clamp[2], zc = clamp[4],
        bx = max([for (p = B) p[0]]), by = max([for (p = B) abs(p[1])]))
    assert(a < n, str(who, ": the set screw's hole (", 2 * a, " mm) must be narrower than the nut's slot (", 2 * n, " mm)"))
    assert(a < by, str(who, ": the set screw's hole (", 2 * a, " mm) must be narrower than the bore (", 2 * by, " mm)"))
    assert(s0 > bx, str(who, ": nut_offset (", s0, " mm) must be more than the bore's reach along +x (", bx, " mm)"))
    assert(_hd_inside_star(O, [s1, n]) && _hd_inside_star(O, [s1, -n]),
           str(who, ": the nut's slot (to ", s1, " mm from the axis, ", 2 * n, " mm wide) must lie inside the part"))
    assert(zc - 2 * n / sqrt(3) > z0 && zc + a < z1,
           str(who, ": screw_z must leave the nut's slot inside the part: between ", z0 + 2 * n / sqrt(3), " and ", z1 - a,
               " mm, got ", zc))
    true;

// Is p strictly inside the star-shaped loop l (about the origin)?
function _hd_inside_star(l, p) = norm(p) < _hd_radius_at(l, _hd_ang(p)) - 1e-9;

// The miter offset of a counter-clockwise loop by d inwards: OpenSCAD's offset(delta = -d).
function _hd_wg_offset(l, d) =
    d == 0 ? l
    : let(n = len(l))
      [for (i = [0:n - 1]) let(p = l[i], e1 = p - l[(i + n - 1) % n], e2 = l[(i + 1) % n] - p,
                               n1 = [-e1[1], e1[0]] / norm(e1), n2 = [-e2[1], e2[0]] / norm(e2))
          p + d * (n1 + n2) / (1 + n1 * n2)];


// ---------------------------------------------------------------------------------------------
// The dual-disk hub's clamp.  Both journals are under their bearings and the motor shaft ends
// inside the hub, so the set screw is reached from the hub's open end (z = 0, away from the
// motor): its hole runs along +x at height zc from the bore's D-flat through the nut's slot and a
// wall into a key pocket (x from p0 to p1, |y| <= q) open at z = 0, where a hex key's short arm
// turns it.  The nut's slot is open at z = 0 too (the nut drops in with the hub upside down and
// the screw holds it).  One polyhedron of slabs between the levels of the disk layers and of
// the clamp (zc - a, zc + a, and the slot's roof zc + 2 n / sqrt(3)); each slab's section is a
// layer loop minus the holes of its height: below the screw's hole the bore, the slot and the
// pocket; across it one loop (bore, hole, slot, hole, pocket); above it the bore and the slot;
// above the slot's roof the bore.  Layer loops and hole loops never change at the same level.

// Hole-facing wall triangles between two index lists of one counter-clockwise hole loop.
function _hd_wg_hole_wall_idx(lo, hi) =
    let(n = len(lo)) [for (i = [0:n - 1]) let(j = (i + 1) % n) each [[lo[i], hi[i], hi[j]], [lo[i], hi[j], lo[j]]]];

// layers: [[loop, z0, z1], ...] (star-shaped, each holding its crossings with its neighbours, as
// hd_wave_generator_disks() builds them); B: the input hole; clamp = [hole, nut_flats, nut_width,
// nut_offset, screw_z]; pocket = [p1, width]: the key pocket from the slot's outer wall
// (nut_offset + nut_width + wall, wall = p0 - s1 = the slot's inner wall, nut_offset - reach) to p1.
module _hd_wg_disk_clamp(layers, B, clamp, pocket, xs=undef) {
    a = clamp[0] / 2; n = clamp[1] / 2; s0 = clamp[3]; s1 = s0 + clamp[2]; zc = clamp[4];
    bx = max([for (p = B) p[0]]);
    p0 = s1 + (s0 - bx); p1 = pocket[0]; q = pocket[1] / 2;
    zA = zc - a; zB = zc + a; zN = zc + 2 * n / sqrt(3);
    nl = len(layers);
    top_z = layers[nl - 1][2];
    // bridges: the bore's towards 180 deg, the slot's and the pocket's radially from their outer corners
    aR = _hd_ang([s1, n]); aP = _hd_ang([p1, q]);
    bh = [_hd_wg_line_hit(B, a), _hd_wg_line_hit(B, -a)];
    B2 = _hd_dedup(_hd_insert(B, bh));
    iBp = _hd_wg_index_of(B2, bh[0][2]); iBm = _hd_wg_index_of(B2, bh[1][2]); nB = len(B2);
    R = [[s0, -n], [s1, -n], [s1, -a], [s1, a], [s1, n], [s0, n], [s0, a], [s0, -a]];
    P = [[p0, -q], [p1, -q], [p1, q], [p0, q], [p0, a], [p0, -a]];
    w0 = _hd_with_rays(layers[0][0], [180, aR, aP]);
    wt = _hd_with_rays(layers[nl - 1][0], [180]);
    loops = [for (k = [0:nl - 1]) k == 0 ? w0[0] : k == nl - 1 ? wt[0] : layers[k][0]];
    r0 = w0[1];
    rt = wt[1];
    lv = _hd_sort_nums(concat([for (l = layers) l[1]], [top_z, zA, zB, zN]));
    nlev = len(lv);
    // which layer a slab [lv[i], lv[i + 1]] is in; which holes it has (0 below the hole, 1 across, 2 above, 3 above the slot)
    lay = [for (i = [0:nlev - 2]) let(m = (lv[i] + lv[i + 1]) / 2) [for (k = [0:nl - 1]) if (layers[k][1] <= m && m <= layers[k][2]) k][0]];
    hs = [for (i = [0:nlev - 2]) let(m = (lv[i] + lv[i + 1]) / 2) m < zA ? 0 : m < zB ? 1 : m < zN ? 2 : 3];
    // rings per level: the loop of the slab below, of the slab above (the same ring when equal), B2, R, P
    below = [for (i = [0:nlev - 1]) i == 0 ? lay[0] : lay[i - 1]];
    above = [for (i = [0:nlev - 1]) i == nlev - 1 ? lay[nlev - 2] : lay[i]];
    rings = [for (i = [0:nlev - 1]) each concat([[loops[below[i]], lv[i]]],
                                               below[i] == above[i] ? [] : [[loops[above[i]], lv[i]]],
                                               [[B2, lv[i]], [R, lv[i]], [P, lv[i]]])];
    off = _hd_offsets([for (r = rings) r[0]]);
    first = [for (i = 0, r = 0; i < nlev; r = r + (below[i] == above[i] ? 4 : 5), i = i + 1) r];
    oB = function(i) off[first[i]];                                   // the loop below level i
    oA = function(i) off[first[i] + (below[i] == above[i] ? 0 : 1)];  // the loop above
    hB = function(i) off[first[i] + (below[i] == above[i] ? 1 : 2)];
    hR = function(i) hB(i) + nB;
    hP = function(i) hR(i) + 8;
    seq = function(o, m) [for (j = [0:m - 1]) o + j];
    rev = function(f) [for (j = [len(f) - 1:-1:0]) f[j]];
    H = function(i) concat([hR(i) + 7, hR(i) + 0, hR(i) + 1, hR(i) + 2, hP(i) + 5, hP(i) + 0, hP(i) + 1, hP(i) + 2,
                            hP(i) + 3, hP(i) + 4, hR(i) + 3, hR(i) + 4, hR(i) + 5, hR(i) + 6],
                           [for (j = _hd_wg_run(iBp, iBm, 1, nB)) hB(i) + j]);
    holes_at = function(i, h) h == 0 ? [[seq(hB(i), nB), _hd_extreme(B2, [-1, 0]), r0[0]], [seq(hR(i), 8), 4, r0[1]],
                                        [seq(hP(i), 6), 2, r0[2]]]
                               : [[seq(hB(i), nB), _hd_extreme(B2, [-1, 0]), rt[0]]];
    // walls: each layer's loop in one band, each hole phase's loops in one band (no face meets
    // them at the levels between, so those rings' points stay unused and no wall is cut there)
    at = function(z) [for (i = [0:nlev - 1]) if (abs(lv[i] - z) < 1e-9) i][0];
    ph = [[0, zA], [zA, zB], [zB, zN], [zN, top_z]];
    walls = concat(
        [for (k = [0:nl - 1]) each _hd_wall(oA(at(layers[k][1])), oB(at(layers[k][2])), len(loops[k]))],
        [for (h = [0:3]) let(i = at(ph[h][0]), j = at(ph[h][1])) each concat(
            h == 1 ? _hd_wg_hole_wall_idx(H(i), H(j)) : _hd_wall(hB(i), hB(j), nB, hole=true),
            h == 0 || h == 2 ? _hd_wall(hR(i), hR(j), 8, hole=true) : [],
            h == 0 ? _hd_wall(hP(i), hP(j), 6, hole=true) : [])]);
    inner = function(i) concat([hR(i) + 7, hR(i) + 6], [for (j = _hd_wg_run(iBp, iBm, -1, nB)) hB(i) + j]);
    middle = function(i) [hR(i) + 2, hP(i) + 5, hP(i) + 4, hR(i) + 3];
    steps = [for (i = [1:nlev - 2]) each
        lv[i] == zA ? [inner(i), middle(i)]
        : lv[i] == zB ? [rev(inner(i)), rev(middle(i)), rev(seq(hP(i), 6))]
        : lv[i] == zN ? [rev(seq(hR(i), 8))]
        : below[i] == above[i] ? []
        : !is_undef(xs) && len(xs[below[i]]) == 2
          ? _hd_wg_step(loops[below[i]], oB(i), loops[above[i]], oA(i), xs[below[i]])
          : concat(_hd_outside_faces(loops[below[i]], oB(i), loops[above[i]], oA(i)),
                   [for (f = _hd_outside_faces(loops[above[i]], oA(i), loops[below[i]], oB(i))) rev(f)])];
    bottom = _hd_keyhole(seq(oA(0), len(loops[lay[0]])), holes_at(0, 0));
    top = _hd_keyhole(seq(oB(nlev - 1), len(loops[lay[nlev - 2]])), holes_at(nlev - 1, 3));
    _hd_polyhedron(rings, concat([rev(bottom), top], steps, walls));
}

// Numbers sorted ascending, duplicates (closer than 1e-9) removed.
function _hd_sort_nums(l) = let(s = [for (x = _hd_sort([for (v = l) [v, v]])) x[0]])
    [for (i = [0:len(s) - 1]) if (i == 0 || s[i] - s[i - 1] > 1e-9) s[i]];

// Checks the dual-disk clamp against the hub's layers; returns true.  Mirrored by
// generator.kit.clamp_dims(): the pocket and the slot inside the layers they cross, the clamp's
// levels (zc - a, zc + a, the slot's roof) inside the hub and off the layers' steps.
function _hd_wg_check_disk_clamp(clamp, pocket, layers, B, who) =
    let(ok = is_list(clamp) && len(clamp) == 5 && len([for (c = clamp) if (!_hd_pos(c)) 1]) == 0
             && is_list(pocket) && len(pocket) == 2 && _hd_pos(pocket[0]) && _hd_pos(pocket[1]))
    assert(ok, str(who, ": clamp must be undef or [hole, nut_flats, nut_width, nut_offset, screw_z] and clamp_pocket ",
                   "[end, width], all numbers > 0 (mm), got ", clamp, ", ", pocket))
    let(a = clamp[0] / 2, n = clamp[1] / 2, s0 = clamp[3], s1 = s0 + clamp[2], zc = clamp[4],
        bx = max([for (p = B) p[0]]), by = max([for (p = B) abs(p[1])]), p0 = s1 + (s0 - bx), q = pocket[1] / 2,
        zs = [zc - a, zc + a, zc + 2 * n / sqrt(3)], top = layers[len(layers) - 1][2],
        steps = [for (l = layers) l[1]],
        inside = function(p, z) len([for (l = layers) if (l[1] < z && l[2] > 0 && !_hd_inside_star(l[0], p)) 1]) == 0)
    assert(a < n && a < by && a < q, str(who, ": the set screw's hole (", 2 * a, " mm) must be narrower than the nut's slot, ",
                                         "the bore and the key pocket"))
    assert(s0 > bx && pocket[0] > p0, str(who, ": nut_offset must be more than the bore's reach (", bx,
                                          " mm) and the pocket must end beyond ", p0, " mm"))
    assert(zs[0] > 0 && zs[2] < top && min([for (z = zs, t = steps) abs(z - t)]) > 0.01,
           str(who, ": screw_z must put the clamp inside the hub (0 to ", top, " mm) off the layers' steps ", steps, ", got ", zc))
    assert(inside([s1, n], zs[2]) && inside([s1, -n], zs[2]) && inside([pocket[0], q], zs[1]) && inside([pocket[0], -q], zs[1]),
           str(who, ": the nut's slot and the key pocket must lie inside the hub's layers"))
    true;

// The step faces between two star-shaped loops X (below, ring offset ox) and Y (above, oy) that
// cross at exactly the two points c (held by both, as identical points): X's run outside Y closed
// by Y's run inside X, facing up, and Y's run outside X closed by X's run inside Y, facing down.
// _hd_outside_faces() for this case, by index arithmetic: one radius lookup decides the runs.
function _hd_wg_step(X, ox, Y, oy, c) =
    let(nx = len(X), ny = len(Y),
        ix = [for (q = c) _hd_wg_index_of(X, q)], iy = [for (q = c) _hd_wg_index_of(Y, q)],
        // X's run from c[0] to c[1] (counter-clockwise): outside Y?
        m = (ix[0] + floor(((ix[1] - ix[0] + nx) % nx) / 2)) % nx,
        out01 = norm(X[m]) > _hd_radius_at(Y, _hd_ang(X[m])),
        a = out01 ? 0 : 1, b = 1 - a,                     // X is outside Y from c[a] to c[b]
        up = concat([for (i = _hd_wg_run(ix[a], ix[b], 1, nx)) ox + i],
                    [for (j = _hd_wg_run(iy[b], iy[a], -1, ny)) if (j != iy[b] && j != iy[a]) oy + j]),
        dn = concat([for (j = _hd_wg_run(iy[b], iy[a], 1, ny)) oy + j],
                    [for (i = _hd_wg_run(ix[a], ix[b], -1, nx)) if (i != ix[a] && i != ix[b]) ox + i]))
    [up, [for (k = [len(dn) - 1:-1:0]) dn[k]]];
