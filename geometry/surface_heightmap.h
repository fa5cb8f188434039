// OpenSCAD 2021.01's surface(file, center, invert, convexity) (src/surface.cc): a height map read
// from a .dat text file or a PNG image, turned into a closed solid: every grid point at its
// height, every cell split into 4 triangles around its centre at the mean of its 4 corners, walls
// down to a flat base at min(0, lowest height - 1). Same vertices as OpenSCAD's PolySet; its walls
// are OpenSCAD's quads split in two, and its base (one polygon in OpenSCAD, tessellated later by
// its exporter) is triangulated here over the same boundary points.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::geometry {

// Heights by grid position: line i is y = i, column j is x = j (before centering).
struct Heightmap {
    int lines = 0, columns = 0;
    std::vector<double> z;  // lines * columns, line-major
    // The base's height. Unset: min(0, lowest z - 1). The .dat parser sets it from the values the
    // file gave, leaving out the cells a short line lacks: OpenSCAD computes it before it fills
    // those with 0, so with only heights >= 1 such a cell touches the base.
    std::optional<double> base;
    double at(int line, int column) const { return z[size_t(line) * columns + column]; }
};

struct SurfaceOptions {
    bool center = false;  // x and y centred on the origin
    bool invert = false;  // PNG only, as in OpenSCAD: .dat heights are never inverted
    Limits limits;        // file size, and the triangles checked before any grid is allocated
};

// .dat text: one line of the grid per text line, numbers split at spaces and tabs; blank lines and
// lines starting with '#' (after trimming) are skipped. Short lines leave their missing cells at 0,
// as OpenSCAD's map does. A token that is not a number ends the data there, as in OpenSCAD (with
// a warning naming `display_name`:line unless it is on the last line); a non-finite number is an
// error.
Status parse_heightmap_dat(std::string_view text, const std::string& display_name, Heightmap& out,
                           Diagnostics* diagnostics = nullptr, const Limits& limits = {});

// PNG: any colour type and depth, decoded to 8-bit RGB like lodepng (16-bit samples keep their
// high byte, grey repeats in R, G and B, no gamma): luminance L = 0.2126 R + 0.7152 G + 0.0722 B,
// height 100/255 * L, or 100/255 * (1 - L) inverted (OpenSCAD's formula, which inverts the 0..255
// value, so inverted heights are negative). The image's top row is the grid's last line.
Status parse_heightmap_png(std::string_view bytes, const std::string& display_name, bool invert, Heightmap& out,
                           const Limits& limits = {});

// The solid of a height map; empty (and success) when it has fewer than 2 lines or 2 columns,
// where OpenSCAD's is only walls of no volume.
Status surface_mesh(const Heightmap& map, bool center, TriangleMesh& out, const Limits& limits = {},
                    const SourceLocation& where = {});

// surface(): a PNG when the file starts with PNG's signature, else .dat text, as OpenSCAD decides.
// A file that cannot be read is an error (OpenSCAD warns and makes nothing).
Status read_surface_file(const std::string& path, const SurfaceOptions& options, TriangleMesh& out,
                         Diagnostics* diagnostics = nullptr);

}  // namespace csgray::geometry
