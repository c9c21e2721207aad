// The one JSON line that `hull`, `demo` and `trace` print about a build, in a fixed key order,
// and the sentence they print when there is no hull.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "hullscope/events.hpp"
#include "hullscope/quickhull.hpp"

namespace hullscope::cli {

inline nlohmann::ordered_json hull_summary(const Hull& hull, std::size_t points, int dimension, double ms) {
    nlohmann::ordered_json line = {{"points", points},
            {"dimension", dimension},
            {"affine_dimension", hull.dimension},
            {"fallback", enum_name(hull.fallback)},
            {"extents", {hull.extents[0], hull.extents[1], hull.extents[2]}},
            {"vertices", hull.vertices.size()},
            {"faces", hull.faces.size()},
            {"edges", hull.edge_count()},
            {"merges", hull.merges},
            {"inverted_repairs", hull.inverted_repairs},
            {"iterations", hull.iterations},
            {"tolerance", hull.tolerance},
            {"ms", ms},
            {"status", hull_status_name(hull.status)}};
    // Only when it happened: the tolerance is then not the one the data gives.
    if (hull.tolerance_raised_from > 0) line["tolerance_raised_from"] = hull.tolerance_raised_from;
    // A greedy build says why it stopped and what it left out: points beyond the hull, and the
    // farthest of them.
    if (hull.stop == HullStop::VertexLimit) {
        line["stop"] = hull_stop_name(hull.stop);
        line["outside_points"] = hull.outside_points;
        line["max_error"] = hull.max_error;
        line["max_error_point"] = hull.max_error_point;
    }
    return line;
}

// "hullscope: <why there is no hull>"
inline std::string no_hull_message(const Hull& hull) {
    return "hullscope: " + (hull.message.empty() ? std::string(hull_status_name(hull.status)) : hull.message);
}

}  // namespace hullscope::cli
