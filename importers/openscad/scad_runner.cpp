#include "importers/openscad/scad_runner.h"

#include <algorithm>
#include <filesystem>

#include "core/input_file.h"
#include "core/path_argument.h"
#include "core/scratch_dir.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/openscad_run.h"

namespace csgray::openscad {

namespace fs = std::filesystem;

Status read_scad_file(const std::string& path, Tree& out, Diagnostics* warnings,
                      const ScadOptions& options) {
    // Checked here, not left to openscad: a FIFO or a device would block it forever.
    if (Status st = check_input_file(path); !st.ok) return st;
    ScratchDir scratch;
    Status st = scratch.create("csgray-scad");
    if (!st.ok) return Status::error({path}, st.message);
    const std::string program = options.program();
    const std::string csg = scratch.file("model.csg");  // absolute: openscad resolves -o oddly
    std::vector<std::string> argv{program, "-o", path_argument(csg)};
    for (const std::string& d : options.defines) {
        argv.push_back("-D");
        argv.push_back(d);
    }
    argv.push_back(path_argument(path));  // "-o.scad" is a file here, not an option
    RunResult r;
    st = run_program(argv, scratch, "export", options.timeout_seconds, path, r);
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
    std::string data;
    if (Status checked = check_csg_export(program, csg, r.std_err, path, data); !checked.ok) return checked;
    CsgReadOptions csg_options;
    csg_options.fidelity = options.fidelity;
    csg_options.limits = options.limits;
    csg_options.subtree_stats = options.subtree_stats;
    csg_options.overlays = options.overlays;
    SubtreeEvaluationOptions& sub = csg_options.subtrees;
    sub.base_dir = fs::absolute(path).parent_path().string();
    sub.scad_path = path;
    sub.openscad_fallback = true;
    sub.openscad = options;
    sub.mesh_boolean = options.mesh_boolean;
    sub.disk_cache_dir = options.disk_cache_dir;
    sub.progress = options.progress;
    return parse_csg(data, path + " (exported .csg)", out, warnings, csg_options);
}

}  // namespace csgray::openscad
