#include "gpu_renderer/viewer/software_gl.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace csgray::viewer {

bool is_software_rasterizer(std::string_view gl_renderer) {
    std::string r(gl_renderer);
    std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    // Mesa's software drivers, Google's SwiftShader and the names the Windows and Mesa fallbacks
    // report.
    for (const char* name : {"llvmpipe", "softpipe", "swiftshader", "software rasterizer", "swrast",
                             "basic render driver", "lavapipe"})
        if (r.find(name) != std::string::npos) return true;
    return false;
}

}  // namespace csgray::viewer
