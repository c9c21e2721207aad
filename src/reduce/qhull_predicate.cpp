#include "hullscope/reduce/qhull_predicate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hullscope/qhull_reference.hpp"
#include "hullscope/text.hpp"
#include "hullscope/validate.hpp"

namespace hullscope::reduce {

namespace {

std::vector<Vec3> sorted_positions(std::span<const Vec3> points, std::span<const int> vertices) {
    std::vector<Vec3> out;
    out.reserve(vertices.size());
    for (int v : vertices) out.push_back(points[static_cast<std::size_t>(v)]);
    std::sort(out.begin(), out.end(), position_less);
    return out;
}

// The vertices of `one` at no position of `other`, farther than `limit` from other's planes.
void one_sided(std::span<const Vec3> points, std::span<const int> one, std::span<const Vec3> other_positions,
               std::span<const Plane> other_planes, double limit, bool hullscope_only,
               std::vector<VertexDifference>& out) {
    for (int v : one) {
        const Vec3 p = points[static_cast<std::size_t>(v)];
        if (std::binary_search(other_positions.begin(), other_positions.end(), p, position_less)) continue;
        const double d = max_plane_distance(other_planes, p);
        if (std::fabs(d) > limit) out.push_back({static_cast<std::size_t>(v), hullscope_only, d});
    }
}

// The points on the two axes other than `axis`, in hullscope's order (x, y of the result).
std::vector<Vec3> projected(std::span<const Vec3> points, int axis) {
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const Vec3& p : points) out.push_back({component(p, (axis + 1) % 3), component(p, (axis + 2) % 3), 0});
    return out;
}

// The outward lines of a polygon's edges (z = 0 planes), oriented away from its centroid.
std::vector<Plane> edge_lines(std::span<const Vec3> corners) {
    Vec3 centroid;
    for (const Vec3& c : corners) centroid += c;
    if (!corners.empty()) centroid = centroid * (1.0 / static_cast<double>(corners.size()));
    std::vector<Plane> lines;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const Vec3 p = corners[i], q = corners[(i + 1) % corners.size()];
        Vec3 n{q.y - p.y, p.x - q.x, 0};
        const double len = std::hypot(n.x, n.y);
        if (!(len > 0)) continue;
        n = n * (1.0 / len);
        Plane line{n, dot(n, p)};
        if (line.distance(centroid) > 0) line = Plane{n * -1.0, -line.offset};
        lines.push_back(line);
    }
    return lines;
}

}  // namespace

std::vector<VertexDifference> vertex_differences(std::span<const Vec3> points, std::span<const int> ours,
                                                 std::span<const Plane> our_planes, std::span<const int> theirs,
                                                 std::span<const Plane> their_planes, double limit) {
    std::vector<VertexDifference> out;
    one_sided(points, ours, sorted_positions(points, theirs), their_planes, limit, true, out);
    one_sided(points, theirs, sorted_positions(points, ours), our_planes, limit, false, out);
    return out;
}

QhullComparison compare_with_qhull(std::span<const Vec3> points, const Hull& hull) {
    QhullComparison c;
    c.dimension = hull.dimension;
    c.ours = hull.vertices.size();
    if (hull.status != HullStatus::Ok || hull.dimension < 2) return c;
    c.compared = true;
    c.limit = ValidationLimits{}.factor * hull.tolerance;
    std::vector<Vec3> compared;
    std::vector<Plane> ours;
    QhullResult qhull;
    if (hull.dimension == 3) {
        compared.assign(points.begin(), points.end());
        for (const HullFace& f : hull.faces) ours.push_back(f.plane);
        qhull = qhull_hull(compared, kQhullOptions, true);
    } else {
        compared = projected(points, hull.dropped_axis);
        std::vector<Vec3> corners;
        if (!hull.faces.empty())
            for (int v : hull.faces.front().vertices)
                corners.push_back(compared[static_cast<std::size_t>(hull.vertices[static_cast<std::size_t>(v)])]);
        ours = edge_lines(corners);
        qhull = qhull_hull_2d(compared);
    }
    c.qhull_ok = qhull.ok;
    c.qhull_exit = qhull.exit_code;
    c.qhull_message = qhull.message.substr(0, qhull.message.find('\n'));
    if (!qhull.ok) return c;
    c.theirs = qhull.vertices.size();
    c.differences = vertex_differences(compared, hull.vertices, ours, qhull.vertices, qhull.planes, c.limit);
    return c;
}

VerticesDifferFromQhull::VerticesDifferFromQhull(HullOptions options) : options_(options) {}

bool VerticesDifferFromQhull::fails(std::span<const Vec3> points) {
    const Hull hull = builder_.build(points, options_);
    if (hull.status != HullStatus::Ok) {
        finding_ = std::string("hullscope built no hull (status ") + hull_status_name(hull.status) +
                   "): nothing to compare";
        return false;
    }
    if (hull.dimension < 2) {
        finding_ = std::string("hullscope's hull is a ") + std::string(enum_name(hull.fallback)) + ": nothing to compare";
        return false;
    }
    const QhullComparison c = compare_with_qhull(points, hull);
    const std::string dims = hull.dimension == 3 ? "3-D" : "2-D";
    if (!c.qhull_ok) {
        finding_ = "hullscope built a " + dims + " hull, Qhull none (exit " + std::to_string(c.qhull_exit) +
                   (c.qhull_message.empty() ? ")" : "): " + c.qhull_message);
        return true;
    }
    if (c.differences.empty()) {
        finding_ = "the " + dims + " hulls have the same vertices within " + number_text(c.limit) + " (" +
                   std::to_string(c.ours) + " hullscope, " + std::to_string(c.theirs) + " Qhull)";
        return false;
    }
    const VertexDifference& d = c.differences.front();
    finding_ = std::to_string(c.differences.size()) + " vertices differ (" + std::to_string(c.ours) +
               " hullscope, " + std::to_string(c.theirs) + " Qhull); point " + std::to_string(d.point) +
               " is a vertex of " + (d.hullscope_only ? "hullscope's" : "Qhull's") + " " + dims + " hull only, " +
               number_text(std::fabs(d.distance)) + (d.distance > 0 ? " outside " : " inside ") +
               (d.hullscope_only ? "Qhull's" : "hullscope's") + " (limit " + number_text(c.limit) + ")";
    return true;
}

std::string VerticesDifferFromQhull::passing_means() const {
    return "hullscope's and Qhull's vertices agree";
}

}  // namespace hullscope::reduce
