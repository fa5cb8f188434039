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
// "IfCloser" ties (t_L == t_R) favour the left child, as t_L <= t_R is tested first; but where
// both children cross at the same t (coincident faces: OpenSCAD's flush cutters, abutting boxes)
// and the result's membership is the same on both sides of that point, there is no surface
// there, so neither crossing may be returned. Then one child is advanced, the one whose crossing
// alone leaves the membership unchanged, so the other's crossing (still at t) is judged next
// against a state that is true on both sides of t and cannot be mistaken for a surface either.
// Derivation and cases: docs/traversal.md; checked against CGAL by CoincidentFaces.* (tests/robustness/).
uint csg_decide(uint op, CsgHit l, CsgHit r) {
    if (l.leaf != CSG_NONE && r.leaf != CSG_NONE && l.t == r.t) {
        bool l_in_after = l.enter != 0u, r_in_after = r.enter != 0u;
        bool before = csg_member(op, !l_in_after, !r_in_after);
        if (before == csg_member(op, l_in_after, r_in_after))
            return csg_member(op, l_in_after, !r_in_after) == before ? CSG_DO_LOOP_L : CSG_DO_LOOP_R;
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

bool csg_flips_right(uint op, CsgHit l, CsgHit r) {
    return (csg_actions(op, csg_classify(l), csg_classify(r)) & CSG_FLIP_R) != 0u;
}
