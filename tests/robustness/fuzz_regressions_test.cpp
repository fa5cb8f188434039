// Every input the fuzzers (fuzz/) found a crash, hang or sanitizer report with, replayed through
// the same entry points as the fuzz targets: each must now give a Status, success or error, and
// nothing else. The inputs live in tests/robustness/fuzz_cases/<target>/, one file each, named
// for what went wrong (fuzz/README.md lists them with their fixes).
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/flatten.h"
#include "fuzz/fcstd_input.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/native/csgb.h"
#include "importers/native/scene_json.h"
#include "importers/openscad/csg_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

// The inputs that once crashed a reader (tests/robustness/fuzz_cases/TARGET; none yet for csgb),
// and the fuzz target's seed corpus (fuzz/corpus/TARGET), which every target starts from.
std::vector<std::pair<std::string, std::string>> cases(const std::string& target) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string folder : {"tests/robustness/fuzz_cases/", "fuzz/corpus/"}) {
        const fs::path dir = test::source_path(folder + target);
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir))
            out.emplace_back(folder + target + "/" + e.path().filename().string(), test::read_file(e.path().string()));
    }
    std::sort(out.begin(), out.end());
    // An empty list would make the test below loop over nothing and pass.
    EXPECT_FALSE(out.empty()) << "no inputs for " << target;
    return out;
}

// What each case must give: a tree that flattens, or an error naming `name` (the input).
void expect_a_status(const Status& st, const Tree& tree, const std::string& name) {
    if (st.ok) (void)flatten(tree);
    else EXPECT_NE(st.to_string().find(name), std::string::npos) << st.to_string();
}

TEST(FuzzRegressions, CsgInputsGiveAStatus) {
    for (const auto& [name, text] : cases("csg")) {
        SCOPED_TRACE(name);
        for (auto fidelity : {openscad::Fidelity::Smooth, openscad::Fidelity::Faceted}) {
            openscad::CsgReadOptions options;
            options.fidelity = fidelity;
            Tree tree;
            Diagnostics warnings;
            Status st = openscad::parse_csg(text, name, tree, &warnings, options);
            expect_a_status(st, tree, name);
        }
    }
}

TEST(FuzzRegressions, CsgbInputsGiveAStatus) {
    for (const auto& [name, bytes] : cases("csgb")) {
        SCOPED_TRACE(name);
        Tree tree;
        Status st = native::decode_csgb(bytes, name, tree);
        expect_a_status(st, tree, name);
    }
}

TEST(FuzzRegressions, JsonInputsGiveAStatus) {
    for (const auto& [name, text] : cases("json")) {
        SCOPED_TRACE(name);
        Tree tree;
        Status st = native::decode_json(text, name, tree);
        expect_a_status(st, tree, name);
    }
}

// occt-*-segv make OCCT dereference null inside BRepTools::Read, occt-slow-shape keeps it busy
// for long: brep_to_mesh reads shapes in a worker process it can kill, so each gives a Status.
TEST(FuzzRegressions, FcstdInputsGiveAStatus) {
    test::TempDir dir;
    for (const auto& [name, bytes] : cases("fcstd")) {
        SCOPED_TRACE(name);
        std::string flat = name;
        std::replace(flat.begin(), flat.end(), '/', '_');
        const std::string path = dir.file(flat + ".FCStd");
        ASSERT_TRUE(fuzz::write_fcstd_input(bytes, path));
        Tree tree;
        Diagnostics warnings;
        freecad::FcstdReadOptions options;
        options.mesh.timeout_seconds = 2;  // occt-slow-shape.bin keeps OCCT busy past any patience
        Status st = freecad::read_fcstd_file(path, tree, &warnings, options);
        expect_a_status(st, tree, path);
    }
}

}  // namespace
}  // namespace csgray
