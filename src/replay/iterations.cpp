#include "hullscope/iterations.hpp"

#include <variant>

namespace hullscope {

std::vector<IterationStart> iteration_starts(const EventLog& log, std::size_t point_count) {
    std::vector<IterationStart> out;
    std::vector<PointStatus> status(point_count, PointStatus::Unprocessed);
    int vertices = 0;  // counted from the moves: points becoming vertices and leaving that status
    std::size_t step = 0;
    IterationStart pending;
    bool in_iteration = false;
    for (const Event& e : log.events()) {
        if (const auto* s = std::get_if<StageEvent>(&e)) {
            in_iteration = s->kind == StageKind::Iteration;
            pending = {step, vertices, 0, 0};
        } else if (const auto* m = std::get_if<PointsMovedEvent>(&e)) {
            for (int p : m->points) {
                if (p < 0 || static_cast<std::size_t>(p) >= status.size()) continue;
                auto& was = status[static_cast<std::size_t>(p)];
                vertices += (m->status == PointStatus::Vertex) - (was == PointStatus::Vertex);
                was = m->status;
            }
        } else if (const auto* x = std::get_if<ExtremePointEvent>(&e); x && in_iteration) {
            pending.distance = x->distance;
            pending.extreme_step = step + 1;
            out.push_back(pending);
        }
        ++step;
    }
    return out;
}

std::vector<std::size_t> doubling_vertex_steps(const EventLog& log, std::size_t point_count) {
    std::vector<std::size_t> steps;
    int next = 8;
    for (const IterationStart& it : iteration_starts(log, point_count))
        if (it.vertices >= next) {
            steps.push_back(it.step + 1);
            while (next <= it.vertices) next *= 2;
        }
    if (steps.empty() || steps.back() != log.size()) steps.push_back(log.size());
    return steps;
}

}  // namespace hullscope
