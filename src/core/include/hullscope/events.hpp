// The event stream: the one contract between a hull builder and everything that shows it.
//
// A stream is a sequence of events in three layers:
//   structure  where the run's steps begin (stage), the run's own facts (dimension), its end
//              (done);
//   mutation   what changes: faces created, changed and deleted (each polygon with the plane its
//              builder uses), points moved between statuses, points added and removed. Applying
//              the mutations in order to an empty state rebuilds the hull at every event, and
//              nothing else is needed for it;
//   decision   why: the simplex search, the extreme point, the visibility test of each face, the
//              horizon, the merge tests, the inverted-face tests, with their numbers. A consumer
//              may ignore them.
// Any hull code may speak it: the JSON-lines form is documented in README.md ("Event stream")
// and src/io/event_stream.schema.json.
//
// Ids: points are input indices; faces have ids that are never reused within a run. Polygons
// list point indices counter-clockwise seen from outside the hull. 2-D runs (a 2-D input, or a
// 3-D input found coplanar) have edges where 3-D runs have faces: an "edge" is a directed
// segment [tail, head] of the polygon, counter-clockwise seen from the dimension event's normal,
// with the line the builder fits it: a unit normal in the coordinate plane the run projects onto
// (the two axes after dropped_axis; the dropped component zero), so a distance is measured in
// that projection (for a flat input tilted from it, shorter than in 3-D by the cosine of the
// tilt). The same structs carry both; their names in JSON and captions say edges in 2-D.
//
// Every event type is one struct below with its stable numeric tag, its name and its field
// table (fields()): the binary codec of traces, the JSON writer and reader, the checks on
// reading and EventLog's copying are all made from those tables (event_fields.hpp).
//
// Spans point into the emitter's buffers and are valid only during the listener call (EventLog
// copies them).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <variant>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope {

// The visitor for std::visit over an Event: one lambda an event type.
template <class... Fs> struct Overloaded : Fs... { using Fs::operator()...; };
template <class... Fs> Overloaded(Fs...) -> Overloaded<Fs...>;

// ---- the vocabulary's enumerations ------------------------------------------------------------

// What the run does about the input's affine dimension.
enum class Fallback : std::uint8_t {
    None,     // a full-dimensional run: 3-D QuickHull, or 2-D QuickHull on a 2-D input
    Polygon,  // 3-D input within tolerance of a plane: the 2-D hull in that plane
    Segment,  // collinear within tolerance: the two end points
    Point,    // coincident within tolerance: one point
};

// A point's status. Assigned: in a face's conflict list (outside it). Coplanar: within tolerance
// of a face's plane, on the surface but not a vertex. Removed: taken out of the input by an edit.
// Outside: left outside the finished hull (a greedy build stopped at its vertex limit), above
// the face given with it.
enum class PointStatus : std::uint8_t { Unprocessed, Assigned, Coplanar, Interior, Vertex, Removed, Outside };
inline constexpr std::size_t kPointStatusCount = 7;
// The statuses a points_moved event gives with a face for each point.
constexpr bool status_names_face(PointStatus s) {
    return s == PointStatus::Assigned || s == PointStatus::Coplanar || s == PointStatus::Outside;
}

enum class MergeReason : std::uint8_t {
    Coplanar,  // the smaller face lies within tolerance of the larger's plane
    Concave,   // a point of one face lies above the other's plane by more than the tolerance
    Inverted,  // repair of a face whose normal points inward or whose area vanished
};

// What a merge test measured, and against which plane.
enum class MergeRule : std::uint8_t {
    Centroid,  // a face's centroid against the other's plane
    Corner,    // the worst corner of a pair whose centroids are coplanar, against the other's plane
    Repair,    // no distance test: the inverted face goes into a neighbour
};

// What kind of step a stage event begins.
enum class StageKind : std::uint8_t {
    Setup,      // the dimension, the simplex and the first sorting of the points
    Iteration,  // one QuickHull iteration: extreme point, visible faces, horizon, cone, merges
    Finish,     // the end of the run
    Step,       // any other algorithm's step ("add point 40", "greedy step 12")
};

enum class Layer : std::uint8_t { Structure, Mutation, Decision };

// The names of an enumeration's values, as JSON writes them.
template <class E> std::span<const std::string_view> enum_names();
template <> std::span<const std::string_view> enum_names<Fallback>();
template <> std::span<const std::string_view> enum_names<PointStatus>();
template <> std::span<const std::string_view> enum_names<MergeReason>();
template <> std::span<const std::string_view> enum_names<MergeRule>();
template <> std::span<const std::string_view> enum_names<StageKind>();
template <> std::span<const std::string_view> enum_names<Layer>();
template <class E> std::string_view enum_name(E value) {
    const auto names = enum_names<E>();
    const auto i = static_cast<std::size_t>(value);
    return i < names.size() ? names[i] : std::string_view("unknown");
}

// ---- the field table --------------------------------------------------------------------------

// What an integer field refers to, for the checks on reading: an input point, a face that
// exists (made by an earlier event), a face this event makes, either of those or -1 (none).
enum class Ref : std::uint8_t { None, Point, PointOrNone, Face, FaceOrNone, NewFace };

template <class T, class M> struct Field {
    std::string_view name;
    M T::*member;
    Ref ref = Ref::None;
};
template <class T, class M> constexpr Field<T, M> field(std::string_view name, M T::*member, Ref ref = Ref::None) {
    return {name, member, ref};
}

enum class EventTag : std::uint8_t {
    // structure
    Stage = 1,
    Dimension = 2,
    Done = 3,
    // mutation
    FacesCreated = 10,
    FacesChanged = 11,
    FacesDeleted = 12,
    PointsMoved = 13,
    PointsAdded = 14,
    PointsRemoved = 15,
    // decision
    SimplexSearch = 20,
    ExtremePoint = 21,
    VisibleFaces = 22,
    Horizon = 23,
    Merge = 24,
    InvertedFace = 25,
};

struct EventInfo {
    EventTag tag;
    std::string_view name;     // in JSON, captions and breakpoints
    std::string_view name_2d;  // the same in a 2-D run (edges for faces)
    Layer layer;
};

// ---- structure --------------------------------------------------------------------------------

// Where a step of the algorithm begins; every event up to the next stage belongs to it.
struct StageEvent {
    StageKind kind = StageKind::Step;
    int number = 0;          // the iteration (0: setup), or the step's own number
    std::string_view label;  // "iteration 12", "add point 40"
    static constexpr EventInfo info{EventTag::Stage, "stage", "stage", Layer::Structure};
    static constexpr auto fields() {
        return std::tuple{field("kind", &StageEvent::kind), field("number", &StageEvent::number),
                          field("label", &StageEvent::label)};
    }
};

// The run's own facts, once its dimension is known: before any face is made.
struct DimensionEvent {
    int dimension = 3;        // the affine dimension found: 0..3
    int input_dimension = 3;  // 3, or 2 for a 2-D input (read with z = 0)
    Fallback fallback = Fallback::None;
    double tolerance = 0;     // in force for the whole run
    // 2-D runs: the coordinate axis dropped (0 x, 1 y, 2 z); the run works on the other two in
    // cyclic order (y,z / z,x / x,y), so counter-clockwise there is seen from +normal.
    int dropped_axis = -1;
    Vec3 normal{};            // unit normal of the plane (2-D runs), else zero
    static constexpr EventInfo info{EventTag::Dimension, "dimension", "dimension", Layer::Structure};
    static constexpr auto fields() {
        return std::tuple{field("dimension", &DimensionEvent::dimension),
                          field("input_dimension", &DimensionEvent::input_dimension),
                          field("fallback", &DimensionEvent::fallback),
                          field("tolerance", &DimensionEvent::tolerance),
                          field("dropped_axis", &DimensionEvent::dropped_axis),
                          field("normal", &DimensionEvent::normal)};
    }
};

// The run is finished; the counts of its hull.
struct DoneEvent {
    int iterations = 0;
    int vertices = 0;
    int faces = 0;
    int edges = 0;
    int merges = 0;
    int inverted_repairs = 0;
    double tolerance = 0;
    static constexpr EventInfo info{EventTag::Done, "done", "done", Layer::Structure};
    static constexpr auto fields() {
        return std::tuple{field("iterations", &DoneEvent::iterations), field("vertices", &DoneEvent::vertices),
                          field("faces", &DoneEvent::faces), field("edges", &DoneEvent::edges),
                          field("merges", &DoneEvent::merges),
                          field("inverted_repairs", &DoneEvent::inverted_repairs),
                          field("tolerance", &DoneEvent::tolerance)};
    }
};

// ---- mutations --------------------------------------------------------------------------------

// Faces made: face i is the polygon vertices[sum(sizes[0..i)) .. + sizes[i]) with planes[i].
struct FacesCreatedEvent {
    std::span<const int> faces;
    std::span<const int> sizes;     // vertices a face: 3 or more (2 in a 2-D run)
    std::span<const int> vertices;  // the polygons one after another, CCW from outside
    std::span<const Plane> planes;  // as the builder uses them: unit normal, offset
    static constexpr EventInfo info{EventTag::FacesCreated, "faces_created", "edges_created", Layer::Mutation};
    static constexpr auto fields() {
        return std::tuple{field("faces", &FacesCreatedEvent::faces, Ref::NewFace),
                          field("sizes", &FacesCreatedEvent::sizes),
                          field("vertices", &FacesCreatedEvent::vertices, Ref::Point),
                          field("planes", &FacesCreatedEvent::planes)};
    }
};

// Live faces given a new polygon and plane (a merge's survivor; a neighbour that lost a vertex).
struct FacesChangedEvent {
    std::span<const int> faces;
    std::span<const int> sizes;
    std::span<const int> vertices;
    std::span<const Plane> planes;
    static constexpr EventInfo info{EventTag::FacesChanged, "faces_changed", "edges_changed", Layer::Mutation};
    static constexpr auto fields() {
        return std::tuple{field("faces", &FacesChangedEvent::faces, Ref::Face),
                          field("sizes", &FacesChangedEvent::sizes),
                          field("vertices", &FacesChangedEvent::vertices, Ref::Point),
                          field("planes", &FacesChangedEvent::planes)};
    }
};

// Live faces gone. With `into` (a merge's survivor) they were absorbed by it, and every point
// coplanar with one of them is coplanar with `into` from now on: one hand-over a face, however
// many points it holds (a face on a flat side may hold thousands, absorbed again and again).
struct FacesDeletedEvent {
    std::span<const int> faces;
    int into = -1;
    static constexpr EventInfo info{EventTag::FacesDeleted, "faces_deleted", "edges_deleted", Layer::Mutation};
    static constexpr auto fields() {
        return std::tuple{field("faces", &FacesDeletedEvent::faces, Ref::Face),
                          field("into", &FacesDeletedEvent::into, Ref::FaceOrNone)};
    }
};

// Points given a status: Assigned and Coplanar name a face each (faces[i] for points[i]); the
// other statuses name none (faces empty).
struct PointsMovedEvent {
    PointStatus status = PointStatus::Interior;
    std::span<const int> points;
    std::span<const int> faces;
    static constexpr EventInfo info{EventTag::PointsMoved, "points_moved", "points_moved", Layer::Mutation};
    static constexpr auto fields() {
        return std::tuple{field("status", &PointsMovedEvent::status),
                          field("points", &PointsMovedEvent::points, Ref::Point),
                          field("faces", &PointsMovedEvent::faces, Ref::Face)};
    }
};

// Points added to the input (an edit): ids are the next free indices, in order; they come in
// unprocessed.
struct PointsAddedEvent {
    std::span<const int> points;
    std::span<const Vec3> positions;
    static constexpr EventInfo info{EventTag::PointsAdded, "points_added", "points_added", Layer::Mutation};
    static constexpr auto fields() {
        return std::tuple{field("points", &PointsAddedEvent::points), field("positions", &PointsAddedEvent::positions)};
    }
};

// Points taken out of the input (an edit): their ids are not reused.
struct PointsRemovedEvent {
    std::span<const int> points;
    static constexpr EventInfo info{EventTag::PointsRemoved, "points_removed", "points_removed", Layer::Mutation};
    static constexpr auto fields() { return std::tuple{field("points", &PointsRemovedEvent::points, Ref::Point)}; }
};

// ---- decisions --------------------------------------------------------------------------------

// The extreme points that fix the simplex, and the extents that decided the dimension: the
// farthest pair, the point farthest from their line, the point farthest from their plane. The
// search stops at the first extent not above the tolerance.
struct SimplexSearchEvent {
    std::span<const int> points;  // pair, off-line, off-plane (as far as the search went)
    double pair_distance = 0;
    double line_distance = 0;
    double plane_distance = 0;
    double tolerance = 0;
    static constexpr EventInfo info{EventTag::SimplexSearch, "simplex_search", "simplex_search", Layer::Decision};
    static constexpr auto fields() {
        return std::tuple{field("points", &SimplexSearchEvent::points, Ref::PointOrNone),
                          field("pair_distance", &SimplexSearchEvent::pair_distance),
                          field("line_distance", &SimplexSearchEvent::line_distance),
                          field("plane_distance", &SimplexSearchEvent::plane_distance),
                          field("tolerance", &SimplexSearchEvent::tolerance)};
    }
};

// The face picked (see README, "Which face next") and its farthest point, the extreme point.
struct ExtremePointEvent {
    int face = -1;
    int point = -1;
    double distance = 0;  // of the point above the face's plane
    static constexpr EventInfo info{EventTag::ExtremePoint, "extreme_point", "extreme_point", Layer::Decision};
    static constexpr auto fields() {
        return std::tuple{field("face", &ExtremePointEvent::face, Ref::Face),
                          field("point", &ExtremePointEvent::point, Ref::Point),
                          field("distance", &ExtremePointEvent::distance)};
    }
};

// Faces that see the extreme point (distance above the tolerance), in the walk's order.
struct VisibleFacesEvent {
    std::span<const int> faces;
    std::span<const double> distances;  // the extreme point's distance above each
    static constexpr EventInfo info{EventTag::VisibleFaces, "visible_faces", "visible_edges", Layer::Decision};
    static constexpr auto fields() {
        return std::tuple{field("faces", &VisibleFacesEvent::faces, Ref::Face),
                          field("distances", &VisibleFacesEvent::distances)};
    }
};

// One horizon edge: tail -> head as it ran in the visible face `inside`; `outside` is the face
// across it that stays, the walk having found the extreme point not above it by more than the
// tolerance: outside_distance is that distance, NaN where not recorded (traces of format 1). A
// 2-D horizon is its two end vertices: tail == head == the vertex.
struct HorizonEdge {
    int tail = -1, head = -1;
    int inside = -1, outside = -1;
    double outside_distance = std::numeric_limits<double>::quiet_NaN();
    static constexpr auto fields() {
        return std::tuple{field("tail", &HorizonEdge::tail, Ref::Point), field("head", &HorizonEdge::head, Ref::Point),
                          field("inside", &HorizonEdge::inside, Ref::Face),
                          field("outside", &HorizonEdge::outside, Ref::Face),
                          field("outside_distance", &HorizonEdge::outside_distance)};
    }
};

// The horizon as one closed loop, counter-clockwise seen from the extreme point.
struct HorizonEvent {
    std::span<const HorizonEdge> edges;
    static constexpr EventInfo info{EventTag::Horizon, "horizon", "horizon", Layer::Decision};
    static constexpr auto fields() { return std::tuple{field("edges", &HorizonEvent::edges)}; }
};

// `face` absorbs `absorbed` (and, when a vertex left between two faces takes a triangle with
// it, also_absorbed): the test that decided it, with what it measured and its limit. The
// mutations follow: the absorbed faces deleted into `face`, the survivor's (and neighbours')
// polygons and planes changed, vertices that left the hull moved.
struct MergeEvent {
    int face = -1;
    int absorbed = -1;
    std::span<const int> also_absorbed;
    MergeReason reason = MergeReason::Coplanar;
    MergeRule rule = MergeRule::Centroid;
    double distance = 0;  // what was measured (see rule)
    double limit = 0;     // what it was compared against
    static constexpr EventInfo info{EventTag::Merge, "merge", "merge", Layer::Decision};
    static constexpr auto fields() {
        return std::tuple{field("face", &MergeEvent::face, Ref::Face), field("absorbed", &MergeEvent::absorbed, Ref::Face),
                          field("also_absorbed", &MergeEvent::also_absorbed, Ref::Face),
                          field("reason", &MergeEvent::reason), field("rule", &MergeEvent::rule),
                          field("distance", &MergeEvent::distance), field("limit", &MergeEvent::limit)};
    }
};

// A new face found inverted (the interior reference point is not behind it) or degenerate
// (area below tolerance); the merge (reason Inverted) that repairs it follows.
struct InvertedFaceEvent {
    int face = -1;
    Vec3 reference{};               // the interior reference point
    double reference_distance = 0;  // its signed distance above the face's plane
    double area = 0;
    int neighbor = -1;              // the face it will be merged with
    static constexpr EventInfo info{EventTag::InvertedFace, "inverted_face", "inverted_edge", Layer::Decision};
    static constexpr auto fields() {
        return std::tuple{field("face", &InvertedFaceEvent::face, Ref::Face),
                          field("reference", &InvertedFaceEvent::reference),
                          field("reference_distance", &InvertedFaceEvent::reference_distance),
                          field("area", &InvertedFaceEvent::area),
                          field("neighbor", &InvertedFaceEvent::neighbor, Ref::Face)};
    }
};

using Event = std::variant<StageEvent, DimensionEvent, DoneEvent, FacesCreatedEvent, FacesChangedEvent,
                           FacesDeletedEvent, PointsMovedEvent, PointsAddedEvent, PointsRemovedEvent,
                           SimplexSearchEvent, ExtremePointEvent, VisibleFacesEvent, HorizonEvent, MergeEvent,
                           InvertedFaceEvent>;
inline constexpr std::size_t kEventTypeCount = std::variant_size_v<Event>;

const EventInfo& event_info(const Event& event);
// Every type's info, in the order of Event's alternatives.
std::span<const EventInfo> event_infos();
// The type name in a run of `dimension` (edges in 2-D): "merge", "faces_created", ...
std::string_view event_type_name(const Event& event, int dimension = 3);
// The alternative index of a type named in either dimension's words, or -1.
int event_type_index(std::string_view name);
// Every type's name, ", " between them, for messages that list them.
std::string event_type_list();
// A stage's label, or what its kind and number say: "setup", "iteration 12", "finish", "step 3".
std::string stage_name(const StageEvent& stage);
// One sentence on an event, with its numbers ("face 12 absorbs 9 (coplanar, centroid 3e-17
// against 6.7e-16)"), in the words of a run of `dimension`, for captions and event lists.
std::string describe_event(const Event& event, int dimension = 3);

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
    struct Arena;
    std::vector<std::vector<Event>> blocks_;  // each reserved to kBlockSize, never regrown
    std::size_t count_ = 0;
    std::unique_ptr<Arena> arena_;
};

}  // namespace hullscope
