#include "hullscope/run_diff.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <tuple>
#include <utility>
#include <variant>

#include "hullscope/event_fields.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/text.hpp"

namespace hullscope {

namespace {

// A point or face of B with no counterpart in A: never equal to an id of A, nor to -1 (none).
constexpr int kUnmapped = -2;

// "3, 7, 9" (at most eight, then "and N more").
std::string id_list(std::span<const int> ids) {
    std::string out;
    const std::size_t shown = std::min<std::size_t>(ids.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) {
        if (i) out += ", ";
        out += ids[i] == kUnmapped ? std::string("?") : std::to_string(ids[i]);
    }
    if (ids.size() > shown) out += " and " + std::to_string(ids.size() - shown) + " more";
    return out.empty() ? "none" : out;
}

// A polygon in A's ids with its smallest id first, the cyclic order kept (an edge of a 2-D run
// is directed, so it is not rotated).
std::vector<int> canonical(std::vector<int> polygon) {
    if (polygon.size() >= 3) std::rotate(polygon.begin(), std::min_element(polygon.begin(), polygon.end()), polygon.end());
    return polygon;
}

// The elements of sorted `one` that sorted `other` lacks (as multisets).
template <class T> std::vector<T> missing_from(const std::vector<T>& one, const std::vector<T>& other) {
    std::vector<T> out;
    std::set_difference(one.begin(), one.end(), other.begin(), other.end(), std::back_inserter(out));
    return out;
}

struct Finding {
    std::string what, detail;
};
using Verdict = std::optional<Finding>;

// The two runs' ids brought together: points by the map given, faces by the map made as faces
// are created.
class Matcher {
public:
    Matcher(std::span<const int> b_to_a) : b_to_a_(b_to_a) {}

    int point(int b) const {
        if (b < 0 || b_to_a_.empty()) return b;
        if (static_cast<std::size_t>(b) >= b_to_a_.size()) return kUnmapped;
        return b_to_a_[static_cast<std::size_t>(b)] >= 0 ? b_to_a_[static_cast<std::size_t>(b)] : kUnmapped;
    }
    int face(int b) const {
        if (b < 0) return b;
        const auto i = static_cast<std::size_t>(b);
        return i < face_.size() && face_[i] >= 0 ? face_[i] : kUnmapped;
    }
    void pair_faces(int a, int b) {
        if (b < 0) return;
        const auto i = static_cast<std::size_t>(b);
        if (i >= face_.size()) face_.resize(i + 1, -1);
        face_[i] = a;
    }
    std::vector<int> points(std::span<const int> b) const { return map(b, &Matcher::point); }
    std::vector<int> faces(std::span<const int> b) const { return map(b, &Matcher::face); }

private:
    std::vector<int> map(std::span<const int> b, int (Matcher::*fn)(int) const) const {
        std::vector<int> out;
        out.reserve(b.size());
        for (int x : b) out.push_back((this->*fn)(x));
        return out;
    }
    std::span<const int> b_to_a_;
    std::vector<int> face_;
};

std::vector<int> sorted(std::vector<int> v) {
    std::sort(v.begin(), v.end());
    return v;
}
std::vector<int> sorted(std::span<const int> v) { return sorted(std::vector<int>(v.begin(), v.end())); }

// "faces 3, 9 in A only; 12 in B only" for two sorted sets that differ.
std::string set_difference_text(const char* things, const std::vector<int>& a, const std::vector<int>& b) {
    const auto only_a = missing_from(a, b), only_b = missing_from(b, a);
    std::string out = std::string(things) + " " + std::to_string(a.size()) + " in A, " + std::to_string(b.size()) +
                      " in B";
    if (!only_a.empty()) out += "; " + id_list(only_a) + " in A only";
    if (!only_b.empty()) out += "; " + id_list(only_b) + " in B only";
    return out;
}

// The polygons of a faces_created or faces_changed event, each with its face, in A's ids.
template <class E> std::vector<std::pair<std::vector<int>, int>> polygons(const E& e, const Matcher* m) {
    std::vector<std::pair<std::vector<int>, int>> out;
    for_each_polygon(e, [&](std::size_t i, std::span<const int> polygon) {
        if (i >= e.faces.size()) return;
        std::vector<int> p = m ? m->points(polygon) : std::vector<int>(polygon.begin(), polygon.end());
        out.emplace_back(canonical(std::move(p)), e.faces[i]);
    });
    return out;
}

// One pair of events of the same type, A's and B's: nothing, or what differs.
class EventComparer {
public:
    explicit EventComparer(Matcher& m) : m_(m) {}

    Verdict operator()(const StageEvent& a, const StageEvent& b) const {
        if (a.kind == b.kind && a.number == b.number) return {};
        return Finding{"stage", "A begins " + stage_name(a) + ", B " + stage_name(b)};
    }
    Verdict operator()(const DimensionEvent& a, const DimensionEvent& b) const {
        if (a.dimension == b.dimension && a.fallback == b.fallback) return {};
        return Finding{"dimension", "A finds the input " + std::to_string(a.dimension) + "-dimensional (" +
                                        std::string(enum_name(a.fallback)) + "), B " + std::to_string(b.dimension) +
                                        "-dimensional (" + std::string(enum_name(b.fallback)) + ")"};
    }
    Verdict operator()(const DoneEvent& a, const DoneEvent& b) const {
        const auto counts = [](const DoneEvent& d) {
            return std::array<int, 6>{d.iterations, d.vertices, d.faces, d.edges, d.merges, d.inverted_repairs};
        };
        if (counts(a) == counts(b)) return {};
        const auto text = [](const DoneEvent& d) {
            return std::to_string(d.iterations) + " iterations, " + std::to_string(d.vertices) + " vertices, " +
                   std::to_string(d.faces) + " faces, " + std::to_string(d.merges) + " merges";
        };
        return Finding{"done", "A ends with " + text(a) + "; B with " + text(b)};
    }
    Verdict operator()(const SimplexSearchEvent& a, const SimplexSearchEvent& b) const {
        // Only the points whose extent passed the tolerance decided anything (of a flat input,
        // any point is farthest from the plane), and the farthest pair is a pair: which of its
        // ends comes first is no decision.
        const auto decided = [](const SimplexSearchEvent& e) {
            const std::size_t n = !(e.pair_distance > e.tolerance)   ? 0
                                  : !(e.line_distance > e.tolerance) ? 2
                                  : !(e.plane_distance > e.tolerance) ? 3
                                                                      : 4;
            return e.points.first(std::min(n, e.points.size()));
        };
        std::vector<int> pa(decided(a).begin(), decided(a).end()), pb = m_.points(decided(b));
        for (auto* p : {&pa, &pb})
            if (p->size() >= 2 && (*p)[0] > (*p)[1]) std::swap((*p)[0], (*p)[1]);
        if (pa == pb) return {};
        return Finding{"simplex_search", "A's simplex search picks points " + id_list(pa) + ", B's " + id_list(pb)};
    }
    Verdict operator()(const ExtremePointEvent& a, const ExtremePointEvent& b) const {
        if (a.point == m_.point(b.point) && a.face == m_.face(b.face)) return {};
        return Finding{"extreme_point", "another extreme point: A takes point " + std::to_string(a.point) +
                                            " above face " + std::to_string(a.face) + " (" + number_text(a.distance) +
                                            "), B takes point " + id_text(m_.point(b.point)) + " above face " +
                                            id_text(m_.face(b.face)) + " (" + number_text(b.distance) + ")"};
    }
    Verdict operator()(const VisibleFacesEvent& a, const VisibleFacesEvent& b) const {
        const auto sa = sorted(a.faces), sb = sorted(m_.faces(b.faces));
        if (sa == sb) return {};
        return Finding{"visible_faces", "another visible set: " + set_difference_text("faces", sa, sb)};
    }
    Verdict operator()(const HorizonEvent& a, const HorizonEvent& b) const {
        // The loop's edges, wherever each program starts it.
        std::vector<std::pair<int, int>> ea, eb;
        for (const HorizonEdge& e : a.edges) ea.emplace_back(e.tail, e.head);
        for (const HorizonEdge& e : b.edges) eb.emplace_back(m_.point(e.tail), m_.point(e.head));
        std::sort(ea.begin(), ea.end());
        std::sort(eb.begin(), eb.end());
        if (ea == eb) return {};
        std::string detail = "another horizon: " + plural(ea.size(), "edge", "edges") + " in A, " + std::to_string(eb.size()) +
                             " in B";
        const auto only_a = missing_from(ea, eb), only_b = missing_from(eb, ea);
        if (!only_a.empty())
            detail += "; edge " + id_text(only_a[0].first) + "-" + id_text(only_a[0].second) + " in A only";
        if (!only_b.empty())
            detail += "; edge " + id_text(only_b[0].first) + "-" + id_text(only_b[0].second) + " in B only";
        return Finding{"horizon", detail};
    }
    Verdict operator()(const MergeEvent& a, const MergeEvent& b) const {
        const auto also_a = sorted(a.also_absorbed), also_b = sorted(m_.faces(b.also_absorbed));
        if (a.face == m_.face(b.face) && a.absorbed == m_.face(b.absorbed) && also_a == also_b && a.reason == b.reason)
            return {};
        const auto text = [](int face, int absorbed, MergeReason reason) {
            return "face " + id_text(face) + " absorbs " + id_text(absorbed) + " (" + std::string(enum_name(reason)) +
                   ")";
        };
        return Finding{"merge", "another merge: in A " + text(a.face, a.absorbed, a.reason) + ", in B " +
                                    text(m_.face(b.face), m_.face(b.absorbed), b.reason)};
    }
    Verdict operator()(const InvertedFaceEvent& a, const InvertedFaceEvent& b) const {
        if (a.face == m_.face(b.face) && a.neighbor == m_.face(b.neighbor)) return {};
        return Finding{"inverted_face", "A repairs face " + id_text(a.face) + " into " + id_text(a.neighbor) +
                                            ", B face " + id_text(m_.face(b.face)) + " into " +
                                            id_text(m_.face(b.neighbor))};
    }
    // Faces made: the same polygons, whatever their ids; each of B's faces is then known by
    // A's id.
    Verdict operator()(const FacesCreatedEvent& a, const FacesCreatedEvent& b) const {
        auto pa = polygons(a, nullptr), pb = polygons(b, &m_);
        std::sort(pa.begin(), pa.end());
        std::sort(pb.begin(), pb.end());
        const auto same_polygon = [](const auto& x, const auto& y) { return x.first == y.first; };
        if (pa.size() == pb.size() && std::equal(pa.begin(), pa.end(), pb.begin(), same_polygon)) {
            for (std::size_t i = 0; i < pa.size(); ++i) m_.pair_faces(pa[i].second, pb[i].second);
            return {};
        }
        std::string detail = "another cone: A makes " + plural(pa.size(), "face", "faces") + ", B " + std::to_string(pb.size());
        const auto by_polygon = [](const auto& x, const auto& y) { return x.first < y.first; };
        std::vector<std::pair<std::vector<int>, int>> only_a, only_b;
        std::set_difference(pa.begin(), pa.end(), pb.begin(), pb.end(), std::back_inserter(only_a), by_polygon);
        std::set_difference(pb.begin(), pb.end(), pa.begin(), pa.end(), std::back_inserter(only_b), by_polygon);
        if (!only_a.empty())
            detail += "; A's face " + std::to_string(only_a[0].second) + " (points " + id_list(only_a[0].first) +
                      ") is not made by B";
        if (!only_b.empty())
            detail += "; B's face " + std::to_string(only_b[0].second) + " (points " + id_list(only_b[0].first) +
                      ") is not made by A";
        return Finding{"faces_created", detail};
    }
    Verdict operator()(const FacesChangedEvent& a, const FacesChangedEvent& b) const {
        auto pa = polygons(a, nullptr), pb = polygons(b, &m_);
        for (auto& [polygon, face] : pb) face = m_.face(face);
        const auto by_face = [](const auto& x, const auto& y) { return std::tie(x.second, x.first) < std::tie(y.second, y.first); };
        std::sort(pa.begin(), pa.end(), by_face);
        std::sort(pb.begin(), pb.end(), by_face);
        if (pa == pb) return {};
        std::vector<int> fa, fb;
        for (const auto& p : pa) fa.push_back(p.second);
        for (const auto& p : pb) fb.push_back(p.second);
        if (fa != fb) return Finding{"faces_changed", "other faces change: " + set_difference_text("faces", fa, fb)};
        for (std::size_t i = 0; i < pa.size(); ++i)
            if (pa[i].first != pb[i].first)
                return Finding{"faces_changed", "face " + std::to_string(pa[i].second) + " becomes points " +
                                                    id_list(pa[i].first) + " in A, " + id_list(pb[i].first) + " in B"};
        return {};
    }
    Verdict operator()(const FacesDeletedEvent& a, const FacesDeletedEvent& b) const {
        const auto sa = sorted(a.faces), sb = sorted(m_.faces(b.faces));
        if (sa == sb && a.into == m_.face(b.into)) return {};
        if (sa != sb) return Finding{"faces_deleted", "other faces deleted: " + set_difference_text("faces", sa, sb)};
        return Finding{"faces_deleted", "faces " + id_list(sa) + " go into face " + id_text(a.into) + " in A, " +
                                            id_text(m_.face(b.into)) + " in B"};
    }
    Verdict operator()(const PointsMovedEvent& a, const PointsMovedEvent& b) const {
        if (a.status != b.status)
            return Finding{"points_moved", "A makes points " + std::string(enum_name(a.status)) + ", B " +
                                               std::string(enum_name(b.status))};
        const auto pairs = [&](const PointsMovedEvent& e, bool mapped) {
            std::vector<std::pair<int, int>> out;
            for (std::size_t i = 0; i < e.points.size(); ++i) {
                const int p = mapped ? m_.point(e.points[i]) : e.points[i];
                const int f = i < e.faces.size() ? (mapped ? m_.face(e.faces[i]) : e.faces[i]) : -1;
                out.emplace_back(p, f);
            }
            std::sort(out.begin(), out.end());
            return out;
        };
        const auto pa = pairs(a, false), pb = pairs(b, true);
        if (pa == pb) return {};
        const std::string status(enum_name(a.status));
        std::string detail = plural(pa.size(), "point", "points") + " made " + status + " in A, " + std::to_string(pb.size()) +
                             " in B";
        const auto only_a = missing_from(pa, pb), only_b = missing_from(pb, pa);
        const auto where = [&](const std::pair<int, int>& x) {
            return "point " + id_text(x.first) + (x.second >= 0 || x.second == kUnmapped ? " (face " + id_text(x.second) + ")" : "");
        };
        if (!only_a.empty()) detail += "; " + where(only_a[0]) + " in A only";
        if (!only_b.empty()) detail += "; " + where(only_b[0]) + " in B only";
        return Finding{"points_moved", detail};
    }
    Verdict operator()(const PointsAddedEvent& a, const PointsAddedEvent& b) const {
        if (a.positions.size() == b.positions.size()) return {};
        return Finding{"points_added", "A adds " + plural(a.positions.size(), "point", "points") + ", B " +
                                           std::to_string(b.positions.size())};
    }
    Verdict operator()(const PointsRemovedEvent& a, const PointsRemovedEvent& b) const {
        const auto sa = sorted(a.points), sb = sorted(m_.points(b.points));
        if (sa == sb) return {};
        return Finding{"points_removed", "other points removed: " + set_difference_text("points", sa, sb)};
    }
    // Two types at one place: caught before the comparison.
    template <class A, class B> Verdict operator()(const A&, const B&) const { return Finding{"event", ""}; }

private:
    static std::string id_text(int id) { return id == kUnmapped ? std::string("?") : std::to_string(id); }
    Matcher& m_;
};

// Which event types a log uses, by alternative.
std::array<bool, kEventTypeCount> types_used(const EventLog& log) {
    std::array<bool, kEventTypeCount> used{};
    for (const Event& e : log.events()) used[e.index()] = true;
    return used;
}

// The run's tolerance: its dimension event's (or its done event's, for a stream without one).
double run_tolerance(const EventLog& log) {
    double t = 0;
    for (const Event& e : log.events()) {
        if (const auto* d = std::get_if<DimensionEvent>(&e)) return d->tolerance;
        if (const auto* d = std::get_if<DoneEvent>(&e)) t = d->tolerance;
    }
    return t;
}

// Walks one run's compared events, keeping the stage under way.
struct Cursor {
    EventLog::Events events;
    const std::array<bool, kEventTypeCount>& compared;
    std::size_t next = 0;  // index of the next event to look at
    int stage = 0;
    std::string stage_name = "setup";
    const Event* take() {
        while (next < events.size()) {
            const Event& e = events[next++];
            if (const auto* s = std::get_if<StageEvent>(&e)) stage = s->number, stage_name = hullscope::stage_name(*s);
            if (compared[e.index()]) return &e;
        }
        return nullptr;
    }
    std::size_t step() const { return next; }  // of the event just taken: its index + 1
};

struct FinalHull {
    std::vector<int> vertices;
    std::vector<Plane> planes;
    std::vector<std::vector<int>> polygons;  // beside planes
};
FinalHull final_hull(const DiffRun& run) {
    HullState state(run.points.size());
    for (const Event& e : run.log->events()) state.apply(e);
    // The vertices are the live polygons' points (a stream need not move points to vertex);
    // a hull without faces (a segment, a point) has only its points' statuses.
    FinalHull h;
    for (int f : state.live_faces()) {
        h.planes.push_back(state.plane(f));
        h.polygons.push_back(state.polygon(f));
        h.vertices.insert(h.vertices.end(), state.polygon(f).begin(), state.polygon(f).end());
    }
    std::sort(h.vertices.begin(), h.vertices.end());
    h.vertices.erase(std::unique(h.vertices.begin(), h.vertices.end()), h.vertices.end());
    if (h.planes.empty()) h.vertices = state.vertices();
    return h;
}

// A face of a final hull in A's frame: its corners and plane (an edge of a 2-D run: 2 corners).
struct Face {
    std::vector<Vec3> corners;
    Plane plane;
};

double segment_distance(Vec3 p, Vec3 a, Vec3 b) {
    const Vec3 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return length(p - (a + ab * t));
}

// The Euclidean distance from p to a face: to its plane when p projects inside the polygon, else
// to the nearest of its edges.
double face_distance(const Face& f, Vec3 p) {
    const std::size_t m = f.corners.size();
    if (m == 2) return segment_distance(p, f.corners[0], f.corners[1]);
    bool inside = true;
    double nearest = INFINITY;
    for (std::size_t i = 0; i < m; ++i) {
        const Vec3 a = f.corners[i], b = f.corners[(i + 1) % m];
        inside = inside && dot(cross(b - a, p - a), f.plane.normal) >= 0;
        nearest = std::min(nearest, segment_distance(p, a, b));
    }
    return inside ? std::fabs(f.plane.distance(p)) : nearest;
}

// The signed distance from p to a convex hull: outside, the Euclidean distance (the nearest
// point lies on a face p is above); inside, minus the distance to the nearest face's plane.
double hull_distance(const std::vector<Face>& faces, Vec3 p) {
    double above = -INFINITY, outside = INFINITY;
    for (const Face& f : faces) {
        const double d = f.plane.distance(p);
        above = std::max(above, d);
        if (d > 0) outside = std::min(outside, face_distance(f, p));
    }
    return above > 0 ? outside : above;
}


void compare_hulls(const DiffRun& a, const DiffRun& b, const DiffOptions& options, RunDiff& out) {
    const FinalHull ha = final_hull(a), hb = final_hull(b);
    out.vertices_a = ha.vertices.size();
    out.vertices_b = hb.vertices.size();
    const Matcher m(options.b_to_a);
    // B in A's frame: a mapped point at A's own position, others moved back; B's planes too
    // (n.(s p + o) - d = s (n.p - (d - n.o) / s)).
    const auto b_position = [&](int p) {
        const int pa = m.point(p);
        if (pa >= 0 && static_cast<std::size_t>(pa) < a.points.size()) return a.points[static_cast<std::size_t>(pa)];
        return (b.points[static_cast<std::size_t>(p)] - options.offset) * (1.0 / options.scale);
    };
    std::vector<Face> a_faces, b_faces;
    for (std::size_t f = 0; f < ha.planes.size(); ++f) {
        Face face{{}, ha.planes[f]};
        for (int v : ha.polygons[f]) face.corners.push_back(a.points[static_cast<std::size_t>(v)]);
        a_faces.push_back(std::move(face));
    }
    for (std::size_t f = 0; f < hb.planes.size(); ++f) {
        const Plane& p = hb.planes[f];
        Face face{{}, {p.normal, (p.offset - dot(p.normal, options.offset)) / options.scale}};
        for (int v : hb.polygons[f]) face.corners.push_back(b_position(v));
        b_faces.push_back(std::move(face));
    }
    std::vector<Vec3> a_at, b_at;
    for (int v : ha.vertices) a_at.push_back(a.points[static_cast<std::size_t>(v)]);
    for (int v : hb.vertices) b_at.push_back(b_position(v));
    std::vector<Vec3> a_sorted = a_at, b_sorted = b_at;
    std::sort(a_sorted.begin(), a_sorted.end(), position_less);
    std::sort(b_sorted.begin(), b_sorted.end(), position_less);
    out.limit = options.factor * std::max(run_tolerance(*a.log), run_tolerance(*b.log) / options.scale);
    const auto one_sided = [&](const std::vector<int>& vertices, const std::vector<Vec3>& at,
                               const std::vector<Vec3>& other_sorted, const std::vector<Face>& other_faces, bool is_b,
                               std::vector<HullVertexDifference>& diffs) {
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            if (std::binary_search(other_sorted.begin(), other_sorted.end(), at[i], position_less)) continue;
            HullVertexDifference d;
            d.point = vertices[i];
            d.point_a = is_b ? m.point(vertices[i]) : vertices[i];
            if (d.point_a == kUnmapped) d.point_a = -1;
            d.distance = hull_distance(other_faces, at[i]);
            d.within_tolerance = std::fabs(d.distance) <= out.limit;
            diffs.push_back(d);
        }
    };
    one_sided(ha.vertices, a_at, b_sorted, b_faces, false, out.only_in_a);
    one_sided(hb.vertices, b_at, a_sorted, a_faces, true, out.only_in_b);
}

// The points and faces an event names, in its own run's ids (what a viewer marks).
struct Elements {
    std::vector<int> points, faces;
};
Elements elements(const Event& event) {
    Elements el;
    const auto add = [](std::vector<int>& to, auto&& ids) { to.insert(to.end(), ids.begin(), ids.end()); };
    std::visit(Overloaded{
                   [&](const SimplexSearchEvent& e) { add(el.points, e.points); },
                   [&](const ExtremePointEvent& e) { el.points = {e.point}, el.faces = {e.face}; },
                   [&](const VisibleFacesEvent& e) { add(el.faces, e.faces); },
                   [&](const HorizonEvent& e) {
                       for (const HorizonEdge& h : e.edges) el.points.push_back(h.tail), el.points.push_back(h.head);
                   },
                   [&](const MergeEvent& e) {
                       el.faces = {e.face, e.absorbed};
                       add(el.faces, e.also_absorbed);
                   },
                   [&](const InvertedFaceEvent& e) { el.faces = {e.face, e.neighbor}; },
                   [&](const FacesCreatedEvent& e) { add(el.faces, e.faces); },
                   [&](const FacesChangedEvent& e) { add(el.faces, e.faces); },
                   [&](const FacesDeletedEvent& e) { add(el.faces, e.faces); },
                   [&](const PointsMovedEvent& e) { add(el.points, e.points); },
                   [&](const PointsRemovedEvent& e) { add(el.points, e.points); },
                   [](const auto&) {},
               },
               event);
    for (auto* v : {&el.points, &el.faces}) {
        std::erase_if(*v, [](int id) { return id < 0; });
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    return el;
}

// The ids of `own` (one run's, sorted) whose counterparts `other` (in A's ids, sorted) lacks.
std::vector<int> unmatched(const std::vector<int>& own, const std::vector<int>& other, const std::function<int(int)>& to_a) {
    std::vector<int> out;
    for (int id : own)
        if (!std::binary_search(other.begin(), other.end(), to_a(id))) out.push_back(id);
    return out;
}

// What the two events at the divergence name that the other does not, in each run's ids. Faces
// made are compared by their polygons (B's new faces have no counterpart yet).
void mark_differences(const Event* a, const Event* b, const Matcher& m, Divergence& d) {
    if (!a || !b || a->index() != b->index()) {
        if (a) d.points_a = elements(*a).points, d.faces_a = elements(*a).faces;
        if (b) d.points_b = elements(*b).points, d.faces_b = elements(*b).faces;
        return;
    }
    if (const auto* ca = std::get_if<FacesCreatedEvent>(a)) {
        const auto pa = polygons(*ca, nullptr), pb = polygons(std::get<FacesCreatedEvent>(*b), &m);
        const auto has = [](const auto& list, const std::vector<int>& polygon) {
            return std::any_of(list.begin(), list.end(), [&](const auto& x) { return x.first == polygon; });
        };
        for (const auto& [polygon, face] : pa)
            if (!has(pb, polygon)) d.faces_a.push_back(face);
        for (const auto& [polygon, face] : pb)
            if (!has(pa, polygon)) d.faces_b.push_back(face);
        return;
    }
    const Elements ea = elements(*a), eb = elements(*b);
    const auto mapped = [](const std::vector<int>& ids, const std::function<int(int)>& to_a) {
        std::vector<int> out;
        for (int id : ids) out.push_back(to_a(id));
        std::sort(out.begin(), out.end());
        return out;
    };
    const std::function<int(int)> same = [](int id) { return id; };
    const std::function<int(int)> point = [&](int id) { return m.point(id); };
    const std::function<int(int)> face = [&](int id) { return m.face(id); };
    d.points_a = unmatched(ea.points, mapped(eb.points, point), same);
    d.faces_a = unmatched(ea.faces, mapped(eb.faces, face), same);
    d.points_b = unmatched(eb.points, ea.points, point);
    d.faces_b = unmatched(eb.faces, ea.faces, face);
}

std::string type_name(const Event* e, int dimension) {
    return e ? std::string(event_type_name(*e, dimension)) : std::string();
}

}  // namespace

std::vector<int> map_points_by_position(std::span<const Vec3> a, std::span<const Vec3> b) {
    const auto order = [](std::span<const Vec3> pts) {
        std::vector<int> ids(pts.size());
        std::iota(ids.begin(), ids.end(), 0);
        std::stable_sort(ids.begin(), ids.end(), [&](int x, int y) {
            return position_less(pts[static_cast<std::size_t>(x)], pts[static_cast<std::size_t>(y)]);
        });
        return ids;
    };
    const std::vector<int> oa = order(a), ob = order(b);
    std::vector<int> b_to_a(b.size(), -1);
    std::size_t i = 0, j = 0;
    while (i < oa.size() && j < ob.size()) {
        const Vec3 pa = a[static_cast<std::size_t>(oa[i])], pb = b[static_cast<std::size_t>(ob[j])];
        if (position_less(pa, pb)) ++i;
        else if (position_less(pb, pa)) ++j;
        else b_to_a[static_cast<std::size_t>(ob[j++])] = oa[i++];
    }
    return b_to_a;
}

RunDiff diff_runs(const DiffRun& a, const DiffRun& b, const DiffOptions& options) {
    RunDiff out;
    out.events_a = a.log->size();
    out.events_b = b.log->size();
    for (int p : options.b_to_a) out.unmapped_points += p < 0;

    const auto used_a = types_used(*a.log), used_b = types_used(*b.log);
    std::array<bool, kEventTypeCount> compared{};
    for (std::size_t t = 0; t < kEventTypeCount; ++t) {
        compared[t] = options.same_program || (used_a[t] && used_b[t]);
        if (!compared[t] && (used_a[t] || used_b[t])) (used_a[t] ? out.only_types_a : out.only_types_b).emplace_back(event_infos()[t].name);
    }

    int dimension = 3;
    Matcher matcher(options.b_to_a);
    EventComparer compare(matcher);
    Cursor ca{a.log->events(), compared}, cb{b.log->events(), compared};
    // The alignment: A's steps up to `aligned_a` are paired with B's steps (b_step_at).
    std::size_t aligned_a = 0, aligned_b = 0;
    if (options.align) out.b_step_at.assign(out.events_a + 1, 0);
    const auto align_to = [&](std::size_t step_a, std::size_t step_b) {
        if (!options.align) return;
        for (std::size_t k = aligned_a + 1; k < step_a && k <= out.events_a; ++k) out.b_step_at[k] = aligned_b;
        if (step_a <= out.events_a) out.b_step_at[step_a] = step_b;
        aligned_a = step_a, aligned_b = step_b;
    };
    while (true) {
        const Event* ea = ca.take();
        const Event* eb = cb.take();
        if (!ea && !eb) break;
        if (ea)
            if (const auto* d = std::get_if<DimensionEvent>(ea)) dimension = d->dimension;
        Divergence d;
        d.step_a = ca.step();
        d.step_b = cb.step();
        d.stage_a = ca.stage;
        d.stage_b = cb.stage;
        d.stage_name_a = ca.stage_name;
        d.stage_name_b = cb.stage_name;
        d.type_a = type_name(ea, dimension);
        d.type_b = type_name(eb, dimension);
        if (!ea || !eb) {
            d.what = "end";
            d.detail = !ea ? "A ends at step " + std::to_string(d.step_a) + "; B goes on with " + d.type_b + " at step " +
                                 std::to_string(d.step_b)
                           : "B ends at step " + std::to_string(d.step_b) + "; A goes on with " + d.type_a +
                                 " at step " + std::to_string(d.step_a);
            mark_differences(ea, eb, matcher, d);
            out.divergence = std::move(d);
            break;
        }
        if (ea->index() != eb->index()) {
            d.what = "event";
            const bool merge_a = std::holds_alternative<MergeEvent>(*ea), merge_b = std::holds_alternative<MergeEvent>(*eb);
            d.detail = merge_a != merge_b ? std::string("a merge on one side only: ") : std::string();
            d.detail += "A goes on with " + d.type_a + " (" + describe_event(*ea, dimension) + "), B with " + d.type_b +
                        " (" + describe_event(*eb, dimension) + ")";
            mark_differences(ea, eb, matcher, d);
            out.divergence = std::move(d);
            break;
        }
        if (Verdict v = std::visit(compare, *ea, *eb)) {
            d.what = v->what;
            d.detail = v->detail;
            mark_differences(ea, eb, matcher, d);
            out.divergence = std::move(d);
            break;
        }
        ++out.compared;
        align_to(ca.step(), cb.step());
    }
    // Past the last pair (the divergence, or the end): one step at a time, B's clamped.
    if (options.align)
        for (std::size_t k = aligned_a + 1; k <= out.events_a; ++k)
            out.b_step_at[k] = std::min(out.events_b, aligned_b + (k - aligned_a));
    compare_hulls(a, b, options, out);
    return out;
}

}  // namespace hullscope
