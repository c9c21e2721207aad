// The viewer's query tool, apart from the window: a point or a ray asked of the hull at the
// current step (its live faces' planes, as the stream gave them), answered by the same tests
// as `hullscope query` (hull_queries.hpp), with every plane's part in the answer and the marks
// that draw it. No GL, no ImGui.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "hullscope/hull_queries.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/replay_scene.hpp"

namespace hullscope::ui {

struct QueryInput {
    bool ray = false;            // else a point
    Vec3 point;
    Vec3 origin, direction{0, 0, 1};
};

struct PlaneReading {
    int face = -1;        // the face id of the events
    double value = 0;     // a point: its signed distance to the plane; a ray: the t at which it crosses it
    bool going_in = false;  // a ray: the plane bounds t from below (it enters through it)
};

struct QueryAnswer {
    bool asked = false;       // the hull at this step has faces to ask (a 3-D run past its simplex)
    PointQuery point;         // face: an id of the events
    RayQuery ray;             // enter_face, exit_face: ids of the events
    std::vector<PlaneReading> planes;  // every live face's plane: a point's largest distances first;
                                       // a ray's crossings in order of t
    std::vector<std::string> lines;    // the answer in words, for the panel
    ExtraMarks marks;                  // what the view draws: the point, the ray, its entry and exit
};

// reach: how far a ray that misses is drawn from its origin (the viewer gives the distance past
// the points' bounding sphere).
QueryAnswer answer_query(const Replay::State& state, const QueryInput& input, double tolerance, double reach);

}  // namespace hullscope::ui
