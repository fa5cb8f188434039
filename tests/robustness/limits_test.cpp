// Each configurable limit of core/limits.h refuses input beyond it with a message naming the
// file, the count, the limit and the flag that raises it, before the memory is spent; and the
// CLI flags change them.
#include <gtest/gtest.h>

#include <string>

#include "core/limits.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/native/csgb.h"
#include "importers/native/scene_json.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/stl_reader.h"
#include "importers/freecad/fcstd_builder.h"
#include "robustness_support.h"

namespace csgray {
namespace {

// A union of `n` unit cubes side by side: n + 1 nodes.
Tree row_of_cubes(int n) {
    Tree t;
    std::vector<uint32_t> leaves;
    for (int i = 0; i < n; ++i) {
        Primitive p;
        p.transform = Affine::translation({2.0 * i, 0, 0});
        p.input_index = uint32_t(i);
        leaves.push_back(t.add_leaf(p));
    }
    t.root = t.add_operation(NodeKind::Union, leaves);
    return t;
}

std::string csg_cubes(int n) {
    std::string text = "union() {\n";
    for (int i = 0; i < n; ++i) text += "  cube(size = 1);\n";
    return text + "}\n";
}

void expect_limit_error(const Status& st, const std::string& file, const std::string& flag) {
    EXPECT_FALSE(st.ok);
    const std::string msg = st.to_string();
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_NE(msg.find("exceed the limit of"), std::string::npos) << msg;
    EXPECT_NE(msg.find(flag), std::string::npos) << msg;
}

TEST(Limits, DefaultsAdmitMillionDeepTreesAndMillionPrimitiveScenes) {
    const Limits l;
    EXPECT_GE(l.depth, 1000000u);
    EXPECT_GE(l.nodes, 2000000u);
    EXPECT_GE(l.file_bytes, uint64_t(1) << 30);
    EXPECT_TRUE(check_nodes(l, 2000000, {"x"}).ok);
    EXPECT_TRUE(check_depth(l, 1000000, {"x"}).ok);
}

TEST(Limits, ChecksUseTheLimitsTheyAreGiven) {
    Limits l;
    l.nodes = 7;
    expect_limit_error(check_nodes(l, 8, {"f.csg", 3, 1, {}}), "f.csg:3:1", "--max-nodes");
    EXPECT_TRUE(check_nodes(l, 7, {"f.csg"}).ok);
    EXPECT_TRUE(check_nodes(Limits{}, 8, {"f.csg"}).ok);  // no state left behind
    // Every limit names the flag that raises it.
    l = Limits{};
    l.file_bytes = l.depth = l.zip_entry_bytes = l.zip_total_bytes = l.mesh_triangles = 1;
    expect_limit_error(check_file_bytes(l, 2, {"f"}), "f", "--max-file-bytes");
    expect_limit_error(check_depth(l, 2, {"f"}), "f", "--max-depth");
    expect_limit_error(check_zip_entry_bytes(l, 2, {"f"}), "f", "--max-zip-entry-bytes");
    expect_limit_error(check_zip_total_bytes(l, 2, {"f"}), "f", "--max-zip-total-bytes");
    expect_limit_error(check_mesh_triangles(l, 2, {"f"}), "f", "--max-triangles");
}

TEST(Limits, CsgNodeCountIsCheckedAtTheStatementBeyondIt) {
    openscad::CsgReadOptions o;
    o.limits.nodes = 10;
    Tree t;
    EXPECT_TRUE(openscad::parse_csg(csg_cubes(9), "ok.csg", t, nullptr, o).ok);  // union + 9 cubes = 10 statements
    Status st = openscad::parse_csg(csg_cubes(10), "many.csg", t, nullptr, o);
    expect_limit_error(st, "many.csg:11:3", "--max-nodes");  // the 11th statement, on line 11
    EXPECT_NE(st.message.find("11 nodes"), std::string::npos) << st.message;
}

TEST(Limits, CsgNestingDepthIsChecked) {
    openscad::CsgReadOptions o;
    o.limits.depth = 50;
    std::string text;
    for (int i = 0; i < 60; ++i) text += "union() {\n";
    text += "cube();\n";
    for (int i = 0; i < 60; ++i) text += "}\n";
    Tree t;
    expect_limit_error(openscad::parse_csg(text, "deep.csg", t, nullptr, o), "deep.csg:51:1", "--max-depth");
    EXPECT_TRUE(openscad::parse_csg(text, "deep.csg", t).ok);  // the default limits admit it
}

TEST(Limits, FacetedTessellationIsRefusedBeforeItIsBuilt) {
    // 30 bytes asking for 10^12 triangles: refused at once with the default limits, not an OOM.
    openscad::CsgReadOptions faceted;
    faceted.fidelity = openscad::Fidelity::Faceted;
    Tree t;
    expect_limit_error(openscad::parse_csg("sphere($fn = 1e6, r = 1);", "s.csg", t, nullptr, faceted), "s.csg:1:1",
                       "--max-triangles");
    expect_limit_error(openscad::parse_csg("\ncylinder($fn = 1e300, h = 1, r = 1);", "c.csg", t, nullptr, faceted),
                       "c.csg:2:1", "--max-triangles");
    // $fs tiny and r huge: fragments from the radius, computed without overflowing an int.
    expect_limit_error(openscad::parse_csg("sphere($fs = 0.01, $fa = 0.01, r = 1e300);", "r.csg", t, nullptr, faceted),
                       "r.csg:1:1", "--max-triangles");
    // The smooth fidelity has no tessellation, so nothing to refuse.
    EXPECT_TRUE(openscad::parse_csg("sphere($fn = 1e6, r = 1);", "s.csg", t).ok);
    faceted.limits.mesh_triangles = 100;
    EXPECT_TRUE(openscad::parse_csg("sphere($fn = 7, r = 1);", "s.csg", t, nullptr, faceted).ok);
    expect_limit_error(openscad::parse_csg("sphere($fn = 12, r = 1);", "s.csg", t, nullptr, faceted), "s.csg:1:1",
                       "--max-triangles");
}

TEST(Limits, FileSizeIsCheckedByEveryReader) {
    test::TempDir dir;
    const Tree cubes = row_of_cubes(20);
    ASSERT_TRUE(native::write_csgb_file(dir.file("m.csgb"), cubes).ok);
    ASSERT_TRUE(native::write_json_file(dir.file("m.json"), cubes).ok);
    test::write_file(dir.file("m.csg"), csg_cubes(20));
    test::write_file(dir.file("m.stl"), "solid m\n" + std::string(200, ' ') + "\nendsolid m\n");
    Limits l;
    l.file_bytes = 100;
    openscad::CsgReadOptions csg;
    csg.limits = l;
    native::CsgbReadOptions csgb;
    csgb.limits = l;
    native::JsonReadOptions json;
    json.limits = l;
    openscad::StlReadOptions stl;
    stl.limits = l;
    freecad::FcstdReadOptions fcstd;
    fcstd.limits = l;
    Tree t;
    TriangleMesh m;
    expect_limit_error(openscad::read_csg_file(dir.file("m.csg"), t, nullptr, csg), dir.file("m.csg"), "--max-file-bytes");
    expect_limit_error(native::read_csgb_file(dir.file("m.csgb"), t, csgb), dir.file("m.csgb"), "--max-file-bytes");
    expect_limit_error(native::read_json_file(dir.file("m.json"), t, json), dir.file("m.json"), "--max-file-bytes");
    expect_limit_error(openscad::read_stl_file(dir.file("m.stl"), m, stl), dir.file("m.stl"), "--max-file-bytes");
    // With the default limits every file reads.
    EXPECT_TRUE(openscad::read_csg_file(dir.file("m.csg"), t).ok);
    EXPECT_TRUE(native::read_csgb_file(dir.file("m.csgb"), t).ok);
    EXPECT_TRUE(native::read_json_file(dir.file("m.json"), t).ok);
    EXPECT_TRUE(openscad::read_stl_file(dir.file("m.stl"), m).ok);
}

TEST(Limits, StlTriangleCountIsChecked) {
    const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
    openscad::StlReadOptions o;
    o.limits.mesh_triangles = 2;
    TriangleMesh m;
    EXPECT_TRUE(openscad::parse_stl("solid s\n" + facet + facet + "endsolid s\n", "s.stl", m, o).ok);
    expect_limit_error(openscad::parse_stl("solid s\n" + facet + facet + facet + "endsolid s\n", "s.stl", m, o), "s.stl:",
                       "--max-triangles");
    // Binary: the header's count, before any triangle is read.
    std::string binary(80, '\0');
    const uint32_t n = 3;
    binary.append(reinterpret_cast<const char*>(&n), 4);
    binary.append(50 * n, '\0');
    expect_limit_error(openscad::parse_stl(binary, "b.stl", m, o), "b.stl", "--max-triangles");
}

TEST(Limits, FcstdZipAndObjectLimitsNameTheirFlags) {
    test::TempDir dir;
    const std::string xml = test::fcstd::document({{"Part::Box", "Box", test::fcstd::box_properties()}});
    const std::string path = dir.file("m.FCStd");
    test::fcstd::write_zip(path, {{"Document.xml", xml}});
    Tree t;
    ASSERT_TRUE(freecad::read_fcstd_file(path, t).ok);
    freecad::FcstdReadOptions o;
    o.limits.zip_entry_bytes = 100;
    expect_limit_error(freecad::read_fcstd_file(path, t, nullptr, o), path, "--max-zip-entry-bytes");
    o = {};
    o.limits.zip_total_bytes = 100;
    expect_limit_error(freecad::read_fcstd_file(path, t, nullptr, o), path, "--max-zip-total-bytes");
    o = {};
    o.limits.nodes = 0;  // the document's one object is beyond it
    expect_limit_error(freecad::read_fcstd_file(path, t, nullptr, o), path, "--max-nodes");
}

TEST(Limits, NativeNodeCountsAreCheckedBeforeDecoding) {
    const Tree cubes = row_of_cubes(20);  // 21 nodes
    std::string csgb, json;
    ASSERT_TRUE(native::encode_csgb(cubes, "m.csgb", csgb).ok);
    ASSERT_TRUE(native::encode_json(cubes, "m.json", json).ok);
    native::CsgbReadOptions csgb_options;
    native::JsonReadOptions json_options;
    csgb_options.limits.nodes = json_options.limits.nodes = 20;
    Tree t;
    expect_limit_error(native::decode_csgb(csgb, "m.csgb", t, csgb_options), "m.csgb", "--max-nodes");
    EXPECT_TRUE(t.nodes.empty());
    expect_limit_error(native::decode_json(json, "m.json", t, json_options), "m.json", "--max-nodes");
    csgb_options.limits.nodes = json_options.limits.nodes = 21;
    EXPECT_TRUE(native::decode_csgb(csgb, "m.csgb", t, csgb_options).ok);
    EXPECT_TRUE(native::decode_json(json, "m.json", t, json_options).ok);
}

TEST(Limits, NativeTriangleCountIsCheckedBeforeDecoding) {
    Tree t;
    TriangleMesh tetra;
    tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    t.meshes.push_back(tetra);
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = 0;
    t.root = t.add_leaf(p);
    std::string csgb;
    ASSERT_TRUE(native::encode_csgb(t, "mesh.csgb", csgb).ok);
    native::CsgbReadOptions o;
    o.limits.mesh_triangles = 3;
    Tree back;
    expect_limit_error(native::decode_csgb(csgb, "mesh.csgb", back, o), "mesh.csgb", "--max-triangles");
}

TEST(LimitsCli, EveryFlagIsListedAndWorksAfterTheCommand) {
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " --help", &out), 0) << out;
    for (const char* flag : {"--max-file-bytes", "--max-nodes", "--max-depth", "--max-zip-entry-bytes",
                             "--max-zip-total-bytes", "--max-triangles"})
        EXPECT_NE(out.find(flag), std::string::npos) << flag << " missing from:\n" << out;
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), csg_cubes(5));
    // Before and after the command name, for render, info and convert.
    test::expect_clean_failure(dir, "--max-nodes 3 render " + dir.file("m.csg") + " -o " + dir.file("o.png"), {"m.csg"},
                               {dir.file("m.csg") + ":4:3: 4 nodes exceed the limit of 3 (raise it with --max-nodes)"});
    test::expect_clean_failure(dir, "render " + dir.file("m.csg") + " -o " + dir.file("o.png") + " --max-nodes 3", {"m.csg"},
                               {"exceed the limit of 3"});
    test::expect_clean_failure(dir, "info " + dir.file("m.csg") + " --max-nodes 3", {"m.csg"}, {"--max-nodes"});
    test::expect_clean_failure(dir, "convert " + dir.file("m.csg") + " " + dir.file("o.csgb") + " --max-file-bytes 10", {"m.csg"},
                               {"--max-file-bytes"});
    test::expect_clean_failure(dir, "render " + dir.file("m.csg") + " -o " + dir.file("o.png") + " --max-nodes 0", {"m.csg"},
                               {"--max-nodes"});
    // Within the limit the model renders.
    ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + dir.file("m.csg") + " --size 8x8 -o " + dir.file("o.png") +
                                    " --max-nodes 6", &out), 0) << out;
}

}  // namespace
}  // namespace csgray
