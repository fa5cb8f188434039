// The .csgb byte layout (docs/native_format.md is the prose version): a fixed header of counts,
// then one section per array, each starting on an 8-byte boundary. The counts alone fix every
// offset, so a reader checks them against the file size before it allocates anything.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

namespace csgray::native {

inline constexpr unsigned char kCsgbMagic[8] = {0x89, 'C', 'S', 'G', 'B', '\r', '\n', 0x1a};
inline constexpr uint32_t kCsgbVersion = 2;        // what the writer writes: 2 added the torus
inline constexpr uint32_t kCsgbOldestVersion = 1;  // still read: version 1 lacks the torus field
inline constexpr uint64_t kCsgbHeaderBytes = 112;
inline constexpr uint32_t kCsgbNone = 0xffffffffu;     // "no index": empty model, no shape, empty string
inline constexpr uint64_t kCsgbMaxCount = 0xfffffffeu;  // indices are u32 and kCsgbNone is reserved
// Header flags. Triangle colours (TriangleMesh::triangle_colors) follow the last section, so a
// file without them is byte for byte what it was, and a reader that predates them refuses a file
// with them ("unknown flags") instead of dropping them: a u64 count m of coloured meshes, m u32
// mesh indices (increasing; zero-padded to 8 bytes), then per listed mesh one RGBA (4 x f32) per
// triangle.
inline constexpr uint32_t kCsgbFlagTriangleColors = 1;

// Header field offsets.
inline constexpr size_t kOffVersion = 8, kOffHeaderBytes = 12, kOffRoot = 16, kOffFlags = 20, kOffCounts = 24;

// The sections in file order; the header stores their element counts in this order at kOffCounts.
enum Section : int {
    kNodes, kChildren, kPrimitives, kPolyhedra, kPlanes, kPolyVertices, kMeshes, kMeshVertices, kTriangles,
    kStrings, kStringBytes, kSectionCount
};
inline constexpr std::array<uint64_t, kSectionCount> kRecordBytes = {12, 4, 168, 16, 32, 24, 16, 24, 12, 8, 1};
inline constexpr uint64_t kPrimitiveBytesV1 = 160;  // version 1's primitive record: no torus_minor
inline constexpr std::array<std::string_view, kSectionCount> kSectionNames = {
    "nodes", "children", "primitives", "polyhedra", "planes", "polyhedron vertices", "meshes", "mesh vertices",
    "triangles", "strings", "string bytes"};

// Primitive record field offsets (168 bytes; version 1 ends at 160).
inline constexpr size_t kPrimKind = 0, kPrimShape = 4, kPrimInputIndex = 8, kPrimHasColor = 12, kPrimTransform = 16,
                        kPrimConeR0 = 112, kPrimConeR1 = 120, kPrimColor = 128, kPrimFile = 144, kPrimObject = 148,
                        kPrimLine = 152, kPrimColumn = 156, kPrimTorusMinor = 160;

struct CsgbSections {
    std::array<uint64_t, kSectionCount> count{};
    std::array<uint64_t, kSectionCount> offset{};  // first byte of each section
    std::array<uint64_t, kSectionCount> end{};     // one past its last record, before padding
    uint64_t file_bytes = 0;                       // the exact size a valid file has
};

constexpr uint64_t align8(uint64_t x) { return (x + 7) & ~uint64_t(7); }

constexpr uint64_t record_bytes(int section, uint32_t version) {
    return section == kPrimitives && version == 1 ? kPrimitiveBytesV1 : kRecordBytes[size_t(section)];
}

// Counts must be <= kCsgbMaxCount (string bytes <= 2^32 - 1), so no sum below can overflow.
inline CsgbSections csgb_sections(const std::array<uint64_t, kSectionCount>& count, uint32_t version = kCsgbVersion) {
    CsgbSections s;
    s.count = count;
    uint64_t at = kCsgbHeaderBytes;
    for (int i = 0; i < kSectionCount; ++i) {
        s.offset[i] = at;
        s.end[i] = at + count[i] * record_bytes(i, version);
        at = align8(s.end[i]);
    }
    s.file_bytes = at;
    return s;
}

}  // namespace csgray::native
