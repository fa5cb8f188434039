#include "scenes/scenes.h"

#include "scenes/cheese.h"
#include "scenes/city.h"
#include "scenes/satellites.h"

namespace csgray::scenes {

uint64_t paper_primitive_count(std::string_view family, char variant) {
    const int v = variant - 'a';
    if (v < 0 || v > 2) return 0;
    static constexpr uint64_t city[3] = {3385, 343589, 987218}, cheese[3] = {1002, 8002, 32002},
                              satellites[3] = {87565, 1120065, 1120065};
    if (family == "city") return city[v];
    if (family == "cheese") return cheese[v];
    if (family == "satellites") return satellites[v];
    return 0;
}

Status generate_scene(std::string_view family, char variant, uint64_t seed, GeneratedScene& out) {
    if (variant < 'a' || variant > 'c') return Status::error({}, std::string("unknown variant '") + variant + "' (a, b or c)");
    out = GeneratedScene{};
    out.label = std::string(family) + "-" + variant;
    if (family == "city") {
        out.tree = generate_city(city_params(variant), seed, out.label);
    } else if (family == "cheese") {
        out.tree = generate_cheese(cheese_params(variant), seed, out.label);
    } else if (family == "satellites") {
        SatelliteScene s = generate_satellites(satellites_params(variant), seed, out.label);
        out.tree = std::move(s.tree);
        out.satellites = std::move(s.system);
    } else {
        return Status::error({}, "unknown scene '" + std::string(family) + "' (city, cheese or satellites)");
    }
    return Status::success();
}

Status generate_scene(std::string_view family, std::string_view variant, uint64_t seed, GeneratedScene& out) {
    if (variant == "dense") {
        if (family != "cheese") return Status::error({}, "variant 'dense' exists for cheese only");
        out = GeneratedScene{};
        out.label = "cheese-dense";
        out.tree = generate_cheese(dense_cheese_params(), seed, out.label);
        return Status::success();
    }
    if (variant.size() != 1) return Status::error({}, "unknown variant '" + std::string(variant) + "' (a, b, c or dense)");
    return generate_scene(family, variant[0], seed, out);
}

}  // namespace csgray::scenes
