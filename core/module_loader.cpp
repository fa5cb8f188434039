#include "core/module_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <mutex>

namespace csgray {

std::string module_directory() {
    if (const char* dir = std::getenv("CSGRAY_MODULE_DIR"); dir && *dir) return dir;
    std::string exe(4096, '\0');
    const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size());
    if (n <= 0) return ".";
    exe.resize(size_t(n));
    const size_t slash = exe.rfind('/');
    return slash == std::string::npos ? "." : exe.substr(0, slash == 0 ? 1 : slash);
}

Status module_symbol(const SourceLocation& where, const std::string& file, const char* symbol, void*& address) {
    // Handles stay open for the process's life (OCCT and VTK keep static state); only successes
    // are remembered, so a failed load is retried and reported again.
    static std::mutex mutex;
    static std::map<std::string, void*> opened;
    std::lock_guard lock(mutex);
    const std::string path = module_directory() + "/" + file;
    void*& handle = opened[path];
    if (!handle) {
        dlerror();
        handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            return Status::error(where, "cannot load csgray's module " + path + ": " + (why ? why : "unknown dlopen error") +
                                            " (it is built beside the csgray binary; $CSGRAY_MODULE_DIR overrides the folder)");
        }
    }
    dlerror();
    address = dlsym(handle, symbol);
    if (!address) {
        const char* why = dlerror();
        return Status::error(where, "csgray's module " + path + " lacks " + symbol + ": " + (why ? why : "null symbol"));
    }
    return Status::success();
}

}  // namespace csgray
