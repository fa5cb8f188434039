#include "importers/openscad/subtree.h"

#include <algorithm>

namespace csgray::openscad {

namespace {

class SubtreeSink : public StatementSink {
public:
    SubtreeSink(Subtree& out, const std::string& file, const Limits& limits)
        : out_(out), file_(file), limits_(limits) {}

    Status open(const Statement& s) override {
        ++depth_;
        if (Status lim = check_depth(limits_, depth_, {file_, s.line, s.col, {}}); !lim.ok) return lim;
        if (skip_depth_ > 0 || (s.modifiers & (kDisable | kBackground))) {
            ++skip_depth_;
            return Status::success();
        }
        if (Status lim = check_nodes(limits_, out_.nodes.size() + 1, {file_, s.line, s.col, {}}); !lim.ok) return lim;
        const uint32_t index = uint32_t(out_.nodes.size());
        if (!open_.empty()) out_.nodes[open_.back()].children.push_back(index);
        out_.nodes.push_back(SubtreeNode{s, {}});
        open_.push_back(index);
        return Status::success();
    }
    Status close(size_t) override {
        --depth_;
        if (skip_depth_ > 0) --skip_depth_;
        else open_.pop_back();
        return Status::success();
    }

private:
    Subtree& out_;
    const std::string& file_;
    const Limits& limits_;
    uint32_t depth_ = 0, skip_depth_ = 0;
    std::vector<uint32_t> open_;
};

bool name_is(std::string_view name, std::initializer_list<std::string_view> names) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The dimension a node makes by its kind alone; Unknown for operations, which take their
// children's.
Dimension own_dimension(const Statement& s) {
    const std::string_view n = s.name;
    if (name_is(n, {"cube", "sphere", "cylinder", "polyhedron", "linear_extrude", "rotate_extrude", "surface"}))
        return Dimension::Three;
    if (name_is(n, {"square", "circle", "polygon", "text", "offset", "projection"})) return Dimension::Two;
    if (n == "import") {
        for (const Argument& a : s.args) {
            if (a.name != "file" || a.value.kind != Value::Kind::String) continue;
            std::string ext = a.value.text.substr(std::min(a.value.text.size(), a.value.text.rfind('.') + 1));
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            if (name_is(ext, {"dxf", "svg"})) return Dimension::Two;
            if (name_is(ext, {"stl", "off", "amf", "3mf"})) return Dimension::Three;
        }
    }
    return Dimension::Unknown;
}

}  // namespace

Status parse_subtree(std::string_view text, const std::string& file, TextOrigin origin, int max_value_depth,
                     const Limits& limits, Subtree& out) {
    out = Subtree{};
    SubtreeSink sink(out, file, limits);
    Status st = parse_statements(text, file, max_value_depth, sink, nullptr, origin);
    if (!st.ok) return st;
    if (out.nodes.empty()) return Status::error({file}, "no statement to evaluate");
    return Status::success();
}

Dimension subtree_dimension(const Subtree& tree) {
    std::vector<Dimension> dim(tree.nodes.size(), Dimension::Unknown);
    for (size_t i = tree.nodes.size(); i-- > 0;) {
        const SubtreeNode& node = tree.nodes[i];
        dim[i] = own_dimension(node.statement);
        if (dim[i] != Dimension::Unknown) continue;
        for (uint32_t c : node.children)
            if (dim[c] != Dimension::Unknown) {
                dim[i] = dim[c];
                break;
            }
    }
    return dim[0];
}

}  // namespace csgray::openscad
