// The event stream: the one contract between the QuickHull builder and everything that shows it.
//
// Every event is a plain struct; spans point into the builder's buffers and are valid only during
// the listener call (EventLog copies them). Ids: points are input indices, faces are ids that are
// never reused within one run, so a replay can refer to any face of any step. Polygons list point
// indices counter-clockwise seen from outside the hull.
//
// Applying the events in order to an empty state rebuilds the hull at every step (see
// src/replay). The vocabulary, with its fields, is documented in README.md ("Event stream").
//
// 2-D runs (a 2-D input, or a 3-D input found coplanar) use the same vocabulary with edges in
// place of faces: a "face" is a directed edge [tail, head] of the polygon, counter-clockwise
// seen from the DimensionEvent's normal, so face_vertices has 2 entries a face there and 3 in a
// 3-D run (always face_vertices.size() / faces.size()). A 2-D horizon is its two end vertices:
// each HorizonEdge has tail == head == the vertex, `inside` the visible edge at it and `outside`
// the edge that stays.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope {

// The visitor for std::visit over an Event: one lambda an event type.
template <class... Fs> struct Overloaded : Fs... { using Fs::operator()...; };
template <class... Fs> Overloaded(Fs...) -> Overloaded<Fs...>;

// What the run does about the input's affine dimension.
enum class Fallback : std::uint8_t {
    None,     // a full-dimensional run: 3-D QuickHull, or 2-D QuickHull on a 2-D input
    Polygon,  // 3-D input within tolerance of a plane: the 2-D hull in that plane
    Segment,  // collinear within tolerance: the two end points
    Point,    // coincident within tolerance: one point
};

// The first event of every run: the affine dimension found by the extreme-point search and the
// extents that decided it. The search stops at the first distance not above the tolerance.
struct DimensionEvent {
    int dimension = 3;                   // 0..3
    int input_dimension = 3;             // 3, or 2 for a 2-D input (read with z = 0)
    Fallback fallback = Fallback::None;
    std::span<const int> points;         // the extremes found: farthest pair, off-line, off-plane
    double pair_distance = 0;            // between points[0] and points[1]
    double line_distance = 0;            // of points[2] from their line
    double plane_distance = 0;           // of points[3] from the plane through the first three
    double tolerance = 0;
    // 2-D runs: the coordinate axis dropped (0 x, 1 y, 2 z); the run works on the other two in
    // cyclic order (y,z / z,x / x,y), so counter-clockwise there is seen from +normal.
    int dropped_axis = -1;
    Vec3 normal{};                       // unit normal of the plane (2-D runs), else zero
};

// The simplex chosen from extreme points, and the distances that chose it.
struct InitialSimplexEvent {
    std::span<const int> points;         // 4 input indices (3 in 2-D): pair, off-line, off-plane
    double pair_distance = 0;            // distance between points[0] and points[1]
    double line_distance = 0;            // distance of points[2] from the line 0-1
    double plane_distance = 0;           // distance of points[3] from the plane 0-1-2
    std::span<const int> faces;          // 4 new face ids (3 edges in 2-D)
    std::span<const int> face_vertices;  // 3 point indices a face (2 in 2-D), CCW from outside
    double tolerance = 0;                // the tolerance in force for the whole run
};

// An iteration starts: the face picked (see README, "Which face next") and its farthest point.
struct ExtremePointEvent {
    int iteration = 0;
    int face = -1;
    int point = -1;
    double distance = 0;  // of the point above the face's plane
};

// Faces that see the extreme point (distance > tolerance), in depth-first walk order. They are
// removed from the hull when the following NewFacesEvent is applied.
struct VisibleFacesEvent {
    int iteration = 0;
    std::span<const int> faces;
    std::span<const double> distances;  // the extreme point's distance above each face
};

// One horizon edge: tail -> head as it ran in the visible face `inside`; `outside` is the face
// across it that stays on the hull, because the walk found the extreme point not above it by
// more than the tolerance: outside_distance is that distance (above `outside`'s plane, or its
// line in 2-D), NaN where it was not recorded (traces of format 1).
struct HorizonEdge {
    int tail = -1, head = -1;
    int inside = -1, outside = -1;
    double outside_distance = std::numeric_limits<double>::quiet_NaN();
};

// The horizon as one closed loop, counter-clockwise seen from the extreme point.
struct HorizonEvent {
    int iteration = 0;
    std::span<const HorizonEdge> edges;
};

// The cone: new face i is the triangle (edges[i].tail, edges[i].head, apex) of the horizon.
// The visible faces are deleted; removed_vertices were hull vertices inside the visible region.
struct NewFacesEvent {
    int iteration = 0;
    int apex = -1;
    std::span<const int> faces;
    std::span<const int> face_vertices;     // 3 point indices a face
    std::span<const int> deleted_faces;     // the visible faces
    std::span<const int> removed_vertices;  // no longer on the hull
};

enum class MergeReason : std::uint8_t {
    Coplanar,   // the smaller face's centroid and corners lie within tolerance of the larger's plane
    Concave,    // a centroid, or a corner of a pair coplanar by centroids, lies above the other's
                // plane by more than the tolerance: the edge is concave
    Inverted,   // repair of a face whose normal points inward or whose area vanished
};

// `face` absorbs `absorbed` by deleting the edges they share. A vertex left with only two faces
// around it is then removed: from the neighbouring polygon, or, when that neighbour is a
// triangle, by absorbing the triangle too (`also_absorbed`). To apply: delete the absorbed
// faces, set the survivor's polygon, and drop removed_vertices from every polygon. The absorbed
// faces' coplanar points become the survivor's; their outside points are sorted again with the
// iteration's orphans (a points_reassigned, points_coplanar or points_discarded event).
struct MergeEvent {
    int iteration = 0;
    int face = -1;
    int absorbed = -1;
    MergeReason reason = MergeReason::Coplanar;
    double distance = 0;   // the measured distance to the plane: the centroid's, or the corner's (see MergeReason)
    double tolerance = 0;  // what it was compared against
    std::span<const int> also_absorbed;
    std::span<const int> polygon;
    std::span<const int> removed_vertices;
};

// A new face found inverted (the interior reference point is not behind it) or degenerate
// (area below tolerance). It is repaired by the MergeEvent (reason Inverted) that follows.
struct InvertedFaceEvent {
    int iteration = 0;
    int face = -1;
    double reference_distance = 0;  // signed distance of the interior reference point
    double area = 0;
    int neighbor = -1;              // the face it will be merged with
};

// Outside points moved to the conflict list of a face (after the simplex, or orphaned by the
// deletion or merging of their face, or coplanar points now above a new face beside their
// face). points[i] goes to faces[i].
struct PointsReassignedEvent {
    int iteration = 0;
    std::span<const int> points;
    std::span<const int> faces;
};

// Points below every candidate face by more than the tolerance: inside the hull, never looked
// at again.
struct PointsDiscardedEvent {
    int iteration = 0;
    std::span<const int> points;
};

// Points within the tolerance of the plane of faces[i] (and above no face): on the hull's
// surface as far as the tolerance can tell, so not vertices. They are looked at again when
// their face is deleted or refitted, since merges move planes, and against new faces made
// beside their face at a small sine (then a points_reassigned event moves them).
struct PointsCoplanarEvent {
    int iteration = 0;
    std::span<const int> points;
    std::span<const int> faces;
};

struct DoneEvent {
    int iterations = 0;
    int vertices = 0;
    int faces = 0;
    int edges = 0;
    int merges = 0;
    int inverted_repairs = 0;
    double tolerance = 0;
};

using Event = std::variant<DimensionEvent, InitialSimplexEvent, ExtremePointEvent, VisibleFacesEvent, HorizonEvent,
                           NewFacesEvent, MergeEvent, InvertedFaceEvent, PointsReassignedEvent,
                           PointsDiscardedEvent, PointsCoplanarEvent, DoneEvent>;

// The `type` name of an event as written in JSON ("initial_simplex", "merge", ...).
std::string_view event_type_name(const Event& event);
// Every type name, in the order of Event's alternatives (event_type_names()[e.index()]).
std::span<const std::string_view> event_type_names();
// One sentence on an event, with its numbers ("face 12 absorbs 9 (coplanar): distance 3e-17
// vs tolerance 6.7e-16"), for captions and event lists.
std::string describe_event(const Event& event);
std::string_view merge_reason_name(MergeReason reason);
std::string_view fallback_name(Fallback fallback);

class HullListener {
public:
    virtual ~HullListener() = default;
    virtual void on_event(const Event& event) = 0;
};

// A listener that keeps every event. Events are stored in fixed-size blocks and their spans
// deep-copied into a chunked arena, so nothing ever moves: recording a million events never
// copies the ones already kept, and the spans stay valid for the log's lifetime.
class EventLog final : public HullListener {
public:
    static constexpr std::size_t kBlockShift = 12;
    static constexpr std::size_t kBlockSize = std::size_t(1) << kBlockShift;

    // A random-access view of the recorded events (range-for, [], front, back).
    class Events {
    public:
        struct iterator {  // holds the log, so it outlives the Events view it came from
            const EventLog* log;
            std::size_t index;
            const Event& operator*() const {
                return log->blocks_[index >> kBlockShift][index & (kBlockSize - 1)];
            }
            iterator& operator++() { ++index; return *this; }
            bool operator==(const iterator& o) const { return index == o.index; }
        };
        explicit Events(const EventLog& log) : log_(&log) {}
        std::size_t size() const { return log_->count_; }
        bool empty() const { return log_->count_ == 0; }
        const Event& operator[](std::size_t i) const {
            return log_->blocks_[i >> kBlockShift][i & (kBlockSize - 1)];
        }
        const Event& front() const { return (*this)[0]; }
        const Event& back() const { return (*this)[size() - 1]; }
        iterator begin() const { return {log_, 0}; }
        iterator end() const { return {log_, size()}; }
    private:
        const EventLog* log_;
    };

    EventLog();
    ~EventLog() override;
    EventLog(const EventLog&) = delete;
    EventLog& operator=(const EventLog&) = delete;
    EventLog(EventLog&&) noexcept;  // a moved-from log may only be destroyed or assigned to
    EventLog& operator=(EventLog&&) noexcept;

    void on_event(const Event& event) override;
    Events events() const { return Events(*this); }
    std::size_t size() const { return count_; }
    void clear();

private:
    template <class T> std::span<const T> keep(std::span<const T> data);
    struct Arena;
    std::vector<std::vector<Event>> blocks_;  // each reserved to kBlockSize, never regrown
    std::size_t count_ = 0;
    std::unique_ptr<Arena> arena_;
};

}  // namespace hullscope
