#include "core/frame_io.h"

#include <png.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"

namespace csgray {

namespace {

void append_png_bytes(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    out->append(reinterpret_cast<const char*>(data), length);
}

// PFM rows run bottom-to-top; `values(x, y, c)` reads with y = 0 at the top.
template <typename Get>
std::string encode_pfm(int w, int h, int channels, Get values) {
    std::string out = (channels == 1 ? "Pf\n" : "PF\n") + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n";
    size_t header = out.size();
    out.resize(header + size_t(w) * h * channels * 4);
    char* p = out.data() + header;
    for (int row = 0; row < h; ++row) {
        int y = h - 1 - row;
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) {
                float v = values(x, y, c);
                uint32_t bits;
                std::memcpy(&bits, &v, 4);
                // Little-endian regardless of the host, as the negative scale promises.
                for (int b = 0; b < 4; ++b) *p++ = char((bits >> (8 * b)) & 0xff);
            }
    }
    return out;
}

}  // namespace

Status encode_png(const Frame& frame, std::string& bytes) {
    bytes.clear();
    // libpng writes through our callback into memory, so the file itself is written atomically.
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        return Status::error({}, "libpng: out of memory");
    }
    // libpng reports errors by longjmp; nothing with a destructor is alive between here and the end.
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return Status::error({}, "libpng failed to encode the image");
    }
    png_set_write_fn(png, &bytes, append_png_bytes, nullptr);
    png_set_IHDR(png, info, png_uint_32(frame.width), png_uint_32(frame.height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < frame.height; ++y)
        png_write_row(png, reinterpret_cast<png_const_bytep>(&frame.color[size_t(y) * frame.width]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return Status::success();
}

Status write_png(const std::string& path, const Frame& frame) {
    std::string bytes;
    if (Status st = encode_png(frame, bytes); !st.ok) return st.where.file = path, st;
    return write_file_atomically(path, bytes);
}

std::string encode_depth_pfm(const Frame& f) {
    return encode_pfm(f.width, f.height, 1, [&](int x, int y, int) { return f.depth[size_t(y) * f.width + x]; });
}

std::string encode_normals_pfm(const Frame& f) {
    return encode_pfm(f.width, f.height, 3, [&](int x, int y, int c) { return float(f.normal[size_t(y) * f.width + x][c]); });
}

std::string encode_ids_pfm(const Frame& f) {
    return encode_pfm(f.width, f.height, 1, [&](int x, int y, int) { return float(f.id[size_t(y) * f.width + x]); });
}

Status write_depth_pfm(const std::string& path, const Frame& f) { return write_file_atomically(path, encode_depth_pfm(f)); }

Status write_normals_pfm(const std::string& path, const Frame& f) { return write_file_atomically(path, encode_normals_pfm(f)); }

Status write_ids_pfm(const std::string& path, const Frame& f) { return write_file_atomically(path, encode_ids_pfm(f)); }

Status read_pfm(const std::string& path, PfmImage& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::error({path}, "cannot open");
    std::string magic;
    double scale = 0;
    in >> magic >> out.width >> out.height >> scale;
    in.get();  // the single whitespace byte before the raster
    if (!in || (magic != "Pf" && magic != "PF") || out.width <= 0 || out.height <= 0 || scale == 0)
        return Status::error({path}, "not a PFM file");
    if (scale > 0) return Status::error({path}, "big-endian PFM is not supported");
    out.channels = magic == "Pf" ? 1 : 3;
    size_t n = size_t(out.width) * out.height * out.channels;
    std::vector<float> raster(n);
    in.read(reinterpret_cast<char*>(raster.data()), std::streamsize(n * 4));
    if (size_t(in.gcount()) != n * 4) return Status::error({path}, "PFM raster is truncated");
    out.data.resize(n);
    size_t row = size_t(out.width) * out.channels;
    for (int r = 0; r < out.height; ++r)
        std::memcpy(&out.data[size_t(out.height - 1 - r) * row], &raster[size_t(r) * row], row * 4);
    return Status::success();
}

}  // namespace csgray
