// Input files are opened the one way that cannot hang: without blocking (a FIFO with no writer,
// a tty, a device would otherwise wait forever in open() or read()), then fstat()ed, and anything
// but a regular file is refused before a byte is read. Every model reader and the .scad/.FCStd
// paths that hand a file to a library or a child program go through here first.
#pragma once
#include <string>

#include "core/status.h"

namespace csgray {

// "a FIFO", "a folder", "a character device", ...: what a non-regular st_mode is, for messages.
std::string file_kind_name(unsigned mode);

// Opens `path` read-only with O_NONBLOCK and O_CLOEXEC and checks the open file is regular;
// `fd` is then a descriptor the caller owns (O_NONBLOCK cleared: a regular file never blocks
// anyway). On failure `fd` is -1 and the Status names the path and what it is instead.
Status open_input_file(const std::string& path, int& fd);

// open_input_file, then close: for inputs read by a library or a child program by name.
Status check_input_file(const std::string& path);

}  // namespace csgray
