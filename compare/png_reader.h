// Reading a PNG (e.g. openscad's own `-o x.png`) as 8-bit RGB, to compare silhouettes with it.
#pragma once
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/status.h"

namespace csgray::compare {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<Rgb8> pixels;  // row 0 at the top
};

Status read_png_rgb(const std::string& path, RgbImage& out);

}  // namespace csgray::compare
