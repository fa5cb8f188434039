// Which GL devices rasterize in software (Mesa llvmpipe/softpipe, SwiftShader, ...): there the
// viewer traces on the CPU cores, which beat a compute shader run by the same cores.
#pragma once
#include <string_view>

namespace csgray::viewer {

// From GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.7, 256 bits)"; case-insensitive.
bool is_software_rasterizer(std::string_view gl_renderer);

}  // namespace csgray::viewer
