#include "verify/freecad_check.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/path_argument.h"
#include "core/scratch_dir.h"

namespace csgray::verify {

namespace {

const char* const kInstallHint =
    "checking .FCStd output needs FreeCAD's freecadcmd; install it (Debian/Ubuntu: apt-get install "
    "freecad-python3) or name the program with --freecadcmd PATH";

// Run by freecadcmd; paths come in the environment, so nothing is quoted into Python source.
// Whatever happens, it tries to leave a JSON report; no report means FreeCAD itself failed.
const char* const kCheckScript = R"py(import json, os
result = {}
try:
    import FreeCAD
    doc = FreeCAD.openDocument(os.environ["CSGRAY_FCSTD"])
    doc.recompute()
    objects = doc.Objects
    result["objects"] = len(objects)
    def bad_state(o):
        return any(s in o.State for s in ("Invalid", "Error", "Touched"))
    def bad_shape(o):
        shape = getattr(o, "Shape", None)
        return shape is not None and (shape.isNull() or not shape.isValid())
    result["errors"] = ["%s (%s)" % (o.Name, o.Label) for o in objects if bad_state(o)]
    result["invalid"] = ["%s (%s)" % (o.Name, o.Label) for o in objects if bad_shape(o)]
    tops = [o for o in objects if not o.InList]
    result["tops"] = [o.Name for o in tops]
    result["volume"] = sum(o.Shape.Volume for o in tops if getattr(o, "Shape", None) is not None and not o.Shape.isNull())
except Exception as e:
    result["exception"] = repr(e)
with open(os.environ["CSGRAY_RESULT"], "w") as f:
    json.dump(result, f)
)py";

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

std::string tail(const std::string& s, size_t n = 1500) { return s.size() <= n ? s : "..." + s.substr(s.size() - n); }

std::string joined(const nlohmann::json& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
    return out;
}

}  // namespace

Status check_with_freecad(const std::string& fcstd_path, const std::string& shown_as,
                          const FreecadCheckOptions& options, FreecadReport& report) {
    const SourceLocation where{shown_as, 0, 0, {}};
    ScratchDir scratch;
    if (Status st = scratch.create("csgray-freecad-check"); !st.ok) return st;
    const std::string script = scratch.file("check.py"), result = scratch.file("result.json"),
                      output = scratch.file("output.txt");
    if (Status st = write_file_atomically(script, kCheckScript); !st.ok) return st;
    ChildProcess child;
    const std::string program = options.freecadcmd.empty() ? "freecadcmd" : options.freecadcmd;
    child.argv = {program, path_argument(script)};
    child.environment = {{"CSGRAY_FCSTD", fcstd_path}, {"CSGRAY_RESULT", result}, {"HOME", scratch.path()}};
    child.stdout_path = child.stderr_path = output;
    child.timeout_seconds = options.timeout_seconds;
    ChildResult run = run_child(child);
    switch (run.outcome) {
        case ChildResult::Outcome::NotFound:
            return Status::error(where, "cannot run '" + program + "' (" + run.error + "): " + kInstallHint);
        case ChildResult::Outcome::SpawnFailed:
            return Status::error(where, "cannot run '" + program + "': " + run.error);
        case ChildResult::Outcome::TimedOut:
            return Status::error(where, program + " did not finish checking within " + std::to_string(options.timeout_seconds) +
                                            " s and was stopped");
        case ChildResult::Outcome::Exited:
        case ChildResult::Outcome::Killed:
            break;
    }
    std::ifstream in(result);
    const bool reported = bool(in);
    const std::string report_text = reported ? read_text(result) : std::string();
    nlohmann::json r = nlohmann::json::parse(report_text, nullptr, /*allow_exceptions=*/false);
    if (!reported || r.is_discarded() || !r.is_object()) {
        std::string how = run.outcome == ChildResult::Outcome::Killed ? "was killed by a signal"
                                                                      : "exited with status " + std::to_string(run.exit_code);
        const std::string said = read_text(output);
        const std::string printed = said.empty() ? std::string(" (it printed nothing)") : ": " + tail(said);
        if (!reported) return Status::error(where, program + " " + how + " without checking the file" + printed);
        // A report that is there but empty or cut off (a full disk): not a check that passed.
        return Status::error(where, program + " " + how + " and its report " + result + " is " +
                                        (report_text.empty() ? "empty" : "cut off or not JSON (" + std::to_string(report_text.size()) + " bytes)") +
                                        printed);
    }
    if (r.contains("exception") && r["exception"].is_string())
        return Status::error(where, "FreeCAD could not open and recompute it: " + r["exception"].get<std::string>());
    auto names = [&](const char* key) { return r.contains(key) && r[key].is_array() ? r[key] : nlohmann::json::array(); };
    const nlohmann::json errors = names("errors"), invalid = names("invalid");
    if (!errors.empty())
        return Status::error(where, "FreeCAD's recompute left " + std::to_string(errors.size()) +
                                        " object(s) in error: " + joined(errors));
    if (!invalid.empty())
        return Status::error(where, "FreeCAD finds " + std::to_string(invalid.size()) +
                                        " shape(s) null or not valid: " + joined(invalid));
    report = {};
    report.objects = r.value("objects", 0);
    for (const auto& t : names("tops"))
        if (t.is_string()) report.tops.push_back(t.get<std::string>());
    report.volume = r.value("volume", 0.0);
    return Status::success();
}

}  // namespace csgray::verify
