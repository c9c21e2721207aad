// Invariant checks on the hull, callable between any two iterations of QuickHull3D.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hullscope/quickhull.hpp"

namespace hullscope {

struct ValidationIssue {
    std::string invariant;  // short name, one of kInvariantNames (or "more": issues not listed)
    std::string detail;     // one sentence with the ids and numbers
    // What the sentence names, for a viewer to show it (-1 / NaN where the invariant has none,
    // as for the topology's): the face (its id in the events for IncrementalValidator and so
    // check_build, else its index in Hull::faces), the point (input index), and the distance
    // measured against the limit it broke, in the input's units.
    int face = -1;
    int point = -1;
    double distance = std::numeric_limits<double>::quiet_NaN();
    double limit = std::numeric_limits<double>::quiet_NaN();
};

// Every invariant an issue can name: the mesh's topology (twin, next, face_loop, euler), its
// geometry (convex, flat, outside: a point above a face, conflict: a conflict-list point not
// above its face), a lower-dimensional hull's make-up (shape) and a build that stopped (status).
inline constexpr std::array<std::string_view, 10> kInvariantNames = {
    "twin", "next", "face_loop", "euler", "convex", "flat", "outside", "conflict", "shape", "status"};

struct ValidationReport {
    std::vector<ValidationIssue> issues;
    double max_outside = 0;     // largest distance of a processed point above a live face
    double max_concavity = 0;   // largest distance of a neighbour's vertex above a face's plane
    double max_unflatness = 0;  // largest distance of a face's vertex off its own plane
    bool ok() const { return issues.empty(); }
};

struct ValidationLimits {
    // Distances are judged against tolerance * factor: merged polygons are fitted planes, so
    // their vertices sit up to a few tolerances off them.
    double factor = 4.0;
    int max_issues = 20;
};

// Checks the builder's current state: twin/next/prev/face consistency, every face a closed loop
// of at least three edges, Euler's V - E + F = 2, convexity of every edge, flatness of every
// face, every processed point (not in a conflict list) on or behind every face, and every
// conflict-list point above its face.
ValidationReport validate(const QuickHull3D& builder, const ValidationLimits& limits = {});

// The checks of validate(builder), run after every iteration in O(n + F) rather than the full
// check's O(n * F). A face is changed when its slot holds a new id or plane, or a different
// loop of vertices, since the last check. Changed faces get the topology checks
// (loop, next/prev, twins both ways) and are tested against every processed point and across
// each of their edges for convexity; points processed since the last check are tested against
// every face; Euler's formula is kept from per-face counts. What --check uses.
class IncrementalValidator {
public:
    explicit IncrementalValidator(const QuickHull3D& builder, ValidationLimits limits = {});
    ValidationReport check();

private:
    struct Seen {
        int id = -1;
        Plane plane;
        std::vector<int> loop;  // the vertices as last checked
    };
    const QuickHull3D& builder_;
    ValidationLimits limits_;
    std::vector<Seen> seen_;            // per face slot
    std::vector<char> pending_before_;  // per point: in a conflict list at the last check
    std::vector<int> corners_;          // per point: how many face corners it is
    long faces_ = 0, half_edges_ = 0, vertices_ = 0;
};

// The same geometric checks on a finished hull against all of its input points. A hull of lower
// dimension is checked as what it is: a flat polygon (two faces back to back, every point in
// their plane's slab and inside every edge's line within the limit), a segment or a point
// (every point within the limit of it).
ValidationReport validate(const Hull& hull, std::span<const Vec3> points,
                          const ValidationLimits& limits = {});

// A build checked step by step: the validator after the initial simplex and after every
// iteration (incrementally, so it stays usable on large inputs; by induction the last check
// covers every point against every face), and a lower-dimensional hull, which has no
// iterations to check, against all points as it came out. What `hull --check` and the viewer's
// `invalid` breakpoint use.
struct StepwiseCheck {
    int broken_iteration = -1;  // the first iteration found broken (0: the simplex); -1: none
    int checked = -1;           // the last iteration checked and found whole (-1: none)
    std::vector<ValidationIssue> issues;  // what broke (invariant "status": the build failed)
    bool cancelled = false;     // on_step asked to stop
    bool ok() const { return broken_iteration < 0 && !cancelled; }
};

// `on_step(iteration)` runs after each check that passed; returning false stops the check
// (cancelled). No points at all is nothing to check, not a failure.
StepwiseCheck check_build(std::span<const Vec3> points, const HullOptions& options,
                          const std::function<bool(int iteration)>& on_step = {},
                          const ValidationLimits& limits = {});

}  // namespace hullscope
