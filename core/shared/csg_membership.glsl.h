// Point membership along the ray, for the classification lever (csg_traversal.glsl.h,
// docs/traversal.md "Classifying instead of tracing"): is the solid rooted at a node inside,
// outside, or undecided on the window [ta, tb] of the ray o + t d?
//
// Everything is measured on the ray itself, with the tracer's own arithmetic, so the answer
// agrees with what tracing would see: a leaf is inside (outside) on the whole window when its
// first crossing strictly after ta is an exit (an entry, or none) lying beyond tb; a crossing
// inside the window makes it undecided. A node whose box the ray does not meet within the window
// is outside. Operations combine in Kleene's three-valued logic (an undecided child decides
// nothing unless the other child does alone: a union with a child inside is inside), with early
// exit: a union stops at a child inside, an intersection or difference at a first operand
// outside, a difference at a cutter inside. Undecided means "a boundary of some operand lies
// within the window": there the caller falls back to tracing, so every flush event (a crossing
// within the flush tolerance of another operand's, csg_decide) is still judged by csg_decide.

#define CSG_OUT 0u
#define CSG_IN 1u
#define CSG_UNDECIDED 2u
// Walk frames: node index << 2 | what is pending (below). Deeper trees answer CSG_UNDECIDED.
#define CSG_MEMBER_STACK 64
#define CSG_MEMBER_FIRST 0u        // the first child is being classified
#define CSG_MEMBER_SECOND 1u       // the second: the first was the neutral value (no decision)
#define CSG_MEMBER_SECOND_UNDEC 2u // the second: the first was undecided

// The value of `op` that one child decides alone (union: inside; intersection, difference:
// outside); the first child's other certain value leaves the decision to the second.
uint csg_member_dominant(uint op) { return op == CSG_UNION ? CSG_IN : CSG_OUT; }

// The second child's value as it acts on the result: a difference's cutter counts negated.
uint csg_member_second(uint op, uint v) {
    if (op != CSG_DIFFERENCE || v == CSG_UNDECIDED) return v;
    return CSG_IN + CSG_OUT - v;
}

uint csg_leaf_membership(CSG_CTX_PARAM uint prim, vec3 o, vec3 d, real ta, real tb) {
    CsgHit h = csg_intersect_primitive(CSG_CTX_ARG prim, o, d, ta);
    if (h.leaf == CSG_NONE) return CSG_OUT;
    if (h.t <= tb) return CSG_UNDECIDED;
    return h.enter != 0u ? CSG_OUT : CSG_IN;
}

// Membership of the subtree at `root` on [ta, tb]; `steps` counts the nodes visited (the
// caller's iteration bound covers them).
uint csg_membership(CSG_CTX_PARAM uint root, vec3 o, vec3 d, vec3 inv_d, real ta, real tb,
                    CSG_INOUT(uint) steps) {
    uint todo[CSG_MEMBER_STACK];
    uint top = 0u;
    uint node = root;
    bool descend = true;
    uint value = CSG_UNDECIDED;
    while (true) {
        if (descend) {
            steps += 1u;
            CsgNode nd = CSG_NODE(node);
            if (!csg_box_hit(nd.box_min, nd.box_max, o, inv_d, ta, tb)) {
                value = CSG_OUT;
            } else if (nd.info.x == CSG_LEAF) {
                value = csg_leaf_membership(CSG_CTX_ARG nd.info.y, o, d, ta, tb);
            } else {
                if (top >= uint(CSG_MEMBER_STACK)) return CSG_UNDECIDED;
                todo[top] = (node << 2u) | CSG_MEMBER_FIRST;
                top += 1u;
                node = nd.info.y;
                continue;
            }
            descend = false;
        }
        // `value` is the membership of the child the top frame waits for.
        if (top == 0u) return value;
        uint frame = todo[top - 1u];
        uint op_node = frame >> 2u;
        uint pending = frame & 3u;
        uvec4 info = CSG_NODE(op_node).info;
        uint op = info.x;
        if (pending == CSG_MEMBER_FIRST) {
            if (value == csg_member_dominant(op)) {
                top -= 1u;  // decided by the first child alone
                continue;
            }
            todo[top - 1u] = (op_node << 2u) | (value == CSG_UNDECIDED ? CSG_MEMBER_SECOND_UNDEC : CSG_MEMBER_SECOND);
            node = info.z;
            descend = true;
            continue;
        }
        uint v = csg_member_second(op, value);
        top -= 1u;
        if (pending == CSG_MEMBER_SECOND) {
            value = v;
        } else {
            value = v == csg_member_dominant(op) ? v : CSG_UNDECIDED;
        }
    }
    return CSG_UNDECIDED;
}

// The exit of a union of leaves (every operation below `root` a union) after t, when the ray is
// known to be inside it on the window around t: hop from a leaf containing the window to its
// exit, until no other leaf contains the window there. Between hops the ray stays inside the
// leaf it hopped into, so the last exit is the union's first crossing after t. A box-tree point
// query per hop instead of re-entering the union once per crossing. False (the caller traces)
// when an operation below is not a union, another leaf's crossing lies within the window at the
// last exit (a flush event: csg_decide's), the walk's stack is too small, or `budget` runs out.
bool csg_union_exit(CSG_CTX_PARAM uint root, vec3 o, vec3 d, vec3 inv_d, real t, real tie, uint budget,
                    CSG_INOUT(uint) steps, CSG_INOUT(CsgHit) exit_hit) {
    uint current = CSG_NONE;  // the leaf whose exit `t` is
    CsgHit last = csg_miss();
    while (steps < budget) {
        real w = 2.0 * csg_flush_slack(t, tie);
        real ta = t - w, tb = t + w;
        uint todo[CSG_MEMBER_STACK];
        uint top = 1u;
        todo[0] = root;
        bool other_undecided = false, found = false;
        CsgHit next = csg_miss();
        while (top > 0u && !found) {
            top -= 1u;
            uint n = todo[top];
            steps += 1u;
            CsgNode nd = CSG_NODE(n);
            if (!csg_box_hit(nd.box_min, nd.box_max, o, inv_d, ta, tb)) continue;
            if (nd.info.x == CSG_LEAF) {
                CsgHit h = csg_intersect_primitive(CSG_CTX_ARG nd.info.y, o, d, ta);
                if (h.leaf == CSG_NONE) continue;
                if (h.t <= tb) {
                    other_undecided = other_undecided || nd.info.y != current;
                } else if (h.enter == 0u) {
                    found = true;  // inside this leaf on the whole window: hop to its exit
                    next = h;
                    current = nd.info.y;
                }
                continue;
            }
            if (nd.info.x != CSG_UNION || top + 2u > uint(CSG_MEMBER_STACK)) return false;
            todo[top] = nd.info.z;
            todo[top + 1u] = nd.info.y;
            top += 2u;
        }
        if (!found) {
            if (other_undecided || current == CSG_NONE) return false;
            exit_hit = last;
            return true;
        }
        last = next;
        t = next.t;
    }
    return false;
}
