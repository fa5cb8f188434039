// The on-screen overlay: lines of text in the top left corner (FPS, renderer, primitives; the
// key help), drawn with the built-in bitmap font over the frame. The text is rasterized once
// per change into a small texture, so a frame costs one textured quad. Needs the window's
// context current for every call.
#pragma once
#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "core/status.h"
#include "gpu_renderer/gl_program.h"

namespace csgray::viewer {

class Overlay {
public:
    Overlay() = default;
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;
    Status init();
    // Re-rasterizes only when the lines or the scale change.
    void set_text(const std::vector<std::string>& lines, int scale);
    void draw(int width, int height) const;

private:
    gpu::GlProgram program_;
    GLuint texture_ = 0, vao_ = 0;
    std::vector<std::string> lines_;
    int scale_ = 0, width_ = 0, height_ = 0;
};

}  // namespace csgray::viewer
