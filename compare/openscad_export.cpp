#include "compare/openscad_export.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "importers/openscad/stl_reader.h"

extern char** environ;

namespace csgray::compare {

namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// The last ERROR lines openscad printed, or the tail of its output.
std::string openscad_complaint(const std::string& err) {
    std::istringstream in(err);
    std::string line, errors;
    while (std::getline(in, line))
        if (line.rfind("ERROR:", 0) == 0) errors += (errors.empty() ? "" : "; ") + line;
    if (!errors.empty()) return errors;
    return err.size() <= 600 ? err : "..." + err.substr(err.size() - 600);
}

}  // namespace

Status openscad_stl_mesh(const std::string& input, const OpenScadExportOptions& o, TriangleMesh& out, double& seconds) {
    std::string scratch = (fs::temp_directory_path() / "csgray-compare-XXXXXX").string();
    if (!mkdtemp(scratch.data())) return Status::error({input}, std::string("cannot create a temporary folder: ") + std::strerror(errno));
    struct Remove {
        std::string dir;
        ~Remove() {
            std::error_code ec;
            fs::remove_all(dir, ec);
        }
    } remove{scratch};
    const std::string stl = scratch + "/model.stl", err_path = scratch + "/stderr.txt";
    std::vector<std::string> argv{o.openscad.empty() ? "openscad" : o.openscad, "--export-format", "binstl", "-o", stl};
    for (const std::string& d : o.defines) argv.insert(argv.end(), {"-D", d});
    argv.push_back(input);

    // posix_spawn with an argument vector: no shell, so file names need no quoting. Output goes
    // to a file, not a pipe, so a chatty CGAL run never blocks.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    pid_t pid = 0;
    auto start = std::chrono::steady_clock::now();
    int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        return Status::error({input}, "cannot run '" + argv[0] + "' (" + std::strerror(rc) +
                                          "): the openscad renderer needs OpenSCAD (apt-get install openscad, or --openscad PATH)");
    int status = 0;
    const auto deadline = start + std::chrono::seconds(o.timeout_seconds);
    while (true) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid) break;
        if (w < 0 && errno != EINTR) return Status::error({input}, std::string("waitpid: ") + std::strerror(errno));
        if (std::chrono::steady_clock::now() >= deadline) {
            kill(pid, SIGKILL);
            while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            return Status::error({input}, "openscad did not finish within " + std::to_string(o.timeout_seconds) + " s");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string err = read_text(err_path);
    int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 127 && err.empty())
        return Status::error({input}, "cannot run '" + argv[0] + "': install OpenSCAD or name it with --openscad PATH");
    if (code != 0 || !fs::exists(stl))
        return Status::error({input}, "openscad could not export the model to STL (exit " + std::to_string(code) +
                                          "): " + openscad_complaint(err));
    out = {};
    if (Status st = openscad::read_stl_file(stl, out); !st.ok) return st;
    if (out.triangles.empty())
        return Status::error({input}, "openscad exported no 3D geometry (a 2D-only or empty model)");
    return Status::success();
}

Tree mesh_tree(TriangleMesh mesh, const std::string& where) {
    Tree t;
    t.meshes.push_back(std::move(mesh));
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = 0;
    p.where = SourceLocation{where, 0, 0, {}};
    p.input_index = 0;
    uint32_t leaf = t.add_leaf(p);
    t.root = leaf;
    return t;
}

}  // namespace csgray::compare
