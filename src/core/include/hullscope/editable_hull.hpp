// A hull that keeps its points and is edited in place: points added, removed and moved, other
// point sets merged in, the hull split by a plane. After every edit the hull is what a fresh
// QuickHull3D build of the current points gives with the same tolerance: the same vertex set,
// the same merged faces within the tolerance.
//
//   EditableHull h(points);           // an ordinary build; ids are the input indices
//   int id = h.add({2, 0, 0});         // the next free id
//   h.remove(7);                       // ids are never reused
//   Hull now = h.hull();               // Hull::vertices are ids
//
// How each edit is done:
//   add     deep inside (within a ball about the hull's middle that every plane keeps out):
//           bookkeeping only, in constant time. Else a walk over the faces, uphill
//           in the point's distance, looks for a face it is outside; when the walk stops below
//           the tolerance, every face is tested. Inside, or within the tolerance of the hull:
//           bookkeeping only (it joins the coplanar list of the face it is nearest, or is
//           interior). Outside: it goes into the conflict list of that face and the builder's
//           own iteration runs with it as the extreme point (visible faces, horizon, cone,
//           inverted-face repair, merges, the orphaned points sorted again), on the builder's
//           state kept from the last build: nothing of QuickHull is written here.
//   remove  a point that is not a vertex: bookkeeping only (it leaves its coplanar list). A
//           vertex: only its hole is closed, the reverse of an iteration. Its faces are deleted
//           and replaced by the faces of the hull of their boundary's corners that the vertex
//           sees; the points under the deleted faces (found in a grid of the points, interior
//           ones included) are sorted onto the new faces, and the builder's iterations take up
//           those outside. Where that cannot be done exactly (the faces around the vertex are
//           not a disc, a corner of their boundary is not extreme, the vertex lies within the
//           tolerance of a new plane, or the interior reference point would be left outside)
//           the hull is rebuilt from the remaining points.
//   move    a removal and an add in one edit; the moved point takes the next free id.
//   merge   every point added at once, then QuickHull iterations until none is outside.
//   split   (split_points) the points on each side of a plane plus the hull's section by the
//           plane: each set's hull is one convex piece.
// A hull of fewer than three dimensions (flat, collinear, coincident or empty input) has no
// mesh to edit: every edit rebuilds it until it is 3-D.
//
// The tolerance is fixed when the hull is made (HullOptions::tolerance, or the one derived from
// the first points that build) and kept for every edit, so that a point added far away does
// not change what "within the tolerance" means for the points already sorted.
//
// Narration: with a listener, the first build is told as QuickHull3D tells it (without its
// `done`); then every edit is one stage of kind Step labelled with the edit ("add point 40",
// "remove point 7", "move point 3 to 41", "merge 100 points"), its points_added and
// points_removed, and the builder's own events of what it did (the sort of the new point, the
// extreme point, visible faces, horizon, cone and merges; a removed vertex's faces deleted and
// the faces that close its hole created, then any iterations that uncovered; a rebuild's faces
// all deleted and its whole build). A merge's later iterations keep their own iteration stages. finish_narration()
// tells the end (a finish stage and `done`). Point ids in events are the hull's ids and face
// ids are never reused across rebuilds, so the stream replays and passes the stream checker.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

// What the last edit cost the hull.
enum class EditWork : std::uint8_t {
    None,         // no edit yet, or one refused (an unknown id)
    Bookkeeping,  // the point was inside or within the tolerance, or not a vertex
    Incremental,  // on the kept state: an add's QuickHull iterations, a removed vertex's hole closed
    Rebuild,      // a full build of the current points
};
const char* edit_work_name(EditWork work);  // "none", "bookkeeping", "incremental", "rebuild"

class EditableHull {
public:
    // Builds the hull of points (ids 0..n-1). options.max_vertices is ignored (a greedy hull is
    // not edited). listener, when given, hears every event until the hull is destroyed.
    explicit EditableHull(std::span<const Vec3> points, const HullOptions& options = {},
                          HullListener* listener = nullptr);
    ~EditableHull();
    EditableHull(const EditableHull&) = delete;
    EditableHull& operator=(const EditableHull&) = delete;

    // Adds a point; returns its id (the next free one).
    int add(Vec3 p);
    // Removes the point with this id; false (and nothing done or told) when there is none.
    bool remove(int id);
    // Moves the point: removes it and adds p in one edit. Returns the new id, -1 when there is
    // no point `id`.
    int move(int id, Vec3 p);
    // Adds every point (one edit); returns their ids.
    std::vector<int> merge(std::span<const Vec3> points);

    // The two point sets whose hulls are the pieces of the hull cut by the plane n·x = d:
    // [0] the current points with n·x <= d, [1] those with n·x >= d, each with the points
    // where the hull's edges cross the plane (a point on the plane goes to both). An empty set:
    // the plane misses the hull on that side.
    std::array<std::vector<Vec3>, 2> split_points(Vec3 normal, double d) const;
    // The Voronoi fracture: `count` seed points drawn inside the hull from `seed` (the same
    // seed, the same seeds), and for each the point set whose hull is its cell: the hull clipped
    // by the bisector planes to every other seed.
    std::vector<std::vector<Vec3>> fracture_points(int count, std::uint64_t seed) const;

    // The hull now; Hull::vertices are point ids.
    Hull hull() const;
    // Its vertex and face counts, without writing the hull out (constant time on a 3-D hull).
    std::size_t vertex_count() const;
    std::size_t face_count() const;
    bool contains(int id) const;  // a point with this id is in the hull's set now
    int id_count() const;         // ids handed out so far (the next free id)
    int point_count() const;      // points in the set now
    Vec3 position(int id) const;  // of a point that has this id (removed ones too)
    std::vector<int> ids() const;           // the current points' ids, ascending
    std::vector<Vec3> points() const;       // their positions, in the same order
    double tolerance() const;
    HullStatus status() const;
    EditWork last_work() const;  // what the last edit cost

    // The builder's bookkeeping checked: every point of the set that is no vertex is in at most
    // one face's list, and no removed point or vertex is in any. "" when it holds, else what
    // breaks it first. For tests and debugging: it looks at every list.
    std::string check_bookkeeping() const;

    // Tells the end of the run (a finish stage and `done` with the hull's counts); nothing
    // without a listener. Edits may follow, though a stream ends at its `done`.
    void finish_narration();

private:
    class Relay;
    // The stage that opens an edit; its label is made only for a listener (an edit takes a
    // few microseconds, and a string costs some of them).
    template <class Label> void begin_step(Label&& label) {
        ++steps_;
        work_ = EditWork::Bookkeeping;  // until the edit does more
        if (listener_) tell_step(label());
    }
    void tell_step(const std::string& label);
    void told_added(std::span<const int> ids, std::span<const Vec3> at);
    void told_removed(int id);
    bool take_out(int id);  // false: the caller rebuilds
    bool close_hole(int builder_index);
    void take_in(std::span<const int> builder_indices, bool one_iteration);
    bool incremental() const;
    void rebuild();

    HullOptions options_;
    QuickHull3D builder_;
    QuickHull3D lid_builder_;  // the small hulls that close a removed vertex's hole
    std::unique_ptr<Relay> relay_;
    HullListener* listener_ = nullptr;
    std::vector<Vec3> positions_;  // by id
    std::vector<int> slot_;        // by id: index in builder_points_, -1 once removed
    std::vector<Vec3> builder_points_;  // what the builder runs on (removed points stay until a rebuild)
    std::vector<int> builder_ids_;      // by builder index: the id (ascending)
    int live_ = 0;
    int steps_ = 0;
    EditWork work_ = EditWork::None;
};

}  // namespace hullscope
