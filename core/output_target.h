// The one rule every output of every command follows (docs/robustness.md, "Outputs"):
//  - an output is never one of the command's inputs: compared as files (st_dev, st_ino), so a
//    symbolic link or a hard link to the input, or "./m.csg" for "m.csg", is the input too;
//  - "-" (and /dev/stdout) is standard output, written as a stream, as OpenSCAD does;
//  - a character device (/dev/null) or a FIFO is written in place, never replaced by a rename;
//    a block device, a socket or a folder is refused;
//  - an existing file is replaced only with `force` (--force); without it the output is
//    published with a no-replace rename (renameat2 RENAME_NOREPLACE, else link()), so of two
//    commands racing for one name the second fails instead of replacing the first's file;
//  - a file is written to a temporary file beside it and renamed into place only whole, so a
//    failure leaves no partial file and no temporary.
// A symbolic link that names an existing file is followed: its target is written, the link kept.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace csgray {

struct OutputRule {
    bool force = false;               // --force: an existing regular file may be replaced
    std::vector<std::string> inputs;  // every file the command reads (names that are not files are ignored)
};

struct OutputTarget {
    enum class Kind { Descriptor, InPlace, File };
    Kind kind = Kind::File;
    std::string path;  // as the user gave it, for messages
    std::string file;  // Kind::File / InPlace: the path written (a symbolic link resolved)
    int fd = -1;       // Kind::Descriptor: 1 for "-" and /dev/stdout
    bool exists = false;  // Kind::File: a file was there when resolved (then `force` was given)
};

// Whether `path` names standard output ("-", /dev/stdout, /dev/fd/1, /proc/self/fd/1).
bool is_stdout_path(const std::string& path);

// Where `path` is written under `rule`, or the Status saying why it may not be: decided before
// any work, so a refused output costs nothing. Errors name `path`.
Status resolve_output(const std::string& path, const OutputRule& rule, OutputTarget& out);

// resolve_output for each of one command's outputs, and none twice (two names of one file, or
// standard output given twice).
Status resolve_outputs(const std::vector<std::string>& paths, const OutputRule& rule, std::vector<OutputTarget>& out);

// `bytes` to `path` under `rule`, resolved again now (the file system may have changed since the
// check): streamed to a descriptor, written in place, or a temporary file published atomically.
Status write_output(const std::string& path, std::string_view bytes, const OutputRule& rule);

// A finished file `temp` (in the target's folder: convert --verify's checked candidate) becomes
// `path` under `rule`: renamed into place (no-replace unless `force`), or its bytes copied to a
// descriptor or a device and `temp` removed. `temp` is gone afterwards either way.
Status publish_output(const std::string& temp, const std::string& path, const OutputRule& rule);

// The folder a temporary file for `path` goes in (symbolic links resolved), so the final rename
// stays on one file system.
std::string output_folder(const std::string& path);

}  // namespace csgray
