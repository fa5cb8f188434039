// One entry of an on-disk cache written so that a reader never sees half of it: into a
// temporary beside it (unique to this process and thread), then renamed over the name. A
// failure (a full disk, a read-only cache folder) leaves nothing behind and is not an error: a
// cache that cannot be written only costs the next run its time.
#pragma once
#include <string>
#include <string_view>

namespace csgray {

void store_cache_file(const std::string& dir, const std::string& name, std::string_view bytes);

}  // namespace csgray
