// Background vs not-background per pixel between two PNGs of the same view (openscad's export
// and csgray's render, or the viewer's screenshot), ignoring the pixels an outline crosses:
// GL rasterization and ray casting at pixel centres decide those differently.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "compare/png_reader.h"
#include "test_helpers.h"

namespace csgray::test {

// Not OpenSCAD's "Cornfield" background (csgray's too).
inline std::vector<uint8_t> silhouette_of(const compare::RgbImage& img) {
    std::vector<uint8_t> m(img.pixels.size());
    for (size_t i = 0; i < m.size(); ++i) {
        const Rgb8& p = img.pixels[i];
        m[i] = !(std::abs(p.r - 255) <= 2 && std::abs(p.g - 255) <= 2 && std::abs(p.b - 229) <= 2);
    }
    return m;
}

inline bool next_to_outline(const std::vector<uint8_t>& m, int w, int h, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int nx = x + dx, ny = y + dy;
            if (nx >= 0 && ny >= 0 && nx < w && ny < h && m[size_t(ny) * w + nx] != m[size_t(y) * w + x]) return true;
        }
    return false;
}

struct SilhouetteDiff {
    size_t area = 0, differing = 0, away_from_outline = 0;
};

inline SilhouetteDiff silhouette_diff(const compare::RgbImage& a, const compare::RgbImage& b) {
    SilhouetteDiff o;
    std::vector<uint8_t> ma = silhouette_of(a), mb = silhouette_of(b);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            size_t i = size_t(y) * a.width + x;
            o.area += ma[i];
            if (ma[i] == mb[i]) continue;
            ++o.differing;
            o.away_from_outline += !next_to_outline(ma, a.width, a.height, x, y) && !next_to_outline(mb, a.width, a.height, x, y);
        }
    return o;
}

inline bool have_openscad_png() { return run_command("command -v openscad && command -v xvfb-run") == 0; }

// openscad's own PNG export of `scad` (an absolute path) with `flags`, under a virtual X server.
inline void openscad_png(const std::string& scad, const std::string& flags, const std::string& png) {
    std::string out;
    ASSERT_EQ(run_command("xvfb-run -a openscad -o " + png + " " + flags + " " + scad, &out), 0) << out;
}

inline void csgray_render(const std::string& args, const std::string& png) {
    std::string out;
    ASSERT_EQ(run_command(csgray_binary() + " render " + args + " -o " + png, &out), 0) << out;
}

inline compare::RgbImage read_png(const std::string& path) {
    compare::RgbImage img;
    Status st = compare::read_png_rgb(path, img);
    EXPECT_TRUE(st.ok) << st.to_string();
    return img;
}

}  // namespace csgray::test
