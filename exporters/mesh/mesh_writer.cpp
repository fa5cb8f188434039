#include "exporters/mesh/mesh_writer.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "core/atomic_file.h"
#include "core/byte_io.h"
#include "exporters/mesh/vtp_writer.h"
#include "exporters/number_text.h"

namespace csgray::exporters {

namespace {

Vec3 face_normal(const TriangleMesh& m, const std::array<uint32_t, 3>& t) {
    Vec3 n = cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
    double len = length(n);
    return len > 0 ? n / len : Vec3{};
}

void append_vec(std::string& out, Vec3 v) {
    append_number(out, v.x);
    out += ' ';
    append_number(out, v.y);
    out += ' ';
    append_number(out, v.z);
}

void stl_binary(const TriangleMesh& m, std::string& out) {
    // 80-byte header that must not begin with "solid", or readers take the file for ASCII.
    std::string header = "csgray binary STL";
    header.resize(80, ' ');
    out += header;
    append_bytes(out, uint32_t(m.triangles.size()));
    for (const auto& t : m.triangles) {
        Vec3 n = face_normal(m, t);
        append_bytes(out, float(n.x)), append_bytes(out, float(n.y)), append_bytes(out, float(n.z));
        for (uint32_t i : t) append_bytes(out, float(m.vertices[i].x)), append_bytes(out, float(m.vertices[i].y)), append_bytes(out, float(m.vertices[i].z));
        append_bytes(out, uint16_t(0));
    }
}

void stl_ascii(const TriangleMesh& m, std::string& out) {
    out += "solid csgray\n";
    for (const auto& t : m.triangles) {
        out += "  facet normal ";
        append_vec(out, face_normal(m, t));
        out += "\n    outer loop\n";
        for (uint32_t i : t) {
            out += "      vertex ";
            append_vec(out, m.vertices[i]);
            out += '\n';
        }
        out += "    endloop\n  endfacet\n";
    }
    out += "endsolid csgray\n";
}

void off(const TriangleMesh& m, std::string& out) {
    out += "OFF\n" + std::to_string(m.vertices.size()) + " " + std::to_string(m.triangles.size()) + " 0\n";
    for (const Vec3& v : m.vertices) append_vec(out, v), out += '\n';
    for (const auto& t : m.triangles)
        out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
}

void obj(const TriangleMesh& m, const std::vector<int32_t>* leaf, std::string& out) {
    out += "# csgray mesh\n";
    for (const Vec3& v : m.vertices) out += "v ", append_vec(out, v), out += '\n';
    int64_t group = INT64_MIN;
    for (size_t f = 0; f < m.triangles.size(); ++f) {
        if (leaf && (*leaf)[f] != group) {
            group = (*leaf)[f];
            out += "g leaf_" + std::to_string(group) + "\n";
        }
        const auto& t = m.triangles[f];
        out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    }
}

void ply(const TriangleMesh& m, const std::vector<int32_t>* leaf, std::string& out) {
    out += "ply\nformat binary_little_endian 1.0\ncomment csgray mesh\n";
    out += "element vertex " + std::to_string(m.vertices.size()) + "\n";
    out += "property double x\nproperty double y\nproperty double z\n";
    out += "element face " + std::to_string(m.triangles.size()) + "\n";
    out += "property list uchar int vertex_indices\n";
    if (leaf) out += "property int leaf\n";
    out += "end_header\n";
    for (const Vec3& v : m.vertices) append_bytes(out, v.x), append_bytes(out, v.y), append_bytes(out, v.z);
    for (size_t f = 0; f < m.triangles.size(); ++f) {
        append_bytes(out, uint8_t(3));
        for (uint32_t i : m.triangles[f]) append_bytes(out, int32_t(i));
        if (leaf) append_bytes(out, (*leaf)[f]);
    }
}

}  // namespace

bool mesh_format_from_path(const std::string& path, MeshFormat& out, bool ascii_stl) {
    size_t dot = path.find_last_of('.');
    size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == "stl") out = ascii_stl ? MeshFormat::StlAscii : MeshFormat::StlBinary;
    else if (ext == "off") out = MeshFormat::Off;
    else if (ext == "obj") out = MeshFormat::Obj;
    else if (ext == "ply") out = MeshFormat::Ply;
    else if (ext == "vtp") out = MeshFormat::Vtp;
    else return false;
    return true;
}

const char* to_string(MeshFormat f) {
    switch (f) {
        case MeshFormat::StlBinary: return "binary STL";
        case MeshFormat::StlAscii: return "ASCII STL";
        case MeshFormat::Off: return "OFF";
        case MeshFormat::Obj: return "OBJ";
        case MeshFormat::Ply: return "PLY";
        case MeshFormat::Vtp: return "VTK XML PolyData";
    }
    return "?";
}

namespace {

// Every writer, VTK's included, indexes the vertex array with these: checked once, up front.
Status check_indices(const TriangleMesh& mesh) {
    for (const auto& t : mesh.triangles)
        for (uint32_t i : t)
            if (i >= mesh.vertices.size()) return Status::error({}, "a triangle refers to a vertex that does not exist");
    return Status::success();
}

}  // namespace

Status encode_mesh(const TriangleMesh& mesh, MeshFormat format, const std::vector<int32_t>* leaf, std::string& out) {
    out.clear();
    if (Status st = check_indices(mesh); !st.ok) return st;
    if (leaf && leaf->size() != mesh.triangles.size()) leaf = nullptr;
    switch (format) {
        case MeshFormat::StlBinary: stl_binary(mesh, out); break;
        case MeshFormat::StlAscii: stl_ascii(mesh, out); break;
        case MeshFormat::Off: off(mesh, out); break;
        case MeshFormat::Obj: obj(mesh, leaf, out); break;
        case MeshFormat::Ply: ply(mesh, leaf, out); break;
        case MeshFormat::Vtp: return encode_vtp(mesh, leaf, out);
    }
    return Status::success();
}

Status write_mesh_file(const std::string& path, const TriangleMesh& mesh, MeshFormat format,
                       const std::vector<int32_t>* face_leaf) {
    if (format == MeshFormat::Vtp) {
        if (Status st = check_indices(mesh); !st.ok) return st.where.file = path, st;
        return write_vtp_file(path, mesh, face_leaf);
    }
    std::string bytes;
    if (Status st = encode_mesh(mesh, format, face_leaf, bytes); !st.ok) return st.where.file = path, st;
    return write_file_atomically(path, bytes);
}

}  // namespace csgray::exporters
