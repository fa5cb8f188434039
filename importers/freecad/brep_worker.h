// One forked worker process reading one BRep (brep_isolation.cpp), the piece the pool
// (brep_pool.cpp) schedules; and the byte form of a worker's answer, which the disk cache
// (brep_cache.cpp) stores too. Private to importers/freecad/.
#pragma once
#include <sys/types.h>

#include <string>

#include "importers/freecad/brep_mesh.h"

namespace csgray::freecad {

struct BrepWorker {
    pid_t pid = -1;
    int fd = -1;        // the read end of the worker's answer pipe
    std::string bytes;  // what it has sent so far
};

// Forks a worker that runs brep_to_mesh_in_process and writes its answer to a pipe. The worker
// dies with the thread that forked it (PR_SET_PDEATHSIG), so call it from the thread that
// collects the answer.
Status start_brep_worker(const std::string& brep, bool binary, const SourceLocation& where,
                         const BrepMeshOptions& options, BrepWorker& out);

// After the worker's pipe reached end of file: reaps it and decodes its answer. A worker killed
// by a signal (OCCT crashed) or one whose answer does not decode is an error at `where`.
Status finish_brep_worker(BrepWorker& w, const SourceLocation& where, TriangleMesh& mesh, BrepInfo& info);

// Kills and reaps a worker that is still running (its deadline passed).
void kill_brep_worker(BrepWorker& w);

std::string encode_brep_result(const Status& st, const TriangleMesh& mesh, const BrepInfo& info);
// False when `bytes` is not a whole answer: cut short, sizes past the end, a triangle naming a
// vertex that is not there.
bool decode_brep_result(const std::string& bytes, const SourceLocation& where, Status& st, TriangleMesh& mesh,
                        BrepInfo& info);

}  // namespace csgray::freecad
