#include "gpu_renderer/viewer/screenshot.h"

#include <epoxy/gl.h>

#include <vector>

#include "core/frame.h"
#include "core/frame_io.h"
#include "core/output_target.h"

namespace csgray::viewer {

Status save_screenshot(const std::string& path, int width, int height, const std::string& model, bool force) {
    std::vector<Rgb8> rows(size_t(width) * size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);  // tightly packed RGB rows
    glReadBuffer(GL_BACK);                // the frame just drawn, not yet swapped
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    Frame frame;
    frame.resize(width, height);
    // GL's row 0 is the bottom; Frame's is the top.
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            frame.color[size_t(y) * width + x] = rows[size_t(height - 1 - y) * width + x];
    std::string png;
    if (Status st = encode_png(frame, png); !st.ok) return st;
    OutputRule rule;
    rule.force = force;
    rule.inputs = {model};
    return write_output(path, png, rule);
}

}  // namespace csgray::viewer
