// Checks on a finished hull written independently of src/core/validate.cpp, so that a bug in the
// validator cannot hide the same bug in the builder. Header-only, shared by the tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hullscope/quickhull.hpp"

namespace hullscope::test {

// Newell's normal of a polygon: twice its vector area, so its direction is the polygon's
// orientation even for a merged (slightly non-planar) face.
inline Vec3 newell_normal(const Hull& hull, const HullFace& face) {
    Vec3 n;
    const std::size_t m = face.vertices.size();
    for (std::size_t i = 0; i < m; ++i) {
        const Vec3 a = hull.positions[static_cast<std::size_t>(face.vertices[i])];
        const Vec3 b = hull.positions[static_cast<std::size_t>(face.vertices[(i + 1) % m])];
        n += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    return n;
}

// The largest distance of any of the points above any face plane of the hull (may be < 0).
inline double max_outside(const Hull& hull, std::span<const Vec3> points) {
    double worst = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : points)
        for (const HullFace& f : hull.faces) worst = std::max(worst, f.plane.distance(p));
    return worst;
}

// The largest distance of p above the hull's face planes.
inline double distance_above(const Hull& hull, Vec3 p) {
    double worst = -std::numeric_limits<double>::infinity();
    for (const HullFace& f : hull.faces) worst = std::max(worst, f.plane.distance(p));
    return worst;
}

// Every problem found, one sentence each; empty when the hull passes. `factor` scales
// hull.tolerance for the distance checks, as ValidationLimits::factor does.
inline std::vector<std::string> check_hull(const Hull& hull, std::span<const Vec3> points,
                                           double factor = 4.0, std::size_t max_problems = 20) {
    std::vector<std::string> problems;
    auto report = [&](const std::string& s) {
        if (problems.size() < max_problems) problems.push_back(s);
    };
    const double limit = factor * hull.tolerance;
    const std::size_t nv = hull.vertices.size();

    if (hull.positions.size() != nv) report("positions and vertices differ in size");
    if (!std::is_sorted(hull.vertices.begin(), hull.vertices.end()) ||
        std::adjacent_find(hull.vertices.begin(), hull.vertices.end()) != hull.vertices.end())
        report("vertices are not strictly ascending");
    for (std::size_t i = 0; i < nv && i < hull.positions.size(); ++i) {
        const int id = hull.vertices[i];
        if (id < 0 || static_cast<std::size_t>(id) >= points.size()) {
            report("vertex " + std::to_string(i) + " has input index " + std::to_string(id) +
                   " out of range");
        } else if (!(hull.positions[i] == points[static_cast<std::size_t>(id)])) {
            report("position of vertex " + std::to_string(i) + " is not input point " +
                   std::to_string(id));
        }
    }
    {  // no two vertices at the same place (duplicates must collapse to one vertex)
        std::vector<Vec3> sorted = hull.positions;
        auto less = [](Vec3 a, Vec3 b) {
            return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
        };
        std::sort(sorted.begin(), sorted.end(), less);
        for (std::size_t i = 1; i < sorted.size(); ++i)
            if (sorted[i] == sorted[i - 1]) {
                std::ostringstream s;
                s << "two hull vertices at (" << sorted[i].x << ", " << sorted[i].y << ", "
                  << sorted[i].z << ")";
                report(s.str());
            }
    }
    if (!problems.empty()) return problems;  // the rest indexes through vertices

    // A point or a segment: no faces, and every point within the limit of it.
    if (hull.dimension <= 1) {
        const std::size_t want = hull.dimension == 0 ? 1 : 2;
        if (nv != want || !hull.faces.empty() || !hull.edges.empty()) {
            report("a " + std::to_string(hull.dimension) + "-D hull with " + std::to_string(nv) +
                   " vertices and " + std::to_string(hull.faces.size()) + " faces");
            return problems;
        }
        const Vec3 a = hull.positions[0], b = hull.positions[nv - 1];
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Vec3 ab = b - a, ap = points[i] - a;
            const double len2 = dot(ab, ab);
            const double t = len2 > 0 ? std::min(1.0, std::max(0.0, dot(ap, ab) / len2)) : 0.0;
            const double d = length(ap - ab * t);
            if (!(d <= limit)) {
                std::ostringstream s;
                s << "point " << i << " is " << d << " from the hull (limit " << limit << ")";
                report(s.str());
                break;
            }
        }
        return problems;
    }
    if (hull.dimension == 2 && hull.faces.size() != 2) {
        report("a flat hull with " + std::to_string(hull.faces.size()) + " faces, not 2");
        return problems;
    }

    // Topology from the polygons alone: every directed edge once, its reverse once.
    std::map<std::pair<int, int>, int> directed;
    std::vector<char> used(nv, 0);
    std::size_t corners = 0;
    for (std::size_t f = 0; f < hull.faces.size(); ++f) {
        const auto& vs = hull.faces[f].vertices;
        if (vs.size() < 3) report("face " + std::to_string(f) + " has fewer than 3 vertices");
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const int a = vs[i], b = vs[(i + 1) % vs.size()];
            if (a < 0 || static_cast<std::size_t>(a) >= nv) {
                report("face " + std::to_string(f) + " refers to vertex " + std::to_string(a));
                return problems;
            }
            used[static_cast<std::size_t>(a)] = 1;
            ++corners;
            if (++directed[{a, b}] > 1)
                report("edge " + std::to_string(a) + "->" + std::to_string(b) +
                       " is in two faces the same way");
        }
    }
    for (const auto& [e, count] : directed)
        if (!directed.count({e.second, e.first}))
            report("edge " + std::to_string(e.first) + "->" + std::to_string(e.second) +
                   " has no twin");
    if (std::count(used.begin(), used.end(), 1) != static_cast<std::ptrdiff_t>(nv))
        report("some hull vertices are on no face");
    const long long v = static_cast<long long>(nv), e = static_cast<long long>(corners / 2),
                    f = static_cast<long long>(hull.faces.size());
    if (v - e + f != 2)
        report("Euler: V - E + F = " + std::to_string(v) + " - " + std::to_string(e) + " + " +
               std::to_string(f) + " != 2");
    if (hull.edges.size() != corners)
        report("hull.edges has " + std::to_string(hull.edges.size()) + " half-edges, the faces " +
               std::to_string(corners));

    // Geometry.
    for (std::size_t fi = 0; fi < hull.faces.size(); ++fi) {
        const HullFace& face = hull.faces[fi];
        const double nlen = length(face.plane.normal);
        if (!(std::abs(nlen - 1.0) < 1e-9))
            report("face " + std::to_string(fi) + " normal has length " + std::to_string(nlen));
        if (!(dot(newell_normal(hull, face), face.plane.normal) > 0))
            report("face " + std::to_string(fi) + " is not counter-clockwise seen from outside");
        for (int vi : face.vertices) {
            const double d = face.plane.distance(hull.positions[static_cast<std::size_t>(vi)]);
            if (!(std::abs(d) <= limit)) {
                std::ostringstream s;
                s << "vertex " << vi << " of face " << fi << " is " << d
                  << " off its plane (limit " << limit << ")";
                report(s.str());
            }
        }
    }
    for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t fi = 0; fi < hull.faces.size(); ++fi) {
            const double d = hull.faces[fi].plane.distance(points[i]);
            if (!(d <= limit)) {
                std::ostringstream s;
                s << "point " << i << " is " << d << " above face " << fi << " (limit " << limit
                  << ")";
                report(s.str());
                break;
            }
        }
    if (hull.dimension == 2) {  // inside every edge of the polygon, within its plane
        const HullFace& front = hull.faces[0];
        Vec3 n = newell_normal(hull, front);
        n = n * (1.0 / length(n));  // unit first: tiny inputs would underflow the cross product
        const std::size_t m = front.vertices.size();
        for (std::size_t k = 0; k < m && problems.empty(); ++k) {
            const Vec3 a = hull.positions[static_cast<std::size_t>(front.vertices[k])];
            const Vec3 b = hull.positions[static_cast<std::size_t>(front.vertices[(k + 1) % m])];
            Vec3 out = cross(b - a, n);
            out = out * (1.0 / length(out));
            for (std::size_t i = 0; i < points.size(); ++i) {
                const double d = dot(out, points[i] - a);
                if (!(d <= limit)) {
                    std::ostringstream s;
                    s << "point " << i << " is " << d << " outside polygon edge " << k
                      << " (limit " << limit << ")";
                    report(s.str());
                    break;
                }
            }
        }
    }
    return problems;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += "  " + l + "\n";
    return s;
}

}  // namespace hullscope::test
