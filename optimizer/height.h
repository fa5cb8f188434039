// Height minimisation (the paper's 2.3.3) by local rotations in the positive form.
#pragma once
#include <cstdint>

#include "optimizer/positive_form.h"

namespace csgray::optimizer {

struct RotationCounts {
    uint64_t type1 = 0, type2 = 0;
};

// At a node N1 = o(T1, N2) whose heavy child is N2 = o'(T3, T4) with heavy child T3, and
// h(T3) > h(T1) + 1, T3 is moved up one level and T1 down one, lowering N1 by one:
//  - type 1, o' = o: N1 becomes o(T3, o(T1, T4)), the same set by associativity and
//    commutativity (both hold for union and intersection; the positive form has no differences);
//  - type 2, o' != o: N1 becomes o'(T3, o(T1, T4)). That is the same set only under a
//    containment: T1 ⊆ T3 when o = ∪ (T1 ∪ (T3 ∩ T4) = T3 ∩ (T1 ∪ T4)), T3 ⊆ T1 when o = ∩
//    (T1 ∩ (T3 ∪ T4) = T3 ∪ (T1 ∩ T4)). The containment is proved from bounds: every node has a
//    box containing its set and a box containing its complement (a negated leaf's is the
//    primitive's box), and X ⊆ Y when X's box misses the box of Y's complement. Derivation and
//    proof: docs/optimizer.md.
// Repeated bottom-up until no rotation lowers a node's height. Never rotates through an
// object's root (that would change the object's set).
// `scratch` is working memory (see rebuild_treelets).
RotationCounts minimize_height(PositiveTree& tree, bool type2, std::vector<Box>& scratch);

}  // namespace csgray::optimizer
