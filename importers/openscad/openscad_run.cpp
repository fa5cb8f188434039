#include "importers/openscad/openscad_run.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/child_process.h"

namespace csgray::openscad {

namespace {

namespace fs = std::filesystem;

const char* const kInstallHint =
    "openscad is needed to read .scad files; install it (Debian/Ubuntu: apt-get install openscad) "
    "or name the program with --openscad PATH";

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

}  // namespace

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

std::string tail(const std::string& s, size_t n) { return s.size() <= n ? s : "..." + s.substr(s.size() - n); }

Status run_program(const std::vector<std::string>& argv, const ScratchDir& scratch, const std::string& name,
                   int timeout_seconds, const std::string& for_file, RunResult& r) {
    ChildProcess child;
    child.argv = argv;
    child.stdout_path = scratch.file(name + ".stdout.txt");
    child.stderr_path = scratch.file(name + ".stderr.txt");
    child.timeout_seconds = timeout_seconds;
    ChildResult run = run_child(child);
    switch (run.outcome) {
        case ChildResult::Outcome::NotFound:
            return Status::error({for_file}, "cannot run '" + argv[0] + "' (" + run.error + "): " + kInstallHint);
        case ChildResult::Outcome::SpawnFailed:
            return Status::error({for_file}, "cannot run '" + argv[0] + "': " + run.error);
        case ChildResult::Outcome::TimedOut:
            return Status::error({for_file}, "openscad did not finish within " + std::to_string(timeout_seconds) +
                                                 " s and was stopped (raise the limit with --openscad-timeout SECONDS)");
        case ChildResult::Outcome::Exited:
        case ChildResult::Outcome::Killed:
            break;
    }
    r.exit_code = run.outcome == ChildResult::Outcome::Exited ? run.exit_code : -1;
    r.std_err = read_text(child.stderr_path);
    return Status::success();
}

namespace {

const char* const kFullDiskHint = " (is the disk or TMPDIR full?)";

}  // namespace

Status check_csg_export(const std::string& program, const std::string& csg_path, const std::string& std_err,
                        const std::string& for_file, std::string& text) {
    std::error_code ec;
    if (!fs::is_regular_file(csg_path, ec))
        return Status::error({for_file}, program + " exited 0 but wrote no export " + csg_path + ": " + tail(std_err, 600));
    text = read_text(csg_path);
    if (text.empty()) {
        // Newer openscad versions may write nothing for an empty model, but then they say so.
        if (std_err.find("top level object is empty") != std::string::npos) return Status::success();
        return Status::error({for_file}, program + " wrote an empty export " + csg_path +
                                             " without saying the model is empty" + kFullDiskHint);
    }
    if (text.back() != '\n')
        return Status::error({for_file}, program + "'s export " + csg_path + " is cut off (" + std::to_string(text.size()) +
                                             " bytes, without the final newline openscad ends it with)" + kFullDiskHint);
    return Status::success();
}

Status check_binary_stl_export(const std::string& program, const std::string& stl_path, const std::string& for_file) {
    std::error_code ec;
    const uintmax_t size = fs::file_size(stl_path, ec);
    if (ec) return Status::error({for_file}, program + " wrote no STL export " + stl_path + ": " + ec.message());
    if (size == 0) return Status::error({for_file}, program + " wrote an empty STL export " + stl_path + kFullDiskHint);
    if (size < 84)
        return Status::error({for_file}, program + "'s STL export " + stl_path + " is cut off: " + std::to_string(size) +
                                             " bytes, less than a binary STL's 84-byte header" + kFullDiskHint);
    std::string head(84, '\0');
    std::ifstream f(stl_path, std::ios::binary);
    if (!f.read(head.data(), 84))
        return Status::error({for_file}, "cannot read " + program + "'s STL export " + stl_path);
    uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, 4);  // little-endian, as are the machines csgray runs on
    const uint64_t want = 84 + uint64_t(n) * 50;
    if (size != want)
        return Status::error({for_file}, program + "'s STL export " + stl_path + " declares " + std::to_string(n) +
                                             " triangles (" + std::to_string(want) + " bytes) but has " +
                                             std::to_string(size) + " bytes" + (size < want ? kFullDiskHint : ""));
    return Status::success();
}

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

}  // namespace csgray::openscad
