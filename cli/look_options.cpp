#include "cli/look_options.h"

#include <algorithm>
#include <cctype>

namespace csgray::cli {

namespace {

bool is_freecad_document(const std::string& path) {
    std::string ext = path.size() >= 6 ? path.substr(path.size() - 6) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".fcstd";
}

}  // namespace

void add_look_options(CLI::App& cmd, LookArgs& args) {
    cmd.add_option("--colorscheme", args.colorscheme,
                   "OpenSCAD colour scheme by its name (Cornfield, or one installed in " + std::string(kOpenScadSchemeDir) +
                       ", e.g. \"Tomorrow Night\"); default Cornfield, FreeCAD's grey look for .FCStd");
    cmd.add_flag("--preview", args.preview,
                 "OpenSCAD's preview look (the default): cut faces in the scheme's cut colour, color() as given");
    cmd.add_flag("--render", args.render,
                 "OpenSCAD's final-render look: the scheme's CGAL face colours (the back one on cut faces), color() ignored");
}

Status resolve_look(const LookArgs& args, const std::string& input, Look& out) {
    if (args.preview && args.render) return Status::error({}, "give --render or --preview, not both");
    ColorScheme scheme;
    if (!args.colorscheme.empty()) {
        if (Status st = find_color_scheme(args.colorscheme, scheme); !st.ok) {
            st.message = "--colorscheme: " + st.message;
            return st;
        }
    } else {
        scheme = is_freecad_document(input) ? freecad_scheme() : cornfield_scheme();
    }
    out = make_look(scheme, args.render ? LookMode::Render : LookMode::Preview);
    return Status::success();
}

}  // namespace csgray::cli
