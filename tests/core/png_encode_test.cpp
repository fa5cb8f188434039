// frame_io's own PNG encoder (libdeflate, filter None) against two decoders that share none of
// its code: libpng's reader (which checks every chunk CRC and the zlib Adler-32) and Python's
// zlib with the chunk layout read by hand, from the PNG specification.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "compare/png_reader.h"
#include "core/frame_io.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Frame random_frame(int w, int h, uint64_t seed) {
    std::mt19937_64 rng(seed);
    Frame f;
    f.resize(w, h);
    // Noise, flat runs and a gradient: incompressible rows, long matches and everything between.
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Rgb8& c = f.color[size_t(y) * w + x];
            if (y % 3 == 0) c = {uint8_t(rng()), uint8_t(rng()), uint8_t(rng())};
            else if (y % 3 == 1) c = {200, 100, uint8_t(x * 255 / std::max(1, w - 1))};
            else c = {uint8_t(x), uint8_t(y), uint8_t(x ^ y)};
        }
    return f;
}

void expect_decodes_to(const std::string& path, const Frame& f) {
    compare::RgbImage img;
    Status st = compare::read_png_rgb(path, img);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(img.width, f.width);
    ASSERT_EQ(img.height, f.height);
    size_t differ = 0;
    for (size_t i = 0; i < img.pixels.size(); ++i)
        differ += img.pixels[i].r != f.color[i].r || img.pixels[i].g != f.color[i].g || img.pixels[i].b != f.color[i].b;
    EXPECT_EQ(differ, 0u) << path;
}

TEST(PngEncode, LibpngDecodesTheSamePixels) {
    test::TempDir dir;
    const int sizes[][2] = {{1, 1}, {2, 1}, {1, 3}, {17, 5}, {640, 360}, {1280, 720}};
    uint64_t seed = 2210;
    for (const auto& s : sizes) {
        Frame f = random_frame(s[0], s[1], seed++);
        std::string path = dir.file(std::to_string(s[0]) + "x" + std::to_string(s[1]) + ".png");
        ASSERT_TRUE(write_png(path, f).ok);
        expect_decodes_to(path, f);
    }
}

TEST(PngEncode, PythonZlibReadsTheChunksAndPixels) {
    test::TempDir dir;
    Frame f = random_frame(37, 11, 2216);
    ASSERT_TRUE(write_png(dir.file("x.png"), f).ok);
    std::string rgb;
    for (const Rgb8& c : f.color) rgb += {char(c.r), char(c.g), char(c.b)};
    test::write_file(dir.file("x.rgb"), rgb);
    // Signature, IHDR fields, each chunk's CRC, one zlib stream over the IDATs, a None filter
    // byte before each row, IEND last.
    const std::string script = R"(
import struct, sys, zlib
png = open(sys.argv[1], 'rb').read(); want = open(sys.argv[2], 'rb').read()
assert png[:8] == b'\x89PNG\r\n\x1a\n', 'signature'
at, chunks = 8, []
while at < len(png):
    n, = struct.unpack('>I', png[at:at + 4]); kind = png[at + 4:at + 8]; data = png[at + 8:at + 8 + n]
    crc, = struct.unpack('>I', png[at + 8 + n:at + 12 + n])
    assert zlib.crc32(kind + data) == crc, 'crc of %r' % kind
    chunks.append((kind, data)); at += 12 + n
assert chunks[0][0] == b'IHDR' and chunks[-1] == (b'IEND', b''), [c[0] for c in chunks]
w, h, depth, colour, comp, filt, lace = struct.unpack('>IIBBBBB', chunks[0][1])
assert (w, h, depth, colour, comp, filt, lace) == (37, 11, 8, 2, 0, 0, 0), (w, h, depth, colour)
raw = zlib.decompress(b''.join(d for k, d in chunks if k == b'IDAT'))
rows = [raw[y * (3 * w + 1):(y + 1) * (3 * w + 1)] for y in range(h)]
assert len(raw) == h * (3 * w + 1) and all(r[0] == 0 for r in rows), 'filter bytes'
assert b''.join(r[1:] for r in rows) == want, 'pixels'
print('ok')
)";
    test::write_file(dir.file("check.py"), script);
    std::string out;
    int rc = test::run_command("python3 " + dir.file("check.py") + " " + dir.file("x.png") + " " + dir.file("x.rgb"), &out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("ok"), std::string::npos) << out;
}

TEST(PngEncode, EmptyOrMismatchedFramesAreRefused) {
    std::string bytes;
    Frame empty;
    EXPECT_FALSE(encode_png(empty, bytes).ok);
    Frame f;
    f.resize(4, 4);
    f.color.pop_back();
    Status st = encode_png(f, bytes);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("colour buffer"), std::string::npos) << st.to_string();
    test::TempDir dir;
    EXPECT_FALSE(write_png(dir.file("x.png"), empty).ok);
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));  // no partial file
}

}  // namespace
}  // namespace csgray
