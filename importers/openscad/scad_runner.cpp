#include "importers/openscad/scad_runner.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include "core/child_process.h"
#include "core/limits.h"
#include "core/scratch_dir.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/stl_reader.h"

namespace csgray::openscad {

namespace {

namespace fs = std::filesystem;

const char* const kInstallHint =
    "openscad is needed to read .scad files; install it (Debian/Ubuntu: apt-get install openscad) "
    "or name the program with --openscad PATH";

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

struct RunResult {
    int exit_code = -1;  // -1: killed by a signal
    std::string std_err;
};

// Runs `argv` (core/child_process.h), stdout and stderr into files of `scratch`, and turns every
// way it can fail to start or finish into an error naming `for_file`.
Status run_program(const std::vector<std::string>& argv, const ScratchDir& scratch, int timeout_seconds,
                   const std::string& for_file, RunResult& r) {
    ChildProcess child;
    child.argv = argv;
    child.stdout_path = scratch.file("stdout.txt");
    child.stderr_path = scratch.file("stderr.txt");
    child.timeout_seconds = timeout_seconds;
    ChildResult run = run_child(child);
    switch (run.outcome) {
        case ChildResult::Outcome::NotFound:
            return Status::error({for_file}, "cannot run '" + argv[0] + "' (" + run.error + "): " + kInstallHint);
        case ChildResult::Outcome::SpawnFailed:
            return Status::error({for_file}, "cannot run '" + argv[0] + "': " + run.error);
        case ChildResult::Outcome::TimedOut:
            return Status::error({for_file}, "openscad did not finish within " + std::to_string(timeout_seconds) +
                                                 " s and was stopped");
        case ChildResult::Outcome::Exited:
        case ChildResult::Outcome::Killed:
            break;
    }
    r.exit_code = run.outcome == ChildResult::Outcome::Exited ? run.exit_code : -1;
    r.std_err = read_text(child.stderr_path);
    return Status::success();
}

// "... in file x.scad, line 3" / "... in file \"x.scad\", line 3: ..." -> file and line; the file
// is the user's own path when openscad names the same file (it prints it relative to the cwd).
SourceLocation locate(const std::string& message, const std::string& scad_path) {
    SourceLocation where{scad_path, 0, 0, {}};
    size_t at = message.rfind("in file ");
    if (at == std::string::npos) return where;
    size_t p = at + 8;
    std::string file;
    if (p < message.size() && message[p] == '"') {
        size_t q = message.find('"', p + 1);
        if (q == std::string::npos) return where;
        file = message.substr(p + 1, q - p - 1);
        p = q + 1;
    } else {
        size_t q = message.find(',', p);
        if (q == std::string::npos) return where;
        file = message.substr(p, q - p);
        p = q;
    }
    size_t l = message.find("line ", p);
    if (l == std::string::npos || l > p + 3) return where;
    int line = std::atoi(message.c_str() + l + 5);
    if (fs::path(file).filename() != fs::path(scad_path).filename()) where.file = file;  // an included file
    where.line = line;
    return where;
}

// OpenSCAD's WARNING / ERROR / DEPRECATED lines, in order; the first ERROR is returned in
// `first_error` (ok when there was none).
void relay_messages(const std::string& std_err, const std::string& scad_path, Diagnostics* warnings,
                    Status& first_error) {
    std::istringstream in(std_err);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        bool is_error = line.rfind("ERROR: ", 0) == 0;
        bool is_warning = line.rfind("WARNING: ", 0) == 0 || line.rfind("DEPRECATED: ", 0) == 0;
        if (!is_error && !is_warning) continue;
        // Re-reading its own export, openscad 2021.01 complains about the import() argument it
        // wrote itself; that says nothing about the user's program.
        if (line.find("variable timestamp not specified as parameter") != std::string::npos) continue;
        SourceLocation at = locate(line, scad_path);
        if (is_error && first_error.ok) first_error = Status::error(std::move(at), "openscad: " + line);
        else if (warnings) warnings->push_back(Diagnostic::warning(std::move(at), "openscad: " + line));
    }
}

std::string tail(const std::string& s, size_t n = 2000) { return s.size() <= n ? s : "..." + s.substr(s.size() - n); }

// Meshes of evaluated subtrees, keyed by the program, the subtree's text and the identity of
// every file it reads: the same hull() in several models, or twice in one, runs openscad once
// per process, and a changed import()ed file (the viewer reloads) is evaluated again.
struct CachedMesh {
    TriangleMesh mesh;
    bool two_d = false;  // openscad made 2D geometry of it (the mesh is empty)
};
struct MeshCache {
    std::mutex mutex;
    std::unordered_map<std::string, CachedMesh> meshes;
    ScadCacheStats stats;
};
MeshCache& cache() {
    static MeshCache c;
    return c;
}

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

// A 2D subtree beside 3D ones: OpenSCAD 2021.01 warns ("Mixing 2D and 3D objects is not
// supported") and treats it as empty geometry; so does csgray, and counts it in `two_d`.
struct TwoD {
    size_t count = 0;
    SourceLocation first;
    std::string first_name;
};

// One unsupported subtree: written out as a .csg in the scratch folder, with the files it reads
// named by absolute paths, and exported as STL.
Status evaluate_subtree(const std::string& program, const ScratchDir& scratch, const std::string& scad_path,
                        const ScadOptions& options, Diagnostics* warnings, int& counter, std::string_view source,
                        const SourceLocation& where, TriangleMesh& mesh, TwoD& two_d) {
    std::vector<std::string> files;
    const std::string text = absolute_file_arguments(source, fs::absolute(scad_path).parent_path(), files);
    std::string key = program + '\n' + cache_key(text);
    for (const std::string& f : files) key += "\nreads " + f + " " + file_identity(f);
    const std::string name = "'" + std::string(source.substr(0, source.find('('))) + "'";
    auto note_2d = [&] {
        // The export has no .scad lines; the call is found in the .scad text where it is
        // unambiguous, else the warning says which lines it may be.
        SourceLocation at = where;
        std::string which;
        const std::vector<int> lines = scad_lines_calling(scad_path, name.substr(1, name.size() - 2));
        if (!lines.empty()) {
            at = SourceLocation{scad_path, lines[0], 0, {}};
            if (lines.size() > 1) {
                which = " (one of the calls at lines";
                for (size_t i = 0; i < lines.size() && i < 8; ++i) which += (i ? ", " : " ") + std::to_string(lines[i]);
                which += lines.size() > 8 ? ", ...)" : ")";
            }
        } else {
            which = " (called from an included file or library; located in the exported .csg)";
        }
        if (two_d.count++ == 0) two_d.first = at, two_d.first_name = name;
        if (warnings)
            warnings->push_back(Diagnostic::warning(at, name + which + " makes 2D geometry beside 3D objects; ignored, as "
                                                  "OpenSCAD 2021.01 does (\"Mixing 2D and 3D objects is not "
                                                  "supported\")"));
    };
    {
        std::lock_guard<std::mutex> lock(cache().mutex);
        auto it = cache().meshes.find(key);
        if (it != cache().meshes.end()) {
            ++cache().stats.reused;
            // Cached under this call's limits or others': checked again against this call's.
            if (Status lim = check_mesh_triangles(options.limits, it->second.mesh.triangles.size(), where); !lim.ok)
                return lim;
            mesh = it->second.mesh;
            if (it->second.two_d) note_2d();
            return Status::success();
        }
    }
    const std::string n = std::to_string(counter++);
    const std::string sub_csg = scratch.file("sub" + n + ".csg"), sub_stl = scratch.file("sub" + n + ".stl");
    {
        std::ofstream f(sub_csg, std::ios::binary);
        f << text << '\n';
        if (!f) return Status::error(where, "cannot write a temporary file " + sub_csg);
    }
    RunResult r;
    // Binary STL keeps float precision; openscad's ASCII STL prints only 6 significant digits.
    Status st = run_program({program, "--export-format", "binstl", "-o", sub_stl, sub_csg}, scratch,
                            options.timeout_seconds, scad_path, r);
    if (!st.ok) return Status::error(where, st.message);
    if (r.std_err.find("not a 3D object") != std::string::npos) {
        mesh = TriangleMesh{};
        note_2d();
        std::lock_guard<std::mutex> lock(cache().mutex);
        ++cache().stats.evaluated;
        cache().meshes.emplace(key, CachedMesh{mesh, true});
        return Status::success();
    }
    // Its messages have no .scad line (the text is the export), so they are located at the statement.
    Status err;
    Diagnostics sub_warnings;
    relay_messages(r.std_err, "", &sub_warnings, err);
    if (!err.ok) return Status::error(where, "evaluating " + name + ": " + err.message);
    if (warnings)
        for (const Diagnostic& w : sub_warnings) warnings->push_back(Diagnostic::warning(where, w.message));
    mesh = TriangleMesh{};
    if (r.std_err.find("top level object is empty") == std::string::npos) {
        if (r.exit_code != 0 || !fs::exists(sub_stl))
            return Status::error(where, "openscad failed to evaluate " + name + " (exit status " +
                                            std::to_string(r.exit_code) + "): " + tail(r.std_err));
        StlReadOptions stl;
        stl.limits = options.limits;
        st = read_stl_file(sub_stl, mesh, stl);
        if (!st.ok) return Status::error(where, "reading openscad's mesh of " + name + ": " + st.to_string());
    }
    std::lock_guard<std::mutex> lock(cache().mutex);
    ++cache().stats.evaluated;
    cache().meshes.emplace(key, CachedMesh{mesh, false});
    return Status::success();
}

}  // namespace

ScadCacheStats scad_cache_stats() {
    std::lock_guard<std::mutex> lock(cache().mutex);
    return cache().stats;
}

Status read_scad_file(const std::string& path, Tree& out, Diagnostics* warnings,
                      const ScadOptions& options) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return Status::error({path}, "cannot open: no such file");
    ScratchDir scratch;
    Status st = scratch.create("csgray-scad");
    if (!st.ok) return Status::error({path}, st.message);
    const std::string program = options.openscad.empty() ? "openscad" : options.openscad;
    const std::string csg = scratch.file("model.csg");  // absolute: openscad resolves -o oddly
    std::vector<std::string> argv{program, "-o", csg};
    for (const std::string& d : options.defines) {
        argv.push_back("-D");
        argv.push_back(d);
    }
    argv.push_back(path);
    RunResult r;
    st = run_program(argv, scratch, options.timeout_seconds, path, r);
    if (!st.ok) return st;
    Status err;
    relay_messages(r.std_err, path, warnings, err);
    if (!err.ok) {
        // openscad parses -D definitions as lines appended to the file, so an error in one is
        // reported past the file's last line; that line number would only mislead.
        if (!options.defines.empty() && err.where.file == path && err.where.line > 0) {
            const std::string text = read_text(path);
            const int lines = int(std::count(text.begin(), text.end(), '\n')) + (text.empty() || text.back() == '\n' ? 0 : 1);
            if (err.where.line > lines) {
                err.where.line = 0;
                err.message += " (past the end of the file: in one of the -D definitions)";
            }
        }
        return err;
    }
    if (r.exit_code != 0 || !fs::exists(csg))
        return Status::error({path}, "openscad failed (exit status " + std::to_string(r.exit_code) +
                                         "): " + tail(r.std_err));
    const std::string data = read_text(csg);
    CsgReadOptions csg_options;
    csg_options.fidelity = options.fidelity;
    csg_options.limits = options.limits;
    int counter = 0;
    TwoD two_d;
    csg_options.evaluate_subtree = [&](std::string_view source, const SourceLocation& where, TriangleMesh& mesh) {
        return evaluate_subtree(program, scratch, path, options, warnings, counter, source, where,
                                mesh, two_d);
    };
    st = parse_csg(data, path + " (exported .csg)", out, warnings, csg_options);
    if (st.ok && out.empty() && two_d.count > 0)
        return Status::error(two_d.first, "every object of the model makes 2D geometry (the first: " + two_d.first_name +
                                              "); csgray renders 3D models only (extrude it, e.g. with linear_extrude())");
    return st;
}

}  // namespace csgray::openscad
