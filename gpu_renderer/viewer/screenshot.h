// The current framebuffer as a PNG (for --screenshot): what the window shows, grid included.
#pragma once
#include <string>

#include "core/status.h"

namespace csgray::viewer {

// Reads the back buffer of the current context (call after drawing, before swapping).
// Written under csgray's output rule (core/output_target.h): never over `model`, an existing
// file replaced only when `force`, atomically.
Status save_screenshot(const std::string& path, int width, int height, const std::string& model, bool force);

}  // namespace csgray::viewer
