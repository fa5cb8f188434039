// A whole file in memory: the native readers decode from bytes, and a size known up front is
// what lets them check counts before allocating. The bytes are copied out of the file, not
// mapped: a mapped file that another program truncates while we decode (an editor or `cp`
// rewriting it in place as the viewer reloads) raises SIGBUS on the next byte touched, a crash
// no check can prevent; a copy is one memcpy from the page cache.
#pragma once
#include <cstdint>
#include <string>

#include "core/limits.h"
#include "core/status.h"

namespace csgray::native {

// The bytes of the regular file `path` into `out` (left as it was on failure). A missing,
// unreadable or over-limit file (`limits.file_bytes`: --max-file-bytes), or one that changes size
// while read, gives a Status naming `path`.
Status read_file_bytes(const std::string& path, const Limits& limits, std::string& out);

}  // namespace csgray::native
