#include "core/read_file.h"
#include "geometry/surface_heightmap.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace csgray::geometry {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

// A whole token as a double, as boost::lexical_cast<double> takes it (decimal, optional sign and
// exponent, inf/nan words); strtod's hexadecimal forms are refused.
bool parse_number(std::string_view token, double& value) {
    if (token.empty() || token.size() > 512) return false;
    for (char c : token)
        if (c == 'x' || c == 'X' || c == 'p' || c == 'P') return false;
    std::string s(token);
    char* end = nullptr;
    errno = 0;
    value = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size();
}

// Triangles of the solid for a lines x columns grid: 4 per cell, 2 per wall quad, and the base.
uint64_t surface_triangles(uint64_t lines, uint64_t columns) {
    if (lines < 2 || columns < 2) return 0;
    const uint64_t ring = 2 * (lines - 1) + 2 * (columns - 1);
    return 4 * (lines - 1) * (columns - 1) + 2 * ring + (ring - 2);
}

Status check_grid(uint64_t lines, uint64_t columns, const Limits& limits, const SourceLocation& where) {
    // Cells are counted before the multiplication can overflow.
    if (lines > (uint64_t(1) << 31) || columns > (uint64_t(1) << 31))
        return Status::error(where, "height map of " + std::to_string(lines) + " x " + std::to_string(columns) + " is too large");
    return check_mesh_triangles(limits, surface_triangles(lines, columns), where);
}

struct PngSource {
    std::string_view bytes;
    size_t pos = 0;
};

void read_from_memory(png_structp png, png_bytep data, png_size_t length) {
    auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
    if (src->bytes.size() - src->pos < length) png_error(png, "truncated PNG data");
    std::memcpy(data, src->bytes.data() + src->pos, length);
    src->pos += length;
}

void png_silent_warning(png_structp, png_const_charp) {}
void png_keep_error(png_structp png, png_const_charp message) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    if (text) *text = message;
    png_longjmp(png, 1);
}

// libpng's classic reader (its longjmp lands here, where only plain values and pointers given
// by the caller live): every pixel as 8-bit RGBA into *pixels.
bool decode_rgba8(PngSource* src, const Limits* limits, const SourceLocation* where, std::string* error,
                  std::vector<uint8_t>* pixels, std::vector<png_bytep>* rows, uint32_t* width, uint32_t* height,
                  Status* limit_status) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, png_keep_error, png_silent_warning);
    if (!png) {
        *error = "cannot start the PNG decoder";
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        *error = "cannot start the PNG decoder";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_set_read_fn(png, src, read_from_memory);
    png_read_info(png, info);
    *width = png_get_image_width(png, info);
    *height = png_get_image_height(png, info);
    *limit_status = check_grid(*height, *width, *limits, *where);
    if (!limit_status->ok) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    // lodepng's RGBA8: palettes and low depths expanded, 16 bits cut to their high byte,
    // grey copied to R, G and B, an opaque alpha added where there is none; no gamma.
    const int color = png_get_color_type(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != size_t(*width) * 4) png_error(png, "unexpected PNG row layout");
    pixels->resize(size_t(*width) * *height * 4);
    rows->resize(*height);
    for (uint32_t y = 0; y < *height; ++y) (*rows)[y] = pixels->data() + size_t(y) * *width * 4;
    png_read_image(png, rows->data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

}  // namespace

Status parse_heightmap_dat(std::string_view text, const std::string& display_name, Heightmap& out,
                           Diagnostics* diagnostics, const Limits& limits) {
    out = {};
    std::vector<std::vector<double>> rows;
    size_t columns = 0, pos = 0;
    int line_number = 0;
    while (pos < text.size()) {
        size_t eol = text.find('\n', pos);
        // OpenSCAD's stream is at its end only after a last line with no newline.
        const bool last = eol == std::string_view::npos;
        std::string_view line = text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
        pos = eol == std::string_view::npos ? text.size() : eol + 1;
        ++line_number;
        while (!line.empty() && is_space(line.front())) line.remove_prefix(1);
        while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
        if (line.empty() || line[0] == '#') continue;

        std::vector<double> row;
        bool stop = false;
        size_t t = 0;
        while (t < line.size()) {
            while (t < line.size() && (line[t] == ' ' || line[t] == '\t')) ++t;
            if (t >= line.size()) break;
            size_t e = t;
            while (e < line.size() && line[e] != ' ' && line[e] != '\t') ++e;
            const std::string_view token = line.substr(t, e - t);
            t = e;
            double v = 0;
            if (!parse_number(token, v)) {
                // OpenSCAD keeps the values before the bad one and reads no further.
                if (!last && diagnostics)
                    diagnostics->push_back(Diagnostic::warning(
                        {display_name, line_number, 0, {}},
                        "illegal value '" + std::string(token.substr(0, 40)) + "' in height map; the rest of the file is ignored"));
                stop = true;
                break;
            }
            if (!std::isfinite(v))
                return Status::error({display_name, line_number, 0, {}}, "non-finite height '" + std::string(token) + "'");
            row.push_back(v);
        }
        if (!row.empty()) {
            columns = std::max(columns, row.size());
            rows.push_back(std::move(row));
        }
        if (stop) break;
    }
    // The grid is as long as the longest line: checked before it is allocated.
    if (Status st = check_grid(rows.size(), columns, limits, {display_name, 0, 0, {}}); !st.ok) return st;
    out.lines = int(rows.size());
    out.columns = int(columns);
    out.z.assign(rows.size() * columns, 0.0);  // missing cells read as 0, as from OpenSCAD's map
    double base = 0;
    for (const auto& row : rows)
        for (double v : row) base = std::min(v - 1, base);
    out.base = base;
    for (size_t i = 0; i < rows.size(); ++i) std::copy(rows[i].begin(), rows[i].end(), out.z.begin() + i * columns);
    return Status::success();
}

Status parse_heightmap_png(std::string_view bytes, const std::string& display_name, bool invert, Heightmap& out,
                           const Limits& limits) {
    out = {};
    const SourceLocation where{display_name, 0, 0, {}};
    PngSource src{bytes, 0};
    std::string error;
    std::vector<uint8_t> pixels;
    std::vector<png_bytep> rows;
    uint32_t width = 0, height = 0;
    Status limit_status;
    if (!decode_rgba8(&src, &limits, &where, &error, &pixels, &rows, &width, &height, &limit_status)) {
        if (!limit_status.ok) return limit_status;
        return Status::error(where, "cannot read PNG image: " + (error.empty() ? std::string("damaged data") : error));
    }
    out.lines = int(height);
    out.columns = int(width);
    out.z.assign(size_t(width) * height, 0.0);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const uint8_t* p = pixels.data() + (size_t(y) * width + x) * 4;
            const double pixel = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            const double z = 100.0 / 255 * (invert ? 1 - pixel : pixel);
            out.z[size_t(height - 1 - y) * width + x] = z;
        }
    return Status::success();
}

Status surface_mesh(const Heightmap& map, bool center, TriangleMesh& out, const Limits& limits,
                    const SourceLocation& where) {
    out = {};
    const int L = map.lines, C = map.columns;
    if (L < 0 || C < 0 || map.z.size() != size_t(L) * size_t(C))
        return Status::error(where, "height map size does not match its values");
    if (L < 2 || C < 2) return Status::success();
    if (Status st = check_grid(uint64_t(L), uint64_t(C), limits, where); !st.ok) return st;

    double min_val = 0;
    if (map.base) min_val = *map.base;
    else
        for (double v : map.z) min_val = std::min(v - 1, min_val);
    const double ox = center ? -(C - 1) / 2.0 : 0;
    const double oy = center ? -(L - 1) / 2.0 : 0;

    // Vertices: the grid (line-major), the cell centres, then the base ring.
    auto grid = [&](int i, int j) { return uint32_t(size_t(i) * C + j); };
    out.vertices.reserve(size_t(L) * C + size_t(L - 1) * (C - 1) + 2 * size_t(L + C));
    for (int i = 0; i < L; ++i)
        for (int j = 0; j < C; ++j) out.vertices.push_back({ox + j, oy + i, map.at(i, j)});
    const uint32_t centres = uint32_t(out.vertices.size());
    for (int i = 1; i < L; ++i)
        for (int j = 1; j < C; ++j) {
            const double vx = (map.at(i - 1, j - 1) + map.at(i - 1, j) + map.at(i, j - 1) + map.at(i, j)) / 4;
            out.vertices.push_back({ox + j - 0.5, oy + i - 0.5, vx});
        }
    // Base vertices only on the boundary, where OpenSCAD's walls and base polygon have them.
    std::vector<uint32_t> base(size_t(L) * C, kNoIndex);
    auto base_at = [&](int i, int j) {
        uint32_t& b = base[size_t(i) * C + j];
        if (b == kNoIndex) {
            b = uint32_t(out.vertices.size());
            out.vertices.push_back({ox + j, oy + i, min_val});
        }
        return b;
    };
    auto tri = [&](uint32_t a, uint32_t b, uint32_t c) { out.triangles.push_back({a, b, c}); };
    // OpenSCAD's quad a b c d (in its order) as two triangles.
    auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) { tri(a, b, c), tri(a, c, d); };

    out.triangles.reserve(surface_triangles(uint64_t(L), uint64_t(C)));
    for (int i = 1; i < L; ++i)
        for (int j = 1; j < C; ++j) {
            const uint32_t v1 = grid(i - 1, j - 1), v2 = grid(i - 1, j), v3 = grid(i, j - 1), v4 = grid(i, j);
            const uint32_t vx = centres + uint32_t(size_t(i - 1) * (C - 1) + (j - 1));
            tri(v1, v2, vx), tri(v2, v4, vx), tri(v4, v3, vx), tri(v3, v1, vx);
        }
    // Walls, in OpenSCAD's winding (its insert_vertex builds a polygon backwards).
    for (int i = 1; i < L; ++i) {
        quad(base_at(i - 1, 0), grid(i - 1, 0), grid(i, 0), base_at(i, 0));
        quad(base_at(i, C - 1), grid(i, C - 1), grid(i - 1, C - 1), base_at(i - 1, C - 1));
    }
    for (int j = 1; j < C; ++j) {
        quad(base_at(0, j), grid(0, j), grid(0, j - 1), base_at(0, j - 1));
        quad(base_at(L - 1, j - 1), grid(L - 1, j - 1), grid(L - 1, j), base_at(L - 1, j));
    }
    // The base: the rectangle's ring split along its diagonal (0,0)-(C-1,L-1) into two triangles
    // with points on two sides each, each zipped from its corner. No three corners of a zipped
    // triangle are collinear (each takes points from both sides past the corner), so none has
    // zero area; every triangle faces down.
    auto down = [&](uint32_t a, uint32_t b, uint32_t c) {
        const Vec3 pa = out.vertices[a], pb = out.vertices[b], pc = out.vertices[c];
        if (cross(pb - pa, pc - pa).z < 0) tri(a, b, c);
        else tri(a, c, b);
    };
    auto zip = [&](const std::vector<uint32_t>& p, const std::vector<uint32_t>& q) {
        // p and q start at the same corner and end at the diagonal's two ends.
        down(p[0], p[1], q[1]);
        size_t a = 1, b = 1;
        const size_t pn = p.size() - 1, qn = q.size() - 1;
        while (a < pn || b < qn) {
            const bool advance_p = b == qn || (a < pn && a * qn <= b * pn);
            if (advance_p) down(p[a], q[b], p[a + 1]), ++a;
            else down(p[a], q[b], q[b + 1]), ++b;
        }
    };
    std::vector<uint32_t> p, q;
    for (int j = C - 1; j >= 0; --j) p.push_back(base_at(0, j));  // bottom side, from (C-1, 0)
    for (int i = 0; i < L; ++i) q.push_back(base_at(i, C - 1));   // right side, up from it
    zip(p, q);
    p.clear(), q.clear();
    for (int j = 0; j < C; ++j) p.push_back(base_at(L - 1, j));   // top side, from (0, L-1)
    for (int i = L - 1; i >= 0; --i) q.push_back(base_at(i, 0));  // left side, down from it
    zip(p, q);
    return Status::success();
}

Status read_surface_file(const std::string& path, const SurfaceOptions& options, TriangleMesh& out,
                         Diagnostics* diagnostics) {
    out = {};
    std::string data;
    if (Status st = read_file_within(options.limits, path, data, "height map"); !st.ok) return st;
    static const unsigned char kSignature[8] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a};
    Heightmap map;
    Status st = data.size() >= 8 && std::memcmp(data.data(), kSignature, 8) == 0
                    ? parse_heightmap_png(data, path, options.invert, map, options.limits)
                    : parse_heightmap_dat(data, path, map, diagnostics, options.limits);
    if (!st.ok) return st;
    return surface_mesh(map, options.center, out, options.limits, SourceLocation{path, 0, 0, {}});
}

}  // namespace csgray::geometry
