// The front-to-back walk of a union along the ray, for the classification lever
// (csg_traversal.glsl.h, docs/traversal.md "Walking the covered stretch"): starting at t, how far
// does the union of the subtrees seeds[0..count) cover the ray without a gap?
//
// Why a walk and not hops: a point query from the union's root per hop visits every box around
// each exit again, and the last hop must visit all of them to prove no other leaf covers it. Here
// the union's boxes wait keyed by where the ray enters them (leaves, once intersected, by their
// entry) and are taken nearest first, and the covered reach only grows: every leaf along the covered
// stretch is intersected once (twice when entered ahead of the reach: entry, then exit), every
// box once, and the walk stops at the first key beyond the reach, where nothing can extend it.
//
// The window rule is csg_membership's: around the start, [t - w, t + w] with w = twice the flush
// slack; around the reach r, [r - w_r, r + w_r]. The walk fails (the caller traces instead, so the
// event stays csg_decide's) wherever a boundary that could be one flush event with the answer lies
// within such a window: a leaf's entry just beyond the reach, another leaf's exit just before it,
// or a crossing within the start window when nothing covers the start. It fails too on an operation
// below a seed that is not a union, a full list of waiting items, or the iteration budget.

#define CSG_WALK_HEAP 64  // the stack's and the waiting list's capacity
#define CSG_WALK_SEEDS 16
// Items: index << 4 | CSG_WALK_BELOW | kind; the index is a node's (NODE), a CsgWalkNode4's
// (WIDE) or a primitive's (the others), so that a popped item needs no node record to be read
// first (the node array is larger than the caches: those loads were a fifth of the walk's time).
#define CSG_WALK_BELOW 8u   // under a seed at or after `own`: its crossings in the start window are judged
#define CSG_WALK_KIND 7u
#define CSG_WALK_NODE 0u    // a node whose box the ray meets from the key on (a leaf not yet intersected)
#define CSG_WALK_ENTRY 1u   // a leaf the ray enters at the key
#define CSG_WALK_RESUME 2u  // a leaf that is not convex, left at the key: it may be entered again
#define CSG_WALK_WIDE 3u    // C++: a union, as its CsgWalkNode4 (core/kernel_native.h)
#define CSG_WALK_SPHERE 4u  // C++: a sphere leaf not yet intersected
// Outcomes.
#define CSG_WALK_FAIL 0u
#define CSG_WALK_OPEN 1u     // nothing covers the start window, and no boundary lies within it
#define CSG_WALK_COVERED 2u  // a leaf covers the start window; exit_hit is where the coverage ends

// The walk's box test: GLSL (float already) and builds without SSE use the tracer's; the C++
// build tests in float with an outward margin (core/kernel_native.h says why that is exact for the walk).
#ifndef CSG_NATIVE_WALK_BOXES
struct CsgWalkRay {
    vec3 o;
    vec3 inv_d;
};
CsgWalkRay csg_walk_ray(CSG_CTX_PARAM vec3 o, vec3 d, vec3 inv_d, real base) {
    CsgWalkRay r;
    r.o = o;
    r.inv_d = inv_d;
    return r;
}
real csg_walk_box_entry(CsgWalkRay r, vec4 bmin, vec4 bmax, real tmin) { return csg_box_entry(bmin, bmax, r.o, r.inv_d, tmin); }
#endif

// Boxes, spheres, cones and convex polyhedra meet a line in one interval.
bool csg_prim_convex(uint kind) { return kind != CSG_PRIM_MESH && kind != CSG_PRIM_TORUS; }

uint csg_cover_walk(CSG_CTX_PARAM uint seeds[CSG_WALK_SEEDS], uint count, uint own, vec3 o, vec3 d, vec3 inv_d, real t,
                    real tie, uint budget, CSG_INOUT(uint) steps, CSG_INOUT(CsgHit) exit_hit) {
    // Items ahead of the reach wait (hkey, hitem: unsorted, the nearest taken first); items at or
    // behind it must all be looked at anyway, in any order, so they go on a plain stack.
    real hkey[CSG_WALK_HEAP];
    uint hitem[CSG_WALK_HEAP];
    uint size = 0u;
    real skey[CSG_WALK_HEAP];
    uint sitem[CSG_WALK_HEAP];
    uint depth = 0u;
    // Steps counted locally (`steps` is a reference the compiler must reload after every store).
    uint taken = 0u;
    uint limit = budget > steps ? budget - steps : 0u;
    real w0 = 2.0 * csg_flush_slack(t, tie);
    real ta = t - w0;
    real tb = t + w0;
    bool covered = false;         // some leaf contains the whole start window
    bool start_boundary = false;  // some leaf has a crossing within the start window
    real reach = t;               // covered: where the coverage ends so far (exit_hit's t)
    real wr = w0;                 // the window's half width at the reach, 2 csg_flush_slack(reach)
    real lo = ta;                 // boxes and leaves wholly before this are no part of the stretch's end
    real second = -CSG_INF;       // the latest exit of a leaf other than the one at the reach
    exit_hit = csg_miss();
    CsgWalkRay wray = csg_walk_ray(CSG_CTX_ARG o, d, inv_d, t);
    // Up to four new items per step, pushed at its end; the seeds first, all entered from ta.
    uint npush = 0u;
    real pk[4];
    uint pi[4];
    uint seed = 0u;
    while (true) {
        if (seed < count) {
            uint sn = seeds[seed];
            real e = csg_walk_box_entry(wray, CSG_NODE(sn).box_min, CSG_NODE(sn).box_max, ta);
            if (e < CSG_INF) {
                pk[0] = e;
                pi[0] = (sn << 4u) | (seed >= own ? CSG_WALK_BELOW : 0u) | CSG_WALK_NODE;
#ifdef CSG_NATIVE_WALK_BOXES
                if (ctx.walk_nodes != nullptr && ctx.walk_node_of[sn] != CSG_NONE)
                    pi[0] = (ctx.walk_node_of[sn] << 4u) | (seed >= own ? CSG_WALK_BELOW : 0u) | CSG_WALK_WIDE;
#endif
                npush = 1u;
            }
            seed += 1u;
        } else {
            real key = 0.0;
            uint item = 0u;
            if (depth > 0u) {
                depth -= 1u;
                key = skey[depth];
                item = sitem[depth];
            } else {
                if (size == 0u) break;
                // The nearest waiting item. Most of them are never reached (the walk stops
                // first), so they wait unsorted and the nearest is found when it is needed: a
                // scan of a dozen keys, where a heap paid for every item's sifting up.
                uint best = 0u;
                for (uint q = 1u; q < size; q++)
                    if (hkey[q] < hkey[best]) best = q;
                key = hkey[best];
                // Every key left is at least this one: nothing more can extend the reach (or,
                // not covered, lie within the start window).
                if (key > reach + wr) break;
                item = hitem[best];
                size -= 1u;
                hkey[best] = hkey[size];
                hitem[best] = hitem[size];
            }
            if (taken >= limit) { steps += taken; return CSG_WALK_FAIL; }
            taken += 1u;
            uint index = item >> 4u;
            uint kind = item & CSG_WALK_KIND;
            uint below = item & CSG_WALK_BELOW;
            uint prim = index;  // the leaf kinds' index
            bool leaf_item = true;
#ifdef CSG_NATIVE_WALK_BOXES
            if (kind == CSG_WALK_WIDE) {
                // Two levels at once: the union's grandchildren, four boxes in one test (the
                // children's boxes contain theirs, so none is missed by skipping them).
                npush = csg_walk_expand4(wray, ctx.walk_nodes[index], lo, below, pk, pi);
                leaf_item = false;
            } else
#endif
            if (kind == CSG_WALK_NODE) {
                uvec4 info = CSG_NODE(index).info;
                if (info.x == CSG_LEAF) {
                    prim = info.y;
                } else {
                    leaf_item = false;
                    if (info.x != CSG_UNION) { steps += taken; return CSG_WALK_FAIL; }
#ifdef CSG_NATIVE_WALK_BOXES
                    if (ctx.walk_nodes != nullptr && ctx.walk_node_of[index] != CSG_NONE) {
                        npush = csg_walk_expand4(wray, ctx.walk_nodes[ctx.walk_node_of[index]], lo, below, pk, pi);
                    } else
#endif
                    {
                        real el = csg_walk_box_entry(wray, CSG_NODE(info.y).box_min, CSG_NODE(info.y).box_max, lo);
                        real er = csg_walk_box_entry(wray, CSG_NODE(info.z).box_min, CSG_NODE(info.z).box_max, lo);
                        if (el < CSG_INF) {
                            pk[0] = el;
                            pi[0] = (info.y << 4u) | below | CSG_WALK_NODE;
                            npush = 1u;
                        }
                        if (er < CSG_INF) {
                            pk[npush] = er;
                            pi[npush] = (info.z << 4u) | below | CSG_WALK_NODE;
                            npush += 1u;
                        }
                    }
                }
            }
            if (leaf_item) {
                // A sphere (known from the item, else from the primitive) takes the inlined path.
                bool sphere = kind == CSG_WALK_SPHERE || (kind != CSG_WALK_RESUME && CSG_PRIM(prim).info.x == CSG_PRIM_SPHERE);
                // The leaf's next crossing: known (an entry at the key), or found from where its
                // unknown part starts (the window, or its own last exit).
                CsgHit h = csg_miss();
                bool entering = kind == CSG_WALK_ENTRY;
                real tn = key;
                if (!entering) {
                    h = sphere ? csg_intersect_sphere_primitive(CSG_CTX_ARG prim, o, d, lo)
                               : csg_intersect_primitive(CSG_CTX_ARG prim, o, d, kind == CSG_WALK_RESUME ? key : lo);
                    entering = h.leaf != CSG_NONE && h.enter != 0u;
                    tn = h.t;
                }
                if (entering) {
                    if (covered && tn <= reach) {
                        // Entered within the covered stretch: it covers on to its exit.
                        h = sphere ? csg_intersect_sphere_primitive(CSG_CTX_ARG prim, o, d, tn)
                                   : csg_intersect_primitive(CSG_CTX_ARG prim, o, d, tn);
                        if (h.leaf == CSG_NONE || h.enter != 0u) { steps += taken; return CSG_WALK_FAIL; }  // a touch
                        entering = false;
                    } else if (kind == CSG_WALK_ENTRY) {
                        // The nearest waiting item, beyond the reach: nothing else can extend it, so
                        // an entry this close is one flush event with its end. Not covered: every
                        // leaf containing the start (key ta) came first, so nothing will cover it,
                        // and an entry within the start window is a boundary there, unless it is
                        // the first operand's own (judged when it was traced): then it is dropped.
                        if (covered || below == 0u) { steps += taken; return CSG_WALK_FAIL; }
                    } else {
                        pk[0] = tn;
                        pi[0] = (prim << 4u) | below | CSG_WALK_ENTRY;
                        npush = 1u;
                    }
                }
                if (!entering && h.leaf != CSG_NONE) {
                    // Inside the leaf up to h.t.
                    real te = h.t;
                    if (!covered) {
                        if (te <= tb) {
                            start_boundary = start_boundary || below == 0u;
                            second = max(second, te);
                        } else {
                            covered = true;
                            reach = te;
                            exit_hit = h;
                        }
                    } else if (te > reach) {
                        second = max(second, reach);
                        reach = te;
                        exit_hit = h;
                    } else {
                        second = max(second, te);
                    }
                    if (covered) {
                        wr = 2.0 * csg_flush_slack(reach, tie);
                        lo = reach - wr;
                    }
                    if (!sphere && !csg_prim_convex(CSG_PRIM(prim).info.x)) {
                        pk[0] = te;
                        pi[0] = (prim << 4u) | below | CSG_WALK_RESUME;
                        npush = 1u;
                    }
                }
            }
        }
        for (uint p = 0u; p < npush; p++) {
            real k = pk[p];
            uint it = pi[p];
            if (k <= reach && (it & CSG_WALK_KIND) != CSG_WALK_ENTRY) {
                if (depth >= uint(CSG_WALK_HEAP)) { steps += taken; return CSG_WALK_FAIL; }
                skey[depth] = k;
                sitem[depth] = it;
                depth += 1u;
                continue;
            }
            if (size >= uint(CSG_WALK_HEAP)) { steps += taken; return CSG_WALK_FAIL; }
            hkey[size] = k;
            hitem[size] = it;
            size += 1u;
        }
        npush = 0u;
    }
    if (!covered) { steps += taken; return start_boundary ? CSG_WALK_FAIL : CSG_WALK_OPEN; }
    // Another leaf's exit within the end's window: one flush event with it (csg_decide's).
    if (second >= reach - 2.0 * csg_flush_slack(reach, tie)) { steps += taken; return CSG_WALK_FAIL; }
    { steps += taken; return CSG_WALK_COVERED; }
}
