// Writing frames: PNG for color, PFM for the float AOVs (depth, normals, ids), and reading PFM
// back for comparisons and tests. All writes are atomic (core/atomic_file.h).
#pragma once
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/status.h"

namespace csgray {

Status write_png(const std::string& path, const Frame& frame);
// PFM: "Pf" (1 channel) or "PF" (3), little-endian (scale -1.0), rows bottom-to-top.
Status write_depth_pfm(const std::string& path, const Frame& frame);
Status write_normals_pfm(const std::string& path, const Frame& frame);
Status write_ids_pfm(const std::string& path, const Frame& frame);  // ids as floats, -1 for a miss

// The same files' bytes, for a caller that writes them itself (render's outputs: core/output_target.h).
Status encode_png(const Frame& frame, std::string& bytes);
std::string encode_depth_pfm(const Frame& frame);
std::string encode_normals_pfm(const Frame& frame);
std::string encode_ids_pfm(const Frame& frame);

struct PfmImage {
    int width = 0, height = 0, channels = 0;
    std::vector<float> data;  // row 0 at the top, channels interleaved
};
Status read_pfm(const std::string& path, PfmImage& out);

}  // namespace csgray
