// .hull files: a CompactHull (compact_hull.hpp) in a small binary form, written by
// `hullscope hull FILE --out x.hull` and read by `query` and `validate`.
//
// Format version 1, little-endian (u32 4 bytes, f64 8 bytes, IEEE 754):
//
//   offset  field
//   0       magic, 8 bytes: "HSHULL", 0x1A, 0x00
//   8       u32 format version (1)
//   12      u32 index bytes: 1, 2 or 4
//   16      u32 vertex count V, u32 face count F, u32 half-edge count H
//   28      f64 tolerance
//   36      f64 x, y, z: the centroid
//   60      V x (f64 x, y, z): the vertices
//           F x (f64 nx, ny, nz, offset): the face planes, unit normals pointing outward
//           F x index: each face's first half-edge
//           H x (index vert, next, twin, face): the half-edges
//           u32 CRC-32 (as zlib's crc32) of every byte before it; then the end of the file
//
// Reading checks the magic, the version, the counts against the bytes left before allocating,
// every number finite, every index in range, each half-edge's twin running back in another
// face, each face's loop closing in that face, the checksum and trailing bytes: any byte
// string gives a CompactHull or a ReadError naming the byte offset.
#pragma once

#include <string>
#include <string_view>

#include "hullscope/compact_hull.hpp"

namespace hullscope {

inline constexpr std::string_view kCompactHullMagic{"HSHULL\x1a\0", 8};
inline constexpr std::uint32_t kCompactHullFormatVersion = 1;

bool is_compact_hull(std::string_view bytes);  // starts with the magic
std::string encode_compact_hull(const CompactHull& hull);
CompactHull decode_compact_hull(std::string_view bytes, const std::string& source);
// Whole or not at all (OutputFile); WriteError when it cannot be written.
void write_compact_hull(const std::string& path, const CompactHull& hull);
CompactHull read_compact_hull(const std::string& path);  // "-": standard input

}  // namespace hullscope
