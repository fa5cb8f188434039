#include "core/read_file.h"
#include "importers/openscad/off_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

#include "geometry/polyhedron.h"

namespace csgray::openscad {

namespace {

// Tokens separated by whitespace, '#' to the end of its line a comment, lines counted for errors.
class Scanner {
public:
    explicit Scanner(std::string_view data) : d_(data) {}

    // The next token, and the line it is on; false at the end of the data.
    bool next(std::string_view& token) {
        skip_blank();
        if (pos_ >= d_.size()) return false;
        size_t start = pos_;
        while (pos_ < d_.size() && !is_blank(d_[pos_]) && d_[pos_] != '#') ++pos_;
        token = d_.substr(start, pos_ - start);
        token_line_ = line_;
        return true;
    }
    // CGAL's scanner ignores the rest of a vertex's or a face's line.
    void skip_line() {
        while (pos_ < d_.size() && d_[pos_] != '\n') ++pos_;
        if (pos_ < d_.size()) ++pos_, ++line_;
    }
    int token_line() const { return token_line_; }
    int line() const { return line_; }
    size_t remaining() const { return d_.size() - pos_; }

private:
    static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
    void skip_blank() {
        while (pos_ < d_.size()) {
            char c = d_[pos_];
            if (c == '\n') ++line_, ++pos_;
            else if (is_blank(c)) ++pos_;
            else if (c == '#') while (pos_ < d_.size() && d_[pos_] != '\n') ++pos_;
            else break;
        }
    }
    std::string_view d_;
    size_t pos_ = 0;
    int line_ = 1, token_line_ = 1;
};

bool to_double(std::string_view t, double& v) {
    if (!t.empty() && t[0] == '+') t.remove_prefix(1);  // istream >> double takes it
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size();
}

bool to_count(std::string_view t, uint64_t& v) {
    if (!t.empty() && t[0] == '+') t.remove_prefix(1);
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size();
}

bool is_number(std::string_view t) {
    double v;
    return to_double(t, v);
}

// Twice the signed area of the 2D triangle a b c.
double orient(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Splits one polygon face (point indices, in the file's winding) into triangles of that winding.
// false when no triangulation exists (a self-intersecting or fully degenerate outline).
bool triangulate_face(const std::vector<Vec3>& points, const std::vector<uint32_t>& face,
                      std::vector<std::array<uint32_t, 3>>& out) {
    const size_t n = face.size();
    if (n == 3) {
        out.push_back({face[0], face[1], face[2]});
        return true;
    }
    // Newell's normal: the face's plane and which way it winds, even for a non-convex outline.
    Vec3 normal{};
    for (size_t i = 0; i < n; ++i) {
        const Vec3 a = points[face[i]], b = points[face[(i + 1) % n]];
        normal = normal + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    int axis = 0;
    if (std::fabs(normal.y) > std::fabs(normal[axis])) axis = 1;
    if (std::fabs(normal.z) > std::fabs(normal[axis])) axis = 2;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double sign = normal[axis] < 0 ? -1 : 1;  // the face winds counter-clockwise in (u, sign v)
    std::vector<std::array<double, 2>> p(n);
    for (size_t i = 0; i < n; ++i) p[i] = {points[face[i]][u], sign * points[face[i]][v]};

    bool convex = true;
    for (size_t i = 0; i < n && convex; ++i)
        if (orient(p[i], p[(i + 1) % n], p[(i + 2) % n]) < 0) convex = false;
    if (convex) {
        for (size_t k = 1; k + 1 < n; ++k) out.push_back({face[0], face[k], face[k + 1]});
        return true;
    }
    // Ear clipping: cut off a convex corner whose triangle holds no other corner, until 3 remain.
    std::vector<size_t> left(n);
    for (size_t i = 0; i < n; ++i) left[i] = i;
    auto inside = [&](size_t q, size_t a, size_t b, size_t c) {
        return orient(p[a], p[b], p[q]) >= 0 && orient(p[b], p[c], p[q]) >= 0 && orient(p[c], p[a], p[q]) >= 0;
    };
    while (left.size() > 3) {
        bool clipped = false;
        for (int pass = 0; pass < 2 && !clipped; ++pass) {
            // Pass 0 wants a proper ear; pass 1 takes a straight corner (a collinear point).
            for (size_t k = 0; k < left.size() && !clipped; ++k) {
                const size_t a = left[(k + left.size() - 1) % left.size()], b = left[k], c = left[(k + 1) % left.size()];
                const double o = orient(p[a], p[b], p[c]);
                if (pass == 0 ? !(o > 0) : o != 0) continue;
                bool empty = true;
                if (pass == 0)
                    for (size_t q : left)
                        if (q != a && q != b && q != c && p[q] != p[a] && p[q] != p[b] && p[q] != p[c] && inside(q, a, b, c)) {
                            empty = false;
                            break;
                        }
                if (!empty) continue;
                out.push_back({face[a], face[b], face[c]});
                left.erase(left.begin() + long(k));
                clipped = true;
            }
        }
        if (!clipped) return false;
    }
    out.push_back({face[left[0]], face[left[1]], face[left[2]]});
    return true;
}

}  // namespace

namespace {

Status parse_off_into(std::string_view data, const std::string& display_name, TriangleMesh& out, const OffReadOptions& options) {
    auto at = [&](int line) { return SourceLocation{display_name, line, 0, {}}; };
    if (Status lim = check_file_bytes(options.limits, data.size(), at(0)); !lim.ok) return lim;
    Scanner in(data);
    std::string_view tok;
    if (!in.next(tok)) return Status::error(at(in.line()), "empty OFF file");

    // [ST][C][N][4][n]OFF. CGAL refuses a file without it ("Missing header"), so OpenSCAD's
    // import of one is empty: an error here.
    bool homogeneous = false;
    {
        std::string_view k = tok;
        if (k.substr(0, 2) == "ST") k.remove_prefix(2);
        if (k.substr(0, 1) == "C") k.remove_prefix(1);
        if (k.substr(0, 1) == "N") k.remove_prefix(1);
        if (k.substr(0, 1) == "4") k.remove_prefix(1), homogeneous = true;
        if (k.substr(0, 1) == "n")
            return Status::error(at(in.token_line()), "nOFF (points of another dimension) is not supported");
        if (k != "OFF")
            return Status::error(at(in.token_line()), is_number(tok) ? std::string("missing OFF header (OpenSCAD's import reads nothing without one)")
                                                                     : "not an OFF file: it starts with '" + std::string(tok.substr(0, 40)) + "'");
        const int header_line = in.token_line();
        if (!in.next(tok)) return Status::error(at(in.line()), "missing vertex, face and edge counts");
        if (tok == "BINARY") return Status::error(at(header_line), "binary OFF is not supported");
    }
    uint64_t counts[3];
    for (int i = 0; i < 3; ++i) {
        if (i > 0 && !in.next(tok)) return Status::error(at(in.line()), "missing vertex, face and edge counts");
        if (!to_count(tok, counts[i]))
            return Status::error(at(in.token_line()), "expected a count, found '" + std::string(tok.substr(0, 40)) + "'");
    }
    const int counts_line = in.token_line();
    in.skip_line();
    const uint64_t nv = counts[0], nf = counts[1];
    if (nv >= kNoIndex) return Status::error(at(counts_line), "too many vertices (" + std::to_string(nv) + ")");
    // Each vertex takes at least 6 bytes ("0 0 0\n"), each face 8 ("3 0 1 2\n").
    if (nv > in.remaining() / 6 + 1)
        return Status::error(at(counts_line), "declares " + std::to_string(nv) + " vertices but has only " +
                                                  std::to_string(in.remaining()) + " bytes left");
    if (Status lim = check_mesh_triangles(options.limits, nf, at(counts_line)); !lim.ok) return lim;
    if (nf > in.remaining() / 8 + 1)
        return Status::error(at(counts_line), "declares " + std::to_string(nf) + " faces but has only " +
                                                  std::to_string(in.remaining()) + " bytes left");

    std::vector<Vec3> points;
    points.reserve(nv);
    for (uint64_t i = 0; i < nv; ++i) {
        double c[4] = {0, 0, 0, 1};
        int line = 0;
        for (int k = 0; k < (homogeneous ? 4 : 3); ++k) {
            if (!in.next(tok)) return Status::error(at(in.line()), "file ends in vertex " + std::to_string(i) + " of " + std::to_string(nv));
            if (k == 0) line = in.token_line();
            if (!to_double(tok, c[k]))
                return Status::error(at(in.token_line()), "malformed coordinate '" + std::string(tok.substr(0, 40)) + "' of vertex " + std::to_string(i));
        }
        Vec3 p{c[0], c[1], c[2]};
        if (homogeneous) {
            if (c[3] == 0) return Status::error(at(line), "vertex " + std::to_string(i) + " has w = 0");
            p = p / c[3];
        }
        if (!is_finite(p)) return Status::error(at(line), "vertex " + std::to_string(i) + " has a non-finite coordinate");
        points.push_back(p);
        in.skip_line();
    }

    std::vector<uint32_t> face;
    uint64_t triangles = 0;
    for (uint64_t f = 0; f < nf; ++f) {
        if (!in.next(tok)) return Status::error(at(in.line()), "file ends in face " + std::to_string(f) + " of " + std::to_string(nf));
        const int line = in.token_line();
        uint64_t n = 0;
        if (!to_count(tok, n)) return Status::error(at(line), "expected the corner count of face " + std::to_string(f) + ", found '" + std::string(tok.substr(0, 40)) + "'");
        if (n < 3) return Status::error(at(line), "face " + std::to_string(f) + " has " + std::to_string(n) + " corners (at least 3 are needed)");
        if (n > in.remaining() / 2 + 1) return Status::error(at(line), "face " + std::to_string(f) + " declares " + std::to_string(n) + " corners, more than the file holds");
        triangles += n - 2;
        if (Status lim = check_mesh_triangles(options.limits, triangles, at(line)); !lim.ok) return lim;
        face.clear();
        for (uint64_t k = 0; k < n; ++k) {
            uint64_t idx = 0;
            if (!in.next(tok)) return Status::error(at(in.line()), "file ends in face " + std::to_string(f));
            if (!to_count(tok, idx)) return Status::error(at(in.token_line()), "malformed vertex index '" + std::string(tok.substr(0, 40)) + "' in face " + std::to_string(f));
            if (idx >= nv) return Status::error(at(in.token_line()), "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(nv) + " vertices) in face " + std::to_string(f));
            face.push_back(uint32_t(idx));
        }
        std::vector<uint32_t> sorted = face;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
            return Status::error(at(line), "face " + std::to_string(f) + " uses a vertex twice");
        if (!triangulate_face(points, face, out.triangles))
            return Status::error(at(line), "face " + std::to_string(f) + " cannot be split into triangles (its outline crosses itself)");
        in.skip_line();
    }

    // Only the vertices faces use, in file order.
    std::vector<uint32_t> remap(points.size(), kNoIndex);
    for (auto& t : out.triangles)
        for (uint32_t& i : t) {
            if (remap[i] == kNoIndex) remap[i] = 0;
        }
    for (size_t i = 0; i < points.size(); ++i)
        if (remap[i] != kNoIndex) {
            remap[i] = uint32_t(out.vertices.size());
            out.vertices.push_back(points[i]);
        }
    for (auto& t : out.triangles)
        for (uint32_t& i : t) i = remap[i];

    const geometry::EdgeReport edges = geometry::check_edges(out.triangles);
    if (!edges.closed() || edges.misoriented != 0) {
        const std::string why = std::to_string(edges.boundary) + " open, " + std::to_string(edges.nonmanifold) +
                                " non-manifold, " + std::to_string(edges.misoriented) + " misoriented edges";
        out = TriangleMesh{};
        return Status::error(at(0), "the faces do not form a closed, consistently oriented surface (" + why + ")");
    }
    double six_volume = 0;
    for (const auto& t : out.triangles)
        six_volume += dot(out.vertices[t[0]], cross(out.vertices[t[1]], out.vertices[t[2]]));
    if (six_volume < 0)
        for (auto& t : out.triangles) std::swap(t[1], t[2]);
    return Status::success();
}

}  // namespace

Status parse_off(std::string_view data, const std::string& display_name, TriangleMesh& out, const OffReadOptions& options) {
    out = TriangleMesh{};
    Status st = parse_off_into(data, display_name, out, options);
    if (!st.ok) out = TriangleMesh{};  // no half-read mesh on error
    return st;
}

Status read_off_file(const std::string& path, TriangleMesh& out, const OffReadOptions& options) {
    out = TriangleMesh{};
    std::string data;
    if (Status st = read_file_within(options.limits, path, data); !st.ok) return st;
    return parse_off(data, path, out, options);
}

}  // namespace csgray::openscad
