// The paper's scenes by name ("satellites-b") wherever a command takes a model, generated in
// memory; the only way to get the satellites' orbits, which --animate follows.
#pragma once
#include <string>
#include <vector>

#include "core/math.h"
#include "scenes/scenes.h"

namespace csgray::pipeline {

struct PaperSceneName {
    std::string family;  // "city", "cheese", "satellites"
    char variant = 0;    // 'a', 'b', 'c'
};

// True for "city-a" .. "satellites-c" (and nothing that is an existing file: callers check that).
bool parse_paper_scene(const std::string& name, PaperSceneName& out);

// Whether a model argument names a paper scene: no file of that name exists and it parses.
bool names_paper_scene(const std::string& path, PaperSceneName& out);

// "city-a .. satellites-c", for messages and help.
std::string paper_scene_names_text();

// Object placements at time t for a satellites scene loaded with its root operands as objects:
// object 0 is the planet (still), satellite i is object i + 1, moved rigidly from its pose at 0.
std::vector<Affine> satellite_motion(const scenes::SatelliteSystem& system, size_t objects, double t);

}  // namespace csgray::pipeline
