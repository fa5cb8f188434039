#include "core/status.h"

namespace csgray {

std::string SourceLocation::to_string() const {
    std::string s = file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    }
    if (!object.empty()) s += (s.empty() ? "" : ": ") + std::string("object '") + object + "'";
    return s;
}

std::string Status::to_string() const {
    if (ok) return "ok";
    std::string w = where.to_string();
    return w.empty() ? message : w + ": " + message;
}

std::string Diagnostic::to_string() const {
    std::string w = where.to_string();
    return w.empty() ? message : w + ": " + message;
}

}  // namespace csgray
