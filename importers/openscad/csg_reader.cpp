#include "importers/openscad/csg_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/limits.h"
#include "importers/openscad/csg_builder.h"

namespace csgray::openscad {

namespace {

constexpr size_t kMaxWarnings = 1000;  // a million degenerate cubes should not mean a million lines

// An intersection() emptied by a late child leaves its earlier children built but unreachable;
// renderers and id reports must not see them, so keep only what the root reaches, in order.
void drop_unreachable(Tree& t) {
    std::vector<uint32_t> node_map(t.nodes.size(), kNoIndex);
    size_t reached = 0;
    if (t.root != kNoIndex) {
        std::vector<uint32_t> stack{t.root};
        while (!stack.empty()) {
            uint32_t n = stack.back();
            stack.pop_back();
            node_map[n] = 0;
            ++reached;
            for (uint32_t c : t.nodes[n].children) stack.push_back(c);
        }
    }
    if (reached == t.nodes.size()) return;
    Tree kept;
    for (uint32_t n = 0; n < t.nodes.size(); ++n) {
        if (node_map[n] == kNoIndex) continue;
        TreeNode node = std::move(t.nodes[n]);
        for (uint32_t& c : node.children) c = node_map[c];  // children precede their parent
        if (node.kind == NodeKind::Leaf) {
            Primitive p = std::move(t.primitives[node.primitive]);
            if (p.kind == PrimitiveKind::ConvexPolyhedron) {
                kept.polyhedra.push_back(std::move(t.polyhedra[p.shape]));
                p.shape = uint32_t(kept.polyhedra.size() - 1);
            } else if (p.kind == PrimitiveKind::Mesh) {
                kept.meshes.push_back(std::move(t.meshes[p.shape]));
                p.shape = uint32_t(kept.meshes.size() - 1);
            }
            kept.primitives.push_back(std::move(p));
            node.primitive = uint32_t(kept.primitives.size() - 1);
        }
        node_map[n] = uint32_t(kept.nodes.size());
        kept.nodes.push_back(std::move(node));
    }
    kept.root = t.root == kNoIndex ? kNoIndex : node_map[t.root];
    t = std::move(kept);
}

}  // namespace

Status parse_csg(std::string_view text, const std::string& display_name, Tree& out,
                 Diagnostics* warnings, const CsgReadOptions& options) {
    if (Status lim = check_file_bytes(options.limits, text.size(), {display_name, 0, 0, {}}); !lim.ok) return lim;
    Diagnostics local;
    ReadContext diag{display_name, &local, options.limits};
    Status s = build_tree(text, options.max_value_depth, diag, out, &options.evaluate_subtree,
                          options.fidelity == Fidelity::Faceted);
    if (s.ok) drop_unreachable(out);
    if (warnings) {
        size_t keep = std::min(local.size(), kMaxWarnings);
        warnings->insert(warnings->end(), std::make_move_iterator(local.begin()),
                         std::make_move_iterator(local.begin() + std::ptrdiff_t(keep)));
        if (local.size() > keep)
            warnings->push_back(Diagnostic::warning({display_name, 0, 0, {}},
                                              std::to_string(local.size() - keep) + " more warnings not shown"));
    }
    return s;
}

Status read_csg_file(const std::string& path, Tree& out, Diagnostics* warnings,
                     const CsgReadOptions& options) {
    const SourceLocation where{path, 0, 0, {}};
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) return Status::error(where, std::string("cannot open: ") + std::strerror(errno));
    std::string data;
    char buf[1 << 16];
    while (true) {
        size_t got = std::fread(buf, 1, sizeof buf, f.get());
        if (got == 0) break;
        // Checked while reading, so a file growing under us cannot get past the limit either.
        if (Status lim = check_file_bytes(options.limits, data.size() + got, where); !lim.ok) return lim;
        data.append(buf, got);
    }
    if (std::ferror(f.get())) return Status::error(where, std::string("cannot read: ") + std::strerror(errno));
    return parse_csg(data, path, out, warnings, options);
}

const char* fidelity_name(Fidelity fidelity) { return fidelity == Fidelity::Faceted ? "faceted" : "smooth"; }

bool parse_fidelity(std::string_view text, Fidelity& out) {
    if (text == "smooth") out = Fidelity::Smooth;
    else if (text == "faceted") out = Fidelity::Faceted;
    else return false;
    return true;
}

}  // namespace csgray::openscad
