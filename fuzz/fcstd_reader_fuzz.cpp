// libFuzzer target: FreeCAD .FCStd documents (zip + Document.xml + BRep shapes), then the flat
// layout of what is accepted. The input forms are in fcstd_input.h: a raw zip, or text entries
// stored into a zip here, so that mutations reach every layer.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/flatten.h"
#include "fuzz/fcstd_input.h"
#include "importers/freecad/fcstd_reader.h"

namespace {

const std::string& scratch_path() {
    // One file per fuzzing process, in memory-backed /dev/shm where there is one.
    static const std::string path = [] {
        const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        return std::string(dir) + "/csgray-fcstd-fuzz-" + std::to_string(getpid()) + ".FCStd";
    }();
    return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    unlink(scratch_path().c_str());  // an empty stitched input makes no file: a missing-file error
    if (!csgray::fuzz::write_fcstd_input(bytes, scratch_path())) return 0;
    csgray::Tree tree;
    csgray::Diagnostics warnings;
    csgray::freecad::FcstdReadOptions options;
    // A damaged BRep can keep OCCT busy for long; the reader kills its worker after this, well
    // inside libFuzzer's -timeout (fuzz/run.sh), so a slow shape is an error, not a "hang".
    options.mesh.timeout_seconds = 2;
    if (csgray::freecad::read_fcstd_file(scratch_path(), tree, &warnings, options).ok) (void)csgray::flatten(tree);
    return 0;
}
