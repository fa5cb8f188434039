// The public corpus (tests/corpus/scad, SOURCES.md), every model of MODELS.txt but the heavy one,
// read the way `csgray` reads a .scad: one openscad run for the .csg export, every node after it
// evaluated in csgray. A model whose load needs openscad for more is listed here with the node
// that needs it (subtree_evaluation.h's note names it), so a new fallback fails the test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/flatten.h"
#include "ground_truth/mesh_boolean.h"
#include "importers/openscad/scad_runner.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::openscad;

namespace {

struct CorpusModel {
    std::string path;  // relative to tests/corpus/scad
    bool preview = false;  // drawn only under $preview: read with -D $preview=true, as the bench does
};

std::vector<CorpusModel> corpus_models() {
    std::vector<CorpusModel> out;
    std::ifstream in(test::source_path("tests/corpus/scad/MODELS.txt"));
    std::string line;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        CorpusModel m;
        if (!(words >> m.path)) continue;
        bool heavy = false;
        for (std::string w; words >> w;) {
            heavy = heavy || w == "heavy";
            m.preview = m.preview || w == "preview";
        }
        // NopSCADlib's round.scad nests a minkowski of a boolean of Minkowski hulls that goes to
        // openscad, whose CGAL takes 90-150 s on this machine (bench/scad_corpus.md): longer
        // than a CI test should, and than one openscad run may take. The bench measures it.
        if (!heavy && m.path != "NopSCADlib/tests/round.scad") out.push_back(m);
    }
    return out;
}

// Models that still need openscad beyond the export, and the node that does.
const std::map<std::string, std::string> kNeedsOpenscad = {};

class ScadCorpusTest : public testing::TestWithParam<CorpusModel> {};

TEST_P(ScadCorpusTest, LoadsWithOneOpenscadRun) {
    CSGRAY_REQUIRE_OPENSCAD();
    const CorpusModel& m = GetParam();
    const std::string corpus = test::source_path("tests/corpus/scad");
    setenv("OPENSCADPATH", corpus.c_str(), 1);  // the libraries they include, as the bench sets it
    ScadOptions options;
    if (m.preview) options.defines.push_back("$preview=true");
    SubtreeEvaluationStats stats;
    options.subtree_stats = &stats;
    options.mesh_boolean = ground_truth::mesh_boolean;
    Tree t;
    Diagnostics warnings;
    Status st = read_scad_file(corpus + "/" + m.path, t, &warnings, options);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_FALSE(t.empty());
    EXPECT_FALSE(flatten(t).bounds.empty());
    auto known = kNeedsOpenscad.find(m.path);
    if (known == kNeedsOpenscad.end()) {
        EXPECT_EQ(stats.by_openscad, 0u) << stats.first_fallback;
    } else {
        EXPECT_GT(stats.by_openscad, 0u) << "no longer needs openscad: drop it from kNeedsOpenscad";
        EXPECT_NE(stats.first_fallback.find(known->second), std::string::npos) << stats.first_fallback;
    }
    std::printf("%s: %zu subtrees in csgray, %zu by openscad %s\n", m.path.c_str(), stats.in_process, stats.by_openscad,
                stats.first_fallback.c_str());
}

INSTANTIATE_TEST_SUITE_P(Corpus, ScadCorpusTest, testing::ValuesIn(corpus_models()),
                         [](const testing::TestParamInfo<CorpusModel>& info) { return test::parameter_name(info.param.path); });

}  // namespace
