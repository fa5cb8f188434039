#include "core/cache_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "core/cleanup_registry.h"

namespace csgray {

namespace fs = std::filesystem;

void store_cache_file(const std::string& dir, const std::string& name, std::string_view bytes) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return;
    const fs::path final_path = fs::path(dir) / name;
    // Threads of one process may store the same entry at once (a pool evaluating equal subtrees).
    const fs::path temp = fs::path(dir) / (name + ".tmp" + std::to_string(::getpid()) + "." +
                                           std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())));
    cleanup::add_file(temp.string());  // a stop while it is written leaves nothing in the cache
    bool written = false;
    {
        std::ofstream f(temp, std::ios::binary);
        f.write(bytes.data(), std::streamsize(bytes.size()));
        f.close();  // a short write (a full disk) shows only once the buffer is flushed
        written = bool(f);
    }
    if (written) fs::rename(temp, final_path, ec);
    if (!written || ec) fs::remove(temp, ec);
    cleanup::remove_file(temp.string());
}

}  // namespace csgray
