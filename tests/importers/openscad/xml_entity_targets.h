// What the external entities name in the tests showing that an XML import (AMF, SVG) never reads
// one: a file holding some text, and a FIFO nobody writes to, which would block a reader.
#pragma once
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "test_helpers.h"

namespace csgray::test {

struct EntityTargets {
    std::string file, fifo;
};

// Both made in `dir`, the file holding `text`.
inline ::testing::AssertionResult make_entity_targets(const TempDir& dir, const std::string& text, EntityTargets& out) {
    out.file = dir.file("entity_text");
    out.fifo = dir.file("fifo");
    write_file(out.file, text);
    if (mkfifo(out.fifo.c_str(), 0600) != 0)
        return ::testing::AssertionFailure() << "mkfifo " << out.fifo << ": " << std::strerror(errno);
    return ::testing::AssertionSuccess();
}

}  // namespace csgray::test
