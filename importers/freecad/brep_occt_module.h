// libcsgray_occt.so, the only part of csgray linked against OpenCASCADE: BRep reading and
// tessellation (brep_mesh.h) and the .FCStd writer's BRep shapes (exporters/freecad/
// brep_shape.h). Opened on first use (core/module_loader.h), so commands that touch no BRep
// never map OCCT's libraries. It exports one function per side, each returning a table.
// The sanitizer/fuzz build (CSGRAY_OCCT_LINKED) links the same code in statically instead, so
// the fuzz targets keep instrumenting and checking it in their own process.
#pragma once
#include <cstdint>
#include <string>

#include "core/module_loader.h"
#include "core/status.h"
#include "core/tree.h"
#include "importers/freecad/brep_mesh.h"

namespace csgray::freecad {

struct OcctReaderEntryPoints {
    uint32_t size = sizeof(OcctReaderEntryPoints);  // as the module was built: a stale one is refused
    Status (*brep_to_mesh)(const std::string& brep, const SourceLocation& where, const BrepMeshOptions& options,
                           TriangleMesh& mesh, BrepInfo& info, bool binary) = nullptr;
};

struct OcctWriterEntryPoints {
    uint32_t size = sizeof(OcctWriterEntryPoints);
    Status (*primitive_brep)(const Tree& tree, const Primitive& p, std::string& brep_text) = nullptr;
};

inline constexpr const char* kOcctModuleFile = "libcsgray_occt.so";

}  // namespace csgray::freecad

extern "C" const csgray::freecad::OcctReaderEntryPoints* csgray_occt_reader_entry_points();
extern "C" const csgray::freecad::OcctWriterEntryPoints* csgray_occt_writer_entry_points();

namespace csgray::freecad {

// One side's table, opening the module on the first call. The BRep worker pool asks for the
// reader before it forks, so a worker inherits the mapping instead of running dlopen in the
// child of a threaded process.
template <class Table>
Status occt_table(const SourceLocation& where, const char* symbol, const Table* (*linked)(), const Table*& out) {
#ifdef CSGRAY_OCCT_LINKED
    (void)where, (void)symbol;
    out = linked();
    return Status::success();
#else
    (void)linked;
    void* address = nullptr;
    if (Status st = module_symbol(where, kOcctModuleFile, symbol, address); !st.ok) return st;
    out = reinterpret_cast<const Table* (*)()>(address)();
    if (!out || out->size != sizeof(Table))
        return Status::error(where, std::string("csgray's module ") + module_directory() + "/" + kOcctModuleFile +
                                        " is from another build of csgray (rebuild it)");
    return Status::success();
#endif
}

inline Status occt_reader(const SourceLocation& where, const OcctReaderEntryPoints*& out) {
    return occt_table(where, "csgray_occt_reader_entry_points", &csgray_occt_reader_entry_points, out);
}
inline Status occt_writer(const SourceLocation& where, const OcctWriterEntryPoints*& out) {
    return occt_table(where, "csgray_occt_writer_entry_points", &csgray_occt_writer_entry_points, out);
}

}  // namespace csgray::freecad
