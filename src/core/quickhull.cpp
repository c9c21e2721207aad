// One iteration of the 3-D QuickHull (the extreme point, the faces that see it, their horizon;
// the cone and the merges are in mesh_surgery.cpp and face_merging.cpp), the end of a run, the
// hull written out, and QuickHull3D's public methods.

#include "hullscope/quickhull.hpp"

#include <algorithm>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>

#include "mesh_to_hull.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

const char* hull_status_name(HullStatus status) {
    switch (status) {
        case HullStatus::Ok: return "ok";
        case HullStatus::TooFewPoints: return "too_few_points";
        case HullStatus::Invalid: return "invalid";
        case HullStatus::Failed: return "failed";
    }
    return "unknown";
}

const char* hull_stop_name(HullStop stop) {
    return stop == HullStop::VertexLimit ? "vertex_limit" : "complete";
}

bool QuickHull3D::Impl::step() {
    if (finished) return false;
    const int start_face = queue.pick(mesh, lists);
    if (start_face == kNone) {
        finish();
        return false;
    }
    if (max_vertices > 0 && live_vertices() >= max_vertices) {
        stop = HullStop::VertexLimit;
        finish();
        return false;
    }
    ++iteration;
    Face& sf = mesh.faces[start_face];
    auto& slist = lists[sf.conflict];
    const int ep = slist[sf.farthest];
    const double ep_distance = sf.farthest_distance;
    slist[sf.farthest] = slist.back();
    slist.pop_back();
    const Vec3 apex = pts[ep];
    narrate.extreme_point_picked(iteration, sf.id, ep, ep_distance);

    find_visible(start_face, apex);
    if (!find_horizon(apex)) return false;
    build_cone(ep, apex);
    repair_inverted();
    merge_new_faces();
    if (finished) return false;
    reassign_orphans();
    recheck_coplanar_beside_cone();
    return true;
}

// Depth-first walk from the start face over faces that see the point.
void QuickHull3D::Impl::find_visible(int start_face, Vec3 p) {
    visible.clear();
    visible_dist.clear();
    ++visit_stamp;
    mesh.faces[start_face].visit = visit_stamp;
    mesh.faces[start_face].state = FaceState::Visible;
    stack.clear();
    stack.push_back(start_face);
    visible_dist.push_back(mesh.faces[start_face].plane.distance(p));
    visible.push_back(start_face);
    while (!stack.empty()) {
        int f = stack.back();
        stack.pop_back();
        int e0 = mesh.faces[f].edge, e = e0;
        do {
            int g = mesh.twin_face(e);
            Face& gf = mesh.faces[g];
            if (gf.visit != visit_stamp) {
                gf.visit = visit_stamp;
                double d = gf.plane.distance(p);
                if (d > eps) {
                    gf.state = FaceState::Visible;
                    visible.push_back(g);
                    visible_dist.push_back(d);
                    stack.push_back(g);
                }
            }
            e = mesh.edges[e].next;
        } while (e != e0);
    }
    narrate.visible_faces_found(mesh, visible, visible_dist);
}

// The boundary of the visible region as one loop, in the visible faces' edge direction.
// p: the extreme point, whose distances above the faces across are told to a listener.
bool QuickHull3D::Impl::find_horizon(Vec3 p) {
    horizon.clear();
    int first = kNone, boundary = 0;
    for (int f : visible) {
        int e0 = mesh.faces[f].edge, e = e0;
        do {
            const int across = mesh.twin_face(e);
            if (mesh.faces[across].state != FaceState::Visible) {
                if (first == kNone) first = e;
                ++boundary;
                // The cone's planes read this point soon, and the merge test the face
                // across (its centroid and area, in its second cache line); on a large hull
                // both are far apart in memory (the misses were a fifth of step() on a sphere).
                __builtin_prefetch(&pts[mesh.tail(e)]);
                __builtin_prefetch(&mesh.faces[across].centroid);
            }
            e = mesh.edges[e].next;
        } while (e != e0);
    }
    if (first == kNone) {
        fail("every face sees the extreme point");
        return false;
    }
    int e = first;
    do {
        horizon.push_back(e);
        if (static_cast<int>(horizon.size()) > boundary) break;
        // The next boundary edge leaves this edge's head: turn through visible faces.
        int c = mesh.edges[e].next;
        while (mesh.faces[mesh.twin_face(c)].state == FaceState::Visible)
            c = mesh.edges[mesh.edges[c].twin].next;
        e = c;
    } while (e != first);
    if (static_cast<int>(horizon.size()) != boundary || !horizon_is_simple()) {
        fail("the faces that see the extreme point do not form a disc (the horizon has " +
             std::to_string(boundary) + " edges but its loop " +
             std::to_string(horizon.size()) + ")");
        return false;
    }
    shallow_horizon = false;
    for (int h : horizon)
        shallow_horizon = shallow_horizon || shallow(mesh.edges[h].face, mesh.twin_face(h));
    narrate.horizon_found(mesh, horizon, visible, p);
    return true;
}

// No vertex twice on the loop: a pinched horizon would give the cone a non-manifold apex.
bool QuickHull3D::Impl::horizon_is_simple() {
    const std::size_t h = horizon.size();
    if (h <= 16) {  // most horizons: every pair, cheaper than sorting
        int tails[16];
        for (std::size_t i = 0; i < h; ++i) tails[i] = mesh.tail(horizon[i]);
        bool repeated = false;
        for (std::size_t i = 0; i < h; ++i)
            for (std::size_t j = i + 1; j < h; ++j) repeated |= tails[i] == tails[j];
        return !repeated;
    }
    horizon_tails.clear();
    for (int edge : horizon) horizon_tails.push_back(mesh.tail(edge));
    std::sort(horizon_tails.begin(), horizon_tails.end());
    return std::adjacent_find(horizon_tails.begin(), horizon_tails.end()) == horizon_tails.end();
}

void QuickHull3D::Impl::finish() {
    finished = true;
    std::vector<int> outside, outside_faces;
    if (stop == HullStop::VertexLimit) measure_points_left_outside(outside, outside_faces);
    narrate.done(mesh, iteration, merges, repairs, eps, outside, outside_faces);
}

void QuickHull3D::Impl::fail(const std::string& why) {
    status = HullStatus::Failed;
    message = "the hull could not be kept consistent at iteration " + std::to_string(iteration) + ": " + why;
    finished = true;
}

// Forgets the previous run but keeps the capacity of the big buffers (the conflict-list pool,
// the mesh, the per-point slots, the recorded moves): a caller building many hulls with one
// QuickHull3D then stops paying the kernel for fresh pages on every build (page faults were
// about 15% of perf's samples of a repeated 10^6-point cube build). Lists come back out of the
// pool in the order a fresh run takes.
void QuickHull3D::Impl::reset() {
    detail::ConflictLists pool = std::move(lists);
    HalfEdgeMesh kept_mesh = std::move(mesh);
    detail::Scratch<int> kept_target = std::move(target);
    detail::Narrator kept_narrator = std::move(narrate);  // its start() keeps the moves only
    *this = Impl{};
    narrate = std::move(kept_narrator);
    lists = std::move(pool);
    lists.restart();
    mesh = std::move(kept_mesh);
    mesh.clear();
    target = std::move(kept_target);
}

// The hull as it stands. `consume` (build()): the working memory is freed first and the mesh
// handed back as the hull is written (see mesh_to_hull), which ends the run.
Hull QuickHull3D::Impl::make_hull(bool consume) {
    Hull h;
    h.status = status;
    h.message = message;
    h.dimension = dimension;
    h.tolerance = eps;
    h.tolerance_raised_from = thin_slab_tolerance;
    h.iterations = iteration;
    h.merges = merges;
    h.inverted_repairs = repairs;
    h.stop = stop;
    h.outside_points = outside_points;
    h.max_error = max_error;
    h.max_error_point = max_error_point;
    h.fallback = fallback;
    std::copy(std::begin(extents), std::end(extents), h.extents);
    h.dropped_axis = dropped_axis;
    if (consume) release_working_memory();
    if (status != HullStatus::Ok) return h;
    if (dimension < 3) {
        flat_hull(h);
        return h;
    }
    detail::mesh_to_hull(mesh, pts, consume, h);
    return h;
}

// Everything but the mesh and the run's results: conflict lists, queues, scratch. The recorded
// moves keep their capacity for the next run (see Narrator::start).
void QuickHull3D::Impl::release_working_memory() {
    auto free = [](auto&... held) { ((held = std::remove_reference_t<decltype(held)>()), ...); };
    free(target, orphans, refit_scratch, requeued, mesh.free_edges, mesh.free_faces);
    lists.free_memory();
    queue.free_memory();
    narrate.release_working_memory();
}

QuickHull3D::QuickHull3D() : impl_(std::make_unique<Impl>()) {}
QuickHull3D::~QuickHull3D() = default;

Hull QuickHull3D::build(std::span<const Vec3> points, const HullOptions& options,
                        HullListener* listener) {
    if (start(points, options, listener) == HullStatus::Ok)
        while (step()) {}
    return impl_->make_hull(true);
}

HullStatus QuickHull3D::start(std::span<const Vec3> points, const HullOptions& options,
                              HullListener* listener) {
    return impl_->start(points, options, listener);
}
bool QuickHull3D::step() { return impl_->step(); }
Hull QuickHull3D::hull() const { return impl_->make_hull(false); }
const HalfEdgeMesh& QuickHull3D::mesh() const { return impl_->mesh; }
std::span<const Vec3> QuickHull3D::points() const { return impl_->pts; }
double QuickHull3D::tolerance() const { return impl_->eps; }
int QuickHull3D::iteration() const { return impl_->iteration; }
HullStatus QuickHull3D::status() const { return impl_->status; }
Vec3 QuickHull3D::reference_point() const { return impl_->reference; }

std::vector<int> QuickHull3D::conflict_points(int face) const {
    std::vector<int> out;
    const auto& faces = impl_->mesh.faces;
    if (face < 0 || face >= static_cast<int>(faces.size())) return out;
    int l = faces[face].conflict;
    if (faces[face].state != FaceState::Live || l == kNone) return out;
    out.assign(impl_->lists[l].begin(), impl_->lists[l].end());
    return out;
}

}  // namespace hullscope
