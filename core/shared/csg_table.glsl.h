// Table 1 of Ulyanov et al. (Kensler's single-hit CSG state tables, as refined by the paper),
// the one copy both tracers use. Rows: the left child's state, columns: the right child's.
// Actions are tried in the order of the paper's Figure 1; an empty set means Miss.
// The vocabulary (states, action bits, decisions) is in csg_actions.glsl.h.

// Index: op * 9 + left_state * 3 + right_state.
const uint CSG_ACTIONS[27] = CSG_ARRAY_BEGIN(uint, 27)
    // Union: Enter L / Exit L / Miss L rows; Enter R, Exit R, Miss R columns.
    CSG_RET_L_IF_CLOSER | CSG_RET_R_IF_CLOSER, CSG_RET_R_IF_CLOSER | CSG_LOOP_L, CSG_RET_L,
    CSG_RET_L_IF_CLOSER | CSG_LOOP_R, CSG_LOOP_L_IF_CLOSER | CSG_LOOP_R_IF_CLOSER, CSG_RET_L,
    CSG_RET_R, CSG_RET_R, 0u,
    // Intersection
    CSG_LOOP_L_IF_CLOSER | CSG_LOOP_R_IF_CLOSER, CSG_RET_L_IF_CLOSER | CSG_LOOP_R, 0u,
    CSG_RET_R_IF_CLOSER | CSG_LOOP_L, CSG_RET_L_IF_CLOSER | CSG_RET_R_IF_CLOSER, 0u,
    0u, 0u, 0u,
    // Difference
    CSG_RET_L_IF_CLOSER | CSG_LOOP_R, CSG_LOOP_L_IF_CLOSER | CSG_LOOP_R_IF_CLOSER, CSG_RET_L,
    CSG_RET_L_IF_CLOSER | CSG_RET_R_IF_CLOSER | CSG_FLIP_R, CSG_RET_R_IF_CLOSER | CSG_FLIP_R | CSG_LOOP_L, CSG_RET_L,
    0u, 0u, 0u
CSG_ARRAY_END;

uint csg_actions(uint op, uint left_state, uint right_state) {
    return CSG_ACTIONS[op * 9u + left_state * 3u + right_state];
}

uint csg_classify(CsgHit h) {
    return h.leaf == CSG_NONE ? CSG_MISS : (h.enter != 0u ? CSG_ENTER : CSG_EXIT);
}

// Membership of the operation's result, given whether the point is inside each child.
bool csg_member(uint op, bool in_l, bool in_r) {
    if (op == CSG_UNION) return in_l || in_r;
    if (op == CSG_INTERSECTION) return in_l && in_r;
    return in_l && !in_r;
}

// The paper's Figure 1 priority: RetL, RetR (FlipR applies to it), LoopL, LoopR, else Miss.
// Flush faces: crossings of the two children closer than `tie` along the ray (|t_L - t_R| <=
// tie + 16 eps |t|: the scene's flush tolerance, plus rounding that grows with t in float) are one
// event, as the exact boolean sees coincident boundaries. With `in` each child's membership just
// after its crossing, the event is a surface iff the result's membership differs on its two
// sides. If it is not, neither crossing may be returned and one child is advanced: the one whose
// crossing alone leaves the membership unchanged, so the other's crossing (still pending, maybe
// slightly before the advanced child's new tmin) is judged next against a state true on both
// sides of the event and cannot be mistaken for a surface either. If it is a surface, the
// crossing returned is where the change happens when the two are taken in t order: the earlier
// one where either crossing alone changes the membership (a union entering both), else the later
// (an intersection entering both: only the second completes it). Both crossings then lie at or
// before the returned t, or the earlier one's partner changes nothing, so a parent re-shooting
// this node from the returned t cannot find a second surface in the same event.
// Derivation and cases: docs/traversal.md; judged by the oracle (FlushFaces.*, CoincidentFaces.*).
// How far past `t` a crossing still belongs to the same flush event: the scene's tolerance plus
// the rounding that grows with t (the one definition csg_decide and csg_trace's shortcut share).
real csg_flush_slack(real t, real tie) { return tie + 16.0 * CSG_REAL_EPSILON * abs(t); }

uint csg_decide(uint op, CsgHit l, CsgHit r, real tie) {
    if (l.leaf != CSG_NONE && r.leaf != CSG_NONE && abs(l.t - r.t) <= csg_flush_slack(max(abs(l.t), abs(r.t)), tie)) {
        bool l_in_after = l.enter != 0u, r_in_after = r.enter != 0u;
        bool before = csg_member(op, !l_in_after, !r_in_after);
        bool l_alone_changes = csg_member(op, l_in_after, !r_in_after) != before;
        if (before == csg_member(op, l_in_after, r_in_after))
            return l_alone_changes ? CSG_DO_LOOP_R : CSG_DO_LOOP_L;
        // For union, intersection and difference either both crossings alone change the
        // membership or neither does (see docs/traversal.md), so L's answer decides.
        bool l_earlier = l.t <= r.t;
        return l_alone_changes == l_earlier ? CSG_DO_RET_L : CSG_DO_RET_R;
    }
    uint a = csg_actions(op, csg_classify(l), csg_classify(r));
    bool l_closer = l.t <= r.t;
    bool r_closer = r.t <= l.t;
    if ((a & CSG_RET_L) != 0u || ((a & CSG_RET_L_IF_CLOSER) != 0u && l_closer)) return CSG_DO_RET_L;
    if ((a & CSG_RET_R) != 0u || ((a & CSG_RET_R_IF_CLOSER) != 0u && r_closer)) return CSG_DO_RET_R;
    if ((a & CSG_LOOP_L) != 0u || ((a & CSG_LOOP_L_IF_CLOSER) != 0u && l_closer)) return CSG_DO_LOOP_L;
    if ((a & CSG_LOOP_R) != 0u || ((a & CSG_LOOP_R_IF_CLOSER) != 0u && r_closer)) return CSG_DO_LOOP_R;
    return CSG_DO_MISS;
}

// Whether a returned right hit is negated: in a difference the solid lies outside the cutter.
// Every Difference cell of Table 1 that can return R carries FlipR, and a flush event can return
// R from any cell, so the operation alone decides (CsgTable.FlipRIsExactlyTheDifferencesRetR).
bool csg_flips_right(uint op) { return op == CSG_DIFFERENCE; }
