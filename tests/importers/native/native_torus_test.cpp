// The torus in the native formats: .csgb version 2 and .json carry its tube radius bit for bit,
// version 1 files (no torus field) still read, and the tree check refuses tubes outside (0, 1].
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "importers/native/csgb.h"
#include "importers/native/csgb_layout.h"
#include "importers/native/little_endian.h"
#include "importers/native/scene_json.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Tree torus_tree(double minor) {
    Tree t;
    Primitive p;
    p.kind = PrimitiveKind::Torus;
    p.torus_minor = minor;
    p.transform = Affine::translation({1, 0, 3}) * Affine::scaling({2, 0.5, 1});
    p.transform.m[1][3] = -0.0;  // a sign only a bit-exact format keeps
    p.where = {"ring.FCStd", 0, 0, "Torus001"};
    uint32_t a = t.add_leaf(p);
    Primitive s;
    s.kind = PrimitiveKind::Sphere;
    uint32_t b = t.add_leaf(s);
    t.root = t.add_operation(NodeKind::Difference, {a, b});
    return t;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(NativeTorus, TubeRadiusRoundTripsBitForBitInBothFormats) {
    // An awkward radius (not a short decimal) and both ends of the range.
    for (double minor : {std::nextafter(0.1, 1.0), 0.01, 1.0, std::numeric_limits<double>::denorm_min()}) {
        Tree t = torus_tree(minor);
        std::string bytes, text;
        ASSERT_TRUE(native::encode_csgb(t, "t.csgb", bytes).ok);
        ASSERT_TRUE(native::encode_json(t, "t.json", text).ok);
        Tree from_bytes, from_text;
        Status sb = native::decode_csgb(bytes, "t.csgb", from_bytes), sj = native::decode_json(text, "t.json", from_text);
        ASSERT_TRUE(sb.ok) << sb.to_string();
        ASSERT_TRUE(sj.ok) << sj.to_string();
        for (const Tree* back : {&from_bytes, &from_text}) {
            ASSERT_EQ(back->primitives.size(), 2u);
            EXPECT_EQ(back->primitives[0].kind, PrimitiveKind::Torus);
            EXPECT_TRUE(same_bits(back->primitives[0].torus_minor, minor));
            EXPECT_TRUE(same_bits(back->primitives[1].torus_minor, t.primitives[1].torus_minor));
            EXPECT_TRUE(same_bits(back->primitives[0].transform.m[1][3], -0.0));
        }
        EXPECT_NE(text.find("\"kind\": \"torus\""), std::string::npos);
    }
}

// The version-2 file rewritten as version 1: primitive records without their last 8 bytes.
std::string as_version_1(const std::string& v2) {
    const auto* base = reinterpret_cast<const unsigned char*>(v2.data());
    std::array<uint64_t, native::kSectionCount> count{};
    for (int s = 0; s < native::kSectionCount; ++s) count[s] = native::load_le<uint64_t>(base + native::kOffCounts + 8 * s);
    native::CsgbSections from = native::csgb_sections(count, 2), to = native::csgb_sections(count, 1);
    std::string out(to.file_bytes, '\0');
    auto* dst = reinterpret_cast<unsigned char*>(out.data());
    std::memcpy(dst, base, native::kCsgbHeaderBytes);
    native::store_le<uint32_t>(dst + native::kOffVersion, 1);
    for (int s = 0; s < native::kSectionCount; ++s) {
        uint64_t in_size = native::record_bytes(s, 2), out_size = native::record_bytes(s, 1);
        for (uint64_t i = 0; i < count[s]; ++i) std::memcpy(dst + to.offset[s] + i * out_size, base + from.offset[s] + i * in_size, out_size);
    }
    return out;
}

TEST(NativeTorus, VersionOneFilesStillReadAndCannotHoldATorus) {
    test::RandomTreeOptions o;
    o.min_leaves = 10;
    Tree t = test::random_tree(4, o);
    for (Primitive& p : t.primitives)
        if (p.kind == PrimitiveKind::Torus) p.kind = PrimitiveKind::Sphere, p.torus_minor = Primitive{}.torus_minor;
    std::string v2;
    ASSERT_TRUE(native::encode_csgb(t, "t.csgb", v2).ok);
    Tree back;
    Status st = native::decode_csgb(as_version_1(v2), "old.csgb", back);
    ASSERT_TRUE(st.ok) << st.to_string();
    std::string again;
    ASSERT_TRUE(native::encode_csgb(back, "t.csgb", again).ok);
    EXPECT_EQ(again, v2);  // nothing lost: version 1 held everything but the torus field

    std::string with_torus;
    ASSERT_TRUE(native::encode_csgb(torus_tree(0.3), "t.csgb", with_torus).ok);
    st = native::decode_csgb(as_version_1(with_torus), "old.csgb", back);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("old.csgb"), std::string::npos) << st.to_string();
    EXPECT_NE(st.to_string().find("torus, which version 1 files cannot hold"), std::string::npos) << st.to_string();
}

TEST(NativeTorus, TubeRadiusOutsideTheRangeIsRefused) {
    for (double bad : {0.0, -0.25, 1.0000001, std::nan(""), std::numeric_limits<double>::infinity()}) {
        std::string bytes;
        Status st = native::encode_csgb(torus_tree(bad), "t.csgb", bytes);
        EXPECT_FALSE(st.ok) << bad;
        EXPECT_NE(st.to_string().find("torus tube radius"), std::string::npos) << st.to_string();
    }
    Tree t;
    Status st = native::decode_json(R"({"format": "csgray-scene", "version": 1, "root": 0, "nodes": [{"leaf": 0}],
        "primitives": [{"kind": "torus", "minor": 1.5}]})",
                                    "ring.json", t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("ring.json"), std::string::npos) << st.to_string();
    EXPECT_NE(st.to_string().find("(0, 1]"), std::string::npos) << st.to_string();
    st = native::decode_json(R"({"format": "csgray-scene", "version": 1, "root": 0, "nodes": [{"leaf": 0}],
        "primitives": [{"kind": "torus", "minor": "thin"}]})",
                             "ring.json", t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("/primitives/0/minor"), std::string::npos) << st.to_string();
}

}  // namespace
}  // namespace csgray
