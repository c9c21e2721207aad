#include "inspect.hpp"

#include "hullscope/planes.hpp"
#include "hullscope/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

namespace hullscope::ui {

namespace {

std::string id(const char* what, int i) { return std::string(what) + " " + std::to_string(i); }

// The index of id in ids, or -1.
long find(std::span<const int> ids, int x) {
    auto it = std::find(ids.begin(), ids.end(), x);
    return it == ids.end() ? -1 : static_cast<long>(it - ids.begin());
}

// The polygon of face i of an event with sizes and vertices.
template <class T> std::span<const int> polygon_of(const T& e, std::size_t i) {
    std::size_t offset = 0;
    for (std::size_t k = 0; k < i && k < e.sizes.size(); ++k) offset += static_cast<std::size_t>(std::max(0, e.sizes[k]));
    const auto size = i < e.sizes.size() ? static_cast<std::size_t>(std::max(0, e.sizes[i])) : 0;
    return offset + size <= e.vertices.size() ? e.vertices.subspan(offset, size) : std::span<const int>();
}

}  // namespace

std::string distance_text(double distance, double tolerance, int digits) {
    std::string s = number_text(distance, digits);
    if (tolerance > 0 && std::isfinite(distance)) s += " (" + number_text(distance / tolerance, 3) + " tolerances)";
    return s;
}

double polygon_area(std::span<const Vec3> points, std::span<const int> polygon) {
    auto at = [&](int v) { return points[static_cast<std::size_t>(v)]; };
    for (int v : polygon)
        if (v < 0 || static_cast<std::size_t>(v) >= points.size()) return 0;
    if (polygon.size() == 2) return length(at(polygon[1]) - at(polygon[0]));
    if (polygon.size() < 3) return 0;
    return length(polygon_area_vector(points, polygon)) / 2;
}

std::vector<int> stage_numbers(const Replay& replay) {
    std::vector<int> out;
    out.reserve(replay.events().size());
    int now = 0;
    for (const Event& e : replay.events()) {
        if (const auto* s = std::get_if<StageEvent>(&e)) now = s->number;
        out.push_back(now);
    }
    return out;
}

std::string point_event_text(const Event& e, int point, double tolerance, int* assigned_to, int digits, int dimension) {
    const char* face = dimension == 2 ? "edge" : "face";
    return std::visit(
        Overloaded{
            [&](const SimplexSearchEvent& x) {
                return find(x.points, point) >= 0 ? std::string("an extreme point of the simplex search") : "";
            },
            [&](const ExtremePointEvent& x) {
                return x.point == point ? "the extreme point, " + distance_text(x.distance, tolerance, digits) + " above " +
                                              id(face, x.face)
                                        : "";
            },
            [&](const PointsMovedEvent& x) {
                const long k = find(x.points, point);
                if (k < 0) return std::string();
                const int f = static_cast<std::size_t>(k) < x.faces.size() ? x.faces[static_cast<std::size_t>(k)] : -1;
                switch (x.status) {
                    case PointStatus::Assigned:
                        if (assigned_to) *assigned_to = f;
                        return "assigned to " + id(face, f);
                    case PointStatus::Coplanar: return "coplanar with " + id(face, f);
                    case PointStatus::Interior: return std::string("interior: inside the hull");
                    case PointStatus::Vertex: return std::string("a hull vertex");
                    case PointStatus::Unprocessed: return std::string("unprocessed again");
                    case PointStatus::Removed: return std::string("removed from the input");
                    case PointStatus::Outside: return "left outside, above " + id(face, f) + ": the vertex limit is reached";
                }
                return std::string();
            },
            [&](const PointsAddedEvent& x) { return find(x.points, point) >= 0 ? std::string("added to the input") : ""; },
            [&](const HorizonEvent& x) {
                for (const HorizonEdge& h : x.edges)
                    if (h.tail == point) return std::string("on the horizon");  // 2-D: tail == head, the end vertex
                return std::string();
            },
            [](const auto&) { return std::string(); },
        },
        e);
}

std::string face_event_text(const Event& e, int face, double tolerance, int dimension, int digits) {
    const char* word = dimension == 2 ? "edge" : "face";
    return std::visit(
        Overloaded{
            [&](const FacesCreatedEvent& x) {
                const long k = find(x.faces, face);
                if (k < 0) return std::string();
                return "made: " + plural(polygon_of(x, static_cast<std::size_t>(k)).size(), "vertex", "vertices");
            },
            [&](const FacesChangedEvent& x) {
                const long k = find(x.faces, face);
                if (k < 0) return std::string();
                return "given " + plural(polygon_of(x, static_cast<std::size_t>(k)).size(), "vertex", "vertices") +
                       " and a new plane";
            },
            [&](const FacesDeletedEvent& x) { return find(x.faces, face) >= 0 ? std::string("deleted") : ""; },
            [&](const ExtremePointEvent& x) {
                return x.face == face ? "its farthest point " + std::to_string(x.point) + " is EP, " +
                                            distance_text(x.distance, tolerance, digits) + " above"
                                      : "";
            },
            [&](const VisibleFacesEvent& x) {
                const long k = find(x.faces, face);
                return k >= 0 ? "sees EP, " + distance_text(x.distances[static_cast<std::size_t>(k)], tolerance, digits) +
                                    " above"
                              : "";
            },
            [&](const HorizonEvent& x) {
                for (const HorizonEdge& h : x.edges)
                    if (h.outside == face)
                        return std::string("on the horizon: it does not see EP") +
                               (std::isnan(h.outside_distance)
                                    ? ""
                                    : ", " + distance_text(h.outside_distance, tolerance, digits) + " above");
                return std::string();
            },
            [&](const MergeEvent& x) {
                std::string why = std::string(enum_name(x.reason));
                if (x.rule != MergeRule::Repair)
                    why += ", " + std::string(enum_name(x.rule)) + " " + distance_text(x.distance, tolerance, digits) +
                           " against " + number_text(x.limit, digits);
                if (x.face == face) {
                    std::string a = id(word, x.absorbed);
                    for (int f : x.also_absorbed) a += " + " + std::to_string(f);
                    return "absorbs " + a + " (" + why + ")";
                }
                if (x.absorbed == face || find(x.also_absorbed, face) >= 0)
                    return "absorbed by " + id(word, x.face) + " (" + why + ")";
                return std::string();
            },
            [&](const InvertedFaceEvent& x) {
                if (x.face == face)
                    return "inverted: the reference point " + distance_text(x.reference_distance, tolerance, digits) +
                           " above it, area " + number_text(x.area, digits) + "; to merge into " + id(word, x.neighbor);
                return x.neighbor == face ? "to take in the inverted " + id(word, x.face) : std::string();
            },
            [&](const PointsMovedEvent& x) {
                if (x.status != PointStatus::Assigned && x.status != PointStatus::Coplanar) return std::string();
                const auto n = static_cast<std::size_t>(std::count(x.faces.begin(), x.faces.end(), face));
                if (n == 0) return std::string();
                return plural(n, "point", "points") + (x.status == PointStatus::Assigned ? " onto its conflict list"
                                                                                         : " coplanar with it");
            },
            [](const auto&) { return std::string(); },
        },
        e);
}

void update_point_report(const Replay& replay, PointReport& r) {
    const Replay::State& s = replay.state();
    r.now = s.point(r.point);
    r.tolerance = s.tolerance();
    r.has_face = false;
    r.distance = 0;
    if ((r.now.status == PointStatus::Assigned || r.now.status == PointStatus::Coplanar) && s.face_live(r.now.face)) {
        r.has_face = true;
        r.distance = s.face_by_id(r.now.face).plane.distance(r.position);
    }
}

PointReport inspect_point(const Replay& replay, int point, int digits) {
    PointReport r;
    if (point < 0 || static_cast<std::size_t>(point) >= replay.state().point_count()) return r;
    r.point = point;
    r.position = replay.points()[static_cast<std::size_t>(point)];
    update_point_report(replay, r);
    const EventLog::Events events = replay.events();
    const std::vector<int> stages = stage_numbers(replay);
    for (std::size_t i = 0; i < events.size(); ++i) {
        int assigned_to = -1;
        std::string what = point_event_text(events[i], point, r.tolerance, &assigned_to, digits, replay.state().dimension());
        if (what.empty()) continue;
        if (assigned_to >= 0) r.faces_assigned.push_back(assigned_to);
        r.history.push_back({i + 1, stages[i], std::move(what)});
    }
    return r;
}

FaceReport inspect_face(const Replay& replay, int face, int digits) {
    FaceReport r;
    r.face = face;
    const EventLog::Events events = replay.events();
    const std::vector<int> stages = stage_numbers(replay);
    const double tolerance = replay.state().tolerance();
    const int dimension = replay.state().dimension();
    for (std::size_t i = 0; i < events.size(); ++i) {
        const Event& e = events[i];
        std::string what = face_event_text(e, face, tolerance, dimension, digits);
        if (what.empty()) continue;
        r.history.push_back({i + 1, stages[i], std::move(what)});
        // When it was made and deleted (its polygons are the replay's, face_versions).
        if (const auto* c = std::get_if<FacesCreatedEvent>(&e); c && find(c->faces, face) >= 0) r.created_step = i + 1;
        if (const auto* d = std::get_if<FacesDeletedEvent>(&e); d && find(d->faces, face) >= 0) r.deleted_step = i + 1;
        if (const auto* m = std::get_if<MergeEvent>(&e); m && m->face != face) r.absorbed_by = m->face;
    }
    update_face_report(replay, r);
    return r;
}

void update_face_report(const Replay& replay, FaceReport& r) {
    const Replay::State& s = replay.state();
    r.live = s.face_live(r.face);
    r.polygon.clear();
    r.plane = {}, r.area = 0;
    r.conflict.clear(), r.coplanar = 0;
    // Its polygon now, or, deleted, as it was last; not made yet, as it will be made.
    const std::vector<ReplayFace> versions = replay.face_versions(r.face);
    if (!versions.empty()) {
        auto last = versions.begin();
        for (auto it = versions.begin(); it != versions.end() && it->polygon_step <= s.step(); ++it) last = it;
        r.polygon.assign(last->polygon.begin(), last->polygon.end());
        r.plane = last->plane;
    }
    r.area = polygon_area(replay.points(), r.polygon);
    if (r.live) {
        std::vector<PointStatus> status(s.point_count());
        std::vector<int> faces(s.point_count());
        s.fill_points(status, faces);
        for (std::size_t p = 0; p < status.size(); ++p) {
            if (faces[p] != r.face) continue;
            if (status[p] == PointStatus::Assigned) r.conflict.push_back(static_cast<int>(p));
            else if (status[p] == PointStatus::Coplanar) ++r.coplanar;
        }
    }
}

std::vector<std::string> decision_lines(const Replay& replay, int digits) {
    const Replay::State& s = replay.state();
    const Event* e = s.event();
    if (!e) return {"before the first event: nothing decided yet"};
    const double t = s.tolerance();
    const bool flat = s.dimension() == 2;
    const char* face = flat ? "edge" : "face";
    const char* faces = flat ? "edges" : "faces";
    const std::string tol = number_text(t, digits);
    auto dist = [&](double d) { return distance_text(d, t, digits); };
    // A face across the horizon: EP's distance above it, which failed the visibility test.
    auto outside_text = [&](double d) {
        return std::isnan(d) ? std::string("distance not recorded (traces of format 1 lack it)") : dist(d) + " <= " + tol;
    };
    std::vector<std::string> out;
    std::visit(
        Overloaded{
            [&](const StageEvent& x) { out.push_back("begins " + describe_event(x)); },
            [&](const DimensionEvent& x) {
                out.push_back("affine dimension " + std::to_string(x.dimension) + ": the first extent not above the tolerance " +
                              number_text(x.tolerance, digits));
            },
            [&](const SimplexSearchEvent& x) {
                out.push_back("farthest pair " + dist(x.pair_distance) + " apart");
                if (x.points.size() > 2) out.push_back("off their line by " + dist(x.line_distance));
                if (x.points.size() > 3) out.push_back("off their plane by " + dist(x.plane_distance));
                out.push_back("tolerance " + number_text(x.tolerance, digits));
            },
            [&](const ExtremePointEvent& x) {
                out.push_back("point " + std::to_string(x.point) + " is farthest above " + face + " " + std::to_string(x.face) +
                              ": " + dist(x.distance) + " > tolerance " + tol);
            },
            [&](const VisibleFacesEvent& x) {
                out.push_back(std::string("visible when EP is more than ") + tol + " above:");
                for (std::size_t i = 0; i < x.faces.size() && i < 64; ++i)
                    out.push_back("  " + std::string(face) + " " + std::to_string(x.faces[i]) + ": " + dist(x.distances[i]) +
                                  " > " + tol);
                if (x.faces.size() > 64) out.push_back("  ... " + std::to_string(x.faces.size() - 64) + " more");
                // The walk's other tests, where it stopped: the stage's horizon records them
                // (each once here, though it may border several edges).
                for (std::size_t j = s.step(); j < replay.events().size(); ++j) {
                    const Event& next = replay.events()[j];
                    if (std::holds_alternative<StageEvent>(next)) break;
                    const auto* hor = std::get_if<HorizonEvent>(&next);
                    if (!hor) continue;
                    std::vector<std::pair<int, double>> stopped;
                    std::unordered_set<int> seen;
                    for (const HorizonEdge& h : hor->edges)
                        if (seen.insert(h.outside).second) stopped.push_back({h.outside, h.outside_distance});
                    out.push_back(std::string("not visible, EP not more than ") + tol + " above (the walk stops there):");
                    for (std::size_t i = 0; i < stopped.size() && i < 64; ++i)
                        out.push_back("  " + std::string(face) + " " + std::to_string(stopped[i].first) + ": " +
                                      outside_text(stopped[i].second));
                    if (stopped.size() > 64) out.push_back("  ... " + std::to_string(stopped.size() - 64) + " more");
                    break;
                }
            },
            [&](const HorizonEvent& x) {
                if (flat) {
                    out.push_back("the two vertices where the visible edges end");
                } else {
                    out.push_back(std::to_string(x.edges.size()) + " edges between a face that sees EP and one that does not");
                }
                for (std::size_t i = 0; i < x.edges.size() && i < 64; ++i) {
                    const HorizonEdge& h = x.edges[i];
                    out.push_back("  " + std::to_string(h.tail) + (flat ? "" : " -> " + std::to_string(h.head)) + "  (" +
                                  face + " " + std::to_string(h.inside) + " | " + std::to_string(h.outside) + ": " +
                                  outside_text(h.outside_distance) + ")");
                }
                if (x.edges.size() > 64) out.push_back("  ... " + std::to_string(x.edges.size() - 64) + " more");
            },
            [&](const FacesCreatedEvent& x) {
                if (const ExtremePointEvent* ep = s.extreme_point(); ep && s.new_faces().data() == x.faces.data())
                    out.push_back(plural(x.faces.size(), flat ? "edge" : "triangle", flat ? "edges" : "triangles") +
                                  " from the horizon to the apex, point " + std::to_string(ep->point));
                else
                    out.push_back(plural(x.faces.size(), face, faces) + " made");
                for (std::size_t i = 0; i < x.faces.size() && i < 16; ++i) {
                    const Plane& p = x.planes[i];
                    out.push_back("  " + std::string(face) + " " + std::to_string(x.faces[i]) + ": n = (" +
                                  number_text(p.normal.x, digits) + ", " + number_text(p.normal.y, digits) + ", " +
                                  number_text(p.normal.z, digits) + "), offset " + number_text(p.offset, digits));
                }
            },
            [&](const FacesChangedEvent& x) {
                out.push_back(plural(x.faces.size(), face, faces) + " given a new " + (flat ? "segment" : "polygon") +
                              " and plane: a merge's survivor, and neighbours that lost a vertex");
            },
            [&](const FacesDeletedEvent& x) {
                const bool cone = s.deleted_faces().data() == x.faces.data();
                out.push_back(plural(x.faces.size(), face, faces) + " deleted: " +
                              (cone ? "they saw EP" : "absorbed by the merge"));
            },
            [&](const PointsMovedEvent& x) {
                switch (x.status) {
                    case PointStatus::Assigned:
                        out.push_back(plural(x.points.size(), "point", "points") + " above a " + face + " by more than " + tol +
                                      ": onto that " + face + "'s conflict list");
                        break;
                    case PointStatus::Coplanar:
                        out.push_back(plural(x.points.size(), "point", "points") + " within " + tol + " of a " + face +
                                      ", above none: on the surface, not vertices");
                        break;
                    case PointStatus::Interior:
                        out.push_back(plural(x.points.size(), "point", "points") + " below every " + face +
                                      " by more than " + tol + ", or vertices left inside: interior");
                        break;
                    default: out.push_back(describe_event(x, s.dimension()));
                }
            },
            [&](const MergeEvent& x) {
                const char* rule = x.rule == MergeRule::Centroid ? "a face's centroid against the other's plane"
                                   : x.rule == MergeRule::Corner ? "the worst corner of faces coplanar by their centroids"
                                                                 : "no test: repairing an inverted face";
                if (x.rule != MergeRule::Repair)
                    out.push_back("measured " + dist(x.distance) + " against " + number_text(x.limit, digits) + " (" + rule + ")");
                else
                    out.push_back(rule);
                out.push_back(x.reason == MergeReason::Coplanar ? "coplanar: within the tolerance, one polygon"
                              : x.reason == MergeReason::Concave ? "concave: above the other's plane by more than the tolerance"
                                                                 : "inverted");
                out.push_back(std::string(face) + " " + std::to_string(x.face) + " absorbs " + std::to_string(x.absorbed) +
                              (x.also_absorbed.empty() ? "" : " and " + std::to_string(x.also_absorbed.size()) + " more"));
            },
            [&](const InvertedFaceEvent& x) {
                out.push_back("reference point (" + number_text(x.reference.x, digits) + ", " +
                              number_text(x.reference.y, digits) + ", " + number_text(x.reference.z, digits) + ") " +
                              dist(x.reference_distance) + " above the " + face + " (must be below 0)");
                out.push_back("area " + number_text(x.area, digits) + " (degenerate when below tolerance)");
                out.push_back(std::string("repair: merge into ") + face + " " + std::to_string(x.neighbor));
            },
            [&](const auto& x) { out.push_back(describe_event(x, s.dimension())); },
        },
        *e);
    return out;
}

}  // namespace hullscope::ui
