// Binding a statement's arguments to a module's parameters, and reading typed values, the way
// OpenSCAD's modules do: what they would silently ignore is ignored here too, with a warning.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/math.h"
#include "core/status.h"
#include "importers/openscad/csg_parser.h"

namespace csgray::openscad {

// What reading a node needs besides its statement: the file name for locations, the caller's
// warning list, and the limits its sizes are checked against.
struct ReadContext {
    const std::string& file;
    Diagnostics* warnings;  // may be null
    Limits limits;

    SourceLocation at(int line, int col) const { return {file, line, col, {}}; }
    SourceLocation at(const Value& v) const { return at(v.line, v.col); }
    SourceLocation at(const Statement& s) const { return at(s.line, s.col); }
    void warn(SourceLocation where, std::string message) const {
        if (warnings) warnings->push_back(Diagnostic::warning(std::move(where), std::move(message)));
    }
};

class Arguments {
public:
    // `positional` are the parameters positional arguments fill, in order; `named_only` may only
    // be given by name. `$`-variables are always accepted (bound under their name, e.g. "$fn",
    // for the faceted fidelity); any other name or a surplus positional argument is reported as
    // ignored.
    Arguments(const Statement& s, std::vector<std::string_view> positional,
              std::vector<std::string_view> named_only, const ReadContext& diag);

    // The value bound to `name`, or null. Of duplicates the last one wins, as in OpenSCAD.
    const Value* get(std::string_view name) const;
    // The number bound to `name`, or nullopt when absent or not a number.
    std::optional<double> number(std::string_view name) const;
    // True only for the boolean `true`: OpenSCAD ignores `center = 1`.
    bool flag(std::string_view name) const;

private:
    std::vector<std::pair<std::string_view, const Value*>> bound_;
};

// Exactly three numbers.
std::optional<Vec3> as_vec3(const Value& v);

// A number for a message: "3", "-1", "1e+300", "0.5", "inf".
std::string format_number(double x);

}  // namespace csgray::openscad
