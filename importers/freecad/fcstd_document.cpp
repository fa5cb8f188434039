#include "importers/freecad/fcstd_document.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace csgray::freecad {

namespace {

void line_column(const std::string& text, ptrdiff_t offset, int& line, int& column) {
    line = 1, column = 1;
    if (offset < 0) return;
    for (ptrdiff_t i = 0; i < offset && i < ptrdiff_t(text.size()); ++i) {
        if (text[size_t(i)] == '\n') ++line, column = 1;
        else ++column;
    }
}

// Depth of the element tree, walked with pugixml's own iterative traversal (no recursion).
struct DepthWalker : pugi::xml_tree_walker {
    int max_depth = 0;
    int limit = 0;
    bool for_each(pugi::xml_node&) override {
        max_depth = std::max(max_depth, depth() + 1);
        return max_depth <= limit;
    }
};

bool parse_number(const char* s, double& out) {
    if (!s || !*s) return false;
    char* end = nullptr;
    out = std::strtod(s, &end);
    return end && *end == '\0' && std::isfinite(out);
}

}  // namespace

std::string FcObject::property_type(const std::string& property) const {
    auto it = properties.find(property);
    return it == properties.end() ? std::string() : it->second.attribute("type").value();
}

const FcObject* FcDocument::find(const std::string& name) const {
    auto it = index.find(name);
    return it == index.end() ? nullptr : &objects[it->second];
}

Status parse_document(const std::string& text, const std::string& file, const Limits& limits,
                      const DocumentLimits& document_limits, FcDocument& out) {
    // pugixml: a non-recursive parser that never expands external entities or DTDs.
    pugi::xml_parse_result r = out.xml.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
        SourceLocation where{file};
        line_column(text, r.offset, where.line, where.column);
        return Status::error(where, std::string("Document.xml is malformed XML: ") + r.description());
    }
    DepthWalker walker;
    walker.limit = document_limits.max_xml_depth;
    out.xml.traverse(walker);
    if (walker.max_depth > document_limits.max_xml_depth)
        return Status::error({file}, "Document.xml nests elements deeper than " +
                                         std::to_string(document_limits.max_xml_depth));

    pugi::xml_node doc = out.xml.child("Document");
    if (!doc) return Status::error({file}, "Document.xml has no <Document> element (not a FreeCAD document)");
    uint64_t count = 0;
    for (pugi::xml_node o : doc.child("Objects").children("Object")) {
        if (++count > limits.nodes) {
            Status lim = check_nodes(limits, count, {file});
            lim.message = "Document.xml objects: " + lim.message;
            return lim;
        }
        FcObject obj;
        obj.name = o.attribute("name").value();
        obj.type = o.attribute("type").value();
        if (obj.name.empty()) {
            SourceLocation where{file};
            line_column(text, o.offset_debug(), where.line, where.column);
            return Status::error(where, "Document.xml: <Object> without a name");
        }
        if (out.index.count(obj.name)) {
            SourceLocation where{file, 0, 0, obj.name};
            return Status::error(where, "Document.xml declares the object name twice");
        }
        out.index[obj.name] = out.objects.size();
        out.objects.push_back(std::move(obj));
    }
    for (pugi::xml_node data : doc.child("ObjectData").children("Object")) {
        auto it = out.index.find(data.attribute("name").value());
        if (it == out.index.end()) {
            SourceLocation where{file};
            line_column(text, data.offset_debug(), where.line, where.column);
            return Status::error(where, std::string("Document.xml: data for undeclared object '") +
                                            data.attribute("name").value() + "'");
        }
        FcObject& obj = out.objects[it->second];
        for (pugi::xml_node p : data.child("Properties").children("Property"))
            obj.properties[p.attribute("name").value()] = p;
        auto label = obj.properties.find("Label");
        if (label != obj.properties.end()) obj.label = label->second.child("String").attribute("value").value();
    }
    return Status::success();
}

Status read_float(const FcObject& o, const std::string& prop, const SourceLocation& where, double& out) {
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return Status::error(where, "has no property '" + prop + "'");
    pugi::xml_node v = it->second.first_child();
    if (!parse_number(v.attribute("value").value(), out))
        return Status::error(where, "property '" + prop + "' is not a finite number");
    return Status::success();
}

Status read_float_or(const FcObject& o, const std::string& prop, const SourceLocation& where, double fallback,
                     double& out) {
    if (!o.has(prop)) {
        out = fallback;
        return Status::success();
    }
    return read_float(o, prop, where, out);
}

Status read_int(const FcObject& o, const std::string& prop, const SourceLocation& where, long& out) {
    double d = 0;
    Status st = read_float(o, prop, where, d);
    if (!st.ok) return st;
    if (d != std::floor(d) || std::fabs(d) > 1e9)
        return Status::error(where, "property '" + prop + "' is not an integer");
    out = long(d);
    return Status::success();
}

bool read_bool_or(const FcObject& o, const std::string& prop, bool fallback) {
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return fallback;
    std::string v = it->second.child("Bool").attribute("value").value();
    if (v == "true") return true;
    if (v == "false") return false;
    return fallback;
}

Affine placement_to_affine(double px, double py, double pz, double x, double y, double z, double w) {
    double n = std::sqrt(x * x + y * y + z * z + w * w);
    if (n > 0) x /= n, y /= n, z /= n, w /= n;
    else w = 1;
    Affine a;
    a.m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), px};
    a.m[1] = {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), py};
    a.m[2] = {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), pz};
    return a;
}

Status read_vector_or(const FcObject& o, const std::string& prop, const SourceLocation& where, Vec3 fallback, Vec3& out) {
    out = fallback;
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return Status::success();
    pugi::xml_node v = it->second.child("PropertyVector");
    if (!parse_number(v.attribute("valueX").value(), out.x) || !parse_number(v.attribute("valueY").value(), out.y) ||
        !parse_number(v.attribute("valueZ").value(), out.z))
        return Status::error(where, "property '" + prop + "' is not a vector of finite numbers");
    return Status::success();
}

Status read_placement(const FcObject& o, const SourceLocation& where, Affine& out, const std::string& prop) {
    out = Affine{};
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return Status::success();
    pugi::xml_node p = it->second.child("PropertyPlacement");
    double v[7];
    const char* names[7] = {"Px", "Py", "Pz", "Q0", "Q1", "Q2", "Q3"};
    for (int i = 0; i < 7; ++i)
        if (!parse_number(p.attribute(names[i]).value(), v[i]))
            return Status::error(where, prop + " has no finite " + names[i]);
    if (v[3] == 0 && v[4] == 0 && v[5] == 0 && v[6] == 0)
        return Status::error(where, prop + " rotation is the zero quaternion");
    out = placement_to_affine(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    return Status::success();
}

std::vector<std::string> read_links(const FcObject& o, const std::string& prop) {
    std::vector<std::string> names;
    auto it = o.properties.find(prop);
    if (it == o.properties.end()) return names;
    auto add = [&](const char* n) {
        if (n && *n) names.push_back(n);
    };
    for (pugi::xml_node v : it->second.children()) {
        std::string tag = v.name();
        if (tag == "Link" || tag == "LinkSub") add(v.attribute("value").value());
        else if (tag == "XLink" && std::strlen(v.attribute("file").value()) == 0) add(v.attribute("name").value());
        else if (tag == "LinkList" || tag == "LinkSubList" || tag == "XLinkList")
            for (pugi::xml_node l : v.children()) {
                if (l.attribute("value")) add(l.attribute("value").value());
                else if (l.attribute("obj")) add(l.attribute("obj").value());
                else if (l.attribute("name") && std::strlen(l.attribute("file").value()) == 0)
                    add(l.attribute("name").value());
            }
    }
    return names;
}

std::string shape_file(const FcObject& o) {
    auto it = o.properties.find("Shape");
    if (it == o.properties.end()) return {};
    return it->second.child("Part").attribute("file").value();
}

}  // namespace csgray::freecad
