// The embedded shaders (generated at build time from core/shared/ plus a main) made compilable
// for one context and one stack size: the `#version` line and `CSG_MAX_STACK` are chosen here.
#pragma once
#include <cstdint>
#include <string>

namespace csgray::gpu {

// `assembled` starts with a `#version` line (cmake/assemble_glsl.cmake); it is replaced by the
// context's version (4.5 or 4.3, core) followed by `#define CSG_MAX_STACK stack` and `defines`
// (whole `#define` lines, e.g. view_main.comp's CSG_VIEW_IMAGE for headless frames).
std::string shader_source(const char* assembled, int gl_major, int gl_minor, uint32_t stack,
                          const std::string& defines = {});

}  // namespace csgray::gpu
