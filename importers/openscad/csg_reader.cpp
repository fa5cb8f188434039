#include "importers/openscad/csg_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "core/limits.h"
#include "core/read_file.h"
#include "importers/openscad/csg_builder.h"
#include "importers/openscad/subtree_scan.h"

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
    Status s;
    if (!options.evaluate_subtrees) {
        s = build_tree(text, options.max_value_depth, diag, out, nullptr, options.fidelity == Fidelity::Faceted, options.overlays);
    } else {
        // First pass: which subtrees the model holds, so they can be evaluated all at once, in
        // parallel, and a 2D-only model refused before any is. A scan that reads no arguments
        // finds them; only with a `!` root modifier does the builder itself record them (it alone
        // knows what the root leaves out, which must not be evaluated). A first pass that fails
        // finds nothing: the full parse below reports the error, more precisely.
        const bool faceted = options.fidelity == Fidelity::Faceted;
        SubtreeScan scan;
        if (text.find('!') == std::string_view::npos) {
            if (!scan_subtrees(text, display_name, options.max_value_depth, faceted, scan).ok) scan = SubtreeScan{};
        } else {
            const SubtreeEvaluator record = [&](std::string_view source, const SourceLocation& where, EvaluatedSubtree& r) {
                scan.subtrees.push_back({source, where});
                r = EvaluatedSubtree{};
                return Status::success();
            };
            Diagnostics ignored;  // the full pass says it all again
            ReadContext quiet{display_name, &ignored, options.limits};
            Tree probe;
            std::vector<OverlayTree> probe_overlays;  // so that `%` subtrees are recorded too
            if (build_tree(text, options.max_value_depth, quiet, probe, &record, faceted,
                           options.overlays ? &probe_overlays : nullptr).ok) scan.has_3d_primitives = !probe.empty();
            else scan = SubtreeScan{};
        }
        SubtreeEvaluationOptions sub = options.subtrees;
        sub.limits = options.limits;  // one set of limits for the file and everything it makes
        SubtreeEvaluation evaluation(std::move(sub), display_name, options.max_value_depth);
        if (!scan.subtrees.empty()) s = evaluation.prepare(scan.subtrees, scan.has_3d_primitives);
        if (!s.ok) return s;
        const SubtreeEvaluator evaluate = [&](std::string_view source, const SourceLocation& where, EvaluatedSubtree& r) {
            return evaluation.evaluate(source, where, &local, r);
        };
        s = build_tree(text, options.max_value_depth, diag, out, &evaluate, faceted, options.overlays);
        const SubtreeEvaluationStats& stats = evaluation.stats();
        if (options.subtree_stats) *options.subtree_stats = stats;
        if (s.ok && stats.in_process + stats.by_openscad > 0) {
            std::string note = std::to_string(stats.in_process + stats.by_openscad) +
                               " subtree(s) that are not plain CSG: " + std::to_string(stats.in_process) +
                               " evaluated by csgray, " + std::to_string(stats.by_openscad) + " by openscad (" +
                               std::to_string(stats.openscad_runs) + " process(es) run";
            if (stats.reused > 0) note += "; " + std::to_string(stats.reused) + " distinct one(s) cached from an earlier load";
            if (stats.from_disk > 0) note += "; " + std::to_string(stats.from_disk) + " read from the disk cache";
            if (!stats.first_fallback.empty()) note += "; the first for " + stats.first_fallback;
            note += ")";
            local.push_back(Diagnostic::note({display_name, 0, 0, {}}, note));
        }
    }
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
    std::string data;
    // One whole-file reader: non-blocking open, regular files only, the size limit while read.
    if (Status st = read_file_within(options.limits, path, data); !st.ok) return st;
    // OpenSCAD resolves a .csg's import() and surface() paths from the file's own folder.
    if (options.subtrees.base_dir.empty()) {
        CsgReadOptions located = options;
        located.subtrees.base_dir = std::filesystem::absolute(path).parent_path().string();
        return parse_csg(data, path, out, warnings, located);
    }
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
