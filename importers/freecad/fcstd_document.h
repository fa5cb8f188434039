// Document.xml as FreeCAD 0.20 writes it (App::Document::Save, SchemaVersion 4): the object
// list (<Objects><Object type name/>) and each object's properties (<ObjectData><Object name>
// <Properties><Property name type>...). Only reading: values are parsed on demand by name.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "core/limits.h"
#include "core/math.h"
#include "core/status.h"

namespace csgray::freecad {

// Document.xml's own bound beside core/limits' (Limits::nodes bounds the object count).
struct DocumentLimits {
    int max_xml_depth = 64;  // FreeCAD's own files nest about 10 deep
};

struct FcObject {
    std::string name, type, label;
    std::map<std::string, pugi::xml_node> properties;  // <Property> elements by name

    // "Name (Label)", the provenance every leaf and message carries.
    std::string display() const { return label.empty() || label == name ? name : name + " (" + label + ")"; }
    bool has(const std::string& property) const { return properties.count(property) != 0; }
    std::string property_type(const std::string& property) const;
};

struct FcDocument {
    pugi::xml_document xml;
    std::vector<FcObject> objects;        // in file order
    std::map<std::string, size_t> index;  // by Name

    const FcObject* find(const std::string& name) const;
};

// Parses Document.xml; `file` is the .FCStd path for messages. A parse error is located at its
// line and column in Document.xml. More objects than `limits.nodes` is an error (--max-nodes).
Status parse_document(const std::string& text, const std::string& file, const Limits& limits,
                      const DocumentLimits& document_limits, FcDocument& out);

// Property readers. Each fails with a message naming the object and property when the value is
// absent or malformed; `where` carries file and object.
Status read_float(const FcObject& o, const std::string& prop, const SourceLocation& where, double& out);
Status read_float_or(const FcObject& o, const std::string& prop, const SourceLocation& where, double fallback,
                     double& out);
Status read_int(const FcObject& o, const std::string& prop, const SourceLocation& where, long& out);
bool read_bool_or(const FcObject& o, const std::string& prop, bool fallback);
// FreeCAD's Placement (position + quaternion Q0..Q3, Q3 the scalar part) as an affine map;
// identity when the object has none. `prop` names another placement property (LinkPlacement).
Status read_placement(const FcObject& o, const SourceLocation& where, Affine& out, const std::string& prop = "Placement");
// An App::PropertyVector (valueX, valueY, valueZ); `fallback` when the object has none.
Status read_vector_or(const FcObject& o, const std::string& prop, const SourceLocation& where, Vec3 fallback, Vec3& out);
// Names an App::PropertyLink / LinkList / LinkSub / LinkSubList / XLink (same file) points to,
// in order; empty names (an unset link) are left out.
std::vector<std::string> read_links(const FcObject& o, const std::string& prop);
// The archive entry of a Part::PropertyPartShape ("PartShape3.brp"); empty when none.
std::string shape_file(const FcObject& o);

Affine placement_to_affine(double px, double py, double pz, double q0, double q1, double q2, double q3);

}  // namespace csgray::freecad
