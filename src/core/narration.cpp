#include "narration.hpp"

#include <algorithm>
#include <utility>

namespace hullscope::detail {

namespace {

int id_of(const HalfEdgeMesh& mesh, int slot) { return slot == kNone ? kNone : mesh.faces[slot].id; }

void to_ids(const HalfEdgeMesh& mesh, std::span<const int> slots, std::vector<int>& out) {
    out.clear();
    for (int f : slots) out.push_back(mesh.faces[f].id);
}

// Each face's corners, from its edge on, appended to out.
void append_polygons(const HalfEdgeMesh& mesh, std::span<const int> faces, std::vector<int>& out) {
    for (int f : faces) {
        const int e0 = mesh.faces[f].edge;
        int e = e0;
        do { out.push_back(mesh.edges[e].vert); e = mesh.edges[e].next; } while (e != e0);
    }
}

DimensionEvent dimension_event(const DimensionFacts& facts) {
    DimensionEvent ev;
    ev.dimension = facts.dimension;
    ev.input_dimension = facts.input_dimension;
    ev.fallback = facts.fallback;
    ev.points = facts.search.extremes;
    ev.pair_distance = facts.search.pair_distance;
    ev.line_distance = facts.search.line_distance;
    ev.plane_distance = facts.search.plane_distance;
    ev.tolerance = facts.search.tolerance;
    ev.dropped_axis = facts.dropped_axis;
    ev.normal = facts.normal;
    return ev;
}

}  // namespace

// The recorded moves keep their capacity from run to run: they exist only with a listener,
// which keeps more than they do, and regrowing them made a logged build a fifth slower.
void Narrator::start(HullListener* listener, std::size_t point_count) {
    PointMoves kept = std::move(moves_);
    *this = Narrator{};
    moves_ = std::move(kept);
    listener_ = listener;
    point_count_ = point_count;
}

void Narrator::release_working_memory() { vertex_stamp_ = {}; }

// ---- every run -------------------------------------------------------------------------------

void Narrator::tell_dimension(const DimensionFacts& facts) { listener_->on_event(dimension_event(facts)); }

void Narrator::keep_dimension(const DimensionFacts& facts) {
    pending_dimension_ = dimension_event(facts);
    pending_extremes_.assign(facts.search.extremes.begin(), facts.search.extremes.end());
    pending_dimension_.points = pending_extremes_;
    dimension_pending_ = true;
}

void Narrator::keep_dimension(const DimensionEvent& event) {
    pending_dimension_ = event;
    pending_extremes_.assign(event.points.begin(), event.points.end());
    pending_dimension_.points = pending_extremes_;
    dimension_pending_ = true;
}

void Narrator::tell_pending_dimension() {
    if (!dimension_pending_) return;
    dimension_pending_ = false;
    listener_->on_event(pending_dimension_);
}

void Narrator::tell_fall_back(const DimensionFacts& facts, std::span<const int> hull_vertices) {
    dimension_pending_ = false;  // the 2-D run found no triangle
    tell_dimension(facts);
    DoneEvent done;
    done.vertices = static_cast<int>(hull_vertices.size());
    done.tolerance = facts.search.tolerance;
    listener_->on_event(done);
}

void Narrator::tell_extreme_point(int iteration, int face_id, int point, double distance) {
    iteration_ = iteration;
    ExtremePointEvent ev;
    ev.iteration = iteration;
    ev.face = face_id;
    ev.point = point;
    ev.distance = distance;
    listener_->on_event(ev);
}

MoveCursors Narrator::reserve_moves(const HalfEdgeMesh& mesh, std::span<const int> candidates,
                                    std::span<const int> slot_counts) {
    const std::size_t k = candidates.size();
    std::size_t class_count[3] = {0, 0, 0};
    for (std::size_t slot = 0; slot < 3 * k; ++slot) class_count[slot / k] += slot_counts[slot];
    const std::size_t a0 = moves_.assigned.size(), c0 = moves_.coplanar.size();
    const std::size_t d0 = moves_.discarded.size();
    moves_.assigned.resize(a0 + class_count[0]);
    moves_.assigned_to.resize(a0 + class_count[0]);
    moves_.coplanar.resize(c0 + class_count[1]);
    moves_.coplanar_to.resize(c0 + class_count[1]);
    moves_.discarded.resize(d0 + class_count[2]);
    to_ids(mesh, candidates, ids_);
    MoveCursors cursors;
    cursors.points[0] = moves_.assigned.data() + a0;
    cursors.points[1] = moves_.coplanar.data() + c0;
    cursors.points[2] = moves_.discarded.data() + d0;
    cursors.faces[0] = moves_.assigned_to.data() + a0;
    cursors.faces[1] = moves_.coplanar_to.data() + c0;
    cursors.faces[2] = &interior_face_sink_;
    cursors.face_ids = ids_.data();
    return cursors;
}

void Narrator::tell_moves() {
    if (!moves_.assigned.empty()) {
        PointsReassignedEvent ev;
        ev.iteration = iteration_;
        ev.points = moves_.assigned;
        ev.faces = moves_.assigned_to;
        listener_->on_event(ev);
    }
    if (!moves_.discarded.empty()) {
        PointsDiscardedEvent ev;
        ev.iteration = iteration_;
        ev.points = moves_.discarded;
        listener_->on_event(ev);
    }
    if (!moves_.coplanar.empty()) {
        PointsCoplanarEvent ev;
        ev.iteration = iteration_;
        ev.points = moves_.coplanar;
        ev.faces = moves_.coplanar_to;
        listener_->on_event(ev);
    }
    moves_.assigned.clear();
    moves_.assigned_to.clear();
    moves_.discarded.clear();
    moves_.coplanar.clear();
    moves_.coplanar_to.clear();
}

// ---- a 3-D run -------------------------------------------------------------------------------

void Narrator::tell_simplex(const HalfEdgeMesh& mesh, std::span<const int> faces, const SimplexSearch& search) {
    to_ids(mesh, faces, ids_);
    face_vertices_.clear();
    append_polygons(mesh, faces, face_vertices_);
    InitialSimplexEvent ev;
    ev.points = search.extremes;
    ev.pair_distance = search.pair_distance;
    ev.line_distance = search.line_distance;
    ev.plane_distance = search.plane_distance;
    ev.faces = ids_;
    ev.face_vertices = face_vertices_;
    ev.tolerance = search.tolerance;
    listener_->on_event(ev);
}

// The visible faces' ids are also the faces the cone deletes.
void Narrator::tell_visible(const HalfEdgeMesh& mesh, std::span<const int> faces, std::span<const double> distances) {
    to_ids(mesh, faces, deleted_ids_);
    VisibleFacesEvent ev;
    ev.iteration = iteration_;
    ev.faces = deleted_ids_;
    ev.distances = distances;
    listener_->on_event(ev);
}

void Narrator::tell_horizon(const HalfEdgeMesh& mesh, std::span<const int> horizon, std::span<const int> visible,
                            const Vec3& apex) {
    horizon_.clear();
    for (int h : horizon) {
        // The walk's test again, the same arithmetic on the same plane: the same bits (the core
        // is built with -ffp-contract=off, so neither call is fused differently).
        const int across = mesh.twin_face(h);
        horizon_.push_back({mesh.tail(h), mesh.head(h), id_of(mesh, mesh.edges[h].face), id_of(mesh, across),
                            mesh.faces[across].plane.distance(apex)});
    }
    HorizonEvent ev;
    ev.iteration = iteration_;
    ev.edges = horizon_;
    listener_->on_event(ev);
    note_inside_horizon(mesh, horizon, visible);
}

// Vertices of the visible region that are not on the horizon leave the hull, in ascending
// order. A per-point stamp marks the horizon, then each removed vertex once.
void Narrator::note_inside_horizon(const HalfEdgeMesh& mesh, std::span<const int> horizon,
                                   std::span<const int> visible) {
    removed_.clear();
    if (vertex_stamp_.empty()) vertex_stamp_.assign(point_count_, 0);
    const int on_horizon = ++stamp_, taken = ++stamp_;
    for (int h : horizon) vertex_stamp_[mesh.tail(h)] = on_horizon;
    for (int f : visible) {
        int e0 = mesh.faces[f].edge, e = e0;
        do {
            int v = mesh.edges[e].vert;
            if (vertex_stamp_[v] != on_horizon && vertex_stamp_[v] != taken) {
                vertex_stamp_[v] = taken;
                removed_.push_back(v);
            }
            e = mesh.edges[e].next;
        } while (e != e0);
    }
    std::sort(removed_.begin(), removed_.end());
}

void Narrator::tell_cone(const HalfEdgeMesh& mesh, std::span<const int> faces, int apex) {
    to_ids(mesh, faces, ids_);
    face_vertices_.clear();
    append_polygons(mesh, faces, face_vertices_);
    NewFacesEvent ev;
    ev.iteration = iteration_;
    ev.apex = apex;
    ev.faces = ids_;
    ev.face_vertices = face_vertices_;
    ev.deleted_faces = deleted_ids_;
    ev.removed_vertices = removed_;
    listener_->on_event(ev);
}

void Narrator::tell_inverted(const HalfEdgeMesh& mesh, int face, double reference_distance, int neighbor) {
    InvertedFaceEvent ev;
    ev.iteration = iteration_;
    ev.face = mesh.faces[face].id;
    ev.reference_distance = reference_distance;
    ev.area = mesh.faces[face].area;
    ev.neighbor = id_of(mesh, neighbor);
    listener_->on_event(ev);
}

void Narrator::tell_merge(const HalfEdgeMesh& mesh, int face, int absorbed_id, MergeReason reason, double distance,
                          double tolerance, std::span<const int> also_absorbed_ids,
                          std::span<const int> removed_vertices) {
    polygon_.clear();
    const int one[1] = {face};
    append_polygons(mesh, one, polygon_);
    MergeEvent ev;
    ev.iteration = iteration_;
    ev.face = mesh.faces[face].id;
    ev.absorbed = absorbed_id;
    ev.reason = reason;
    ev.distance = distance;
    ev.tolerance = tolerance;
    ev.also_absorbed = also_absorbed_ids;
    ev.polygon = polygon_;
    ev.removed_vertices = removed_vertices;
    listener_->on_event(ev);
}

void Narrator::tell_done(const HalfEdgeMesh& mesh, int iterations, int merges, int repairs, double tolerance) {
    int faces = 0, half_edges = 0, vertices = 0;
    std::vector<char> seen(point_count_, 0);
    for (const HalfEdge& e : mesh.edges) {
        if (e.face == kNone) continue;
        ++half_edges;
        if (!seen[e.vert]) { seen[e.vert] = 1; ++vertices; }
    }
    for (const Face& f : mesh.faces) faces += f.state == FaceState::Live;
    DoneEvent ev;
    ev.iterations = iterations;
    ev.vertices = vertices;
    ev.faces = faces;
    ev.edges = half_edges / 2;
    ev.merges = merges;
    ev.inverted_repairs = repairs;
    ev.tolerance = tolerance;
    listener_->on_event(ev);
}

// ---- a 2-D run -------------------------------------------------------------------------------

void Narrator::tell_triangle(const int (&triangle)[3], const SimplexSearch& search) {
    tell_pending_dimension();
    const int ids[3] = {0, 1, 2};
    const int verts[6] = {triangle[0], triangle[1], triangle[1], triangle[2], triangle[2], triangle[0]};
    InitialSimplexEvent ev;
    ev.points = search.extremes;
    ev.pair_distance = search.pair_distance;
    ev.line_distance = search.line_distance;
    ev.faces = ids;
    ev.face_vertices = verts;
    ev.tolerance = search.tolerance;
    listener_->on_event(ev);
}

// A 2-D horizon is its two end vertices (events.hpp); the chain's edges are deleted by the
// edges built next.
void Narrator::tell_chain(std::span<const int> ids, std::span<const double> distances, const ChainEnd (&ends)[2]) {
    deleted_ids_.assign(ids.begin(), ids.end());
    VisibleFacesEvent vis;
    vis.iteration = iteration_;
    vis.faces = deleted_ids_;
    vis.distances = distances;
    listener_->on_event(vis);
    HorizonEdge horizon[2];
    for (int k = 0; k < 2; ++k)
        horizon[k] = {ends[k].vertex, ends[k].vertex, ends[k].inside_id, ends[k].outside_id, ends[k].outside_distance};
    HorizonEvent hor;
    hor.iteration = iteration_;
    hor.edges = horizon;
    listener_->on_event(hor);
}

void Narrator::tell_edges(int apex, const int (&ids)[2], const int (&vertices)[4],
                          std::span<const int> removed_vertices) {
    NewFacesEvent ev;
    ev.iteration = iteration_;
    ev.apex = apex;
    ev.faces = ids;
    ev.face_vertices = vertices;
    ev.deleted_faces = deleted_ids_;
    ev.removed_vertices = removed_vertices;
    listener_->on_event(ev);
}

void Narrator::tell_edge_merge(int survivor_id, const int (&polygon)[2], int absorbed_id, int vertex,
                               MergeReason reason, double distance, double tolerance) {
    const int removed[1] = {vertex};
    MergeEvent ev;
    ev.iteration = iteration_;
    ev.face = survivor_id;
    ev.absorbed = absorbed_id;
    ev.reason = reason;
    ev.distance = distance;
    ev.tolerance = tolerance;
    ev.polygon = polygon;
    ev.removed_vertices = removed;
    listener_->on_event(ev);
}

void Narrator::tell_polygon_done(int iterations, int vertices, int merges, double tolerance) {
    DoneEvent ev;
    ev.iterations = iterations;
    ev.vertices = vertices;
    ev.faces = vertices;
    ev.edges = vertices;
    ev.merges = merges;
    ev.tolerance = tolerance;
    listener_->on_event(ev);
}

}  // namespace hullscope::detail
