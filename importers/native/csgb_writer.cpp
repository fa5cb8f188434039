#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/atomic_file.h"
#include "importers/native/csgb.h"
#include "importers/native/csgb_layout.h"
#include "importers/native/little_endian.h"
#include "importers/native/tree_check.h"

namespace csgray::native {

namespace {

// Provenance strings repeat (one file name for a whole model), so each distinct one is stored once.
class StringTable {
public:
    uint32_t add(const std::string& s) {
        if (s.empty()) return kCsgbNone;
        if (last_ != kCsgbNone && strings_[last_] == s) return last_;
        auto [it, inserted] = index_.try_emplace(std::string_view(s), uint32_t(strings_.size()));
        if (inserted) {
            strings_.push_back(s);
            bytes_ += s.size();
        }
        return last_ = it->second;
    }
    const std::vector<std::string_view>& strings() const { return strings_; }
    uint64_t bytes() const { return bytes_; }

private:
    std::unordered_map<std::string_view, uint32_t> index_;  // views into the tree's strings
    std::vector<std::string_view> strings_;
    uint64_t bytes_ = 0;
    uint32_t last_ = kCsgbNone;
};

}  // namespace

Status encode_csgb(const Tree& tree, const std::string& display_name, std::string& out) {
    if (auto issue = check_tree(tree)) return Status::error({display_name}, "cannot write this tree: " + issue->message);

    StringTable strings;
    std::vector<std::pair<uint32_t, uint32_t>> where(tree.primitives.size());
    for (size_t i = 0; i < tree.primitives.size(); ++i)
        where[i] = {strings.add(tree.primitives[i].where.file), strings.add(tree.primitives[i].where.object)};

    std::array<uint64_t, kSectionCount> count{};
    count[kNodes] = tree.nodes.size();
    for (const TreeNode& n : tree.nodes) count[kChildren] += n.children.size();
    count[kPrimitives] = tree.primitives.size();
    count[kPolyhedra] = tree.polyhedra.size();
    for (const ConvexPolyhedron& p : tree.polyhedra) count[kPlanes] += p.planes.size(), count[kPolyVertices] += p.vertices.size();
    count[kMeshes] = tree.meshes.size();
    for (const TriangleMesh& m : tree.meshes) count[kMeshVertices] += m.vertices.size(), count[kTriangles] += m.triangles.size();
    count[kStrings] = strings.strings().size();
    count[kStringBytes] = strings.bytes();
    for (int s = 0; s < kSectionCount; ++s) {
        uint64_t limit = s == kStringBytes ? 0xffffffffu : kCsgbMaxCount;
        if (count[s] > limit)
            return Status::error({display_name}, "cannot write: " + std::to_string(count[s]) + " " + std::string(kSectionNames[s]) +
                                                     " exceed the format's limit of " + std::to_string(limit));
    }
    const CsgbSections sec = csgb_sections(count);
    std::vector<uint32_t> colored;  // meshes with triangle colours (kCsgbFlagTriangleColors)
    uint64_t colored_triangles = 0;
    for (size_t i = 0; i < tree.meshes.size(); ++i) {
        const TriangleMesh& m = tree.meshes[i];
        if (m.triangle_colors.empty()) continue;
        if (m.triangle_colors.size() != m.triangles.size())
            return Status::error({display_name}, "cannot write: mesh " + std::to_string(i) + " has " + std::to_string(m.triangle_colors.size()) +
                                                     " triangle colours for " + std::to_string(m.triangles.size()) + " triangles");
        colored.push_back(uint32_t(i));
        colored_triangles += m.triangles.size();
    }
    const uint64_t trailer = colored.empty() ? 0 : 8 + align8(4 * colored.size()) + 16 * colored_triangles;

    out.assign(sec.file_bytes + trailer, '\0');  // padding stays zero
    auto* base = reinterpret_cast<unsigned char*>(out.data());
    std::memcpy(base, kCsgbMagic, 8);
    store_le<uint32_t>(base + kOffVersion, kCsgbVersion);
    store_le<uint32_t>(base + kOffHeaderBytes, uint32_t(kCsgbHeaderBytes));
    store_le<uint32_t>(base + kOffRoot, tree.root);
    store_le<uint32_t>(base + kOffFlags, colored.empty() ? 0 : kCsgbFlagTriangleColors);
    for (int s = 0; s < kSectionCount; ++s) store_le<uint64_t>(base + kOffCounts + 8 * s, count[s]);

    unsigned char* p = base + sec.offset[kNodes];
    unsigned char* c = base + sec.offset[kChildren];
    uint32_t first_child = 0;
    for (const TreeNode& n : tree.nodes) {
        store_le<uint32_t>(p, uint32_t(n.kind));
        if (n.kind == NodeKind::Leaf) {
            store_le<uint32_t>(p + 4, n.primitive);
            store_le<uint32_t>(p + 8, 0);
        } else {
            store_le<uint32_t>(p + 4, first_child);
            store_le<uint32_t>(p + 8, uint32_t(n.children.size()));
            for (uint32_t child : n.children) store_le<uint32_t>(c, child), c += 4;
            first_child += uint32_t(n.children.size());
        }
        p += 12;
    }

    p = base + sec.offset[kPrimitives];
    for (size_t i = 0; i < tree.primitives.size(); ++i, p += kRecordBytes[kPrimitives]) {
        const Primitive& prim = tree.primitives[i];
        store_le<uint32_t>(p + kPrimKind, uint32_t(prim.kind));
        store_le<uint32_t>(p + kPrimShape, prim.shape);
        store_le<uint32_t>(p + kPrimInputIndex, prim.input_index);
        store_le<uint32_t>(p + kPrimHasColor, prim.has_color ? 1 : 0);
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 4; ++k) store_le<double>(p + kPrimTransform + 8 * (4 * r + k), prim.transform.m[r][k]);
        store_le<double>(p + kPrimConeR0, prim.cone_r0);
        store_le<double>(p + kPrimConeR1, prim.cone_r1);
        store_le<double>(p + kPrimTorusMinor, prim.torus_minor);
        const float rgba[4] = {prim.color.r, prim.color.g, prim.color.b, prim.color.a};
        for (int k = 0; k < 4; ++k) store_le<float>(p + kPrimColor + 4 * k, rgba[k]);
        store_le<uint32_t>(p + kPrimFile, where[i].first);
        store_le<uint32_t>(p + kPrimObject, where[i].second);
        store_le<int32_t>(p + kPrimLine, prim.where.line);
        store_le<int32_t>(p + kPrimColumn, prim.where.column);
    }

    auto store_vec3 = [](unsigned char*& at, const Vec3& v) {
        store_le<double>(at, v.x), store_le<double>(at + 8, v.y), store_le<double>(at + 16, v.z);
        at += 24;
    };
    p = base + sec.offset[kPolyhedra];
    unsigned char* planes = base + sec.offset[kPlanes];
    unsigned char* pverts = base + sec.offset[kPolyVertices];
    uint32_t first_plane = 0, first_pvert = 0;
    for (const ConvexPolyhedron& poly : tree.polyhedra) {
        store_le<uint32_t>(p, first_plane), store_le<uint32_t>(p + 4, uint32_t(poly.planes.size()));
        store_le<uint32_t>(p + 8, first_pvert), store_le<uint32_t>(p + 12, uint32_t(poly.vertices.size()));
        p += 16;
        first_plane += uint32_t(poly.planes.size());
        first_pvert += uint32_t(poly.vertices.size());
        for (const Plane& pl : poly.planes) {
            store_vec3(planes, pl.normal);
            store_le<double>(planes, pl.offset);
            planes += 8;
        }
        for (const Vec3& v : poly.vertices) store_vec3(pverts, v);
    }
    p = base + sec.offset[kMeshes];
    unsigned char* mverts = base + sec.offset[kMeshVertices];
    unsigned char* tris = base + sec.offset[kTriangles];
    uint32_t first_mvert = 0, first_tri = 0;
    for (const TriangleMesh& mesh : tree.meshes) {
        store_le<uint32_t>(p, first_mvert), store_le<uint32_t>(p + 4, uint32_t(mesh.vertices.size()));
        store_le<uint32_t>(p + 8, first_tri), store_le<uint32_t>(p + 12, uint32_t(mesh.triangles.size()));
        p += 16;
        first_mvert += uint32_t(mesh.vertices.size());
        first_tri += uint32_t(mesh.triangles.size());
        for (const Vec3& v : mesh.vertices) store_vec3(mverts, v);
        for (const auto& t : mesh.triangles)
            for (uint32_t v : t) store_le<uint32_t>(tris, v), tris += 4;
    }

    p = base + sec.offset[kStrings];
    unsigned char* text = base + sec.offset[kStringBytes];
    uint32_t at = 0;
    for (std::string_view s : strings.strings()) {
        store_le<uint32_t>(p, at), store_le<uint32_t>(p + 4, uint32_t(s.size()));
        p += 8;
        std::memcpy(text + at, s.data(), s.size());
        at += uint32_t(s.size());
    }
    if (!colored.empty()) {
        unsigned char* t = base + sec.file_bytes;
        store_le<uint64_t>(t, colored.size());
        for (size_t k = 0; k < colored.size(); ++k) store_le<uint32_t>(t + 8 + 4 * k, colored[k]);
        t += 8 + align8(4 * colored.size());
        for (uint32_t i : colored)
            for (const Color& c : tree.meshes[i].triangle_colors) {
                store_le<float>(t, c.r), store_le<float>(t + 4, c.g), store_le<float>(t + 8, c.b), store_le<float>(t + 12, c.a);
                t += 16;
            }
    }
    return Status::success();
}

Status write_csgb_file(const std::string& path, const Tree& tree) {
    std::string bytes;
    if (Status st = encode_csgb(tree, path, bytes); !st.ok) return st;
    return write_file_atomically(path, bytes);
}

}  // namespace csgray::native
