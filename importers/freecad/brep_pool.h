// A document's stored BRep shapes read and tessellated all at once: one forked worker per shape
// (brep_worker.h), as many at a time as the machine has hardware threads, collected with poll();
// results from the disk cache (brep_cache.h) where an earlier process made them. One deadline
// for the whole batch; a worker that crashes or is still running at the deadline is an error
// naming its object, while the others still load.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "importers/freecad/brep_mesh.h"

namespace csgray::freecad {

struct BrepJob {
    std::string brep;       // the archive entry's bytes
    bool binary = false;    // OCCT's binary form (.bin) instead of text (.brp)
    SourceLocation where;   // file and object, for messages
    BrepTolerance tolerance;
    bool tessellate = true;  // false: only read and measure (a primitive's volume check)
};

struct BrepResult {
    Status status;
    TriangleMesh mesh;
    BrepInfo info;
    bool from_cache = false;
};

// What one or more pool runs did, summed.
struct BrepPoolStats {
    size_t shapes = 0;      // jobs handed in
    size_t from_cache = 0;  // answered by the disk cache
    size_t stored = 0;      // written to the disk cache
    size_t forked = 0;      // worker processes started
    size_t failed = 0;      // crashed, timed out, or OpenCASCADE refused the shape
    size_t peak_workers = 0;
    size_t triangles = 0;   // in the meshes handed back
};

using BrepClock = std::chrono::steady_clock;

// The deadline for a batch started now under `options` (BrepMeshOptions::timeout_seconds).
inline BrepClock::time_point brep_deadline(const BrepMeshOptions& options) {
    return BrepClock::now() + std::chrono::seconds(options.timeout_seconds);
}

// Reads every job; results[i] belongs to jobs[i]. `options` gives the workers, the cache, the
// progress line and the stats; each job's own tolerance and tessellate flag win over the
// options'. `deadline` is shared by the whole file (several batches of one document pass the
// same one); `what` names the file in the progress line. Largest shapes go first, so the slow
// one does not start last.
void read_breps(const std::vector<BrepJob>& jobs, const BrepMeshOptions& options, BrepClock::time_point deadline,
                const std::string& what, std::vector<BrepResult>& results);

// Worker processes read_breps runs at a time under `options`.
int brep_worker_count(const BrepMeshOptions& options);

}  // namespace csgray::freecad
