// `hullscope check`: whether an event stream makes sense as a hull, step by step. Written for
// streams from any program (the user's own QuickHull): the stream is applied as the replay
// applies it (apply_mutations) and judged
//   at every event: does it contradict the state (a face made twice, deleted or changed while not
//     live, a point assigned to a face that is not live, a merge of faces that are not live, a
//     horizon that is not one closed loop between live faces);
//   at the end of every stage (before the next stage event, and at done): is the hull whole and
//     sound: every live face a polygon whose edges each meet exactly one reverse edge (a 2-D
//     run's edges one closed loop), V - E + F = 2, every vertex within the limit of its face's
//     plane (flat), no vertex of a neighbour above a face's plane by more than the limit
//     (convex), no point the stream has processed (interior, coplanar, vertex) above a face by
//     more than the limit (outside);
//   at the end: did the run finish (a done event), else which input points are still outside
//     its last hull.
// Each stage is judged incrementally (changed faces against every processed point, points
// processed in the stage against every face), so a run costs about what `hull --check` does.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

struct StreamFinding {
    std::size_t step = 0;  // the step at which it was found (the event's index + 1; for a stage's
                           // checks, the stage's last step: the step before the next stage event)
    int stage = 0;         // the stage's number (an iteration's)
    std::string what;      // "convex", "outside", "flat", "twin", "euler", "contradiction", "unfinished",
                           // "incomplete"
    std::string detail;    // one sentence with the ids and the numbers
    int face = -1, point = -1;
    bool has_distance = false;  // a measured distance against a limit (flat, convex, outside)
    double distance = 0, limit = 0;
};

struct StreamCheckReport {
    std::optional<StreamFinding> finding;  // the first; nothing when the stream held up
    std::size_t steps = 0;                 // events judged
    std::size_t stages = 0;                // stages judged whole
    bool finished = false;                 // the stream has its done event
    std::size_t still_outside = 0;         // incomplete: input points above the last hull
    bool ok() const { return !finding; }
};

struct StreamCheckOptions {
    // Distances are judged against tolerance * factor, as the validator judges (merged faces
    // are fitted planes, their vertices a few tolerances off them).
    double factor = 4.0;
    // The tolerance until a dimension (or done) event gives one: a stream's header's.
    double tolerance = 0;
};

// Judges a stream of events over `points` (the input; points the stream adds are taken from its
// points_added events).
StreamCheckReport check_stream(std::span<const Vec3> points, const EventLog& log, const StreamCheckOptions& options = {});

}  // namespace hullscope
