#include <string>
#include <vector>

#include "core/limits.h"
#include "importers/native/csgb.h"
#include "importers/native/csgb_layout.h"
#include "importers/native/file_bytes.h"
#include "importers/native/little_endian.h"
#include "importers/native/tree_check.h"

namespace csgray::native {

namespace {

class Decoder {
public:
    Decoder(std::string_view bytes, const std::string& name, const Limits& limits)
        : base_(reinterpret_cast<const unsigned char*>(bytes.data())), size_(bytes.size()), name_(name), limits_(limits) {}

    Status run(Tree& out);

private:
    const unsigned char* base_;
    uint64_t size_;
    const std::string& name_;
    const Limits& limits_;
    CsgbSections sec_;
    uint32_t version_ = kCsgbVersion;  // from the header: record sizes depend on it
    uint32_t flags_ = 0;
    std::vector<std::string> strings_;

    Status fail(uint64_t offset, const std::string& message) const {
        return Status::error({name_}, "byte " + std::to_string(offset) + ": " + message);
    }
    uint32_t u32(uint64_t offset) const { return load_le<uint32_t>(base_ + offset); }
    double f64(uint64_t offset) const { return load_le<double>(base_ + offset); }
    Vec3 vec3(uint64_t offset) const { return {f64(offset), f64(offset + 8), f64(offset + 16)}; }
    uint64_t record(Section s, uint64_t i) const { return sec_.offset[s] + i * record_bytes(s, version_); }

    Status header();
    Status nodes(Tree& out);
    Status strings();
    Status primitives(Tree& out);
    Status shapes(Tree& out);
    Status triangle_colors(Tree& out);
    Status locate(const Tree& tree, const TreeIssue& issue) const;
};

Status Decoder::header() {
    if (size_ < 8 || std::memcmp(base_, kCsgbMagic, 8) != 0)
        return fail(0, "not a csgray binary scene (.csgb): the first 8 bytes are not the magic 89 43 53 47 42 0d 0a 1a");
    if (size_ < kOffVersion + 4) return fail(size_, "truncated inside the header (" + std::to_string(size_) + " bytes)");
    version_ = u32(kOffVersion);
    if (version_ < kCsgbOldestVersion || version_ > kCsgbVersion)
        return fail(kOffVersion, "unsupported .csgb version " + std::to_string(version_) + "; this csgray reads versions " +
                                     std::to_string(kCsgbOldestVersion) + " to " + std::to_string(kCsgbVersion));
    if (size_ < kCsgbHeaderBytes)
        return fail(size_, "truncated inside the header: " + std::to_string(size_) + " bytes of " + std::to_string(kCsgbHeaderBytes));
    if (uint32_t h = u32(kOffHeaderBytes); h != kCsgbHeaderBytes)
        return fail(kOffHeaderBytes, "header size is " + std::to_string(h) + ", expected " + std::to_string(kCsgbHeaderBytes));
    flags_ = u32(kOffFlags);
    if ((flags_ & ~kCsgbFlagTriangleColors) != 0)
        return fail(kOffFlags, "unknown flags " + std::to_string(flags_) + " (must be 0 or " +
                                   std::to_string(kCsgbFlagTriangleColors) + ": triangle colours)");
    std::array<uint64_t, kSectionCount> count{};
    for (int s = 0; s < kSectionCount; ++s) {
        const uint64_t at = kOffCounts + 8 * uint64_t(s);
        count[s] = load_le<uint64_t>(base_ + at);
        const uint64_t limit = s == kStringBytes ? 0xffffffffu : kCsgbMaxCount;
        if (count[s] > limit)
            return fail(at, std::string(kSectionNames[s]) + " count " + std::to_string(count[s]) + " exceeds the limit of " + std::to_string(limit));
    }
    // Counts are bounded, so the layout is computed without overflow and compared with the real
    // size before a single array is allocated.
    sec_ = csgb_sections(count, version_);
    // Triangle colours follow the sections; triangle_colors() checks their size.
    const bool trailer = (flags_ & kCsgbFlagTriangleColors) != 0 && size_ >= sec_.file_bytes + 8;
    if (sec_.file_bytes != size_ && !trailer) {
        for (int s = 0; s < kSectionCount; ++s)
            if (sec_.end[s] > size_)
                return fail(size_, "truncated: the file ends inside the " + std::string(kSectionNames[s]) + " section (bytes " +
                                       std::to_string(sec_.offset[s]) + " to " + std::to_string(sec_.end[s]) + "); the counts need " +
                                       std::to_string(sec_.file_bytes) + " bytes");
        if (sec_.file_bytes > size_)
            return fail(size_, "truncated: the counts need " + std::to_string(sec_.file_bytes) + " bytes, the file has " + std::to_string(size_));
        return fail(sec_.file_bytes, std::to_string(size_ - sec_.file_bytes) + " unexpected bytes after the last section");
    }
    for (int s = 0; s < kSectionCount; ++s) {
        uint64_t next = s + 1 < kSectionCount ? sec_.offset[s + 1] : sec_.file_bytes;
        for (uint64_t b = sec_.end[s]; b < next; ++b)
            if (base_[b] != 0) return fail(b, "padding after the " + std::string(kSectionNames[s]) + " section is not zero");
    }
    return Status::success();
}

Status Decoder::nodes(Tree& out) {
    const uint64_t n = sec_.count[kNodes], children = sec_.count[kChildren];
    out.nodes.reserve(n);
    uint64_t next_child = 0;
    for (uint64_t i = 0; i < n; ++i) {
        const uint64_t at = record(kNodes, i);
        const uint32_t kind = u32(at), a = u32(at + 4), b = u32(at + 8);
        TreeNode& node = out.nodes.emplace_back();
        if (kind > uint32_t(NodeKind::Difference)) return fail(at, "node " + std::to_string(i) + " has unknown kind " + std::to_string(kind));
        node.kind = NodeKind(kind);
        if (node.kind == NodeKind::Leaf) {
            if (b != 0) return fail(at + 8, "leaf node " + std::to_string(i) + " has child count " + std::to_string(b) + " (must be 0)");
            node.primitive = a;
            continue;
        }
        // Children are stored in node order, so each operation's range starts where the last ended.
        if (a != next_child)
            return fail(at + 4, "node " + std::to_string(i) + " children start at " + std::to_string(a) + ", expected " + std::to_string(next_child));
        if (b > children - next_child)
            return fail(at + 8, "node " + std::to_string(i) + " has " + std::to_string(b) + " children, but only " +
                                    std::to_string(children - next_child) + " child entries remain");
        node.children.resize(b);
        const uint64_t c = record(kChildren, next_child);
        for (uint32_t k = 0; k < b; ++k) node.children[k] = u32(c + 4 * uint64_t(k));
        next_child += b;
    }
    if (next_child != children)
        return fail(sec_.offset[kChildren], "the nodes use " + std::to_string(next_child) + " child entries, but the file has " + std::to_string(children));
    return Status::success();
}

Status Decoder::strings() {
    const uint64_t n = sec_.count[kStrings], total = sec_.count[kStringBytes];
    strings_.resize(n);
    uint64_t next = 0;
    const char* text = reinterpret_cast<const char*>(base_ + sec_.offset[kStringBytes]);
    for (uint64_t i = 0; i < n; ++i) {
        const uint64_t at = record(kStrings, i);
        const uint32_t offset = u32(at), length = u32(at + 4);
        if (offset != next) return fail(at, "string " + std::to_string(i) + " starts at " + std::to_string(offset) + ", expected " + std::to_string(next));
        if (length > total - next)
            return fail(at + 4, "string " + std::to_string(i) + " is " + std::to_string(length) + " bytes, past the end of the string bytes");
        strings_[i].assign(text + offset, length);
        next += length;
    }
    if (next != total) return fail(sec_.offset[kStringBytes], "the strings use " + std::to_string(next) + " of " + std::to_string(total) + " string bytes");
    return Status::success();
}

Status Decoder::primitives(Tree& out) {
    const uint64_t n = sec_.count[kPrimitives];
    // Built in place and checked at once: each primitive is written to memory once and checked
    // while still in cache (a million of them do not fit in any cache).
    out.primitives.reserve(n);
    for (uint64_t i = 0; i < n; ++i) {
        const uint64_t at = record(kPrimitives, i);
        const unsigned char* r = base_ + at;
        Primitive& p = out.primitives.emplace_back();
        p.kind = PrimitiveKind(load_le<uint32_t>(r + kPrimKind));
        p.shape = load_le<uint32_t>(r + kPrimShape);
        p.input_index = load_le<uint32_t>(r + kPrimInputIndex);
        const uint32_t has_color = load_le<uint32_t>(r + kPrimHasColor);
        if (has_color > 1) return fail(at + kPrimHasColor, "primitive " + std::to_string(i) + " has_color is " + std::to_string(has_color) + " (must be 0 or 1)");
        p.has_color = has_color == 1;
        for (int row = 0; row < 3; ++row)
            for (int k = 0; k < 4; ++k) p.transform.m[row][k] = load_le<double>(r + kPrimTransform + 8 * (4 * row + k));
        p.cone_r0 = load_le<double>(r + kPrimConeR0);
        p.cone_r1 = load_le<double>(r + kPrimConeR1);
        if (version_ >= 2) p.torus_minor = load_le<double>(r + kPrimTorusMinor);
        else if (p.kind == PrimitiveKind::Torus)
            return fail(at + kPrimKind, "primitive " + std::to_string(i) + " is a torus, which version 1 files cannot hold");
        p.color = {load_le<float>(r + kPrimColor), load_le<float>(r + kPrimColor + 4), load_le<float>(r + kPrimColor + 8),
                   load_le<float>(r + kPrimColor + 12)};
        for (size_t field : {kPrimFile, kPrimObject}) {
            const uint32_t s = load_le<uint32_t>(r + field);
            if (s != kCsgbNone && s >= strings_.size())
                return fail(at + field, "primitive " + std::to_string(i) + " refers to string " + std::to_string(s) + ", but there are " +
                                            std::to_string(strings_.size()));
            if (s != kCsgbNone) (field == kPrimFile ? p.where.file : p.where.object) = strings_[s];
        }
        p.where.line = load_le<int32_t>(r + kPrimLine);
        p.where.column = load_le<int32_t>(r + kPrimColumn);
        if (auto issue = check_primitive(out, i)) return fail(at, issue->message);
    }
    return Status::success();
}

Status Decoder::shapes(Tree& out) {
    // Each shape's range must start where the previous one ended, as the writer lays them out.
    out.polyhedra.resize(sec_.count[kPolyhedra]);
    uint64_t next_plane = 0, next_vertex = 0;
    for (uint64_t i = 0; i < out.polyhedra.size(); ++i) {
        const uint64_t at = record(kPolyhedra, i);
        const uint32_t fp = u32(at), np = u32(at + 4), fv = u32(at + 8), nv = u32(at + 12);
        const std::string name = "polyhedron " + std::to_string(i);
        if (fp != next_plane || np > sec_.count[kPlanes] - next_plane) return fail(at, name + " plane range does not follow the previous one");
        if (fv != next_vertex || nv > sec_.count[kPolyVertices] - next_vertex) return fail(at + 8, name + " vertex range does not follow the previous one");
        ConvexPolyhedron& poly = out.polyhedra[i];
        poly.planes.resize(np);
        for (uint32_t k = 0; k < np; ++k) {
            const uint64_t pa = record(kPlanes, fp + uint64_t(k));
            poly.planes[k] = {vec3(pa), f64(pa + 24)};
        }
        poly.vertices.resize(nv);
        for (uint32_t k = 0; k < nv; ++k) poly.vertices[k] = vec3(record(kPolyVertices, fv + uint64_t(k)));
        next_plane += np;
        next_vertex += nv;
    }
    if (next_plane != sec_.count[kPlanes] || next_vertex != sec_.count[kPolyVertices])
        return fail(sec_.offset[kPlanes], "the polyhedra do not use exactly the stored planes and vertices");

    out.meshes.resize(sec_.count[kMeshes]);
    next_vertex = 0;
    uint64_t next_triangle = 0;
    for (uint64_t i = 0; i < out.meshes.size(); ++i) {
        const uint64_t at = record(kMeshes, i);
        const uint32_t fv = u32(at), nv = u32(at + 4), ft = u32(at + 8), nt = u32(at + 12);
        const std::string name = "mesh " + std::to_string(i);
        if (fv != next_vertex || nv > sec_.count[kMeshVertices] - next_vertex) return fail(at, name + " vertex range does not follow the previous one");
        if (ft != next_triangle || nt > sec_.count[kTriangles] - next_triangle) return fail(at + 8, name + " triangle range does not follow the previous one");
        TriangleMesh& mesh = out.meshes[i];
        mesh.vertices.resize(nv);
        for (uint32_t k = 0; k < nv; ++k) mesh.vertices[k] = vec3(record(kMeshVertices, fv + uint64_t(k)));
        mesh.triangles.resize(nt);
        for (uint32_t k = 0; k < nt; ++k) {
            const uint64_t ta = record(kTriangles, ft + uint64_t(k));
            mesh.triangles[k] = {u32(ta), u32(ta + 4), u32(ta + 8)};
        }
        next_vertex += nv;
        next_triangle += nt;
    }
    if (next_vertex != sec_.count[kMeshVertices] || next_triangle != sec_.count[kTriangles])
        return fail(sec_.offset[kMeshes], "the meshes do not use exactly the stored vertices and triangles");
    return Status::success();
}

Status Decoder::triangle_colors(Tree& out) {
    if ((flags_ & kCsgbFlagTriangleColors) == 0) return Status::success();
    uint64_t at = sec_.file_bytes;
    if (size_ < at + 8) return fail(size_, "the flags promise triangle colours, but the file ends after the last section");
    const uint64_t m = load_le<uint64_t>(base_ + at);
    at += 8;
    if (m > out.meshes.size()) return fail(at - 8, "triangle colours for " + std::to_string(m) + " meshes, the file has " + std::to_string(out.meshes.size()));
    if (size_ - at < align8(4 * m)) return fail(size_, "truncated inside the triangle colours' mesh list");
    const uint64_t list = at;
    at += align8(4 * m);
    for (uint64_t b = list + 4 * m; b < at; ++b)
        if (base_[b] != 0) return fail(b, "padding after the triangle colours' mesh list is not zero");
    for (uint64_t k = 0; k < m; ++k) {
        const uint32_t mesh = u32(list + 4 * k);
        if (mesh >= out.meshes.size() || (k > 0 && mesh <= u32(list + 4 * (k - 1))))
            return fail(list + 4 * k, "triangle colours name mesh " + std::to_string(mesh) + " (indices must increase and exist)");
        TriangleMesh& tm = out.meshes[mesh];
        const uint64_t n = tm.triangles.size();
        if ((size_ - at) / 16 < n) return fail(size_, "truncated inside the triangle colours of mesh " + std::to_string(mesh));
        tm.triangle_colors.resize(n);
        for (Color& c : tm.triangle_colors) {
            c = {load_le<float>(base_ + at), load_le<float>(base_ + at + 4), load_le<float>(base_ + at + 8), load_le<float>(base_ + at + 12)};
            at += 16;
        }
    }
    if (at != size_) return fail(at, std::to_string(size_ - at) + " unexpected bytes after the triangle colours");
    return Status::success();
}

// The byte where the record a TreeIssue names starts.
Status Decoder::locate(const Tree& tree, const TreeIssue& issue) const {
    uint64_t at = 0;
    auto prefix = [](const auto& items, size_t end, auto size_of) {
        uint64_t s = 0;
        for (size_t i = 0; i < end; ++i) s += size_of(items[i]);
        return s;
    };
    switch (issue.part) {
        case TreePart::Root: at = kOffRoot; break;
        case TreePart::Node: at = record(kNodes, issue.index); break;
        case TreePart::Child:
            at = record(kChildren, prefix(tree.nodes, issue.index, [](const TreeNode& n) { return n.children.size(); }) + issue.sub);
            break;
        case TreePart::Primitive: at = record(kPrimitives, issue.index); break;
        case TreePart::PolyhedronPlane:
            at = record(kPlanes, prefix(tree.polyhedra, issue.index, [](const ConvexPolyhedron& p) { return p.planes.size(); }) + issue.sub);
            break;
        case TreePart::PolyhedronVertex:
            at = record(kPolyVertices, prefix(tree.polyhedra, issue.index, [](const ConvexPolyhedron& p) { return p.vertices.size(); }) + issue.sub);
            break;
        case TreePart::MeshVertex:
            at = record(kMeshVertices, prefix(tree.meshes, issue.index, [](const TriangleMesh& m) { return m.vertices.size(); }) + issue.sub);
            break;
        case TreePart::MeshTriangle:
            at = record(kTriangles, prefix(tree.meshes, issue.index, [](const TriangleMesh& m) { return m.triangles.size(); }) + issue.sub);
            break;
    }
    return fail(at, issue.message);
}

Status Decoder::run(Tree& out) {
    out = Tree{};
    if (Status st = header(); !st.ok) return st;
    // The header's counts, against the configured limits, before any array is allocated.
    if (Status st = check_nodes(limits_, sec_.count[kNodes], {name_}); !st.ok) return st;
    if (Status st = check_mesh_triangles(limits_, sec_.count[kTriangles], {name_}); !st.ok) return st;
    out.root = u32(kOffRoot);
    if (Status st = nodes(out); !st.ok) return st;
    if (Status st = strings(); !st.ok) return st;
    if (Status st = shapes(out); !st.ok) return st;
    if (Status st = triangle_colors(out); !st.ok) return st;
    if (Status st = primitives(out); !st.ok) return st;
    if (auto issue = check_all_but_primitives(out)) return locate(out, *issue);
    return Status::success();
}

}  // namespace

Status decode_csgb(std::string_view bytes, const std::string& display_name, Tree& out,
                   const CsgbReadOptions& options) {
    Status st = Decoder(bytes, display_name, options.limits).run(out);
    if (!st.ok) out = Tree{};
    return st;
}

Status read_csgb_file(const std::string& path, Tree& out, const CsgbReadOptions& options) {
    std::string bytes;
    if (Status st = read_file_bytes(path, options.limits, bytes); !st.ok) return st;
    return decode_csgb(bytes, path, out, options);
}

}  // namespace csgray::native
