// The statements of a .csg file, handed one at a time, in file order, to a sink: open() when a
// statement's name and arguments are read, close() once its children are. Nesting lives in an
// explicit stack, never in the call stack, and only the statement being read is in memory, so
// a million-deep file is parsed in O(depth) space.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace csgray::openscad {

struct Value {
    enum class Kind : uint8_t { Undef, Bool, Number, String, Vector };
    Kind kind = Kind::Undef;
    bool boolean = false;
    int line = 0, col = 0;  // where the value starts (its sign, for negative numbers)
    double number = 0;
    std::string text;          // String
    std::vector<Value> items;  // Vector; nesting is bounded by the parser's max_value_depth
};

struct Argument {
    std::string_view name;  // empty for a positional argument; views the source text
    int line = 0, col = 0;  // the name, or the value when positional
    Value value;
};

enum Modifier : uint8_t {
    kDisable = 1,     // *  not instantiated at all
    kBackground = 2,  // %  shown in preview only, never part of the model
    kHighlight = 4,   // #  part of the model, only shown differently
    kRoot = 8,        // !  this subtree alone is the model
};

struct Statement {
    std::string_view name;  // views the source text
    int line = 0, col = 0;  // of the name
    size_t begin = 0;       // byte offset of the name in the parsed text
    uint8_t modifiers = 0;
    std::vector<Argument> args;
};

class StatementSink {
public:
    virtual ~StatementSink() = default;
    // A failed Status stops the parse and is returned from parse_statements.
    virtual Status open(const Statement& s) = 0;
    // The most recently opened statement that is still open; `end` is the byte offset just past
    // its last character (its `;` or `}`), so text[begin, end) is the statement with its body.
    virtual Status close(size_t end) = 0;
};

// Where a text starts in its file: a statement cut out of a .csg is parsed on its own, yet its
// locations stay those of the file.
struct TextOrigin {
    int line = 1, col = 1;
};

// Parses `text` (which the Statements view into), reporting the first syntax error located at
// its token; opens and closes are balanced when it succeeds. Ignored constructs (assignments)
// are reported in `warnings` when given.
Status parse_statements(std::string_view text, const std::string& file, int max_value_depth,
                        StatementSink& sink, Diagnostics* warnings, TextOrigin origin = {});

// The same statements with their arguments left unread (Statement::args stays empty): a scan
// many times faster than parse_statements, for a first pass that needs only names, modifiers and
// extents. A syntax error inside arguments is not seen; parse_statements finds it.
Status scan_statements(std::string_view text, const std::string& file, int max_value_depth, StatementSink& sink,
                       TextOrigin origin = {});

}  // namespace csgray::openscad
