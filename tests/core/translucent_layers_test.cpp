// The layer compositing of core/translucent_layers.h: opaque frames are untouched, layers are
// composited front to back with the over operator, bounded, flush-safe and depth-tested.
// Expected colours are written from the over operator and OpenSCAD's preview light on the face-on
// planes used (lit colour = the colour times 0.2 + 1/sqrt(3): the light comes from eye-space
// (-1, 1, 1)), never read from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/flatten.h"
#include "core/render_frame.h"
#include "core/translucent_layers.h"
#include "cpu_reference/embree_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

constexpr Rgb8 kBackground{255, 255, 229};
const double kLit = 255 * (0.2 + 1 / std::sqrt(3.0));  // a full channel of a face-on plate, lit

Primitive box(Vec3 lo, Vec3 hi, Color c, uint32_t index) {
    Primitive p;
    p.kind = PrimitiveKind::Box;
    p.transform = Affine::translation(lo) * Affine::scaling(hi - lo);
    p.color = c;
    p.has_color = true;
    p.input_index = index;
    return p;
}

Tree union_of(std::vector<Primitive> ps) {
    Tree t;
    std::vector<uint32_t> leaves;
    for (Primitive& p : ps) leaves.push_back(t.add_leaf(std::move(p)));
    t.root = leaves.size() == 1 ? leaves[0] : t.add_operation(NodeKind::Union, leaves);
    return t;
}

// Looks along +y at the origin; with an odd size the centre pixel's ray is exactly +y, so a
// face-on plate is lit by 0.2 + 1/sqrt(3).
Camera front_camera() {
    Camera c;
    c.eye = {0, -50, 0};
    c.target = {0, 0, 0};
    return c;
}
constexpr int kSize = 9;
constexpr size_t kCentre = size_t(kSize / 2) * kSize + kSize / 2;

Frame render(const FlatScene& scene, std::span<const OverlayPass> overlays = {}) {
    EmbreeRenderer r(scene);
    TraceStats stats;
    FrameRenderer fr;
    Status st = fr.render(r, scene, front_camera(), kSize, kSize, stats, {}, overlays);
    EXPECT_TRUE(st.ok) << st.to_string();
    return fr.frame();
}

// Front to back: C = sum T_i a_i c_i, T_{i+1} = T_i (1 - a_i), then T times what is behind.
double over(const std::vector<double>& colours, const std::vector<double>& alphas, double behind) {
    double c = 0, t = 1;
    for (size_t i = 0; i < colours.size(); ++i) c += t * alphas[i] * colours[i], t *= 1 - alphas[i];
    return c + t * behind;
}

void expect_channel(uint8_t got, double want) { EXPECT_NEAR(got, want, 1.0); }

// Property (fixed seeds): all alphas 1 and no overlay, the frame is bit for bit the single-hit
// frame (trace, then the preview shade of the first hit, or the background).
TEST(TranslucentLayers, OpaqueFramesAreBitIdenticalToTheSingleHitFrame) {
    for (uint64_t seed = 1; seed <= uint64_t(test::property_cases(12)); ++seed) {
        Tree tree = test::random_tree(seed);
        FlatScene scene = flatten(tree);
        ASSERT_FALSE(needs_layers(scene, {}));
        Camera cam = fit_camera(scene.bounds, 48, 32);
        EmbreeRenderer r(scene);
        TraceStats stats;
        FrameRenderer fr;
        ASSERT_TRUE(fr.render(r, scene, cam, 48, 32, stats).ok);
        std::vector<Ray> rays;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 48; ++x) rays.push_back(cam.primary_ray(x, y, 48, 32));
        std::vector<RayHit> hits = test::trace_with(r, rays);
        for (size_t i = 0; i < rays.size(); ++i) {
            Rgb8 want = hits[i].hit() ? preview_shade(surface_base_color(Look{}, scene.primitives[hits[i].primitive]),
                                                      hits[i].normal, preview_light(cam))
                                      : kBackground;
            const Rgb8& got = fr.frame().color[i];
            ASSERT_TRUE(got.r == want.r && got.g == want.g && got.b == want.b) << "seed " << seed << " pixel " << i;
            ASSERT_EQ(fr.frame().id[i], hits[i].id);
        }
    }
}

// A 50% red plate in front of an opaque blue one: its front and back face, then the blue.
TEST(TranslucentLayers, LayersAreCompositedFrontToBackOverTheOpaqueSurface) {
    FlatScene scene = flatten(union_of({box({-5, -2, -5}, {5, -1, 5}, {1, 0, 0, 0.5f}, 0),
                                        box({-5, 4, -5}, {5, 6, 5}, {0, 0, 1, 1}, 1)}));
    ASSERT_TRUE(needs_layers(scene, {}));
    Frame f = render(scene);
    const Rgb8 c = f.color[kCentre];
    expect_channel(c.r, over({kLit, kLit}, {0.5, 0.5}, 0));
    expect_channel(c.g, over({0, 0}, {0.5, 0.5}, 0));
    expect_channel(c.b, over({0, 0}, {0.5, 0.5}, kLit));
    // Depth and id stay the first hit's: the translucent plate's front face.
    EXPECT_NEAR(f.depth[kCentre], 48, 1e-4);
    EXPECT_EQ(f.id[kCentre], 0);
}

// Two translucent boxes sharing a face are one solid to the union: its flush inner face is no
// surface, so the ray meets two faces, not four (the next layer starts past the flush tolerance).
TEST(TranslucentLayers, AFlushInnerFaceIsNoLayer) {
    FlatScene scene = flatten(union_of({box({-5, -2, -5}, {5, 0, 5}, {1, 0, 0, 0.5f}, 0),
                                        box({-5, 0, -5}, {5, 2, 5}, {1, 0, 0, 0.5f}, 1)}));
    const Rgb8 c = render(scene).color[kCentre];
    expect_channel(c.r, over({kLit, kLit}, {0.5, 0.5}, 255));
    expect_channel(c.g, over({0, 0}, {0.5, 0.5}, 255));
    expect_channel(c.b, over({0, 0}, {0.5, 0.5}, 229));
}

// Ten 25% plates one behind the other (20 faces): the first kMaxTranslucentLayers are
// composited and the background shows through the rest, as documented.
TEST(TranslucentLayers, LayersAreBoundedAndTheBackgroundShowsThroughTheRest) {
    std::vector<Primitive> plates;
    for (int k = 0; k < 10; ++k) plates.push_back(box({-5, 2.0 * k, -5}, {5, 2.0 * k + 1, 5}, {0, 1, 0, 0.25f}, uint32_t(k)));
    FlatScene scene = flatten(union_of(plates));
    const Rgb8 c = render(scene).color[kCentre];
    std::vector<double> g(kMaxTranslucentLayers, kLit), zero(kMaxTranslucentLayers, 0), a(kMaxTranslucentLayers, 0.25);
    expect_channel(c.r, over(zero, a, 255));
    expect_channel(c.g, over(g, a, 255));
    expect_channel(c.b, over(zero, a, 229));
}

// An overlay (its own scene and renderer) in front of the model is composited over it; behind
// the model's opaque surface it is hidden; over the background it lies over the background.
TEST(TranslucentLayers, OverlaysAreDepthTestedAgainstTheModel) {
    FlatScene model = flatten(union_of({box({-5, 0, -5}, {5, 2, 5}, {0, 0, 1, 1}, 0)}));
    FlatScene front = flatten(union_of({box({-1, -4, -1}, {1, -3, 1}, {1, 0, 0, 0.5f}, 0)}));
    FlatScene behind = flatten(union_of({box({-1, 4, -1}, {1, 5, 1}, {1, 0, 0, 0.5f}, 0)}));
    EmbreeRenderer rf(front), rb(behind);
    std::vector<OverlayPass> over_front{{&rf, &front}}, over_behind{{&rb, &behind}};
    ASSERT_TRUE(needs_layers(model, over_front));
    const Rgb8 cf = render(model, over_front).color[kCentre];
    expect_channel(cf.r, over({kLit, kLit}, {0.5, 0.5}, 0));
    expect_channel(cf.b, over({0, 0}, {0.5, 0.5}, kLit));
    Frame plain = render(model), hidden = render(model, over_behind);
    for (size_t i = 0; i < plain.color.size(); ++i) {
        EXPECT_EQ(hidden.color[i].r, plain.color[i].r) << i;
        EXPECT_EQ(hidden.color[i].b, plain.color[i].b) << i;
    }
    // The model empty: the overlay over the background, and the AOVs still say "miss".
    FlatScene nothing;
    Frame f = render(nothing, over_front);
    expect_channel(f.color[kCentre].r, over({kLit, kLit}, {0.5, 0.5}, 255));
    expect_channel(f.color[kCentre].b, over({0, 0}, {0.5, 0.5}, 229));
    EXPECT_EQ(f.id[kCentre], -1);
}

// A renderer that loses its device on the second batch: the error comes back and the frame is
// misses only, never a half-composited picture.
class FailingSecondBatch : public Renderer {
public:
    explicit FailingSecondBatch(const FlatScene& s) : inner_(s) {}
    std::string name() const override { return "failing"; }
    Status trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) override {
        if (++calls_ > 1) return Status::error({}, "device lost");
        return inner_.trace(rays, hits, stats);
    }

private:
    EmbreeRenderer inner_;
    int calls_ = 0;
};

TEST(TranslucentLayers, AFailedLayerBatchLeavesMissesAndTheError) {
    FlatScene scene = flatten(union_of({box({-5, -2, -5}, {5, -1, 5}, {1, 0, 0, 0.5f}, 0)}));
    FailingSecondBatch r(scene);
    TraceStats stats;
    FrameRenderer fr;
    Status st = fr.render(r, scene, front_camera(), kSize, kSize, stats);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(fr.frame().id[kCentre], -1);
}

}  // namespace
}  // namespace csgray
