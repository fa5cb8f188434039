#include "geometry/mesh_shadow.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace csgray::geometry {

namespace {

uint64_t edge_key(uint32_t from, uint32_t to) { return (uint64_t(from) << 32) | to; }

}  // namespace

std::vector<Outline2d> mesh_shadow_loops(const TriangleMesh& mesh) {
    // Directed edges left after cancelling opposite pairs, with their multiplicity.
    std::unordered_map<uint64_t, uint32_t> edges;
    edges.reserve(mesh.triangles.size() * 2);
    for (const auto& t : mesh.triangles) {
        if (t[0] >= mesh.vertices.size() || t[1] >= mesh.vertices.size() || t[2] >= mesh.vertices.size()) continue;
        const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (area == 0) continue;
        std::array<uint32_t, 3> v{t[0], t[1], t[2]};
        if (area < 0) std::swap(v[1], v[2]);
        for (int k = 0; k < 3; ++k) {
            const uint32_t from = v[k], to = v[(k + 1) % 3];
            auto back = edges.find(edge_key(to, from));
            if (back != edges.end()) {
                if (--back->second == 0) edges.erase(back);
            } else {
                ++edges[edge_key(from, to)];
            }
        }
    }
    // Every face is a cycle and a cancelled pair leaves each vertex as many edges in as out, so
    // a walk from any vertex along unused edges can only stop where it started.
    std::unordered_map<uint32_t, std::vector<uint32_t>> out;
    out.reserve(edges.size());
    for (const auto& [key, count] : edges)
        for (uint32_t k = 0; k < count; ++k) out[uint32_t(key >> 32)].push_back(uint32_t(key));
    std::vector<Outline2d> loops;
    for (auto& [start, targets] : out) {
        while (!targets.empty()) {
            Outline2d loop;
            uint32_t at = start;
            do {
                const auto next = out.find(at);  // find, never insert: `out` is being walked
                if (next == out.end() || next->second.empty()) break;  // cannot happen (balanced)
                const uint32_t to = next->second.back();
                next->second.pop_back();
                loop.points.push_back({mesh.vertices[at].x, mesh.vertices[at].y});
                at = to;
            } while (at != start);
            if (loop.points.size() >= 3) loops.push_back(std::move(loop));
        }
    }
    return loops;
}

}  // namespace csgray::geometry
