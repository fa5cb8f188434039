#include "pipeline/paper_scenes.h"

#include <filesystem>

namespace csgray::pipeline {

bool parse_paper_scene(const std::string& name, PaperSceneName& out) {
    size_t dash = name.rfind('-');
    if (dash == std::string::npos || dash + 2 != name.size()) return false;
    out.family = name.substr(0, dash);
    out.variant = name[dash + 1];
    return scenes::paper_primitive_count(out.family, out.variant) > 0;
}

bool names_paper_scene(const std::string& path, PaperSceneName& out) {
    std::error_code ec;
    return !std::filesystem::exists(path, ec) && parse_paper_scene(path, out);
}

std::string paper_scene_names_text() { return "city-a .. satellites-c"; }

std::vector<Affine> satellite_motion(const scenes::SatelliteSystem& system, size_t objects, double t) {
    std::vector<Affine> out(objects);
    for (size_t i = 0; i < system.orbits.size() && i + 1 < objects; ++i)
        out[i + 1] = scenes::satellite_pose(system.orbits[i], t) * inverse(scenes::satellite_pose(system.orbits[i], 0));
    return out;
}

}  // namespace csgray::pipeline
