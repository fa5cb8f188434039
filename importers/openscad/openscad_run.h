// Running the real openscad and reading back what it says: every openscad run of the .scad
// reader (the .csg export) and of the subtree evaluation (a subtree it alone can evaluate) goes
// through here, so failures, timeouts and its WARNING/ERROR lines are worded alike.
#pragma once
#include <string>
#include <vector>

#include "core/scratch_dir.h"
#include "core/status.h"

namespace csgray::openscad {

struct RunResult {
    int exit_code = -1;  // -1: killed by a signal
    std::string std_err;
};

// Runs `argv` (core/child_process.h), stdout and stderr into files of `scratch`, and turns every
// way it can fail to start or finish into an error naming `for_file`.
Status run_program(const std::vector<std::string>& argv, const ScratchDir& scratch, const std::string& name,
                   int timeout_seconds, const std::string& for_file, RunResult& r);

// OpenSCAD's WARNING / ERROR / DEPRECATED lines, in order, located at the .scad file and line
// they name; the first ERROR is returned in `first_error` (ok when there was none).
void relay_messages(const std::string& std_err, const std::string& scad_path, Diagnostics* warnings,
                    Status& first_error);

// openscad's exports, checked before they are read: a full disk or TMPDIR leaves an empty or
// cut-off file behind while openscad still exits 0, and read as it is, that would be an empty or
// partial model. Errors name the program, the export and `for_file`.
// A .csg export always ends with a newline (an empty model's is one newline); an empty file is
// accepted only where openscad printed that the model is empty. On success `text` holds it.
Status check_csg_export(const std::string& program, const std::string& csg_path, const std::string& std_err,
                        const std::string& for_file, std::string& text);
// A binary STL export: at least its 84-byte header, and exactly the 50 bytes per triangle the
// header declares.
Status check_binary_stl_export(const std::string& program, const std::string& stl_path, const std::string& for_file);

// The whole file, or "" when it cannot be read.
std::string read_text(const std::string& path);
// The last `n` characters, for quoting a program's output in an error.
std::string tail(const std::string& s, size_t n = 2000);

}  // namespace csgray::openscad
