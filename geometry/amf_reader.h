// OpenSCAD 2021.01's AMF import (its import_amf.cc): the triangles of each <object>, over libxml2's
// text reader as it reads them. An object is one mesh: its vertices (each <coordinates>' x, y, z)
// and the triangles of all its volumes (v1, v2, v3 indices into that object's vertices), as the
// file winds them; several objects are several meshes, whose union OpenSCAD computes with CGAL
// and csgray traces as a union of parts (the same solid).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::geometry {

// The meshes of AMF text, each with only the vertices its triangles use. A value that is not a
// number (OpenSCAD: "Failed to parse file", keeping the objects read before it) ends the reading
// with a warning naming `display_name` and its line, the objects completed before it kept; malformed
// XML (OpenSCAD warns and keeps whatever libxml2 handed over before the error, which depends on its
// read-ahead) and a triangle index out of range (undefined behaviour in OpenSCAD) are errors naming
// the line. Like OpenSCAD's, the reader follows element paths from start and end tags, so an empty
// element (<x/>, which has no end tag) spoils the paths after it.
Status parse_amf(std::string_view text, const std::string& display_name, const Limits& limits,
                 std::vector<TriangleMesh>& out, Diagnostics* warnings = nullptr);

// The AMF file at `path`, plain or zipped as import_amf.cc's AmfImporterZIP reads it: a file libzip
// opens as an archive is read from its entry named as the file (directories in the archive
// ignored, case kept), else, with OpenSCAD's warning, from its only entry; the entry's text is then
// read as above, named "path:entry" in errors. A zip with neither (OpenSCAD: "Can't open import
// file", nothing imported) and a file starting as a zip that libzip cannot open are errors naming
// the file, as an unreadable file is.
Status read_amf_file(const std::string& path, const Limits& limits, std::vector<TriangleMesh>& out,
                     Diagnostics* warnings = nullptr);

}  // namespace csgray::geometry
