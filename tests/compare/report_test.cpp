// The report folder: every image report.json and index.html name is there and decodes, the JSON
// carries the numbers of the diff, and a folder that cannot be made gives an error, no files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "compare/png_reader.h"
#include "compare/report.h"
#include "core/camera.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using test::read_file;

compare::Report small_report() {
    compare::Report r;
    r.input = "model <a&b>.csg";
    r.fidelity = "faceted";
    r.width = 32;
    r.height = 24;
    r.camera.eye = {0, 0, 10};
    r.camera.up = {0, 1, 0};
    r.diagonal = 10;
    for (const char* name : {"cpu", "oracle"}) {
        compare::RendererRun run;
        run.name = name;
        run.input = r.input;
        run.frame.resize(r.width, r.height);
        for (int i = 0; i < 200; ++i) {
            run.frame.depth[size_t(i)] = 5;
            run.frame.normal[size_t(i)] = {0, 0, 1};
            run.frame.id[size_t(i)] = 0;
        }
        r.renderers.push_back(std::move(run));
    }
    r.renderers[1].frame.depth[3] = 6;  // one pixel off by 0.1 of the diagonal
    compare::PairResult p;
    p.a = 0;
    p.b = 1;
    p.tolerance = compare::tolerance_for(r.renderers[0].traits, r.renderers[1].traits);
    compare::DiffOptions o;
    o.camera = r.camera;
    o.diagonal = r.diagonal;
    o.compare_ids = true;
    p.diff = compare::diff_frames(r.renderers[0].frame, r.renderers[1].frame, o, p.tolerance);
    r.pairs.push_back(std::move(p));
    return r;
}

TEST(CompareReport, NamesOnlyImagesItWroteAndTheyDecode) {
    test::TempDir dir;
    compare::Report r = small_report();
    ASSERT_TRUE(compare::write_report(dir.path(), r).ok);
    nlohmann::json j = nlohmann::json::parse(read_file(dir.file("report.json")));
    EXPECT_EQ(j["format"], "csgray-compare/1");
    EXPECT_EQ(j["pass"], false);
    EXPECT_EQ(j["pairs"][0]["depth_outliers"], 1);
    EXPECT_NEAR(j["pairs"][0]["depth_error"]["max"].get<double>(), 0.1, 1e-9);
    std::vector<std::string> images;
    for (const auto& run : j["renderers"]) images.push_back(run["image"]);
    for (const auto& [kind, name] : j["pairs"][0]["images"].items()) images.push_back(name);
    EXPECT_EQ(images.size(), 6u);  // two renders; hit, depth, normal, ids
    std::string html = read_file(dir.file("index.html"));
    std::regex src("src=\"([^\"]+)\"");
    size_t in_html = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator(); ++it) {
        ++in_html;
        std::string name = (*it)[1];
        EXPECT_NE(std::find(images.begin(), images.end(), name), images.end()) << name << " is not in report.json";
    }
    EXPECT_GE(in_html, images.size());
    for (const std::string& name : images) {
        compare::RgbImage img;
        Status st = compare::read_png_rgb(dir.file(name), img);
        ASSERT_TRUE(st.ok) << st.to_string();
        EXPECT_EQ(img.width, 32);
        EXPECT_EQ(img.height, 24);
    }
    EXPECT_NE(html.find("model &lt;a&amp;b&gt;.csg"), std::string::npos) << "the input name must be escaped";
}

TEST(CompareReport, UnwritableFolderGivesAnErrorAndNoIndex) {
    test::TempDir dir;
    std::ofstream(dir.file("plain-file")) << "x";
    Status st = compare::write_report(dir.file("plain-file") + "/report", small_report());
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("plain-file"), std::string::npos) << st.to_string();
    EXPECT_FALSE(std::filesystem::exists(dir.file("plain-file/report/index.html")));
}

}  // namespace
}  // namespace csgray
