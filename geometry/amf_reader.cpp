#include "geometry/amf_reader.h"

#include <libxml/xmlreader.h>

#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/read_file.h"
#include "geometry/strict_number.h"
#include "geometry/xml_document.h"
#include "geometry/zip_entry.h"

namespace csgray::geometry {

namespace {

// One object being read: its vertices, and its triangles' corners remapped to the used ones.
struct Object {
    std::vector<Vec3> vertices;
    TriangleMesh mesh;
    std::unordered_map<uint32_t, uint32_t> used;
};

}  // namespace

Status parse_amf(std::string_view text, const std::string& display_name, const Limits& limits,
                 std::vector<TriangleMesh>& out, Diagnostics* warnings) {
    out.clear();
    if (text.size() > size_t(std::numeric_limits<int>::max())) return Status::error({display_name}, "AMF file too large");
    XmlError err;
    const XmlReader owned = open_xml_reader(text, display_name, &err);
    if (!owned) return Status::error({display_name}, "cannot read the AMF");
    xmlTextReader* const reader = owned.get();
    const std::string object = "/amf/object", coordinates = "/amf/object/mesh/vertices/vertex/coordinates",
                      triangle = "/amf/object/mesh/volume/triangle";
    std::string xpath;
    double x = 0, y = 0, z = 0;
    int v[3] = {0, 0, 0};
    Object* current = nullptr;
    Object obj;
    uint64_t triangles = 0;
    Status result = Status::success();
    int ret = 0;
    auto fail = [&](std::string message) {
        result = Status::error({display_name, xml_node_line(reader), 0, {}}, std::move(message));
    };
    while (result.ok && (ret = xmlTextReaderRead(reader)) == 1) {
        const int type = xmlTextReaderNodeType(reader);
        const xmlChar* raw = xmlTextReaderConstName(reader);
        const std::string name = raw ? reinterpret_cast<const char*>(raw) : "--";
        if (type == XML_READER_TYPE_ELEMENT) {
            xpath += '/';
            xpath += name;
            if (xpath == object) {
                obj = Object{};
                current = &obj;
            }
            // An empty element has no end: OpenSCAD's path keeps it (its reader sees no end
            // element), so nothing after it matches; the same here.
        } else if (type == XML_READER_TYPE_END_ELEMENT) {
            if (xpath == coordinates) {
                obj.vertices.push_back({x, y, z});
            } else if (xpath == triangle) {
                if (!current) {
                    fail("a triangle outside an <object>");
                    break;
                }
                std::array<uint32_t, 3> t{};
                for (int k = 0; k < 3; ++k) {
                    if (v[k] < 0 || size_t(v[k]) >= obj.vertices.size()) {
                        fail("triangle vertex index " + std::to_string(v[k]) + " is out of range (" +
                             std::to_string(obj.vertices.size()) + " vertices)");
                        break;
                    }
                    auto [it, added] = obj.used.emplace(uint32_t(v[k]), uint32_t(obj.mesh.vertices.size()));
                    if (added) obj.mesh.vertices.push_back(obj.vertices[size_t(v[k])]);
                    t[size_t(k)] = it->second;
                }
                if (!result.ok) break;
                if (Status lim = check_mesh_triangles(limits, ++triangles, {display_name}); !lim.ok) {
                    result = lim;
                    break;
                }
                obj.mesh.triangles.push_back(t);
            } else if (xpath == object && current) {
                out.push_back(std::move(obj.mesh));
                obj = Object{};
                current = nullptr;
            }
            const size_t slash = xpath.find_last_of('/');
            if (slash != std::string::npos) xpath.erase(slash);
        } else if (type == XML_READER_TYPE_TEXT) {
            const xmlChar* rv = xmlTextReaderConstValue(reader);
            const std::string_view value = rv ? reinterpret_cast<const char*>(rv) : "";
            bool ok = true;
            bool finite = true;
            if (xpath == coordinates + "/x") ok = parse_strict(value, x), finite = std::isfinite(x);
            else if (xpath == coordinates + "/y") ok = parse_strict(value, y), finite = std::isfinite(y);
            else if (xpath == coordinates + "/z") ok = parse_strict(value, z), finite = std::isfinite(z);
            else if (xpath == triangle + "/v1") ok = parse_strict(value, v[0]);
            else if (xpath == triangle + "/v2") ok = parse_strict(value, v[1]);
            else if (xpath == triangle + "/v3") ok = parse_strict(value, v[2]);
            if (ok && !finite) {
                // from_chars reads "nan" and "inf"; such a vertex would empty the model.
                fail("vertex coordinate '" + std::string(value) + "' is not finite");
                break;
            }
            if (!ok) {
                if (warnings)
                    warnings->push_back(Diagnostic::warning(
                        {display_name, xmlTextReaderGetParserLineNumber(reader), 0, {}},
                        "'" + std::string(value) + "' is not a number; the rest of the AMF is not read, as in OpenSCAD 2021.01"));
                ret = 0;
                break;
            }
        }
    }
    // OpenSCAD warns ("Failed to parse file") and keeps what libxml2 had handed over before the
    // error, which depends on how much of the file its reader parsed ahead (a small truncated file
    // gives nothing); an error is the one answer that does not depend on that.
    if (Status st = xml_read_end(std::move(result), ret, err, display_name, "AMF"); !st.ok) {
        out.clear();
        return st;
    }
    // OpenSCAD's PolySets are what the objects hold; an object without triangles adds nothing.
    std::erase_if(out, [](const TriangleMesh& m) { return m.triangles.empty(); });
    return Status::success();
}

Status read_amf_file(const std::string& path, const Limits& limits, std::vector<TriangleMesh>& out,
                     Diagnostics* warnings) {
    out.clear();
    std::string data;
    if (Status st = read_file_within(limits, path, data, "AMF file"); !st.ok) return st;
    int zip_error = 0;
    const ZipArchive zip = open_zip_archive(data, zip_error);
    // libzip opens an empty file as an empty archive; it is no zipped AMF (the XML reader says why).
    if (zip && zip_get_num_entries(zip.get(), 0) > 0) {
        // AmfImporterZIP's entry: the file's own name, split at the last '/' or '\\' as there.
        const size_t slash = path.find_last_of("/\\");
        const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
        std::string xml, entry = name;
        bool found = false;
        if (Status st = read_zip_entry(zip.get(), name, ZIP_FL_NODIR, path, "zipped AMF", limits, xml, found); !st.ok)
            return st;
        if (!found) {
            const zip_int64_t entries = zip_get_num_entries(zip.get(), 0);
            if (entries != 1)
                return Status::error({path}, "the zipped AMF has no entry named '" + name + "' and " +
                                                 std::to_string(entries) + " entries, so none is read (OpenSCAD imports nothing)");
            const char* only = zip_get_name(zip.get(), 0, ZIP_FL_ENC_GUESS);
            entry = only ? only : "";
            if (warnings)
                warnings->push_back(Diagnostic::warning({path}, "the zipped AMF has no entry named '" + name +
                                                                    "'; its single entry '" + entry + "' is read, as OpenSCAD does"));
            if (Status st = read_zip_entry_at(zip.get(), 0, path, "zipped AMF", limits, xml); !st.ok) return st;
        }
        return parse_amf(xml, path + ":" + entry, limits, out, warnings);
    }
    // OpenSCAD reads a file libzip refuses as plain XML, which such a file is not: say what it is.
    if (data.size() >= 4 && data.compare(0, 4, std::string("PK\3\4", 4)) == 0 && !zip) {
        zip_error_t e;
        zip_error_init_with_code(&e, zip_error);
        const std::string why = zip_error_strerror(&e);
        zip_error_fini(&e);
        return Status::error({path}, "a zipped AMF libzip cannot open: " + why);
    }
    return parse_amf(data, path, limits, out, warnings);
}

}  // namespace csgray::geometry
