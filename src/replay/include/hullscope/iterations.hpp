// A run's iterations at a glance, from its events alone: where each begins, how many vertices
// the hull had then, and how far its extreme point lay above its face. What the viewer's
// vertex-limit plot and `render --sheet` of a greedy run are made from.
#pragma once

#include <cstddef>
#include <vector>

#include "hullscope/events.hpp"

namespace hullscope {

struct IterationStart {
    std::size_t step = 0;       // the step before its stage event: the hull the iteration starts from
    int vertices = 0;           // that hull's vertices
    double distance = 0;        // its extreme point's distance above its face
    std::size_t extreme_step = 0;  // the step its extreme point event leads to
};

// Every iteration of the run (stage events of kind iteration with an extreme point), in order.
std::vector<IterationStart> iteration_starts(const EventLog& log, std::size_t point_count);

// A greedy run's hulls at 8, 16, 32, ... vertices: the steps just after the stage events of the
// iterations that start from the first hull with at least that many (so that the previous
// iteration's marks are gone), then the last step.
std::vector<std::size_t> doubling_vertex_steps(const EventLog& log, std::size_t point_count);

}  // namespace hullscope
