#include "geometry/threemf_reader.h"

#include <libxml/xmlreader.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <unordered_map>

#include "core/read_file.h"
#include "geometry/xml_document.h"
#include "geometry/zip_entry.h"

namespace csgray::geometry {

namespace {

std::string attribute(xmlTextReaderPtr r, const char* name) {
    xmlChar* v = xmlTextReaderGetAttribute(r, reinterpret_cast<const xmlChar*>(name));
    std::string out = v ? reinterpret_cast<const char*>(v) : "";
    xmlFree(v);
    return out;
}

bool to_number(const std::string& s, double& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

Status parse_3mf_model(std::string_view xml, const std::string& display_name, const Limits& limits,
                       std::vector<TriangleMesh>& out) {
    out.clear();
    XmlError err;
    const XmlReader owned = open_xml_reader(xml, display_name, &err);
    if (!owned) return Status::error({display_name}, "cannot read the 3MF model");
    xmlTextReader* const r = owned.get();
    std::vector<Vec3> vertices;
    TriangleMesh mesh;
    std::unordered_map<uint32_t, uint32_t> used;
    bool in_mesh = false;
    uint64_t triangles = 0;
    Status result = Status::success();
    int ret = 0;
    auto fail = [&](std::string m) { result = Status::error({display_name, xml_node_line(r), 0, {}}, std::move(m)); };
    while (result.ok && (ret = xmlTextReaderRead(r)) == 1) {
        const int type = xmlTextReaderNodeType(r);
        const xmlChar* ln = xmlTextReaderConstLocalName(r);
        const std::string name = ln ? reinterpret_cast<const char*>(ln) : "";
        if (type == XML_READER_TYPE_ELEMENT) {
            if (name == "mesh") {
                in_mesh = true;
                vertices.clear();
                mesh = TriangleMesh{};
                used.clear();
            } else if (in_mesh && name == "vertex") {
                double c[3] = {0, 0, 0};
                const char* axes[3] = {"x", "y", "z"};
                for (int k = 0; k < 3 && result.ok; ++k) {
                    // lib3mf keeps positions as floats: one beyond a float's range is no position
                    // (and converting it would be undefined).
                    if (!to_number(attribute(r, axes[k]), c[k]))
                        fail(std::string("vertex ") + axes[k] + " is not a number");
                    else if (!(std::fabs(c[k]) <= double(std::numeric_limits<float>::max())) ||
                             !std::isfinite(double(float(c[k]))))
                        fail(std::string("vertex ") + axes[k] + " is beyond a float's range");
                }
                if (!result.ok) break;
                vertices.push_back({double(float(c[0])), double(float(c[1])), double(float(c[2]))});
            } else if (in_mesh && name == "triangle") {
                std::array<uint32_t, 3> t{};
                const char* keys[3] = {"v1", "v2", "v3"};
                for (int k = 0; k < 3 && result.ok; ++k) {
                    double v = -1;
                    if (!to_number(attribute(r, keys[k]), v) || v < 0 || v != std::floor(v) || v >= double(vertices.size())) {
                        fail(std::string("triangle ") + keys[k] + " is not a vertex index below " + std::to_string(vertices.size()));
                        break;
                    }
                    auto [it, added] = used.emplace(uint32_t(v), uint32_t(mesh.vertices.size()));
                    if (added) mesh.vertices.push_back(vertices[size_t(v)]);
                    t[size_t(k)] = it->second;
                }
                if (!result.ok) break;
                if (Status lim = check_mesh_triangles(limits, ++triangles, {display_name}); !lim.ok) {
                    result = lim;
                    break;
                }
                mesh.triangles.push_back(t);
            }
        } else if (type == XML_READER_TYPE_END_ELEMENT && name == "mesh" && in_mesh) {
            in_mesh = false;
            if (!mesh.triangles.empty()) out.push_back(std::move(mesh));
        }
    }
    if (Status st = xml_read_end(std::move(result), ret, err, display_name, "3MF model"); !st.ok) {
        out.clear();
        return st;
    }
    return Status::success();
}

Status read_3mf_file(const std::string& path, const Limits& limits, std::vector<TriangleMesh>& out) {
    out.clear();
    std::string package;
    if (Status st = read_file_within(limits, path, package, "3MF file"); !st.ok) return st;
    int error = 0;
    const ZipArchive z = open_zip_archive(package, error);
    if (!z) return Status::error({path}, "cannot open 3MF package (not a zip archive, or unreadable)");
    std::string model_name = "3D/3dmodel.model", rels;
    bool found = false;
    if (Status st = read_zip_entry(z.get(), "_rels/.rels", ZIP_FL_NOCASE, path, "3MF", limits, rels, found); !st.ok) return st;
    if (found) {
        const XmlReader owned = open_xml_reader(rels, path + ":_rels/.rels", nullptr);
        xmlTextReader* const r = owned.get();
        while (r && xmlTextReaderRead(r) == 1) {
            const xmlChar* ln = xmlTextReaderConstLocalName(r);
            if (xmlTextReaderNodeType(r) != XML_READER_TYPE_ELEMENT || !ln ||
                std::string(reinterpret_cast<const char*>(ln)) != "Relationship")
                continue;
            if (attribute(r, "Type") == "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel") {
                std::string target = attribute(r, "Target");
                while (!target.empty() && target.front() == '/') target.erase(0, 1);
                if (!target.empty()) model_name = target;
                break;
            }
        }
    }
    std::string xml;
    if (Status st = read_zip_entry(z.get(), model_name, ZIP_FL_NOCASE, path, "3MF", limits, xml, found); !st.ok) return st;
    if (!found) return Status::error({path}, "the 3MF package has no model part " + model_name);
    return parse_3mf_model(xml, path + ":" + model_name, limits, out);
}

}  // namespace csgray::geometry
