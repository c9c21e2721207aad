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

// Reads a point file, "-" for standard input. Formats (chosen by content):
//  - qhull/rbox: optional comment on the first line after the dimension, then "dim", "count",
//    and count lines of dim coordinates ("3 rbox 1000 D3" / "1000" / ...);
//  - plain text: one point a line, 2 or 3 coordinates separated by whitespace or commas,
//    '#' starts a comment.
PointSet read_points(const std::string& path);
PointSet parse_points(std::string_view text, const std::string& source);

}  // namespace hullscope
