// What the inspector shows about a point, a face and the current event: histories gathered
// from the events, and the builder's own planes and distances as the stream carries them, each
// distance also in tolerances. `digits` is the significant digits numbers are written with: 3
// to read, 17 (kFullPrecision) to copy, which gives every double back exactly.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hullscope/replay.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::ui {

inline constexpr int kFullPrecision = 17;

// "2.86e+03 (10 tolerances)": a distance, and how many tolerances it is when there is one.
std::string distance_text(double distance, double tolerance, int digits = 3);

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
    double distance = 0;                // signed, above the face's plane (the builder's)
    double tolerance = 0;
    std::vector<int> faces_assigned;    // every face whose conflict list held it, in order
    std::vector<HistoryEntry> history;  // every event that moved it
};
PointReport inspect_point(const Replay& replay, int point, int digits = 3);
// Only what depends on the current step (now, has_face, distance, tolerance): the history is
// the whole run's, so a report kept across steps needs only this.
void update_point_report(const Replay& replay, PointReport& report);

// A face's whole life, from the step that made it to the one that deleted it, whichever the
// current step; what it is now (live, its polygon, plane and conflict list) at the current step.
struct FaceReport {
    int face = -1;
    bool live = false;                  // at the current step
    std::vector<int> polygon;           // now; else when it was last live, or as it will be made
    Plane plane;                        // that polygon's, as the builder gave it: normal . x = offset
    double area = 0;                    // of the polygon (its length in 2-D)
    std::vector<int> conflict;          // points assigned to it now
    std::size_t coplanar = 0;           // points coplanar with it now
    std::size_t created_step = 0, deleted_step = 0;  // in the whole run; 0: never
    int absorbed_by = -1;               // the face whose merge deleted it, -1: none (it saw an EP)
    std::vector<HistoryEntry> history;  // made, saw EP, merges, repair, deleted: the whole run
    bool made_by(std::size_t step) const { return created_step != 0 && created_step <= step; }
    bool deleted_by(std::size_t step) const { return deleted_step != 0 && deleted_step <= step; }
};
FaceReport inspect_face(const Replay& replay, int face, int digits = 3);

// The stage each event belongs to (its number: 0 for the setup, an iteration's number), for all
// of a run's events at once.
std::vector<int> stage_numbers(const Replay& replay);
// Brings a report's state now (live, polygon, plane, conflict list) to the replay's step; its
// life, from the whole run, stays.
void update_face_report(const Replay& replay, FaceReport& r);

// What event `e` did to a point or a face, as their histories say it; "" when it did not concern
// them. The breakpoints on points and faces stop where these are not empty. A reassignment also
// gives the face the point went to in *assigned_to.
std::string point_event_text(const Event& e, int point, double tolerance, int* assigned_to = nullptr, int digits = 3,
                             int dimension = 3);
std::string face_event_text(const Event& e, int face, double tolerance, int dimension = 3, int digits = 3);

// The current event's decision with its numbers, one line each: the extreme point's distance,
// each visible face's distance against the tolerance, the merge's measured distance against
// what it was compared with, the inverted face's reference distance and area, ...
std::vector<std::string> decision_lines(const Replay& replay, int digits = 3);

// A polygon's area (Newell's vector about its centroid, halved); an edge's length.
double polygon_area(std::span<const Vec3> points, std::span<const int> polygon);

}  // namespace hullscope::ui
