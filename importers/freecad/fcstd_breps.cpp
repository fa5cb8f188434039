// Stored shapes for the tree builder (fcstd_reader.cpp): read ahead in one batch by the worker
// pool, so a document of many BRep objects uses every core, each at the tolerance FreeCAD's view
// provider would tessellate it with. A shape the read-ahead did not foresee (an unmapped
// primitive's mesh) is read on demand, under the same per-file deadline.
#include <algorithm>
#include <cmath>
#include <set>

#include "importers/freecad/fcstd_reader_state.h"

namespace csgray::freecad::reading {

namespace {

bool is_binary_shape(const std::string& file) {
    return file.size() > 4 && file.compare(file.size() - 4, 4, ".bin") == 0;
}

// FreeCAD's own bounds for the two properties (ViewProviderPartExt::tessRange and
// angDeflectionRange); a file asking for less would make OCCT produce billions of triangles.
constexpr double kMinDeviation = 0.01, kMaxDeviation = 100.0;
constexpr double kMinAngle = 1.0, kMaxAngle = 180.0;

bool read_float_child(pugi::xml_node property, double& out) {
    pugi::xml_attribute v = property.child("Float").attribute("value");
    if (!v) return false;
    double x = v.as_double(std::nan(""));
    if (!std::isfinite(x)) return false;
    out = x;
    return true;
}

}  // namespace

BrepTolerance Reader::tolerance_of(size_t i) {
    if (!stored_shapes.tolerances_read) {
        stored_shapes.tolerances_read = true;
        std::string text;
        pugi::xml_document gui;
        // GuiDocument.xml is optional and read_colors() warns when it is damaged; here a
        // damaged one only means FreeCAD's default tolerance.
        if (archive.has("GuiDocument.xml") && archive.read("GuiDocument.xml", text).ok &&
            gui.load_buffer(text.data(), text.size())) {
            for (pugi::xml_node vp : gui.child("Document").child("ViewProviderData").children("ViewProvider")) {
                BrepTolerance t = options.mesh.tolerance;
                bool any = false;
                for (pugi::xml_node p : vp.child("Properties").children("Property")) {
                    const std::string name = p.attribute("name").value();
                    if (name == "Deviation" && read_float_child(p, t.deviation)) any = true;
                    if (name == "AngularDeflection" && read_float_child(p, t.angular_deflection)) any = true;
                }
                if (!any) continue;
                t.deviation = std::clamp(t.deviation, kMinDeviation, kMaxDeviation);
                t.angular_deflection = std::clamp(t.angular_deflection, kMinAngle, kMaxAngle);
                stored_shapes.tolerances[vp.attribute("name").value()] = t;
            }
        }
    }
    auto it = stored_shapes.tolerances.find(doc.objects[i].name);
    return it != stored_shapes.tolerances.end() ? it->second : options.mesh.tolerance;
}

BrepClock::time_point Reader::brep_file_deadline() {
    if (!stored_shapes.deadline) stored_shapes.deadline = brep_deadline(options.mesh);
    return *stored_shapes.deadline;
}

Status Reader::stored_brep_bytes(size_t i, std::string& brep, bool& binary) {
    std::string file = shape_file(doc.objects[i]);
    brep.clear();
    if (file.empty()) return Status::success();  // FreeCAD writes no file for an empty shape (an empty body)
    // Archive::read refuses such a name too, but only after has() reports it missing; this
    // names the object and the reason.
    if (!safe_entry_name(file))
        return Status::error(where(i), "refusing archive entry name '" + file + "' (absolute or '..' path)");
    if (!archive.has(file)) return Status::error(where(i), "stored shape '" + file + "' is missing from the archive");
    binary = is_binary_shape(file);
    return archive.read(file, brep);
}

void Reader::read_shapes_ahead() {
    // The objects build() will reach: from every object whose own Visibility shows it down
    // through boolean inputs (fcstd_show.cpp's walk, less links and bodies' inner rules: a
    // shape missed here is read when the walk reaches it, one missed in vain only costs time).
    std::vector<std::pair<size_t, bool>> wanted;
    std::set<size_t> seen;
    // A body's Tip is drawn as the body (whose stored shape is the Tip's, placed): reading the
    // Tip's own shape too doubled the OCCT work of every PartDesign document (Drilling_1).
    std::set<size_t> tips;
    for (size_t b = 0; b < doc.objects.size(); ++b) {
        if (nodes[b].role != Role::Body) continue;
        std::vector<std::string> tip = read_links(doc.objects[b], "Tip");
        auto t = tip.empty() ? doc.index.end() : doc.index.find(tip[0]);
        if (t != doc.index.end() && nodes[t->second].parent == b) tips.insert(t->second);
    }
    // Inside a hidden App::Part or body nothing shows, whatever its own Visibility (groups hide
    // nothing: their members show by their own). Each object's answer is its parent's, found
    // once (containers nest a hundred thousand deep: deep_documents_test.cpp).
    enum : uint8_t { kUnknown, kShown, kHidden };
    std::vector<uint8_t> holder(nodes.size(), kUnknown);
    std::vector<size_t> chain;
    auto in_hidden_holder = [&](size_t o) {
        chain.clear();
        size_t p = nodes[o].parent;
        uint8_t answer = kShown;
        while (p != SIZE_MAX && chain.size() <= nodes.size()) {
            if (holder[p] != kUnknown) {
                answer = holder[p];
                break;
            }
            if (!nodes[p].visible && (nodes[p].role == Role::Container || nodes[p].role == Role::Body)) {
                answer = kHidden;
                break;
            }
            chain.push_back(p);
            p = nodes[p].parent;
        }
        for (size_t c : chain) holder[c] = answer;  // what lies inside each of them
        return answer == kHidden;
    };
    for (size_t root = 0; root < doc.objects.size(); ++root) {
        if (!nodes[root].visible || tips.count(root) || in_hidden_holder(root)) continue;
        if (is_solid(nodes[root].role) && !look_of(root).faces.empty() && !shape_file(doc.objects[root]).empty()) {
            // Drawn from its stored shape for its face colours (Reader::show_solid).
            if (seen.insert(root).second) wanted.emplace_back(root, true);
            continue;
        }
        std::vector<size_t> stack{root};
        while (!stack.empty()) {
            size_t o = stack.back();
            stack.pop_back();
            if (!seen.insert(o).second) continue;
            const Node& n = nodes[o];
            if (n.role == Role::Shape || n.role == Role::Body) {
                wanted.emplace_back(o, true);
            } else if (n.role == Role::Primitive) {
                // A primitive with an exact form only has its stored shape measured
                // (check_stored_shape); one without (a partial torus tube, slanted ends) is a
                // mesh. Which it is depends on its parameters alone: build it into a scratch tree.
                Tree scratch;
                LeafMaker maker{scratch};
                PrimitiveResult r;
                if (build_primitive(doc.objects[o], Affine{}, where(o), maker, r).ok) wanted.emplace_back(o, !r.mapped);
            }
            else if (n.role == Role::Boolean) stack.insert(stack.end(), n.inputs.begin(), n.inputs.end());
        }
    }
    std::vector<BrepJob> jobs;
    std::vector<std::pair<size_t, bool>> owners;
    for (const auto& [o, tessellate] : wanted) {
        BrepJob job;
        // A shape whose entry is missing or empty is left to stored_brep(), which says why.
        if (!stored_brep_bytes(o, job.brep, job.binary).ok || job.brep.empty()) continue;
        job.where = where(o);
        job.tessellate = tessellate;
        job.tolerance = tolerance_of(o);
        jobs.push_back(std::move(job));
        owners.emplace_back(o, tessellate);
    }
    if (jobs.empty()) return;
    std::vector<BrepResult> results;
    read_breps(jobs, options.mesh, brep_file_deadline(), archive.path(), results);
    for (size_t k = 0; k < owners.size(); ++k) stored_shapes.read[owners[k]] = {std::move(results[k]), false};
}

Status Reader::stored_brep(size_t i, bool tessellate, TriangleMesh& mesh, BrepInfo& info, bool& empty_brep) {
    mesh = {};
    info = {};
    empty_brep = false;
    auto ahead = stored_shapes.read.find({i, tessellate});
    if (ahead != stored_shapes.read.end()) {
        StoredShapes::Entry e = std::move(ahead->second);
        stored_shapes.read.erase(ahead);
        mesh = std::move(e.result.mesh);
        info = e.result.info;
        empty_brep = e.empty_brep;
        return e.result.status;
    }
    std::string brep;
    bool binary = false;
    Status st = stored_brep_bytes(i, brep, binary);
    if (!st.ok) return st;
    empty_brep = brep.empty();
    if (empty_brep) return Status::success();  // an empty shape (a body without features)
    std::vector<BrepJob> jobs(1);
    jobs[0].brep = std::move(brep);
    jobs[0].binary = binary;
    jobs[0].where = where(i);
    jobs[0].tessellate = tessellate;
    jobs[0].tolerance = tolerance_of(i);
    std::vector<BrepResult> results;
    read_breps(jobs, options.mesh, brep_file_deadline(), archive.path(), results);
    mesh = std::move(results[0].mesh);
    info = results[0].info;
    return results[0].status;
}

}  // namespace csgray::freecad::reading
