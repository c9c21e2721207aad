// Reading point sets from files and streams.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope {

struct PointSet {
    std::vector<Vec3> points;
    int dimension = 3;   // as declared by the file (2-D files are read with z = 0)
    std::string source;  // file name, or "<stdin>"
};

// A file that cannot be read or is malformed. what() is one sentence naming the source, the
// line (or byte offset) and the problem, e.g. "pts.txt:12: coordinate 2 is 'nan': not finite".
class ReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The point file formats. Detect looks at the content; the others force a reader.
enum class PointFormat {
    Detect,
    Text,  // qhull/rbox or plain text
    Off,   // OFF and its COFF/NOFF/STOFF/CNOFF... variants; faces ignored
    Obj,   // Wavefront OBJ: the "v x y z [w]" lines, everything else ignored
    Ply,   // PLY, ascii or binary_little_endian: the vertex element's x, y and z
};

// The format a path's extension names (.off, .obj, .ply, case-insensitive); Detect for any
// other extension, none, or "-".
PointFormat format_for_path(const std::string& path);

// Reads a point file, "-" for standard input (read in full, as bytes, so binary PLY works).
// The extension chooses the format (format_for_path); otherwise the content does:
//  - PLY: "ply" on the first line; "format ascii 1.0" or "format binary_little_endian 1.0";
//    x, y, z of the vertex element as float or double (float32/float64), other vertex
//    properties of any scalar type skipped, other elements skipped;
//  - OFF: the first line that is not a comment is "OFF", "COFF", "NOFF", ... (counts may
//    follow on that line), then "nv nf [ne]", then nv vertex lines "x y z [more numbers]";
//  - OBJ: the first such line is a "v x y z" line or another OBJ statement (o, g, mtllib, ...);
//  - qhull/rbox: optional comment on the first line after the dimension, then "dim", "count",
//    and count lines of dim coordinates ("3 rbox 1000 D3" / "1000" / ...);
//  - plain text: one point a line, 2 or 3 coordinates separated by whitespace or commas,
//    '#' starts a comment; or, when the first line holds 6 numbers, every line "x y z nx ny nz"
//    (a point and its normal, as CGAL writes .xyz and .pwn files): the point is read, the
//    normal checked to be numbers and dropped, and a line with another count is an error.
// Float values are widened to double. OFF, OBJ and PLY points are 3-D.
PointSet read_points(const std::string& path);
PointSet parse_points(std::string_view data, const std::string& source,
                      PointFormat format = PointFormat::Detect);

}  // namespace hullscope
