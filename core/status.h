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

// [[nodiscard]]: a Status dropped on the floor is an error nobody hears of. Where ignoring one is
// deliberate, say why and cast it to void.
struct [[nodiscard]] Status {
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

// Something worth telling the user that does not stop the work (a warning), or an aside to
// one (a note). Kept apart from Status, which is only ever success or an error.
struct Diagnostic {
    enum class Severity { Warning, Note };
    Severity severity = Severity::Warning;
    SourceLocation where;
    std::string message;

    static Diagnostic warning(SourceLocation where, std::string message) {
        return Diagnostic{Severity::Warning, std::move(where), std::move(message)};
    }
    // Exact, but worth knowing (a shape kept as a fixed BRep instead of its parameters).
    static Diagnostic note(SourceLocation where, std::string message) {
        return Diagnostic{Severity::Note, std::move(where), std::move(message)};
    }
    // "file:line:col: message", without the severity: printers add "csgray: warning: ".
    std::string to_string() const;
};

// Where readers and writers append their diagnostics; a null `Diagnostics*` drops them.
using Diagnostics = std::vector<Diagnostic>;

}  // namespace csgray
