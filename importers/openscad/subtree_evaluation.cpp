#include "importers/openscad/subtree_evaluation.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "core/path_argument.h"
#include "core/progress_line.h"
#include "core/scratch_dir.h"
#include "importers/openscad/csg_arguments.h"
#include "importers/openscad/openscad_run.h"
#include "importers/openscad/stl_reader.h"
#include "importers/openscad/subtree_disk_cache.h"
#include "importers/openscad/subtree_eval.h"

namespace csgray::openscad {

namespace {

namespace fs = std::filesystem;

// One evaluated subtree, as every later load of the same text (and the same files) reuses it.
struct CachedResult {
    EvaluatedSubtree result;
    Diagnostics warnings;  // what evaluating it said, replayed on every use
    bool two_d = false;    // 2D geometry: ignored beside 3D objects
    bool by_openscad = false;
    std::string fallback_reason;
    bool from_disk = false;
};

// Keyed by the program, the subtree's text and the identity of every file it reads: the same
// hull() in several models, or twice in one, is evaluated once per process, and a changed
// import()ed file (the viewer reloads) is evaluated again.
struct ResultCache {
    std::mutex mutex;
    std::unordered_map<std::string, CachedResult> results;
    ScadCacheStats stats;
};
ResultCache& cache() {
    static ResultCache c;
    return c;
}

// Part of every subtree's cache key, so that results a previous csgray stored on disk are not
// served once the in-process evaluation gives other meshes. Bump it with any such change.
// 2: zipped AMF and nested <svg> read in-process; a thin polyhedron slab is no longer "no volume".
constexpr int kEvaluatorVersion = 2;

// The subtree's text with whitespace outside string literals collapsed: the export indents a
// module's body by its nesting depth, so the same hull() called at two depths differs only there.
std::string cache_key(std::string_view source) {
    std::string key;
    key.reserve(source.size());
    bool in_string = false, space = false;
    for (size_t i = 0; i < source.size(); ++i) {
        char c = source[i];
        if (in_string) {
            key += c;
            if (c == '\\' && i + 1 < source.size()) key += source[++i];
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            space = true;
            continue;
        }
        if (space && !key.empty()) key += ' ';
        space = false;
        key += c;
        if (c == '"') in_string = true;
    }
    return key;
}

// A character of an OpenSCAD identifier ($fn and the like included).
bool identifier_char(char c) { return std::isalnum((unsigned char)c) || c == '_' || c == '$'; }

// The subtree's text with every `file = "..."` argument (import(), surface()) made absolute, and
// those files in `files`. The export writes these paths as the program gave them, relative to
// the main .scad's folder (also for calls inside libraries: openscad rewrites them so), but the
// subtree is evaluated from a .csg in the scratch folder, where they would not resolve.
std::string absolute_file_arguments(std::string_view source, const fs::path& scad_dir, std::vector<std::string>& files) {
    std::string out;
    out.reserve(source.size());
    size_t copied = 0;
    for (size_t at = source.find("file"); at != std::string_view::npos; at = source.find("file", at + 4)) {
        if ((at > 0 && identifier_char(source[at - 1])) || (at + 4 < source.size() && identifier_char(source[at + 4])))
            continue;
        size_t p = at + 4;
        while (p < source.size() && (source[p] == ' ' || source[p] == '\t')) ++p;
        if (p >= source.size() || source[p] != '=') continue;
        ++p;
        while (p < source.size() && (source[p] == ' ' || source[p] == '\t')) ++p;
        if (p >= source.size() || source[p] != '"') continue;
        const size_t open = p;
        std::string name;
        for (++p; p < source.size() && source[p] != '"'; ++p) {
            if (source[p] == '\\' && p + 1 < source.size()) ++p;
            name += source[p];
        }
        if (p >= source.size()) break;  // unterminated: leave the text to openscad's own error
        fs::path path(name);
        const std::string full = path.is_absolute() ? name : (scad_dir / path).lexically_normal().string();
        files.push_back(full);
        out.append(source.substr(copied, open - copied));
        out += '"';
        for (char c : full) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        out += '"';
        copied = p + 1;
        at = p;
    }
    out.append(source.substr(copied));
    return out;
}

// What the cache must notice of a file the subtree reads: its size, modification time and a
// hash of its bytes (openscad's own `timestamp` argument has whole seconds only, so a file
// rewritten within the same second, or with its time restored, would look unchanged).
std::string file_identity(const std::string& path) {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) return "missing";
    const auto mtime = fs::last_write_time(path, ec).time_since_epoch().count();
    const std::string bytes = read_text(path);
    return std::to_string(size) + ":" + std::to_string(mtime) + ":" +
           std::to_string(std::hash<std::string_view>{}(bytes));
}

// Lines of the .scad file (1-based) where `name(` is called, outside comments and strings.
std::vector<int> scad_lines_calling(const std::string& scad_path, const std::string& name) {
    std::vector<int> lines;
    const std::string text = read_text(scad_path);
    int line = 1;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\n') {
            ++line;
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
                if (text[i] == '\n') ++line;
            ++i;
        } else if (c == '"') {
            for (++i; i < text.size() && text[i] != '"'; ++i) {
                if (text[i] == '\\') ++i;
                else if (text[i] == '\n') ++line;
            }
        } else if (text.compare(i, name.size(), name) == 0 && (i == 0 || !identifier_char(text[i - 1]))) {
            size_t j = i + name.size();
            while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
            if (j < text.size() && text[j] == '(' && (lines.empty() || lines.back() != line)) lines.push_back(line);
            i += name.size() - 1;
        }
    }
    return lines;
}


std::string statement_name(std::string_view source) {
    size_t end = 0;
    while (end < source.size() && identifier_char(source[end])) ++end;
    return "'" + std::string(source.substr(0, end)) + "'";
}

}  // namespace

ScadCacheStats scad_cache_stats() {
    std::lock_guard<std::mutex> lock(cache().mutex);
    return cache().stats;
}

struct SubtreeEvaluation::Impl {
    SubtreeEvaluationOptions options;
    std::string display_file;
    int max_value_depth = 64;
    std::mutex scratch_mutex;
    ScratchDir scratch;  // created when the first subtree needs openscad
    bool scratch_ready = false;
    std::atomic<int> counter{0};

    struct Keyed {
        std::string key;
        std::string text;  // the source with import()/surface() paths made absolute
    };
    // Per load, each file read by import()/surface() is hashed once however many subtrees
    // read it (a model importing one big STL a hundred times must not hash it 200 times).
    std::mutex identity_mutex;
    std::unordered_map<std::string, std::string> identities;
    std::string identity_of(const std::string& path) {
        std::lock_guard<std::mutex> lock(identity_mutex);
        auto it = identities.find(path);
        if (it == identities.end()) it = identities.emplace(path, file_identity(path)).first;
        return it->second;
    }

    // Where in the .scad a statement of the export was called: the export has no .scad lines, so
    // the call is found in the .scad text where it is unambiguous; `which` says which lines it may
    // be otherwise. The .scad is scanned once per statement name and load.
    std::mutex calls_mutex;
    std::unordered_map<std::string, std::vector<int>> calls;
    SourceLocation locate_call(const std::string& name, const SourceLocation& where, std::string* which) {
        if (options.scad_path.empty()) return where;
        std::vector<int> lines;
        {
            std::lock_guard<std::mutex> lock(calls_mutex);
            auto it = calls.find(name);
            if (it == calls.end()) it = calls.emplace(name, scad_lines_calling(options.scad_path, name)).first;
            lines = it->second;
        }
        if (lines.empty()) {
            if (which) *which = " (called from an included file or library; located in the exported .csg)";
            return where;
        }
        if (which && lines.size() > 1) {
            *which = " (one of the calls at lines";
            for (size_t i = 0; i < lines.size() && i < 8; ++i) *which += (i ? ", " : " ") + std::to_string(lines[i]);
            *which += lines.size() > 8 ? ", ...)" : ")";
        }
        return SourceLocation{options.scad_path, lines[0], 0, {}};
    }

    Keyed key_of(std::string_view source) {
        std::vector<std::string> files;
        Keyed k;
        k.text = absolute_file_arguments(source, fs::absolute(options.base_dir.empty() ? "." : options.base_dir), files);
        k.key = "evaluator " + std::to_string(kEvaluatorVersion) + '\n' +
                (options.openscad_fallback ? options.openscad.program() : std::string("-")) + '\n' + cache_key(k.text);
        for (const std::string& f : files) k.key += "\nreads " + f + " " + identity_of(f);
        return k;
    }

    Status with_openscad(const std::string& text, const SourceLocation& where, CachedResult& out);
    // From the disk cache, else evaluate_fresh (whose slow results are stored there).
    Status evaluate_now(const Keyed& k, const SourceLocation& where, CachedResult& out);
    Status evaluate_fresh(const Keyed& k, const SourceLocation& where, CachedResult& out);
};

// A subtree csgray cannot evaluate: written out as a .csg in the scratch folder (files it reads
// named by absolute paths) and exported by openscad as binary STL (ASCII has 6 digits only).
Status SubtreeEvaluation::Impl::with_openscad(const std::string& text, const SourceLocation& where, CachedResult& out) {
    {
        std::lock_guard<std::mutex> lock(scratch_mutex);
        if (!scratch_ready) {
            Status st = scratch.create("csgray-subtree");
            if (!st.ok) return Status::error(where, st.message);
            scratch_ready = true;
        }
    }
    const std::string name = statement_name(text);
    const std::string n = "sub" + std::to_string(counter++);
    const std::string sub_csg = scratch.file(n + ".csg"), sub_stl = scratch.file(n + ".stl");
    {
        std::ofstream f(sub_csg, std::ios::binary);
        f << text << '\n';
        if (!f) return Status::error(where, "cannot write a temporary file " + sub_csg);
    }
    RunResult r;
    // A subtree's run is a CGAL render like the openscad backend's (NopSCADlib's round_3D: 90-300 s
    // of openscad's minkowski), so it gets as long unless --openscad-timeout says otherwise.
    const int timeout = options.openscad.timeout_chosen ? options.openscad.timeout_seconds
                                                        : std::max(options.openscad.timeout_seconds, kRenderTimeoutSeconds);
    Status st = run_program({options.openscad.program(), "--export-format", "binstl", "-o", path_argument(sub_stl), path_argument(sub_csg)}, scratch, n,
                            timeout, options.scad_path.empty() ? display_file : options.scad_path, r);
    if (!st.ok) return Status::error(where, st.message);
    out.by_openscad = true;
    if (r.std_err.find("not a 3D object") != std::string::npos) {
        out.two_d = true;
        out.result.kind = EvaluatedSubtree::Kind::TwoD;
        return Status::success();
    }
    // Its messages have no .scad line (the text is the export), so they are located at the statement.
    Status err;
    Diagnostics sub_warnings;
    relay_messages(r.std_err, "", &sub_warnings, err);
    if (!err.ok) return Status::error(where, "evaluating " + name + ": " + err.message);
    for (Diagnostic& w : sub_warnings) out.warnings.push_back(Diagnostic::warning(where, std::move(w.message)));
    if (r.std_err.find("top level object is empty") != std::string::npos) return Status::success();
    if (r.exit_code != 0 || !fs::exists(sub_stl))
        return Status::error(where, "openscad failed to evaluate " + name + " (exit status " + std::to_string(r.exit_code) +
                                        "): " + tail(r.std_err));
    // A full TMPDIR cuts the export short: that is an error, not a smaller mesh.
    if (Status cut = check_binary_stl_export(options.openscad.program(), sub_stl, name); !cut.ok)
        return Status::error(where, cut.message);
    StlReadOptions stl;
    stl.limits = options.limits;
    TriangleMesh mesh;
    st = read_stl_file(sub_stl, mesh, stl);
    std::error_code ec;
    fs::remove(sub_stl, ec);
    fs::remove(sub_csg, ec);
    if (!st.ok) return Status::error(where, "reading openscad's mesh of " + name + ": " + st.to_string());
    if (!mesh.triangles.empty()) {
        out.result.kind = EvaluatedSubtree::Kind::Solid;
        out.result.parts.push_back(std::move(mesh));
    }
    return Status::success();
}

Status SubtreeEvaluation::Impl::evaluate_now(const Keyed& k, const SourceLocation& where, CachedResult& out) {
    DiskCachedSubtree disk;
    if (load_cached_subtree(options.disk_cache_dir, k.key, disk)) {
        out.result = std::move(disk.result);
        out.warnings = std::move(disk.warnings);
        out.two_d = disk.two_d;
        out.by_openscad = disk.by_openscad;
        out.fallback_reason = std::move(disk.fallback_reason);
        out.from_disk = true;
        return Status::success();
    }
    const auto start = std::chrono::steady_clock::now();
    Status st = evaluate_fresh(k, where, out);
    if (st.ok && !out.two_d &&
        (out.by_openscad ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= kDiskCacheMinSeconds))
        store_cached_subtree(options.disk_cache_dir, k.key,
                             DiskCachedSubtree{out.result, out.warnings, out.two_d, out.by_openscad, out.fallback_reason});
    return st;
}

Status SubtreeEvaluation::Impl::evaluate_fresh(const Keyed& k, const SourceLocation& where, CachedResult& out) {
    Subtree tree;
    Status st = parse_subtree(k.text, display_file, TextOrigin{where.line, where.column}, max_value_depth, options.limits, tree);
    if (!st.ok) return st;
    if (subtree_dimension(tree) == Dimension::Two) {
        out.two_d = true;  // ignored beside 3D objects: nothing to mesh
        out.result.kind = EvaluatedSubtree::Kind::TwoD;
        return Status::success();
    }
    ReadContext diag{display_file, &out.warnings, options.limits};
    InProcessContext context{diag, options.base_dir, options.mesh_boolean};
    bool handled = false;
    std::string unsupported;
    st = evaluate_in_process(tree, context, out.result, handled, unsupported);
    if (!st.ok) return st;
    if (handled) {
        out.two_d = out.result.kind == EvaluatedSubtree::Kind::TwoD;
        return Status::success();
    }
    out = CachedResult{};
    out.fallback_reason = unsupported;
    if (!options.openscad_fallback)
        return Status::error(where, "csgray cannot evaluate " + unsupported + " itself, and no openscad is set to evaluate it");
    return with_openscad(k.text, where, out);
}

SubtreeEvaluation::SubtreeEvaluation(SubtreeEvaluationOptions options, std::string display_file, int max_value_depth)
    : impl_(std::make_unique<Impl>()) {
    impl_->options = std::move(options);
    impl_->display_file = std::move(display_file);
    impl_->max_value_depth = max_value_depth;
}

SubtreeEvaluation::~SubtreeEvaluation() = default;

Status SubtreeEvaluation::prepare(const std::vector<PendingSubtree>& subtrees, bool has_3d_primitives) {
    const auto start = std::chrono::steady_clock::now();
    // A model of 2D objects only is refused before anything is evaluated.
    if (!has_3d_primitives && !subtrees.empty()) {
        bool all_2d = true;
        for (const PendingSubtree& p : subtrees) {
            Subtree tree;
            if (!parse_subtree(p.source, impl_->display_file, TextOrigin{p.where.line, p.where.column}, impl_->max_value_depth,
                              impl_->options.limits, tree).ok ||
                subtree_dimension(tree) != Dimension::Two) {
                all_2d = false;
                break;
            }
        }
        if (all_2d) {
            const std::string name = statement_name(subtrees[0].source);
            const SourceLocation at = impl_->locate_call(name.substr(1, name.size() - 2), subtrees[0].where, nullptr);
            return Status::error(at, "every object of the model makes 2D geometry (the first: " + name +
                                         "); csgray renders 3D models only (extrude it, e.g. with linear_extrude())");
        }
    }
    // Distinct subtrees not yet cached, evaluated by a pool of threads; openscad runs (each its
    // own process) overlap with in-process work the same way.
    struct Task {
        Impl::Keyed keyed;
        SourceLocation where;
        CachedResult result;
        Status status;
    };
    std::vector<Task> tasks;
    {
        std::unordered_map<std::string, bool> seen;
        std::lock_guard<std::mutex> lock(cache().mutex);
        for (const PendingSubtree& p : subtrees) {
            Impl::Keyed k = impl_->key_of(p.source);
            if (!seen.emplace(k.key, true).second) continue;
            if (cache().results.count(k.key)) {
                ++stats_.reused;
                continue;
            }
            tasks.push_back(Task{std::move(k), p.where, {}, Status::success()});
        }
    }
    unsigned threads = impl_->options.threads ? impl_->options.threads : std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<size_t>(threads, tasks.size()));
    std::atomic<size_t> next{0}, finished{0};
    auto work = [&] {
        for (size_t t; (t = next++) < tasks.size(); ++finished)
            tasks[t].status = impl_->evaluate_now(tasks[t].keyed, tasks[t].where, tasks[t].result);
    };
    {
        ProgressLine line(impl_->options.progress && !tasks.empty(), [&](double seconds) {
            const size_t done = finished;
            return format_text("csgray: evaluating %zu subtree(s) of %s: %zu done, %.1f s%s", tasks.size(),
                               impl_->display_file.c_str(), done, seconds, progress_estimate(seconds, done, tasks.size()).c_str());
        });
        if (threads <= 1) {
            work();
        } else {
            std::vector<std::thread> pool;
            for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
            for (std::thread& t : pool) t.join();
        }
    }
    stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The first error in file order is the load's error; every success is cached.
    std::lock_guard<std::mutex> lock(cache().mutex);
    for (Task& t : tasks) {
        if (!t.status.ok) return t.status;
        if (t.result.from_disk) ++stats_.from_disk;
        else if (t.result.by_openscad) ++cache().stats.evaluated, ++stats_.openscad_runs;
        else if (!t.result.two_d) ++cache().stats.in_process;
        cache().results.emplace(t.keyed.key, std::move(t.result));
    }
    return Status::success();
}

Status SubtreeEvaluation::evaluate(std::string_view source, const SourceLocation& where, Diagnostics* warnings,
                                   EvaluatedSubtree& out) {
    const Impl::Keyed k = impl_->key_of(source);
    bool fresh = false;
    {
        std::lock_guard<std::mutex> lock(cache().mutex);
        fresh = !cache().results.count(k.key);
    }
    if (fresh) {  // not prepared (a caller without prepare()): evaluated here, alone
        CachedResult r;
        Status st = impl_->evaluate_now(k, where, r);
        if (!st.ok) return st;
        std::lock_guard<std::mutex> lock(cache().mutex);
        if (r.from_disk) ++stats_.from_disk;
        else if (r.by_openscad) ++cache().stats.evaluated, ++stats_.openscad_runs;
        else if (!r.two_d) ++cache().stats.in_process;
        cache().results.emplace(k.key, std::move(r));
    }
    std::lock_guard<std::mutex> lock(cache().mutex);
    const CachedResult& r = cache().results.at(k.key);
    if (!fresh) ++cache().stats.reused;
    size_t triangles = 0;
    for (const TriangleMesh& m : r.result.parts) triangles += m.triangles.size();
    // Cached under this load's limits or another's: checked again against this one's.
    if (Status lim = check_mesh_triangles(impl_->options.limits, triangles, where); !lim.ok) return lim;
    if (warnings) warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
    if (r.two_d) {
        ++stats_.two_d;
        if (warnings) {
            const std::string name = statement_name(source);
            std::string which;
            const SourceLocation at = impl_->locate_call(name.substr(1, name.size() - 2), where, &which);
            warnings->push_back(Diagnostic::warning(at, name + which + " makes 2D geometry beside 3D objects; ignored, as "
                                                                       "OpenSCAD 2021.01 does (\"Mixing 2D and 3D objects is "
                                                                       "not supported\")"));
        }
        out = EvaluatedSubtree{};
        return Status::success();
    }
    if (r.by_openscad) {
        ++stats_.by_openscad;
        if (stats_.first_fallback.empty()) stats_.first_fallback = r.fallback_reason;
    } else {
        ++stats_.in_process;
    }
    out = r.result;
    return Status::success();
}

}  // namespace csgray::openscad
