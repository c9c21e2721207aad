// The narration of a build: every event of a run is made and told here, and nowhere else. The
// builders say what happened at well-named moments (a Narrator method each) with what they have
// at hand (face slots and their mesh, edge ids, distances); the vocabulary of events.hpp is this
// file's business alone, so that changing it changes narration.cpp and the calls, not the
// algorithm.
//
// Each method is inline and does nothing without a listener: one branch, where the builder
// asks; the telling is out of line (narration.cpp). Events name faces by id (Face::id, never
// reused within a run); the events of an iteration follow the stage event extreme_point_picked
// tells. What changes is told as mutations, why as decisions (events.hpp). Internal to the core.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/mesh.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::detail {

// What the search for extreme points measured: the farthest pair, the point farthest from their
// line, the point farthest from their plane (as many as were reached), and the tolerance in
// force.
struct SimplexSearch {
    std::span<const int> extremes;
    double pair_distance = 0, line_distance = 0, plane_distance = 0;
    double tolerance = 0;
};

// The affine dimension that search decided, and what the run does about it.
struct DimensionFacts {
    int dimension = 3;
    int input_dimension = 3;
    Fallback fallback = Fallback::None;
    int dropped_axis = -1;  // 2-D runs: the coordinate axis projected along
    Vec3 normal{};          // 2-D runs: the plane's unit normal
    SimplexSearch search;
};

// Where a sort of many points writes their moves, one point at a time and without a branch:
// per class of point (0 outside, 1 coplanar, 2 interior) a cursor for the point and one for the
// id of its face, taken from face_ids[candidate]. Interior points have no face: their face
// cursor is a sink, written but never advanced.
struct MoveCursors {
    int* points[3] = {nullptr, nullptr, nullptr};
    int* faces[3] = {nullptr, nullptr, nullptr};
    const int* face_ids = nullptr;
};

// One end of a 2-D run's visible chain: the vertex that stays, the visible edge at it
// (inside) and the edge beyond it that stays (outside), with the point's distance above that.
struct ChainEnd {
    int vertex = -1, inside_id = -1, outside_id = -1;
    double outside_distance = 0;
};

class Narrator {
public:
    // A new run over points, told to listener (nullptr: nothing is told or kept).
    void start(HullListener* listener, std::span<const Vec3> points);
    bool listening() const { return listener_ != nullptr; }
    // The run's points grew (an edit added some; the storage may have moved).
    void points_grew(std::span<const Vec3> points) {
        points_ = points;
        point_count_ = points.size();
        if (!vertex_stamp_.empty()) vertex_stamp_.resize(points.size(), 0);
    }
    void release_working_memory();  // what only a run in progress needs

    // ---- every run ---------------------------------------------------------------------------
    // The search decided the dimension: the first event of a run.
    void dimension_found(const DimensionFacts& facts) { if (listener_) tell_dimension(facts); }
    // A 3-D input found flat goes to the 2-D run, which tells this first once it has its
    // triangle; if it has none, fell_back follows instead.
    void dimension_found_if_polygon(const DimensionFacts& facts) { if (listener_) keep_dimension(facts); }
    void dimension_found_if_polygon(const DimensionEvent& event) { if (listener_) keep_dimension(event); }
    // A point or segment: the run ends at once with these vertices.
    void fell_back(const DimensionFacts& facts, std::span<const int> hull_vertices) {
        if (listener_) tell_fall_back(facts, hull_vertices);
    }
    // An iteration starts (its stage event): the face picked and its farthest point.
    void extreme_point_picked(int iteration, int face_id, int point, double distance) {
        if (listener_) tell_extreme_point(iteration, face_id, point, distance);
    }
    // Point moves, kept until points_sorted tells them.
    void point_outside(int point, int face_id) {
        if (listener_) moves_.assigned.push_back(point), moves_.assigned_to.push_back(face_id);
    }
    void point_coplanar(int point, int face_id) {
        if (listener_) moves_.coplanar.push_back(point), moves_.coplanar_to.push_back(face_id);
    }
    void point_inside(int point) {
        if (listener_) moves_.discarded.push_back(point);
    }
    // Room for the moves of a sort over the candidate faces (slots of mesh), which found
    // slot_counts[c * candidates.size() + j] points of class c for candidate j. Listening only.
    MoveCursors reserve_moves(const HalfEdgeMesh& mesh, std::span<const int> candidates,
                              std::span<const int> slot_counts);
    void points_sorted() { if (listener_) tell_moves(); }

    // ---- a 3-D run: faces are slots of the mesh ----------------------------------------------
    void simplex_chosen(const HalfEdgeMesh& mesh, std::span<const int> faces, const SimplexSearch& search) {
        if (listener_) tell_simplex(mesh, faces, search);
    }
    void visible_faces_found(const HalfEdgeMesh& mesh, std::span<const int> faces,
                             std::span<const double> distances) {
        if (listener_) tell_visible(mesh, faces, distances);
    }
    // The loop of half-edges of the visible faces that border the rest, seen from apex. What
    // lies inside it leaves the hull with the cone, whose building destroys it: it is noted now.
    void horizon_found(const HalfEdgeMesh& mesh, std::span<const int> horizon,
                       std::span<const int> visible, const Vec3& apex) {
        if (listener_) tell_horizon(mesh, horizon, visible, apex);
    }
    void cone_built(const HalfEdgeMesh& mesh, std::span<const int> faces, int apex) {
        if (listener_) tell_cone(mesh, faces, apex);
    }
    // A vertex removed from a finished hull: the faces around it (ids) go, the faces that close
    // their hole (slots) come.
    void hole_closed(std::span<const int> deleted_ids, const HalfEdgeMesh& mesh, std::span<const int> faces) {
        if (listener_) tell_hole(deleted_ids, mesh, faces);
    }
    // reference: the interior point the face's plane was tested against.
    void inverted_face_found(const HalfEdgeMesh& mesh, int face, const Vec3& reference, double reference_distance,
                             int neighbor) {
        if (listener_) tell_inverted(mesh, face, reference, reference_distance, neighbor);
    }
    // While a merge joins faces: a face beside it that loses a vertex (slot) has a new polygon
    // and plane. Told with the merge (whose absorbed faces hand their coplanar points to the
    // survivor: faces_deleted `into` it).
    void face_lost_vertex(int slot) {
        if (listener_) reshaped_.push_back(slot);
    }
    // face absorbed the face absorbed_id (and the triangles also_absorbed_ids); removed_vertices
    // left the hull. The test (reason, rule) measured distance against limit.
    void faces_merged(const HalfEdgeMesh& mesh, int face, int absorbed_id, MergeReason reason, MergeRule rule,
                      double distance, double limit, std::span<const int> also_absorbed_ids,
                      std::span<const int> removed_vertices) {
        if (listener_)
            tell_merge(mesh, face, absorbed_id, reason, rule, distance, limit, also_absorbed_ids, removed_vertices);
        reshaped_.clear();
    }
    // The run ended; outside: the points a vertex limit left outside, each above the face of
    // the same place in outside_face_ids.
    void done(const HalfEdgeMesh& mesh, int iterations, int merges, int repairs, double tolerance,
              std::span<const int> outside = {}, std::span<const int> outside_face_ids = {}) {
        if (listener_) tell_done(mesh, iterations, merges, repairs, tolerance, outside, outside_face_ids);
    }

    // ---- a 2-D run: faces are the polygon's directed edges, named by id ----------------------
    // The triangle, counter-clockwise; its edges are ids 0, 1, 2. The run works on the two
    // coordinates after dropped_axis.
    void simplex_chosen(const int (&triangle)[3], const SimplexSearch& search, int dropped_axis) {
        if (listener_) tell_triangle(triangle, search, dropped_axis);
    }
    // The edges that see the point, and the ends of their chain.
    void chain_found(std::span<const int> ids, std::span<const double> distances, const ChainEnd (&ends)[2]) {
        if (listener_) tell_chain(ids, distances, ends);
    }
    // The chain replaced by two edges through apex; removed_vertices were inside the chain.
    void edges_built(int apex, const int (&ids)[2], const int (&vertices)[4], std::span<const int> removed_vertices) {
        if (listener_) tell_edges(apex, ids, vertices, removed_vertices);
    }
    // survivor (now tail -> head) absorbed the edge absorbed_id beside it, and vertex left.
    void edges_merged(int survivor_id, const int (&polygon)[2], int absorbed_id, int vertex,
                      MergeReason reason, double distance, double tolerance) {
        if (listener_) tell_edge_merge(survivor_id, polygon, absorbed_id, vertex, reason, distance, tolerance);
    }
    void polygon_done(int iterations, int vertices, int merges, double tolerance) {
        if (listener_) tell_polygon_done(iterations, vertices, merges, tolerance);
    }

private:
    // Point moves, told as up to three points_moved events in this order: outside (assigned),
    // interior, coplanar.
    struct PointMoves {
        std::vector<int> assigned, assigned_to, discarded, coplanar, coplanar_to;
    };

    void keep_dimension(const DimensionFacts& facts);
    void keep_dimension(const DimensionEvent& event);
    void tell_pending_dimension();
    void tell_stage(StageKind kind, int number);
    void tell_search(const SimplexSearch& search);
    void tell_moved(PointStatus status, std::span<const int> points, std::span<const int> faces = {});
    // A polygon event (faces_created, faces_changed): of mesh slots, or of ids and polygons given.
    template <class PolygonEvent> void tell_polygons(const HalfEdgeMesh& mesh, std::span<const int> slots);
    template <class PolygonEvent>
    void tell_polygons(std::span<const int> ids, std::span<const int> sizes, std::span<const int> vertices,
                       std::span<const Plane> planes);
    void tell_deleted(std::span<const int> ids, int into = -1);
    void tell_edges_created(std::span<const int> ids, std::span<const int> vertices);
    void tell_dimension(const DimensionFacts& facts);
    void tell_fall_back(const DimensionFacts& facts, std::span<const int> hull_vertices);
    void tell_extreme_point(int iteration, int face_id, int point, double distance);
    void tell_moves();
    void tell_simplex(const HalfEdgeMesh& mesh, std::span<const int> faces, const SimplexSearch& search);
    void tell_visible(const HalfEdgeMesh& mesh, std::span<const int> faces, std::span<const double> distances);
    void tell_horizon(const HalfEdgeMesh& mesh, std::span<const int> horizon, std::span<const int> visible,
                      const Vec3& apex);
    void note_inside_horizon(const HalfEdgeMesh& mesh, std::span<const int> horizon, std::span<const int> visible);
    void tell_cone(const HalfEdgeMesh& mesh, std::span<const int> faces, int apex);
    void tell_hole(std::span<const int> deleted_ids, const HalfEdgeMesh& mesh, std::span<const int> faces);
    void tell_inverted(const HalfEdgeMesh& mesh, int face, const Vec3& reference, double reference_distance,
                       int neighbor);
    void tell_merge(const HalfEdgeMesh& mesh, int face, int absorbed_id, MergeReason reason, MergeRule rule,
                    double distance, double limit, std::span<const int> also_absorbed_ids,
                    std::span<const int> removed_vertices);
    void tell_done(const HalfEdgeMesh& mesh, int iterations, int merges, int repairs, double tolerance,
                   std::span<const int> outside, std::span<const int> outside_face_ids);
    void tell_triangle(const int (&triangle)[3], const SimplexSearch& search, int dropped_axis);
    void tell_chain(std::span<const int> ids, std::span<const double> distances, const ChainEnd (&ends)[2]);
    void tell_edges(int apex, const int (&ids)[2], const int (&vertices)[4], std::span<const int> removed_vertices);
    void tell_edge_merge(int survivor_id, const int (&polygon)[2], int absorbed_id, int vertex, MergeReason reason,
                         double distance, double tolerance);
    void tell_polygon_done(int iterations, int vertices, int merges, double tolerance);

    HullListener* listener_ = nullptr;
    std::span<const Vec3> points_;
    std::size_t point_count_ = 0;
    int dropped_axis_ = -1;  // a 2-D run's, for its edges' planes
    // A 2-D run keeps no coplanar (collinear) points; what it told of them is kept here, by edge
    // id, so that they are told again when their edge goes: inside, or to the edge that absorbs it.
    std::vector<std::vector<int>> collinear_;
    PointMoves moves_;
    int interior_face_sink_ = 0;
    // The dimension a flat 3-D input's 2-D run tells first, with its own copy of the extremes.
    bool dimension_pending_ = false, search_pending_ = false;
    DimensionEvent pending_dimension_;
    SimplexSearch pending_search_;
    std::vector<int> pending_extremes_;
    // Per-event scratch, kept to reuse its capacity. deleted_ids_ and removed_ hold what the
    // horizon (or a 2-D chain) enclosed until the cone is told.
    void take_collinear(std::span<const int> edge_ids, std::vector<int>& out);
    std::vector<int> ids_, deleted_ids_, removed_, face_vertices_, sizes_, collinear_out_;
    std::vector<Plane> planes_;
    std::vector<int> reshaped_;  // of the merge in progress
    std::vector<HorizonEdge> horizon_;
    std::vector<int> vertex_stamp_;  // per point: marks the horizon, then each removed vertex once
    int stamp_ = 0;
};

}  // namespace hullscope::detail
