// Writing point sets in the formats the point readers read (point_io.hpp), each coordinate as
// the shortest decimal that reads back as the same double, so a file shows a coordinate's real
// length and reading it back gives exactly the points written.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "hullscope/output_file.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

enum class PointWriteFormat {
    Qhull,  // "3" (or "2"), the count, one point a line: what rbox writes and qhull reads
    Off,    // "OFF", "n 0 0", one vertex a line, no faces
    Obj,    // one "v x y z" line a point
    Ply,    // ascii PLY, a vertex element of double x, y, z
};

// "qhull", "off", "obj", "ply".
const char* point_write_format_name(PointWriteFormat format);
// The format of a name as above; nothing for another name.
std::optional<PointWriteFormat> point_write_format_named(std::string_view name);
// The format a path's extension names (.off, .obj, .ply, any case); nothing for any other.
std::optional<PointWriteFormat> point_write_format_for_path(const std::string& path);
// Whether the format can hold points of `dimension` (2: only the qhull format, whose header
// says so; OFF, OBJ and PLY points are 3-D).
bool point_write_format_holds(PointWriteFormat format, int dimension);

// The shortest decimal text that reads back as `v` ("0.1", "1e+17", "-3").
std::string shortest_decimal(double v);

// The bytes of a point file. `dimension` 2 writes x y only (qhull format). With `ids`, one per
// point, each point carries its id: as a "# id N" comment after it (qhull, OFF, OBJ; the
// readers cut '#' comments anywhere on a line) or, in PLY, as a uint property `id` (the readers
// skip other vertex properties).
std::string encode_points(std::span<const Vec3> points, int dimension, PointWriteFormat format,
                          std::span<const std::size_t> ids = {});

// Writes encode_points(...) to `path`, whole or not at all (OutputFile). Throws WriteError.
void write_points(const std::string& path, std::span<const Vec3> points, int dimension,
                  PointWriteFormat format, std::span<const std::size_t> ids = {},
                  Durability durability = Durability::Synced);

}  // namespace hullscope
