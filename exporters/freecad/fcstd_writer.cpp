#include "exporters/freecad/fcstd_writer.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "exporters/freecad/brep_shape.h"
#include "exporters/freecad/document_xml.h"
#include "exporters/freecad/fcstd_objects.h"
#include "exporters/freecad/zip_archive.h"

namespace csgray::exporters {

Status write_fcstd_bytes(const Tree& tree, std::string& archive, const FcstdWriteOptions& options, FcstdReport* report) {
    freecad::FcPlan plan;
    if (Status st = freecad::plan_document(tree, plan); !st.ok) return st;
    std::vector<freecad::ArchiveEntry> entries;
    entries.push_back({"Document.xml", freecad::document_xml(plan, {options.document_label, options.comment})});
    entries.push_back({"GuiDocument.xml", freecad::gui_document_xml(plan)});
    for (const freecad::FcObject& o : plan.objects)
        if (!o.diffuse_file.empty()) entries.push_back({o.diffuse_file, freecad::color_list_bytes({o.color})});
    FcstdReport r;
    r.objects = plan.objects.size();
    for (const freecad::FcObject& o : plan.objects) {
        if (o.brep_primitive == kNoIndex) continue;
        freecad::ArchiveEntry e{o.shape_file, {}};
        if (Status st = freecad::primitive_brep(tree, tree.primitives[o.brep_primitive], e.bytes); !st.ok) {
            if (st.where.object.empty() && st.where.file.empty()) st.where.object = o.name;
            return st;
        }
        entries.push_back(std::move(e));
        if (r.brep_names.size() < 10) r.brep_names.push_back(o.name);
        ++r.brep_features;
    }
    if (report) *report = r;
    return freecad::zip_archive(entries, archive);
}

Status write_fcstd_file(const std::string& path, const Tree& tree, const FcstdWriteOptions& options, FcstdReport* report) {
    FcstdWriteOptions o = options;
    if (o.document_label.empty()) o.document_label = std::filesystem::path(path).stem().string();
    std::string bytes;
    if (Status st = write_fcstd_bytes(tree, bytes, o, report); !st.ok) {
        if (st.where.file.empty()) return Status::error({path, 0, 0, st.where.object}, "cannot write: " + st.message);
        return Status::error(st.where, "cannot write " + path + ": " + st.message);
    }
    return write_file_atomically(path, bytes);
}

}  // namespace csgray::exporters
