#include <cstdio>
#include <sstream>

#include "compare/report.h"
#include "compare/report_files.h"

namespace csgray::compare {

namespace {

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string num(double v, const char* fmt = "%.3g") {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string figure(const std::string& image, const std::string& caption) {
    return "<figure><img src=\"" + escape(image) + "\" alt=\"" + escape(caption) + "\"><figcaption>" + escape(caption) +
           "</figcaption></figure>\n";
}

// Counts the images that loaded and says so on the page (and in body attributes, which the
// headless-browser test reads): a report copied without its PNGs says what is missing.
const char* const kImageCheck = R"(<script>
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  document.body.setAttribute('data-images-loaded', String(ok));
  document.body.setAttribute('data-images-total', String(imgs.length));
  if (ok < imgs.length)
    document.getElementById('image-status').textContent = (imgs.length - ok) + ' of ' + imgs.length + ' images did not load';
});
</script>
)";

const char* const kStyle = R"(<style>
body { font-family: sans-serif; margin: 1.5em; color: #222; }
figure { display: inline-block; margin: 0 0.6em 0.8em 0; vertical-align: top; }
figure img { display: block; border: 1px solid #ccc; max-width: 360px; image-rendering: pixelated; }
figcaption { font-size: 0.85em; text-align: center; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th { background: #f3f3f3; } td:first-child { text-align: left; }
.pass { color: #176317; } .fail { color: #b01515; }
#image-status { color: #b01515; font-weight: bold; }
</style>
)";

}  // namespace

std::string report_html(const Report& r) {
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>csgray compare: " << escape(r.input)
      << "</title>\n" << kStyle << kImageCheck << "</head><body>\n";
    h << "<h1>csgray compare: " << escape(r.input) << (r.against.empty() ? "" : " against " + escape(r.against))
      << "</h1>\n<p id=\"image-status\"></p>\n";
    h << "<p class=\"" << (r.pass() ? "pass" : "fail") << "\"><b>" << (r.pass() ? "Every pair agrees within tolerance." : "Some pairs differ.")
      << "</b> " << r.width << "&times;" << r.height << " pixels, fidelity " << escape(r.fidelity) << ", "
      << r.primitives << " primitives; depth errors are relative to the bounds' diagonal " << num(r.diagonal, "%.6g")
      << "; camera eye (" << num(r.camera.eye.x, "%.4g") << ", " << num(r.camera.eye.y, "%.4g") << ", "
      << num(r.camera.eye.z, "%.4g") << ") target (" << num(r.camera.target.x, "%.4g") << ", "
      << num(r.camera.target.y, "%.4g") << ", " << num(r.camera.target.z, "%.4g") << "), fov "
      << num(r.camera.fov_degrees) << "&deg;. Machine-readable: <a href=\"report.json\">report.json</a>.</p>\n";

    h << "<h2>Renderers</h2>\n<table><tr><th>renderer</th><th>input</th><th>primitives</th><th>prepare s</th><th>trace s</th></tr>\n";
    for (const RendererRun& run : r.renderers)
        h << "<tr><td>" << escape(run.name) << "</td><td>" << escape(run.input) << "</td><td>" << run.primitives
          << "</td><td title=\"" << escape(run.prepare_note) << "\">" << num(run.prepare_seconds) << "</td><td>"
          << num(run.trace_seconds) << "</td></tr>\n";
    h << "</table>\n";
    for (const std::string& s : r.skipped) h << "<p class=\"fail\">Skipped " << escape(s) << "</p>\n";
    for (size_t i = 0; i < r.renderers.size(); ++i) h << figure(renderer_image(r, i), r.renderers[i].name);

    h << "<h2>Pairs</h2>\n<p>Heat maps: <b>hit</b> red = only the first hits, blue = only the second; <b>depth</b> "
         "and <b>normal</b> errors on a log scale, blue (1e-8 of the diagonal, 1e-4&deg;) to red (1e-1, 30&deg;), "
         "darkened above the limit; <b>ids</b> yellow = coincident faces (either id is right), red = wrong. Pale "
         "pixels lie on an edge in both frames and are not judged.</p>\n";
    for (size_t k = 0; k < r.pairs.size(); ++k) {
        const PairResult& p = r.pairs[k];
        const PairDiff& d = p.diff;
        const std::string& an = r.renderers[p.a].name;
        const std::string& bn = r.renderers[p.b].name;
        h << "<h3 class=\"" << (d.within_tolerance() ? "pass" : "fail") << "\">" << escape(an) << " vs " << escape(bn)
          << ": " << (d.within_tolerance() ? "within tolerance" : "DIFFER") << "</h3>\n";
        h << "<p>Tolerance <i>" << escape(p.tolerance.name) << "</i>: " << escape(p.tolerance.reason) << ".</p>\n";
        if (!d.violations.empty()) {
            h << "<ul class=\"fail\">\n";
            for (const std::string& v : d.violations) h << "<li>" << escape(v) << "</li>\n";
            h << "</ul>\n";
        }
        h << "<table><tr><th>quantity</th><th>count</th><th>median</th><th>p99</th><th>max</th><th>outliers</th></tr>\n"
          << "<tr><td>depth error / diagonal</td><td>" << d.depth.count << "</td><td>" << num(d.depth.median) << "</td><td>"
          << num(d.depth.p99) << "</td><td>" << num(d.depth.max) << "</td><td>" << d.depth_outliers << "</td></tr>\n"
          << "<tr><td>normal error (degrees)</td><td>" << d.normal.count << "</td><td>" << num(d.normal.median)
          << "</td><td>" << num(d.normal.p99) << "</td><td>" << num(d.normal.max) << "</td><td>"
          << (p.tolerance.normal_limit_degrees >= 0 ? std::to_string(d.normal_outliers) : "not judged") << "</td></tr>\n"
          << "</table>\n<p>" << d.pixels << " pixels, " << d.edge_pixels << " on shared edges (not judged); hit in one only: "
          << d.hit_mismatch_judged << " judged, " << d.hit_mismatch_edge << " at edges";
        if (pair_has_ids(p))
            h << "; ids: " << d.ids_agree << " agree, " << d.ids_coincident << " on coincident faces, " << d.ids_wrong
              << " wrong of " << d.ids_compared;
        h << ".</p>\n";
        h << figure(renderer_image(r, p.a), an) << figure(renderer_image(r, p.b), bn)
          << figure(pair_image(k, "hit"), "hit / miss") << figure(pair_image(k, "depth"), "depth error")
          << figure(pair_image(k, "normal"), "normal error");
        if (pair_has_ids(p)) h << figure(pair_image(k, "ids"), "ids");
    }
    h << "</body></html>\n";
    return h.str();
}

}  // namespace csgray::compare
