//////////////////////////////////////////////////////////////////////
// LibFile: _hd_common.scad
//   Private helpers shared by the hdgear SCAD library: flexspline.scad and
//   wave_generator.scad include this file from their own folder, so a folder
//   holding the library must hold it too.  Functions and modules only, no
//   top-level variables and no geometry, so including it any number of times
//   is harmless.  Everything here is internal (leading underscore, not part of
//   the documented API) and may change without notice.
//   .
//   circular_spline.scad deliberately does not include it: that file and
//   involute.scad form a two-file folder that must stay self-contained, so it
//   keeps its own facet count helper _hd_cs_fragments() (the same rule as
//   _hd_frag() without fn).
// Includes:
//   include <_hd_common.scad>
// FileGroup: hdgear
// FileSummary: Private helpers shared by flexspline.scad and wave_generator.scad (no public API).
//////////////////////////////////////////////////////////////////////


// Is x a number > 0?
function _hd_pos(x) = is_num(x) && x > 0;

// Is l a list of at least nmin [x, y] number pairs?
function _hd_is_path(l, nmin=3) =
    is_list(l) && len(l) >= nmin
    && len([for (p = l) if (!(is_list(p) && len(p) == 2 && is_num(p[0]) && is_num(p[1]))) 1]) == 0;

// Number of segments of a circle of radius r: fn if given, else OpenSCAD's own rule from $fn, $fa, $fs.
function _hd_frag(r, fn=undef) =
    !is_undef(fn) ? max(3, fn)
    : $fn > 0 ? max(3, floor($fn))
    : ceil(max(min(360 / $fa, r * 2 * PI / $fs), 5));

// The width across the flats of a circle(d = d) as OpenSCAD draws it: a polygon of _hd_frag(d / 2) sides
// (the caller's $fn, $fa, $fs), its corners on the circle: d cos(180 / sides). The part files' asserts
// hold a hole's flats against the screw or shaft that passes it.
function _hd_hole_flats(d) = d * cos(180 / _hd_frag(d / 2));

// The 2D input hole at the origin: with hex, a hexagon of hex across flats (flats parallel to
// the x axis); else a circle of diameter bore, with bore_flat cut to a D-bore (flat on +x at
// distance bore_flat from the centre).  No checks; the body of hd_wave_generator_bore2d().
module _hd_bore2d(bore, bore_flat=undef, hex=undef) {
    if (!is_undef(hex)) {
        rotate(30) circle(r = hex / sqrt(3), $fn = 6);
    } else if (is_undef(bore_flat)) {
        circle(d = bore);
    } else {
        intersection() {
            circle(d = bore);
            translate([-bore, -bore]) square([bore + bore_flat, 2 * bore]);
        }
    }
}


// ---------------------------------------------------------------------------------------------
// One-polyhedron builders.  OpenSCAD 2021.01 unions or subtracts 3D solids with CGAL, which
// costs about 0.5 s per simple solid; a polyhedron() is exported as it is.  The parts with
// steps (a roller carrier's pegs, a flange's nut traps, a dual-disk hub's layers) are therefore
// built here as one closed polyhedron of horizontal faces and vertical walls.  A horizontal
// face with holes is given as ONE face polygon that visits each hole through a zero-width
// "keyhole" bridge; OpenSCAD triangulates polyhedron faces itself (libtess2), so no
// triangulation is done in SCAD.  Conventions: 2D loops are counter-clockwise lists of [x, y]
// [mm]; the outer loops are star-shaped about the origin (polar angle strictly increasing);
// faces are built counter-clockwise seen from outside and reversed for polyhedron() at the end.

// Polar angle of p in [0, 360) [deg].
function _hd_ang(p) = let(a = atan2(p[1], p[0])) a < 0 ? a + 360 : a;

// z component of the cross product of two 2D vectors.
function _hd_cross(a, b) = a[0] * b[1] - a[1] * b[0];

// The n points of circle(r) as OpenSCAD draws it (vertex i at a0 + 360 i / n deg), about c.
function _hd_circle_pts(r, n, c=[0, 0], a0=0) = [for (i = [0:n - 1]) let(a = a0 + 360 * i / n) c + r * [cos(a), sin(a)]];

// Sort a list of [key, value] pairs by key (quicksort).
function _hd_sort(l) =
    len(l) <= 1 ? l
    : let(p = l[floor(len(l) / 2)][0])
      concat(_hd_sort([for (x = l) if (x[0] < p) x]), [for (x = l) if (x[0] == p) x],
             _hd_sort([for (x = l) if (x[0] > p) x]));

// A closed loop without repeated consecutive points (closer than 1e-9 mm), the first not repeated at the end.
function _hd_dedup(l) =
    let(n = len(l)) [for (i = [0:n - 1]) if (norm(l[i] - l[(i + 1) % n]) > 1e-9) l[i]];

// Points sorted counter-clockwise by polar angle about the origin, duplicates removed.  A natural
// merge sort: the loops handled here arrive as a few ascending runs (the loops they are made of).
function _hd_by_angle(pts) =
    let(kv = [for (p = pts) [_hd_ang(p), p]], n = len(kv),
        starts = concat([0], n < 2 ? [] : [for (i = [1:n - 1]) if (kv[i][0] < kv[i - 1][0]) i], [n]),
        runs = [for (r = [0:len(starts) - 2]) [for (i = [starts[r]:starts[r + 1] - 1]) kv[i]]])
    n == 0 ? [] : _hd_dedup([for (x = _hd_merge_all(runs)) x[1]]);
function _hd_merge_all(runs) =
    len(runs) == 1 ? runs[0]
    : _hd_merge_all([for (i = [0:2:len(runs) - 1]) i + 1 < len(runs) ? _hd_merge(runs[i], runs[i + 1]) : runs[i]]);
// Merge two lists of [key, value] sorted by key (strictly increasing within each): each
// element's place is found with lookup() on the other list's keys (a C++ search).
function _hd_merge(A, B) =
    let(n = len(A), m = len(B),
        tb = [for (j = [0:m - 1]) [B[j][0], j]],
        pa = [for (i = [0:n - 1]) i + (A[i][0] < B[0][0] ? 0 : floor(lookup(A[i][0], tb)) + 1)],  // ties: B first
        ta = [for (i = [0:n - 1]) [pa[i], i]])
    [for (k = [0:n + m - 1]) let(i = k < pa[0] ? -1 : min(n - 1, floor(lookup(k, ta))))
        i >= 0 && pa[i] == k ? A[i] : B[k - i - 1]];

// Convex hull of 2D points surrounding the origin (the origin strictly inside), counter-clockwise,
// collinear points dropped: a Graham scan in polar-angle order from the point farthest out.
function _hd_hull(pts) =
    let(s = _hd_by_angle(pts), n = len(s),
        far = max([for (p = s) norm(p)]),
        k = [for (i = [0:n - 1]) if (norm(s[i]) == far) i][0],
        r = [for (i = [0:n - 1]) s[(i + k) % n]],
        st = _hd_graham(concat(r, [r[0]]), 1, [r[0]]))
    [for (i = [0:len(st) - 2]) st[i]];   // the scan ends on r[0] again
function _hd_graham(p, i, st) =
    i == len(p) ? st : _hd_graham(p, i + 1, concat(_hd_pop(st, p[i]), [p[i]]));
function _hd_pop(st, q) =
    let(n = len(st))
    n >= 2 && _hd_cross(st[n - 1] - st[n - 2], q - st[n - 1]) <= 1e-12 * norm(q - st[n - 2]) ^ 2
    ? _hd_pop([for (i = [0:n - 2]) st[i]], q) : st;

// Is p strictly inside the convex counter-clockwise loop c?
function _hd_inside(c, p) =
    let(n = len(c)) min([for (i = [0:n - 1]) _hd_cross(c[(i + 1) % n] - c[i], p - c[i])]) > 1e-9;

// Crossing points of the edges of two loops a and b, both star-shaped about the origin: each
// edge of a is tried against the edges of b over the same polar angles only.
function _hd_crossings(a, b) = [for (x = _hd_crossings_at(a, b)) x[4]];

// The same crossings with where they lie: [[edge of a, t along it, edge of b, u along it, point], ...].
function _hd_crossings_at(a, b) =
    let(n = len(a), m = len(b), wb = _hd_unwrap(b))
    [for (i = [0:n - 1])
        let(p = a[i], e = a[(i + 1) % n] - p, j0 = _hd_edge_at(b, _hd_ang(p), wb),
            j1 = _hd_edge_at(b, _hd_ang(a[(i + 1) % n]), wb), span = (j1 - j0 + m) % m)
        for (k = [0:span]) let(j = (j0 + k) % m, q = b[j], f = b[(j + 1) % m] - q, den = _hd_cross(e, f))
            if (abs(den) > 1e-12)
                let(t = _hd_cross(q - p, f) / den, u = _hd_cross(q - p, e) / den)
                if (t >= 0 && t < 1 && u >= 0 && u < 1) [i, t, j, u, p + t * e]];

// Loop l with the points hits = [[edge index, t along the edge, point], ...] inserted on their
// edges (in order of t; a point at t = 0 is the edge's first vertex already).
function _hd_insert(l, hits) =
    len(hits) == 0 ? l
    : [for (i = [0:len(l) - 1])
          each concat([l[i]], [for (h = _hd_sort([for (h = hits) if (h[0] == i && h[1] > 1e-12) [h[1], h[2]]])) h[1]])];

// Keep the part of a convex loop with x <= x0 (a D-flat): one Sutherland-Hodgman clip.
function _hd_clip_x(l, x0) =
    let(n = len(l))
    [for (i = [0:n - 1]) let(p = l[i], q = l[(i + 1) % n])
        each concat(p[0] <= x0 ? [p] : [],
                    (p[0] - x0) * (q[0] - x0) < 0 ? [p + (x0 - p[0]) / (q[0] - p[0]) * (q - p)] : [])];

// The input hole of _hd_bore2d() as a counter-clockwise loop; fn as in _hd_frag().
function _hd_bore_loop(bore, bore_flat=undef, hex=undef, fn=undef) =
    !is_undef(hex) ? _hd_circle_pts(hex / sqrt(3), 6, a0=30)
    : let(c = _hd_circle_pts(bore / 2, _hd_frag(bore / 2, fn)))
      is_undef(bore_flat) ? c : _hd_clip_x(c, bore_flat);

// Polar angles of a star-shaped loop unwrapped to increase from the first point's [deg], as a
// lookup() table [[angle, index], ...].
function _hd_unwrap(l) = let(a0 = _hd_ang(l[0])) [for (i = [0:len(l) - 1]) [a0 + _hd_mod360(_hd_ang(l[i]) - a0), i]];

// Index (into the loop) of the edge of a star-shaped loop that the ray at angle a [deg] crosses;
// u = _hd_unwrap(l).  lookup() finds the last i with u[i] <= a (mod 360) in C++, which is far
// cheaper than a bisection in SCAD function calls.
function _hd_edge_at(l, a, u=undef) =
    let(w = is_undef(u) ? _hd_unwrap(l) : u, x = w[0][0] + _hd_mod360(a - w[0][0]))
    min(len(w) - 1, floor(lookup(x, w)));
function _hd_mod360(x) = let(r = x - 360 * floor(x / 360)) r >= 360 ? r - 360 : r;

// A star-shaped loop with a vertex added where each ray at the angles `angles` [deg] crosses it
// (none where the crossing is a vertex already).  Returns [loop, index of each ray's vertex].
function _hd_with_rays(l, angles) =
    let(n = len(l), w = _hd_unwrap(l),
        hits = [for (a = angles)
                    let(i = _hd_edge_at(l, a, w), p = l[i], e = l[(i + 1) % n] - p, u = [cos(a), sin(a)],
                        t = -_hd_cross(u, p) / _hd_cross(u, e))
                    [i, t, p + t * e]],
        out = [for (i = [0:n - 1])
                   each concat([l[i]], [for (h = _hd_sort([for (h = hits) if (h[0] == i && h[1] > 1e-9 && h[1] < 1 - 1e-9)
                                                                   [h[1], h[2]]])) h[1]])],
        pos = [for (h = hits) let(d = [for (q = out) norm(q - h[2])], m = min(d)) [for (k = [0:len(d) - 1]) if (d[k] == m) k][0]])
    [out, pos];

// Index in loop l of the point farthest along the unit direction u.
function _hd_extreme(l, u) = let(d = [for (p = l) p * u], m = max(d)) [for (k = [0:len(d) - 1]) if (d[k] == m) k][0];

// One face polygon (global indices, counter-clockwise seen from +z) of the region inside the
// outer loop and outside the holes.  outer = indices of the outer loop; holes = list of
// [indices of a counter-clockwise hole loop, index in that loop where its bridge starts,
// position in `outer` where the bridge ends].  Bridges must not cross each other or a hole.
function _hd_keyhole(outer, holes) =
    [for (j = [0:len(outer) - 1])
        each concat([outer[j]],
                    [for (h = holes) if (h[2] == j)
                        let(m = len(h[0])) each concat([for (k = [0:m]) h[0][(h[1] - k + m * 2) % m]], [outer[j]])])];

// Wall triangles of a loop between two rings of the same loop (global index offsets lo, hi, n points),
// facing out of the loop (outer boundary) or into it (hole).
// Triangles, not quads: OpenSCAD hands every face of more than three points to its polygon
// tessellator, which costs more than the whole wall otherwise.
function _hd_wall(lo, hi, n, hole=false) =
    [for (i = [0:n - 1]) let(j = (i + 1) % n)
        each (hole ? [[lo + i, hi + i, hi + j], [lo + i, hi + j, lo + j]]
                   : [[lo + i, lo + j, hi + j], [lo + i, hi + j, hi + i]])];

// Global index offset of each ring in a list of rings (each a list of points).
function _hd_offsets(rings) = [for (k = 0, o = 0; k < len(rings); o = o + len(rings[k]), k = k + 1) o];

// polyhedron() from rings of [x, y] loops at heights z ([[loop, z], ...]) and faces built
// counter-clockwise seen from outside (reversed here: polyhedron() wants them clockwise).
module _hd_polyhedron(rings, faces) {
    polyhedron([for (r = rings, p = r[0]) [p[0], p[1], r[1]]], [for (f = faces) [for (k = [len(f) - 1:-1:0]) f[k]]],
               convexity = 6);
}

// Clip loop l (counter-clockwise) to the inside of the convex counter-clockwise loop c
// (Sutherland-Hodgman): their intersection, the 2D intersection() of two convex polygons.
function _hd_clip(l, c, i=0) =
    i == len(c) || len(l) == 0 ? _hd_dedup(l)
    : let(a = c[i], e = c[(i + 1) % len(c)] - a, n = len(l),
          side = [for (p = l) _hd_cross(e, p - a)])
      _hd_clip([for (k = [0:n - 1]) let(k1 = (k + 1) % n)
                   each concat(side[k] >= 0 ? [l[k]] : [],
                               side[k] * side[k1] < 0 ? [l[k] + side[k] / (side[k] - side[k1]) * (l[k1] - l[k])] : [])],
               c, i + 1);

// Radius of a star-shaped loop in the direction a [deg]; u = _hd_unwrap(l).
function _hd_radius_at(l, a, u=undef) =
    let(i = _hd_edge_at(l, a, u), p = l[i], e = l[(i + 1) % len(l)] - p, d = [cos(a), sin(a)])
    norm(p - _hd_cross(d, p) / _hd_cross(d, e) * e);

// Is angle x inside the counter-clockwise open interval (a, b) [deg]?
function _hd_between(x, a, b) = let(d = _hd_mod360(x - a)) d > 0 && d < _hd_mod360(b - a);

// The faces (counter-clockwise seen from +z, global indices) of the part of star-shaped loop X
// (ring offset ox) outside star-shaped loop Y (ring offset oy): one face per run of X's vertices
// outside Y, closed by Y's vertices back between the run's ends.  Both loops must hold every
// point where they cross (as identical points); bridged as an annulus when Y lies inside X.
function _hd_outside_faces(X, ox, Y, oy) =
    let(n = len(X), m = len(Y), wy = _hd_unwrap(Y),
        cls = [for (p = X) let(d = norm(p) - _hd_radius_at(Y, _hd_ang(p), wy)) d > 1e-9 ? 1 : d < -1e-9 ? -1 : 0],
        on = [for (i = [0:n - 1]) if (cls[i] <= 0) i])
    len(on) == 0
    ? // Y lies inside X: an annulus, bridged from X's first point inwards
      [_hd_keyhole([for (i = [0:n - 1]) ox + i], [[[for (j = [0:m - 1]) oy + j], _hd_extreme(Y, X[0] / norm(X[0])), 0]])]
    : [for (k = [0:len(on) - 1])
          let(s = on[k], t0 = on[(k + 1) % len(on)], t = t0 > s ? t0 : t0 + n)
          if (t - s > 1 && cls[(s + 1) % n] == 1)
              let(as = _hd_ang(X[s]), at = _hd_ang(X[t % n]),
                  // Y's points strictly between the ends, clockwise from the end t: from the last
                  // one at or before angle at (not t itself) back to the first one after angle as
                  je0 = _hd_edge_at(Y, at, wy),
                  je = norm(Y[je0] - X[t % n]) < 1e-9 ? (je0 + m - 1) % m : je0,
                  js = (_hd_edge_at(Y, as, wy) + 1) % m,
                  cnt = _hd_between(_hd_ang(Y[js]), as, at) ? (je - js + m) % m + 1 : 0,
                  ord = [for (k = [0:1:cnt - 1]) (je - k + m) % m])
              concat([for (i = [s:t]) ox + i % n], [for (j = ord) oy + j])];

// One polyhedron of layers stacked along z, each a star-shaped loop (counter-clockwise, about the
// origin), with an input hole through all of them: layers = [[loop, z0, z1], ...] with z1 of
// each layer the z0 of the next; hole = a convex loop around the origin inside every layer, or
// [] for none.  The steps between layers become the up- and down-facing faces of
// _hd_outside_faces(): each loop must already hold, as identical points, every point where it
// crosses a neighbour (e.g. _hd_crossings() of the two, added with _hd_by_angle()).
module _hd_layer_stack(layers, hole) {
    _hd_layer_stack_(_hd_merge_layers(layers), hole);
}
// Consecutive layers with the same loop become one.
function _hd_merge_layers(l, i=0, acc=[]) =
    i == len(l) ? acc
    : len(acc) > 0 && acc[len(acc) - 1][0] == l[i][0]
      ? _hd_merge_layers(l, i + 1, [for (k = [0:len(acc) - 1]) k < len(acc) - 1 ? acc[k] : [l[i][0], acc[k][1], l[i][2]]])
      : _hd_merge_layers(l, i + 1, concat(acc, [l[i]]));
module _hd_layer_stack_(layers, hole) {
    nl = len(layers);
    aug = [for (l = layers) l[0]];
    // the hole's bridges (bottom and top) leave at the first loop's polar angle 90 deg
    ab = 90;
    first = _hd_with_rays(aug[0], [ab]);
    last = nl == 1 ? first : _hd_with_rays(aug[nl - 1], [ab]);
    loops = [for (k = [0:nl - 1]) k == 0 ? first[0] : k == nl - 1 ? last[0] : aug[k]];
    holed = len(hole) > 0;
    rings = concat([for (k = [0:nl - 1]) each [[loops[k], layers[k][1]], [loops[k], layers[k][2]]]],
                   holed ? [[hole, layers[0][1]], [hole, layers[nl - 1][2]]] : []);
    off = _hd_offsets([for (r = rings) r[0]]);
    idx = function(r) [for (i = [0:len(rings[r][0]) - 1]) off[r] + i];
    vb = holed ? _hd_extreme(hole, [cos(ab), sin(ab)]) : 0;
    bottom = _hd_keyhole(idx(0), holed ? [[idx(2 * nl), vb, first[1][0]]] : []);
    top = _hd_keyhole(idx(2 * nl - 1), holed ? [[idx(2 * nl + 1), vb, last[1][0]]] : []);
    steps = [for (k = [0:nl - 2]) each concat(
        _hd_outside_faces(loops[k], off[2 * k + 1], loops[k + 1], off[2 * k + 2]),          // facing up
        [for (f = _hd_outside_faces(loops[k + 1], off[2 * k + 2], loops[k], off[2 * k + 1]))  // facing down
            [for (i = [len(f) - 1:-1:0]) f[i]]])];
    walls = concat([for (k = [0:nl - 1]) each _hd_wall(off[2 * k], off[2 * k + 1], len(loops[k]))],
                   holed ? _hd_wall(off[2 * nl], off[2 * nl + 1], len(hole), hole=true) : []);
    _hd_polyhedron(rings, concat([[for (i = [len(bottom) - 1:-1:0]) bottom[i]], top], steps, walls));
}


// =============================================================================================
// Kit parts as one polyhedron (housing.scad and coupons.scad include this file too, from their
// own folder).  The housing, motor mount, output hub and coupons have flat faces pierced by
// many off-axis holes (inserts, bolts, nut pockets, seats); each such face is ONE face polygon
// whose holes are bridged in automatically (_hd_face()), and the parts' bodies of revolution
// are built ring by ring at rotate_extrude()'s points (_hd_revolve_rings()).

// A loop of ring r as [global indices, its 2D points]: what _hd_face() takes.  off = _hd_offsets().
function _hd_ring_loop(rings, off, r) = [[for (i = [0:len(rings[r][0]) - 1]) off[r] + i], rings[r][0]];

// A face polygon reversed (an up-facing face built counter-clockwise from +z, turned to face down).
function _hd_flip(f) = [for (i = [len(f) - 1:-1:0]) f[i]];

// One face polygon (global indices, counter-clockwise seen from +z) of the region inside the
// loop `outer` and outside the loops `holes`, all given as [indices, points] (counter-clockwise;
// the holes disjoint, inside `outer`, each convex).  Every hole is joined to the face by a
// zero-width bridge as in _hd_keyhole(), found as earcut's hole elimination does: holes in order
// of their leftmost x, each from its leftmost point M to the nearest vertex of the face built so
// far (the outer loop and the holes joined before) that lies left of M and that M sees: the
// bridge crosses no loop edge and no earlier bridge, and leaves the vertex into the face (a
// vertex that ends a bridge is in the face twice, once on each side of it).  Such a vertex
// always exists, as the holes not joined yet lie right of M.
function _hd_face(outer, holes) =
    let(order = [for (x = _hd_sort([for (k = [0:1:len(holes) - 1]) [min([for (p = holes[k][1]) p[0]]), k]])) x[1]],
        loops = concat([outer], holes),
        edges = [for (l = loops) let(m = len(l[0]))
                     [for (i = [0:m - 1]) let(j = (i + 1) % m) [l[0][i], l[0][j], l[1][i], l[1][j]]]],
        boxes = [for (l = loops) _hd_box(l[1])])
    _hd_face_join([for (i = [0:len(outer[0]) - 1]) [outer[0][i], outer[1][i]]], holes, order, 0, edges, boxes, []);

// Axis-aligned bounding box [[xmin, ymin], [xmax, ymax]] of 2D points.
function _hd_box(pts) = [[min([for (p = pts) p[0]]), min([for (p = pts) p[1]])],
                         [max([for (p = pts) p[0]]), max([for (p = pts) p[1]])]];

// Join holes[order[k]], holes[order[k + 1]], ... to the face seq = [[index, point], ...];
// bridges: the bridges so far as edges.
function _hd_face_join(seq, holes, order, k, edges, boxes, bridges) =
    k == len(order) ? [for (e = seq) e[0]]
    : let(h = holes[order[k]], m = len(h[0]),
          xs = [for (p = h[1]) p[0]], xm = min(xs),
          lefts = [for (i = [0:m - 1]) if (xs[i] == xm) i],
          s = [for (i = lefts) if (h[1][i][1] == min([for (j = lefts) h[1][j][1]])) i][0],   // the lowest leftmost
          M = h[1][s],
          cand = [for (c = [0:len(seq) - 1]) if (seq[c][1][0] < M[0] - 1e-9) c],
          at = _hd_face_see(seq, cand, M, h[0][s], edges, boxes, bridges),
          T = seq[max(at, 0)])
      assert(at >= 0, "_hd_face(): a hole cannot be joined to the face (do two holes overlap?)")
      // ..., T, the hole clockwise from M round to M, T, ...
      _hd_face_join(concat([for (i = [0:at]) seq[i]], [for (j = [0:m]) let(i = (s - j + m) % m) [h[0][i], h[1][i]]],
                           [for (i = [at:len(seq) - 1]) seq[i]]),
                    holes, order, k + 1, edges, boxes, concat(bridges, [[h[0][s], T[0], M, T[1]]]));

// Position in seq of the candidate (positions cand) nearest to M that M sees; -1 if none.
function _hd_face_see(seq, cand, M, iM, edges, boxes, bridges) =
    len(cand) == 0 ? -1
    : let(d = [for (q = cand) norm(seq[q][1] - M)], dm = min(d),
          q = [for (i = [0:len(cand) - 1]) if (d[i] == dm) cand[i]][0],
          T = seq[q][1], iT = seq[q][0], lo = [min(M[0], T[0]), min(M[1], T[1])], hi = [max(M[0], T[0]), max(M[1], T[1])],
          n = len(seq), d1 = seq[(q + 1) % n][1] - T, d2 = seq[(q + n - 1) % n][1] - T, u = M - T,
          inside = _hd_cross(d1, d2) > 0 ? _hd_cross(d1, u) > 0 && _hd_cross(u, d2) > 0   // the face's corner at T
                                          : _hd_cross(d1, u) > 0 || _hd_cross(u, d2) > 0,
          blocked = !inside ? 1 : len([for (l = [0:len(edges) - 1])
                             if (boxes[l][0][0] <= hi[0] + 1e-9 && boxes[l][1][0] >= lo[0] - 1e-9
                                 && boxes[l][0][1] <= hi[1] + 1e-9 && boxes[l][1][1] >= lo[1] - 1e-9)
                                 for (e = edges[l])   // (the box test inline: a function call costs more)
                                     if (max(e[2][0], e[3][0]) >= lo[0] - 1e-9 && min(e[2][0], e[3][0]) <= hi[0] + 1e-9
                                         && max(e[2][1], e[3][1]) >= lo[1] - 1e-9 && min(e[2][1], e[3][1]) <= hi[1] + 1e-9
                                         && _hd_blocks(e, M, T, iM, iT)) 1])
                    + len([for (e = bridges) if (_hd_blocks(e, M, T, iM, iT)) 1]))
      blocked == 0 ? q : _hd_face_see(seq, [for (c = cand) if (c != q) c], M, iM, edges, boxes, bridges);

// Does the edge e = [index, index, point, point] touch the segment M-T (indices iM, iT) anywhere
// but at a shared end?
function _hd_blocks(e, M, T, iM, iT) =
    e[0] == iM || e[1] == iM || e[0] == iT || e[1] == iT ? false
    : let(a = e[2], b = e[3])
      max(a[0], b[0]) < min(M[0], T[0]) - 1e-9 || min(a[0], b[0]) > max(M[0], T[0]) + 1e-9
      || max(a[1], b[1]) < min(M[1], T[1]) - 1e-9 || min(a[1], b[1]) > max(M[1], T[1]) + 1e-9 ? false
      : let(d = T - M, f = b - a, tol = 1e-12 * (d * d + f * f),
            o1 = _hd_cross(d, a - M), o2 = _hd_cross(d, b - M), o3 = _hd_cross(f, M - a), o4 = _hd_cross(f, T - a))
        !((o1 > tol && o2 > tol) || (o1 < -tol && o2 < -tol) || (o3 > tol && o4 > tol) || (o3 < -tol && o4 < -tol));

// Rings of a body of revolution: one ring of n points per profile point [r, z] (r > 0), at
// rotate_extrude()'s angles (180 + 360 i / n deg), as [[loop, z], ...].  _hd_wall(off[i],
// off[i + 1], n) is then the surface swept by the profile's edge i -> i + 1 when the profile
// runs counter-clockwise in the (r, z) plane.
function _hd_revolve_rings(profile, n) = [for (p = profile) [_hd_circle_pts(p[0], n, a0=180), p[1]]];

// A chain of points without consecutive repeats (a zero-height step of a profile).
function _hd_chain(l) = [for (i = [0:len(l) - 1]) if (i == 0 || norm(l[i] - l[i - 1]) > 1e-9) l[i]];

// Are the circles [[centre, radius], ...] pairwise apart (by more than 1e-6 mm) and all inside
// the circle of radius r_max about the origin?  (A face polygon of _hd_face() needs disjoint holes.)
function _hd_circles_apart(circles, r_max) =
    let(n = len(circles))
    len([for (c = circles) if (norm(c[0]) + c[1] >= r_max) 1]) == 0
    && len([for (i = [0:1:n - 2], j = [i + 1:1:n - 1])
                if (norm(circles[i][0] - circles[j][0]) <= circles[i][1] + circles[j][1] + 1e-6) 1]) == 0;
