// The native scene formats: bit-identical round trips, and every malformed file rejected with
// a message that names the file and the place (byte offset, or JSON path and line).
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "exporters/openscad/csg_writer.h"
#include "importers/native/csgb.h"
#include "importers/native/csgb_layout.h"
#include "importers/native/little_endian.h"
#include "importers/native/scene_json.h"
#include "importers/openscad/csg_reader.h"
#include "scenes/scenes.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using native::kRecordBytes;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

// Field by field, doubles and floats compared as bits (so -0.0 and NaN payloads count).
::testing::AssertionResult identical(const Tree& a, const Tree& b) {
    if (a.root != b.root) return ::testing::AssertionFailure() << "root " << a.root << " vs " << b.root;
    if (a.nodes.size() != b.nodes.size() || a.primitives.size() != b.primitives.size() ||
        a.polyhedra.size() != b.polyhedra.size() || a.meshes.size() != b.meshes.size())
        return ::testing::AssertionFailure() << "array sizes differ";
    for (size_t i = 0; i < a.nodes.size(); ++i)
        if (a.nodes[i].kind != b.nodes[i].kind || a.nodes[i].primitive != b.nodes[i].primitive || a.nodes[i].children != b.nodes[i].children)
            return ::testing::AssertionFailure() << "node " << i;
    for (size_t i = 0; i < a.primitives.size(); ++i) {
        const Primitive &p = a.primitives[i], &q = b.primitives[i];
        bool same = p.kind == q.kind && p.shape == q.shape && p.input_index == q.input_index && p.has_color == q.has_color &&
                    same_bits(p.cone_r0, q.cone_r0) && same_bits(p.cone_r1, q.cone_r1) && same_bits(p.torus_minor, q.torus_minor) &&
                    same_bits(p.color.r, q.color.r) &&
                    same_bits(p.color.g, q.color.g) && same_bits(p.color.b, q.color.b) && same_bits(p.color.a, q.color.a) &&
                    p.where.file == q.where.file && p.where.line == q.where.line && p.where.column == q.where.column &&
                    p.where.object == q.where.object;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 4; ++k) same = same && same_bits(p.transform.m[r][k], q.transform.m[r][k]);
        if (!same) return ::testing::AssertionFailure() << "primitive " << i;
    }
    for (size_t i = 0; i < a.polyhedra.size(); ++i) {
        const ConvexPolyhedron &p = a.polyhedra[i], &q = b.polyhedra[i];
        if (p.planes.size() != q.planes.size() || p.vertices.size() != q.vertices.size())
            return ::testing::AssertionFailure() << "polyhedron " << i;
        for (size_t k = 0; k < p.planes.size(); ++k)
            if (!same_bits(p.planes[k].normal, q.planes[k].normal) || !same_bits(p.planes[k].offset, q.planes[k].offset))
                return ::testing::AssertionFailure() << "polyhedron " << i << " plane " << k;
        for (size_t k = 0; k < p.vertices.size(); ++k)
            if (!same_bits(p.vertices[k], q.vertices[k])) return ::testing::AssertionFailure() << "polyhedron " << i << " vertex " << k;
    }
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        const TriangleMesh &p = a.meshes[i], &q = b.meshes[i];
        if (p.vertices.size() != q.vertices.size() || p.triangles != q.triangles) return ::testing::AssertionFailure() << "mesh " << i;
        for (size_t k = 0; k < p.vertices.size(); ++k)
            if (!same_bits(p.vertices[k], q.vertices[k])) return ::testing::AssertionFailure() << "mesh " << i << " vertex " << k;
        if (p.triangle_colors.size() != q.triangle_colors.size()) return ::testing::AssertionFailure() << "mesh " << i << " colour count";
        for (size_t k = 0; k < p.triangle_colors.size(); ++k) {
            const Color &c = p.triangle_colors[k], &d = q.triangle_colors[k];
            if (!same_bits(c.r, d.r) || !same_bits(c.g, d.g) || !same_bits(c.b, d.b) || !same_bits(c.a, d.a))
                return ::testing::AssertionFailure() << "mesh " << i << " triangle colour " << k;
        }
    }
    return ::testing::AssertionSuccess();
}

// A random tree with every section non-empty and a few awkward values (-0.0, long names).
Tree awkward_tree(uint64_t seed) {
    test::RandomTreeOptions o;
    o.min_leaves = 12;
    Tree t = test::random_tree(seed, o);
    t.primitives[0].transform.m[0][3] = -0.0;
    t.primitives[0].where = {"dir with spaces/\"quoted\" \xc3\xa9.csg", 7, 3, "object\twith tab"};
    t.primitives[1].has_color = false;
    t.primitives[1].color = {0.1f, 0.2f, 0.3f, 0.4f};  // kept even when unused
    t.primitives[2].where = {};
    return t;
}

std::string encode_binary(const Tree& t) {
    std::string out;
    Status st = native::encode_csgb(t, "mem.csgb", out);
    EXPECT_TRUE(st.ok) << st.to_string();
    return out;
}

std::string encode_json(const Tree& t) {
    std::string out;
    Status st = native::encode_json(t, "mem.json", out);
    EXPECT_TRUE(st.ok) << st.to_string();
    return out;
}

Status decode_binary(const std::string& bytes, Tree& out) { return native::decode_csgb(bytes, "bad.csgb", out); }

// The offset of a header count, and patching u32/u64 fields.
size_t count_offset(int section) { return native::kOffCounts + 8 * size_t(section); }
void put_u32(std::string& b, size_t at, uint32_t v) { native::store_le<uint32_t>(reinterpret_cast<unsigned char*>(&b[at]), v); }
void put_u64(std::string& b, size_t at, uint64_t v) { native::store_le<uint64_t>(reinterpret_cast<unsigned char*>(&b[at]), v); }

native::CsgbSections sections_of(const std::string& bytes) {
    std::array<uint64_t, native::kSectionCount> count{};
    for (int s = 0; s < native::kSectionCount; ++s)
        count[s] = native::load_le<uint64_t>(reinterpret_cast<const unsigned char*>(bytes.data()) + count_offset(s));
    return native::csgb_sections(count);
}

void expect_rejected(const std::string& bytes, const std::string& want) {
    Tree t;
    Status st = decode_binary(bytes, t);
    ASSERT_FALSE(st.ok) << "accepted; expected: " << want;
    const std::string msg = st.to_string();
    EXPECT_NE(msg.find("bad.csgb"), std::string::npos) << msg;
    EXPECT_NE(msg.find("byte "), std::string::npos) << msg;
    EXPECT_NE(msg.find(want), std::string::npos) << "wanted '" << want << "' in: " << msg;
    EXPECT_TRUE(t.nodes.empty() && t.primitives.empty()) << "a rejected file leaves no partial tree";
}

TEST(NativeFormat, BinaryRoundTripIsBitIdenticalOnRandomTrees) {
    for (uint64_t seed = 1; seed <= 60; ++seed) {
        const Tree t = awkward_tree(seed);
        const std::string bytes = encode_binary(t);
        Tree back;
        Status st = decode_binary(bytes, back);
        ASSERT_TRUE(st.ok) << st.to_string();
        ASSERT_TRUE(identical(t, back)) << "seed " << seed;
        EXPECT_EQ(encode_binary(back), bytes);
    }
}

TEST(NativeFormat, JsonRoundTripIsBitIdenticalOnRandomTrees) {
    for (uint64_t seed = 1; seed <= 60; ++seed) {
        const Tree t = awkward_tree(seed);
        const std::string text = encode_json(t);
        Tree back;
        Status st = native::decode_json(text, "mem.json", back);
        ASSERT_TRUE(st.ok) << st.to_string();
        ASSERT_TRUE(identical(t, back)) << "seed " << seed << "\n" << text;
        EXPECT_EQ(encode_json(back), text);
    }
}

// A tree whose last mesh carries per-triangle colours (a FreeCAD DiffuseColor), awkward values
// included; the other meshes have none.
Tree tree_with_triangle_colors(uint64_t seed) {
    Tree t = awkward_tree(seed);
    if (t.meshes.empty()) {
        TriangleMesh m;
        m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        m.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
        t.meshes.push_back(m);
    }
    TriangleMesh& m = t.meshes.back();
    m.triangle_colors.resize(m.triangles.size());
    for (size_t k = 0; k < m.triangle_colors.size(); ++k)
        m.triangle_colors[k] = {float(k % 3) / 2.f, -0.f, 1.f / 3.f, 0.6f};
    return t;
}

TEST(NativeFormat, TriangleColoursRoundTripInBothFormats) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        const Tree t = tree_with_triangle_colors(seed);
        Tree back;
        Status st = decode_binary(encode_binary(t), back);
        ASSERT_TRUE(st.ok) << st.to_string();
        EXPECT_TRUE(identical(t, back)) << "csgb, seed " << seed;
        st = native::decode_json(encode_json(t), "mem.json", back);
        ASSERT_TRUE(st.ok) << st.to_string();
        EXPECT_TRUE(identical(t, back)) << "json, seed " << seed;
    }
    // Without colours the file is what it always was: no flag, no trailer.
    const std::string plain = encode_binary(awkward_tree(1));
    EXPECT_EQ(native::load_le<uint32_t>(reinterpret_cast<const unsigned char*>(plain.data()) + native::kOffFlags), 0u);
    EXPECT_EQ(plain.size(), sections_of(plain).file_bytes);
    EXPECT_EQ(encode_json(awkward_tree(1)).find("triangle_colors"), std::string::npos);
}

TEST(NativeFormat, RejectsDamagedTriangleColours) {
    const std::string good = encode_binary(tree_with_triangle_colors(2));
    const uint64_t trailer = sections_of(good).file_bytes;
    expect_rejected(good.substr(0, good.size() - 4), "truncated inside the triangle colours");
    expect_rejected(good.substr(0, trailer), "promise triangle colours");
    std::string bad = good;
    put_u32(bad, trailer + 8, 0xfffffff0u);
    expect_rejected(bad, "triangle colours name mesh");
    bad = good + std::string(16, '\0');
    expect_rejected(bad, "unexpected bytes after the triangle colours");
    bad = good;
    put_u32(bad, native::kOffFlags, 2);
    expect_rejected(bad, "unknown flags 2");
    Tree t = tree_with_triangle_colors(3);
    t.meshes.back().triangle_colors.pop_back();
    std::string out;
    EXPECT_FALSE(native::encode_csgb(t, "mem.csgb", out).ok);
    std::string json = encode_json(tree_with_triangle_colors(3));
    const size_t at = json.find("\"triangle_colors\": [[");
    ASSERT_NE(at, std::string::npos);
    json.replace(at, std::strlen("\"triangle_colors\": [["), "\"triangle_colors\": [[1, 0, 0, 1], [");
    Tree back;
    Status st = native::decode_json(json, "mem.json", back);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("colours for"), std::string::npos) << st.to_string();
}

TEST(NativeFormat, EmptyModelRoundTrips) {
    Tree empty, back;
    ASSERT_TRUE(decode_binary(encode_binary(empty), back).ok);
    EXPECT_TRUE(back.empty());
    ASSERT_TRUE(native::decode_json(encode_json(empty), "e.json", back).ok);
    EXPECT_TRUE(back.empty());
}

TEST(NativeFormat, GeneratedScenesRoundTripThroughFiles) {
    test::TempDir dir;
    for (auto [family, variant] : {std::pair{"city", 'a'}, std::pair{"satellites", 'b'}}) {
        scenes::GeneratedScene s;
        ASSERT_TRUE(scenes::generate_scene(family, variant, scenes::kDefaultSeed, s).ok);
        const std::string path = dir.file(s.label + ".csgb");
        ASSERT_TRUE(native::write_csgb_file(path, s.tree).ok);
        const auto t0 = std::chrono::steady_clock::now();
        Tree back;
        Status st = native::read_csgb_file(path, back);
        const double ms = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e3;
        ASSERT_TRUE(st.ok) << st.to_string();
        std::printf("[ load     ] %s: %zu primitives, %.1f MB, read + validated in %.0f ms\n", path.c_str(), back.primitives.size(),
                    double(std::filesystem::file_size(path)) / 1e6, ms);
        EXPECT_TRUE(identical(s.tree, back)) << family;
        if (s.tree.primitives.size() < 10000) {
            const std::string jpath = dir.file(s.label + ".json");
            ASSERT_TRUE(native::write_json_file(jpath, s.tree).ok);
            ASSERT_TRUE(native::read_json_file(jpath, back).ok);
            EXPECT_TRUE(identical(s.tree, back)) << family << " json";
        }
    }
}

TEST(NativeFormat, CsgToNativeToCsgTextIsIdentical) {
    for (const auto& entry : std::filesystem::directory_iterator(test::source_path("examples/openscad"))) {
        if (entry.path().extension() != ".csg") continue;
        Tree tree;
        Status st = openscad::read_csg_file(entry.path().string(), tree);
        ASSERT_TRUE(st.ok) << st.to_string();
        std::string direct, via_binary, via_json;
        ASSERT_TRUE(exporters::write_csg_text(tree, direct).ok);
        Tree b, j;
        ASSERT_TRUE(decode_binary(encode_binary(tree), b).ok);
        ASSERT_TRUE(native::decode_json(encode_json(tree), "x.json", j).ok);
        ASSERT_TRUE(exporters::write_csg_text(b, via_binary).ok);
        ASSERT_TRUE(exporters::write_csg_text(j, via_json).ok);
        EXPECT_EQ(direct, via_binary) << entry.path();
        EXPECT_EQ(direct, via_json) << entry.path();
    }
}

TEST(NativeFormat, RejectsATruncatedFileAtEverySectionBoundary) {
    const std::string bytes = encode_binary(awkward_tree(3));
    const native::CsgbSections sec = sections_of(bytes);
    for (int s = 0; s < native::kSectionCount; ++s) ASSERT_GT(sec.count[s], 0u) << "section " << native::kSectionNames[s] << " is empty";
    std::vector<uint64_t> cuts{0, 4, 8, 11, 12, native::kCsgbHeaderBytes - 1};
    for (int s = 0; s < native::kSectionCount; ++s)
        for (uint64_t at : {sec.offset[s], sec.offset[s] + 1, sec.end[s] - 1, sec.end[s]}) cuts.push_back(at);
    for (uint64_t at : cuts) {
        if (at >= bytes.size()) continue;
        Tree t;
        Status st = decode_binary(bytes.substr(0, at), t);
        ASSERT_FALSE(st.ok) << "accepted a file cut at byte " << at;
        EXPECT_NE(st.to_string().find("bad.csgb"), std::string::npos) << st.to_string();
        if (at >= 12) {
            EXPECT_NE(st.to_string().find("truncated"), std::string::npos) << "cut at " << at << ": " << st.to_string();
        }
    }
    expect_rejected(bytes + std::string(8, '\0'), "unexpected bytes after the last section");
}

TEST(NativeFormat, RejectsWrongMagicAndVersion) {
    std::string bytes = encode_binary(awkward_tree(4));
    std::string bad = bytes;
    bad[1] = 'X';
    expect_rejected(bad, "magic");
    expect_rejected("cube(1);\n", "magic");
    bad = bytes;
    put_u32(bad, native::kOffVersion, native::kCsgbVersion + 1);
    expect_rejected(bad, "unsupported .csgb version " + std::to_string(native::kCsgbVersion + 1));
    bad = bytes;
    put_u32(bad, native::kOffFlags, 1);
    expect_rejected(bad, "flags");
}

TEST(NativeFormat, RejectsHostileCountsBeforeAllocating) {
    const std::string bytes = encode_binary(awkward_tree(5));
    for (int s = 0; s < native::kSectionCount; ++s) {
        std::string bad = bytes;
        put_u64(bad, count_offset(s), uint64_t(1) << 62);  // an allocation that size would abort
        expect_rejected(bad, "exceeds the limit");
        bad = bytes;
        put_u64(bad, count_offset(s), native::kCsgbMaxCount - 1);  // within limits, far past the file
        expect_rejected(bad, "truncated");
    }
}

TEST(NativeFormat, RejectsBadIndicesSharingAndCycles) {
    // A hand-made tree: node 2 = union(node 0, node 1), leaves 0 and 1.
    Tree t;
    Primitive p;
    t.add_leaf(p);
    t.add_leaf(p);
    t.root = t.add_operation(NodeKind::Union, {0, 1});
    const std::string bytes = encode_binary(t);
    const native::CsgbSections sec = sections_of(bytes);
    const size_t child0 = sec.offset[native::kChildren], child1 = child0 + 4;

    std::string bad = bytes;
    put_u32(bad, child1, 9);
    expect_rejected(bad, "child 1 is node 9, but there are 3");
    bad = bytes;
    put_u32(bad, child1, 0);
    expect_rejected(bad, "already has parent");  // shared
    bad = bytes;
    put_u32(bad, child1, 2);
    expect_rejected(bad, "is the root (a cycle)");
    bad = bytes;
    put_u32(bad, native::kOffRoot, 7);
    expect_rejected(bad, "root 7 is not a node");
    bad = bytes;
    put_u32(bad, sec.offset[native::kNodes] + 4, 5);  // leaf 0's primitive
    expect_rejected(bad, "primitive 5 does not exist");
    bad = bytes;
    put_u32(bad, sec.offset[native::kNodes] + 2 * kRecordBytes[native::kNodes] + 8, 3);  // the union's child count
    expect_rejected(bad, "children");
    (void)child0;

    // A cycle away from the root: node 3 = union(node 4), node 4 = union(node 3).
    Tree c = t;
    c.nodes.push_back({NodeKind::Union, kNoIndex, {4}});
    c.nodes.push_back({NodeKind::Union, kNoIndex, {3}});
    std::string out;
    Status st = native::encode_csgb(c, "cyclic.csgb", out);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("cycle"), std::string::npos) << st.to_string();
    // The writer refuses it, so build the file by patching a valid one with the same counts.
    Tree d = t;
    d.nodes.push_back({NodeKind::Union, kNoIndex, {0}});
    d.nodes.push_back({NodeKind::Union, kNoIndex, {1}});
    d.nodes[2].children = {3, 4};
    bad = encode_binary(d);
    const native::CsgbSections dsec = sections_of(bad);
    put_u32(bad, dsec.offset[native::kChildren] + 8, 4);   // node 3's child: node 4
    put_u32(bad, dsec.offset[native::kChildren] + 12, 3);  // node 4's child: node 3
    put_u32(bad, dsec.offset[native::kChildren] + 0, 0);
    put_u32(bad, dsec.offset[native::kChildren] + 4, 1);
    expect_rejected(bad, "node 3 is in a cycle");
}

TEST(NativeFormat, RejectsNonFiniteNumbersAndOutOfRangeValues) {
    const std::string bytes = encode_binary(awkward_tree(6));
    const native::CsgbSections sec = sections_of(bytes);
    const size_t prim = sec.offset[native::kPrimitives];
    std::string bad = bytes;
    native::store_le<double>(reinterpret_cast<unsigned char*>(&bad[prim + native::kPrimTransform + 8]), std::nan(""));
    expect_rejected(bad, "transform is not finite");
    bad = bytes;
    native::store_le<float>(reinterpret_cast<unsigned char*>(&bad[prim + native::kPrimColor]), 2.0f);
    expect_rejected(bad, "colour");
    bad = bytes;
    put_u32(bad, prim + native::kPrimKind, 9);
    expect_rejected(bad, "unknown kind 9");
    bad = bytes;
    put_u32(bad, prim + native::kPrimFile, 1000);
    expect_rejected(bad, "refers to string 1000");
    bad = bytes;
    native::store_le<double>(reinterpret_cast<unsigned char*>(&bad[sec.offset[native::kPlanes]]), INFINITY);
    expect_rejected(bad, "plane 0 is not finite");
    bad = bytes;
    put_u32(bad, sec.offset[native::kTriangles], 100000);
    expect_rejected(bad, "refers to vertex 100000");
}

TEST(NativeJson, ReadsTheDocumentedExample) {
    std::ifstream doc(test::source_path("docs/native_format.md"));
    ASSERT_TRUE(doc) << "docs/native_format.md";
    std::stringstream ss;
    ss << doc.rdbuf();
    const std::string md = ss.str();
    const size_t start = md.find("```json\n");
    ASSERT_NE(start, std::string::npos);
    const size_t end = md.find("```", start + 8);
    Tree t;
    Status st = native::decode_json(md.substr(start + 8, end - start - 8), "docs/native_format.md", t);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_GE(t.primitives.size(), 3u);
}

Status decode_text(const std::string& text, Tree& t) { return native::decode_json(text, "hand.json", t); }

TEST(NativeJson, ReportsSyntaxErrorsWithLineAndColumn) {
    Tree t;
    Status st = decode_text("{\n  \"format\": \"csgray-scene\",\n  \"version\": 1,,\n}", t);
    ASSERT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "hand.json");
    EXPECT_EQ(st.where.line, 3) << st.to_string();
    EXPECT_NE(st.message.find("invalid JSON"), std::string::npos) << st.to_string();
    st = decode_text(std::string(100, '[') + std::string(100, ']'), t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("nesting"), std::string::npos) << st.to_string();
}

const char* kSmall = R"({
  "format": "csgray-scene", "version": 1, "root": 2,
  "nodes": [{"leaf": 0}, {"leaf": 1}, {"difference": [0, 1]}],
  "primitives": [
    {"kind": "box"},
    {"kind": "sphere", "transform": [[0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 0.5, 0]]}
  ]
})";

TEST(NativeJson, ReportsSchemaErrorsWithPathAndLine) {
    Tree t;
    ASSERT_TRUE(decode_text(kSmall, t).ok);
    EXPECT_EQ(t.primitives[1].input_index, 1u);  // defaults: position in the array
    struct Case {
        std::string from, to, want;
        int line;
    };
    const Case cases[] = {
        {"\"sphere\"", "\"ball\"", "at /primitives/1/kind: unknown primitive kind", 6},
        {"[0.5, 0, 0, 0], [0, 0.5", "[0.5, 0, 0], [0, 0.5", "at /primitives/1/transform/0: expected an array of 4", 6},
        {"\"version\": 1", "\"version\": 3", "unsupported version 3", 2},
        {"[0, 1]}]", "[0, 0]}]", "at /nodes/2/difference/1: node 2 child 1: node 0 already has parent", 3},
        {"[0, 1]}]", "[0, 2]}]", "is the root (a cycle)", 3},
        {"[0, 1]}]", "[0, 7]}]", "child 1 is node 7, but there are 3", 3},
        {"{\"leaf\": 1}", "{\"leaf\": -1}", "at /nodes/1/leaf: expected a non-negative integer", 3},
        {"{\"kind\": \"box\"}", "{\"kind\": \"box\", \"colour\": [1, 0, 0]}", "unknown key \"colour\"", 5},
    };
    for (const Case& c : cases) {
        std::string text = kSmall;
        const size_t at = text.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.from;
        text.replace(at, c.from.size(), c.to);
        Status st = decode_text(text, t);
        ASSERT_FALSE(st.ok) << c.to;
        EXPECT_NE(st.message.find(c.want), std::string::npos) << st.to_string();
        EXPECT_EQ(st.where.file, "hand.json");
        EXPECT_EQ(st.where.line, c.line) << st.to_string();
    }
}

TEST(NativeFormat, WritersGoThroughAtomicFiles) {
    test::TempDir dir;
    const std::string path = dir.file("x.csgb");
    { std::ofstream(path) << "old"; }
    Tree bad = awkward_tree(1);
    bad.nodes[bad.root].children.push_back(bad.root);  // a cycle: the writer must refuse it
    EXPECT_FALSE(native::write_csgb_file(path, bad).ok);
    EXPECT_FALSE(native::write_json_file(dir.file("x.json"), bad).ok);
    std::ifstream in(path);
    std::string content((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(content, "old");
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) ++files, (void)e;
    EXPECT_EQ(files, 1u) << "no temporary files left behind";
}

TEST(NativeFormat, ReadErrorsNameTheFile) {
    Tree t;
    Status st = native::read_csgb_file("/nonexistent/scene.csgb", t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("/nonexistent/scene.csgb"), std::string::npos);
    st = native::read_json_file("/nonexistent/scene.json", t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("/nonexistent/scene.json"), std::string::npos);
}

}  // namespace
}  // namespace csgray
