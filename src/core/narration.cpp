#include "narration.hpp"

#include <algorithm>
#include <utility>

#include "hullscope/planes.hpp"

namespace hullscope::detail {

namespace {

int id_of(const HalfEdgeMesh& mesh, int slot) { return slot == kNone ? kNone : mesh.faces[slot].id; }

void to_ids(const HalfEdgeMesh& mesh, std::span<const int> slots, std::vector<int>& out) {
    out.clear();
    for (int f : slots) out.push_back(mesh.faces[f].id);
}

// Each face's corners, from its edge on, appended to vertices, its corner count to sizes and
// its plane to planes.
void append_faces(const HalfEdgeMesh& mesh, std::span<const int> faces, std::vector<int>& vertices,
                  std::vector<int>& sizes, std::vector<Plane>& planes) {
    for (int f : faces) {
        const std::size_t before = vertices.size();
        const int e0 = mesh.faces[f].edge;
        int e = e0;
        do { vertices.push_back(mesh.edges[e].vert); e = mesh.edges[e].next; } while (e != e0);
        sizes.push_back(static_cast<int>(vertices.size() - before));
        planes.push_back(mesh.faces[f].plane);
    }
}

DimensionEvent dimension_event(const DimensionFacts& facts) {
    DimensionEvent ev;
    ev.dimension = facts.dimension;
    ev.input_dimension = facts.input_dimension;
    ev.fallback = facts.fallback;
    ev.tolerance = facts.search.tolerance;
    ev.dropped_axis = facts.dropped_axis;
    ev.normal = facts.normal;
    return ev;
}

}  // namespace

// The recorded moves keep their capacity from run to run: they exist only with a listener,
// which keeps more than they do, and regrowing them made a logged build a fifth slower.
void Narrator::start(HullListener* listener, std::span<const Vec3> points) {
    PointMoves kept = std::move(moves_);
    *this = Narrator{};
    moves_ = std::move(kept);
    listener_ = listener;
    points_ = points;
    point_count_ = points.size();
}

void Narrator::release_working_memory() { vertex_stamp_ = {}; }

// ---- the pieces every event is told with ------------------------------------------------------

// Builder stages carry no label: readers name them from kind and number ("iteration 12").
void Narrator::tell_stage(StageKind kind, int number) {
    StageEvent ev;
    ev.kind = kind;
    ev.number = number;
    listener_->on_event(ev);
}

void Narrator::tell_search(const SimplexSearch& search) {
    SimplexSearchEvent ev;
    ev.points = search.extremes;
    ev.pair_distance = search.pair_distance;
    ev.line_distance = search.line_distance;
    ev.plane_distance = search.plane_distance;
    ev.tolerance = search.tolerance;
    listener_->on_event(ev);
}

void Narrator::tell_moved(PointStatus status, std::span<const int> points, std::span<const int> faces) {
    PointsMovedEvent ev;
    ev.status = status;
    ev.points = points;
    ev.faces = faces;
    listener_->on_event(ev);
}

// The faces (mesh slots) as they are now: polygons and the planes the builder gave them.
template <class PolygonEvent>
void Narrator::tell_polygons(std::span<const int> ids, std::span<const int> sizes, std::span<const int> vertices,
                             std::span<const Plane> planes) {
    PolygonEvent ev;
    ev.faces = ids;
    ev.sizes = sizes;
    ev.vertices = vertices;
    ev.planes = planes;
    listener_->on_event(ev);
}

template <class PolygonEvent> void Narrator::tell_polygons(const HalfEdgeMesh& mesh, std::span<const int> slots) {
    to_ids(mesh, slots, ids_);
    face_vertices_.clear(), sizes_.clear(), planes_.clear();
    append_faces(mesh, slots, face_vertices_, sizes_, planes_);
    tell_polygons<PolygonEvent>(ids_, sizes_, face_vertices_, planes_);
}

void Narrator::tell_deleted(std::span<const int> ids, int into) {
    FacesDeletedEvent ev;
    ev.faces = ids;
    ev.into = into;
    listener_->on_event(ev);
}

// A 2-D run's edges (tail, head pairs), with the lines its builder fits them (edge_plane).
void Narrator::tell_edges_created(std::span<const int> ids, std::span<const int> vertices) {
    sizes_.assign(ids.size(), 2);
    planes_.clear();
    for (std::size_t i = 0; i < ids.size(); ++i)
        planes_.push_back(edge_plane(points_[vertices[2 * i]], points_[vertices[2 * i + 1]], dropped_axis_));
    tell_polygons<FacesCreatedEvent>(ids, sizes_, vertices, planes_);
}

// ---- every run -------------------------------------------------------------------------------

void Narrator::tell_dimension(const DimensionFacts& facts) {
    tell_stage(StageKind::Setup, 0);
    tell_search(facts.search);
    listener_->on_event(dimension_event(facts));
}

void Narrator::keep_dimension(const DimensionFacts& facts) {
    pending_dimension_ = dimension_event(facts);
    pending_extremes_.assign(facts.search.extremes.begin(), facts.search.extremes.end());
    pending_search_ = facts.search;
    pending_search_.extremes = pending_extremes_;
    dimension_pending_ = search_pending_ = true;
}

void Narrator::keep_dimension(const DimensionEvent& event) {
    pending_dimension_ = event;
    dimension_pending_ = true;
    search_pending_ = false;
}

// The setup stage of a 2-D run: the pending dimension, with the search that found it.
void Narrator::tell_pending_dimension() {
    tell_stage(StageKind::Setup, 0);
    if (!dimension_pending_) return;
    dimension_pending_ = false;
    if (search_pending_) tell_search(pending_search_);
    listener_->on_event(pending_dimension_);
}

void Narrator::tell_fall_back(const DimensionFacts& facts, std::span<const int> hull_vertices) {
    dimension_pending_ = false;  // the 2-D run found no triangle
    tell_dimension(facts);
    if (!hull_vertices.empty()) tell_moved(PointStatus::Vertex, hull_vertices);
    // Every other point lies on the segment, or at the point, within the tolerance: inside.
    std::vector<char> vertex(point_count_, 0);
    for (int v : hull_vertices) vertex[static_cast<std::size_t>(v)] = 1;
    ids_.clear();
    for (std::size_t p = 0; p < point_count_; ++p)
        if (!vertex[p]) ids_.push_back(static_cast<int>(p));
    if (!ids_.empty()) tell_moved(PointStatus::Interior, ids_);
    tell_stage(StageKind::Finish, 0);
    DoneEvent done;
    done.vertices = static_cast<int>(hull_vertices.size());
    done.tolerance = facts.search.tolerance;
    listener_->on_event(done);
}

void Narrator::tell_extreme_point(int iteration, int face_id, int point, double distance) {
    tell_stage(StageKind::Iteration, iteration);
    ExtremePointEvent ev;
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
    if (dropped_axis_ >= 0)  // a 2-D run
        for (std::size_t i = 0; i < moves_.coplanar.size(); ++i) {
            const auto edge = static_cast<std::size_t>(moves_.coplanar_to[i]);
            if (edge >= collinear_.size()) collinear_.resize(edge + 1);
            collinear_[edge].push_back(moves_.coplanar[i]);
        }
    if (!moves_.assigned.empty()) tell_moved(PointStatus::Assigned, moves_.assigned, moves_.assigned_to);
    if (!moves_.discarded.empty()) tell_moved(PointStatus::Interior, moves_.discarded);
    if (!moves_.coplanar.empty()) tell_moved(PointStatus::Coplanar, moves_.coplanar, moves_.coplanar_to);
    moves_.assigned.clear();
    moves_.assigned_to.clear();
    moves_.discarded.clear();
    moves_.coplanar.clear();
    moves_.coplanar_to.clear();
}

// ---- a 3-D run -------------------------------------------------------------------------------

void Narrator::tell_simplex(const HalfEdgeMesh& mesh, std::span<const int> faces, const SimplexSearch& search) {
    tell_polygons<FacesCreatedEvent>(mesh, faces);
    tell_moved(PointStatus::Vertex, search.extremes.first(std::min<std::size_t>(4, search.extremes.size())));
}

// The visible faces' ids are also the faces the cone deletes.
void Narrator::tell_visible(const HalfEdgeMesh& mesh, std::span<const int> faces, std::span<const double> distances) {
    to_ids(mesh, faces, deleted_ids_);
    VisibleFacesEvent ev;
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

// The visible faces go, the cone comes, the apex is a vertex and what the horizon enclosed is
// inside. The visible faces' points are sorted (and told) after the merges.
void Narrator::tell_cone(const HalfEdgeMesh& mesh, std::span<const int> faces, int apex) {
    tell_deleted(deleted_ids_);
    tell_polygons<FacesCreatedEvent>(mesh, faces);
    const int vertex[1] = {apex};
    tell_moved(PointStatus::Vertex, vertex);
    if (!removed_.empty()) tell_moved(PointStatus::Interior, removed_);
}

void Narrator::tell_hole(std::span<const int> deleted_ids, const HalfEdgeMesh& mesh, std::span<const int> faces) {
    tell_deleted(deleted_ids);
    tell_polygons<FacesCreatedEvent>(mesh, faces);
}

void Narrator::tell_inverted(const HalfEdgeMesh& mesh, int face, const Vec3& reference, double reference_distance,
                             int neighbor) {
    InvertedFaceEvent ev;
    ev.face = mesh.faces[face].id;
    ev.reference = reference;
    ev.reference_distance = reference_distance;
    ev.area = mesh.faces[face].area;
    ev.neighbor = id_of(mesh, neighbor);
    listener_->on_event(ev);
}

// The decision, then what it did: the absorbed faces deleted; the survivor and the faces that
// lost a vertex to it reshaped; the points of those refitted sorted against their new planes;
// (the absorbed faces' coplanar points go to the survivor with their faces' deletion);
// the vertices between them inside.
void Narrator::tell_merge(const HalfEdgeMesh& mesh, int face, int absorbed_id, MergeReason reason, MergeRule rule,
                          double distance, double limit, std::span<const int> also_absorbed_ids,
                          std::span<const int> removed_vertices) {
    const int survivor = mesh.faces[face].id;
    MergeEvent ev;
    ev.face = survivor;
    ev.absorbed = absorbed_id;
    ev.also_absorbed = also_absorbed_ids;
    ev.reason = reason;
    ev.rule = rule;
    ev.distance = distance;
    ev.limit = limit;
    listener_->on_event(ev);

    ids_.assign(1, absorbed_id);
    ids_.insert(ids_.end(), also_absorbed_ids.begin(), also_absorbed_ids.end());
    tell_deleted(ids_, survivor);  // their coplanar points are the survivor's (ConflictLists::absorb)

    // A face may lose several vertices, or lose one and then be absorbed: each live one once.
    reshaped_.insert(reshaped_.begin(), face);
    std::sort(reshaped_.begin() + 1, reshaped_.end());
    reshaped_.erase(std::unique(reshaped_.begin() + 1, reshaped_.end()), reshaped_.end());
    std::erase_if(reshaped_, [&](int f) { return mesh.faces[f].state != FaceState::Live; });
    tell_polygons<FacesChangedEvent>(mesh, reshaped_);

    tell_moves();  // the points of faces refitted against their new planes
    if (!removed_vertices.empty()) tell_moved(PointStatus::Interior, removed_vertices);
}

void Narrator::tell_done(const HalfEdgeMesh& mesh, int iterations, int merges, int repairs, double tolerance,
                         std::span<const int> outside, std::span<const int> outside_face_ids) {
    int faces = 0, half_edges = 0, vertices = 0;
    std::vector<char> seen(point_count_, 0);
    for (const HalfEdge& e : mesh.edges) {
        if (e.face == kNone) continue;
        ++half_edges;
        if (!seen[e.vert]) { seen[e.vert] = 1; ++vertices; }
    }
    for (const Face& f : mesh.faces) faces += f.state == FaceState::Live;
    tell_stage(StageKind::Finish, iterations);
    if (!outside.empty()) tell_moved(PointStatus::Outside, outside, outside_face_ids);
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

// The setup (the dimension a 3-D builder found, if any), the 2-D run's own search, the
// triangle.
void Narrator::tell_triangle(const int (&triangle)[3], const SimplexSearch& search, int dropped_axis) {
    dropped_axis_ = dropped_axis;
    tell_pending_dimension();
    tell_search(search);
    const int ids[3] = {0, 1, 2};
    const int verts[6] = {triangle[0], triangle[1], triangle[1], triangle[2], triangle[2], triangle[0]};
    tell_edges_created(ids, verts);
    tell_moved(PointStatus::Vertex, triangle);
}

// A 2-D horizon is its two end vertices (events.hpp); the chain's edges are deleted by the
// edges built next.
void Narrator::tell_chain(std::span<const int> ids, std::span<const double> distances, const ChainEnd (&ends)[2]) {
    deleted_ids_.assign(ids.begin(), ids.end());
    VisibleFacesEvent vis;
    vis.faces = deleted_ids_;
    vis.distances = distances;
    listener_->on_event(vis);
    HorizonEdge horizon[2];
    for (int k = 0; k < 2; ++k)
        horizon[k] = {ends[k].vertex, ends[k].vertex, ends[k].inside_id, ends[k].outside_id, ends[k].outside_distance};
    HorizonEvent hor;
    hor.edges = horizon;
    listener_->on_event(hor);
}

void Narrator::tell_edges(int apex, const int (&ids)[2], const int (&vertices)[4],
                          std::span<const int> removed_vertices) {
    tell_deleted(deleted_ids_);
    tell_edges_created(ids, vertices);
    const int vertex[1] = {apex};
    tell_moved(PointStatus::Vertex, vertex);
    if (!removed_vertices.empty()) tell_moved(PointStatus::Interior, removed_vertices);
    // The visible edges' collinear points are inside the two new edges now.
    take_collinear(deleted_ids_, collinear_out_);
    if (!collinear_out_.empty()) tell_moved(PointStatus::Interior, collinear_out_);
}

// The collinear points told of the edges, into out; the edges keep none.
void Narrator::take_collinear(std::span<const int> edge_ids, std::vector<int>& out) {
    out.clear();
    for (int id : edge_ids) {
        const auto e = static_cast<std::size_t>(id);
        if (e >= collinear_.size()) continue;
        out.insert(out.end(), collinear_[e].begin(), collinear_[e].end());
        collinear_[e] = {};
    }
}

// In 2-D the test is the shared vertex against the chord of its neighbours (rule corner).
void Narrator::tell_edge_merge(int survivor_id, const int (&polygon)[2], int absorbed_id, int vertex,
                               MergeReason reason, double distance, double tolerance) {
    MergeEvent ev;
    ev.face = survivor_id;
    ev.absorbed = absorbed_id;
    ev.reason = reason;
    ev.rule = MergeRule::Corner;
    ev.distance = distance;
    ev.limit = tolerance;
    listener_->on_event(ev);
    const int gone[1] = {absorbed_id};
    tell_deleted(gone, survivor_id);
    const int face[1] = {survivor_id}, size[1] = {2};
    const Plane plane[1] = {edge_plane(points_[polygon[0]], points_[polygon[1]], dropped_axis_)};
    tell_polygons<FacesChangedEvent>(face, size, polygon, plane);
    // The absorbed edge's collinear points lie along the survivor now (faces_deleted `into`).
    take_collinear(gone, collinear_out_);
    if (!collinear_out_.empty()) {
        const auto survivor = static_cast<std::size_t>(survivor_id);
        if (survivor >= collinear_.size()) collinear_.resize(survivor + 1);
        auto& kept = collinear_[survivor];  // the survivor's now
        kept.insert(kept.end(), collinear_out_.begin(), collinear_out_.end());
    }
    const int removed[1] = {vertex};
    tell_moved(PointStatus::Interior, removed);
}

void Narrator::tell_polygon_done(int iterations, int vertices, int merges, double tolerance) {
    tell_stage(StageKind::Finish, iterations);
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
