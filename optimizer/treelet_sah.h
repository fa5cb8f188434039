// Spatial optimization (the paper's 2.3.2): every maximal treelet of one operation in the
// positive form is rebuilt over its leaves by binned SAH (Wald 2007), so that spatially close
// operands share small node boxes that rays can skip.
#pragma once
#include "optimizer/positive_form.h"

namespace csgray::optimizer {

// Rewrites `tree` in place: each treelet reuses its own inner nodes, so no node is added or
// moved. `scratch` holds per-node proxy boxes meanwhile; passing the same buffer on to
// minimize_height saves faulting in a fresh one (hundreds of MB for a million primitives).
void rebuild_treelets(PositiveTree& tree, std::vector<Box>& scratch);

}  // namespace csgray::optimizer
