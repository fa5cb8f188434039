// A closed triangle mesh ray-cast with Embree's own triangles, behind the same Renderer
// interface as the CSG tracers: the `mesh` backend that shows CGAL's evaluated ground truth
// (ground_truth/) with the same camera and outputs, ids mapped back to the leaves faces came from.
#pragma once
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/flat_scene.h"
#include "core/renderer.h"
#include "core/tree.h"

namespace csgray {

class MeshRenderer : public Renderer {
public:
    // `face_ids[i]` is the input index of the leaf triangle i lies on (-1: unknown). `scene` is the
    // model as the other backends trace it; hits report the primitive of `scene` with that id,
    // so frames shade each face with its leaf's colour. Nothing of `scene` is kept.
    MeshRenderer(const FlatScene& scene, TriangleMesh mesh, std::vector<int32_t> face_ids, RendererOptions options = {});
    ~MeshRenderer() override;
    std::string name() const override { return "mesh"; }
    Status trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) override;

    const TriangleMesh& mesh() const { return mesh_; }

private:
    struct Impl;
    TriangleMesh mesh_;
    std::vector<int32_t> face_ids_;
    std::vector<uint32_t> face_primitive_;  // per triangle: index into the scene's primitives
    RendererOptions options_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace csgray
