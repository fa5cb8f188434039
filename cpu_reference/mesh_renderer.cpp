#include "cpu_reference/mesh_renderer.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>

namespace csgray {

struct MeshRenderer::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<Vec3> normals;  // per triangle, unit, outward (counter-clockwise seen from outside)
};

MeshRenderer::MeshRenderer(const FlatScene& scene, TriangleMesh mesh, std::vector<int32_t> face_ids,
                           RendererOptions options)
    : mesh_(std::move(mesh)), face_ids_(std::move(face_ids)), options_(options), impl_(std::make_unique<Impl>()) {
    face_ids_.resize(mesh_.triangles.size(), -1);
    std::unordered_map<int32_t, uint32_t> primitive_of_id;
    for (uint32_t i = 0; i < scene.primitives.size(); ++i) primitive_of_id.emplace(int32_t(scene.primitives[i].info.y), i);
    face_primitive_.resize(mesh_.triangles.size());
    for (size_t f = 0; f < mesh_.triangles.size(); ++f) {
        auto it = primitive_of_id.find(face_ids_[f]);
        // A face of a leaf the flat scene does not have still needs a colour: the first primitive's.
        face_primitive_[f] = it != primitive_of_id.end() ? it->second : 0;
        const auto& t = mesh_.triangles[f];
        Vec3 n = cross(mesh_.vertices[t[1]] - mesh_.vertices[t[0]], mesh_.vertices[t[2]] - mesh_.vertices[t[0]]);
        double len = length(n);
        impl_->normals.push_back(len > 0 ? n / len : Vec3{0, 0, 1});
    }
    if (mesh_.triangles.empty() || scene.primitives.empty()) return;

    // Embree's triangle geometry: its BVH and ray-triangle test are what this backend is for.
    impl_->device = rtcNewDevice(nullptr);
    impl_->scene = rtcNewScene(impl_->device);
    // Robust mode: watertight triangle tests, so a ray through a shared edge never slips between.
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh_.vertices.size()));
    for (size_t i = 0; i < mesh_.vertices.size(); ++i)
        v[3 * i] = float(mesh_.vertices[i].x), v[3 * i + 1] = float(mesh_.vertices[i].y), v[3 * i + 2] = float(mesh_.vertices[i].z);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), mesh_.triangles.size()));
    for (size_t i = 0; i < mesh_.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) idx[3 * i + size_t(k)] = mesh_.triangles[i][size_t(k)];
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(impl_->scene);
}

MeshRenderer::~MeshRenderer() {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

Status MeshRenderer::trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) {
    auto start = std::chrono::steady_clock::now();
    auto body = [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
            hits[i] = RayHit{};
            if (!impl_->scene) continue;
            const Ray& r = rays[i];
            float tnear = float(std::max(0.0, r.tmin));
            // Embree works in float; t is recomputed in double against the hit triangle's plane,
            // and a hit that then falls at or before tmin is skipped by casting again past it.
            for (int attempt = 0; attempt < 8; ++attempt) {
                RTCIntersectContext ctx;
                rtcInitIntersectContext(&ctx);
                RTCRayHit rh{};
                rh.ray.org_x = float(r.origin.x), rh.ray.org_y = float(r.origin.y), rh.ray.org_z = float(r.origin.z);
                rh.ray.dir_x = float(r.direction.x), rh.ray.dir_y = float(r.direction.y), rh.ray.dir_z = float(r.direction.z);
                rh.ray.tnear = tnear;
                rh.ray.tfar = INFINITY;
                rh.ray.mask = 0xffffffffu;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(impl_->scene, &ctx, &rh);
                if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
                const uint32_t f = rh.hit.primID;
                const Vec3& n = impl_->normals[f];
                const Vec3& p0 = mesh_.vertices[mesh_.triangles[f][0]];
                double denom = dot(n, r.direction);
                double t = std::fabs(denom) > 0 ? dot(n, p0 - r.origin) / denom : double(rh.ray.tfar);
                if (!std::isfinite(t) || std::fabs(t - rh.ray.tfar) > 1e-3 * std::max(1.0, std::fabs(t))) t = rh.ray.tfar;
                if (t <= r.tmin) {
                    tnear = std::nextafter(rh.ray.tfar, INFINITY);
                    continue;
                }
                RayHit& out = hits[i];
                out.t = t;
                out.normal = n;
                out.primitive = face_primitive_[f];
                out.id = face_ids_[f];
                break;
            }
        }
    };
    // A task arena caps the threads for --threads without touching TBB's global state.
    tbb::task_arena arena(options_.threads > 0 ? options_.threads : tbb::task_arena::automatic);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 256), body); });
    stats.rays += rays.size();
    stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return Status::success();
}

}  // namespace csgray
