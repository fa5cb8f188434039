#include "geometry/svg_reader.h"

#include <libxml/xmlreader.h>
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <vector>

#include "core/read_file.h"
#include "geometry/clipper_2d.h"
#include "geometry/shapes_2d.h"
#include "geometry/strict_number.h"
#include "geometry/xml_document.h"

namespace csgray::geometry {

namespace {

struct M3 {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};
struct P3 {
    double x = 0, y = 0, z = 1;
};
// Eigen's Matrix3d * Vector3d for a fixed 3x3: each row's products summed left to right.
P3 apply(const M3& a, const P3& v) {
    P3 r;
    r.x = a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z;
    r.y = a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z;
    r.z = a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z;
    return r;
}
M3 make(double a, double b, double c, double d, double e, double f) {
    M3 r;
    r.m[0][0] = a, r.m[0][1] = b, r.m[0][2] = c, r.m[1][0] = d, r.m[1][1] = e, r.m[1][2] = f;
    return r;
}

using Path = std::vector<P3>;

// libsvg's parse_double: Spirit's real parser over the whole text, else 0.
double parse_double(std::string_view s) {
    double d = 0;
    return parse_strict(s, d) ? d : 0;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}
// The longest number at the start of `s` (Spirit's double_), its length in `used`.
bool leading_number(std::string_view s, double& out, size_t& used) {
    size_t skip = !s.empty() && s.front() == '+' ? 1 : 0;
    if (skip && s.size() > 1 && (s[1] == '-' || s[1] == '+')) return false;
    const auto r = std::from_chars(s.data() + skip, s.data() + s.size(), out);
    if (r.ec != std::errc()) return false;
    used = size_t(r.ptr - s.data());
    return true;
}

// boost::char_separator(dropped, kept) over `s`: tokens between dropped characters, each kept
// character a token of its own, no empty tokens.
std::vector<std::string> tokens(std::string_view s, std::string_view dropped, std::string_view kept) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (dropped.find(c) != std::string_view::npos || kept.find(c) != std::string_view::npos) {
            if (!cur.empty()) out.push_back(cur), cur.clear();
            if (kept.find(c) != std::string_view::npos) out.push_back(std::string(1, c));
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

enum class Unit { Undefined, None, Em, Ex, Px, In, Cm, Mm, Pt, Pc, Percent };
struct Length {
    double number = 0;
    Unit unit = Unit::Undefined;
};
Length parse_length(std::string_view v) {
    std::string_view s = trim(v);
    double n = 0;
    size_t used = 0;
    if (s.empty() || !leading_number(s, n, used)) return {};
    std::string_view rest = trim(s.substr(used));
    static const std::pair<const char*, Unit> units[] = {{"em", Unit::Em}, {"ex", Unit::Ex}, {"px", Unit::Px},
                                                         {"in", Unit::In}, {"cm", Unit::Cm}, {"mm", Unit::Mm},
                                                         {"pt", Unit::Pt}, {"pc", Unit::Pc}, {"%", Unit::Percent}};
    if (rest.empty()) return {n, Unit::None};
    for (const auto& [name, unit] : units)
        if (rest == name) return {n, unit};
    return {};
}

struct ViewBox {
    double x = 0, y = 0, width = 0, height = 0;
    bool valid = false;
};
ViewBox parse_viewbox(std::string_view v) {
    std::string_view s = trim(v);
    std::vector<double> parsed;
    while (!s.empty() && parsed.size() < 4) {
        double n = 0;
        size_t used = 0;
        if (!leading_number(s, n, used)) return {};
        parsed.push_back(n);
        s = trim(s.substr(used));
        if (!s.empty() && s.front() == ',' && parsed.size() < 4) s = trim(s.substr(1));
    }
    if (!s.empty() || parsed.size() != 4 || parsed[2] < 0 || parsed[3] < 0) return {};
    return {parsed[0], parsed[1], parsed[2], parsed[3], true};
}

enum class Align { None, Min, Mid, Max };
struct Alignment {
    Align x = Align::Mid, y = Align::Mid;
    bool meet = true;
};
Alignment parse_alignment(std::string_view v) {
    std::vector<std::string> words;
    for (std::string& w : tokens(v, " \t\n\r", "")) words.push_back(w);
    Alignment r;
    size_t i = 0;
    if (i < words.size() && words[i] == "defer") ++i;
    static const char* names[] = {"xMinYMin", "xMidYMin", "xMaxYMin", "xMinYMid", "xMidYMid",
                                  "xMaxYMid", "xMinYMax", "xMidYMax", "xMaxYMax"};
    if (i >= words.size()) return {};
    Alignment parsed;
    if (words[i] == "none") {
        parsed.x = parsed.y = Align::None;
    } else {
        int k = -1;
        for (int n = 0; n < 9; ++n)
            if (words[i] == names[n]) k = n;
        if (k < 0) return {};
        static const Align a[3] = {Align::Min, Align::Mid, Align::Max};
        parsed.x = a[k % 3], parsed.y = a[k / 3];
    }
    ++i;
    if (i < words.size()) {
        if (words[i] != "meet" && words[i] != "slice") return {};
        parsed.meet = words[i] == "meet";
        ++i;
    }
    if (i != words.size()) return {};
    return parsed;
}

// OpenSCAD's degree_trig: atan2 snapped to a whole degree within 3e-14; tan exact at 0, 30, 45,
// 60 and 90 (periodic by 180), NaN beyond 2^52 * 360.
double atan2_degrees(double y, double x) {
    const double degs = std::atan2(y, x) * 57.2957795130823208767;
    const double whole = std::round(degs);
    return std::fabs(degs - whole) < 3.0E-14 ? whole : degs;
}
double tan_degrees(double x) {
    constexpr double kHuge = double(1L << 26) * 360.0 * double(1L << 26);
    const double cycles_d = std::floor(x / 180.0);
    if (!(x < 180.0 && x >= 0.0)) {
        if (!(x < kHuge && x > -kHuge)) return std::numeric_limits<double>::quiet_NaN();
        x -= 180.0 * cycles_d;  // OpenSCAD's int here overflows beyond 2^31 cycles
    }
    const int cycles = std::isfinite(cycles_d) && std::fabs(cycles_d) < 2e9 ? int(cycles_d) : 0;
    const bool oppose = x > 90.0;
    if (oppose) x = 180.0 - x;
    if (x == 0.0) x = cycles % 2 == 0 ? 0.0 : -0.0;
    else if (x == 30.0) x = 0.57735026918962573106;
    else if (x == 45.0) x = 1.0;
    else if (x == 60.0) x = 1.73205080756887719318;
    else if (x == 90.0) x = cycles % 2 == 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    else x = std::tan(x * 0.017453292519943295769);
    return oppose ? -x : x;
}
// One element's transform= as libsvg's collect_transform_matrices reads it: the matrices in the
// order they apply to a point (the last listed first).
std::vector<M3> transform_matrices(std::string t) {
    auto replace_all = [&](const std::string& from, const std::string& to) {
        for (size_t at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size())) t.replace(at, from.size(), to);
    };
    replace_all("matrix", "m");
    replace_all("translate", "t");
    replace_all("scale", "s");
    replace_all("rotate", "r");
    replace_all("skewX", "x");
    replace_all("skewY", "y");
    struct Op {
        char op;
        std::vector<double> args;
    };
    std::vector<Op> ops;
    for (const std::string& tok : tokens(t, " ,()", "mtsrxy")) {
        if (tok.size() == 1 && std::string_view("mtsrxy").find(tok[0]) != std::string_view::npos) ops.push_back({tok[0], {}});
        else if (!ops.empty()) ops.back().args.push_back(parse_double(tok));
    }
    std::vector<M3> listed;  // in the order written, each op's matrices in its own order
    for (const Op& o : ops) {
        const std::vector<double>& a = o.args;
        switch (o.op) {
        case 'm':
            if (a.size() == 6) listed.push_back(make(a[0], a[2], a[4], a[1], a[3], a[5]));
            break;
        case 't':
            if (a.size() == 1 || a.size() == 2) listed.push_back(make(1, 0, a[0], 0, 1, a.size() > 1 ? a[1] : 0));
            break;
        case 's':
            if (a.size() == 1 || a.size() == 2) listed.push_back(make(a[0], 0, 0, 0, a.size() > 1 ? a[1] : a[0], 0));
            break;
        case 'r':
            if (a.size() == 1 || a.size() == 3) {
                const double s = openscad_sin_degrees(a[0]), c = openscad_cos_degrees(a[0]);
                // Written order: translate(c) rotate translate(-c).
                if (a.size() == 3) listed.push_back(make(1, 0, a[1], 0, 1, a[2]));
                listed.push_back(make(c, -s, 0, s, c, 0));
                if (a.size() == 3) listed.push_back(make(1, 0, -a[1], 0, 1, -a[2]));
            }
            break;
        case 'x':
            if (a.size() == 1) listed.push_back(make(1, tan_degrees(a[0]), 0, 0, 1, 0));
            break;
        case 'y':
            if (a.size() == 1) listed.push_back(make(1, 0, 0, tan_degrees(a[0]), 1, 0));
            break;
        default: break;
        }
    }
    std::reverse(listed.begin(), listed.end());
    return listed;
}

void draw_ellipse(Path& path, double x, double y, double rx, double ry) {
    constexpr unsigned long fn = 40;
    for (unsigned long idx = 1; idx <= fn; ++idx) {
        const double a = idx * 360.0 / fn;
        path.push_back({rx * openscad_sin_degrees(a) + x, ry * openscad_cos_degrees(a) + y, 0});
    }
}

double pow_t(double t, int e) { return std::pow(1.0 - t, e); }

double vector_angle(double ux, double uy, double vx, double vy) {
    double angle = atan2_degrees(vy, vx) - atan2_degrees(uy, ux);
    if (angle < 0) angle += 360;
    return angle;
}

void arc_to(Path& path, double x1, double y1, double rx, double ry, double x2, double y2, double angle, bool large,
            bool sweep) {
    const double cos_rad = openscad_cos_degrees(angle), sin_rad = openscad_sin_degrees(angle);
    const double dx = (x1 - x2) / 2, dy = (y1 - y2) / 2;
    const double x1_ = cos_rad * dx + sin_rad * dy, y1_ = -sin_rad * dx + cos_rad * dy;
    const double d = (x1_ * x1_) / (rx * rx) + (y1_ * y1_) / (ry * ry);
    if (d > 1) {
        rx = std::fabs(std::sqrt(d) * rx);
        ry = std::fabs(std::sqrt(d) * ry);
    }
    double t1 = rx * rx * ry * ry - rx * rx * y1_ * y1_ - ry * ry * x1_ * x1_;
    const double t2 = rx * rx * y1_ * y1_ + ry * ry * x1_ * x1_;
    if (t1 < 0) t1 = 0;
    double t3 = std::sqrt(t1 / t2);
    if (large == sweep) t3 = -t3;
    const double cx_ = t3 * rx * y1_ / ry, cy_ = t3 * -ry * x1_ / rx;
    const double cx = cos_rad * cx_ - sin_rad * cy_ + (x1 + x2) / 2.0, cy = sin_rad * cx_ + cos_rad * cy_ + (y1 + y2) / 2.0;
    const double ux = (x1_ - cx_) / rx, uy = (y1_ - cy_) / ry, vx = (-x1_ - cx_) / rx, vy = (-y1_ - cy_) / ry;
    const double theta = vector_angle(1, 0, ux, uy);
    double delta = vector_angle(ux, uy, vx, vy);
    if (!sweep) delta -= 360;
    const double steps_d = std::fabs(delta) * 10.0 / 180 + 4;
    const int steps = std::isfinite(steps_d) && steps_d < 1e6 ? int(steps_d) : 0;
    for (int a = 0; a <= steps; ++a) {
        const double phi = theta + delta * a / steps;
        const double xx = cos_rad * openscad_cos_degrees(phi) * rx - sin_rad * openscad_sin_degrees(phi) * ry;
        const double yy = sin_rad * openscad_cos_degrees(phi) * rx + cos_rad * openscad_sin_degrees(phi) * ry;
        path.push_back({xx + cx, yy + cy, 0});
    }
}

void quad_to(Path& path, double x, double y, double cx1, double cy1, double x2, double y2) {
    constexpr unsigned long fn = 20;
    for (unsigned long idx = 1; idx <= fn; ++idx) {
        const double a = idx * (1.0 / double(fn));
        path.push_back({x * pow_t(a, 2) + cx1 * 2 * pow_t(a, 1) * a + x2 * a * a,
                        y * pow_t(a, 2) + cy1 * 2 * pow_t(a, 1) * a + y2 * a * a, 0});
    }
}
void cubic_to(Path& path, double x, double y, double cx1, double cy1, double cx2, double cy2, double x2, double y2) {
    constexpr unsigned long fn = 20;
    for (unsigned long idx = 1; idx <= fn; ++idx) {
        const double a = idx * (1.0 / double(fn));
        path.push_back({x * pow_t(a, 3) + cx1 * 3 * pow_t(a, 2) * a + cx2 * 3 * pow_t(a, 1) * a * a + x2 * a * a * a,
                        y * pow_t(a, 3) + cy1 * 3 * pow_t(a, 2) * a + cy2 * 3 * pow_t(a, 1) * a * a + y2 * a * a * a, 0});
    }
}

// path.cc's split_dots: "1.5.5" is "1.5" and ".5".
std::vector<std::string> split_dots(const std::string& s) {
    if (std::count(s.begin(), s.end(), '.') < 2) return {s};
    std::vector<std::string> out;
    std::string text;
    bool dot_seen = false;
    for (const std::string& tok : tokens(s, "", ".")) {
        text += tok;
        if (tok == ".") {
            dot_seen = true;
            continue;
        }
        if (dot_seen) out.push_back(text), text.clear();
    }
    return out;
}

bool is_open(const Path& p) {
    const double dx = p.front().x - p.back().x, dy = p.front().y - p.back().y, dz = p.front().z - p.back().z;
    return std::pow(std::pow(dx, 2) + std::pow(dy, 2) + std::pow(dz, 2), 0.5) > 0.1;
}

using Stroke = std::function<void(std::vector<Path>&, const Path&)>;

// libsvg's path::set_attrs: an open subpath (ends more than 0.1 apart) is replaced by its stroke.
std::vector<Path> parse_path(const std::string& d, const Stroke& stroke) {
    const std::string commands = "-zmlcqahvstZMLCQAHVST";
    std::vector<std::string> toks;
    for (const std::string& t : tokens(d, " ,", commands))
        for (std::string& part : split_dots(t)) toks.push_back(std::move(part));
    double x = 0, y = 0, xx = 0, yy = 0, rx = 0, ry = 0, cx1 = 0, cy1 = 0, cx2 = 0, cy2 = 0, angle = 0;
    bool large = false, sweep = false, last_cubic = false, last_quad = false, negate = false, closed = false;
    char cmd = ' ';
    int point = 0;
    std::string exp;
    std::vector<Path> list(1);
    for (const std::string& v : toks) {
        double p = 0;
        if (v.size() == 1 && commands.find(v) != std::string::npos) {
            if (v[0] == '-') {
                negate = true;
                continue;
            }
            point = -1;
            cmd = v[0];
        } else {
            if (v.back() == 'e') {
                exp = negate ? "-" + v : v;
                negate = false;
                continue;
            }
            if (exp.empty()) {
                p = parse_double(v);
                p = negate ? -p : p;
            } else {
                p = parse_double(exp + (negate ? "-" : "") + v);
                exp.clear();
            }
            negate = false;
        }
        const bool rel = cmd >= 'a' && cmd <= 'z';
        switch (cmd) {
        case 'a':
        case 'A':
            if (point == 0) rx = std::fabs(p);
            else if (point == 1) ry = std::fabs(p);
            else if (point == 2) angle = p;
            else if (point == 3) large = p > 0.5;
            else if (point == 4) sweep = p > 0.5;
            else if (point == 5) xx = rel ? x + p : p;
            else if (point == 6) {
                yy = rel ? y + p : p;
                arc_to(list.back(), x, y, rx, ry, xx, yy, angle, large, sweep);
                x = xx, y = yy, point = -1, last_cubic = last_quad = false;
            }
            break;
        case 'l':
        case 'L':
            if (point == 0) xx = rel ? x + p : p;
            else if (point == 1) {
                yy = rel ? y + p : p;
                list.back().push_back({xx, yy, 0});
                x = xx, y = yy, point = -1, last_cubic = last_quad = false;
            }
            break;
        case 'c':
        case 'C':
            if (point == 0) cx1 = p;
            else if (point == 1) cy1 = p;
            else if (point == 2) cx2 = p;
            else if (point == 3) cy2 = p;
            else if (point == 4) xx = rel ? x + p : p;
            else if (point == 5) {
                yy = rel ? y + p : p;
                if (rel) cx1 += x, cy1 += y, cx2 += x, cy2 += y;
                cubic_to(list.back(), x, y, cx1, cy1, cx2, cy2, xx, yy);
                x = xx, y = yy, point = -1, last_cubic = true, last_quad = false;
            }
            break;
        case 's':
        case 'S':
            if (point == 0) {
                if (last_cubic) cx1 = x + (x - cx2), cy1 = y + (y - cy2);
                else cx1 = x, cy1 = y;
                cx2 = p;
            } else if (point == 1) cy2 = p;
            else if (point == 2) xx = rel ? x + p : p;
            else if (point == 3) {
                yy = rel ? y + p : p;
                if (rel) cx2 += x, cy2 += y;
                cubic_to(list.back(), x, y, cx1, cy1, cx2, cy2, xx, yy);
                x = xx, y = yy, point = -1, last_cubic = true, last_quad = false;
            }
            break;
        case 'q':
        case 'Q':
            if (point == 0) cx1 = p;
            else if (point == 1) cy1 = p;
            else if (point == 2) xx = rel ? x + p : p;
            else if (point == 3) {
                yy = rel ? y + p : p;
                if (rel) cx1 += x, cy1 += y;
                quad_to(list.back(), x, y, cx1, cy1, xx, yy);
                x = xx, y = yy, point = -1, last_cubic = false, last_quad = true;
            }
            break;
        case 't':
        case 'T':
            if (point == 0) {
                if (last_quad) cx1 = x + (x - cx1), cy1 = y + (y - cy1);
                else cx1 = x, cy1 = y;
                xx = rel ? x + p : p;
            } else if (point == 1) {
                yy = rel ? y + p : p;
                quad_to(list.back(), x, y, cx1, cy1, xx, yy);
                x = xx, y = yy, point = -1, last_cubic = false, last_quad = true;
            }
            break;
        case 'm':
        case 'M':
            if (point == 0) xx = rel ? x + p : p;
            else if (point == 1) {
                yy = rel ? y + p : p;
                cmd = rel ? 'l' : 'L';
                if (!list.back().empty()) {
                    const Path path = list.back();
                    if (is_open(path)) {
                        list.pop_back();
                        stroke(list, path);
                    }
                    list.push_back({});
                }
                list.back().push_back({xx, yy, 0});
                x = xx, y = yy, point = -1, last_cubic = last_quad = false;
            }
            break;
        case 'v':
        case 'V':
            if (point == 0) {
                y = rel ? y + p : p;
                list.back().push_back({x, y, 0});
                point = -1, last_cubic = last_quad = false;
            }
            break;
        case 'h':
        case 'H':
            if (point == 0) {
                x = rel ? x + p : p;
                list.back().push_back({x, y, 0});
                point = -1, last_cubic = last_quad = false;
            }
            break;
        case 'z':
        case 'Z':
            if (!list.back().empty()) {
                const P3 first = list.back()[0];
                list.back().push_back(first);
                x = first.x, y = first.y;
            }
            list.push_back({});
            closed = true;
            last_cubic = last_quad = false;
            break;
        default: break;
        }
        point++;
    }
    while (!list.empty() && list.back().empty()) list.pop_back();
    if (!closed && !list.empty() && is_open(list.back())) {
        const Path path = list.back();
        list.pop_back();
        stroke(list, path);
    }
    return list;
}

std::string format_g(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// shape::get_style: `name:value` pairs split at ';' and ':', compared untrimmed, as libsvg does.
std::string style_value(const std::string& style, const std::string& name) {
    size_t start = 0;
    while (start <= style.size()) {
        const size_t end = std::min(style.find(';', start), style.size());
        const std::string item = style.substr(start, end - start);
        if (std::count(item.begin(), item.end(), ':') == 1) {
            const size_t colon = item.find(':');
            if (item.substr(0, colon) == name) return item.substr(colon + 1);
        }
        start = end + 1;
    }
    return {};
}

// A coordinate Clipper's 10^4 stroke grid can hold (its IntPoint conversion is undefined beyond).
bool strokable(const Path& p) {
    return std::all_of(p.begin(), p.end(), [](const P3& v) { return std::fabs(v.x) < 1e14 && std::fabs(v.y) < 1e14; });
}

// Clipper's own bound on a coordinate (hiRange); beyond it Execute throws.
constexpr double kClipperRange = 4.6e18;

// shape::offset_path: the polyline on a 10^4 grid offset by half the stroke width with Clipper's
// open end and join types, each result closed by repeating its first point. An empty string, or
// why the stroke is refused: a width that is not finite or takes the outline beyond Clipper's
// range, an outline whose points (estimated before Clipper makes them) would pass the limit with
// the `points` already made, or Clipper failing.
std::string offset_stroke(std::vector<Path>& list, const Path& path, std::map<std::string, std::string>& a,
                          const Limits& limits, uint64_t points) {
    auto attr = [&](const char* k) { return a[k].empty() ? style_value(a["style"], k) : a[k]; };
    double width = parse_double(attr("stroke-width"));
    if (!std::isfinite(width)) return "has a stroke-width that is not finite";
    if (width < 0.01) width = 1;
    const std::string cap = attr("stroke-linecap"), join = attr("stroke-linejoin");
    const ClipperLib::EndType end = cap == "butt" ? ClipperLib::etOpenButt : cap == "round" ? ClipperLib::etOpenRound
                                                                                             : ClipperLib::etOpenSquare;
    const ClipperLib::JoinType jt = join == "bevel" ? ClipperLib::jtSquare : join == "round" ? ClipperLib::jtRound
                                                                                            : ClipperLib::jtMiter;
    const double delta = width * 5000.0;
    double reach = 0;
    for (const P3& v : path) reach = std::max({reach, std::fabs(v.x) * 10000, std::fabs(v.y) * 10000});
    // A miter reaches twice the offset (Clipper's default MiterLimit), a square cap sqrt(2) times.
    if (!(reach + 2.0 * delta < kClipperRange)) return "has a stroke-width that takes its outline beyond Clipper's range";
    // Clipper's point count, estimated from above: both sides of the line get a few points per
    // vertex; a round join gets StepsPerRad * its turn (plus one) on the outer side, a round cap
    // half a circle, where a full circle has pi / acos(1 - y / delta) steps (at most delta * pi),
    // y being ArcTolerance 0.25 (or delta / 4 if less).
    double estimate = 8.0 * double(path.size() + 2);
    if (jt == ClipperLib::jtRound || end == ClipperLib::etOpenRound) {
        const double y = std::min(0.25, delta * 0.25);
        double steps = M_PI / std::acos(1.0 - y / delta);
        if (steps > delta * M_PI) steps = delta * M_PI;
        if (end == ClipperLib::etOpenRound) estimate += steps + 4;
        if (jt == ClipperLib::jtRound)
            for (size_t i = 1; i + 1 < path.size(); ++i) {
                const double ax = path[i].x - path[i - 1].x, ay = path[i].y - path[i - 1].y;
                const double bx = path[i + 1].x - path[i].x, by = path[i + 1].y - path[i].y;
                const double turn = std::fabs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
                estimate += 2.0 * (steps / (2 * M_PI) * (std::isfinite(turn) ? turn : M_PI) + 2);
            }
    }
    if (!(double(points) + estimate <= double(limits.mesh_triangles)))
        return "would make more points (about " + std::to_string(uint64_t(std::min(estimate, 1e19))) +
               ") than the limit";
    ClipperLib::Path line;
    for (const P3& v : path) line.push_back(ClipperLib::IntPoint(ClipperLib::cInt(v.x * 10000), ClipperLib::cInt(v.y * 10000)));
    ClipperLib::Paths result;
    try {
        ClipperLib::ClipperOffset co;
        co.AddPath(line, jt, end);
        co.Execute(result, delta);
    } catch (const std::exception& e) {
        return std::string("could not be stroked by Clipper: ") + e.what();
    } catch (...) {
        return "could not be stroked by Clipper";
    }
    for (const ClipperLib::Path& p : result) {
        if (p.empty()) continue;
        Path out;
        for (const ClipperLib::IntPoint& q : p) out.push_back({q.X / 10000.0, q.Y / 10000.0, 0});
        out.push_back({p[0].X / 10000.0, p[0].Y / 10000.0, 0});
        list.push_back(std::move(out));
    }
    return {};
}

struct Shape {
    std::vector<Path> paths;
    bool page = false;
    Length width, height;
    ViewBox viewbox;
    Alignment alignment;
};

std::map<std::string, std::string> attributes(xmlTextReaderPtr reader) {
    std::map<std::string, std::string> out;
    const int n = xmlTextReaderAttributeCount(reader);
    for (int i = 0; i < n; ++i) {
        if (xmlTextReaderMoveToAttributeNo(reader, i) != 1) continue;
        const xmlChar* name = xmlTextReaderConstName(reader);
        const xmlChar* value = xmlTextReaderConstValue(reader);
        out[name ? reinterpret_cast<const char*>(name) : ""] = value ? reinterpret_cast<const char*>(value) : "";
    }
    xmlTextReaderMoveToElement(reader);
    return out;
}

double to_mm(const Length& l, double viewbox, bool viewbox_valid, double dpi) {
    constexpr double kInch = 25.4;
    switch (l.unit) {
    case Unit::None: return kInch * l.number / dpi;
    case Unit::Px: return kInch * l.number / 96.0;
    case Unit::Pt: return kInch * l.number / 72.0;
    case Unit::Pc: return kInch * l.number / 6.0;
    case Unit::In: return kInch * l.number;
    case Unit::Cm: return 10 * l.number;
    case Unit::Mm: return l.number;
    case Unit::Undefined: return viewbox_valid ? kInch * viewbox / dpi : 0.0;
    default: return viewbox_valid ? viewbox : 0.0;
    }
}
double alignment_offset(Align a, double page_mm, double scale, double viewbox) {
    if (a == Align::Mid) return page_mm / 2.0 - scale * viewbox / 2.0;
    if (a == Align::Max) return page_mm - scale * viewbox;
    return 0.0;
}

}  // namespace

Status parse_svg(std::string_view text, const std::string& display_name, const SvgOptions& options, Polygon2d& out,
                 Diagnostics* warnings) {
    out = Polygon2d{};
    if (text.size() > size_t(std::numeric_limits<int>::max())) return Status::error({display_name}, "SVG file too large");
    XmlError err;
    XmlReader owned = open_xml_reader(text, display_name, &err);
    if (!owned) return Status::error({display_name}, "cannot read the SVG");
    xmlTextReader* const reader = owned.get();

    std::vector<Shape> shapes;
    // libsvg's stack of open containers, each with its transform='s matrices (libsvg's chain stops
    // below the outermost). As there, an <svg> is pushed and never popped, and the end of a <g>,
    // <text> or <tspan> pops whatever is on top: after a nested <svg>, its siblings are its
    // children, and the end of its parent pops it, leaving that parent open. `transformed` lists
    // the entries with matrices, in stack order, so a shape under thousands of never-popped
    // <svg/>s walks only the ones that transform it.
    struct Open {
        std::vector<M3> matrices;
    };
    std::vector<Open> stack;
    std::vector<size_t> transformed;
    bool in_defs = false;
    uint64_t points = 0;
    int ret = 0;
    while ((ret = xmlTextReaderRead(reader)) == 1) {
        const int type = xmlTextReaderNodeType(reader);
        const xmlChar* raw = xmlTextReaderConstName(reader);
        const std::string name = raw ? reinterpret_cast<const char*>(raw) : "--";
        bool end = type == XML_READER_TYPE_END_ELEMENT;
        if (type == XML_READER_TYPE_ELEMENT) {
            const bool empty = xmlTextReaderIsEmptyElement(reader) == 1;
            if (name == "defs") in_defs = true;
            static const char* known[] = {"circle", "ellipse", "line", "text", "tspan", "polygon", "polyline",
                                          "rect",   "svg",     "path", "g"};
            const bool is_shape = std::find_if(std::begin(known), std::end(known), [&](const char* k) { return name == k; }) !=
                                  std::end(known);
            if (!in_defs && is_shape) {
                std::map<std::string, std::string> a = attributes(reader);
                Shape sh;
                std::string bad_stroke;
                const Stroke stroke = [&](std::vector<Path>& list, const Path& p) {
                    if (!bad_stroke.empty()) return;
                    if (!strokable(p)) bad_stroke = "has a coordinate beyond Clipper's range";
                    else bad_stroke = offset_stroke(list, p, a, options.limits, points);
                };
                auto num = [&](const char* k) { return parse_double(a[k]); };
                if (name == "svg") {
                    // svgpage reads only these (not x, y, transform): a nested <svg> is a page
                    // whose size and viewBox import_svg then takes for every shape.
                    sh.page = true;
                    sh.width = parse_length(a["width"]);
                    sh.height = parse_length(a["height"]);
                    sh.viewbox = parse_viewbox(a["viewBox"]);
                    sh.alignment = parse_alignment(a["preserveAspectRatio"]);
                } else if (name == "circle") {
                    sh.paths.emplace_back();
                    draw_ellipse(sh.paths.back(), num("cx"), num("cy"), num("r"), num("r"));
                } else if (name == "ellipse") {
                    sh.paths.emplace_back();
                    draw_ellipse(sh.paths.back(), num("cx"), num("cy"), num("rx"), num("ry"));
                } else if (name == "line") {
                    stroke(sh.paths, {{num("x1"), num("y1"), 0}, {num("x2"), num("y2"), 0}});
                } else if (name == "polygon" || name == "polyline") {
                    Path path;
                    double px = 0;
                    bool first = true;
                    for (const std::string& t : tokens(a["points"], " ,", "")) {
                        const double v = parse_double(t);
                        if (first) px = v;
                        else path.push_back({px, v, 0});
                        first = !first;
                    }
                    if (name == "polyline") {
                        stroke(sh.paths, path);
                    } else {
                        if (!path.empty()) path.push_back(path[0]);
                        sh.paths.push_back(std::move(path));
                    }
                } else if (name == "rect") {
                    const double x = num("x"), y = num("y"), w = num("width"), h = num("height");
                    double rx = num("rx"), ry = num("ry");
                    const bool has_rx = !(std::fabs(rx) < 1e-8), has_ry = !(std::fabs(ry) < 1e-8);
                    if (has_rx || has_ry) {
                        if (!has_rx) rx = ry;
                        else if (!has_ry) ry = rx;
                        if (rx > w / 2) rx = w / 2;
                        if (ry > h / 2) ry = h / 2;
                        auto g = format_g;
                        const std::string d = "M " + g(x + rx) + "," + g(y) + " H " + g(x + w - rx) + " A " + g(rx) + "," +
                                              g(ry) + " 0 0,1 " + g(x + w) + "," + g(y + ry) + " V " + g(y + h - ry) +
                                              " A " + g(rx) + "," + g(ry) + " 0 0,1 " + g(x + w - rx) + "," + g(y + h) +
                                              " H " + g(x + rx) + " A " + g(rx) + "," + g(ry) + " 0 0,1 " + g(x) + "," +
                                              g(y + h - ry) + " V " + g(y + ry) + " A " + g(rx) + "," + g(ry) +
                                              " 0 0,1 " + g(x + rx) + "," + g(y) + " z";
                        sh.paths = parse_path(d, stroke);
                    } else {
                        sh.paths.push_back({{x, y, 0}, {x + w, y, 0}, {x + w, y + h, 0}, {x, y + h, 0}, {x, y, 0}});
                    }
                } else if (name == "path") {
                    sh.paths = parse_path(a["d"], stroke);
                }
                if (!bad_stroke.empty()) {
                    const int line = xml_node_line(reader);
                    return Status::error({display_name, line, 0, {}}, "a stroked <" + name + "> " + bad_stroke);
                }
                // The element's own transform and its containers', innermost first, the outermost
                // container's left out (libsvg's apply_transform stops at the shape without parent).
                std::vector<M3> matrices;
                if (!stack.empty()) {
                    for (const M3& m : transform_matrices(a["transform"])) matrices.push_back(m);
                    for (size_t j = transformed.size(); j-- > 0 && transformed[j] > 0;)
                        for (const M3& m : stack[transformed[j]].matrices) matrices.push_back(m);
                }
                for (Path& p : sh.paths) {
                    points += p.size();
                    for (P3& v : p) {
                        P3 r{v.x, v.y, 1};
                        for (const M3& m : matrices) r = apply(m, r);
                        v = r;
                    }
                }
                if (Status lim = check_mesh_triangles(options.limits, points, {display_name}); !lim.ok) {
                    return lim;
                }
                shapes.push_back(std::move(sh));
                // svgpage::set_attrs keeps no transform=, so an <svg> on the chain adds none.
                if (name == "svg") {
                    stack.push_back({});
                } else if (name == "g" || name == "text" || name == "tspan") {
                    stack.push_back({transform_matrices(a["transform"])});
                    if (!stack.back().matrices.empty()) transformed.push_back(stack.size() - 1);
                }
            }
            end = empty;
        }
        if (end) {
            if (name == "defs") in_defs = false;
            if (in_defs) continue;
            if ((name == "g" || name == "text" || name == "tspan") && !stack.empty()) {
                if (!transformed.empty() && transformed.back() == stack.size() - 1) transformed.pop_back();
                stack.pop_back();
            }
        }
    }
    owned.reset();
    if (Status st = xml_read_end(Status::success(), ret, err, display_name, "SVG"); !st.ok) return st;

    // import_svg: the page's size and viewBox give the scale and alignment; points are flipped
    // to y up from the page's height. Each <svg>, nested ones too, sets the page anew in document
    // order (its height always; scale and viewBox only with a valid viewBox, alignment only when
    // not "none"): the last one's values place every shape, while the centre's bounding box takes
    // each shape at the scale current when it comes (the last page before it).
    double width_mm = 0, height_mm = 0, sx = 1, sy = 1, ax = 0, ay = 0, vbx = 0, vby = 0;
    double minx = std::numeric_limits<double>::infinity(), miny = minx, maxx = -minx, maxy = -minx;
    for (const Shape& sh : shapes) {
        if (sh.page) {
            const bool valid = sh.viewbox.valid;
            width_mm = to_mm(sh.width, sh.viewbox.width, valid, options.dpi);
            height_mm = to_mm(sh.height, sh.viewbox.height, valid, options.dpi);
            if (valid) {
                vbx = sh.viewbox.x, vby = sh.viewbox.y;
                sx = width_mm / sh.viewbox.width, sy = height_mm / sh.viewbox.height;
                if (sh.alignment.x != Align::None) {
                    const double s = sh.alignment.meet ? (sx < sy ? sx : sy) : (sx > sy ? sx : sy);
                    sx = sy = s;
                    ax = alignment_offset(sh.alignment.x, width_mm, sx, sh.viewbox.width);
                    ay = alignment_offset(sh.alignment.y, height_mm, sy, sh.viewbox.height);
                }
            }
        }
        for (const Path& p : sh.paths)
            for (const P3& v : p) {
                minx = std::min(minx, sx * v.x), maxx = std::max(maxx, sx * v.x);
                miny = std::min(miny, sy * v.y), maxy = std::max(maxy, sy * v.y);
            }
    }
    const double cx = options.center ? (minx + maxx) / 2 : -ax;
    const double cy = options.center ? (miny + maxy) / 2 : height_mm - ay;
    std::vector<Polygon2d> polygons;
    for (const Shape& sh : shapes) {
        Polygon2d poly;
        for (const Path& p : sh.paths) {
            Outline2d o;
            for (const P3& v : p) o.points.push_back({sx * (-vbx + v.x) - cx, sy * (-vby - v.y) + cy});
            poly.outlines.push_back(std::move(o));
        }
        polygons.push_back(std::move(poly));
    }
    Diagnostics local;
    out = boolean_2d(BooleanOp::Union, polygons, &local);
    if (warnings)
        for (Diagnostic& d : local) warnings->push_back(Diagnostic::warning({display_name}, std::move(d.message)));
    return Status::success();
}

Status read_svg_file(const std::string& path, const SvgOptions& options, Polygon2d& out, Diagnostics* warnings) {
    out = Polygon2d{};
    std::string data;
    if (Status st = read_file_within(options.limits, path, data, "SVG file"); !st.ok) return st;
    return parse_svg(data, path, options, out, warnings);
}

}  // namespace csgray::geometry
