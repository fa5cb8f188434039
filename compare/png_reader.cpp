#include "compare/png_reader.h"

#include <png.h>

#include <cstring>

namespace csgray::compare {

Status read_png_rgb(const std::string& path, RgbImage& out) {
    // libpng's simplified API converts any bit depth, palette or alpha to 8-bit RGB for us.
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str()))
        return Status::error({path}, std::string("cannot read PNG: ") + image.message);
    image.format = PNG_FORMAT_RGB;
    out.width = int(image.width);
    out.height = int(image.height);
    out.pixels.assign(size_t(image.width) * image.height, {});
    if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
        std::string message = image.message;
        png_image_free(&image);
        return Status::error({path}, "cannot decode PNG: " + message);
    }
    return Status::success();
}

}  // namespace csgray::compare
