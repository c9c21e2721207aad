// The replay engine: the hull's state at any step of a recorded run, rebuilt from the events
// alone, with cheap stepping forward and backward and seeking that never replays from the
// start. Render-agnostic: the renderer and the viewer draw what State exposes.
//
//   Run run = open_run("pts.xyz");            // a point file (built now) or a .trace file
//   Replay replay(std::move(run));
//   replay.seek(replay.step_count() - 1);      // the finished hull
//   for (const ReplayFace& f : replay.state().faces()) draw(f.polygon, f.created_iteration);
//   replay.back();                             // one event earlier
//
// Steps. A run of N events has N + 1 steps: step 0 is the empty state before any event, step
// k (1..N) the state after events [0, k), led to by event k - 1. step_count() is N + 1.
//
// How (see replay.cpp): the constructor walks the events once, applying their mutations
// (mutations.hpp: nothing else changes the state), and records, per event, the faces it makes
// or unmakes (one record a face, the same record undone going back), so that one event is
// applied or undone in time proportional to the faces it makes or deletes, and a walk over many
// steps is one loop over their records; every polygon a face had is kept, with its plane and the
// step that set it, so a live face's polygon at any step is looked up, not replayed; every
// point's status changes are kept per point, sorted by step, so that a point's status at any
// step is a binary search and moving costs nothing for points; keyframes of the live faces (a
// bit per face id) are taken whenever the records since the last one number an eighth of a
// restore (the live faces), so a seek restores one keyframe and walks at most a sixteenth of a
// live set of records. The decisions (extreme point, horizon, merges, ...) are read from the
// events themselves, for the step of the algorithm under way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/quickhull.hpp"   // HullOptions, Hull
#include "hullscope/vec3.hpp"

namespace hullscope {

// A recorded run: the input and its event stream, from a point file just built or from a trace.
struct Run {
    std::string source;               // the path opened ("-" for standard input)
    bool from_trace = false;          // read from a trace file (else built from a point file)
    bool from_stream = false;         // the trace was a JSON-lines event stream (any program's)
    std::vector<Vec3> points;         // the input points, index = point id in the events
    int input_dimension = 3;          // the input's declared dimension: 3, or 2 (read with z = 0)
    HullOptions options;              // as the run was made (tolerance 0 = derived from the data)
    std::string writer_version;       // hullscope version that wrote the trace, a stream's writer
                                      // ("" if built)
    EventLog log;                     // the events, in order
};

// How open_run treats what it finds.
struct OpenOptions {
    HullOptions hull;                      // for a point file (and a trace that is rebuilt)
    bool rebuild = false;                  // a trace: build its points again with `hull`
    HullListener* also = nullptr;          // told every event of a build as well (progress)
    std::function<void(std::size_t points)> before_build;  // called with the count, if it builds
    const std::string* stdin_data = nullptr;  // for "-": these bytes instead of reading std::cin
};

// Opens `path` as a trace when its content starts with the trace magic (trace_io.hpp), else as
// a point file (read_points) and builds it with QuickHull3D and an EventLog, with `options`.
// A trace keeps its own recorded options; `options` applies to point files only. A run whose
// build found no hull (too few points, degenerate, failed) is still returned with its events.
// Throws ReadError (point_io.hpp) for an unreadable or malformed file.
Run open_run(const std::string& path, const OpenOptions& options);
inline Run open_run(const std::string& path, const HullOptions& options = {}) {
    OpenOptions open;
    open.hull = options;
    return open_run(path, open);
}
// A run built now from points held in memory (a generator's, the demo's).
Run build_run(std::vector<Vec3> points, int input_dimension, std::string source, const HullOptions& options,
              HullListener* also = nullptr);

// The step just after the nth event (1: the first) of type `type` ("horizon", "merge", ...; a
// 2-D run's names, "edges_created", name the same types),
// as `render --event TYPE:N` names it; nothing when the run has fewer (then *count, when given,
// is how many it has).
std::optional<std::size_t> step_after_event(const EventLog& log, std::string_view type, std::size_t nth,
                                            std::size_t* count = nullptr);

// The name of a point status as the renderer and JSON show it ("unprocessed", "assigned",
// "coplanar", "interior", "vertex").
std::string_view point_status_name(PointStatus status);

// One live face at the current step.
struct ReplayFace {
    int id = -1;                        // the face id of the events (never reused in a run)
    std::span<const int> polygon;       // point indices, CCW from outside; 2 (an edge) in 2-D
    Plane plane;                        // as the stream gave it (the builder's own)
    int created_iteration = 0;          // iteration whose event created the face (0: simplex)
    std::uint32_t created_step = 0;     // step at which the face appeared (its event index + 1)
    std::uint32_t polygon_step = 0;     // step at which this polygon was set (creation, merge,
                                        // or removal of one of its vertices)
};

// A point's status at the current step.
struct ReplayPoint {
    PointStatus status = PointStatus::Unprocessed;  // as HullState defines it
    int face = -1;  // Assigned: the face whose conflict list holds it; Coplanar: the face whose
                    // plane it lies on; otherwise -1
};

class Replay {
public:
    // The state at the current step. Views (spans, pointers) are valid until the next move
    // (seek, forward, back) or the Replay's destruction.
    class State {
    public:
        std::size_t step() const;                // 0 .. step_count() - 1
        // The event that led to this step (events()[step() - 1]); nullptr at step 0.
        const Event* event() const;
        std::string_view event_type() const;     // its type name ("merge", ...); "" at step 0
        // The number of the stage the step belongs to (0: the setup; an iteration's number; the
        // done event's iteration count) and that stage event (nullptr before the first).
        int iteration() const;
        const StageEvent* stage() const;

        // --- the run (the same at every step) ---
        int dimension() const;       // 3; 2 for a 2-D run, whose faces are edges (2 vertices);
                                     // 1 or 0 for the collinear or coincident fallbacks
        Fallback fallback() const;   // from the DimensionEvent (None when the run had none)
        Vec3 normal() const;         // 2-D runs: the plane's unit normal (else zero)
        int dropped_axis() const;    // 2-D runs: the axis dropped (0 x, 1 y, 2 z), else -1
        double tolerance() const;    // the run's tolerance (0 until an event has given it)
        std::size_t point_count() const;

        // --- faces ---
        std::size_t face_count() const;                 // live faces now
        ReplayFace face(std::size_t i) const;           // i-th live face, i < face_count(),
                                                        // in no particular order (it depends on
                                                        // the moves made: sort by id if needed)
        std::span<const int> live_face_ids() const;     // the live ids, same order as face(i)
        std::vector<ReplayFace> faces() const;          // all of face(i), as one vector
        bool face_live(int id) const;
        ReplayFace face_by_id(int id) const;            // id must be live (else id == -1 back)

        // --- the iteration under way (from its ExtremePointEvent to the next one or Done) ---
        bool in_iteration() const;                      // an EP has been picked and not ended
        // The extreme point's event: point (EP), face (whose conflict list it headed) and
        // distance above that face; nullptr outside an iteration.
        const ExtremePointEvent* extreme_point() const;
        std::span<const int> visible_faces() const;     // faces that see EP (empty before the
        std::span<const double> visible_distances() const;  // visible_faces event), with EP's
                                                            // distance above each
        std::span<const HorizonEdge> horizon() const;   // the horizon loop in order, CCW seen
                                                        // from EP (empty before its event)
        std::span<const int> new_faces() const;         // the cone's faces as made (some may
                                                        // have been merged away since), once made
        std::span<const int> deleted_faces() const;     // faces deleted by the cone (= visible)
        // The merge whose test or mutations the current event is (no other decision since it),
        // else nullptr: survivor `face`, `absorbed` (+ also_absorbed), reason, rule, distance.
        const MergeEvent* merge() const;
        // The inverted face under repair: from its InvertedFaceEvent to its repairing merge's
        // mutations; else nullptr.
        const InvertedFaceEvent* inverted_face() const;

        // --- points ---
        // Status and face of point p at this step: a binary search in its history.
        ReplayPoint point(int p) const;
        PointStatus point_status(int p) const { return point(p).status; }
        int assigned_face(int p) const { return point(p).face; }
        // Every point's status and face at once (sizes point_count()); O(n log h).
        void fill_points(std::span<PointStatus> status, std::span<int> face) const;
        // Points whose status or face the current event changed, that is, the points that
        // differ between steps step() - 1 and step() (so a renderer can update only those:
        // after forward(), the list of the step reached; before back(), the list of the step
        // about to be left); empty at step 0. The one exception: a faces_deleted `into` a face
        // moves the deleted faces' coplanar points to it without listing them (their status
        // stays; a hand-over is one record a face, not one a point).
        std::span<const int> changed_points() const;

    private:
        friend class Replay;
        explicit State(const Replay& r) : r_(&r) {}
        const Replay* r_;
    };

    // Points and events as recorded. Events that do not fit the points (indices out of range)
    // are applied as far as they make sense and never crash; trace files are checked on
    // reading (trace_io.hpp).
    Replay(std::vector<Vec3> points, EventLog log);
    explicit Replay(Run run);
    Replay(const Replay&) = delete;
    Replay& operator=(const Replay&) = delete;
    Replay(Replay&&) noexcept;
    Replay& operator=(Replay&&) noexcept;
    ~Replay();

    std::size_t step_count() const;   // events().size() + 1
    std::size_t step() const;         // the current step (0 after construction)
    void seek(std::size_t k);         // to step k (clamped to step_count() - 1)
    bool forward();                   // one step on; false (and no move) at the last step
    bool back();                      // one step back; false at step 0
    const State& state() const { return state_; }

    const EventLog& log() const;
    EventLog::Events events() const;
    std::span<const Vec3> points() const;
    // Every polygon face `id` had over the whole run, whatever the current step: in the order
    // they were set, each with the step that set it (polygon_step: its creation, a merge into
    // it, the removal of one of its vertices); empty for an id the run never made. The spans
    // stay valid for the Replay's life.
    std::vector<ReplayFace> face_versions(int id) const;

    // Bytes held by the engine's indexes (not counting the points and the EventLog).
    struct Memory {
        std::size_t point_history = 0;  // per-point status records and the per-step lists
        std::size_t face_changes = 0;   // per-event face records
        std::size_t polygons = 0;       // every polygon version of every face
        std::size_t keyframes = 0;      // snapshots of the live faces
        std::size_t state = 0;          // the current state (per-face arrays, live list)
        std::size_t keyframe_count = 0;
        std::size_t total() const { return point_history + face_changes + polygons + keyframes + state; }
    };
    Memory memory() const;

private:
    struct Impl;
    Impl* impl_;      // owned; a raw pointer so that State can reach it through Replay
    State state_{*this};
};

}  // namespace hullscope
