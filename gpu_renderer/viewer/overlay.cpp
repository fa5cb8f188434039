#include "gpu_renderer/viewer/overlay.h"

#include "gpu_renderer/kViewOverlayFrag.h"
#include "gpu_renderer/kViewOverlayVert.h"
#include "gpu_renderer/viewer/bitmap_font.h"

namespace csgray::viewer {

Overlay::~Overlay() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

Status Overlay::init() {
    glGenTextures(1, &texture_);
    glGenVertexArrays(1, &vao_);  // core profile draws need one, though no attribute is read
    return program_.compile_graphics(gpu::kViewOverlayVert, gpu::kViewOverlayFrag, "viewer overlay shader");
}

void Overlay::set_text(const std::vector<std::string>& lines, int scale) {
    if (lines == lines_ && scale == scale_) return;
    lines_ = lines, scale_ = scale;
    TextImage img = render_text(lines, scale);
    width_ = img.width, height_ = img.height;
    if (img.rgba.empty()) return;
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    // One texel per pixel: nearest keeps the font sharp.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void Overlay::draw(int width, int height) const {
    if (width_ <= 0 || height_ <= 0) return;
    glDisable(GL_DEPTH_TEST);  // over everything
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(program_.id());
    glUniform4f(0, 0.0f, 0.0f, float(width_), float(height_));
    glUniform2f(1, float(width), float(height));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glDisable(GL_BLEND);
}

}  // namespace csgray::viewer
