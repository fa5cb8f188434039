// Document.xml and GuiDocument.xml of an .FCStd archive, in FreeCAD 0.20's schema (SchemaVersion
// 4), from a planned object list. Only the properties that differ from FreeCAD's defaults are
// written; FreeCAD restores a property by name and type and keeps the default for the rest.
#pragma once
#include <string>
#include <vector>

#include "exporters/freecad/fcstd_objects.h"

namespace csgray::exporters::freecad {

struct DocumentInfo {
    std::string label;    // the document's name in FreeCAD's tree
    std::string comment;  // e.g. "written by csgray from model.csg"
};

// Every object carries Touched="1": FreeCAD then recomputes it on the first recompute (the
// archive stores no computed shapes for primitives and booleans, only for Part::Features).
std::string document_xml(const FcPlan& plan, const DocumentInfo& info);

// View providers: colours (ShapeColor, Transparency, DiffuseColor) and Visibility, which the GUI
// reads; the App level (freecadcmd) ignores this file.
std::string gui_document_xml(const FcPlan& plan);

// A PropertyColorList's data file (FcObject::diffuse_file) as FreeCAD writes it: a uint32 count,
// then each colour packed 0xRRGGBBTT (TT the transparency), little-endian.
std::string color_list_bytes(const std::vector<Color>& colors);

}  // namespace csgray::exporters::freecad
