#include <nlohmann/json.hpp>

#include "compare/report.h"
#include "compare/report_files.h"

namespace csgray::compare {

namespace {

using nlohmann::json;

json vec(Vec3 v) { return json::array({v.x, v.y, v.z}); }

json distribution(const Distribution& d) {
    return {{"count", d.count}, {"median", d.median}, {"p99", d.p99}, {"max", d.max}};
}

json tolerance(const PairTolerance& t) {
    json j = {{"class", t.name},
              {"reason", t.reason},
              {"max_hit_mismatch_fraction", t.max_hit_mismatch},
              {"depth_limit", t.depth_limit},
              {"max_depth_outlier_fraction", t.max_depth_outliers}};
    if (t.normal_limit_degrees >= 0) {
        j["normal_limit_degrees"] = t.normal_limit_degrees;
        j["max_normal_outlier_fraction"] = t.max_normal_outliers;
    }
    if (t.max_wrong_ids >= 0) j["max_wrong_id_fraction"] = t.max_wrong_ids;
    return j;
}

}  // namespace

std::string report_json(const Report& r) {
    json renderers = json::array();
    for (size_t i = 0; i < r.renderers.size(); ++i) {
        const RendererRun& run = r.renderers[i];
        renderers.push_back({{"name", run.name},
                             {"input", run.input},
                             {"image", renderer_image(r, i)},
                             {"primitives", run.primitives},
                             {"prepare_seconds", run.prepare_seconds},
                             {"prepare_covers", run.prepare_note},
                             {"trace_seconds", run.trace_seconds},
                             {"tessellated", run.traits.tessellated},
                             {"float_precision", run.traits.float_precision},
                             {"leaf_ids", run.traits.leaf_ids}});
    }
    json pairs = json::array();
    for (size_t k = 0; k < r.pairs.size(); ++k) {
        const PairResult& p = r.pairs[k];
        const PairDiff& d = p.diff;
        json images = {{"hit", pair_image(k, "hit")}, {"depth", pair_image(k, "depth")}, {"normal", pair_image(k, "normal")}};
        if (pair_has_ids(p)) images["ids"] = pair_image(k, "ids");
        json pair = {{"a", r.renderers[p.a].name},
                     {"b", r.renderers[p.b].name},
                     {"within_tolerance", d.within_tolerance()},
                     {"violations", d.violations},
                     {"tolerance", tolerance(p.tolerance)},
                     {"pixels", d.pixels},
                     {"edge_pixels", d.edge_pixels},
                     {"hits_a", d.hits_a},
                     {"hits_b", d.hits_b},
                     {"hit_mismatch", {{"judged", d.hit_mismatch_judged}, {"at_edges", d.hit_mismatch_edge}}},
                     {"both_hit_judged", d.both_hit_judged},
                     {"depth_error", distribution(d.depth)},
                     {"depth_outliers", d.depth_outliers},
                     {"normal_error_degrees", distribution(d.normal)},
                     {"normal_outliers", d.normal_outliers},
                     {"images", images}};
        if (pair_has_ids(p))
            pair["ids"] = {{"compared", d.ids_compared},
                           {"agree", d.ids_agree},
                           {"coincident", d.ids_coincident},
                           {"wrong", d.ids_wrong}};
        pairs.push_back(std::move(pair));
    }
    json j = {{"format", "csgray-compare/1"},
              {"input", r.input},
              {"fidelity", r.fidelity},
              {"primitives", r.primitives},
              {"load_seconds", r.load_seconds},
              {"size", {r.width, r.height}},
              {"camera",
               {{"eye", vec(r.camera.eye)},
                {"target", vec(r.camera.target)},
                {"up", vec(r.camera.up)},
                {"fov_degrees", r.camera.fov_degrees}}},
              {"diagonal", r.diagonal},
              {"renderers", renderers},
              {"pairs", pairs},
              {"skipped", r.skipped},
              {"pass", r.pass()}};
    if (!r.against.empty()) j["against"] = r.against;
    return j.dump(2) + "\n";
}

}  // namespace csgray::compare
