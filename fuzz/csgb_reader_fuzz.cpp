// libFuzzer target: csgray's binary scene (.csgb) decoder, then the flat layout of what it accepts.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/flatten.h"
#include "importers/native/csgb.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    csgray::Tree tree;
    if (csgray::native::decode_csgb({reinterpret_cast<const char*>(data), size}, "fuzz.csgb", tree).ok)
        (void)csgray::flatten(tree);
    return 0;
}
