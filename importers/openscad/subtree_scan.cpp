#include "importers/openscad/subtree_scan.h"

#include "importers/openscad/csg_builder.h"
#include "importers/openscad/csg_parser.h"
#include "importers/openscad/torus_pattern.h"

namespace csgray::openscad {

namespace {

// A rotate_extrude and the first statements below it, read in full, for match_torus.
class TorusCollector : public StatementSink {
public:
    Statement extrude;
    std::vector<NestedStatement> body;

    Status open(const Statement& s) override {
        if (depth_++ == 0) {
            extrude = s;
        } else {
            body.push_back({depth_ - 1, s});
            // One statement past the pattern's size already rules it out: stop reading.
            if (body.size() > kTorusPatternMaxStatements) return Status::error({}, "not a torus");
        }
        return Status::success();
    }
    Status close(size_t) override {
        --depth_;
        return Status::success();
    }

private:
    uint32_t depth_ = 0;
};

class Scanner : public StatementSink {
public:
    Scanner(std::string_view text, const std::string& file, int max_value_depth, bool faceted, SubtreeScan& out)
        : text_(text), file_(file), max_value_depth_(max_value_depth), faceted_(faceted), out_(out) {}

    Status open(const Statement& s) override {
        if (skip_depth_ > 0) {
            ++skip_depth_;
            return Status::success();
        }
        if (s.modifiers & (kDisable | kBackground)) {
            // Never part of the model (a `%` root is rare enough to be evaluated when met).
            skip(s, false);
        } else if (is_csg_primitive(s.name)) {
            out_.has_3d_primitives = true;
            skip(s, false);
        } else if (!is_csg_operation(s.name)) {
            skip(s, true);
        }
        return Status::success();
    }

    Status close(size_t end) override {
        if (skip_depth_ == 0 || --skip_depth_ > 0 || !subtree_) return Status::success();
        const std::string_view source = text_.substr(begin_, end - begin_);
        if (name_ == "rotate_extrude" && !faceted_ && is_torus(source)) {
            out_.has_3d_primitives = true;  // the builder's own Torus primitive
            return Status::success();
        }
        out_.subtrees.push_back({source, {file_, line_, col_, {}}});
        return Status::success();
    }

private:
    std::string_view text_;
    const std::string& file_;
    int max_value_depth_;
    bool faceted_;
    SubtreeScan& out_;
    uint32_t skip_depth_ = 0;  // > 0 inside a statement whose body is not scanned
    bool subtree_ = false;      // that statement is a subtree to evaluate
    std::string_view name_;
    size_t begin_ = 0;
    int line_ = 0, col_ = 0;

    void skip(const Statement& s, bool subtree) {
        skip_depth_ = 1;
        subtree_ = subtree;
        name_ = s.name;
        begin_ = s.begin;
        line_ = s.line;
        col_ = s.col;
    }

    bool is_torus(std::string_view source) const {
        TorusCollector c;
        const Status st = parse_statements(source, file_, max_value_depth_, c, nullptr, TextOrigin{line_, col_});
        // A failure is a body too large for the pattern or a syntax error the full parse reports.
        return st.ok && match_torus(c.extrude, c.body, file_).has_value();
    }
};

}  // namespace

Status scan_subtrees(std::string_view text, const std::string& file, int max_value_depth, bool faceted,
                     SubtreeScan& out) {
    out = SubtreeScan{};
    if (text.find('!') != std::string_view::npos)
        return Status::error({file, 0, 0, {}}, "a root modifier (!): the full build pass decides what is the model");
    Scanner scanner(text, file, max_value_depth, faceted, out);
    return scan_statements(text, file, max_value_depth, scanner);
}

}  // namespace csgray::openscad
