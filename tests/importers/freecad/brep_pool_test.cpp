// The BRep worker pool (importers/freecad/brep_pool.h): parallel reading gives what reading one
// shape after another gives; a crashing or stalling worker is an error naming its object while
// the others load; one deadline for the whole file; workers die with their parent. Damaged
// shapes are the fuzzer's findings (tests/robustness/fuzz_cases/fcstd/), good ones FreeCAD's
// fixtures.
#include <gtest/gtest.h>

#include <cerrno>

#include <dirent.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "brep_pool_support.h"
#include "importers/freecad/brep_pool.h"

namespace csgray {
namespace {

using namespace test::brep;

double mesh_volume(const TriangleMesh& m) {
    double six = 0;
    for (const auto& t : m.triangles) six += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
    return six / 6;
}

freecad::BrepJob job(const std::string& brep, const std::string& object, bool tessellate = true) {
    freecad::BrepJob j;
    j.brep = brep;
    j.where = {"test.FCStd", 0, 0, object};
    j.tessellate = tessellate;
    return j;
}

TEST(BrepPool, GivesTheSameMeshesAsReadingOneAfterAnother) {
    const auto shapes = fixture_breps("breps.FCStd");
    ASSERT_GE(shapes.size(), 4u);
    // More shapes than workers, so the pool queues, reuses slots and collects out of order.
    std::vector<freecad::BrepJob> jobs;
    for (int copy = 0; copy < 3; ++copy)
        for (const auto& [name, brep] : shapes) jobs.push_back(job(brep, name + "#" + std::to_string(copy)));
    freecad::BrepMeshOptions o;
    o.workers = 3;
    o.measure_volume = true;
    freecad::BrepPoolStats stats;
    o.stats = &stats;
    std::vector<freecad::BrepResult> pooled;
    freecad::read_breps(jobs, o, freecad::brep_deadline(o), "breps.FCStd", pooled);
    ASSERT_EQ(pooled.size(), jobs.size());
    EXPECT_EQ(stats.forked, jobs.size());
    EXPECT_LE(stats.peak_workers, 3u);
    EXPECT_GE(stats.peak_workers, 2u);  // at least two ran at once
    for (size_t k = 0; k < jobs.size(); ++k) {
        SCOPED_TRACE(jobs[k].where.object);
        ASSERT_TRUE(pooled[k].status.ok) << pooled[k].status.to_string();
        // One after another, in this process (the fixtures are FreeCAD's own, trusted files).
        TriangleMesh alone;
        freecad::BrepInfo info;
        freecad::BrepMeshOptions one = o;
        one.in_parallel = false;
        ASSERT_TRUE(freecad::brep_to_mesh_in_process(jobs[k].brep, jobs[k].where, one, alone, info).ok);
        EXPECT_EQ(pooled[k].mesh.vertices.size(), alone.vertices.size());
        EXPECT_EQ(pooled[k].mesh.triangles.size(), alone.triangles.size());
        EXPECT_DOUBLE_EQ(pooled[k].info.volume, info.volume);
        EXPECT_NEAR(mesh_volume(pooled[k].mesh), mesh_volume(alone), 1e-9 * std::fabs(info.volume));
        // And the tessellation is of the shape: OCCT's exact volume within FreeCAD's tolerance.
        EXPECT_NEAR(mesh_volume(pooled[k].mesh), info.volume, 0.05 * info.volume);
        EXPECT_EQ(pooled[k].info.open_edges, 0u);
    }
}

TEST(BrepPool, CrashingAndStallingWorkersAreErrorsNamingTheirObjectWhileTheOthersLoad) {
    const auto shapes = fixture_breps("breps.FCStd");
    ASSERT_GE(shapes.size(), 2u);
    std::vector<freecad::BrepJob> jobs = {
        job(shapes[0].second, "Good1"),
        job(fuzz_case_brep("occt-linear-extrusion-segv.bin"), "Crasher", false),
        job(fuzz_case_brep("occt-slow-shape.bin"), "Staller", false),
        job(shapes[1].second, "Good2"),
    };
    freecad::BrepMeshOptions o;
    o.workers = 4;
    o.timeout_seconds = 2;  // room for the good shapes on a busy machine
    std::vector<freecad::BrepResult> r;
    freecad::read_breps(jobs, o, freecad::brep_deadline(o), "test.FCStd", r);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_TRUE(r[0].status.ok) << r[0].status.to_string();
    EXPECT_GT(r[0].mesh.triangles.size(), 0u);
    EXPECT_TRUE(r[3].status.ok) << r[3].status.to_string();
    EXPECT_GT(r[3].mesh.triangles.size(), 0u);
    ASSERT_FALSE(r[1].status.ok);
    EXPECT_EQ(r[1].status.where.object, "Crasher");
    EXPECT_NE(r[1].status.message.find("OpenCASCADE crashed reading the stored shape"), std::string::npos)
        << r[1].status.to_string();
    ASSERT_FALSE(r[2].status.ok);
    EXPECT_EQ(r[2].status.where.object, "Staller");
    EXPECT_NE(r[2].status.message.find("did not finish reading the stored shape within 2 s"), std::string::npos)
        << r[2].status.to_string();
}

TEST(BrepPool, OneDeadlineForTheWholeFile) {
    // Three stalling shapes, one worker: a per-shape deadline would give each its own second;
    // the file's deadline has passed when the first is killed, so the others never start.
    const std::string slow = fuzz_case_brep("occt-slow-shape.bin");
    std::vector<freecad::BrepJob> jobs = {job(slow, "Stall1", false), job(slow, "Stall2", false), job(slow, "Stall3", false)};
    freecad::BrepMeshOptions o;
    o.workers = 1;
    o.timeout_seconds = 1;
    freecad::BrepPoolStats stats;
    o.stats = &stats;
    std::vector<freecad::BrepResult> r;
    freecad::read_breps(jobs, o, freecad::brep_deadline(o), "test.FCStd", r);
    EXPECT_EQ(stats.forked, 1u);
    EXPECT_EQ(stats.failed, 3u);
    ASSERT_FALSE(r[0].status.ok);
    EXPECT_NE(r[0].status.message.find("did not finish"), std::string::npos) << r[0].status.to_string();
    for (size_t k : {1, 2}) {
        ASSERT_FALSE(r[k].status.ok);
        EXPECT_EQ(r[k].status.where.object, "Stall" + std::to_string(k + 1));
        EXPECT_NE(r[k].status.message.find("deadline for all shapes of this file passed before its turn"), std::string::npos)
            << r[k].status.to_string();
    }
}

TEST(BrepPool, DocumentOfStallingShapesEndsAtTheFileDeadline) {
    // The same through the reader: three Part::Features with the stalling shape; the read ends
    // with one error naming the first, after one worker ran (issue 20: it used to take one
    // deadline per shape, with no message until the end).
    const std::string slow = fuzz_case_brep("occt-slow-shape.bin");
    test::TempDir dir;
    const std::string path = dir.file("stall.FCStd");
    write_document(path, {{"Part::Feature", "A", shape_property("PartShape.brp")},
                          {"Part::Feature", "B", shape_property("PartShape1.brp")},
                          {"Part::Feature", "C", shape_property("PartShape2.brp")}},
                   {{"PartShape.brp", slow}, {"PartShape1.brp", slow}, {"PartShape2.brp", slow}});
    freecad::FcstdReadOptions o;
    o.mesh.workers = 1;
    o.mesh.timeout_seconds = 2;
    o.mesh.progress = true;
    freecad::BrepPoolStats stats;
    o.mesh.stats = &stats;
    Tree tree;
    testing::internal::CaptureStderr();
    Status st = freecad::read_fcstd_file(path, tree, nullptr, o);
    const std::string progress = testing::internal::GetCapturedStderr();
    ASSERT_FALSE(st.ok);
    EXPECT_EQ(st.where.object, "A");
    EXPECT_NE(st.message.find("did not finish reading the stored shape within 2 s"), std::string::npos) << st.to_string();
    // Past a second, a line names what it is waiting for.
    EXPECT_NE(progress.find("csgray: OpenCASCADE: 0/3 shapes of " + path + ", 1 running (longest: A"), std::string::npos)
        << progress;
    EXPECT_EQ(stats.shapes, 3u);  // all three went to the pool in one batch
    EXPECT_EQ(stats.forked, 1u);
}

TEST(BrepPool, EveryShownShapeGoesInOneBatchAndIsReadOnce) {
    // sectors.FCStd: nine primitives, one of them (TorusProfile, a partial tube) without an exact
    // form, so its stored shape is a mesh; the others' are only measured. All in one batch, one
    // worker each: the unmapped one is not measured first and tessellated later.
    freecad::FcstdReadOptions o;
    freecad::BrepPoolStats stats;
    o.mesh.stats = &stats;
    Tree tree;
    Status st = freecad::read_fcstd_file(test::source_path("tests/importers/freecad/fixtures/sectors.FCStd"), tree, nullptr, o);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(stats.shapes, 9u);
    EXPECT_EQ(stats.forked, 9u);
    EXPECT_EQ(tree.meshes.size(), 1u);
}

// Every process whose parent is `parent` (from /proc; the worker is a grandchild of this test).
std::vector<pid_t> children_of(pid_t parent) {
    std::vector<pid_t> out;
    DIR* d = opendir("/proc");
    if (!d) return out;
    while (dirent* e = readdir(d)) {
        char* end = nullptr;
        long pid = std::strtol(e->d_name, &end, 10);
        if (!end || *end || pid <= 0) continue;
        std::ifstream f("/proc/" + std::string(e->d_name) + "/stat");
        std::string line;
        if (!std::getline(f, line)) continue;
        // pid (comm) state ppid ...: comm may hold spaces, so read after the last ')'.
        size_t close = line.rfind(')');
        if (close == std::string::npos) continue;
        std::istringstream rest(line.substr(close + 1));
        std::string state;
        long ppid = 0;
        rest >> state >> ppid;
        if (ppid == parent) out.push_back(pid_t(pid));
    }
    closedir(d);
    return out;
}

TEST(BrepPool, WorkerDiesWhenItsParentIsKilled) {
    const std::string slow = fuzz_case_brep("occt-slow-shape.bin");
    // Orphans come to this process instead of init, so the worker's end can be waited for.
    ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    const pid_t reader = fork();
    ASSERT_GE(reader, 0);
    if (reader == 0) {
        std::vector<freecad::BrepJob> jobs = {job(slow, "Stall", false)};
        freecad::BrepMeshOptions o;
        o.timeout_seconds = 60;  // far past this test: only the parent's death may end the worker
        std::vector<freecad::BrepResult> r;
        freecad::read_breps(jobs, o, freecad::brep_deadline(o), "test.FCStd", r);
        _exit(0);
    }
    std::vector<pid_t> workers;
    for (int i = 0; i < 200 && workers.empty(); ++i) {
        workers = children_of(reader);
        if (workers.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(reader, SIGKILL);  // as `kill -9 csgray` would
    int status = 0;
    waitpid(reader, &status, 0);
    ASSERT_EQ(workers.size(), 1u) << "the reader did not start its worker";
    bool ended = false;
    for (int i = 0; i < 300 && !ended; ++i) {
        pid_t got = waitpid(workers[0], &status, WNOHANG);
        if (got == workers[0]) ended = true;
        else std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!ended) {
        kill(workers[0], SIGKILL);  // leave nothing behind, whatever the verdict
        waitpid(workers[0], &status, 0);
    }
    prctl(PR_SET_CHILD_SUBREAPER, 0);
    ASSERT_TRUE(ended) << "the worker outlived its parent";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
}

// csgray started on a document whose shape stalls OCCT, stopped by `signal` while its worker
// runs: how it ended, and whether every worker ended with it (subreaped here, so an orphan is ours
// to see).
struct StopResult {
    int status = 0;
    size_t workers = 0;
    bool workers_ended = true;
};
StopResult stop_during_a_brep_read(int signal) {
    StopResult r;
    const std::string slow = fuzz_case_brep("occt-slow-shape.bin");
    test::TempDir dir;
    const std::string path = dir.file("stall.FCStd");
    write_document(path, {{"Part::Feature", "Stall", shape_property("PartShape.brp")}}, {{"PartShape.brp", slow}});
    EXPECT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    const std::string binary = test::csgray_binary();
    const pid_t csgray = fork();
    if (csgray < 0) return r;
    if (csgray == 0) {
        freopen("/dev/null", "w", stderr);
        execl(binary.c_str(), binary.c_str(), "info", "--no-cache", path.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    std::vector<pid_t> workers;
    for (int i = 0; i < 500 && workers.empty(); ++i) {
        workers = children_of(csgray);
        if (workers.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(csgray, signal);
    waitpid(csgray, &r.status, 0);
    for (pid_t w : workers) {
        bool gone = false;
        int status = 0;
        for (int i = 0; i < 300 && !gone; ++i) {
            // Ours to reap when orphaned; gone already when csgray reaped it before exiting.
            if (waitpid(w, &status, WNOHANG) == w || (kill(w, 0) != 0 && errno == ESRCH)) gone = true;
            else std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        if (!gone) {
            kill(w, SIGKILL);
            waitpid(w, &status, 0);
            r.workers_ended = false;
        }
    }
    prctl(PR_SET_CHILD_SUBREAPER, 0);
    r.workers = workers.size();
    return r;
}

TEST(BrepPool, KillingCsgrayLeavesNoWorkerRunning) {
    // Issue 20: `kill -9` of csgray during a BRep read left the worker spinning.
    const StopResult r = stop_during_a_brep_read(SIGKILL);
    ASSERT_EQ(r.workers, 1u) << "csgray did not start its worker";
    EXPECT_TRUE(r.workers_ended) << "the worker outlived csgray";
}

TEST(BrepPool, SigtermDuringABrepReadExits143AndStopsTheWorker) {
    // The signal thread kills the worker's group (core/cleanup_registry.h) before csgray exits.
    const StopResult r = stop_during_a_brep_read(SIGTERM);
    ASSERT_EQ(r.workers, 1u) << "csgray did not start its worker";
    EXPECT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 143) << r.status;
    EXPECT_TRUE(r.workers_ended) << "the worker outlived csgray";
}

}  // namespace
}  // namespace csgray
