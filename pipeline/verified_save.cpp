#include "pipeline/verified_save.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <utility>

#include "core/cleanup_registry.h"
#include "verify/freecad_check.h"
#include "verify/openscad_check.h"

namespace csgray::pipeline {

namespace fs = std::filesystem;

Status check_verifiable(const std::string& path, const std::string& forced_format) {
    std::string format;
    if (Status st = save_format(path, forced_format, format); !st.ok) return st;
    if (format == "fcstd" || format == "csg" || format == "scad") return Status::success();
    return Status::error({path}, "--verify checks .FCStd output with freecadcmd and .csg/.scad output with openscad; '" +
                                     format + "' has no program here to check it");
}

Status save_verified(const std::string& path, const Tree& tree, const SaveOptions& options, const VerifyOptions& verify,
                     Diagnostics* warnings, std::string& summary) {
    if (Status st = check_verifiable(path, options.format); !st.ok) return st;
    std::string format;
    if (Status st = save_format(path, options.format, format); !st.ok) return st;
    if (Status st = check_save_target(path, options); !st.ok) return st;
    // Beside the output (a symbolic link's target), so the final rename stays on one file
    // system; hidden and unique to this process. The extension is the format's own, which both
    // programs go by. A stream or device output: in the temporary folder, then copied.
    const fs::path target(path);
    const std::string extension = format == "fcstd" ? "FCStd" : format;
    const std::string name = is_stdout_path(path) ? std::string("stdout") : target.filename().string();
    const fs::path candidate = fs::path(output_folder(path)) / ("." + name + ".csgray-verify-" +
                                                               std::to_string(getpid()) + "." + extension);
    // Registered for the signal thread too, so a stop during the (long) check removes it.
    struct RemoveUnlessPublished {
        fs::path file;
        bool published = false;
        explicit RemoveUnlessPublished(fs::path f) : file(std::move(f)) { cleanup::add_file(file.string()); }
        ~RemoveUnlessPublished() {
            std::error_code ec;
            if (!published) fs::remove(file, ec);
            cleanup::remove_file(file.string());
        }
    } guard{candidate};
    SaveOptions forced = options;
    forced.format = format;
    forced.output = {};  // a new name of our own; the user's rule applies when it is published
    if (Status st = save_model(candidate.string(), tree, forced, warnings); !st.ok) {
        if (st.where.file == candidate.string()) st.where.file = path;
        return st;
    }
    char line[256];
    if (format == "fcstd") {
        verify::FreecadCheckOptions o;
        o.freecadcmd = verify.freecadcmd;
        o.timeout_seconds = verify.timeout_seconds;
        verify::FreecadReport report;
        if (Status st = verify::check_with_freecad(candidate.string(), path, o, report); !st.ok) return st;
        std::snprintf(line, sizeof line, "FreeCAD recomputed %d objects, every shape valid; top-level volume %.6g",
                      report.objects, report.volume);
    } else {
        verify::OpenscadCheckOptions o;
        o.openscad = verify.openscad;
        o.timeout_seconds = verify.timeout_seconds;
        o.limits = options.limits;
        verify::OpenscadReport report;
        if (Status st = verify::check_with_openscad(candidate.string(), path, o, report); !st.ok) return st;
        if (warnings) warnings->insert(warnings->end(), report.warnings.begin(), report.warnings.end());
        std::snprintf(line, sizeof line, "OpenSCAD read it back: %zu primitives", report.primitives);
    }
    // No replacing without --force, and never an input, decided again at the moment it appears.
    guard.published = true;  // publish_output removes the candidate whatever happens
    if (Status st = publish_output(candidate.string(), path, options.output); !st.ok) return st;
    summary = line;
    return Status::success();
}

}  // namespace csgray::pipeline
