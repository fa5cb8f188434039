// The enclosed volume of a closed triangle mesh of doubles, accurate to about 1e-30 of the sum of
// the determinants' sizes: each triple product expanded into its six exact-ish terms and summed in
// double-double (error-free products by fma, error-free sums). The exact kernel's volume of the
// unrounded result forced the exact value of a 55 000-term lazy sum: 38% of candleStand's time.
#pragma once
#include "core/tree.h"

namespace csgray::ground_truth {

double accurate_volume(const TriangleMesh& mesh);

}  // namespace csgray::ground_truth
