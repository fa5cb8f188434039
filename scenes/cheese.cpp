#include "scenes/cheese.h"

#include <cmath>
#include <vector>

#include "scenes/scene_parts.h"
#include "scenes/scene_rng.h"

namespace csgray::scenes {

CheeseParams cheese_params(char variant) {
    switch (variant) {
        case 'a': return {1000, 0.9};
        case 'b': return {8000, 1.1};
        default: return {32000, 1.3};
    }
}

CheeseParams dense_cheese_params() {
    CheeseParams p{8000, 2.0};
    p.board = false;
    return p;
}

Tree generate_cheese(const CheeseParams& params, uint64_t seed, const std::string& label) {
    SceneRng rng(seed);
    Tree tree;
    SceneBuilder s(tree, label);
    const Vec3 size{80, 50, 36};
    const Color cheese{0.98f, 0.82f, 0.32f, 1}, cut{0.93f, 0.72f, 0.24f, 1}, wood{0.55f, 0.36f, 0.20f, 1};

    // Radii log-uniform over a factor of 3, then scaled together so the holes' total volume is
    // exactly the chosen fraction of the block's: more holes means smaller ones, same Swiss look.
    std::vector<Vec3> centers(params.holes);
    std::vector<double> radii(params.holes);
    double volume = 0;
    for (uint32_t i = 0; i < params.holes; ++i) {
        centers[i] = {rng.uniform(0, size.x), rng.uniform(0, size.y), rng.uniform(0, size.z)};
        radii[i] = std::pow(3.0, rng.uniform());
        volume += radii[i] * radii[i] * radii[i];
    }
    const double block_volume = size.x * size.y * size.z;
    const double scale = std::cbrt(params.removed_fraction * block_volume / (4.0 / 3.0 * M_PI * volume));

    // The board first, as before the dense variant existed: the paper variants stay bit for bit.
    const uint32_t board =
        params.board ? s.cylinder({size.x / 2, size.y / 2, -3}, 0.55 * length(Vec3{size.x, size.y, 0}), 3, wood) : 0;
    std::vector<uint32_t> cheese_parts{s.box({0, 0, 0}, size, cheese)};
    cheese_parts.reserve(params.holes + 1);
    for (uint32_t i = 0; i < params.holes; ++i) cheese_parts.push_back(s.sphere(centers[i], radii[i] * scale, cut));
    const uint32_t body = s.group(NodeKind::Difference, std::move(cheese_parts));
    tree.root = params.board ? s.group(NodeKind::Union, {board, body}) : body;
    number_primitives_in_preorder(tree);
    return tree;
}

}  // namespace csgray::scenes
