// Output files appear whole or not at all: bytes go to a temporary file in the same folder,
// which is renamed over the target only after a successful write and flush. Commands' outputs
// go through core/output_target.h, which adds the rule (never an input, no replacing without
// --force, devices and standard output); this is the plain replace for csgray's own files
// (caches, reports, scripts in its scratch folders).
#pragma once
#include <string>
#include <string_view>

#include "core/status.h"

namespace csgray {

Status write_file_atomically(const std::string& path, std::string_view bytes);

// The first half: `bytes` in a new hidden file ".NAME.tmp-XXXXXX" beside `path` (mode 0666 less
// the umask, flushed to disk), named in `temp`. Nothing is left behind on failure. On success
// `temp` stays registered for a stop's clean-up (core/cleanup_registry.h): the caller calls
// cleanup::remove_file(temp) once it has renamed or removed it.
Status write_temporary_file(const std::string& path, std::string_view bytes, std::string& temp);

}  // namespace csgray
