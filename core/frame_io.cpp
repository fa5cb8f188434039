#include "core/frame_io.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"

namespace csgray {

namespace {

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
    const uint64_t w = uint64_t(std::max(frame.width, 0)), h = uint64_t(std::max(frame.height, 0));
    // PNG's own limits (a dimension is 1 to 2^31 - 1), and a colour buffer that is the frame's.
    if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu)
        return Status::error({}, "PNG: cannot encode a " + std::to_string(frame.width) + "x" +
                                     std::to_string(frame.height) + " image");
    if (frame.color.size() != w * h) return Status::error({}, "PNG: the frame's colour buffer does not match its size");
    // Filter type 0 (None) on every row: on rendered frames (flat background, smooth shading)
    // deflate's matches against the row above do what the Up/Paeth filters would, and skipping
    // libpng's adaptive filter search and zlib's level 6 for libdeflate's level 1 makes encoding
    // 4-9x faster at sizes from -24% to +27% (bench/README, "Issue 22 point 2: levers").
    const uint64_t stride = 3 * w + 1;
    if (stride * h > uint64_t(SIZE_MAX / 2)) return Status::error({}, "PNG: the image is too large");
    std::string raw(size_t(stride * h), '\0');
    for (uint64_t y = 0; y < h; ++y)
        std::memcpy(&raw[size_t(y * stride + 1)], &frame.color[size_t(y * w)], size_t(3 * w));
    std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor(
        libdeflate_alloc_compressor(1), libdeflate_free_compressor);
    if (!compressor) return Status::error({}, "PNG: out of memory");
    std::string z(libdeflate_zlib_compress_bound(compressor.get(), raw.size()), '\0');
    size_t z_size = libdeflate_zlib_compress(compressor.get(), raw.data(), raw.size(), z.data(), z.size());
    if (z_size == 0) return Status::error({}, "PNG: compression failed");
    raw = {};

    auto put32 = [&](uint64_t v) {
        for (int s = 24; s >= 0; s -= 8) bytes.push_back(char((v >> s) & 0xff));
    };
    auto chunk = [&](const char* type, const char* data, size_t n) {
        put32(n);
        size_t start = bytes.size();
        bytes.append(type, 4);
        bytes.append(data, n);
        put32(libdeflate_crc32(0, bytes.data() + start, n + 4));  // over the type and the data
    };
    bytes.reserve(z_size + 64 + z_size / 0x40000000u * 12);
    bytes.append("\x89PNG\r\n\x1a\n", 8);
    // IHDR: width, height, bit depth 8, colour type 2 (RGB), deflate, adaptive filtering, no interlace.
    const char ihdr[13] = {char(w >> 24),        char((w >> 16) & 0xff), char((w >> 8) & 0xff), char(w & 0xff),
                           char(h >> 24),        char((h >> 16) & 0xff), char((h >> 8) & 0xff), char(h & 0xff),
                           8, 2, 0, 0, 0};
    chunk("IHDR", ihdr, sizeof ihdr);
    // A chunk holds at most 2^31 - 1 bytes; the zlib stream may span several IDATs.
    constexpr size_t kMaxIdat = 0x40000000u;
    for (size_t at = 0; at < z_size; at += kMaxIdat) chunk("IDAT", z.data() + at, std::min(kMaxIdat, z_size - at));
    chunk("IEND", "", 0);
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
