// Errors travel as values with a location, so a bad file is reported as `file:line:col: message`
// and no component needs exceptions to unwind through deep recursion.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace csgray {

struct SourceLocation {
    std::string file;    // path as the user gave it
    int line = 0;        // 1-based; 0 when unknown
    int column = 0;      // 1-based; 0 when unknown
    std::string object;  // FreeCAD object name etc., when there is no line

    std::string to_string() const;
};

struct Status {
    bool ok = true;
    SourceLocation where;
    std::string message;

    static Status success() { return {}; }
    static Status error(SourceLocation where, std::string message) {
        return Status{false, std::move(where), std::move(message)};
    }
    // "file:line:col: message", the form compilers and editors understand.
    std::string to_string() const;
};

// A warning or note: something the user should know that did not stop the work (an approximated
// shape, a skipped object). Kept apart from Status so a warning is never mistaken for a failure.
struct Diagnostic {
    enum class Severity { Warning, Note };
    Severity severity = Severity::Warning;
    SourceLocation where;
    std::string message;

    static Diagnostic warning(SourceLocation where, std::string message) {
        return Diagnostic{Severity::Warning, std::move(where), std::move(message)};
    }
    // "file:line:col: message", as Status::to_string.
    std::string to_string() const;
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace csgray
