// `.FCStd -> .scad -> openscad -> .csg`: every FreeCAD fixture (tests/importers/freecad/fixtures, made by
// the real freecadcmd) converted by csgray to .scad, re-exported by the real openscad 2021.01 as
// .csg, and rendered by the cpu tracer against the fixture itself, per pixel, same camera.
//
// Tolerances, with their reasons: openscad's .csg export prints 6 significant digits, so every
// matrix moves by ~1e-6 relative: depth may differ by 1e-4 relative and a few silhouette pixels
// may flip (at most 0.2%). A torus has no OpenSCAD primitive: it goes out as rotate_extrude,
// which OpenSCAD facets ($fn = 24, a sagitta of 0.9% of the radius), and comes back as a mesh
// (csgray reads such a file through openscad, as any .scad with extrusions), so pixels showing a
// torus in either render are only counted, not compared: they must keep 90% of their hits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "pipeline/model.h"
#include "core/camera.h"
#include "core/frame_io.h"
#include "importers/openscad/csg_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

std::vector<std::string> fixture_names() {
    std::ifstream in(test::source_path("tests/importers/freecad/fixtures/reference.json"));
    if (!in) return {};
    std::vector<std::string> names;
    // The document must outlive items(): it iterates over the parsed value, not a copy.
    const nlohmann::json reference = nlohmann::json::parse(in);
    for (const auto& [name, ref] : reference.items()) names.push_back(name);
    return names;
}

std::string vec(Vec3 v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", v.x, v.y, v.z);
    return buf;
}

class FreecadToScad : public testing::TestWithParam<std::string> {};

TEST_P(FreecadToScad, OpenscadsCsgRendersLikeTheFixture) {
    if (test::run_command("command -v openscad") != 0) GTEST_SKIP() << "openscad is not installed";
    test::TempDir dir;
    const std::string fixture = test::source_path("tests/importers/freecad/fixtures/" + GetParam() + ".FCStd");
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " convert " + fixture + " " + dir.file("m.scad"), &out), 0) << out;
    ASSERT_EQ(test::run_command("cd " + dir.path() + " && HOME=" + dir.path() + " timeout 120 openscad -o back.csg m.scad", &out), 0) << out;

    pipeline::Model original;
    pipeline::LoadOptions unoptimized;
    unoptimized.optimize = false;
    ASSERT_TRUE(pipeline::load(fixture, unoptimized, original).ok);
    std::set<uint32_t> tori;  // input indices of the fixture's torus leaves
    for (const Primitive& p : original.tree.primitives)
        if (p.kind == PrimitiveKind::Torus) tori.insert(p.input_index);
    // csgray's .csg reader takes no rotate_extrude; through openscad (.scad) it becomes a mesh.
    std::string back = dir.file("back.csg");
    {
        Tree probe;
        if (!openscad::read_csg_file(back, probe, nullptr).ok) {
            std::filesystem::copy_file(back, dir.file("back.scad"));
            back = dir.file("back.scad");
        }
    }
    const int w = 96, h = 72;
    const Camera cam = fit_camera(original.scene.bounds, w, h);
    const std::string camera = " --size 96x72 --eye " + vec(cam.eye) + " --target " + vec(cam.target) + " --up " + vec(cam.up) +
                               " --fov " + std::to_string(cam.fov_degrees);
    for (const auto& [name, model] : {std::pair<std::string, std::string>{"a", fixture}, {"b", back}})
        ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + model + camera + " --depth " + dir.file(name + "_d.pfm") +
                                        " --ids " + dir.file(name + "_i.pfm") + " -o " + dir.file(name + ".png"),
                                    &out),
                  0)
            << out;
    Tree roundtrip;
    Diagnostics ignored;
    ASSERT_TRUE(pipeline::load_tree(back, {}, roundtrip, ignored).ok);
    // The faceted tori: mesh leaves made by openscad from a rotate_extrude line of back.scad.
    std::vector<std::string> lines{""};
    {
        std::ifstream in(back);
        for (std::string line; std::getline(in, line);) lines.push_back(line);
    }
    std::set<uint32_t> tori_back;
    for (const Primitive& p : roundtrip.primitives)
        if ((p.kind == PrimitiveKind::Mesh || p.kind == PrimitiveKind::Torus) && p.where.line > 0 && size_t(p.where.line) < lines.size() &&
            lines[size_t(p.where.line)].find("rotate_extrude") != std::string::npos)
            tori_back.insert(p.input_index);
    // A torus comes back as one leaf: the exact torus where openscad's .csg keeps the
    // rotate_extrude of a circle (csgray reads that pattern), else openscad's faceted mesh.
    EXPECT_EQ(tori_back.size(), tori.size()) << "every torus comes back as one leaf";
    PfmImage ad, bd, ai, bi;
    ASSERT_TRUE(read_pfm(dir.file("a_d.pfm"), ad).ok && read_pfm(dir.file("b_d.pfm"), bd).ok);
    ASSERT_TRUE(read_pfm(dir.file("a_i.pfm"), ai).ok && read_pfm(dir.file("b_i.pfm"), bi).ok);
    size_t hits = 0, torus_pixels = 0, torus_lost = 0, mismatched = 0;
    for (size_t i = 0; i < ad.data.size(); ++i) {
        const bool ah = std::isfinite(ad.data[i]), bh = std::isfinite(bd.data[i]);
        hits += ah;
        const bool a_torus = ah && tori.count(uint32_t(ai.data[i])), b_torus = bh && tori_back.count(uint32_t(bi.data[i]));
        if (a_torus || b_torus) {
            ++torus_pixels;
            torus_lost += a_torus != b_torus;
            continue;
        }
        if (ah != bh || (ah && std::fabs(ad.data[i] - bd.data[i]) > 1e-4f * std::fabs(ad.data[i]))) ++mismatched;
    }
    // Not an empty picture; the links fixture's arrays of small parts spread far apart cover
    // under 1% of the frame, so the bar is 0.5%.
    EXPECT_GT(hits, ad.data.size() / 200) << "the camera should see the model";
    EXPECT_LE(mismatched, ad.data.size() / 500) << "of " << ad.data.size() << " pixels";
    EXPECT_LE(torus_lost, torus_pixels / 10) << "of " << torus_pixels << " torus pixels";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FreecadToScad, testing::ValuesIn(fixture_names()));

}  // namespace
}  // namespace csgray
