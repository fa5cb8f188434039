#include "importers/freecad/brep_pool.h"

#include <poll.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <limits>
#include <numeric>
#include <thread>

#include "core/progress_line.h"
#include "importers/freecad/brep_cache.h"
#include "importers/freecad/brep_worker.h"

namespace csgray::freecad {

namespace {

struct Running {
    size_t job;
    BrepWorker worker;
    BrepClock::time_point started;
};

double seconds_since(BrepClock::time_point t) { return std::chrono::duration<double>(BrepClock::now() - t).count(); }

}  // namespace

int brep_worker_count(const BrepMeshOptions& options) {
    if (options.workers > 0) return options.workers;
    // The CPUs this process may run on (a container or taskset may allow fewer than the machine has).
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) {
        int n = CPU_COUNT(&set);
        if (n > 0) return n;
    }
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

void read_breps(const std::vector<BrepJob>& jobs, const BrepMeshOptions& options, BrepClock::time_point deadline,
                const std::string& what, std::vector<BrepResult>& results) {
    const size_t n = jobs.size();
    results.assign(n, {});
    BrepPoolStats local;
    local.shapes = n;
    const auto start = BrepClock::now();
    const size_t workers = size_t(brep_worker_count(options));

    // Longest first (the BRep's size stands for its cost), so the slowest shape does not start
    // when the others are done and leave the cores idle.
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return jobs[a].brep.size() > jobs[b].brep.size(); });

    auto job_options = [&](size_t j, size_t active) {
        BrepMeshOptions o = options;
        o.tolerance = jobs[j].tolerance;
        o.tessellate = jobs[j].tessellate;
        // Where fewer shapes are being read and waiting than there are workers, cores are idle:
        // OCCT may then spread the faces of each over threads of its own. Where every core
        // already has a shape, its threads would only contend with the other workers, and each
        // worker would pay the start of its own thread pool (as the gears and lofts of
        // bench/freecad_speed.py did, 4 shapes on 2 cores).
        o.in_parallel = options.in_parallel || active < workers;
        o.stats = nullptr;
        return o;
    };
    const std::string budget = std::to_string(options.timeout_seconds) + " s";
    std::vector<std::string> keys(n);
    std::vector<Running> running;
    size_t next = 0, done = 0;
    bool expired = false;

    // What the progress line names: the one running longest is the one a user waiting wants to
    // know about. Copied under the line's lock, since the pool's own state changes as it runs.
    struct Shown {
        size_t done = 0, running = 0;
        std::string longest;
        BrepClock::time_point since;
    } shown;
    ProgressLine line(options.progress, [&](double seconds) {
        if (shown.running == 0) return std::string();
        return format_text("csgray: OpenCASCADE: %zu/%zu shapes of %s, %zu running (longest: %s, %.0f s), %.1f s of %s",
                           shown.done, n, what.c_str(), shown.running, shown.longest.c_str(), seconds_since(shown.since),
                           seconds, budget.c_str());
    });
    auto show = [&] {
        line.update([&] {
            shown.done = done;
            shown.running = running.size();
            if (running.empty()) return;
            const Running& oldest = *std::min_element(running.begin(), running.end(),
                                                      [](const Running& a, const Running& b) { return a.started < b.started; });
            shown.longest = jobs[oldest.job].where.object;
            shown.since = oldest.started;
        });
    };

    auto finish = [&](size_t j, Status st) {
        results[j].status = std::move(st);
        if (!results[j].status.ok) ++local.failed;
        ++done;
    };

    while (next < n || !running.empty()) {
        expired = expired || BrepClock::now() >= deadline;
        while (next < n && (running.size() < workers || expired)) {
            const size_t j = order[next++];
            // This one, those still waiting and those running.
            const BrepMeshOptions o = job_options(j, 1 + (n - next) + running.size());
            if (!options.cache_dir.empty()) {
                keys[j] = brep_cache_key(jobs[j].brep, jobs[j].binary, o);
                if (load_cached_brep(options.cache_dir, keys[j], jobs[j].where, results[j].mesh, results[j].info)) {
                    results[j].from_cache = true;
                    ++local.from_cache;
                    finish(j, Status::success());
                    continue;
                }
            }
            if (expired) {
                finish(j, Status::error(jobs[j].where, "the stored shape was not read: the " + budget +
                                                           " deadline for all shapes of this file passed before its turn"));
                continue;
            }
            Running r{j, {}, BrepClock::now()};
            Status st = start_brep_worker(jobs[j].brep, jobs[j].binary, jobs[j].where, o, r.worker);
            if (!st.ok) {
                finish(j, st);
                continue;
            }
            ++local.forked;
            running.push_back(std::move(r));
            local.peak_workers = std::max(local.peak_workers, running.size());
        }
        show();
        if (running.empty()) continue;

        if (expired) {
            for (Running& r : running) {
                kill_brep_worker(r.worker);
                finish(r.job, Status::error(jobs[r.job].where,
                                            "OpenCASCADE did not finish reading the stored shape within " + budget +
                                                " (the deadline for all shapes of this file); the shape is left out"));
            }
            running.clear();
            show();
            continue;
        }

        std::vector<pollfd> fds(running.size());
        for (size_t k = 0; k < running.size(); ++k) fds[k] = {running[k].worker.fd, POLLIN, 0};
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - BrepClock::now()).count();
        const int wait_ms = int(std::clamp<long long>(left, 0, std::numeric_limits<int>::max()));
        int ready = poll(fds.data(), nfds_t(fds.size()), wait_ms);
        if (ready < 0 && errno != EINTR) {
            // Not expected; fall back to reading each pipe in turn (blocking) rather than spin.
            for (auto& p : fds) p.revents = POLLIN;
        }
        std::vector<Running> still;
        still.reserve(running.size());
        for (size_t k = 0; k < running.size(); ++k) {
            Running& r = running[k];
            if (fds[k].revents == 0) {
                still.push_back(std::move(r));
                continue;
            }
            char buf[1 << 16];
            ssize_t got = read(r.worker.fd, buf, sizeof buf);
            if (got < 0 && (errno == EINTR || errno == EAGAIN)) {
                still.push_back(std::move(r));
                continue;
            }
            if (got > 0) {
                r.worker.bytes.append(buf, size_t(got));
                still.push_back(std::move(r));
                continue;
            }
            // End of file: the worker is done (or dead).
            BrepResult& res = results[r.job];
            Status st = finish_brep_worker(r.worker, jobs[r.job].where, res.mesh, res.info);
            if (st.ok && !options.cache_dir.empty()) {
                store_cached_brep(options.cache_dir, keys[r.job], res.mesh, res.info);
                ++local.stored;
            }
            finish(r.job, std::move(st));
        }
        running = std::move(still);

        show();
    }
    line.stop();
    for (const BrepResult& r : results) local.triangles += r.mesh.triangles.size();
    if (options.progress && seconds_since(start) > 1.0)
        std::fprintf(stderr,
                     "csgray: OpenCASCADE: %zu shapes of %s, %zu triangles, in %.1f s (%zu from the cache, %zu failed, %zu workers at "
                     "once)\n",
                     n, what.c_str(), local.triangles, seconds_since(start), local.from_cache, local.failed, local.peak_workers);
    if (options.stats) {
        BrepPoolStats& s = *options.stats;
        s.shapes += local.shapes;
        s.from_cache += local.from_cache;
        s.stored += local.stored;
        s.forked += local.forked;
        s.failed += local.failed;
        s.triangles += local.triangles;
        s.peak_workers = std::max(s.peak_workers, local.peak_workers);
    }
}

Status brep_to_mesh(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                    TriangleMesh& mesh, BrepInfo& info, bool binary) {
    std::vector<BrepJob> jobs(1);
    jobs[0].brep = brep;
    jobs[0].binary = binary;
    jobs[0].where = where;
    jobs[0].tolerance = options.tolerance;
    jobs[0].tessellate = options.tessellate;
    std::vector<BrepResult> results;
    read_breps(jobs, options, brep_deadline(options), where.file, results);
    mesh = std::move(results[0].mesh);
    info = results[0].info;
    return results[0].status;
}

}  // namespace csgray::freecad
