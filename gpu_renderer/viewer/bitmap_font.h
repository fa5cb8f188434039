// A tiny built-in 5x7 bitmap font for the viewer's overlay: no font file, no FreeType, the same
// text on every machine. Upper case only (lower case is drawn as upper case); characters it has
// no glyph for are drawn as a box.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace csgray::viewer {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
constexpr int kCellWidth = 6, kCellHeight = 9;  // a glyph and its spacing

// Row r (0 at the top) of the glyph for `c`: bit 4 is the leftmost pixel.
uint8_t glyph_row(char c, int r);

// An RGBA8 image of `lines` (rows top first) at `scale` pixels per font pixel: white text on a
// translucent dark panel, the size of the longest line plus a margin.
struct TextImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
};
TextImage render_text(const std::vector<std::string>& lines, int scale);

}  // namespace csgray::viewer
