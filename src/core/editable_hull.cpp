// EditableHull (editable_hull.hpp): edits on the builder's state kept from a finished run, and
// the relay that tells the builder's events in the hull's ids.

#include "hullscope/editable_hull.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <random>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <variant>

#include "hullscope/event_fields.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

// ---- the builder's side -----------------------------------------------------------------------

void QuickHull3D::Impl::points_grew(std::span<const Vec3> points) {
    const int before = static_cast<int>(pts.size());
    pts = points;
    gone.resize(points.size(), 0);
    if (!edge_hint.empty()) edge_hint.resize(points.size(), kNone);
    if (!grid.empty())
        for (int p = before; p < static_cast<int>(points.size()); ++p) grid.insert(p, pts);
    narrate.points_grew(points);
    if (!requeued.empty()) requeued.resize(points.size(), 0);
}

int QuickHull3D::Impl::farthest_live_face(Vec3 p, double& distance) const {
    int best = kNone;
    distance = -std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(mesh.faces.size());
    for (int f = 0; f < n; ++f) {
        const Face& face = mesh.faces[f];
        if (!mesh.in_hull(f)) continue;
        const double d = face.plane.distance(p);
        if (d > distance) distance = d, best = f;
    }
    return best;
}

// Which of kDirectionCells cells of a cube's faces about the centre a direction falls in (its largest coordinate picks the cube face, the other two a square of it).
int QuickHull3D::Impl::direction_cell(Vec3 d) {
    const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    if (!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(az))) return 0;
    int face;
    double u, v, m;
    if (ax >= ay && ax >= az) face = d.x < 0, u = d.y, v = d.z, m = ax;
    else if (ay >= az) face = 2 + (d.y < 0), u = d.x, v = d.z, m = ay;
    else face = 4 + (d.z < 0), u = d.x, v = d.y, m = az;
    if (!(m > 0)) return 0;
    auto bin = [&](double c) {
        return std::clamp(static_cast<int>((c / m + 1) * 0.5 * kDirectionSide), 0, kDirectionSide - 1);
    };
    return (face * kDirectionSide + bin(u)) * kDirectionSide + bin(v);
}

// What edits look things up in, made after a full build so that no edit pays for it: the
// directions' faces, and the grid of the points for removals.
void QuickHull3D::Impl::prepare_edits() {
    // The centre: the mean of the faces' centroids, inside the hull, and near its middle (the
    // reference point, the simplex's, can lie near a side, which shrinks the ball to nothing).
    Vec3 sum{0, 0, 0};
    int faces = 0;
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
        if (mesh.in_hull(f)) sum += mesh.faces[f].centroid, ++faces;
    centre = faces > 0 ? sum * (1.0 / faces) : reference;
    inscribed = INFINITY;
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
        if (mesh.in_hull(f))
            inscribed = std::min(inscribed, -mesh.faces[f].plane.distance(centre));
    if (!(inscribed > 0)) inscribed = -1;
    index_directions();
    grid.reset(pts);
}

// Each cell of directions gets a live face whose centroid lies that way from the centre:
// where an add's walk starts, so that it is a few faces long at any size.
void QuickHull3D::Impl::index_directions() {
    direction_faces.assign(kDirectionCells, kNone);
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
        const Face& face = mesh.faces[f];
        if (mesh.in_hull(f))
            direction_faces[static_cast<std::size_t>(direction_cell(face.centroid - centre))] = f;
    }
}

// Where an added point goes, without looking at every face where that is safe: a point deep
// inside is inside (a ball about the centre that every plane keeps out: the hull only grows
// with adds, and a removal's lid planes lower its radius; the slack covers planes that merges
// refit within a few tolerances of their vertices); a point outside is found outside by a walk
// uphill in its distance, from the face kept for its direction. Else every face is looked at,
// and the point goes to the one it is farthest above, as the first sort of a build places it.
int QuickHull3D::Impl::locate(Vec3 p, double& distance) {
    const int n = static_cast<int>(mesh.faces.size());
    auto live = [&](int f) { return f >= 0 && f < n && mesh.in_hull(f); };
    distance = -std::numeric_limits<double>::infinity();
    if (inscribed > 0 && length(p - centre) < inscribed - 16 * eps) return kNone;
    const int cell = direction_faces.empty() ? -1 : direction_cell(p - centre);
    int f = cell >= 0 && live(direction_faces[static_cast<std::size_t>(cell)]) ? direction_faces[static_cast<std::size_t>(cell)]
                                                                                : walk_hint;
    if (!live(f))
        for (f = 0; f < n && !live(f); ++f) {}
    if (f >= n) return kNone;
    double d = mesh.faces[f].plane.distance(p);
    for (int steps = 0; d <= eps && steps < n; ++steps) {
        int best = kNone;
        double best_d = d;
        const int e0 = mesh.faces[f].edge;
        int e = e0;
        do {
            const int g = mesh.twin_face(e);
            const double dg = mesh.faces[g].plane.distance(p);
            if (dg > best_d) best_d = dg, best = g;
            e = mesh.edges[e].next;
        } while (e != e0);
        if (best == kNone) break;
        f = best, d = best_d;
    }
    walk_hint = f;
    if (cell >= 0) direction_faces[static_cast<std::size_t>(cell)] = f;
    if (d > eps) {
        distance = d;
        return f;
    }
    return farthest_live_face(p, distance);
}

void QuickHull3D::Impl::take_point(int p) {
    double d = 0;
    const int f = locate(pts[p], d);
    if (f == kNone) {
        narrate.point_inside(p);
        return;
    }
    Face& face = mesh.faces[f];
    if (d > eps) {
        if (face.conflict == kNone) face.conflict = lists.acquire(), face.farthest = kNone;
        lists[face.conflict].grow(1);
        push_outside(face, p, d);
        queue_face(f, lists[face.conflict].size());
    } else if (d > -eps) {
        if (face.coplanar == kNone) face.coplanar = lists.acquire();
        lists[face.coplanar].grow(1);
        lists[face.coplanar].push_back(p);
        narrate.point_coplanar(p, face.id);
    } else {
        narrate.point_inside(p);
    }
}

// The faces near p first (a merge hands coplanar points on without sorting them again, so the
// list may be a neighbour's), then every list.
void QuickHull3D::Impl::drop_coplanar(int p) {
    const int n = static_cast<int>(mesh.faces.size());
    for (const bool near_only : {true, false})
        for (int f = 0; f < n; ++f) {
            const Face& face = mesh.faces[f];
            if (!mesh.in_hull(f) || face.coplanar == kNone) continue;
            if (near_only != (std::fabs(face.plane.distance(pts[p])) <= 4 * eps)) continue;
            detail::PointList& list = lists[face.coplanar];
            for (std::size_t i = 0; i < list.size(); ++i)
                if (list[i] == p) {
                    list[i] = list.back();
                    list.pop_back();
                    return;
                }
        }
}

// ---- the relay --------------------------------------------------------------------------------

// Tells the builder's events to the hull's listener with point ids for builder indices and face
// ids offset past every id an earlier build used; keeps the live faces (for a rebuild's
// deletion) and drops what an edit tells itself (setup and finish stages, `done`; iteration
// stages while asked to).
class EditableHull::Relay final : public HullListener {
public:
    Relay(HullListener* out, const std::vector<int>& ids) : out_(out), ids_(ids) {}

    bool editing = false;          // the first build is over: setup and finish stages dropped
    bool drop_iterations = false;  // iteration stages dropped (a rebuild within one edit)
    bool drop_next_iteration = false;  // the next iteration stage dropped (an add's own)

    void on_event(const Event& e) override {
        std::visit([&](const auto& ev) { relay(ev); }, e);
    }
    // A rebuild starts: every live face is deleted, and the new build's ids come after all ids.
    void delete_all() {
        if (!live_.empty()) {
            std::vector<int> faces(live_.begin(), live_.end());
            std::sort(faces.begin(), faces.end());
            FacesDeletedEvent ev;
            ev.faces = faces;
            out_->on_event(Event{ev});
            live_.clear();
        }
        base_ = next_;
    }

private:
    int face(int f) {
        if (f < 0) return f;
        f += base_;
        next_ = std::max(next_, f + 1);
        return f;
    }
    int point(int p) const { return p < 0 ? p : ids_[static_cast<std::size_t>(p)]; }
    int map(int v, Ref ref) {
        switch (ref) {
            case Ref::Point:
            case Ref::PointOrNone: return point(v);
            case Ref::Face:
            case Ref::FaceOrNone:
            case Ref::NewFace: return face(v);
            case Ref::None: break;
        }
        return v;
    }
    template <class T> void remap(T& e) {
        for_each_field(e, [&](std::string_view, auto& member, Ref ref) {
            using M = std::remove_cvref_t<decltype(member)>;
            if constexpr (std::is_same_v<M, int>) {
                member = map(member, ref);
            } else if constexpr (std::is_same_v<M, std::span<const int>>) {
                if (ref == Ref::None) return;
                std::vector<int>& b = ints_.emplace_back(member.begin(), member.end());
                for (int& v : b) v = map(v, ref);
                member = b;
            } else if constexpr (std::is_same_v<M, std::span<const HorizonEdge>>) {
                std::vector<HorizonEdge>& b = edges_.emplace_back(member.begin(), member.end());
                for (HorizonEdge& h : b) remap(h);
                member = b;
            }
        });
    }
    template <class T> void relay(const T& ev) {
        if constexpr (std::is_same_v<T, DoneEvent>) {
            return;
        } else {
            if constexpr (std::is_same_v<T, StageEvent>) {
                if (editing && ev.kind != StageKind::Iteration) return;
                if (editing && ev.kind == StageKind::Iteration && (drop_iterations || drop_next_iteration)) {
                    drop_next_iteration = false;
                    return;
                }
            }
            T copy = ev;
            ints_.clear();
            edges_.clear();
            remap(copy);
            if constexpr (std::is_same_v<T, FacesCreatedEvent>) live_.insert(copy.faces.begin(), copy.faces.end());
            if constexpr (std::is_same_v<T, FacesDeletedEvent>)
                for (int f : copy.faces) live_.erase(f);
            out_->on_event(Event{copy});
        }
    }

    HullListener* out_;
    const std::vector<int>& ids_;
    int base_ = 0, next_ = 0;
    std::unordered_set<int> live_;
    std::deque<std::vector<int>> ints_;  // a deque: growing it moves no buffer a span points into
    std::deque<std::vector<HorizonEdge>> edges_;
};

// ---- the hull ---------------------------------------------------------------------------------

const char* edit_work_name(EditWork work) {
    switch (work) {
        case EditWork::None: return "none";
        case EditWork::Bookkeeping: return "bookkeeping";
        case EditWork::Incremental: return "incremental";
        case EditWork::Rebuild: return "rebuild";
    }
    return "unknown";
}

EditableHull::EditableHull(std::span<const Vec3> points, const HullOptions& options, HullListener* listener)
    : options_(options), listener_(listener), positions_(points.begin(), points.end()),
      builder_points_(points.begin(), points.end()) {
    options_.max_vertices = 0;
    const int n = static_cast<int>(points.size());
    slot_.resize(static_cast<std::size_t>(n));
    builder_ids_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) slot_[static_cast<std::size_t>(i)] = builder_ids_[static_cast<std::size_t>(i)] = i;
    // Room for a quarter more points, so that the first adds do not each copy every point.
    const std::size_t room = points.size() + points.size() / 4 + 64;
    positions_.reserve(room), builder_points_.reserve(room), slot_.reserve(room), builder_ids_.reserve(room);
    live_ = n;
    if (listener_) relay_ = std::make_unique<Relay>(listener_, builder_ids_);
    if (options_.tolerance <= 0 && n > 0) options_.tolerance = derived_tolerance(points);
    if (builder_.start(builder_points_, options_, relay_.get()) == HullStatus::Ok)
        while (builder_.step()) {}
    if (incremental()) builder_.impl_->prepare_edits();
    if (relay_) relay_->editing = true;
}

EditableHull::~EditableHull() = default;

bool EditableHull::incremental() const {
    const auto& im = *builder_.impl_;
    return im.status == HullStatus::Ok && im.dimension == 3 && im.finished;
}

void EditableHull::tell_step(const std::string& label) {
    StageEvent ev;
    ev.kind = StageKind::Step;
    ev.number = steps_;
    ev.label = label;
    listener_->on_event(Event{ev});
}

void EditableHull::told_added(std::span<const int> ids, std::span<const Vec3> at) {
    if (!listener_) return;
    PointsAddedEvent ev;
    ev.points = ids;
    ev.positions = at;
    listener_->on_event(Event{ev});
}

void EditableHull::told_removed(int id) {
    if (!listener_) return;
    const int one[1] = {id};
    PointsRemovedEvent ev;
    ev.points = one;
    listener_->on_event(Event{ev});
}

// The point leaves the set; true when that is done (a point that was no vertex, or a vertex whose
// hole was closed), false when the hull must be rebuilt.
bool EditableHull::take_out(int id) {
    const int b = slot_[static_cast<std::size_t>(id)];
    slot_[static_cast<std::size_t>(id)] = -1;
    --live_;
    if (!incremental()) return false;
    auto& im = *builder_.impl_;
    im.forget_point(b);
    if (im.edge_leaving(b) != kNone) return close_hole(b);
    im.drop_coplanar(b);
    return true;
}

// Only the vertex's hole is closed, on the kept state (vertex_removal.cpp), and the builder
// iterates on what that uncovered; false when it could not be done and the hull must be rebuilt.
bool EditableHull::close_hole(int b) {
    auto& im = *builder_.impl_;
    im.resume();
    if (!im.remove_vertex(b, lid_builder_)) return false;
    while (builder_.step()) {}
    if (im.status != HullStatus::Ok) return false;
    work_ = EditWork::Incremental;
    return true;
}

// The new builder points are sorted onto the hull and QuickHull iterates until none is outside.
void EditableHull::take_in(std::span<const int> builder_indices, bool one_iteration) {
    auto& im = *builder_.impl_;
    im.points_grew(builder_points_);
    im.resume();
    for (int b : builder_indices) im.take_point(b);
    im.narrate.points_sorted();
    if (relay_) relay_->drop_next_iteration = one_iteration;
    const int before = im.iteration;
    while (builder_.step()) {}
    if (relay_) relay_->drop_next_iteration = false;
    if (im.iteration > before) work_ = EditWork::Incremental;
    if (im.status != HullStatus::Ok) rebuild();
}

// A fresh build of the current points (ids kept), told as a whole build within the edit.
void EditableHull::rebuild() {
    builder_points_.clear();
    builder_ids_.clear();
    for (std::size_t id = 0; id < positions_.size(); ++id) {
        if (slot_[id] < 0) continue;
        slot_[id] = static_cast<int>(builder_points_.size());
        builder_points_.push_back(positions_[id]);
        builder_ids_.push_back(static_cast<int>(id));
    }
    if (options_.tolerance <= 0 && !builder_points_.empty()) options_.tolerance = derived_tolerance(builder_points_);
    if (relay_) {
        relay_->delete_all();
        relay_->drop_iterations = true;
    }
    if (builder_.start(builder_points_, options_, relay_.get()) == HullStatus::Ok)
        while (builder_.step()) {}
    if (incremental()) builder_.impl_->prepare_edits();
    if (relay_) relay_->drop_iterations = false;
    work_ = EditWork::Rebuild;
}

int EditableHull::add(Vec3 p) {
    const int id = static_cast<int>(positions_.size());
    positions_.push_back(p);
    slot_.push_back(static_cast<int>(builder_points_.size()));
    builder_points_.push_back(p);
    builder_ids_.push_back(id);
    ++live_;
    begin_step([&] { return "add point " + std::to_string(id); });
    const int ids[1] = {id};
    told_added(ids, std::span<const Vec3>(&p, 1));
    if (!incremental()) {
        rebuild();
        return id;
    }
    const int b[1] = {slot_.back()};
    take_in(b, true);
    return id;
}

bool EditableHull::remove(int id) {
    if (!contains(id)) {
        work_ = EditWork::None;
        return false;
    }
    begin_step([&] { return "remove point " + std::to_string(id); });
    told_removed(id);
    if (!take_out(id)) rebuild();
    return true;
}

int EditableHull::move(int id, Vec3 p) {
    if (!contains(id)) {
        work_ = EditWork::None;
        return -1;
    }
    const int to = static_cast<int>(positions_.size());
    begin_step([&] { return "move point " + std::to_string(id) + " to " + std::to_string(to); });
    told_removed(id);
    const bool kept = take_out(id);
    positions_.push_back(p);
    slot_.push_back(static_cast<int>(builder_points_.size()));
    builder_points_.push_back(p);
    builder_ids_.push_back(to);
    ++live_;
    const int ids[1] = {to};
    told_added(ids, std::span<const Vec3>(&p, 1));
    if (!kept) {
        rebuild();
        return to;
    }
    const int b[1] = {slot_.back()};
    take_in(b, true);
    return to;
}

std::vector<int> EditableHull::merge(std::span<const Vec3> points) {
    std::vector<int> ids, builder;
    const std::vector<Vec3> copy(points.begin(), points.end());  // points may be this hull's own
    for (const Vec3& p : copy) {
        ids.push_back(static_cast<int>(positions_.size()));
        builder.push_back(static_cast<int>(builder_points_.size()));
        positions_.push_back(p);
        slot_.push_back(builder.back());
        builder_points_.push_back(p);
        builder_ids_.push_back(ids.back());
        ++live_;
    }
    begin_step([&] { return "merge " + std::to_string(copy.size()) + (copy.size() == 1 ? " point" : " points"); });
    told_added(ids, copy);
    if (!incremental()) rebuild();
    else take_in(builder, false);
    return ids;
}

Hull EditableHull::hull() const {
    Hull h = builder_.hull();
    for (int& v : h.vertices) v = builder_ids_[static_cast<std::size_t>(v)];
    if (h.max_error_point >= 0) h.max_error_point = builder_ids_[static_cast<std::size_t>(h.max_error_point)];
    return h;
}

std::size_t EditableHull::vertex_count() const {
    if (!incremental()) return hull().vertices.size();
    return static_cast<std::size_t>(builder_.impl_->live_vertices());
}
std::size_t EditableHull::face_count() const {
    if (!incremental()) return hull().faces.size();
    const auto& mesh = builder_.impl_->mesh;
    return mesh.faces.size() - mesh.free_faces.size();
}

bool EditableHull::contains(int id) const {
    return id >= 0 && static_cast<std::size_t>(id) < slot_.size() && slot_[static_cast<std::size_t>(id)] >= 0;
}
int EditableHull::id_count() const { return static_cast<int>(positions_.size()); }
int EditableHull::point_count() const { return live_; }
Vec3 EditableHull::position(int id) const { return positions_[static_cast<std::size_t>(id)]; }
std::vector<int> EditableHull::ids() const {
    std::vector<int> out;
    for (std::size_t id = 0; id < slot_.size(); ++id)
        if (slot_[id] >= 0) out.push_back(static_cast<int>(id));
    return out;
}
std::vector<Vec3> EditableHull::points() const {
    std::vector<Vec3> out;
    for (std::size_t id = 0; id < slot_.size(); ++id)
        if (slot_[id] >= 0) out.push_back(positions_[id]);
    return out;
}
double EditableHull::tolerance() const { return builder_.tolerance(); }
HullStatus EditableHull::status() const { return builder_.status(); }
EditWork EditableHull::last_work() const { return work_; }

std::string EditableHull::check_bookkeeping() const {
    if (!incremental()) return "";
    const auto& im = *builder_.impl_;
    const std::size_t n = builder_points_.size();
    std::vector<int> lists_holding(n, 0);
    std::vector<char> vertex(n, 0);
    for (int e = 0; e < static_cast<int>(im.mesh.edges.size()); ++e)
        if (im.mesh.edges[e].face != kNone) vertex[static_cast<std::size_t>(im.mesh.edges[e].vert)] = 1;
    for (int f = 0; f < static_cast<int>(im.mesh.faces.size()); ++f) {
        const Face& face = im.mesh.faces[f];
        if (!im.mesh.in_hull(f)) continue;
        for (const int l : {face.conflict, face.coplanar})
            if (l != kNone)
                for (int p : im.lists[l]) ++lists_holding[static_cast<std::size_t>(p)];
    }
    for (std::size_t b = 0; b < n; ++b) {
        const int id = builder_ids_[b];
        const bool in_set = slot_[static_cast<std::size_t>(id)] == static_cast<int>(b);
        const std::string who = "point " + std::to_string(id);
        if (lists_holding[b] > 1) return who + " is in " + std::to_string(lists_holding[b]) + " lists";
        if (lists_holding[b] > 0 && !in_set) return who + " was removed but is in a list";
        if (lists_holding[b] > 0 && vertex[b]) return who + " is a vertex but is in a list";
        if (vertex[b] && !in_set) return who + " was removed but is a vertex";
    }
    return "";
}

void EditableHull::finish_narration() {
    if (!listener_) return;
    const Hull h = hull();
    StageEvent stage;
    stage.kind = StageKind::Finish;
    stage.number = builder_.iteration();
    listener_->on_event(Event{stage});
    DoneEvent done;
    done.iterations = h.iterations;
    done.vertices = static_cast<int>(h.vertices.size());
    done.faces = static_cast<int>(h.faces.size());
    done.edges = static_cast<int>(h.edge_count());
    done.merges = h.merges;
    done.inverted_repairs = h.inverted_repairs;
    done.tolerance = h.tolerance;
    listener_->on_event(Event{done});
}

// ---- pieces -----------------------------------------------------------------------------------

namespace {

// The points of a convex hull's vertex set on the side n·x <= d, with the points where its
// edges cross the plane. hull: the hull of `pts`.
std::vector<Vec3> clip(const Hull& hull, Vec3 n, double d, double eps) {
    std::vector<Vec3> out;
    for (const Vec3& p : hull.positions)
        if (dot(n, p) - d <= eps) out.push_back(p);
    for (const HullEdge& e : hull.edges) {
        const HullEdge& next = hull.edges[static_cast<std::size_t>(e.next)];
        const Vec3 a = hull.positions[static_cast<std::size_t>(e.vert)];
        const Vec3 b = hull.positions[static_cast<std::size_t>(next.vert)];
        const double da = dot(n, a) - d, db = dot(n, b) - d;
        if (!((da < -eps && db > eps))) continue;  // each crossing edge once: from below to above
        const double t = da / (da - db);
        out.push_back(a + (b - a) * t);
    }
    return out;
}

}  // namespace

std::array<std::vector<Vec3>, 2> EditableHull::split_points(Vec3 normal, double d) const {
    std::array<std::vector<Vec3>, 2> out;
    const double len = length(normal);
    if (!(len > 0)) return out;
    const Vec3 n{normal.x / len, normal.y / len, normal.z / len};
    d /= len;
    const Hull h = hull();
    const double eps = tolerance();
    for (std::size_t id = 0; id < slot_.size(); ++id) {
        if (slot_[id] < 0) continue;
        const double s = dot(n, positions_[id]) - d;
        if (s <= 0) out[0].push_back(positions_[id]);
        if (s >= 0) out[1].push_back(positions_[id]);
    }
    if (h.status != HullStatus::Ok || h.dimension < 3) return out;
    std::vector<Vec3> section;
    for (const HullEdge& e : h.edges) {
        const Vec3 a = h.positions[static_cast<std::size_t>(e.vert)];
        const Vec3 b = h.positions[static_cast<std::size_t>(h.edges[static_cast<std::size_t>(e.next)].vert)];
        const double da = dot(n, a) - d, db = dot(n, b) - d;
        if (!(da < -eps && db > eps)) continue;
        section.push_back(a + (b - a) * (da / (da - db)));
    }
    if (out[0].empty() || out[1].empty()) return out;  // the plane misses the hull
    for (auto& side : out) side.insert(side.end(), section.begin(), section.end());
    return out;
}

std::vector<std::vector<Vec3>> EditableHull::fracture_points(int count, std::uint64_t seed) const {
    std::vector<std::vector<Vec3>> cells;
    const Hull h = hull();
    if (count <= 0 || h.status != HullStatus::Ok || h.dimension < 3) return cells;
    // Seeds: uniform in the bounding box, kept when more than the tolerance inside every face.
    Vec3 lo = h.positions.front(), hi = lo;
    for (const Vec3& p : h.positions) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3> seeds;
    const double eps = tolerance();
    for (int tries = 0; static_cast<int>(seeds.size()) < count && tries < 1000 * count; ++tries) {
        const Vec3 s{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng), lo.z + (hi.z - lo.z) * u(rng)};
        if (std::all_of(h.faces.begin(), h.faces.end(), [&](const HullFace& f) { return f.plane.distance(s) < -eps; }))
            seeds.push_back(s);
    }
    HullOptions options;
    options.tolerance = eps;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        std::vector<Vec3> cell = h.positions;
        for (std::size_t j = 0; j < seeds.size() && !cell.empty(); ++j) {
            if (j == i) continue;
            // The bisector: points nearer seeds[i] than seeds[j] have n·x <= d.
            const Vec3 n = seeds[j] - seeds[i];
            const double d = dot(n, (seeds[i] + seeds[j]) * 0.5);
            const double len = length(n);
            if (!(len > 0)) continue;
            QuickHull3D qh;
            const Hull piece = qh.build(cell, options);
            if (piece.status != HullStatus::Ok || piece.dimension < 3) break;
            cell = clip(piece, Vec3{n.x / len, n.y / len, n.z / len}, d / len, eps);
        }
        cells.push_back(std::move(cell));
    }
    return cells;
}

}  // namespace hullscope
