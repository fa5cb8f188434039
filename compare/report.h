// A comparison run as data, and its on-disk form: DIR/report.json (machine-readable, schema in
// docs/compare.md), DIR/index.html (side-by-side images and heat maps) and the PNGs they name.
#pragma once
#include <string>
#include <vector>

#include "compare/frame_diff.h"
#include "compare/tolerance.h"
#include "core/camera.h"
#include "core/frame.h"
#include "core/status.h"

namespace csgray::compare {

struct RendererRun {
    std::string name;   // unique in the report: "cpu", or "cpu:A" / "cpu:B" with --against
    std::string input;  // the model file this frame shows
    RendererTraits traits;
    double prepare_seconds = 0;  // building the renderer (openscad's CGAL run and export, BVHs)
    std::string prepare_note;    // what prepare_seconds covers
    double trace_seconds = 0;    // the frame
    size_t primitives = 0;
    Frame frame;
};

struct PairResult {
    size_t a = 0, b = 0;  // indices into Report::renderers
    PairTolerance tolerance;
    PairDiff diff;
};

struct Report {
    std::string input, against;  // against: empty unless --against
    std::string fidelity;
    size_t primitives = 0;  // of `input` as loaded
    double load_seconds = 0;
    int width = 0, height = 0;
    Camera camera;
    double diagonal = 0;  // of the bounds every depth error is relative to
    std::vector<RendererRun> renderers;
    std::vector<PairResult> pairs;
    std::vector<std::string> skipped;  // "name: why" for renderers that could not run (--skip-unavailable)

    bool pass() const;
    // One line: pairs within tolerance, and the worst pair's first violation.
    std::string summary(const std::string& dir) const;
};

// Writes the images, then report.json, then index.html, each atomically: a reader that finds
// index.html finds everything it names.
Status write_report(const std::string& dir, const Report& report);

// The JSON text of report.json (also for tests).
std::string report_json(const Report& report);
std::string report_html(const Report& report);

}  // namespace csgray::compare
