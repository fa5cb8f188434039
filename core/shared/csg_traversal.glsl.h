// The single-hit CSG automaton: Kensler's recursive INTERSECT (the paper's Figure 1) made
// iterative with an explicit stack of operation frames. The paper's high-level states map as:
//   GotoLft  -> descend into the first child with the node's tmin   (frame state CSG_WAIT_FIRST)
//   SaveLft + GotoRgh -> keep the first hit in the frame, descend into the second (CSG_WAIT_SECOND)
//   LoadLft / LoadRgh -> on return, the frame's saved hit is the other operand
//   Compute   -> csg_decide() on the pair; Ret* pops, Loop* re-descends one child from its own t
// Deviations from the paper's Figures 3-4 (written down in docs/traversal.md): one frame
// (node, state, tmin, saved hit) replaces the separate action/primitive/time stacks; a leaf is
// intersected in place, never pushed; a node whose box the ray misses beyond tmin returns Miss
// without a frame; a left Miss resolves at once (intersection and difference miss, union
// continues as its right child in the parent's frame); a union evaluates its nearer child first
// (Table 1's union is symmetric in L and R); and a union or difference whose second operand's
// box starts beyond the first operand's hit returns that hit without evaluating the second
// (the ray is outside the second operand up to there, so Table 1 returns the first's hit);
// and where the result before the first hit does not depend on the second operand, the second
// is classified at that hit (csg_membership.glsl.h) instead of traced from the node's tmin.

#define CSG_WAIT_FIRST 0u
#define CSG_WAIT_SECOND 1u
#define CSG_WAIT_FIRST_AGAIN 2u
// State bit: the union's right child is evaluated first ("first" = the logical L of Table 1).
#define CSG_SWAPPED 4u

// The classification lever: on unless a build defines it 0 (for measuring it).
#ifndef CSG_CLASSIFY_LEVER
#define CSG_CLASSIFY_LEVER true
#endif
// The covered-stretch walk (csg_cover_walk.glsl.h), part of the lever. Off in the GLSL build
// (glsl_prelude.glsl) for now: on llvmpipe it disagrees with the C++ walk on 0.3% of the rays of
// twenty chain trees under one union as written (GpuCoverWalk.*; each tree alone, and the
// optimized scene, agree), not yet understood; the C++ walk matches the oracle there.
#ifndef CSG_COVER_WALK
#define CSG_COVER_WALK true
#endif

// Where the result before the first operand's hit is the same whatever the second operand is:
// an intersection or difference entering its first operand (outside before), a union leaving it
// (inside before). There only the second operand's membership at the hit matters.
bool csg_classifies(uint op, uint first_enters) {
    return op == CSG_UNION ? first_enters == 0u : first_enters != 0u;
}

// The covered-stretch walk's use by csg_trace (docs/traversal.md, "Walking the covered stretch"),
// out of line so that the automaton's loop compiles as it did without it (measured: +4% steps'
// instructions on City and Satellites when it was written inline, though it never ran there).
// `hit` comes in as the first operand's hit at t and goes out as the answer; `bottom` goes out as
// the chain's lowest frame (D_top's). The seeds: the union itself (op a union), or the cutters of
// the difference frames waiting in a chain from `top` down (CSG_FRAME_*: the C++ stack; GLSL
// cannot reach csg_trace's array from here and sees no frames, a shorter chain, still exact),
// then the chain below the first operand, down to its base B.
#define CSG_CHAIN_FAIL 0u        // give up: classify and trace as before
#define CSG_CHAIN_RESULT 1u      // `hit` is D_top's first crossing (the chain's frames pop)
#define CSG_CHAIN_RESTART 2u     // D_top is to be traced again from hit.t
#define CSG_CHAIN_UNION_EXIT 3u  // `hit` is the union's first crossing (its exit)
CSG_NOINLINE uint csg_chain_cover(CSG_CTX_PARAM uint top, uint frame_node, uint op, uint first_child, uint second_child,
                                  vec3 o, vec3 d, vec3 inv_d, real tie, uint budget, CSG_INOUT(uint) steps,
                                  CSG_INOUT(CsgHit) hit, CSG_INOUT(uint) bottom) {
    uint seeds[CSG_WALK_SEEDS];
    uint count = 1u;
    seeds[0] = op == CSG_UNION ? frame_node : second_child;
    bottom = top;
    while (op == CSG_DIFFERENCE && bottom > 0u && count < uint(CSG_WALK_SEEDS)) {
        uint below = CSG_FRAME_NODE(bottom - 1u);
        uvec4 binfo = CSG_NODE(below).info;
        uint above = bottom == top ? frame_node : CSG_FRAME_NODE(bottom);
        if (CSG_FRAME_STATE(bottom - 1u) != CSG_WAIT_FIRST || binfo.x != CSG_DIFFERENCE || binfo.y != above) break;
        seeds[count] = binfo.z;
        count += 1u;
        bottom -= 1u;
    }
    if (op == CSG_UNION) {
        CsgHit end_hit = csg_miss();
        if (csg_cover_walk(CSG_CTX_ARG seeds, count, count, o, d, inv_d, hit.t, tie, budget, steps, end_hit) != CSG_WALK_COVERED)
            return CSG_CHAIN_FAIL;
        hit = end_hit;
        return CSG_CHAIN_UNION_EXIT;
    }
    // F = B - (the cutters of F's own difference chain): then only B need be classified where the
    // coverage ends, and F's own crossings at t were judged when F was traced.
    uint own = count;
    uint base_node = first_child;
    while (count < uint(CSG_WALK_SEEDS)) {
        uvec4 finfo = CSG_NODE(base_node).info;
        if (finfo.x != CSG_DIFFERENCE) break;
        seeds[count] = finfo.z;
        count += 1u;
        base_node = finfo.y;
    }
    if (count < 2u) return CSG_CHAIN_FAIL;
    CsgHit end_hit = csg_miss();
    uint walk = csg_cover_walk(CSG_CTX_ARG seeds, count, own, o, d, inv_d, hit.t, tie, budget, steps, end_hit);
    if (walk == CSG_WALK_OPEN) return CSG_CHAIN_RESULT;  // nothing covers t: F's entry is D_top's
    if (walk != CSG_WALK_COVERED) return CSG_CHAIN_FAIL;
    real we = 2.0 * csg_flush_slack(end_hit.t, tie);
    uint base = csg_membership(CSG_CTX_ARG base_node, o, d, inv_d, end_hit.t - we, end_hit.t + we, steps);
    if (base == CSG_UNDECIDED) return CSG_CHAIN_FAIL;
    hit = end_hit;
    if (base == CSG_OUT) return CSG_CHAIN_RESTART;
    // Leaving the cutters into B: D_top's surface, the cutter's face turned.
    hit.n = -hit.n;
    hit.enter = 1u;
    return CSG_CHAIN_RESULT;
}

// First boundary crossing of the solid rooted at `root` strictly after tmin, along o + t d.
// Crossings of two operands closer than the scene's flush tolerance (CSG_FLUSH_TOLERANCE, a
// world distance) are one event (csg_decide).
// Never recurses, never loops without bound: after max_iterations steps, or when the stack
// would exceed its capacity, the ray stops with stats.aborted = 1 and a miss.
CsgHit csg_trace(CSG_CTX_PARAM vec3 o, vec3 d, real tmin, uint root, uint max_iterations,
                 CSG_INOUT(CsgStats) stats) {
    CSG_STACK_DECL;
    uint sp = 0u;
    vec3 inv_d = csg_safe_inverse(d);
    // The scene's flush tolerance is a world distance; t is measured in units of |d|.
    real d_len = length(d);
    real tie = d_len > 0.0 ? real(CSG_FLUSH_TOLERANCE) / d_len : 0.0;
    uint node = root;
    real t0 = tmin;
    bool descend = true;
    bool box_known = false;
    CsgHit result = csg_miss();
    // Counted locally and stored on return (`stats` is a reference: every step would store it).
    uint iterations = 0u;
    uint max_depth = 0u;
    stats.aborted = 0u;
    while (true) {
        iterations += 1u;
        if (iterations > max_iterations) {
            stats.aborted = 1u;
            { stats.iterations = iterations; stats.max_depth = max_depth; return csg_miss(); }
        }
        if (descend) {
            CsgNode nd = CSG_NODE(node);
            // `box_known`: the parent already measured this child's box entry (and it is hit).
            if (!box_known && !csg_box_hit(nd.box_min, nd.box_max, o, inv_d, t0, CSG_INF)) {
                result = csg_miss();
                descend = false;
            } else if (nd.info.x == CSG_LEAF) {
                result = csg_intersect_primitive(CSG_CTX_ARG nd.info.y, o, d, t0);
                descend = false;
            } else {
                if (sp >= uint(CSG_STACK_CAPACITY)) {
                    stats.aborted = 1u;
                    { stats.iterations = iterations; stats.max_depth = max_depth; return csg_miss(); }
                }
                uint swapped = 0u;
                // A difference's box is its first operand's (Cameron bounds, as flatten and the
                // optimizer store them), just hit from the same t0: a chain of differences (the
                // cheese's block minus its groups) tests the one box once, not once per level.
                box_known = nd.info.x == CSG_DIFFERENCE;
                if (nd.info.x == CSG_UNION) {
                    CsgNode l = CSG_NODE(nd.info.y);
                    CsgNode r = CSG_NODE(nd.info.z);
                    real entry_l = csg_box_entry(l.box_min, l.box_max, o, inv_d, t0);
                    real entry_r = csg_box_entry(r.box_min, r.box_max, o, inv_d, t0);
                    if (entry_r < entry_l) swapped = CSG_SWAPPED;
                    box_known = min(entry_l, entry_r) < CSG_INF;
                }
                stack[sp].node = node;
                stack[sp].state = CSG_WAIT_FIRST | swapped;
                stack[sp].tmin = t0;
                sp += 1u;
                max_depth = max(max_depth, sp);
                node = swapped != 0u ? nd.info.z : nd.info.y;
                continue;
            }
            box_known = false;
            continue;
        }

        // `result` is the hit of the child the top frame waits for.
        if (sp == 0u) {
            stats.iterations = iterations;
            stats.max_depth = max_depth;
            return result;
        }
        uint top = sp - 1u;
        uint frame_node = stack[top].node;
        uvec4 info = CSG_NODE(frame_node).info;
        uint op = info.x;
        uint state = stack[top].state & 3u;
        uint swapped = stack[top].state & CSG_SWAPPED;
        uint first_child = swapped != 0u ? info.z : info.y;
        uint second_child = swapped != 0u ? info.y : info.z;
        if (state == CSG_WAIT_FIRST) {
            if (result.leaf == CSG_NONE) {
                // Table 1's Miss-L row: intersection and difference miss whatever R does; union
                // returns R's hit unchanged, so R is evaluated in the parent's place.
                sp = top;
                if (op == CSG_UNION) {
                    node = second_child;
                    t0 = stack[top].tmin;
                    descend = true;
                }
                continue;
            }
            CsgNode second = CSG_NODE(second_child);
            real entry = csg_box_entry(second.box_min, second.box_max, o, inv_d, stack[top].tmin);
            if (entry >= CSG_INF) {
                // The second operand misses: union and difference return the first hit, an
                // intersection misses (Table 1's Miss-R column).
                sp = top;
                if (op == CSG_INTERSECTION) result = csg_miss();
                continue;
            }
            if (op != CSG_INTERSECTION && entry > result.t + csg_flush_slack(result.t, tie) && entry > stack[top].tmin) {
                // The second operand's box starts beyond the first's hit (and the ray starts
                // outside that box): Miss-R in effect up to the hit, and both union and
                // difference return the first operand's hit there. Not when the box starts
                // within the flush tolerance (as csg_decide measures it): a cutter flush with the
                // hit must be evaluated.
                sp = top;
                continue;
            }
            if (CSG_COVER_WALK && op == CSG_DIFFERENCE && result.enter != 0u && CSG_NODE(second_child).info.x != CSG_LEAF &&
                CSG_CLASSIFY_LEVER) {
                // A difference entering its first operand F at t (the covered-stretch walk,
                // csg_cover_walk.glsl.h, docs/traversal.md): with the frames below waiting for their
                // first operand in a chain of differences (D_top = F - (C_j u ... u C_top): the
                // cheese's block minus its groups of holes), D_top is outside up to t and empty
                // wherever the cutters' union covers the ray: entered at t if nothing covers t, else
                // where that coverage ends, r, if F is inside there, else traced again from r. One
                // walk for the whole chain instead of a membership query per level.
                uint bottom = top;
                uint walk_steps = 0u;
                uint walk_budget = max_iterations > iterations ? max_iterations - iterations : 0u;
                CsgHit end_hit = result;
                uint walk = csg_chain_cover(CSG_CTX_ARG top, frame_node, op, first_child, second_child, o, d, inv_d, tie,
                                            walk_budget, walk_steps, end_hit, bottom);
                iterations += walk_steps;
                if (walk == CSG_CHAIN_RESTART) {
                    node = stack[bottom].node;
                    sp = bottom;
                    t0 = end_hit.t;
                    descend = true;
                    continue;
                }
                if (walk != CSG_CHAIN_FAIL) {
                    result = end_hit;
                    sp = bottom;
                    continue;
                }
            }
            if (csg_classifies(op, result.enter) && CSG_NODE(second_child).info.x != CSG_LEAF && CSG_CLASSIFY_LEVER) {
                // The classification lever (docs/traversal.md): before the first operand's hit the
                // result does not depend on the second operand (an intersection or difference
                // entering the first, a union leaving it), so Table 1 needs only whether the
                // hit point lies inside the second. Asked of a window twice the flush slack wide;
                // undecided (some boundary there) falls through to tracing, so flush events stay
                // csg_decide's.
                real w = 2.0 * csg_flush_slack(result.t, tie);
                uint steps = 0u;
                uint m = csg_membership(CSG_CTX_ARG second_child, o, d, inv_d, result.t - w, result.t + w, steps);
                iterations += steps;
                if (m != CSG_UNDECIDED) {
                    bool in_first = result.enter != 0u, in_second = m == CSG_IN;
                    if (csg_member(op, in_first, in_second) != csg_member(op, !in_first, in_second)) {
                        sp = top;  // a surface: the first operand's hit is the result's
                        continue;
                    }
                    if (in_second && op == CSG_UNION && CSG_COVER_WALK) {
                        // A union leaving its first operand at t inside its second: it is left where
                        // its own coverage ends (the covered-stretch walk over the union itself).
                        uint bottom = top;
                        uint walk_steps = 0u;
                        uint walk_budget = max_iterations > iterations ? max_iterations - iterations : 0u;
                        CsgHit end_hit = result;
                        uint walk = csg_chain_cover(CSG_CTX_ARG top, frame_node, op, first_child, second_child, o, d, inv_d,
                                                    tie, walk_budget, walk_steps, end_hit, bottom);
                        iterations += walk_steps;
                        if (walk == CSG_CHAIN_UNION_EXIT) {
                            result = end_hit;
                            sp = top;
                            continue;
                        }
                    }
                    // No surface here: the next one lies beyond the hit, where the second operand's
                    // next crossing is its first after the hit (none within the window).
                    stack[top].saved = result;
                    stack[top].state = CSG_WAIT_SECOND | swapped;
                    CsgHit exit_hit = csg_miss();
                    uint budget = max_iterations > iterations ? max_iterations - iterations : 0u;
                    steps = 0u;
                    if (in_second && CSG_NODE(second_child).info.x == CSG_UNION &&
                        csg_union_exit(CSG_CTX_ARG second_child, o, d, inv_d, result.t, tie, budget, steps, exit_hit)) {
                        // Inside a union of leaves: its next crossing is its exit, found by hopping.
                        iterations += steps;
                        result = exit_hit;
                        continue;
                    }
                    iterations += steps;
                    node = second_child;
                    t0 = result.t;
                    descend = true;
                    continue;
                }
            }
            box_known = true;
            stack[top].saved = result;
            stack[top].state = CSG_WAIT_SECOND | swapped;
            node = second_child;
            t0 = stack[top].tmin;
            descend = true;
            continue;
        }

        CsgHit l = state == CSG_WAIT_SECOND ? stack[top].saved : result;
        CsgHit r = state == CSG_WAIT_SECOND ? result : stack[top].saved;
        uint action = csg_decide(op, l, r, tie);
        if (action == CSG_DO_RET_L) {
            result = l;
            sp = top;
        } else if (action == CSG_DO_RET_R) {
            result = r;
            if (csg_flips_right(op)) {
                result.n = -result.n;
                result.enter = 1u - result.enter;
            }
            sp = top;
        } else if (action == CSG_DO_LOOP_L) {
            stack[top].saved = r;
            stack[top].state = CSG_WAIT_FIRST_AGAIN | swapped;
            node = first_child;
            t0 = l.t;
            descend = true;
        } else if (action == CSG_DO_LOOP_R) {
            stack[top].saved = l;
            stack[top].state = CSG_WAIT_SECOND | swapped;
            node = second_child;
            t0 = r.t;
            descend = true;
        } else {
            result = csg_miss();
            sp = top;
        }
    }
    { stats.iterations = iterations; stats.max_depth = max_depth; return csg_miss(); }
}
