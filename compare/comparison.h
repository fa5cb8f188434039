// A comparison run: the model (or two versions of it) loaded through the pipeline, rendered by
// each named backend with one camera, and every pair of frames diffed with the tolerance their
// backends' traits call for. `csgray compare` parses its flags into a ComparisonRequest and writes
// the Report this fills.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "compare/report.h"
#include "core/camera.h"
#include "core/color_scheme.h"
#include "core/status.h"
#include "pipeline/backends.h"
#include "pipeline/model.h"

namespace csgray::compare {

struct ComparisonRequest {
    std::string input;
    std::string against;                 // a second version of the model; empty: compare backends
    std::vector<std::string> renderers;  // backend names; one with `against`, at least two without
    int width = 400, height = 300;
    pipeline::LoadOptions load;          // fidelity, limits, openscad program, optimizer on/off
    pipeline::BackendOptions backend;    // threads, the openscad backend's program
    // The camera for the bounds of the tree as written (both versions' with `against`); unset:
    // the fitted default view.
    std::function<Status(const Box& bounds, int width, int height, Camera& out)> camera;
    Look look;                           // the images' colours (--colorscheme, --render); not compared
    bool skip_unavailable = false;       // leave out a backend that cannot run instead of failing
    // Each model's load warnings, as soon as it is loaded (a backend may then run for minutes).
    std::function<void(const Diagnostics&)> diagnostics;
};

// Whether the renderer names are known, distinct, and as many as the request needs.
Status check_request(const ComparisonRequest& request);

// Errors (a bad name, an unreadable model, a backend that cannot run) come back as the status;
// differences beyond tolerance are in the report (Report::pass()).
Status run_comparison(const ComparisonRequest& request, Report& out);

}  // namespace csgray::compare
