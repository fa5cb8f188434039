// The paper's nine test scenes by name: city | cheese | satellites, variants a | b | c.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "core/status.h"
#include "core/tree.h"
#include "scenes/satellite_orbits.h"

namespace csgray::scenes {

inline constexpr uint64_t kDefaultSeed = 1;

struct GeneratedScene {
    Tree tree;
    SatelliteSystem satellites;  // empty except for the satellites scenes
    std::string label;           // "city-b", the provenance every primitive carries
};

// The exact primitive count each scene has, from the paper's Table 2; 0 for an unknown name.
uint64_t paper_primitive_count(std::string_view family, char variant);

// Unknown family or variant: an error listing the valid ones.
Status generate_scene(std::string_view family, char variant, uint64_t seed, GeneratedScene& out);

// As generate_scene, the variant spelled out: "a".."c", or "dense" (cheese only: the stress
// scene of cheese.h's dense_cheese_params, labelled "cheese-dense").
Status generate_scene(std::string_view family, std::string_view variant, uint64_t seed, GeneratedScene& out);

}  // namespace csgray::scenes
