// The points a command builds, and how: the one rule for point files and traces alike.
#pragma once

#include <utility>
#include <variant>
#include <vector>

#include "hullscope/quickhull.hpp"
#include "hullscope/trace_io.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::cli {

struct BuildInput {
    std::vector<Vec3> points;
    int dimension = 3;  // of the input: 2 or 3
    HullOptions options;
};

// A point file's points with the tolerance derived from them unless `eps` > 0 gives one; a
// trace's input with its recorded options, `eps` > 0 overriding its tolerance.
inline BuildInput build_input(RunInput input, double eps) {
    BuildInput b;
    if (auto* trace = std::get_if<Trace>(&input)) {
        b.points = std::move(trace->points);
        b.dimension = trace->input_dimension;
        b.options = trace->options;
    } else {
        PointSet& set = std::get<PointSet>(input);
        b.points = std::move(set.points);
        b.dimension = set.dimension;
    }
    if (eps > 0) b.options.tolerance = eps;
    b.options.input_dimension = b.dimension;
    return b;
}

}  // namespace hullscope::cli
