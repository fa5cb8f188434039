#include "importers/openscad/openscad_stl_export.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/child_process.h"
#include "core/path_argument.h"
#include "core/scratch_dir.h"
#include "importers/openscad/openscad_run.h"
#include "importers/openscad/stl_reader.h"

namespace csgray::openscad {

namespace {

namespace fs = std::filesystem;

// The last ERROR lines openscad printed, or the tail of its output.
std::string openscad_complaint(const std::string& err) {
    std::istringstream in(err);
    std::string line, errors;
    while (std::getline(in, line))
        if (line.rfind("ERROR:", 0) == 0) errors += (errors.empty() ? "" : "; ") + line;
    if (!errors.empty()) return errors;
    return err.size() <= 600 ? err : "..." + err.substr(err.size() - 600);
}

}  // namespace

Status openscad_stl_mesh(const std::string& input, const OpenScadExportOptions& o, TriangleMesh& out, double& seconds) {
    ScratchDir scratch;
    if (Status st = scratch.create("csgray-openscad-stl"); !st.ok) return Status::error({input}, st.message);
    const std::string stl = scratch.file("model.stl"), err_path = scratch.file("stderr.txt");
    std::vector<std::string> argv{o.openscad.empty() ? "openscad" : o.openscad, "--export-format", "binstl", "-o", path_argument(stl)};
    for (const std::string& d : o.defines) argv.insert(argv.end(), {"-D", d});
    argv.push_back(path_argument(input));  // "-o.scad" is a file here, not an option

    ChildProcess child;
    child.argv = argv;
    // One file for both streams, so openscad's messages keep their order.
    child.stdout_path = child.stderr_path = err_path;
    child.timeout_seconds = o.timeout_seconds;
    ChildResult run = run_child(child);
    if (run.outcome == ChildResult::Outcome::NotFound || run.outcome == ChildResult::Outcome::SpawnFailed)
        return Status::error({input}, "cannot run '" + argv[0] + "' (" + run.error +
                                          "): the openscad renderer needs OpenSCAD (apt-get install openscad, or --openscad PATH)");
    if (run.outcome == ChildResult::Outcome::TimedOut)
        return Status::error({input}, "openscad did not finish within " + std::to_string(o.timeout_seconds) +
                                          " s and was stopped (raise the limit with --openscad-timeout SECONDS)");
    seconds = run.seconds;
    std::string err = read_text(err_path);
    const int code = run.outcome == ChildResult::Outcome::Exited ? run.exit_code : -1;
    if (code != 0 || !fs::exists(stl))
        return Status::error({input}, "openscad could not export the model to STL (exit " + std::to_string(code) +
                                          "): " + openscad_complaint(err));
    if (Status st = check_binary_stl_export(argv[0], stl, input); !st.ok) return st;
    out = {};
    StlReadOptions read;
    read.limits = o.limits;
    // Named as the model openscad exported: the STL is a temporary file the user never sees.
    if (Status st = openscad::read_stl_file(stl, out, read); !st.ok) return Status::error({input}, "openscad's STL export: " + st.message);
    if (out.triangles.empty())
        return Status::error({input}, "openscad exported no 3D geometry (a 2D-only or empty model)");
    return Status::success();
}

}  // namespace csgray::openscad
