// OpenCASCADE trusts its input: a damaged PartShapeN.brp can make BRepTools::Read dereference
// null (found by fuzz/, see fuzz/README.md). A FreeCAD file is a stranger's file, so the shape is
// read and tessellated in a forked child that sends the mesh back through a pipe; a child that
// dies or hangs is an error about that object, and the viewer or converter carries on.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>

#include "core/byte_io.h"
#include "importers/freecad/brep_mesh.h"

namespace csgray::freecad {
namespace {

// The child's answer, in this machine's byte order (both ends are the same program).
std::string encode(const Status& st, const TriangleMesh& mesh, const BrepInfo& info) {
    std::string out;
    append_bytes(out, uint8_t(st.ok));
    append_bytes(out, uint64_t(st.message.size()));
    out += st.message;
    append_bytes(out, uint8_t(info.has_solid));
    append_bytes(out, info.volume);
    append_bytes(out, uint64_t(info.open_edges));
    append_bytes(out, uint64_t(mesh.vertices.size()));
    for (const Vec3& v : mesh.vertices) append_bytes(out, v.x), append_bytes(out, v.y), append_bytes(out, v.z);
    append_bytes(out, uint64_t(mesh.triangles.size()));
    for (const auto& t : mesh.triangles) append_bytes(out, t[0]), append_bytes(out, t[1]), append_bytes(out, t[2]);
    return out;
}

bool decode(const std::string& bytes, const SourceLocation& where, Status& st, TriangleMesh& mesh, BrepInfo& info) {
    ByteReader r(bytes);
    uint8_t ok = 0, solid = 0;
    uint64_t message_size = 0, open = 0, nv = 0, nt = 0;
    std::string message;
    if (!r.get(ok) || !r.get(message_size) || !r.get_text(message_size, message) || !r.get(solid) ||
        !r.get(info.volume) || !r.get(open) || !r.get(nv) || !r.fits(nv, 24))
        return false;
    mesh.vertices.resize(nv);
    for (Vec3& v : mesh.vertices)
        if (!r.get(v.x) || !r.get(v.y) || !r.get(v.z)) return false;
    if (!r.get(nt) || !r.fits(nt, 12)) return false;
    mesh.triangles.resize(nt);
    for (auto& t : mesh.triangles)
        if (!r.get(t[0]) || !r.get(t[1]) || !r.get(t[2])) return false;
    info.has_solid = solid != 0;
    info.open_edges = size_t(open);
    st = ok ? Status::success() : Status::error(where, message);
    return true;
}

bool write_all(int fd, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += size_t(n);
    }
    return true;
}

}  // namespace

Status brep_to_mesh(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                    TriangleMesh& mesh, BrepInfo& info, bool binary) {
    mesh = {};
    info = {};
    int fds[2];
    if (pipe(fds) != 0) return Status::error(where, std::string("cannot read the stored shape: pipe: ") + std::strerror(errno));
    const pid_t child = fork();
    if (child < 0) {
        close(fds[0]), close(fds[1]);
        return Status::error(where, std::string("cannot read the stored shape: fork: ") + std::strerror(errno));
    }
    if (child == 0) {
        close(fds[0]);
        // The default actions, so a crash in OCCT ends the child by its signal, which the
        // parent reports, instead of running handlers inherited from the parent (a sanitizer's
        // or libFuzzer's, which would report OCCT's crash as this program's).
        for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(sig, SIG_DFL);
        TriangleMesh m;
        BrepInfo i;
        Status st = brep_to_mesh_in_process(brep, where, options, m, i, binary);
        // _exit: the parent's atexit handlers and stdio buffers are not the child's to run.
        _exit(write_all(fds[1], encode(st, m, i)) ? 0 : 3);
    }
    close(fds[1]);
    std::string bytes;
    bool timed_out = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(options.timeout_seconds);
    char buf[1 << 16];
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        int ready = poll(&p, 1, int(left.count()));
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) continue;  // the deadline check above ends it
        ssize_t n = read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // EOF: the child is done (or dead)
        bytes.append(buf, size_t(n));
    }
    close(fds[0]);
    if (timed_out) kill(child, SIGKILL);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (timed_out)
        return Status::error(where, "OpenCASCADE did not finish reading the stored shape in " +
                                        std::to_string(options.timeout_seconds) + " s; the shape is left out");
    if (WIFSIGNALED(status))
        return Status::error(where, "OpenCASCADE crashed reading the stored shape (signal " + std::to_string(WTERMSIG(status)) +
                                        "): the BRep is malformed");
    Status st;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !decode(bytes, where, st, mesh, info)) {
        mesh = {};
        info = {};
        return Status::error(where, "reading the stored shape failed in its worker process");
    }
    return st;
}

}  // namespace csgray::freecad
