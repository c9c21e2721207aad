#include "run_export.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "hullscope/hull_io.hpp"
#include "hullscope/hull_properties.hpp"
#include "hullscope/point_writer.hpp"
#include "hullscope/trace_io.hpp"

namespace hullscope::ui {

namespace {

// A 2-D run's live edges chained into its polygon (counter-clockwise from the run's normal),
// or nothing when they do not close into one loop at this step (between a deletion and the
// edges that replace it).
std::optional<std::vector<int>> edge_loop(const std::vector<ReplayFace>& edges) {
    std::map<int, int> next;
    for (const ReplayFace& e : edges) {
        if (e.polygon.size() != 2 || !next.emplace(e.polygon[0], e.polygon[1]).second) return std::nullopt;
    }
    std::vector<int> loop;
    int v = next.begin()->first;
    for (std::size_t i = 0; i < next.size(); ++i) {
        loop.push_back(v);
        const auto it = next.find(v);
        if (it == next.end()) return std::nullopt;
        v = it->second;
    }
    if (v != loop.front()) return std::nullopt;
    return loop;
}

}  // namespace

std::optional<ReplayFace> face_at_step(const Replay& replay, int face) {
    const Replay::State& s = replay.state();
    if (s.face_live(face)) return s.face_by_id(face);
    const std::vector<ReplayFace> versions = replay.face_versions(face);
    if (versions.empty()) return std::nullopt;
    const auto at = std::find_if(versions.rbegin(), versions.rend(),
                                 [&](const ReplayFace& v) { return v.polygon_step <= s.step(); });
    return at != versions.rend() ? *at : versions.front();
}

std::vector<int> chosen_points(const Replay& replay, PointChoice choice, int face, double k) {
    const std::span<const Vec3> points = replay.points();
    std::vector<int> ids;
    const Replay::State& s = replay.state();
    if (choice == PointChoice::All) {  // those of the input at this step (not removed by an edit)
        for (std::size_t i = 0; i < points.size(); ++i)
            if (s.point_status(static_cast<int>(i)) != PointStatus::Removed) ids.push_back(static_cast<int>(i));
        return ids;
    }
    if (choice == PointChoice::Outside) {
        if (!s.face_live(face)) return ids;
        std::vector<PointStatus> status(points.size());
        std::vector<int> faces(points.size());
        s.fill_points(status, faces);
        for (std::size_t i = 0; i < points.size(); ++i)
            if ((status[i] == PointStatus::Assigned || status[i] == PointStatus::Outside) && faces[i] == face) ids.push_back(static_cast<int>(i));
        return ids;
    }
    const std::optional<ReplayFace> f = face_at_step(replay, face);
    if (!f) return ids;
    const Plane plane = f->plane;
    const double limit = k * s.tolerance();
    for (std::size_t i = 0; i < points.size(); ++i)
        if (std::fabs(plane.distance(points[i])) <= limit) ids.push_back(static_cast<int>(i));
    return ids;
}

Hull hull_at_step(const Replay& replay) {
    const Replay::State& s = replay.state();
    std::vector<ReplayFace> faces = s.faces();
    std::sort(faces.begin(), faces.end(), [](const ReplayFace& a, const ReplayFace& b) { return a.id < b.id; });
    // The polygons in input ids, and the planes beside them. A 2-D run's polygon is written as
    // a hull of a flat input is: two faces, the front counter-clockwise seen from the normal.
    std::vector<std::vector<int>> polygons;
    std::vector<Plane> planes;
    if (s.dimension() == 2 && !faces.empty()) {
        if (std::optional<std::vector<int>> loop = edge_loop(faces)) {
            const Vec3 n = s.normal();
            const double offset = dot(n, replay.points()[static_cast<std::size_t>(loop->front())]);
            polygons.push_back(*loop);
            planes.push_back({n, offset});
            polygons.emplace_back(loop->rbegin(), loop->rend());
            planes.push_back({n * -1.0, -offset});
        }
    } else if (s.dimension() == 3) {
        for (const ReplayFace& f : faces) {
            polygons.emplace_back(f.polygon.begin(), f.polygon.end());
            planes.push_back(f.plane);
        }
    }
    // Vertices: every point of a polygon, ascending, renumbered for the mesh.
    std::vector<int> vertices;
    for (const auto& p : polygons) vertices.insert(vertices.end(), p.begin(), p.end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::vector<Vec3> positions;
    for (int v : vertices) positions.push_back(replay.points()[static_cast<std::size_t>(v)]);
    for (auto& p : polygons)
        for (int& v : p) v = static_cast<int>(std::lower_bound(vertices.begin(), vertices.end(), v) - vertices.begin());
    Hull hull = hull_from_polygons(std::move(positions), polygons);
    for (std::size_t f = 0; f < hull.faces.size(); ++f) hull.faces[f].plane = planes[f];  // the builder's own
    hull.vertices = std::move(vertices);
    hull.dimension = s.dimension();
    hull.fallback = s.fallback();
    hull.dropped_axis = s.dropped_axis();
    hull.tolerance = s.tolerance();
    return hull;
}

void save_points(const std::string& path, const Replay& replay, std::span<const int> ids, int input_dimension) {
    std::vector<Vec3> points;
    std::vector<std::size_t> kept;
    for (int id : ids) {
        points.push_back(replay.points()[static_cast<std::size_t>(id)]);
        kept.push_back(static_cast<std::size_t>(id));
    }
    const PointWriteFormat format = point_write_format_for_path(path).value_or(PointWriteFormat::Qhull);
    if (!point_write_format_holds(format, input_dimension))
        throw std::runtime_error("cannot write '" + path + "': " + point_write_format_name(format) +
                                 " holds 3-D points, and the run's are 2-D (use .txt)");
    write_points(path, points, input_dimension, format, kept);
}

void save_trace(const std::string& path, const Replay& replay, const HullOptions& options) {
    write_trace(path, replay.points(), options.input_dimension, options, replay.log());
}

void save_hull(const std::string& path, const Replay& replay) {
    const Hull hull = hull_at_step(replay);
    if (hull.faces.empty())
        throw std::runtime_error("the hull at step " + std::to_string(replay.step()) +
                                 " has no faces to write (it has none before the simplex, and a 2-D run's polygon "
                                 "is open while its edges are replaced)");
    write_hull_file(path, hull);
}

}  // namespace hullscope::ui
