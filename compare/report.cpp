#include "compare/report.h"

#include <filesystem>

#include "compare/heat_map.h"
#include "compare/report_files.h"
#include "core/atomic_file.h"
#include "core/frame_io.h"

namespace csgray::compare {

std::string renderer_image(const Report& r, size_t i) {
    std::string safe;
    for (char c : r.renderers[i].name) safe += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
    return "render-" + std::to_string(i) + "-" + safe + ".png";
}

std::string pair_image(size_t pair, const std::string& kind) { return "pair-" + std::to_string(pair) + "-" + kind + ".png"; }

bool pair_has_ids(const PairResult& p) { return p.tolerance.max_wrong_ids >= 0; }

bool Report::pass() const {
    for (const PairResult& p : pairs)
        if (!p.diff.within_tolerance()) return false;
    return true;
}

std::string Report::summary(const std::string& dir) const {
    size_t good = 0;
    const PairResult* first_bad = nullptr;
    for (const PairResult& p : pairs) {
        if (p.diff.within_tolerance()) ++good;
        else if (!first_bad) first_bad = &p;
    }
    std::string s = pass() ? "agree: " : "DIFFER: ";
    s += std::to_string(good) + "/" + std::to_string(pairs.size()) + " pairs within tolerance";
    if (first_bad)
        s += "; " + renderers[first_bad->a].name + " vs " + renderers[first_bad->b].name + ": " +
             first_bad->diff.violations.front();
    s += " (report: " + (std::filesystem::path(dir) / "index.html").string() + ")";
    return s;
}

Status write_report(const std::string& dir, const Report& r) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return Status::error({dir}, "cannot create the report folder: " + ec.message());
    auto path = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
    for (size_t i = 0; i < r.renderers.size(); ++i)
        if (Status st = write_png(path(renderer_image(r, i)), r.renderers[i].frame); !st.ok) return st;
    for (size_t k = 0; k < r.pairs.size(); ++k) {
        const PairResult& p = r.pairs[k];
        const Frame& a = r.renderers[p.a].frame;
        const Frame& b = r.renderers[p.b].frame;
        if (Status st = write_png(path(pair_image(k, "hit")), hit_heat_map(p.diff, a, b)); !st.ok) return st;
        if (Status st = write_png(path(pair_image(k, "depth")), depth_heat_map(p.diff, p.tolerance.depth_limit)); !st.ok)
            return st;
        if (Status st = write_png(path(pair_image(k, "normal")), normal_heat_map(p.diff)); !st.ok) return st;
        if (pair_has_ids(p))
            if (Status st = write_png(path(pair_image(k, "ids")), id_heat_map(p.diff, a)); !st.ok) return st;
    }
    if (Status st = write_file_atomically(path("report.json"), report_json(r)); !st.ok) return st;
    return write_file_atomically(path("index.html"), report_html(r));
}

}  // namespace csgray::compare
