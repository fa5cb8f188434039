#include "geometry/dxf_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <unordered_map>
#include <vector>

#include "core/read_file.h"
#include "geometry/openscad_facets.h"
#include "geometry/shapes_2d.h"
#include "geometry/strict_number.h"

namespace csgray::geometry {

namespace {

constexpr double kGrid = 0.0009765625;  // OpenSCAD's GRID_COARSE, 2^-10
// Grid indices must fit int64 with room for the neighbour search.
constexpr double kMaxGridIndex = 4611686018427387904.0;  // 2^62

struct Key {
    int64_t x = 0, y = 0;
    bool operator==(const Key& o) const { return x == o.x && y == o.y; }
};
struct KeyHash {
    size_t operator()(const Key& k) const { return std::hash<int64_t>()(k.x) * 1000003u ^ std::hash<int64_t>()(k.y); }
};

struct Point {
    Vec2 at;
    Key key;
};
struct Line {
    int a = -1, b = -1;  // indices into points
    bool disabled = false;
    int end(int j) const { return j == 0 ? a : b; }
};

// std::getline over the text, with the stream's eof as OpenSCAD's loop tests it: set once a read
// reaches the end of the text (an unterminated last line, or nothing left).
class LineSource {
public:
    explicit LineSource(std::string_view text) : text_(text) {}
    bool eof() const { return eof_; }
    int line() const { return line_; }  // the line last read, 1-based
    std::string_view next() {
        ++line_;
        if (pos_ >= text_.size()) {
            eof_ = true;
            return {};
        }
        const size_t nl = text_.find('\n', pos_);
        std::string_view out = text_.substr(pos_, nl == std::string_view::npos ? std::string_view::npos : nl - pos_);
        if (nl == std::string_view::npos) {
            pos_ = text_.size();
            eof_ = true;
        } else {
            pos_ = nl + 1;
        }
        return trim(out);
    }

private:
    static std::string_view trim(std::string_view s) {
        auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
        while (!s.empty() && space(s.front())) s.remove_prefix(1);
        while (!s.empty() && space(s.back())) s.remove_suffix(1);
        return s;
    }
    std::string_view text_;
    size_t pos_ = 0;
    int line_ = 0;
    bool eof_ = false;
};

bool parse_int(std::string_view s, int& out) { return parse_strict(s, out); }
bool parse_double(std::string_view s, double& out) { return parse_strict(s, out); }

class Reader {
public:
    Reader(const std::string& file, const DxfOptions& o, Diagnostics* warnings)
        : file_(file), o_(o), warnings_(warnings) {}

    Status read(std::string_view text, Polygon2d& out) {
        LineSource src(text);
        while (!src.eof()) {
            const std::string_view id_str = src.next();
            const int id_line = src.line();
            const std::string_view data = src.next();
            int id = 0;
            if (!parse_int(id_str, id)) {
                if (!src.eof()) warn(id_line, "illegal group code '" + std::string(id_str) + "'; the rest of the file is "
                                              "not read, as in OpenSCAD 2021.01");
                break;
            }
            if (Status st = group(id, data, id_line + 1); !st.ok) return st;
        }
        for (const auto& [name, seen] : unsupported_)
            warn(seen.first_line, "unsupported DXF entity '" + name + "' (" + std::to_string(seen.count) +
                                      (o_.layer.empty() ? "" : " in layer '" + o_.layer + "'") +
                                      "), skipped as OpenSCAD 2021.01 skips it");
        return make_outlines(out);
    }

private:
    const std::string& file_;
    const DxfOptions& o_;
    Diagnostics* warnings_;

    // The entity being read, as OpenSCAD's variables hold it (one set for every kind).
    std::string mode_, layer_, iddata_;
    int entity_line_ = 0;
    int flags_ = 0;  // group 70
    std::vector<double> xs_, ys_;
    double radius_ = 0, arc_start_ = 0, arc_stop_ = 0, ellipse_start_ = 0, ellipse_stop_ = 0;
    bool in_entities_ = false, in_blocks_ = false;
    std::string current_block_;

    struct Unsupported {
        int count = 0, first_line = 0;
    };
    std::map<std::string, Unsupported> unsupported_;

    std::vector<Point> points_;
    std::vector<Line> lines_;
    std::unordered_map<std::string, std::vector<Line>> blocks_;
    // One grid cell: the line indices listed in it, in listing order (the order OpenSCAD's
    // joining scans them in), and what the joining keeps to stay near linear: how many listings
    // are of enabled lines, where the listings still worth scanning start, and whether a block
    // listed lines here (then one index can be listed any number of times, else at most twice).
    struct Cell {
        std::vector<int> lines;
        int enabled = 0;
        size_t first = 0;
        bool blocks = false;
    };
    std::unordered_map<Key, Cell, KeyHash> grid_;
    std::vector<std::vector<Key>> cells_of_;  // line index -> the cells that list it

    void warn(int line, std::string message) {
        if (warnings_) warnings_->push_back(Diagnostic::warning({file_, line, 0, {}}, std::move(message)));
    }
    SourceLocation at(int line) const { return {file_, line, 0, {}}; }

    // Grid2d::align: the point's own cell when occupied, else the nearest occupied neighbour
    // (first by Manhattan distance, then in scan order), else its own, which becomes occupied.
    Key align(double& x, double& y) {
        Key k{int64_t(std::round(x / kGrid)), int64_t(std::round(y / kGrid))};
        if (!grid_.count(k)) {
            int dist = 10;
            Key best = k;
            for (int64_t jx = k.x - 1; jx <= k.x + 1; ++jx)
                for (int64_t jy = k.y - 1; jy <= k.y + 1; ++jy) {
                    if (!grid_.count({jx, jy})) continue;
                    const int d = int(std::llabs(k.x - jx) + std::llabs(k.y - jy));
                    if (d < dist) dist = d, best = {jx, jy};
                }
            k = best;
        }
        grid_[k];
        x = double(k.x) * kGrid, y = double(k.y) * kGrid;
        return k;
    }
    int add_point(double x, double y, Key k) {
        points_.push_back({{x, y}, k});
        return int(points_.size()) - 1;
    }
    void list_in_cell(Key k, int index) {
        Cell& cell = grid_[k];
        cell.lines.push_back(index);
        if (in_blocks_) cell.blocks = true;
        if (size_t(index) >= cells_of_.size()) cells_of_.resize(size_t(index) + 1);
        cells_of_[size_t(index)].push_back(k);
    }

    // OpenSCAD's ADD_LINE. Like it, a block's lines are listed in the grid under the index the
    // next entity line will get (its quirk; they can keep a real line's end from counting as open).
    Status add_line(double x1, double y1, double x2, double y2) {
        if (!in_entities_ && !in_blocks_) return Status::success();
        if (in_entities_ && !(o_.layer.empty() || o_.layer == layer_)) return Status::success();
        for (double v : {x1, y1, x2, y2})
            if (!std::isfinite(v) || std::fabs(v / kGrid) >= kMaxGridIndex)
                return Status::error(at(entity_line_), mode_ + " has a point beyond the coordinate range (" + std::to_string(v) + ")");
        if (Status lim = check_mesh_triangles(o_.limits, points_.size() / 2 + 1, at(entity_line_)); !lim.ok) return lim;
        const Key k1 = align(x1, y1), k2 = align(x2, y2);
        const int index = int(lines_.size());
        list_in_cell(k1, index);
        list_in_cell(k2, index);
        if (in_entities_) {
            Line l;
            l.a = add_point(x1, y1, k1);
            l.b = add_point(x2, y2, k2);
            lines_.push_back(l);
        }
        if (in_blocks_ && !current_block_.empty()) {
            Line l;
            l.a = add_point(x1, y1, k1);
            l.b = add_point(x2, y2, k2);
            blocks_[current_block_].push_back(l);
        }
        return Status::success();
    }

    // Fragments of one circle, checked against the limit before any is made.
    // A part `sweep / full` of a circle gets ceil(n * sweep / full) of them, in that order of
    // operations (a different rounding could change the count); a NaN sweep none.
    Status fragments(double r, double sweep, double full, int& n) {
        n = openscad_fragments(r, o_.fn, o_.fs, o_.fa);
        const double count = std::ceil(n * sweep / full);
        if (std::isnan(count) || count <= 0) {
            n = 0;
            return Status::success();
        }
        if (!(count <= double(o_.limits.mesh_triangles)))
            return Status::error(at(entity_line_), mode_ + " would make more segments than the limit");
        n = int(count);
        return Status::success();
    }

    // The entity just ended (a group 0 arrived). `complete` false: it lacked values (OpenSCAD's
    // std::out_of_range), which keeps every variable for the next entity to run on.
    Status finish_entity(bool& complete) {
        complete = true;
        const size_t nx = xs_.size(), ny = ys_.size();
        auto have = [&](size_t i) { return i < nx && i < ny; };
        if (mode_ == "SECTION") {
            in_entities_ = iddata_ == "ENTITIES";
            in_blocks_ = iddata_ == "BLOCKS";
        } else if (mode_ == "LINE") {
            if (!have(1)) return complete = false, Status::success();
            return add_line(xs_[0], ys_[0], xs_[1], ys_[1]);
        } else if (mode_ == "LWPOLYLINE") {
            const size_t n = std::max(nx, ny);
            for (size_t i = 1; i < n; ++i) {
                if (!have(i)) return complete = false, Status::success();
                if (Status st = add_line(xs_[i - 1], ys_[i - 1], xs_[i % n], ys_[i % n]); !st.ok) return st;
            }
            if (flags_ & 1) {
                if (n == 0 || !have(n - 1)) return complete = false, Status::success();
                return add_line(xs_[n - 1], ys_[n - 1], xs_[0], ys_[0]);
            }
        } else if (mode_ == "CIRCLE") {
            if (!have(0)) return complete = false, Status::success();
            int n = 0;
            if (Status st = fragments(radius_, 1, 1, n); !st.ok) return st;
            const double cx = xs_[0], cy = ys_[0], r = radius_;
            for (int i = 0; i < n; ++i) {
                const double a1 = (360.0 * i) / n, a2 = (360.0 * (i + 1)) / n;
                if (Status st = add_line(openscad_cos_degrees(a1) * r + cx, openscad_sin_degrees(a1) * r + cy,
                                         openscad_cos_degrees(a2) * r + cx, openscad_sin_degrees(a2) * r + cy);
                    !st.ok)
                    return st;
            }
        } else if (mode_ == "ARC") {
            if (!have(0)) return complete = false, Status::success();
            if (Status st = unwrap(arc_start_, arc_stop_, 360.0); !st.ok) return st;
            const double angle = arc_stop_ - arc_start_;
            int n = 0;
            if (Status st = fragments(radius_, angle, 360.0, n); !st.ok) return st;
            const double cx = xs_[0], cy = ys_[0], r = radius_;
            for (int i = 0; i < n; ++i) {
                const double a1 = arc_start_ + angle * i / n, a2 = arc_start_ + angle * (i + 1) / n;
                if (Status st = add_line(openscad_cos_degrees(a1) * r + cx, openscad_sin_degrees(a1) * r + cy,
                                         openscad_cos_degrees(a2) * r + cx, openscad_sin_degrees(a2) * r + cy);
                    !st.ok)
                    return st;
            }
        } else if (mode_ == "ELLIPSE") {
            if (Status st = unwrap(ellipse_start_, ellipse_stop_, 2 * M_PI); !st.ok) return st;
            if (!have(1)) return complete = false, Status::success();
            return ellipse();
        } else if (mode_ == "INSERT") {
            // A copy: the block may be the one being defined (an INSERT inside its own BLOCK).
            const std::vector<Line> block = blocks_[iddata_];
            const double a = arc_start_, sx = ellipse_start_, sy = ellipse_stop_, s = o_.scale;
            for (const Line& l : block) {
                if (!have(0)) return complete = false, Status::success();
                const Vec2 p = points_[size_t(l.a)].at, q = points_[size_t(l.b)].at;
                const double lx1 = p.x * sx, ly1 = p.y * sy, lx2 = q.x * sx, ly2 = q.y * sy;
                const double c = openscad_cos_degrees(a), sn = openscad_sin_degrees(a);
                if (Status st = add_line((c * lx1 - sn * ly1) * s + xs_[0], (sn * lx1 + c * ly1) * s + ys_[0],
                                         (c * lx2 - sn * ly2) * s + xs_[0], (sn * lx2 + c * ly2) * s + ys_[0]);
                    !st.ok)
                    return st;
            }
        } else if (mode_ == "DIMENSION" && (o_.layer.empty() || o_.layer == layer_)) {
            // Only dxf_dim() reads dimensions, and openscad evaluated those when it exported.
        } else if (mode_ == "BLOCK") {
            current_block_ = iddata_;
        } else if (mode_ == "ENDBLK") {
            current_block_.clear();
        } else if (mode_ == "ENDSEC") {
        } else if (in_blocks_ || (in_entities_ && (o_.layer.empty() || o_.layer == layer_))) {
            Unsupported& u = unsupported_[mode_];
            if (u.count++ == 0) u.first_line = entity_line_;
        }
        return Status::success();
    }

    // OpenSCAD's `while (start > stop) stop += period`, step by step for the same rounding, but
    // bounded: a sweep of a million turns is refused rather than looped over, and so are angles
    // so large that adding a period leaves them unchanged (the loop would never end).
    Status unwrap(double start, double& stop, double period) {
        if (!std::isfinite(start) || !std::isfinite(stop))
            return Status::error(at(entity_line_), mode_ + " has a non-finite angle");
        if (start > stop && !(start - stop <= period * 1e6))
            return Status::error(at(entity_line_), mode_ + " has a start angle beyond reach of its end angle");
        while (start > stop) {
            const double next = stop + period;
            if (!(next > stop))
                return Status::error(at(entity_line_), mode_ + " has angles too large to unwrap (" +
                                                           std::to_string(stop) + ")");
            stop = next;
        }
        return Status::success();
    }

    Status ellipse() {
        const double cx = xs_[0], cy = ys_[0], ex = xs_[1], ey = ys_[1];
        const double r_major = std::sqrt(ex * ex + ey * ey);
        // OpenSCAD divides by it and makes NaN points.
        if (!(r_major > 0.0) || !std::isfinite(r_major))
            return Status::error(at(entity_line_), "ELLIPSE has a zero or non-finite major axis");
        double cosval = std::clamp(ex / r_major, -1.0, 1.0);
        double rot = std::acos(cosval);
        if (ey < 0.0) rot = 2 * M_PI - rot;
        const double r_minor = r_major * radius_;  // group 40 is the axis ratio here
        const double sweep = ellipse_stop_ - ellipse_start_;
        int n = 0;
        if (Status st = fragments(r_major, sweep, 2 * M_PI, n); !st.ok) return st;
        double px = 0, py = 0;
        for (int i = 0; i <= n; ++i) {
            const double a = ellipse_start_ + sweep * i / n;
            const double x = std::cos(a) * r_major, y = std::sin(a) * r_minor;
            const double rx = std::cos(rot) * x - std::sin(rot) * y + cx, ry = std::sin(rot) * x + std::cos(rot) * y + cy;
            if (i > 0)
                if (Status st = add_line(px, py, rx, ry); !st.ok) return st;
            px = rx, py = ry;
        }
        return Status::success();
    }

    void start_entity(std::string_view name, int line) {
        mode_ = std::string(name);
        entity_line_ = line;
        layer_.clear();
        iddata_.clear();
        flags_ = 0;
        xs_.clear();
        ys_.clear();
        radius_ = arc_start_ = arc_stop_ = 0;
        ellipse_start_ = ellipse_stop_ = mode_ == "INSERT" ? 1.0 : 0.0;  // an INSERT's scales
    }

    // One group: code `id`, value `data` on `line`.
    Status group(int id, std::string_view data, int line) {
        const bool coordinate = (id >= 10 && id <= 16) || (id >= 20 && id <= 26);
        const bool real = coordinate || id == 40 || id == 41 || id == 42 || id == 50 || id == 51;
        double v = 0;
        if (real && (!parse_double(data, v) || (coordinate && !std::isfinite(v)))) {
            warn(line, "illegal value '" + std::string(data) + "', skipped as OpenSCAD 2021.01 skips it");
            return Status::success();
        }
        switch (id) {
        case 0: {
            bool complete = true;
            if (Status st = finish_entity(complete); !st.ok) return st;
            if (!complete) {
                warn(entity_line_, "not enough values for " + mode_ +
                                       "; it adds nothing and its values run on into the next entity, as in OpenSCAD 2021.01");
                return Status::success();
            }
            start_entity(data, line);
            break;
        }
        case 2: iddata_ = std::string(data); break;
        case 8: layer_ = std::string(data); break;
        case 10:
        case 11: xs_.push_back(in_blocks_ ? v : (v - o_.origin_x) * o_.scale); break;
        case 20:
        case 21: ys_.push_back(in_blocks_ ? v : (v - o_.origin_y) * o_.scale); break;
        case 40: radius_ = in_blocks_ ? v : v * o_.scale; break;
        case 41: ellipse_start_ = v; break;
        case 42: ellipse_stop_ = v; break;
        case 50: arc_start_ = v; break;
        case 51: arc_stop_ = v; break;
        case 70:
            if (!parse_int(data, flags_))
                warn(line, "illegal value '" + std::string(data) + "', skipped as OpenSCAD 2021.01 skips it");
            break;
        default: break;
        }
        return Status::success();
    }

    // A listing that can never again count or be walked to: a disabled line, or a block's
    // listing under an index no entity line got.
    bool dead(int k) const { return size_t(k) >= lines_.size() || lines_[size_t(k)].disabled; }

    // A line's end `j` is open when no other enabled line is listed in its cell: the cell's
    // enabled listings less the line's own there.
    bool open_end(int index, int j) const {
        const auto it = grid_.find(points_[size_t(lines_[size_t(index)].end(j))].key);
        if (it == grid_.end()) return true;
        int own = 0;
        for (const Key& c : cells_of_[size_t(index)]) own += c == it->first;
        return it->second.enabled - own == 0;
    }

    void disable(int k) {
        lines_[size_t(k)].disabled = true;
        for (const Key& c : cells_of_[size_t(k)]) --grid_[c].enabled;
    }

    // From line `current`, entered at its end `point`: every line reached end to end, each
    // disabled as it is walked; `on_disable` hears of each.
    template <class OnDisable>
    std::vector<int> walk(int current, int point, OnDisable on_disable) {
        std::vector<int> indices{lines_[size_t(current)].end(point)};
        while (true) {
            const int far = lines_[size_t(current)].end(1 - point);
            indices.push_back(far);
            disable(current);
            on_disable(current);
            const Key ref = points_[size_t(far)].key;
            bool found = false;
            const auto it = grid_.find(ref);
            if (it != grid_.end()) {
                Cell& cell = it->second;
                while (cell.first < cell.lines.size() && dead(cell.lines[cell.first])) ++cell.first;
                for (size_t i = cell.first; i < cell.lines.size() && !found; ++i) {
                    const int k = cell.lines[i];
                    if (dead(k)) continue;
                    for (int e = 0; e < 2 && !found; ++e)
                        if (points_[size_t(lines_[size_t(k)].end(e))].key == ref) current = k, point = e, found = true;
                }
            }
            if (!found) return indices;
        }
    }

    struct Path {
        std::vector<int> indices;
        bool closed = false;
    };

    Status make_outlines(Polygon2d& out) {
        std::vector<Path> paths;
        // Open chains, each from the first enabled line (by index) with an open end. Only a line
        // sharing a cell with a disabled one can become open, so candidates are queued then.
        // Each line is queued at most once at a time, and only when a disable may have opened it:
        // without blocks a line is listed at most twice in a cell, so a cell with more than two
        // enabled listings opens none of its lines.
        std::priority_queue<int, std::vector<int>, std::greater<int>> candidates;
        std::vector<char> queued(lines_.size(), 0);
        auto enqueue = [&](int k) {
            if (queued[size_t(k)]) return;
            queued[size_t(k)] = 1;
            candidates.push(k);
        };
        for (auto& [key, cell] : grid_)
            for (int k : cell.lines) cell.enabled += !dead(k);
        for (int i = 0; i < int(lines_.size()); ++i)
            if (open_end(i, 0) || open_end(i, 1)) enqueue(i);
        auto requeue = [&](int disabled) {
            for (const Key& c : cells_of_[size_t(disabled)]) {
                Cell& cell = grid_[c];
                if (cell.enabled > 2 && !cell.blocks) continue;
                // Few enabled listings left: drop the dead ones (order kept) so scans stay short.
                cell.lines.erase(std::remove_if(cell.lines.begin(), cell.lines.end(), [&](int k) { return dead(k); }),
                                 cell.lines.end());
                cell.first = 0;
                for (int k : cell.lines) enqueue(k);
            }
        };
        while (!candidates.empty()) {
            const int i = candidates.top();
            candidates.pop();
            queued[size_t(i)] = 0;
            if (lines_[size_t(i)].disabled) continue;
            const int j = open_end(i, 0) ? 0 : open_end(i, 1) ? 1 : -1;
            if (j < 0) continue;
            paths.push_back({walk(i, j, requeue), false});
        }
        // Closed loops, each from the first enabled line.
        for (int i = 0; i < int(lines_.size()); ++i)
            if (!lines_[size_t(i)].disabled) paths.push_back({walk(i, 0, [](int) {}), true});
        fix_directions(paths);
        out = Polygon2d{};
        for (const Path& p : paths) {
            Outline2d o;
            const size_t n = p.indices.size(), end = p.closed ? n : n + 1;
            for (size_t j = 1; j < end; ++j) o.points.push_back(points_[size_t(p.indices[n - j])].at);
            out.outlines.push_back(std::move(o));
        }
        return Status::success();
    }

    // DxfData::fixup_path_direction: from the first closed path until the first open one (open
    // paths come first, so any open path stops it at once), a path is reversed when at its
    // leftmost point atan2 of the way back (x, y swapped, as OpenSCAD writes it) is below that of
    // the way on.
    void fix_directions(std::vector<Path>& paths) const {
        for (Path& p : paths) {
            if (!p.closed) break;
            const std::vector<int>& ix = p.indices;
            const size_t n = ix.size();
            if (n < 2) continue;
            size_t b = 0;
            for (size_t j = 1; j < n; ++j)
                if (points_[size_t(ix[j])].at.x < points_[size_t(ix[b])].at.x) b = j;
            const size_t a = b == 0 ? n - 2 : b - 1, c = b == n - 1 ? 1 : b + 1;
            const Vec2 pb = points_[size_t(ix[b])].at, pa = points_[size_t(ix[a])].at, pc = points_[size_t(ix[c])].at;
            if (std::atan2(pa.x - pb.x, pa.y - pb.y) < std::atan2(pc.x - pb.x, pc.y - pb.y))
                std::reverse(p.indices.begin(), p.indices.end());
        }
    }
};

}  // namespace

Status parse_dxf(std::string_view text, const std::string& display_name, const DxfOptions& options, Polygon2d& out,
                 Diagnostics* warnings) {
    out = Polygon2d{};
    Reader reader(display_name, options, warnings);
    Polygon2d result;
    if (Status st = reader.read(text, result); !st.ok) return st;
    out = std::move(result);
    return Status::success();
}

Status read_dxf_file(const std::string& path, const DxfOptions& options, Polygon2d& out, Diagnostics* warnings) {
    out = Polygon2d{};
    std::string data;
    if (Status st = read_file_within(options.limits, path, data, "DXF file"); !st.ok) return st;
    return parse_dxf(data, path, options, out, warnings);
}

}  // namespace csgray::geometry
