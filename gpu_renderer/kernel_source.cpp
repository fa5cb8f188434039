#include "gpu_renderer/kernel_source.h"

#include <cstring>

namespace csgray::gpu {

std::string shader_source(const char* assembled, int gl_major, int gl_minor, uint32_t stack,
                          const std::string& defines) {
    const char* body = assembled;
    if (std::strncmp(body, "#version", 8) == 0) {
        const char* eol = std::strchr(body, '\n');
        body = eol ? eol + 1 : body + std::strlen(body);
    }
    // The kernel needs GLSL 4.30 (compute, std430); 4.50 when the context has it.
    int version = gl_major > 4 || (gl_major == 4 && gl_minor >= 5) ? 450 : 430;
    // `#line 2`: compiler messages then match the lines of the generated .comp file.
    return "#version " + std::to_string(version) + " core\n#define CSG_MAX_STACK " + std::to_string(stack) + "\n" +
           defines + "#line 2\n" + body;
}

}  // namespace csgray::gpu
