// csgray's own shared modules (libcsgray_occt.so: OpenCASCADE; libcsgray_vtp.so: VTK), opened
// with dlopen on first use. Linking those libraries into the executable cost every csgray process
// about 45 ms before main in ld.so symbol binding (most of it OCCT's ~35k bindings), though only
// .FCStd BReps and .vtp output need them. A module resolves csgray's own functions from the
// executable (cmake/module_exports.list exports them), so it carries no copy of core's state.
#pragma once
#include <string>

#include "core/status.h"

namespace csgray {

// Where modules are looked for: $CSGRAY_MODULE_DIR when set and not empty, else the folder of
// the running executable (/proc/self/exe), where the build puts them (build/bin).
std::string module_directory();

// The address of `symbol` in module_directory()/`file`, opening the module once per process
// (RTLD_NOW, so a module that needs a csgray symbol the executable lacks fails here, not later).
// An error names the module's path and dlerror(); `where` locates the input that needed it.
Status module_symbol(const SourceLocation& where, const std::string& file, const char* symbol, void*& address);

}  // namespace csgray
