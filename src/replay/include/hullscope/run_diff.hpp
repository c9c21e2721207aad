// Two runs compared event by event: the first step where they part, what differs there, and
// how their final hulls differ. The runs may come from one program with two settings (another
// tolerance, another point order, scaled or moved points) or from two programs speaking the
// stream (yours and hullscope's), so nothing is compared by id or by number alone:
//
//  - points are compared through a map from B's ids to A's (identity, a permutation undone, or
//    equal positions: map_points_by_position);
//  - faces are compared through a map from B's face ids to A's, made as faces are created: a
//    face of B is A's face with the same polygon (the same points in the same cyclic order);
//  - a decision is compared by what it picks (the extreme point and its face, the set of
//    visible faces, the horizon's edges, the faces a merge joins and why), never by the
//    distances it measured, which another tolerance, scale or offset changes legitimately;
//    sets are compared as sets, since two programs may walk them in other orders;
//  - runs of two programs: event types only one run uses are left out of the comparison (and
//    named), so a stream without decisions, or without points_moved, is still compared by what
//    it does say. Runs of one program are compared on every type: a merge in one run only is
//    a difference there.
//
//   RunDiff d = diff_runs({a_points, a_log}, {b_points, b_log}, options);
//   if (d.divergence) print(d.divergence->step_a, d.divergence->detail);
//   for (const HullVertexDifference& v : d.only_in_a) ...
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

struct DiffRun {
    std::span<const Vec3> points;
    const EventLog* log = nullptr;
};

struct DiffOptions {
    // B's point id -> A's (-1: no counterpart); empty means the same ids.
    std::vector<int> b_to_a;
    // How B's coordinates were made from A's: p_B = scale * p_A + offset (scale > 0), so that
    // B's planes are brought into A's frame before A's points are measured against them.
    double scale = 1;
    Vec3 offset{};
    // Vertices of one hull only that lie within factor times the larger tolerance of the other
    // hull's planes are marked within_tolerance: the two merged differently there.
    double factor = 4;
    // Both runs come from one program (hullscope's builds and traces): compare every type.
    bool same_program = true;
    // Fill RunDiff::b_step_at, so that a viewer can step both runs together.
    bool align = false;
};

// The first pair of compared events that differ, or where one run ends before the other.
struct Divergence {
    std::size_t step_a = 0, step_b = 0;  // the step each event leads to (event index + 1);
                                         // a run that ended: its last step
    int stage_a = 0, stage_b = 0;        // the iteration (or stage number) under way in each
    std::string stage_name_a, stage_name_b;  // its name: "setup", "iteration 12", ...
    std::string type_a, type_b;          // event types ("" where a run ended)
    std::string what;                    // what differs: "extreme_point", "visible_faces",
                                         // "horizon", "merge", "faces_created", ..., "event"
                                         // (two types), "end" (one run ended first)
    std::string detail;                  // one sentence, in A's ids
    // What differs, in each run's own ids, for a viewer to mark: the points and faces of A's
    // event that B's lacks, and of B's that A's lacks (of two types: all of each event's).
    std::vector<int> points_a, faces_a, points_b, faces_b;
};

// A vertex of one final hull whose position is no vertex of the other.
struct HullVertexDifference {
    int point = -1;        // in its own run's ids
    int point_a = -1;      // the same point in A's ids (-1: B's point has none)
    double distance = 0;   // to the other hull, signed, in A's units: > 0 outside it (the
                           // Euclidean distance to its surface), <= 0 inside (minus the
                           // distance to its nearest face's plane)
    bool within_tolerance = false;
};

struct RunDiff {
    std::optional<Divergence> divergence;
    std::size_t events_a = 0, events_b = 0;
    std::size_t compared = 0;               // event pairs found equal before the divergence
    std::vector<std::string> only_types_a;  // runs of two programs: the types one run uses and
    std::vector<std::string> only_types_b;  // the other never does, left out
    std::size_t unmapped_points = 0;        // B's points without a counterpart in A
    // The final hulls (the state after each run's last event).
    std::size_t vertices_a = 0, vertices_b = 0;
    std::vector<HullVertexDifference> only_in_a, only_in_b;
    double limit = 0;  // what within_tolerance was judged against, in A's units
    // With DiffOptions::align: for each step of A (0 .. events_a), the step of B that goes with
    // it: the step of the event paired with A's last compared event; past the divergence, both
    // go on one step at a time (B's clamped at its last).
    std::vector<std::size_t> b_step_at;

    bool same_hull() const { return only_in_a.empty() && only_in_b.empty(); }
    bool agree() const { return !divergence && same_hull(); }
};

RunDiff diff_runs(const DiffRun& a, const DiffRun& b, const DiffOptions& options = {});

// B's ids -> A's by equal coordinates (bit for bit); of duplicates, the copies are paired in
// order of their ids. Points of B with no equal point left in A map to -1.
std::vector<int> map_points_by_position(std::span<const Vec3> a, std::span<const Vec3> b);

}  // namespace hullscope
