#include "geometry/text_2d.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_OUTLINE_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <memory>

#include "geometry/font_lookup.h"

namespace csgray::geometry {
namespace {

Status fail(std::string message) { return Status::error({}, "text(): " + std::move(message)); }

// FreetypeRenderer's two factors: FreeType coordinates are divided by `scale` (1e5, the char size
// in 26.6 units), HarfBuzz positions multiplied by `unscale` (1 / 1.024e5: openscad keeps that
// 1000/1024 ratio "for compatibility").
constexpr double kScale = 1e5;
constexpr double kUnscale = 1.0 / 1.024e5;

struct P {
    double x = 0, y = 0;
};
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator*(P a, double s) { return {a.x * s, a.y * s}; }

// DrawingCallback: every point is size * (v + offset + advance), evaluated in that order; curves
// are sampled at a = i / segments for i = 1..segments, the formulas written as openscad writes
// them (a vector times each factor in turn, the terms summed left to right).
struct Drawing {
    unsigned long segments = 2;
    double size = 10;
    P pen, offset, advance;
    Outline2d outline;
    Polygon2d glyph;

    void add(P v) {
        P q = (v + offset) + advance;
        outline.points.push_back({size * q.x, size * q.y});
    }
    void flush() {
        if (outline.points.empty()) return;
        // FreeType closes each contour with a line_to its start, so the last point repeats the
        // first exactly; Outline2d never repeats it.
        std::vector<Vec2>& pts = outline.points;
        if (pts.size() > 1 && pts.back().x == pts.front().x && pts.back().y == pts.front().y) pts.pop_back();
        glyph.outlines.push_back(std::move(outline));
        outline = {};
    }
    void move_to(P to) {
        flush();
        add(to);
        pen = to;
    }
    void line_to(P to) {
        add(to);
        pen = to;
    }
    void conic_to(P c1, P to) {
        for (unsigned long i = 1; i <= segments; ++i) {
            const double a = i * (1.0 / double(segments));
            add(pen * std::pow(1 - a, 2) + c1 * 2 * std::pow(1 - a, 1) * a + to * std::pow(a, 2));
        }
        pen = to;
    }
    void cubic_to(P c1, P c2, P to) {
        for (unsigned long i = 1; i <= segments; ++i) {
            const double a = i * (1.0 / double(segments));
            add(pen * std::pow(1 - a, 3) + c1 * 3 * std::pow(1 - a, 2) * a + c2 * 3 * std::pow(1 - a, 1) * std::pow(a, 2) +
                to * std::pow(a, 3));
        }
        pen = to;
    }
};

P scaled(const FT_Vector* v) { return {v->x / kScale, v->y / kScale}; }
Drawing* drawing(void* user) { return static_cast<Drawing*>(user); }

int on_move(const FT_Vector* to, void* user) {
    drawing(user)->move_to(scaled(to));
    return 0;
}
int on_line(const FT_Vector* to, void* user) {
    drawing(user)->line_to(scaled(to));
    return 0;
}
int on_conic(const FT_Vector* c1, const FT_Vector* to, void* user) {
    drawing(user)->conic_to(scaled(c1), scaled(to));
    return 0;
}
int on_cubic(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    drawing(user)->cubic_to(scaled(c1), scaled(c2), scaled(to));
    return 0;
}

bool is_ignored_script(hb_script_t s) {
    return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN || s == HB_SCRIPT_INVALID;
}

struct BufferDeleter {
    void operator()(hb_buffer_t* b) const { hb_buffer_destroy(b); }
};
using Buffer = std::unique_ptr<hb_buffer_t, BufferDeleter>;

// FreetypeRenderer::detect_properties, which TextModule runs when text() is instantiated: an
// invalid script becomes the one script of the text's code points (none when they mix or are
// all common), an invalid direction that script's horizontal direction.
void detect_properties(const std::string& text, std::string& script, std::string& direction) {
    hb_script_t detected = hb_script_from_string(script.c_str(), -1);
    if (detected == HB_SCRIPT_INVALID) {
        Buffer buf(hb_buffer_create());
        hb_buffer_add_utf8(buf.get(), text.c_str(), int(text.size()), 0, int(text.size()));
        unsigned int count = 0;
        hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &count);
        for (unsigned int i = 0; i < count; ++i) {
            hb_script_t s = hb_unicode_script(hb_unicode_funcs_get_default(), info[i].codepoint);
            if (is_ignored_script(s)) continue;
            if (detected == HB_SCRIPT_INVALID)
                detected = s;
            else if (detected != s && detected != HB_SCRIPT_UNKNOWN)
                detected = HB_SCRIPT_UNKNOWN;
        }
    }
    if (!is_ignored_script(detected)) {
        char tag[5] = {0, 0, 0, 0, 0};
        hb_tag_to_string(hb_script_to_iso15924_tag(detected), tag);
        script = tag;
    }
    hb_direction_t dir = hb_direction_from_string(direction.c_str(), -1);
    if (dir == HB_DIRECTION_INVALID) dir = hb_script_get_horizontal_direction(detected);
    direction = hb_direction_to_string(dir);
}

// g_utf8_validate and g_utf8_get_char for the symbol-font path: strict UTF-8 (no overlongs, no
// surrogates, at most U+10FFFF).
bool decode_utf8(const std::string& s, std::vector<uint32_t>& out) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    size_t i = 0, n = s.size();
    while (i < n) {
        uint32_t c = p[i];
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len == 0 || i + len > n) return false;
        if (len > 1) c &= 0x7f >> len;
        for (int k = 1; k < len; ++k) {
            if ((p[i + k] & 0xc0) != 0x80) return false;
            c = (c << 6) | (p[i + k] & 0x3f);
        }
        static const uint32_t min_for_len[5] = {0, 0, 0x80, 0x800, 0x10000};
        if (c < min_for_len[len] || c > 0x10ffff || (c >= 0xd800 && c <= 0xdfff)) return false;
        out.push_back(c);
        i += len;
    }
    return true;
}

std::string encode_utf8(uint32_t c) {
    std::string s;
    if (c < 0x80) {
        s += char(c);
    } else if (c < 0x800) {
        s += char(0xc0 | (c >> 6));
        s += char(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
        s += char(0xe0 | (c >> 12));
        s += char(0x80 | ((c >> 6) & 0x3f));
        s += char(0x80 | (c & 0x3f));
    } else {
        s += char(0xf0 | (c >> 18));
        s += char(0x80 | ((c >> 12) & 0x3f));
        s += char(0x80 | ((c >> 6) & 0x3f));
        s += char(0x80 | (c & 0x3f));
    }
    return s;
}

struct GlyphDeleter {
    void operator()(FT_Glyph g) const { FT_Done_Glyph(g); }
};
struct LoadedGlyph {
    std::unique_ptr<FT_GlyphRec_, GlyphDeleter> glyph;
    const hb_glyph_position_t* pos = nullptr;
};

bool outline_glyph(const LoadedGlyph& g) { return g.glyph->format == FT_GLYPH_FORMAT_OUTLINE; }
const FT_Outline& outline_of(const LoadedGlyph& g) { return reinterpret_cast<FT_OutlineGlyph>(g.glyph.get())->outline; }

}  // namespace

long text_segments(double size, double fn, double fs, double fa) {
    // Calc::get_fragments_from_r, then TextModule's fraction of it (int division by 8).
    double fragments;
    if (size < 1.0 / 1024 / 1024 || std::isinf(fn) || std::isnan(fn))
        fragments = 3;
    else if (fn > 0)
        fragments = fn >= 3 ? std::trunc(fn) : 3;
    else
        fragments = std::ceil(std::fmax(std::fmin(360.0 / fa, size * 2 * M_PI / fs), 5));
    if (!(fragments <= INT_MAX)) return -1;
    const long f = long(fragments);
    return std::max(long(std::floor(double(f / 8))) + 1, 2L);
}

Status text_2d_glyphs(const TextParams& params, std::vector<Polygon2d>& glyphs, std::vector<std::string>* warnings) {
    glyphs.clear();
    if (!std::isfinite(params.size)) return fail("size is not a finite number");
    if (!std::isfinite(params.spacing)) return fail("spacing is not a finite number");
    // openscad hands HarfBuzz strlen(text.c_str()) bytes: the text ends at its first NUL.
    const std::string text = params.text.substr(0, std::strlen(params.text.c_str()));
    if (text.size() > kTextMaxBytes)
        return fail("text of " + std::to_string(text.size()) + " bytes is longer than the limit of " +
                    std::to_string(kTextMaxBytes));
    const long segments = text_segments(params.size, params.fn, params.fs, params.fa);
    if (segments < 0 || size_t(segments) > kTextMaxPoints)
        return fail("$fn/$fa/$fs give more curve segments than the limit of " + std::to_string(kTextMaxPoints));

    std::string script = params.script, direction = params.direction;
    detect_properties(text, script, direction);

    FontFace font;
    if (!font_face(params.font, font, warnings)) return Status::success();  // openscad renders nothing

    Buffer buf(hb_buffer_create());
    hb_buffer_set_direction(buf.get(), hb_direction_from_string(direction.c_str(), -1));
    hb_buffer_set_script(buf.get(), hb_script_from_string(script.c_str(), -1));
    hb_buffer_set_language(buf.get(), hb_language_from_string(params.language.c_str(), -1));
    if (font.windows_symbol) {
        // Symbol fonts (Webdings) keep their glyphs at U+F000..U+F0FF: openscad moves code points
        // below U+0100 there and leaves the others, or shapes nothing for invalid UTF-8.
        // Each code point goes in on its own, as a UTF-8 buffer of its own (so without context).
        std::vector<uint32_t> codes;
        if (decode_utf8(text, codes)) {
            for (uint32_t c : codes) {
                if (c < 0x100) c += 0xf000;
                const std::string one = encode_utf8(c);
                hb_buffer_add_utf8(buf.get(), one.c_str(), int(one.size()), 0, int(one.size()));
            }
        } else if (warnings) {
            warnings->push_back("Ignoring text with invalid UTF-8 encoding: \"" + text + "\"");
        }
    } else {
        hb_buffer_add_utf8(buf.get(), text.c_str(), int(text.size()), 0, int(text.size()));
    }
    hb_shape(font.hb_font, buf.get(), nullptr, 0);
    unsigned int count = 0;
    hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &count);
    hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf.get(), &count);

    // Glyphs are copied out of the face's slot as openscad copies them; the point bound is summed
    // as they load, so a huge text stops before its copies fill memory.
    std::vector<LoadedGlyph> loaded;
    size_t point_bound = 0;
    for (unsigned int i = 0; i < count; ++i) {
        const FT_UInt index = info[i].codepoint;
        const std::string where = " for char at index " + std::to_string(i) + " in text '" + text + "'";
        if (FT_Load_Glyph(font.face, index, FT_LOAD_DEFAULT) != 0) {
            if (warnings) warnings->push_back("Could not load glyph " + std::to_string(index) + where);
            continue;
        }
        FT_Glyph g = nullptr;
        if (FT_Get_Glyph(font.face->glyph, &g) != 0) {
            if (warnings) warnings->push_back("Could not get glyph " + std::to_string(index) + where);
            continue;
        }
        LoadedGlyph lg{std::unique_ptr<FT_GlyphRec_, GlyphDeleter>(g), &pos[i]};
        if (outline_glyph(lg)) {
            const FT_Outline& o = outline_of(lg);
            point_bound += size_t(std::max<short>(o.n_points, 0)) * size_t(segments) + 2 * size_t(std::max<short>(o.n_contours, 0));
            if (point_bound > kTextMaxPoints)
                return fail("the outlines would have more than " + std::to_string(kTextMaxPoints) +
                            " points (a shorter text or a smaller $fn)");
        }
        loaded.push_back(std::move(lg));
    }

    // FreetypeRenderer's extent: along a horizontal line the advances (times spacing) and the
    // grid-fitted boxes' tallest ascent and deepest descent; along a vertical one the widest box
    // and the advances as the "ascent".
    const bool horizontal = HB_DIRECTION_IS_HORIZONTAL(hb_buffer_get_direction(buf.get()));
    double width = 0, ascend = 0, descend = 0;
    for (const LoadedGlyph& g : loaded) {
        FT_BBox box;
        FT_Glyph_Get_CBox(g.glyph.get(), FT_GLYPH_BBOX_GRIDFIT, &box);
        if (horizontal) {
            width += g.pos->x_advance * kUnscale * params.spacing;
            ascend = std::max(ascend, std::max(0.0, box.yMax * kUnscale));
            descend = std::max(descend, std::max(0.0, -box.yMin * kUnscale));
        } else {
            width = std::max(width, (box.xMax - box.xMin) * kUnscale);
            ascend += g.pos->y_advance * kUnscale * params.spacing;
        }
    }
    double x_offset = 0, y_offset = 0;
    if (params.halign == "right")
        x_offset = -width;
    else if (params.halign == "center")
        x_offset = -width / 2.0;
    else if (params.halign != "left" && warnings)
        warnings->push_back("Unknown value for the halign parameter (use \"left\", \"right\" or \"center\"): '" +
                            params.halign + "'");
    if (params.valign == "top")
        y_offset = -ascend;
    else if (params.valign == "center")
        y_offset = descend / 2.0 - ascend / 2.0;
    else if (params.valign == "bottom")
        y_offset = descend;
    else if (params.valign != "baseline" && warnings)
        warnings->push_back(
            "Unknown value for the valign parameter (use \"baseline\", \"bottom\", \"top\" or \"center\"): '" +
            params.valign + "'");

    FT_Outline_Funcs funcs{};
    funcs.move_to = on_move;
    funcs.line_to = on_line;
    funcs.conic_to = on_conic;
    funcs.cubic_to = on_cubic;
    funcs.shift = 0;
    funcs.delta = 0;
    Drawing d;
    d.segments = static_cast<unsigned long>(segments);
    d.size = params.size;
    for (const LoadedGlyph& g : loaded) {
        d.glyph = {};
        d.offset = {x_offset + g.pos->x_offset * kUnscale, y_offset + g.pos->y_offset * kUnscale};
        // openscad decomposes whatever the glyph holds as an outline; a bitmap glyph (no outline
        // font here: fontconfig was asked for scalable outlines) has none to decompose.
        if (outline_glyph(g)) {
            FT_Outline outline = outline_of(g);
            FT_Outline_Decompose(&outline, &funcs, &d);
        }
        d.advance = d.advance + P{g.pos->x_advance * kUnscale * params.spacing, g.pos->y_advance * kUnscale * params.spacing};
        d.flush();
        if (!d.glyph.outlines.empty()) glyphs.push_back(std::move(d.glyph));
    }
    for (const Polygon2d& g : glyphs)
        for (const Outline2d& o : g.outlines)
            for (const Vec2& p : o.points)
                if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                    glyphs.clear();
                    return fail("coordinates overflow (size " + std::to_string(params.size) + ")");
                }
    return Status::success();
}

Status text_2d(const TextParams& params, Polygon2d& out, std::vector<std::string>* warnings) {
    out = {};
    std::vector<Polygon2d> glyphs;
    Status st = text_2d_glyphs(params, glyphs, warnings);
    if (!st.ok) return st;
    for (Polygon2d& g : glyphs)
        for (Outline2d& o : g.outlines) out.outlines.push_back(std::move(o));
    return Status::success();
}

}  // namespace csgray::geometry
