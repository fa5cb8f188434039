#include "importers/openscad/csg_arguments.h"

#include <algorithm>
#include <cstdio>

namespace csgray::openscad {

Arguments::Arguments(const Statement& s, std::vector<std::string_view> positional,
                     std::vector<std::string_view> named_only, const ReadContext& diag) {
    size_t next_positional = 0;
    for (const Argument& a : s.args) {
        if (a.name.empty()) {
            if (next_positional < positional.size()) {
                bound_.emplace_back(positional[next_positional++], &a.value);
            } else {
                diag.warn(diag.at(a.line, a.col),
                          "ignoring surplus positional argument of '" + std::string(s.name) + "'");
            }
            continue;
        }
        if (a.name[0] == '$') {  // $fn, $fa, $fs: only the faceted fidelity reads them
            bound_.emplace_back(a.name, &a.value);
            continue;
        }
        bool known = std::find(positional.begin(), positional.end(), a.name) != positional.end() ||
                     std::find(named_only.begin(), named_only.end(), a.name) != named_only.end();
        if (!known) {
            diag.warn(diag.at(a.line, a.col),
                      "ignoring unknown parameter '" + std::string(a.name) + "' of '" + std::string(s.name) + "'");
            continue;
        }
        bound_.emplace_back(a.name, &a.value);
    }
}

const Value* Arguments::get(std::string_view name) const {
    for (auto it = bound_.rbegin(); it != bound_.rend(); ++it)
        if (it->first == name) return it->second;
    return nullptr;
}

std::optional<double> Arguments::number(std::string_view name) const {
    const Value* v = get(name);
    if (v && v->kind == Value::Kind::Number) return v->number;
    return std::nullopt;
}

bool Arguments::flag(std::string_view name) const {
    const Value* v = get(name);
    return v && v->kind == Value::Kind::Bool && v->boolean;
}

std::optional<Vec3> as_vec3(const Value& v) {
    if (v.kind != Value::Kind::Vector || v.items.size() != 3) return std::nullopt;
    Vec3 r;
    for (int i = 0; i < 3; ++i) {
        if (v.items[i].kind != Value::Kind::Number) return std::nullopt;
        r[i] = v.items[i].number;
    }
    return r;
}

std::string format_number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
}

}  // namespace csgray::openscad
