#include "exporters/freecad/document_xml.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "exporters/number_text.h"

namespace csgray::exporters::freecad {

namespace {

std::string number(double x) {
    std::string s;
    append_number(s, x);
    return s;
}

// <Property name=.. type=..> around one value element, the shape of every FreeCAD property.
pugi::xml_node property(pugi::xml_node props, const char* name, const char* type, const char* element) {
    pugi::xml_node p = props.append_child("Property");
    p.append_attribute("name") = name;
    p.append_attribute("type") = type;
    return p.append_child(element);
}

void string_property(pugi::xml_node props, const char* name, const std::string& value) {
    property(props, name, "App::PropertyString", "String").append_attribute("value") = value.c_str();
}

void bool_property(pugi::xml_node props, const char* name, bool value) {
    property(props, name, "App::PropertyBool", "Bool").append_attribute("value") = value ? "true" : "false";
}

void placement_property(pugi::xml_node props, const Placement& pl) {
    pugi::xml_node e = property(props, "Placement", "App::PropertyPlacement", "PropertyPlacement");
    e.append_attribute("Px") = number(pl.position.x).c_str();
    e.append_attribute("Py") = number(pl.position.y).c_str();
    e.append_attribute("Pz") = number(pl.position.z).c_str();
    const char* q[4] = {"Q0", "Q1", "Q2", "Q3"};
    for (int i = 0; i < 4; ++i) e.append_attribute(q[i]) = number(pl.q[size_t(i)]).c_str();
    // FreeCAD writes the same rotation again as angle and axis; readers of either form agree.
    double angle;
    Vec3 axis;
    axis_angle(pl.q, angle, axis);
    e.append_attribute("A") = number(angle).c_str();
    e.append_attribute("Ox") = number(axis.x).c_str();
    e.append_attribute("Oy") = number(axis.y).c_str();
    e.append_attribute("Oz") = number(axis.z).c_str();
}

std::string to_text(const pugi::xml_document& doc) {
    std::ostringstream os;
    doc.save(os, "    ", pugi::format_default, pugi::encoding_utf8);
    return os.str();
}

pugi::xml_node declared_document(pugi::xml_document& doc) {
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "utf-8";
    return doc.append_child("Document");
}

// FreeCAD packs a colour as 0xRRGGBBTT, TT the transparency (0 = opaque).
unsigned long packed(const Color& c) {
    auto byte = [](float v) { return static_cast<unsigned long>(std::lround(std::clamp(double(v), 0.0, 1.0) * 255)); };
    return (byte(c.r) << 24) | (byte(c.g) << 16) | (byte(c.b) << 8) | byte(1 - c.a);
}

}  // namespace

std::string document_xml(const FcPlan& plan, const DocumentInfo& info) {
    pugi::xml_document doc;
    pugi::xml_node root = declared_document(doc);
    root.append_attribute("SchemaVersion") = "4";
    root.append_attribute("ProgramVersion") = "0.20R";
    root.append_attribute("FileVersion") = "1";
    pugi::xml_node props = root.append_child("Properties");
    props.append_attribute("Count") = 3;
    props.append_attribute("TransientCount") = 0;
    string_property(props, "Comment", info.comment);
    string_property(props, "CreatedBy", "csgray");
    string_property(props, "Label", info.label.empty() ? "Unnamed" : info.label);

    pugi::xml_node objects = root.append_child("Objects");
    objects.append_attribute("Count") = plan.objects.size();
    objects.append_attribute("Dependencies") = 1;
    for (const FcObject& o : plan.objects) {
        pugi::xml_node deps = objects.append_child("ObjectDeps");
        deps.append_attribute("Name") = o.name.c_str();
        deps.append_attribute("Count") = o.dependencies.size();
        for (const std::string& d : o.dependencies) deps.append_child("Dep").append_attribute("Name") = d.c_str();
    }
    for (size_t i = 0; i < plan.objects.size(); ++i) {
        pugi::xml_node e = objects.append_child("Object");
        e.append_attribute("type") = plan.objects[i].type.c_str();
        e.append_attribute("name") = plan.objects[i].name.c_str();
        e.append_attribute("id") = i + 1;
        e.append_attribute("Touched") = 1;
    }

    pugi::xml_node data = root.append_child("ObjectData");
    data.append_attribute("Count") = plan.objects.size();
    for (const FcObject& o : plan.objects) {
        pugi::xml_node obj = data.append_child("Object");
        obj.append_attribute("name") = o.name.c_str();
        pugi::xml_node p = obj.append_child("Properties");
        string_property(p, "Label", o.label);
        if (!o.label2.empty()) string_property(p, "Label2", o.label2);
        for (const FloatProperty& f : o.floats) property(p, f.name.c_str(), f.type.c_str(), "Float").append_attribute("value") = number(f.value).c_str();
        if (!o.base.empty()) {
            property(p, "Base", "App::PropertyLink", "Link").append_attribute("value") = o.base.c_str();
            property(p, "Tool", "App::PropertyLink", "Link").append_attribute("value") = o.tool.c_str();
        }
        if (!o.shapes.empty()) {
            pugi::xml_node list = property(p, "Shapes", "App::PropertyLinkList", "LinkList");
            list.append_attribute("count") = o.shapes.size();
            for (const std::string& s : o.shapes) list.append_child("Link").append_attribute("value") = s.c_str();
        }
        placement_property(p, o.placement);
        if (!o.shape_file.empty())
            property(p, "Shape", "Part::PropertyPartShape", "Part").append_attribute("file") = o.shape_file.c_str();
        bool_property(p, "Visibility", o.visible);
        p.prepend_attribute("TransientCount") = 0;
        p.prepend_attribute("Count") = std::distance(p.children("Property").begin(), p.children("Property").end());
    }
    return to_text(doc);
}

std::string color_list_bytes(const std::vector<Color>& colors) {
    std::string out;
    auto put = [&](uint32_t v) {
        for (int k = 0; k < 4; ++k) out += char((v >> (8 * k)) & 0xff);
    };
    put(uint32_t(colors.size()));
    for (const Color& c : colors) put(uint32_t(packed(c)));
    return out;
}

std::string gui_document_xml(const FcPlan& plan) {
    pugi::xml_document doc;
    pugi::xml_node root = declared_document(doc);
    root.append_attribute("SchemaVersion") = "1";
    pugi::xml_node data = root.append_child("ViewProviderData");
    data.append_attribute("Count") = plan.objects.size();
    for (const FcObject& o : plan.objects) {
        pugi::xml_node vp = data.append_child("ViewProvider");
        vp.append_attribute("name") = o.name.c_str();
        vp.append_attribute("expanded") = 0;
        pugi::xml_node p = vp.append_child("Properties");
        p.append_attribute("Count") = o.has_color ? 4 : 1;
        p.append_attribute("TransientCount") = 0;
        if (o.has_color) {
            // What FreeCAD draws: one entry colours the whole shape (ViewProviderPartExt).
            property(p, "DiffuseColor", "App::PropertyColorList", "ColorList").append_attribute("file") = o.diffuse_file.c_str();
            property(p, "ShapeColor", "App::PropertyColor", "PropertyColor").append_attribute("value") = packed(o.color);
            property(p, "Transparency", "App::PropertyPercent", "Integer").append_attribute("value") =
                int(std::lround(std::clamp(1.0 - o.color.a, 0.0, 1.0) * 100));
        }
        bool_property(p, "Visibility", o.visible);
    }
    root.append_child("Camera").append_attribute("settings") = "";
    return to_text(doc);
}

}  // namespace csgray::exporters::freecad
