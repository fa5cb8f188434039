// Ray-primitive intersection in each primitive's local frame, shared by both tracers.
// The ray is mapped into the local frame without renormalising its direction, so the local t
// is the world t. Each function returns the first crossing strictly after tmin: re-shooting from
// a returned t never finds that crossing again, because the same ray and the same arithmetic give
// the same t, and `> tmin` excludes it.

vec3 csg_xyz(vec4 v) { return vec3(real(v.x), real(v.y), real(v.z)); }

CsgHit csg_miss() {
    CsgHit h;
    h.t = CSG_INF;
    h.n = vec3(0.0);
    h.leaf = CSG_NONE;
    h.enter = 0u;
    h.face = CSG_NONE;
    return h;
}

CsgHit csg_hit(real t, vec3 n, uint leaf, uint enter) {
    CsgHit h;
    h.t = t;
    h.n = n;
    h.leaf = leaf;
    h.enter = enter;
    h.face = CSG_NONE;
    return h;
}

// A direction with no zero components, so slab tests never compute 0 * inf.
vec3 csg_safe_inverse(vec3 d) {
    real e = 1e-30;
    return vec3(1.0 / (abs(d.x) > e ? d.x : (d.x >= 0.0 ? e : -e)),
                1.0 / (abs(d.y) > e ? d.y : (d.y >= 0.0 ? e : -e)),
                1.0 / (abs(d.z) > e ? d.z : (d.z >= 0.0 ? e : -e)));
}

// Where the ray enters the box at or after tmin; CSG_INF when it misses the box there. The C++
// build has its own copy (core/kernel_native.h, CSG_NATIVE_BOX_ENTRY): the same operations in the same
// order, two axes per SSE2 instruction, so the same bits.
#ifndef CSG_NATIVE_BOX_ENTRY
real csg_box_entry(vec4 bmin, vec4 bmax, vec3 o, vec3 inv_d, real tmin) {
    vec3 a = (csg_xyz(bmin) - o) * inv_d;
    vec3 b = (csg_xyz(bmax) - o) * inv_d;
    vec3 lo = min(a, b);
    vec3 hi = max(a, b);
    real t_near = max(max(lo.x, lo.y), max(lo.z, tmin));
    real t_far = min(min(hi.x, hi.y), hi.z);
    return t_near <= t_far ? t_near : CSG_INF;
}
#endif

// Does the ray meet the box somewhere in [tmin, tmax]?
bool csg_box_hit(vec4 bmin, vec4 bmax, vec3 o, vec3 inv_d, real tmin, real tmax) {
    real entry = csg_box_entry(bmin, bmax, o, inv_d, tmin);
    return entry < CSG_INF && entry <= tmax;
}

// A convex primitive meets a line in one interval; its first crossing after tmin is the near end
// (entering) if that lies beyond tmin, else the far end (exiting).
CsgHit csg_interval_hit(real t_near, vec3 n_near, real t_far, vec3 n_far, real tmin, uint leaf) {
    if (t_near > t_far) return csg_miss();
    if (t_near > tmin && t_near < CSG_INF) return csg_hit(t_near, n_near, leaf, 1u);
    if (t_far > tmin && t_far < CSG_INF) return csg_hit(t_far, n_far, leaf, 0u);
    return csg_miss();
}

CsgHit csg_intersect_box(vec3 o, vec3 d, real tmin, uint leaf) {
    real t_near = -CSG_INF;
    real t_far = CSG_INF;
    vec3 n_near = vec3(0.0);
    vec3 n_far = vec3(0.0);
    for (int axis = 0; axis < 3; axis++) {
        real oa = axis == 0 ? o.x : (axis == 1 ? o.y : o.z);
        real da = axis == 0 ? d.x : (axis == 1 ? d.y : d.z);
        vec3 e = vec3(axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0);
        if (da == 0.0) {
            if (oa < 0.0 || oa > 1.0) return csg_miss();
            continue;
        }
        real t0 = (0.0 - oa) / da;
        real t1 = (1.0 - oa) / da;
        // Entering through the face the ray travels towards: 0-face when going +, 1-face when -.
        real tn = da > 0.0 ? t0 : t1;
        real tf = da > 0.0 ? t1 : t0;
        vec3 nn = da > 0.0 ? -e : e;
        if (tn > t_near) { t_near = tn; n_near = nn; }
        if (tf < t_far) { t_far = tf; n_far = -nn; }
    }
    return csg_interval_hit(t_near, n_near, t_far, n_far, tmin, leaf);
}

CsgHit csg_intersect_sphere(vec3 o, vec3 d, real tmin, uint leaf) {
    real a = dot(d, d);
    real b = dot(o, d);
    real c = dot(o, o) - 1.0;
    if (a == 0.0) return csg_miss();
    // b^2 - a c computed as a (1 - |f|^2), f the line's closest point to the center: from a far
    // eye b^2 and a c are huge and nearly equal, and in float their difference is noise at
    // grazing angles (Haines et al., "Precision improvements for ray/sphere intersection").
    vec3 f = o - (b / a) * d;
    real disc = a * (1.0 - dot(f, f));
    if (disc < 0.0) return csg_miss();
    // The cancellation-free pair of roots: q = -(b + sign(b) sqrt(disc)), roots q/a and c/q.
    real q = -(b + (b >= 0.0 ? sqrt(disc) : -sqrt(disc)));
    real t0 = q / a;
    real t1 = q != 0.0 ? c / q : t0;
    real tn = min(t0, t1);
    real tf = max(t0, t1);
    // csg_interval_hit's choice, with only the chosen crossing's normal computed.
    if (tn > tf) return csg_miss();
    if (tn > tmin && tn < CSG_INF) return csg_hit(tn, o + tn * d, leaf, 1u);
    if (tf > tmin && tf < CSG_INF) return csg_hit(tf, o + tf * d, leaf, 0u);
    return csg_miss();
}

// Frustum 0 <= z <= 1 with radius r(z) = r0 + (r1 - r0) z: the z slab intersected with the
// quadric x^2 + y^2 <= r(z)^2. Inside the slab r(z) >= 0, so only the right nappe can count.
CsgHit csg_intersect_cone(vec3 o, vec3 d, real r0, real r1, real tmin, uint leaf) {
    real tz_near = -CSG_INF;
    real tz_far = CSG_INF;
    if (d.z == 0.0) {
        if (o.z < 0.0 || o.z > 1.0) return csg_miss();
    } else {
        real ta = (0.0 - o.z) / d.z;
        real tb = (1.0 - o.z) / d.z;
        tz_near = d.z > 0.0 ? ta : tb;
        tz_far = d.z > 0.0 ? tb : ta;
    }
    vec3 cap_near = vec3(0.0, 0.0, d.z > 0.0 ? -1.0 : 1.0);
    vec3 cap_far = -cap_near;

    real k = r1 - r0;
    // The quadric is solved from the line's point nearest the local origin, oc = o + tc d, and
    // shifted back by tc: from a far eye the coefficients of o itself are huge and cancel, which
    // in float costs grazing hits most of their digits.
    real tc = -dot(o, d) / dot(d, d);
    vec3 oc = o + tc * d;
    real rz = r0 + k * oc.z;
    real qa = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
    real qb = 2.0 * (oc.x * d.x + oc.y * d.y - rz * k * d.z);
    real qc = oc.x * oc.x + oc.y * oc.y - rz * rz;
    // The set of t with q(t) <= 0 is one interval [s0, s1] or the outside of one, (-inf, s0] u [s1, inf).
    real s0 = -CSG_INF;
    real s1 = CSG_INF;
    bool outside_of = false;
    real scale = d.x * d.x + d.y * d.y + d.z * d.z;
    if (abs(qa) <= 1e-12 * scale) {
        if (qb == 0.0) {
            if (qc > 0.0) return csg_miss();
        } else if (qb > 0.0) {
            s1 = tc - qc / qb;
        } else {
            s0 = tc - qc / qb;
        }
    } else {
        real disc = qb * qb - 4.0 * qa * qc;
        if (disc < 0.0) {
            if (qa > 0.0) return csg_miss();
        } else {
            real q = -0.5 * (qb + (qb >= 0.0 ? sqrt(disc) : -sqrt(disc)));
            real ra = q / qa;
            real rb = q != 0.0 ? qc / q : ra;
            s0 = tc + min(ra, rb);
            s1 = tc + max(ra, rb);
            outside_of = qa < 0.0;
        }
    }
    real t_near = tz_near;
    real t_far = tz_far;
    bool side_near = false;
    bool side_far = false;
    if (!outside_of) {
        if (s0 > t_near) { t_near = s0; side_near = true; }
        if (s1 < t_far) { t_far = s1; side_far = true; }
    } else {
        // Keep whichever piece overlaps the slab (convexity allows only one; ties pick the longer).
        real lo_len = min(t_far, s0) - t_near;
        real hi_len = t_far - max(t_near, s1);
        if (lo_len >= hi_len) {
            if (s0 < t_far) { t_far = s0; side_far = true; }
        } else {
            if (s1 > t_near) { t_near = s1; side_near = true; }
        }
    }
    if (t_near > t_far) return csg_miss();
    vec3 pn = o + t_near * d;
    vec3 pf = o + t_far * d;
    vec3 n_near = side_near ? vec3(pn.x, pn.y, -(r0 + k * pn.z) * k) : cap_near;
    vec3 n_far = side_far ? vec3(pf.x, pf.y, -(r0 + k * pf.z) * k) : cap_far;
    return csg_interval_hit(t_near, n_near, t_far, n_far, tmin, leaf);
}

// Intersection of half-spaces dot(n, x) <= w (Cyrus-Beck clipping).
CsgHit csg_intersect_convex(CSG_CTX_PARAM vec3 o, vec3 d, uint first, uint count, real tmin, uint leaf) {
    real t_near = -CSG_INF;
    real t_far = CSG_INF;
    vec3 n_near = vec3(0.0);
    vec3 n_far = vec3(0.0);
    for (uint i = 0u; i < count; i++) {
        vec4 pl = CSG_PLANE(first + i);
        vec3 n = csg_xyz(pl);
        real denom = dot(n, d);
        real dist = real(pl.w) - dot(n, o);
        if (denom == 0.0) {
            if (dist < 0.0) return csg_miss();
            continue;
        }
        real t = dist / denom;
        if (denom < 0.0) {
            if (t > t_near) { t_near = t; n_near = n; }
        } else {
            if (t < t_far) { t_far = t; n_far = n; }
        }
    }
    return csg_interval_hit(t_near, n_near, t_far, n_far, tmin, leaf);
}

// Torus: major radius 1 around the z axis, tube radius m (see docs/traversal.md, "The torus").
// Along the line p(u) = c + u e, with e = d / |d| and c the line's point nearest the centre,
// f(u) = (rho - 1)^2 + z^2 - m^2 is the squared distance to the core circle minus m^2: negative
// inside. It is evaluated in this form, never as the expanded quartic, so its rounding error
// is about one ulp of the tube's size whatever m is.
real csg_torus_f(vec3 c, vec3 e, real m, real u) {
    vec3 p = c + u * e;
    real s = sqrt(p.x * p.x + p.y * p.y) - 1.0;
    return s * s + p.z * p.z - m * m;
}

// f'(u) / 2. With v = u - us the offset from the line's point nearest the z axis, rho(u) is the
// hyperbola rho^2 = rho_min^2 + alpha v^2, so rho' = alpha v / rho, both taken from the hyperbola
// (not from p's rounded x, y) so that near the axis the slope keeps its size. Where the line
// crosses the axis itself (rho_min = 0) rho has a kink at v = 0 and `side` picks the one-sided
// slope; elsewhere side is 0.
real csg_torus_df(vec3 c, vec3 e, real alpha, real rmin, real u, real v, real side) {
    vec3 p = c + u * e;
    real rho = sqrt(rmin * rmin + alpha * v * v);
    real drho = rho > 0.0 ? alpha * v / rho : side * sqrt(alpha);
    return (rho - 1.0) * drho + p.z * e.z;
}

// The sign change of f (what = 0) or f' (what = 1) in [a, b], whose ends have opposite signs
// (f: inside-ness f < 0; f': the sign): regula falsi, Illinois-weighted, with a bisection every
// third step so that the bracket always shrinks, down to a few ulps of the parameter.
real csg_torus_solve(vec3 c, vec3 e, real m, real alpha, real rmin, real us, uint what, real a, real b, real ga, real gb) {
    int kept = 0;  // which end survived the last step: -1 a, 1 b
    for (int i = 0; i < 200; i++) {
        if (b - a <= 4.0 * CSG_REAL_EPSILON * max(1.0, max(abs(a), abs(b)))) break;
        real x = 0.5 * (a + b);
        if (i % 3 != 2 && gb != ga) {
            real xs = (a * gb - b * ga) / (gb - ga);
            if (xs > a && xs < b) x = xs;
        }
        if (!(x > a && x < b)) break;
        real gx = what == 0u ? csg_torus_f(c, e, m, x)
                             : csg_torus_df(c, e, alpha, rmin, x, x - us, 0.0);
        if (what == 1u && gx == 0.0) return x;
        if ((gx < 0.0) == (ga < 0.0)) {
            a = x;
            ga = gx;
            if (kept == -1) gb = 0.5 * gb;
            kept = -1;
        } else {
            b = x;
            gb = gx;
            if (kept == 1) ga = 0.5 * ga;
            kept = 1;
        }
    }
    return 0.5 * (a + b);
}

// The line is cut into at most three pieces where f is convex, concave, convex (f'' = 2 -
// 2 kappa / rho^3 is negative only where rho^3 < kappa = rho_min^2 alpha, a stretch |v| < w around
// the point nearest the axis), each piece at its extremum (f' is monotone there), and the at
// most six monotone stretches are searched in order for sign changes of f. Every root depends
// only on the line, never on tmin, so re-shooting from a returned t finds the same t again and
// `> tmin` skips it.
CsgHit csg_intersect_torus(vec3 o, vec3 d, real m, real tmin, uint leaf) {
    real dd = dot(d, d);
    if (dd == 0.0) return csg_miss();
    real len = sqrt(dd);
    vec3 e = d / len;
    real tc = -dot(o, d) / dd;
    vec3 c = o + tc * d;
    // A sphere strictly around the torus, so f > 0 at both ends of the searched stretch.
    real rb = 1.0 + 1.25 * m;
    real cc = dot(c, c);
    if (cc >= rb * rb) return csg_miss();
    real hi = sqrt(rb * rb - cc);
    real lo = -hi;
    if (tc + hi / len <= tmin) return csg_miss();

    real alpha = e.x * e.x + e.y * e.y;
    real us = 0.0;
    real w = 0.0;
    real rmin = sqrt(c.x * c.x + c.y * c.y);
    bool split = false;
    if (alpha > 0.0) {
        us = -(c.x * e.x + c.y * e.y) / alpha;
        // The distance from the axis by the cross product: c + us e cancels when us is large.
        rmin = abs(c.x * e.y - c.y * e.x) / sqrt(alpha);
        // rho_min < alpha is kappa^(2/3) > rho_min^2: a concave stretch (or, at 0, a kink).
        if (rmin < alpha) {
            split = true;
            real k = rmin * rmin * alpha;
            real k23 = k > 0.0 ? pow(k, 2.0 / 3.0) : 0.0;
            w = sqrt(max((k23 - rmin * rmin) / alpha, 0.0));
        }
    }
    real pa_u[3];
    real pb_u[3];
    real pa_v[3];
    real pb_v[3];
    real pa_s[3];
    real pb_s[3];
    int pieces = 0;
    if (!split) {
        pa_u[0] = lo; pa_v[0] = lo - us; pa_s[0] = 0.0;
        pb_u[0] = hi; pb_v[0] = hi - us; pb_s[0] = 0.0;
        pieces = 1;
    } else {
        // The split points carry their exact offsets +-w and, for a kink (w = 0), the side each
        // piece approaches it from.
        real cut_u[4];
        real cut_v[4];
        real cut_s[4];
        cut_u[0] = lo; cut_v[0] = lo - us; cut_s[0] = 0.0;
        cut_u[1] = us - w; cut_v[1] = -w; cut_s[1] = -1.0;
        cut_u[2] = us + w; cut_v[2] = w; cut_s[2] = 1.0;
        cut_u[3] = hi; cut_v[3] = hi - us; cut_s[3] = 0.0;
        for (int k = 0; k < 3; k++) {
            real ua = cut_u[k];
            real va = cut_v[k];
            real sa = cut_s[k];
            real ub = cut_u[k + 1];
            real vb = cut_v[k + 1];
            real sb = cut_s[k + 1];
            if (ua < lo) { ua = lo; va = lo - us; sa = 0.0; }
            if (ub > hi) { ub = hi; vb = hi - us; sb = 0.0; }
            if (!(ub > ua)) continue;
            pa_u[pieces] = ua; pa_v[pieces] = va; pa_s[pieces] = sa;
            pb_u[pieces] = ub; pb_v[pieces] = vb; pb_s[pieces] = sb;
            pieces += 1;
        }
    }
    real fa = csg_torus_f(c, e, m, lo);
    for (int k = 0; k < 3; k++) {
        if (k >= pieces) break;
        real a = pa_u[k];
        real b = pb_u[k];
        // The piece's monotone stretches: [a, x], [x, b] when f' changes sign at x, else [a, b].
        real x = b;
        if (tc + b / len > tmin) {
            real da = csg_torus_df(c, e, alpha, rmin, a, pa_v[k], pa_s[k]);
            real db = csg_torus_df(c, e, alpha, rmin, b, pb_v[k], pb_s[k]);
            if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
                x = csg_torus_solve(c, e, m, alpha, rmin, us, 1u, a, b, da, db);
        }
        for (int j = 0; j < 2; j++) {
            real sa = j == 0 ? a : x;
            real sb = j == 0 ? x : b;
            if (!(sb > sa)) continue;
            real fb = csg_torus_f(c, e, m, sb);
            if ((fa < 0.0) != (fb < 0.0) && tc + sb / len > tmin) {
                real u = csg_torus_solve(c, e, m, alpha, rmin, us, 0u, sa, sb, fa, fb);
                real t = tc + u / len;
                if (t > tmin) {
                    vec3 p = c + u * e;
                    real rho = sqrt(p.x * p.x + p.y * p.y);
                    // From the nearest point of the core circle out to p: the outward normal.
                    vec3 n = rho > 0.0 ? vec3(p.x * (rho - 1.0) / rho, p.y * (rho - 1.0) / rho, p.z) : vec3(0.0, 0.0, p.z);
                    uint enter = fb < 0.0 ? 1u : 0u;
                    if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) n = enter == 1u ? -e : e;
                    return csg_hit(t, n, leaf, enter);
                }
            }
            fa = fb;
        }
    }
    return csg_miss();
}

#define CSG_BVH_STACK 64

// Closest triangle crossing after tmin in a closed mesh, through the mesh's own BVH.
// A crossing enters when the ray runs against the outward (counter-clockwise) normal.
// Near child first, the far one kept with its entry t: once a near crossing is found, every box
// entered beyond it is dropped unopened (a heightmap's grid is otherwise walked back to front).
// Equal t (a ray through a shared edge) go to the lower triangle index, so the hit is the
// lexicographic least (t, triangle) whatever the BVH and the visiting order: a box is dropped only
// when it is entered strictly beyond the best t. A triangle split over several leaves
// (core/mesh_bvh.h) gives the same t from each.
CsgHit csg_intersect_mesh(CSG_CTX_PARAM vec3 o, vec3 d, uint bvh_root, real tmin, uint leaf) {
    vec3 inv_d = csg_safe_inverse(d);
    CsgHit best = csg_miss();
    uint todo[CSG_BVH_STACK];
    real todo_t[CSG_BVH_STACK];
    uint top = 0u;
    CsgBvhNode bn = CSG_BVH(bvh_root);
    if (!(csg_box_entry(bn.box_min, bn.box_max, o, inv_d, tmin) < CSG_INF)) return best;
    while (true) {
        if (bn.info.x == 0u) {
            CsgBvhNode l = CSG_BVH(bn.info.y);
            CsgBvhNode r = CSG_BVH(bn.info.z);
            real tl = csg_box_entry(l.box_min, l.box_max, o, inv_d, tmin);
            real tr = csg_box_entry(r.box_min, r.box_max, o, inv_d, tmin);
            bool hl = tl < CSG_INF && tl <= best.t;
            bool hr = tr < CSG_INF && tr <= best.t;
            if (hl && hr) {
                bool left_near = tl <= tr;
                // One push per level: the builder keeps BVHs shallower than the stack.
                if (top < uint(CSG_BVH_STACK)) {
                    todo[top] = left_near ? bn.info.z : bn.info.y;
                    todo_t[top] = left_near ? tr : tl;
                    top += 1u;
                }
                bn = left_near ? l : r;
                continue;
            }
            if (hl || hr) {
                bn = hl ? l : r;
                continue;
            }
        } else {
            for (uint i = 0u; i < bn.info.z; i++) {
                uvec4 tri = CSG_TRIANGLE(bn.info.y + i);
                vec3 p0 = csg_xyz(CSG_VERTEX(tri.x));
                vec3 e1 = csg_xyz(CSG_VERTEX(tri.y)) - p0;
                vec3 e2 = csg_xyz(CSG_VERTEX(tri.z)) - p0;
                // Moller-Trumbore, both facings: a closed mesh is crossed from either side.
                vec3 pv = cross(d, e2);
                real det = dot(e1, pv);
                if (det == 0.0) continue;
                real inv_det = 1.0 / det;
                vec3 tv = o - p0;
                real u = dot(tv, pv) * inv_det;
                if (u < 0.0 || u > 1.0) continue;
                vec3 qv = cross(tv, e1);
                real v = dot(d, qv) * inv_det;
                if (v < 0.0 || u + v > 1.0) continue;
                real t = dot(e2, qv) * inv_det;
                if (t > tmin && (t < best.t || (t == best.t && best.leaf != CSG_NONE && tri.w < best.face))) {
                    vec3 n = cross(e1, e2);
                    best = csg_hit(t, n, leaf, dot(n, d) < 0.0 ? 1u : 0u);
                    best.face = tri.w;
                }
            }
        }
        // The latest far child still entered no later than the best crossing.
        bool more = false;
        while (top > 0u && !more) {
            top -= 1u;
            more = todo_t[top] <= best.t;
        }
        if (!more) break;
        bn = CSG_BVH(todo[top]);
    }
    return best;
}

// A sphere leaf alone: csg_intersect_primitive's arithmetic for that kind, small enough to be
// inlined where spheres are the common leaf (the covered-stretch walk through the cheese's holes)
// instead of a call into the dispatcher of every kind, with its large frame.
CsgHit csg_intersect_sphere_primitive(CSG_CTX_PARAM uint index, vec3 wo, vec3 wd, real tmin) {
    vec4 m0 = CSG_PRIM(index).world_to_local[0];
    vec4 m1 = CSG_PRIM(index).world_to_local[1];
    vec4 m2 = CSG_PRIM(index).world_to_local[2];
    vec3 r0 = csg_xyz(m0);
    vec3 r1 = csg_xyz(m1);
    vec3 r2 = csg_xyz(m2);
    vec3 o = vec3(dot(r0, wo) + real(m0.w), dot(r1, wo) + real(m1.w), dot(r2, wo) + real(m2.w));
    vec3 d = vec3(dot(r0, wd), dot(r1, wd), dot(r2, wd));
    CsgHit h = csg_intersect_sphere(o, d, tmin, index);
    if (h.leaf != CSG_NONE) h.n = h.n.x * r0 + h.n.y * r1 + h.n.z * r2;
    return h;
}

CsgHit csg_intersect_primitive(CSG_CTX_PARAM uint index, vec3 wo, vec3 wd, real tmin) {
    CsgPrimitive p = CSG_PRIM(index);
    vec3 r0 = csg_xyz(p.world_to_local[0]);
    vec3 r1 = csg_xyz(p.world_to_local[1]);
    vec3 r2 = csg_xyz(p.world_to_local[2]);
    vec3 o = vec3(dot(r0, wo) + real(p.world_to_local[0].w), dot(r1, wo) + real(p.world_to_local[1].w),
                  dot(r2, wo) + real(p.world_to_local[2].w));
    vec3 d = vec3(dot(r0, wd), dot(r1, wd), dot(r2, wd));
    uint kind = p.info.x;
    CsgHit h;
    if (kind == CSG_PRIM_BOX) h = csg_intersect_box(o, d, tmin, index);
    else if (kind == CSG_PRIM_SPHERE) h = csg_intersect_sphere(o, d, tmin, index);
    else if (kind == CSG_PRIM_CONE) h = csg_intersect_cone(o, d, real(p.params.x), real(p.params.y), tmin, index);
    else if (kind == CSG_PRIM_CONVEX) h = csg_intersect_convex(CSG_CTX_ARG o, d, p.shape.x, p.shape.y, tmin, index);
    else if (kind == CSG_PRIM_TORUS) h = csg_intersect_torus(o, d, real(p.params.x), tmin, index);
    else h = csg_intersect_mesh(CSG_CTX_ARG o, d, p.shape.x, tmin, index);
    // Normals map out by the transposed inverse, whose columns are the rows of world_to_local.
    if (h.leaf != CSG_NONE) h.n = h.n.x * r0 + h.n.y * r1 + h.n.z * r2;
    return h;
}
