// OpenCASCADE trusts its input: a damaged PartShapeN.brp can make BRepTools::Read dereference
// null (found by fuzz/, see fuzz/README.md). A FreeCAD file is a stranger's file, so each shape is
// read and tessellated in a forked child that sends the mesh back through a pipe; a child that
// dies or hangs is an error about that object, and the viewer or converter carries on. The pool
// (brep_pool.cpp) runs several of these at once.
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/byte_io.h"
#include "core/child_process.h"
#include "importers/freecad/brep_worker.h"
#include "importers/freecad/brep_occt_module.h"

namespace csgray::freecad {
namespace {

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

void reap(pid_t pid, int& status) {
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
}

}  // namespace

// The child's answer, in this machine's byte order (both ends are the same program; the disk
// cache keys its files by this format's version).
std::string encode_brep_result(const Status& st, const TriangleMesh& mesh, const BrepInfo& info) {
    std::string out;
    out.reserve(64 + st.message.size() + mesh.vertices.size() * 24 + mesh.triangles.size() * 12);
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
    append_bytes(out, info.faces);
    append_bytes(out, uint64_t(info.triangle_faces.size()));
    for (uint32_t f : info.triangle_faces) append_bytes(out, f);
    return out;
}

bool decode_brep_result(const std::string& bytes, const SourceLocation& where, Status& st, TriangleMesh& mesh,
                        BrepInfo& info) {
    mesh = {};
    info = {};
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
    for (auto& t : mesh.triangles) {
        if (!r.get(t[0]) || !r.get(t[1]) || !r.get(t[2])) return false;
        // A cache file is read back too, and a damaged one must not index past the vertices.
        if (t[0] >= nv || t[1] >= nv || t[2] >= nv) return false;
    }
    uint64_t nf = 0;
    if (!r.get(info.faces) || !r.get(nf) || (nf != 0 && nf != nt) || !r.fits(nf, 4)) return false;
    info.triangle_faces.resize(nf);
    for (uint32_t& f : info.triangle_faces)
        if (!r.get(f) || f >= info.faces) return false;
    if (r.remaining() != 0) return false;
    info.has_solid = solid != 0;
    info.open_edges = size_t(open);
    st = ok ? Status::success() : Status::error(where, message);
    return true;
}

Status start_brep_worker(const std::string& brep, bool binary, const SourceLocation& where,
                         const BrepMeshOptions& options, BrepWorker& out) {
    out = {};
    // OCCT's module is opened here, before the fork: the worker inherits the mapping (dlopen in
    // the child of a threaded process could block on a loader lock another thread held), and a
    // missing module is one clear error, not one per crashed worker.
    const OcctReaderEntryPoints* occt = nullptr;
    if (Status st = occt_reader(where, occt); !st.ok) return st;
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        return Status::error(where, std::string("cannot read the stored shape: pipe: ") + std::strerror(errno));
    const pid_t parent = getpid();
    const pid_t child = fork();
    if (child < 0) {
        close(fds[0]), close(fds[1]);
        return Status::error(where, std::string("cannot read the stored shape: fork: ") + std::strerror(errno));
    }
    if (child == 0) {
        close(fds[0]);
        // A worker never outlives csgray (core/child_process.h): a group of its own, killed on
        // a stop; PR_SET_PDEATHSIG, so the kernel kills it when the thread that forked it ends
        // (a kill -9 of csgray included); the signal mask csgray's signal thread set, emptied.
        if (!enter_own_group(parent)) _exit(4);
        // The default actions, so a crash in OCCT ends the child by its signal, which the
        // parent reports, instead of running handlers inherited from the parent (a sanitizer's
        // or libFuzzer's, which would report OCCT's crash as this program's, or csgray's own
        // clean-up on SIGINT/SIGTERM, which is the parent's job).
        for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGINT, SIGTERM, SIGHUP, SIGPIPE}) signal(sig, SIG_DFL);
        // BRepMesh allocates and frees in waves; glibc's defaults give the heap top back to the
        // kernel after each (128 KiB trim threshold) and grow it again in small steps, so a
        // worker spent about a tenth of its time in brk() and refaulting fresh pages (perf on
        // bench/freecad_speed.py's gears). The worker lives for one shape and then exits:
        // keeping what it took costs nothing.
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
        mallopt(M_TOP_PAD, 64 << 20);
        mallopt(M_MMAP_THRESHOLD, 64 << 20);
        TriangleMesh m;
        BrepInfo i;
        Status st = brep_to_mesh_in_process(brep, where, options, m, i, binary);
        // _exit: the parent's atexit handlers and stdio buffers are not the child's to run.
        _exit(write_all(fds[1], encode_brep_result(st, m, i)) ? 0 : 3);
    }
    adopt_child_group(child);
    close(fds[1]);
    out.pid = child;
    out.fd = fds[0];
    return Status::success();
}

Status finish_brep_worker(BrepWorker& w, const SourceLocation& where, TriangleMesh& mesh, BrepInfo& info) {
    mesh = {};
    info = {};
    if (w.fd >= 0) close(w.fd), w.fd = -1;
    int status = 0;
    reap(w.pid, status);
    forget_child_group(w.pid);
    w.pid = -1;
    if (WIFSIGNALED(status))
        return Status::error(where, "OpenCASCADE crashed reading the stored shape (signal " + std::to_string(WTERMSIG(status)) +
                                        "): the BRep is malformed");
    Status st;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !decode_brep_result(w.bytes, where, st, mesh, info)) {
        mesh = {};
        info = {};
        return Status::error(where, "reading the stored shape failed in its worker process");
    }
    w.bytes.clear();
    return st;
}

void kill_brep_worker(BrepWorker& w) {
    if (w.fd >= 0) close(w.fd), w.fd = -1;
    if (w.pid > 0) {
        kill_child_group(w.pid);  // the pid still names the group: not reaped yet
        int status = 0;
        reap(w.pid, status);
        w.pid = -1;
    }
}

}  // namespace csgray::freecad
