#include "geometry/hull_3d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <unordered_map>

#include "geometry/polyhedron.h"

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

namespace csgray::geometry {

namespace {

// qhull writes its messages to a FILE*; an in-memory one turns them into our error text and
// keeps them off the process's stderr.
class MessageSink {
public:
    MessageSink() { file_ = open_memstream(&buffer_, &size_); }
    ~MessageSink() {
        if (file_) std::fclose(file_);
        std::free(buffer_);
    }
    FILE* file() const { return file_; }
    // The first line that says what went wrong (qhull's text runs to dozens of lines of advice).
    std::string first_line() {
        if (!file_) return "";
        std::fflush(file_);
        std::string text(buffer_ ? buffer_ : "", size_);
        size_t start = text.find_first_not_of(" \n");
        if (start == std::string::npos) return "";
        size_t end = text.find('\n', start);
        return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    }

private:
    char* buffer_ = nullptr;
    size_t size_ = 0;
    FILE* file_ = nullptr;
};

// One qhull run's state, freed whatever happens (qhT per call: qhull is reentrant that way).
class Qhull {
public:
    explicit Qhull(FILE* errfile) { qh_zero(&qh_, errfile); }
    ~Qhull() {
        int curlong = 0, totlong = 0;
        qh_freeqhull(&qh_, !qh_ALL);
        qh_memfreeshort(&qh_, &curlong, &totlong);
    }
    qhT* get() { return &qh_; }

private:
    qhT qh_;
};

// A facet's corners in counter-clockwise order seen along its outward normal: sorted by angle
// around their centroid in the facet's plane. qhull merges coplanar facets into convex polygons,
// so a fan over that order has no zero-area triangle.
void order_around(const std::vector<Vec3>& pts, Vec3 normal, std::vector<uint32_t>& corners) {
    Vec3 c{};
    for (uint32_t i : corners) c = c + pts[i];
    c = c / double(corners.size());
    Vec3 helper = std::fabs(normal.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = normalize(cross(normal, helper));
    Vec3 v = cross(normal, u);
    std::vector<std::pair<double, uint32_t>> keyed;
    keyed.reserve(corners.size());
    for (uint32_t i : corners) {
        Vec3 d = pts[i] - c;
        keyed.push_back({std::atan2(dot(d, v), dot(d, u)), i});
    }
    std::sort(keyed.begin(), keyed.end());
    for (size_t k = 0; k < keyed.size(); ++k) corners[k] = keyed[k].second;
}

}  // namespace

Status hull_3d(const std::vector<Vec3>& points, TriangleMesh& out) {
    out = {};
    for (size_t i = 0; i < points.size(); ++i)
        if (!is_finite(points[i]))
            return Status::error({}, "hull: point " + std::to_string(i) + " has a non-finite coordinate");
    // OpenSCAD's applyHull gives nothing for 3 points or fewer, duplicates counted.
    if (points.size() <= 3) return Status::success();
    if (points.size() > size_t(1) << 30) return Status::error({}, "hull: too many points (" + std::to_string(points.size()) + ")");

    // Flat along an axis (all points coincident included, where qhull reports an internal error
    // rather than a singular input): OpenSCAD's empty hull, without asking qhull.
    Box box;
    for (const Vec3& p : points) box.expand(p);
    if (box.min.x == box.max.x || box.min.y == box.max.y || box.min.z == box.max.z) return Status::success();

    std::vector<coordT> coords(points.size() * 3);
    for (size_t i = 0; i < points.size(); ++i) {
        coords[3 * i] = points[i].x;
        coords[3 * i + 1] = points[i].y;
        coords[3 * i + 2] = points[i].z;
    }
    MessageSink sink;
    if (!sink.file()) return Status::error({}, "hull: cannot open a buffer for qhull's messages");
    Qhull q(sink.file());
    qhT* qh = q.get();
    // Default options: qhull merges coplanar facets, so every vertex it reports is extreme.
    char command[] = "qhull";
    int code = qh_new_qhull(qh, 3, int(points.size()), coords.data(), False, command, nullptr, sink.file());
    if (code == qh_ERRsingular) return Status::success();  // coincident, collinear or coplanar: OpenSCAD's empty hull
    if (code != qh_ERRnone) {
        std::string why = sink.first_line();
        return Status::error({}, "hull: qhull failed (code " + std::to_string(code) + ")" + (why.empty() ? "" : ": " + why));
    }

    // Vertices in input order, so the same points give the same mesh whatever qhull's order.
    std::vector<uint32_t> ids;
    vertexT* vertex;
    FORALLvertices ids.push_back(uint32_t(qh_pointid(qh, vertex->point)));
    std::sort(ids.begin(), ids.end());
    std::unordered_map<uint32_t, uint32_t> index_of;
    out.vertices.reserve(ids.size());
    for (uint32_t id : ids) {
        index_of.emplace(id, uint32_t(out.vertices.size()));
        out.vertices.push_back(points[id]);
    }

    facetT* facet;
    std::vector<uint32_t> corners;
    FORALLfacets {
        corners.clear();
        vertexT** vertexp;
        FOREACHvertex_(facet->vertices) corners.push_back(index_of.at(uint32_t(qh_pointid(qh, vertex->point))));
        if (corners.size() < 3) continue;
        Vec3 normal{facet->normal[0], facet->normal[1], facet->normal[2]};
        order_around(out.vertices, normal, corners);
        for (size_t k = 1; k + 1 < corners.size(); ++k) out.triangles.push_back({corners[0], corners[k], corners[k + 1]});
    }
    return Status::success();
}

bool is_convex(const TriangleMesh& mesh) {
    const size_t nv = mesh.vertices.size();
    if (mesh.triangles.size() < 4 || nv < 4) return false;
    for (const auto& t : mesh.triangles)
        for (uint32_t i : t)
            if (i >= nv) return false;
    const EdgeReport edges = check_edges(mesh.triangles);
    if (!edges.closed() || edges.misoriented != 0) return false;

    // Connected: one shell (two disjoint convex solids are locally convex everywhere).
    std::vector<uint32_t> parent(nv);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    for (const auto& t : mesh.triangles) {
        parent[find(t[1])] = find(t[0]);
        parent[find(t[2])] = find(t[0]);
    }
    const uint32_t root = find(mesh.triangles[0][0]);
    for (const auto& t : mesh.triangles)
        if (find(t[0]) != root) return false;

    Box box;
    for (const auto& t : mesh.triangles)
        for (uint32_t i : t) box.expand(mesh.vertices[i]);
    const double tol = 1e-9 * box.diagonal();
    double volume6 = 0;
    for (const auto& t : mesh.triangles)
        volume6 += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
    if (!(volume6 > 0)) return false;

    std::unordered_map<uint64_t, uint32_t> triangle_of_edge;
    triangle_of_edge.reserve(mesh.triangles.size() * 3);
    auto key = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
    for (uint32_t f = 0; f < mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) triangle_of_edge[key(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3])] = f;
    for (const auto& t : mesh.triangles) {
        const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
        const Vec3 n = cross(b - a, c - a);
        const double len = length(n);
        if (!(len > 0)) continue;  // no plane to test against; its neighbours test the edge
        for (int k = 0; k < 3; ++k) {
            const auto& u = mesh.triangles[triangle_of_edge.at(key(t[(k + 1) % 3], t[k]))];
            for (uint32_t w : u)
                if (dot(n, mesh.vertices[w] - a) / len > tol) return false;
        }
    }
    return true;
}

}  // namespace csgray::geometry
