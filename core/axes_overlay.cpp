#include "core/axes_overlay.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace csgray {

namespace {

// The camera's frame and the projection to GL window coordinates (x right, y up, pixel (i, j)
// centred at (i + 0.5, j + 0.5), j = 0 the bottom row), matching primary_ray's pixel convention.
struct View {
    const Camera& cam;
    int w, h;
    Vec3 f, r, u;
    double th, a, d;
    bool ortho;

    View(const Camera& c, int width, int height) : cam(c), w(width), h(height) {
        const CameraBasis b = c.basis(w, h);
        f = b.f, r = b.r, u = b.u, th = b.th, a = b.a;
        d = c.distance();
        ortho = c.projection == Projection::Orthographic;
    }
    double view_z(Vec3 p) const { return dot(p - cam.eye, f); }
    // gluPerspective's near plane 0.1 d, glOrtho's -100 d (GLView::setupCamera).
    double near_z() const { return ortho ? -cam.ortho_backoff() : 0.1 * d; }
    void window(Vec3 p, double& x, double& y) const {
        Vec3 v = p - cam.eye;
        double z = ortho ? d : dot(v, f);
        x = (dot(v, r) / (z * th * a) + 1) * 0.5 * w;
        y = (dot(v, u) / (z * th) + 1) * 0.5 * h;
    }
    // The frame's depth convention (core/camera.h): t along the unit primary ray.
    double depth(Vec3 p) const { return ortho ? view_z(p) + cam.ortho_backoff() : length(p - cam.eye); }
};

struct Pen {
    Frame& frame;
    Rgb8 color;
    bool depth_test = true;
    bool dashed = false;
};

void plot(Pen& pen, int i, int j, double depth) {
    if (i < 0 || j < 0 || i >= pen.frame.width || j >= pen.frame.height) return;
    size_t k = size_t(pen.frame.height - 1 - j) * size_t(pen.frame.width) + size_t(i);
    // The axes are drawn before the model with GL_LESS for the model: an axis on a face shows.
    if (pen.depth_test && !(depth <= double(pen.frame.depth[k]) * (1 + 1e-6))) return;
    pen.frame.color[k] = pen.color;
}

// A GL line in window coordinates: one fragment per column (x-major) or row (y-major) whose
// centre the segment spans, the stipple counter starting at the first vertex. depth_at(s) is the
// depth at window-space fraction s.
template <class DepthAt>
void raster(Pen& pen, double x0, double y0, double x1, double y1, DepthAt depth_at) {
    double dx = x1 - x0, dy = y1 - y0;
    bool xmajor = std::fabs(dx) >= std::fabs(dy);
    double a0 = xmajor ? x0 : y0, a1 = xmajor ? x1 : y1, b0 = xmajor ? y0 : x0, span = a1 - a0;
    if (span == 0) return;
    double slope = (xmajor ? dy : dx) / span;
    int step = span > 0 ? 1 : -1;
    // First and last centre c + 0.5 in [a0, a1) (towards a1), the loop clamped to the viewport
    // (in doubles: a clipped end may project far outside it).
    double first = step > 0 ? std::ceil(a0 - 0.5) : std::floor(a0 - 0.5);
    double last = step > 0 ? std::ceil(a1 - 0.5) - 1 : std::floor(a1 - 0.5) + 1;
    const double limit = xmajor ? pen.frame.width : pen.frame.height;
    int lo = int(std::clamp(std::min(first, last), -1.0, limit + 1));
    int hi = int(std::clamp(std::max(first, last), -2.0, limit));
    for (int c = lo; c <= hi; ++c) {
        double counter = (c - first) * step;  // fragments since the first vertex
        if (counter < 0) continue;
        if (pen.dashed && !((0xAAAA >> (int(std::fmod(std::floor(counter / 3), 16.0)))) & 1)) continue;
        double s = (c + 0.5 - a0) / span;
        double b = b0 + slope * (c + 0.5 - a0);
        int other = int(std::floor(b));
        double depth = depth_at(s);
        if (xmajor) plot(pen, c, other, depth);
        else plot(pen, other, c, depth);
    }
}

// A world-space segment under the camera, clipped at the near plane.
void segment(Pen& pen, const View& v, Vec3 p0, Vec3 p1) {
    double z0 = v.view_z(p0), z1 = v.view_z(p1), zn = v.near_z();
    if (z0 < zn && z1 < zn) return;
    if (z0 < zn) p0 = p0 + (p1 - p0) * ((zn - z0) / (z1 - z0)), z0 = zn;
    if (z1 < zn) p1 = p1 + (p0 - p1) * ((zn - z1) / (z0 - z1)), z1 = zn;
    double x0, y0, x1, y1;
    v.window(p0, x0, y0);
    v.window(p1, x1, y1);
    raster(pen, x0, y0, x1, y1, [&](double s) {
        // Perspective-correct: 1/z is linear in window space.
        double t = v.ortho ? s : (s / z1) / ((1 - s) / z0 + s / z1);
        return v.depth(p0 + (p1 - p0) * t);
    });
}

// One glyph of decodeMarkerValue's seven-segment digits: the corners A B / C D / E F are
// vertices 0 1 / 2 3 / 4 5; `order` holds one vertex sequence per axis (x, y, z, -x, -y, -z),
// drawn as GL_LINES pairs, a GL_LINE_STRIP or a GL_LINE_LOOP.
enum class Strokes { Pairs, Strip, Loop };
struct Glyph {
    char c;
    Strokes kind;
    int n;
    int order[6][7];
};
// The tables of GLView::decodeMarkerValue (2021.01), per character and axis.
const Glyph kGlyphs[] = {
    {'1', Strokes::Pairs, 2, {{0, 4}, {0, 4}, {0, 4}, {0, 4}, {0, 4}, {0, 4}}},
    {'2', Strokes::Strip, 6,
     {{0, 1, 3, 2, 4, 5}, {1, 0, 2, 3, 5, 4}, {1, 0, 2, 3, 5, 4}, {1, 0, 2, 3, 5, 4}, {0, 1, 3, 2, 4, 5}, {0, 1, 3, 2, 4, 5}}},
    {'3', Strokes::Strip, 7,
     {{0, 1, 3, 2, 3, 5, 4}, {1, 0, 2, 3, 2, 4, 5}, {1, 0, 2, 3, 2, 4, 5}, {1, 0, 2, 3, 2, 4, 5}, {0, 1, 3, 2, 3, 5, 4},
      {0, 1, 3, 2, 3, 5, 4}}},
    {'4', Strokes::Strip, 5, {{0, 2, 3, 1, 5}, {1, 3, 2, 0, 4}, {1, 3, 2, 0, 4}, {1, 3, 2, 0, 4}, {0, 2, 3, 1, 5}, {0, 2, 3, 1, 5}}},
    {'5', Strokes::Strip, 6,
     {{1, 0, 2, 3, 5, 4}, {0, 1, 3, 2, 4, 5}, {0, 1, 3, 2, 4, 5}, {0, 1, 3, 2, 4, 5}, {1, 0, 2, 3, 5, 4}, {1, 0, 2, 3, 5, 4}}},
    {'6', Strokes::Strip, 6,
     {{1, 0, 4, 5, 3, 2}, {0, 1, 5, 4, 2, 3}, {0, 1, 5, 4, 2, 3}, {0, 1, 5, 4, 2, 3}, {1, 0, 4, 5, 3, 2}, {1, 0, 4, 5, 3, 2}}},
    {'7', Strokes::Strip, 3, {{0, 1, 4}, {1, 0, 5}, {1, 0, 5}, {1, 0, 5}, {0, 1, 4}, {0, 1, 4}}},
    {'8', Strokes::Strip, 7,
     {{2, 3, 1, 0, 4, 5, 3}, {2, 3, 1, 0, 4, 5, 3}, {2, 3, 1, 0, 4, 5, 3}, {2, 3, 1, 0, 4, 5, 3}, {2, 3, 1, 0, 4, 5, 3},
      {2, 3, 1, 0, 4, 5, 3}}},
    {'9', Strokes::Strip, 5, {{5, 1, 0, 2, 3}, {4, 0, 1, 3, 2}, {4, 0, 1, 3, 2}, {4, 0, 1, 3, 2}, {5, 1, 0, 2, 3}, {5, 1, 0, 2, 3}}},
    {'0', Strokes::Loop, 4, {{0, 1, 5, 4}, {0, 1, 5, 4}, {0, 1, 5, 4}, {0, 1, 5, 4}, {0, 1, 5, 4}, {0, 1, 5, 4}}},
    {'-', Strokes::Pairs, 2, {{2, 3}, {2, 3}, {2, 3}, {2, 3}, {2, 3}, {2, 3}}},
    {'.', Strokes::Pairs, 2, {{4, 5}, {4, 5}, {4, 5}, {4, 5}, {4, 5}, {4, 5}}},
    {'e', Strokes::Strip, 7,
     {{1, 0, 2, 3, 2, 4, 5}, {0, 1, 3, 2, 3, 5, 4}, {0, 1, 3, 2, 3, 5, 4}, {0, 1, 3, 2, 3, 5, 4}, {1, 0, 2, 3, 2, 4, 5},
      {1, 0, 2, 3, 2, 4, 5}}},
};

// decodeMarkerValue: the tick's value written beside it on all six half axes, in the plane of
// the tick, characters (l/60)/2 wide.
void marker_value(Pen& pen, const View& v, double i, double l) {
    std::ostringstream text;
    text << i;  // OpenSCAD's STR(i): the stream's default 6 significant digits
    const double unit = l / 60, buf = unit / 4, w = unit / 2, h = unit + buf, wk = w + buf;
    static const int ax[6][3] = {{0, 1, 2}, {1, 0, 2}, {1, 2, 0}, {0, 1, 2}, {1, 0, 2}, {1, 2, 0}};
    pen.dashed = false;
    for (int di = 0; di < 6; ++di) {
        double polarity = di > 2 ? -1 : 1;
        std::string digits = (di > 2 ? "-" : "") + text.str();
        if (di > 0 && di < 4) std::reverse(digits.begin(), digits.end());
        for (size_t k = 0; k < digits.size(); ++k) {
            const Glyph* g = nullptr;
            for (const Glyph& cand : kGlyphs)
                if (cand.c == digits[k]) g = &cand;
            if (!g) continue;  // OpenSCAD draws nothing for other characters either
            double x = i + double(k) * wk;
            double local[6][3] = {{polarity * (x - w / 2), h, 0},       {polarity * (x + w / 2), h, 0},
                                  {polarity * (x - w / 2), h / 2 + buf, 0}, {polarity * (x + w / 2), h / 2 + buf, 0},
                                  {polarity * (x - w / 2), buf, 0},     {polarity * (x + w / 2), buf, 0}};
            auto vertex = [&](int idx) {
                const double* c = local[idx];
                return Vec3{c[ax[di][0]], c[ax[di][1]], c[ax[di][2]]};
            };
            const int* o = g->order[di];
            if (g->kind == Strokes::Pairs) {
                for (int j = 0; j + 1 < g->n; j += 2) segment(pen, v, vertex(o[j]), vertex(o[j + 1]));
            } else {
                for (int j = 0; j + 1 < g->n; ++j) segment(pen, v, vertex(o[j]), vertex(o[j + 1]));
                if (g->kind == Strokes::Loop) segment(pen, v, vertex(o[g->n - 1]), vertex(o[0]));
            }
        }
    }
}

void large_axes(Pen& pen, const View& v, bool scales) {
    const double l = v.d;  // cam.zoomValue()
    const Vec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sign : {1, -1}) {
        pen.dashed = sign < 0;
        for (const Vec3& e : axis) segment(pen, v, Vec3{}, e * (sign * l));
    }
    if (!scales) return;
    // showScalemarkers: a tick every 10^floor(log10 l) / 10, every tenth twice as long, each
    // pointing along -y (x axis) or -x (y and z axes).
    const double l_adjusted = std::pow(10.0, std::floor(std::log10(l)));
    const double tick = l_adjusted / 10.0;
    int count = 0;
    for (double i = 0; i < l; i += tick, ++count) {
        const bool major = count > 0 && count % 10 == 0;
        // Numbers at the major ticks, and at every second one while few majors are in view.
        if (major || (count > 0 && count % 2 == 0 && l / l_adjusted < 3)) marker_value(pen, v, i, l);
        const double len = l / (major ? 30.0 : 60.0);
        for (int sign : {1, -1}) {
            pen.dashed = sign < 0;
            double p = sign * i;
            segment(pen, v, {p, 0, 0}, {p, -len, 0});
            segment(pen, v, {0, p, 0}, {-len, p, 0});
            segment(pen, v, {0, 0, p}, {-len, 0, p});
        }
    }
}

// showSmallaxes: a 10-unit cross in a 90-unit-high ortho view shifted to NDC (-0.8, -0.8), with
// X, Y and Z drawn as 6-pixel strokes at 12 units, on top of everything.
void small_axes(Pen& pen, const View& v, Rgb8 label_color) {
    pen.depth_test = false;
    pen.dashed = false;
    auto window = [&](Vec3 e, double len, double& x, double& y) {
        double nx = -0.8 + dot(e, v.r) * len / (90.0 * v.a), ny = -0.8 + dot(e, v.u) * len / 90.0;
        x = (nx + 1) * 0.5 * v.w;
        y = (ny + 1) * 0.5 * v.h;
    };
    auto flat = [](double) { return 0.0; };
    const Vec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const Rgb8 colors[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    double ox, oy;
    window(axis[0], 0, ox, oy);
    for (int k = 0; k < 3; ++k) {
        double x, y;
        window(axis[k], 10, x, y);
        pen.color = colors[k];
        raster(pen, ox, oy, x, y, flat);
    }
    pen.color = label_color;
    double lx[3], ly[3];
    for (int k = 0; k < 3; ++k) {
        window(axis[k], 12, lx[k], ly[k]);
        lx[k] = std::round(lx[k]), ly[k] = std::round(ly[k]);
    }
    const double d = 3;
    auto stroke = [&](int k, double ax, double ay, double bx, double by) {
        raster(pen, lx[k] + ax, ly[k] + ay, lx[k] + bx, ly[k] + by, flat);
    };
    stroke(0, -d, -d, d, d), stroke(0, -d, d, d, -d);                               // X
    stroke(1, -d, -d, d, d), stroke(1, -d, d, 0, 0);                                // Y
    stroke(2, -d, -d, d, -d), stroke(2, -d, d, d, d), stroke(2, -d, -d, d, d);    // Z
}

}  // namespace

void draw_axes(const Camera& camera, const AxesStyle& style, Frame& frame) {
    if (!style.axes || frame.width <= 0 || frame.height <= 0) return;
    View v(camera, frame.width, frame.height);
    Pen pen{frame, style.color};
    large_axes(pen, v, style.scales);
    small_axes(pen, v, style.color);
}

}  // namespace csgray
