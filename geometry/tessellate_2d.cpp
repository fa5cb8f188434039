#include "geometry/tessellate_2d.h"

#include <GL/glu.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

namespace csgray::geometry {

namespace {

// What the callbacks fill; GLU hands it back as polygon_data.
struct Sink {
    Triangles2d* out = nullptr;
    std::vector<std::array<GLdouble, 3>> extra;  // combined points, kept alive until the end
    uint32_t corner[3] = {0, 0, 0};
    int corners = 0;
    bool failed = false;
    std::string error;
    uint64_t max_triangles = 0;
};

uint32_t index_of(void* data) { return uint32_t(reinterpret_cast<uintptr_t>(data)); }
void* data_of(uint32_t index) { return reinterpret_cast<void*>(uintptr_t(index)); }

void GLAPIENTRY on_begin(GLenum type, void* user) {
    Sink& s = *static_cast<Sink*>(user);
    // With an edge-flag callback GLU emits plain triangles only.
    if (type != GL_TRIANGLES) s.failed = true, s.error = "GLU tessellator emitted a primitive other than triangles";
    s.corners = 0;
}

void GLAPIENTRY on_vertex(void* vertex, void* user) {
    Sink& s = *static_cast<Sink*>(user);
    s.corner[s.corners++] = index_of(vertex);
    if (s.corners < 3) return;
    s.corners = 0;
    if (s.out->triangles.size() >= s.max_triangles) {
        s.failed = true;
        s.error = "the tessellation exceeds " + std::to_string(s.max_triangles) + " triangles";
        return;
    }
    if (!s.failed) s.out->triangles.push_back({s.corner[0], s.corner[1], s.corner[2]});
}

void GLAPIENTRY on_edge_flag(GLboolean, void*) {}

void GLAPIENTRY on_combine(GLdouble coords[3], void* /*vertex_data*/[4], GLfloat /*weight*/[4], void** out_data,
                           void* user) {
    Sink& s = *static_cast<Sink*>(user);
    const uint32_t index = uint32_t(s.out->points.size());
    s.out->points.push_back({coords[0], coords[1]});
    *out_data = data_of(index);
}

void GLAPIENTRY on_error(GLenum code, void* user) {
    Sink& s = *static_cast<Sink*>(user);
    s.failed = true;
    const GLubyte* text = gluErrorString(code);
    s.error = std::string("GLU tessellator: ") + (text ? reinterpret_cast<const char*>(text) : "error");
}

struct TessDeleter {
    void operator()(GLUtesselator* t) const { gluDeleteTess(t); }
};

}  // namespace

Status tessellate_2d(const Polygon2d& polygon, Triangles2d& out, uint64_t max_triangles) {
    out = Triangles2d{};
    size_t total = 0;
    for (const Outline2d& o : polygon.outlines) {
        for (const Vec2& v : o.points)
            if (!std::isfinite(v.x) || !std::isfinite(v.y)) return Status::error({}, "tessellate: a point is not finite");
        if (o.points.size() >= 3) total += o.points.size();
    }
    if (total == 0) return Status::success();
    if (total >= (uint64_t(1) << 31)) return Status::error({}, "tessellate: too many points");

    std::vector<std::array<GLdouble, 3>> coords;
    coords.reserve(total);
    out.points.reserve(total);
    std::unique_ptr<GLUtesselator, TessDeleter> tess(gluNewTess());
    if (!tess) return Status::error({}, "GLU tessellator could not be created");
    Sink sink;
    sink.out = &out;
    sink.max_triangles = max_triangles;
    gluTessCallback(tess.get(), GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(on_begin));
    gluTessCallback(tess.get(), GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(on_vertex));
    gluTessCallback(tess.get(), GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(on_edge_flag));
    gluTessCallback(tess.get(), GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(on_combine));
    gluTessCallback(tess.get(), GLU_TESS_ERROR_DATA, reinterpret_cast<_GLUfuncptr>(on_error));
    // Odd winding: CGAL's odd nesting levels, the region OpenSCAD's caps fill.
    gluTessProperty(tess.get(), GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessNormal(tess.get(), 0, 0, 1);
    gluTessBeginPolygon(tess.get(), &sink);
    for (const Outline2d& o : polygon.outlines) {
        if (o.points.size() < 3) continue;
        gluTessBeginContour(tess.get());
        for (const Vec2& v : o.points) {
            const uint32_t index = uint32_t(out.points.size());
            out.points.push_back(v);
            coords.push_back({v.x, v.y, 0});
            gluTessVertex(tess.get(), coords.back().data(), data_of(index));
        }
        gluTessEndContour(tess.get());
    }
    gluTessEndPolygon(tess.get());
    if (sink.failed) {
        out = Triangles2d{};
        return Status::error({}, sink.error);
    }
    // With the normal +z GLU's triangles wind counter-clockwise; none is turned one by one, since
    // turning a sliver that rounding calls clockwise would break the orientation of its edges.
    return Status::success();
}

}  // namespace csgray::geometry
