#include "hull_editor.hpp"

#include <array>
#include <cmath>
#include <variant>

namespace hullscope::ui {

namespace {

// A finished hull as a replay of a few events: the run's facts, its faces made at once, its
// vertices and the other points given their status.
struct HullEvents {
    EventLog log;
    void dimension(double tolerance) {
        DimensionEvent d;
        d.dimension = 3;
        d.tolerance = tolerance;
        log.on_event(d);
    }
    // The hull's faces as face ids from `first_face`, in point indices hull.vertices[v] + base.
    int faces(const Hull& hull, int base, int first_face) {
        std::vector<int> ids, sizes, vertices;
        std::vector<Plane> planes;
        for (const HullFace& f : hull.faces) {
            ids.push_back(first_face++);
            sizes.push_back(static_cast<int>(f.vertices.size()));
            for (int v : f.vertices) vertices.push_back(hull.vertices[static_cast<std::size_t>(v)] + base);
            planes.push_back(f.plane);
        }
        FacesCreatedEvent e;
        e.faces = ids, e.sizes = sizes, e.vertices = vertices, e.planes = planes;
        if (!ids.empty()) log.on_event(e);
        return first_face;
    }
    void status(std::span<const int> points, PointStatus status) {
        if (points.empty()) return;
        PointsMovedEvent e;
        e.status = status;
        e.points = points;
        log.on_event(e);
    }
    void stage(int number) {
        StageEvent s;
        s.kind = StageKind::Iteration;
        s.number = number;
        s.label = "piece";
        log.on_event(s);
    }
};

Vec3 mean(std::span<const Vec3> v) {
    Vec3 sum{0, 0, 0};
    for (const Vec3& p : v) sum = sum + p;
    return v.empty() ? sum : sum * (1.0 / static_cast<double>(v.size()));
}

}  // namespace

HullEditor::HullEditor(std::span<const Vec3> points, const HullOptions& options)
    : input_(points.begin(), points.end()), options_(options) {
    options_.max_vertices = 0;
    if (options_.tolerance <= 0 && !input_.empty()) options_.tolerance = derived_tolerance(input_);
    hull_ = std::make_unique<EditableHull>(input_, options_, &log_);
}

HullEditor::~HullEditor() = default;

int HullEditor::add(Vec3 p) {
    ++edits_;
    return hull_->add(p);
}

bool HullEditor::remove(int id) {
    if (!hull_->contains(id)) return false;
    ++edits_;
    return hull_->remove(id);
}

int HullEditor::move(int id, Vec3 p) {
    if (!hull_->contains(id)) return -1;
    ++edits_;
    return hull_->move(id, p);
}

std::vector<int> HullEditor::merge(std::span<const Vec3> points) {
    if (points.empty()) return {};
    ++edits_;
    return hull_->merge(points);
}

std::unique_ptr<Replay> HullEditor::replay() const {
    EventLog copy;
    for (const Event& e : log_.events()) copy.on_event(e);
    return std::make_unique<Replay>(input_, std::move(copy));
}

std::unique_ptr<Replay> HullEditor::moved_preview(int id, Vec3 p) const {
    const int n = hull_->id_count();
    std::vector<Vec3> by_id(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) by_id[static_cast<std::size_t>(i)] = hull_->position(i);
    if (id >= 0 && id < n) by_id[static_cast<std::size_t>(id)] = p;
    const std::vector<int> live = hull_->ids();
    std::vector<Vec3> at;
    at.reserve(live.size());
    for (int i : live) at.push_back(by_id[static_cast<std::size_t>(i)]);
    QuickHull3D builder;
    Hull hull = builder.build(at, options_);
    for (int& v : hull.vertices) v = live[static_cast<std::size_t>(v)];  // builder indices to ids
    HullEvents ev;
    ev.dimension(options_.tolerance);
    ev.faces(hull, 0, 0);
    std::vector<char> is_vertex(static_cast<std::size_t>(n), 0), is_live(static_cast<std::size_t>(n), 0);
    for (int v : hull.vertices) is_vertex[static_cast<std::size_t>(v)] = 1;
    for (int i : live) is_live[static_cast<std::size_t>(i)] = 1;
    std::vector<int> vertices, interior, removed;
    for (int i = 0; i < n; ++i)
        (is_vertex[static_cast<std::size_t>(i)] ? vertices : is_live[static_cast<std::size_t>(i)] ? interior : removed)
            .push_back(i);
    ev.status(vertices, PointStatus::Vertex);
    ev.status(interior, PointStatus::Interior);
    ev.status(removed, PointStatus::Removed);
    // Input points only: the ids past the input are given as the replay's points directly.
    auto replay = std::make_unique<Replay>(std::move(by_id), std::move(ev.log));
    replay->seek(replay->step_count() - 1);
    return replay;
}

std::vector<HullPiece> HullEditor::pieces(std::vector<std::vector<Vec3>> sets) const {
    std::vector<HullPiece> out;
    for (std::vector<Vec3>& set : sets) {
        HullPiece piece;
        piece.points = std::move(set);
        QuickHull3D builder;
        HullOptions o = options_;
        o.tolerance = 0;  // a piece's own, from its points (a cell far smaller than the hull)
        piece.hull = builder.build(piece.points, o);
        const Hull& hull = piece.hull;
        piece.status = hull.status;
        piece.vertices = hull.vertices.size();
        piece.faces = hull.faces.size();
        piece.centre = mean(hull.positions.empty() ? std::span<const Vec3>(piece.points) : std::span<const Vec3>(hull.positions));
        // Volume and area by fans from the centre.
        for (const HullFace& f : hull.faces) {
            const Vec3 a = hull.positions[static_cast<std::size_t>(f.vertices[0])];
            for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i) {
                const Vec3 b = hull.positions[static_cast<std::size_t>(f.vertices[i])];
                const Vec3 c = hull.positions[static_cast<std::size_t>(f.vertices[i + 1])];
                const Vec3 n = cross(b - a, c - a);
                piece.area += 0.5 * std::sqrt(dot(n, n));
                piece.volume += dot(a - piece.centre, n) / 6.0;
            }
        }
        out.push_back(std::move(piece));
    }
    return out;
}

std::vector<HullPiece> HullEditor::split(Vec3 normal, double d) const {
    std::array<std::vector<Vec3>, 2> sides = hull_->split_points(normal, d);
    return pieces({std::move(sides[0]), std::move(sides[1])});
}

std::vector<HullPiece> HullEditor::fracture(int count, std::uint64_t seed) const {
    return pieces(hull_->fracture_points(count, seed));
}

std::unique_ptr<Replay> pieces_replay(std::span<const HullPiece> pieces, double spread, double tolerance,
                                      std::vector<int>* face_piece) {
    std::vector<Vec3> centres;
    for (const HullPiece& p : pieces)
        if (!p.points.empty()) centres.push_back(p.centre);
    const Vec3 middle = mean(centres);
    std::vector<Vec3> points;
    HullEvents ev;
    ev.dimension(tolerance);
    int next_face = 0;
    if (face_piece) face_piece->clear();
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const HullPiece& piece = pieces[i];
        if (piece.points.empty()) continue;
        const Vec3 shift = (piece.centre - middle) * spread;
        const Hull& hull = piece.hull;
        const int base = static_cast<int>(points.size());
        for (const Vec3& p : piece.points) points.push_back(p + shift);
        ev.stage(static_cast<int>(i) + 1);
        // The planes moved with the piece: n·(x + shift) = d + n·shift.
        Hull moved = hull;
        for (HullFace& f : moved.faces) f.plane.offset += dot(f.plane.normal, shift);
        next_face = ev.faces(moved, base, next_face);
        if (face_piece) face_piece->resize(static_cast<std::size_t>(next_face), static_cast<int>(i));
        std::vector<int> vertices, interior;
        std::vector<char> is_vertex(piece.points.size(), 0);
        for (int v : hull.vertices) is_vertex[static_cast<std::size_t>(v)] = 1;
        for (std::size_t k = 0; k < piece.points.size(); ++k)
            (is_vertex[k] ? vertices : interior).push_back(base + static_cast<int>(k));
        ev.status(vertices, PointStatus::Vertex);
        ev.status(interior, PointStatus::Interior);
    }
    auto replay = std::make_unique<Replay>(std::move(points), std::move(ev.log));
    replay->seek(replay->step_count() - 1);
    return replay;
}

namespace {
// An edit's stretch starts with its stage event (of kind Step): event k, which leads to step
// k + 1, so that step k is the end of what came before it.
bool starts_edit(const Event& e) {
    const auto* st = std::get_if<StageEvent>(&e);
    return st && st->kind == StageKind::Step;
}
}  // namespace

std::optional<std::size_t> step_before_edit(const Replay& replay, std::size_t step) {
    const EventLog::Events events = replay.events();
    for (std::size_t k = std::min(step, events.size()); k-- > 0;)  // ends k < step
        if (starts_edit(events[k])) return k;
    return std::nullopt;
}

std::optional<std::size_t> step_after_edit(const Replay& replay, std::size_t step) {
    const EventLog::Events events = replay.events();
    for (std::size_t k = step + 1; k < events.size(); ++k)  // ends k > step
        if (starts_edit(events[k])) return k;
    if (step + 1 < replay.step_count()) return replay.step_count() - 1;
    return std::nullopt;
}

bool ray_plane(Vec3 o, Vec3 u, Vec3 on, Vec3 n, Vec3* at) {
    const double along = dot(u, n);
    if (std::fabs(along) < 1e-12) return false;
    const double t = dot(on - o, n) / along;
    if (!(t > 0) || !std::isfinite(t)) return false;
    *at = o + u * t;
    return true;
}

}  // namespace hullscope::ui
