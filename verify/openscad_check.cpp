#include "verify/openscad_check.h"

#include "importers/openscad/scad_runner.h"

namespace csgray::verify {

Status check_with_openscad(const std::string& path, const std::string& shown_as, const OpenscadCheckOptions& options,
                           OpenscadReport& report) {
    openscad::ScadOptions scad;
    scad.openscad = options.openscad;
    scad.timeout_seconds = options.timeout_seconds;
    scad.limits = options.limits;
    Tree tree;
    report = {};
    Status st = openscad::read_scad_file(path, tree, &report.warnings, scad);
    // Messages name the checked copy; the user knows the file by its final name.
    auto rename = [&](auto& s) {
        if (s.where.file.compare(0, path.size(), path) == 0) s.where.file.replace(0, path.size(), shown_as);
        if (s.message.find(path) != std::string::npos) s.message.replace(s.message.find(path), path.size(), shown_as);
    };
    for (Diagnostic& w : report.warnings) rename(w);
    if (!st.ok) {
        rename(st);
        st.message = "OpenSCAD does not accept it: " + st.message;
        return st;
    }
    report.primitives = tree.primitives.size();
    return Status::success();
}

}  // namespace csgray::verify
