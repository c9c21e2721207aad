#include "inspect.hpp"

#include "hullscope/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

namespace hullscope::ui {

int iteration_of(const Event& e) {
    return std::visit(Overloaded{[](const DimensionEvent&) { return 0; }, [](const InitialSimplexEvent&) { return 0; },
                                 [](const DoneEvent& x) { return x.iterations; },
                                 [](const auto& x) { return x.iteration; }},
                      e);
}

namespace {


std::string id(const char* what, int i) { return std::string(what) + " " + std::to_string(i); }

// The index of id in ids, or -1.
long find(std::span<const int> ids, int x) {
    auto it = std::find(ids.begin(), ids.end(), x);
    return it == ids.end() ? -1 : static_cast<long>(it - ids.begin());
}

// A 2-D run's edge: its outward normal in the run's plane (CCW seen from +normal), offset, length.
void edge_line(std::span<const Vec3> points, int a, int b, Vec3 plane_normal, Vec3& normal, double& offset,
               double& length_out) {
    const Vec3 d = points[static_cast<std::size_t>(b)] - points[static_cast<std::size_t>(a)];
    Vec3 n = cross(d, plane_normal);
    const double len = length(n);
    normal = len > 0 ? n * (1 / len) : Vec3{};
    offset = dot(normal, points[static_cast<std::size_t>(a)]);
    length_out = length(d);
}

}  // namespace

void polygon_plane(std::span<const Vec3> points, std::span<const int> polygon, Vec3& normal, double& offset,
                   double& area) {
    normal = {}, offset = 0, area = 0;
    if (polygon.size() < 3) return;
    // Newell's method about the centroid: robust for polygons that are not quite planar.
    Vec3 c{};
    for (int v : polygon) c += points[static_cast<std::size_t>(v)];
    c = c * (1.0 / static_cast<double>(polygon.size()));
    Vec3 n{};
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec3 a = points[static_cast<std::size_t>(polygon[i])] - c;
        const Vec3 b = points[static_cast<std::size_t>(polygon[(i + 1) % polygon.size()])] - c;
        n += cross(a, b);
    }
    const double len = length(n);
    area = len / 2;
    if (!(len > 0)) return;
    normal = n * (1 / len);
    offset = dot(normal, c);
}

std::string point_event_text(const Event& e, int point, int* assigned_to) {
    return std::visit(
        Overloaded{
            [&](const InitialSimplexEvent& x) {
                return find(x.points, point) >= 0 ? std::string("a vertex of the initial simplex") : "";
            },
            [&](const ExtremePointEvent& x) {
                return x.point == point ? "extreme point, " + number_text(x.distance) + " above " + id("face", x.face) : "";
            },
            [&](const PointsReassignedEvent& x) {
                const long k = find(x.points, point);
                if (k < 0) return std::string();
                const int f = x.faces[static_cast<std::size_t>(k)];
                if (assigned_to) *assigned_to = f;
                return "assigned to " + id("face", f);
            },
            [&](const PointsDiscardedEvent& x) {
                return find(x.points, point) >= 0 ? std::string("inside the hull, discarded") : "";
            },
            [&](const PointsCoplanarEvent& x) {
                const long k = find(x.points, point);
                return k >= 0 ? "coplanar with " + id("face", x.faces[static_cast<std::size_t>(k)]) : "";
            },
            [&](const NewFacesEvent& x) {
                if (x.apex == point) return std::string("apex of the cone: a hull vertex");
                return find(x.removed_vertices, point) >= 0 ? std::string("no longer a vertex (inside the cone)") : "";
            },
            [&](const MergeEvent& x) {
                return find(x.removed_vertices, point) >= 0 ? "no longer a vertex (merge into " + id("face", x.face) + ")"
                                                            : "";
            },
            [](const auto&) { return std::string(); },
        },
        e);
}

std::string face_event_text(const Event& e, int face) {
    return std::visit(
        Overloaded{
            [&](const InitialSimplexEvent& x) {
                return find(x.faces, face) >= 0 ? std::string("made by the initial simplex") : "";
            },
            [&](const ExtremePointEvent& x) {
                return x.face == face ? "its farthest point " + std::to_string(x.point) + " is EP (" +
                                            number_text(x.distance) + " above)"
                                      : "";
            },
            [&](const VisibleFacesEvent& x) {
                const long k = find(x.faces, face);
                return k >= 0 ? "sees EP, " + number_text(x.distances[static_cast<std::size_t>(k)]) + " above" : "";
            },
            [&](const HorizonEvent& x) {
                for (const HorizonEdge& h : x.edges)
                    if (h.outside == face)
                        return std::string("on the horizon: it does not see EP") +
                               (std::isnan(h.outside_distance) ? "" : ", " + number_text(h.outside_distance) + " above");
                return std::string();
            },
            [&](const NewFacesEvent& x) {
                if (find(x.faces, face) >= 0) return "made by the cone at apex " + std::to_string(x.apex);
                return find(x.deleted_faces, face) >= 0 ? std::string("deleted: it saw EP") : "";
            },
            [&](const MergeEvent& x) {
                const std::string why = std::string(merge_reason_name(x.reason)) + ", distance " +
                                        number_text(x.distance) + " vs " + number_text(x.tolerance);
                if (x.face == face) {
                    std::string a = id("face", x.absorbed);
                    for (int f : x.also_absorbed) a += " + " + std::to_string(f);
                    return "absorbs " + a + " (" + why + ")";
                }
                if (x.absorbed == face || find(x.also_absorbed, face) >= 0)
                    return "absorbed by " + id("face", x.face) + " (" + why + ")";
                return std::string();
            },
            [&](const InvertedFaceEvent& x) {
                return x.face == face ? "inverted: reference distance " + number_text(x.reference_distance) + ", area " +
                                            number_text(x.area) + "; to merge into " + id("face", x.neighbor)
                                      : "";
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
        const ReplayFace f = s.face_by_id(r.now.face);
        Vec3 n;
        double offset = 0, area = 0;
        if (f.polygon.size() == 2) edge_line(replay.points(), f.polygon[0], f.polygon[1], s.normal(), n, offset, area);
        else polygon_plane(replay.points(), f.polygon, n, offset, area);
        r.has_face = true;
        r.distance = dot(n, r.position) - offset;
    }
}

PointReport inspect_point(const Replay& replay, int point) {
    PointReport r;
    if (point < 0 || static_cast<std::size_t>(point) >= replay.state().point_count()) return r;
    r.point = point;
    r.position = replay.points()[static_cast<std::size_t>(point)];
    update_point_report(replay, r);
    const EventLog::Events events = replay.events();
    for (std::size_t i = 0; i < events.size(); ++i) {
        int assigned_to = -1;
        std::string what = point_event_text(events[i], point, &assigned_to);
        if (what.empty()) continue;
        if (assigned_to >= 0) r.faces_assigned.push_back(assigned_to);
        r.history.push_back({i + 1, iteration_of(events[i]), std::move(what)});
    }
    return r;
}

FaceReport inspect_face(const Replay& replay, int face) {
    FaceReport r;
    r.face = face;
    const EventLog::Events events = replay.events();
    for (std::size_t i = 0; i < events.size(); ++i) {
        const Event& e = events[i];
        std::string what = face_event_text(e, face);
        if (what.empty()) continue;
        r.history.push_back({i + 1, iteration_of(e), std::move(what)});
        // When it was made and deleted (its polygons are the replay's, face_versions).
        std::visit(Overloaded{
                       [&](const InitialSimplexEvent& x) {
                           if (find(x.faces, face) >= 0) r.created_step = i + 1;
                       },
                       [&](const NewFacesEvent& x) {
                           if (find(x.faces, face) >= 0) r.created_step = i + 1;
                           if (find(x.deleted_faces, face) >= 0) r.deleted_step = i + 1;
                       },
                       [&](const MergeEvent& x) {
                           if (x.face != face) r.deleted_step = i + 1, r.absorbed_by = x.face;
                       },
                       [](const auto&) {},
                   },
                   e);
    }
    update_face_report(replay, r);
    return r;
}

void update_face_report(const Replay& replay, FaceReport& r) {
    const Replay::State& s = replay.state();
    r.live = s.face_live(r.face);
    r.polygon.clear();
    r.normal = {}, r.offset = 0, r.area = 0;
    r.conflict.clear(), r.coplanar = 0;
    // Its polygon now, or, deleted, as it was last; not made yet, as it will be made.
    const std::vector<ReplayFace> versions = replay.face_versions(r.face);
    if (!versions.empty()) {
        auto last = versions.begin();
        for (auto it = versions.begin(); it != versions.end() && it->polygon_step <= s.step(); ++it) last = it;
        r.polygon.assign(last->polygon.begin(), last->polygon.end());
    }
    const std::span<const Vec3> pts = replay.points();
    const bool in_range = std::all_of(r.polygon.begin(), r.polygon.end(),
                                      [&](int v) { return v >= 0 && static_cast<std::size_t>(v) < pts.size(); });
    if (in_range && r.polygon.size() == 2) edge_line(pts, r.polygon[0], r.polygon[1], s.normal(), r.normal, r.offset, r.area);
    else if (in_range && !r.polygon.empty()) polygon_plane(pts, r.polygon, r.normal, r.offset, r.area);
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

std::vector<std::string> decision_lines(const Replay& replay) {
    const Replay::State& s = replay.state();
    const Event* e = s.event();
    if (!e) return {"before the first event: nothing decided yet"};
    const std::string tol = number_text(s.tolerance());
    // A face across the horizon: EP's distance above it, which failed the visibility test.
    auto outside_text = [&](double d) {
        return std::isnan(d) ? std::string("distance not recorded (traces of format 1 lack it)") : number_text(d) + " <= " + tol;
    };
    std::vector<std::string> out;
    std::visit(
        Overloaded{
            [&](const DimensionEvent& x) {
                out.push_back("extents " + number_text(x.pair_distance) + ", " + number_text(x.line_distance) + ", " +
                              number_text(x.plane_distance) + " against tolerance " + number_text(x.tolerance));
                out.push_back("affine dimension " + std::to_string(x.dimension) + ": the first extent not above it");
            },
            [&](const InitialSimplexEvent& x) {
                out.push_back("farthest pair " + number_text(x.pair_distance) + " apart");
                out.push_back("off the line by " + number_text(x.line_distance));
                if (x.points.size() > 3) out.push_back("off the plane by " + number_text(x.plane_distance));
                out.push_back("tolerance " + number_text(x.tolerance));
            },
            [&](const ExtremePointEvent& x) {
                out.push_back("point " + std::to_string(x.point) + " is farthest above face " + std::to_string(x.face) +
                              ": " + number_text(x.distance) + " > tolerance " + tol);
            },
            [&](const VisibleFacesEvent& x) {
                out.push_back("visible when EP is more than " + tol + " above:");
                for (std::size_t i = 0; i < x.faces.size() && i < 64; ++i)
                    out.push_back("  face " + std::to_string(x.faces[i]) + ": " + number_text(x.distances[i]) + " > " + tol);
                if (x.faces.size() > 64) out.push_back("  ... " + std::to_string(x.faces.size() - 64) + " more");
                // The walk's other tests, the faces where it stopped: the next event, the
                // horizon, records them (each once here, though it may border several edges).
                const std::size_t next = s.step();  // events()[step] follows the current one
                const auto* hor = next < replay.events().size() ? std::get_if<HorizonEvent>(&replay.events()[next]) : nullptr;
                if (!hor || hor->iteration != x.iteration) return;
                std::vector<std::pair<int, double>> stopped;
                std::unordered_set<int> seen;
                for (const HorizonEdge& h : hor->edges)
                    if (seen.insert(h.outside).second) stopped.push_back({h.outside, h.outside_distance});
                out.push_back("not visible, EP not more than " + tol + " above (the walk stops there):");
                for (std::size_t i = 0; i < stopped.size() && i < 64; ++i)
                    out.push_back("  face " + std::to_string(stopped[i].first) + ": " + outside_text(stopped[i].second));
                if (stopped.size() > 64) out.push_back("  ... " + std::to_string(stopped.size() - 64) + " more");
            },
            [&](const HorizonEvent& x) {
                out.push_back(std::to_string(x.edges.size()) + " edges between a face that sees EP and one that does not");
                for (std::size_t i = 0; i < x.edges.size() && i < 64; ++i) {
                    const HorizonEdge& h = x.edges[i];
                    out.push_back("  " + std::to_string(h.tail) + " -> " + std::to_string(h.head) + "  (face " +
                                  std::to_string(h.inside) + " | " + std::to_string(h.outside) + ": " +
                                  outside_text(h.outside_distance) + ")");
                }
                if (x.edges.size() > 64) out.push_back("  ... " + std::to_string(x.edges.size() - 64) + " more");
            },
            [&](const NewFacesEvent& x) {
                const bool flat = s.dimension() == 2;
                out.push_back(std::to_string(x.faces.size()) + (flat ? " edges" : " triangles") +
                              " from the horizon to apex " + std::to_string(x.apex));
                out.push_back(std::to_string(x.deleted_faces.size()) + (flat ? " visible edges" : " visible faces") +
                              " deleted, " +
                              std::to_string(x.removed_vertices.size()) + " vertices inside them dropped");
            },
            [&](const MergeEvent& x) {
                const char* rule = x.reason == MergeReason::Coplanar
                                       ? "centroid and corners within tolerance of the larger plane: coplanar"
                                   : x.reason == MergeReason::Concave ? "a centroid or corner above a plane by more than tolerance: concave"
                                                                      : "repairing an inverted face";
                out.push_back("distance " + number_text(x.distance) + " against " + number_text(x.tolerance) + ": " + rule);
                out.push_back("face " + std::to_string(x.face) + " absorbs " + std::to_string(x.absorbed) +
                              (x.also_absorbed.empty() ? "" : " and " + std::to_string(x.also_absorbed.size()) + " more"));
                out.push_back("new polygon of " + std::to_string(x.polygon.size()) + " vertices, " +
                              std::to_string(x.removed_vertices.size()) + " removed");
            },
            [&](const InvertedFaceEvent& x) {
                out.push_back("reference point " + number_text(x.reference_distance) + " from the face (must be below 0)");
                out.push_back("area " + number_text(x.area) + " (degenerate when below tolerance)");
                out.push_back("repair: merge into face " + std::to_string(x.neighbor));
            },
            [&](const PointsReassignedEvent& x) {
                out.push_back(std::to_string(x.points.size()) + " points above a new face by more than " + tol +
                              ": onto that face's conflict list");
            },
            [&](const PointsDiscardedEvent& x) {
                out.push_back(std::to_string(x.points.size()) + " points below every new face by more than " + tol);
            },
            [&](const PointsCoplanarEvent& x) {
                out.push_back(std::to_string(x.points.size()) + " points within " + tol + " of a face, above none");
            },
            [&](const DoneEvent& x) {
                out.push_back(std::to_string(x.iterations) + " iterations, " + std::to_string(x.merges) + " merges, " +
                              std::to_string(x.inverted_repairs) + " repairs");
                out.push_back(std::to_string(x.vertices) + " vertices, " + std::to_string(x.faces) + " faces, " +
                              std::to_string(x.edges) + " edges, tolerance " + number_text(x.tolerance));
            },
        },
        *e);
    return out;
}

}  // namespace hullscope::ui
