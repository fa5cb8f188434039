// libFuzzer target: csgray's JSON scene decoder, then the flat layout of what it accepts.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/flatten.h"
#include "importers/native/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    csgray::Tree tree;
    if (csgray::native::decode_json({reinterpret_cast<const char*>(data), size}, "fuzz.json", tree).ok)
        (void)csgray::flatten(tree);
    return 0;
}
