// What the viewer writes out of the run it shows: the run as a trace, its points (all of them, a
// face's outside set, those near a face's plane) as a point file, the hull at the current step
// as a mesh. The model of the File menu's and the inspector's Save entries; no window.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hullscope/quickhull.hpp"
#include "hullscope/replay.hpp"

namespace hullscope::ui {

enum class PointChoice {
    All,      // every input point
    Outside,  // the points outside the face now: its conflict list (or, a greedy run finished, those
              // left outside above it)
    Near,     // the points within k tolerances of the face's plane, either side
};

// Face `face` at the current step: live, its polygon now; else the last version set by now (a
// deleted face as it was), or its first (a face not made yet); nothing for an id the run never
// made. The polygon's span lasts until the replay moves.
std::optional<ReplayFace> face_at_step(const Replay& replay, int face);

// The ids of the points chosen at the replay's current step, ascending. `face` and `k` serve
// Outside and Near (a face not live now has no outside set; Near uses its last plane).
std::vector<int> chosen_points(const Replay& replay, PointChoice choice, int face = -1, double k = 1);

// The hull at the current step as a Hull: the live faces with their planes, their vertices
// (ascending input ids) and positions; no faces at step 0. For write_hull_file.
Hull hull_at_step(const Replay& replay);

// The writers; each writes whole or not at all and throws WriteError (output_file.hpp) with the
// system's reason, or std::runtime_error for an extension it cannot write.
// The points of `ids` in the format the extension names (.off, .obj, .ply; else the qhull
// format), each with its id in the run as a "# id N" comment (a PLY property), so that a point
// saved from a large run can be found in it again.
void save_points(const std::string& path, const Replay& replay, std::span<const int> ids, int input_dimension);
// The run's input, options and events as a trace (trace_io.hpp); `options` as the run was made.
void save_trace(const std::string& path, const Replay& replay, const HullOptions& options);
// hull_at_step() as .off, .obj, .json (or .hull, the compact hull) by the extension.
void save_hull(const std::string& path, const Replay& replay);

}  // namespace hullscope::ui
