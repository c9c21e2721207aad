// The viewer's edit mode, apart from the window: the points of the run shown, held in an
// EditableHull (editable_hull.hpp) whose narration is kept in one EventLog, so that every edit
// (add, remove, move, merge) is a new stretch of steps at the end of the timeline; the replay
// of that log is what the view draws, and stepping back over a stretch shows the hull before
// the edit without building anything again. Also what is drawn for a moment and not kept: the
// hull while a point is dragged (one plain build a frame, no narration), and the pieces of a
// split or a Voronoi fracture, each its own hull, drawn apart. No GL, no ImGui.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hullscope/editable_hull.hpp"
#include "hullscope/replay.hpp"

namespace hullscope::ui {

// One piece of a split or a fracture: its points, and its hull's counts.
struct HullPiece {
    std::vector<Vec3> points;  // the point set (editable_hull.hpp's split_points, fracture_points)
    Hull hull;                 // theirs, built once
    Vec3 centre;               // the mean of its hull's vertices
    HullStatus status = HullStatus::Ok;
    std::size_t vertices = 0, faces = 0;
    double volume = 0, area = 0;
};

class HullEditor {
public:
    // Edits `points` (a 3-D run's input) with the run's options (the tolerance kept for every
    // edit); the timeline starts as the EditableHull's narration of their first build.
    HullEditor(std::span<const Vec3> points, const HullOptions& options);
    ~HullEditor();
    HullEditor(const HullEditor&) = delete;
    HullEditor& operator=(const HullEditor&) = delete;

    // The edits: each one stretch of steps at the end of the log. Ids as EditableHull's.
    int add(Vec3 p);
    bool remove(int id);
    int move(int id, Vec3 p);
    std::vector<int> merge(std::span<const Vec3> points);

    // The timeline now: the input points and the log of the build and every edit, as a Replay
    // (the log copied, O(events)).
    std::unique_ptr<Replay> replay() const;
    std::size_t event_count() const { return log_.size(); }
    int edits() const { return edits_; }
    const EditableHull& hull() const { return *hull_; }
    std::vector<int> ids() const { return hull_->ids(); }  // the points now (for saving them)

    // The hull with point `id` at `p` instead, as a replay of two steps (its faces, then its
    // points' statuses), point ids as the timeline's; built without narration, for the frames
    // of a drag. Nothing is kept.
    std::unique_ptr<Replay> moved_preview(int id, Vec3 p) const;

    // The pieces of a cut by the plane n·x = d (two, either possibly empty) or of a Voronoi
    // fracture into `count` cells from `seed`, each built as its own hull.
    std::vector<HullPiece> split(Vec3 normal, double d) const;
    std::vector<HullPiece> fracture(int count, std::uint64_t seed) const;

private:
    std::vector<HullPiece> pieces(std::vector<std::vector<Vec3>> sets) const;
    std::vector<Vec3> input_;
    HullOptions options_;
    EventLog log_;
    std::unique_ptr<EditableHull> hull_;
    int edits_ = 0;
};

// The pieces drawn apart: each moved away from the middle of their centres by `spread` times
// its centre's distance from it, as one replay standing at its last step (each piece's faces
// made at steps of their own, so that each piece has its own colour on the ramp). face_piece,
// when given, is filled with each face id's piece.
std::unique_ptr<Replay> pieces_replay(std::span<const HullPiece> pieces, double spread, double tolerance,
                                      std::vector<int>* face_piece = nullptr);

// Ctrl+Z and Ctrl+Y in edit mode. An edit's steps begin with its stage event (of kind Step),
// and the step before that event is where the hull stood before the edit. step_before_edit:
// the latest such step before `step`; step_after_edit: the first after it, or the last step
// (the end of the edit `step` is in, or of the next). Nothing when there is none.
std::optional<std::size_t> step_before_edit(const Replay& replay, std::size_t step);
std::optional<std::size_t> step_after_edit(const Replay& replay, std::size_t step);

// The point where a ray (origin o, unit direction u) meets the plane through `on` with normal
// `n`; nothing when the ray runs along it or the plane is behind.
bool ray_plane(Vec3 o, Vec3 u, Vec3 on, Vec3 n, Vec3* at);

}  // namespace hullscope::ui
