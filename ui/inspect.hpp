// What the inspector shows about a point, a face and the current event: histories gathered
// from the events, and planes, areas and distances measured on the input points in double.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hullscope/replay.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::ui {

// One event that concerned a point or a face, and what it did there.
struct HistoryEntry {
    std::size_t step = 0;  // the step the event leads to
    int iteration = 0;
    std::string what;      // "assigned to face 12", "absorbed by face 3 (coplanar, 2.1e-17)"
};

struct PointReport {
    int point = -1;
    Vec3 position{};
    ReplayPoint now;                    // at the current step
    bool has_face = false;              // assigned or coplanar: the distance below is to `now.face`
    double distance = 0;                // signed, above the face's plane
    double tolerance = 0;
    std::vector<int> faces_assigned;    // every face whose conflict list held it, in order
    std::vector<HistoryEntry> history;  // every event that moved it
};
PointReport inspect_point(const Replay& replay, int point);
// Only what depends on the current step (now, has_face, distance, tolerance): the history is
// the whole run's, so a report kept across steps needs only this.
void update_point_report(const Replay& replay, PointReport& report);

// A face's whole life, from the step that made it to the one that deleted it, whichever the
// current step; what it is now (live, its polygon, plane and conflict list) at the current step.
struct FaceReport {
    int face = -1;
    bool live = false;                  // at the current step
    std::vector<int> polygon;           // now; else when it was last live, or as it will be made
    Vec3 normal{};                      // Newell's normal of that polygon, unit
    double offset = 0;                  // plane: normal . x = offset
    double area = 0;
    std::vector<int> conflict;          // points assigned to it now
    std::size_t coplanar = 0;           // points coplanar with it now
    std::size_t created_step = 0, deleted_step = 0;  // in the whole run; 0: never
    int absorbed_by = -1;               // the face whose merge deleted it, -1: none (it saw an EP)
    std::vector<HistoryEntry> history;  // made, saw EP, merges, repair, deleted: the whole run
    bool made_by(std::size_t step) const { return created_step != 0 && created_step <= step; }
    bool deleted_by(std::size_t step) const { return deleted_step != 0 && deleted_step <= step; }
};
FaceReport inspect_face(const Replay& replay, int face);

// The iteration an event belongs to: 0 for the dimension and the simplex, the last for done.
int iteration_of(const Event& e);
// Brings a report's state now (live, polygon, plane, conflict list) to the replay's step; its
// life, from the whole run, stays.
void update_face_report(const Replay& replay, FaceReport& r);

// What event `e` did to a point or a face, as their histories say it; "" when it did not concern
// them. The breakpoints on points and faces stop where these are not empty. A reassignment also
// gives the face the point went to in *assigned_to.
std::string point_event_text(const Event& e, int point, int* assigned_to = nullptr);
std::string face_event_text(const Event& e, int face);

// The current event's decision with its numbers, one line each: the extreme point's distance,
// each visible face's distance against the tolerance, the merge's measured distance against
// what it was compared with, the inverted face's reference distance and area, ...
std::vector<std::string> decision_lines(const Replay& replay);

// Newell's normal (unit, or zero when degenerate), the plane's offset and the area of a polygon
// of input points.
void polygon_plane(std::span<const Vec3> points, std::span<const int> polygon, Vec3& normal, double& offset,
                   double& area);

}  // namespace hullscope::ui
