#include "hullscope/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace hullscope {

namespace {

struct Reporter {
    ValidationReport& report;
    const ValidationLimits& limits;
    void add(const char* invariant, std::string detail) {
        if (static_cast<int>(report.issues.size()) < limits.max_issues)
            report.issues.push_back({invariant, std::move(detail)});
        else if (static_cast<int>(report.issues.size()) == limits.max_issues)
            report.issues.push_back({"more", "further issues were not listed"});
    }
};

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// Topology of the compact output mesh, Euler's formula, convexity, flatness, and that every
// point given is on or behind every face.
void check_hull(const Hull& hull, std::span<const Vec3> points, std::span<const char> skip,
                Reporter& r) {
    const double limit = hull.tolerance * r.limits.factor;
    const auto& E = hull.edges;
    const int ne = static_cast<int>(E.size());
    std::vector<int> first_edge(hull.faces.size(), -1);
    for (int e = 0; e < ne; ++e) {
        const HullEdge& he = E[e];
        if (he.next < 0 || he.next >= ne || he.twin < 0 || he.twin >= ne || he.face < 0 ||
            he.face >= static_cast<int>(hull.faces.size())) {
            r.add("twin", "half-edge " + std::to_string(e) + " has an index out of range");
            return;
        }
        if (E[he.twin].twin != e) r.add("twin", "half-edge " + std::to_string(e) + "'s twin does not point back");
        if (E[he.twin].face == he.face) r.add("twin", "half-edge " + std::to_string(e) + " and its twin are on one face");
        if (E[he.twin].vert != E[he.next].vert || E[E[he.twin].next].vert != he.vert)
            r.add("twin", "half-edge " + std::to_string(e) + " and its twin do not join the same vertices");
        if (E[he.next].face != he.face) r.add("next", "half-edge " + std::to_string(e) + "'s next is on another face");
        if (first_edge[he.face] < 0) first_edge[he.face] = e;
    }
    if (!r.report.issues.empty()) return;
    // Each face's loop: closed, at least three edges, the same vertices as its polygon.
    for (std::size_t f = 0; f < hull.faces.size(); ++f) {
        const auto& poly = hull.faces[f].vertices;
        int e = first_edge[f], n = 0;
        if (e < 0) { r.add("face_loop", "face " + std::to_string(f) + " has no half-edge"); continue; }
        do { ++n; e = E[e].next; } while (e != first_edge[f] && n <= ne);
        if (n != static_cast<int>(poly.size()) || n < 3)
            r.add("face_loop", "face " + std::to_string(f) + " loops over " + std::to_string(n) +
                                   " edges but has " + std::to_string(poly.size()) + " vertices");
    }
    const long v = static_cast<long>(hull.vertices.size());
    const long edges = ne / 2;
    const long f = static_cast<long>(hull.faces.size());
    if (ne % 2 != 0 || v - edges + f != 2)
        r.add("euler", "V - E + F = " + std::to_string(v) + " - " + std::to_string(edges) + " + " +
                           std::to_string(f) + " = " + std::to_string(v - edges + f) + ", not 2");

    for (std::size_t fi = 0; fi < hull.faces.size(); ++fi) {
        const HullFace& face = hull.faces[fi];
        for (int vi : face.vertices) {
            double d = std::fabs(face.plane.distance(hull.positions[vi]));
            r.report.max_unflatness = std::max(r.report.max_unflatness, d);
            if (d > limit)
                r.add("flat", "vertex of point " + std::to_string(hull.vertices[vi]) + " is " +
                                  num(d) + " off the plane of face " + std::to_string(fi) +
                                  " (limit " + num(limit) + ")");
        }
    }
    // Convexity: every vertex of a neighbour lies on or behind the face's plane.
    for (int e = 0; e < ne; ++e) {
        const HullFace& face = hull.faces[E[e].face];
        const HullFace& other = hull.faces[E[E[e].twin].face];
        for (int vi : other.vertices) {
            double d = face.plane.distance(hull.positions[vi]);
            r.report.max_concavity = std::max(r.report.max_concavity, d);
            if (d > limit) {
                r.add("convex", "the edge between faces " + std::to_string(E[e].face) + " and " +
                                    std::to_string(E[E[e].twin].face) + " is concave: point " +
                                    std::to_string(hull.vertices[vi]) + " is " + num(d) +
                                    " above (limit " + num(limit) + ")");
                break;
            }
        }
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!skip.empty() && skip[i]) continue;
        for (std::size_t fi = 0; fi < hull.faces.size(); ++fi) {
            double d = hull.faces[fi].plane.distance(points[i]);
            if (d > r.report.max_outside) r.report.max_outside = d;
            if (d > limit) {
                r.add("outside", "point " + std::to_string(i) + " is " + num(d) +
                                     " above face " + std::to_string(fi) + " (limit " + num(limit) + ")");
                break;
            }
        }
    }
}

}  // namespace

ValidationReport validate(const Hull& hull, std::span<const Vec3> points,
                          const ValidationLimits& limits) {
    ValidationReport report;
    Reporter r{report, limits};
    if (hull.status != HullStatus::Ok) {
        r.add("status", std::string("the hull was not built: ") + hull.message);
        return report;
    }
    check_hull(hull, points, {}, r);
    return report;
}

ValidationReport validate(const QuickHull3D& builder, const ValidationLimits& limits) {
    ValidationReport report;
    Reporter r{report, limits};
    if (builder.status() != HullStatus::Ok) {
        r.add("status", std::string("the builder stopped: ") + hull_status_name(builder.status()));
        return report;
    }
    // The working mesh itself: the compact hull below hides free slots and dead faces.
    const HalfEdgeMesh& m = builder.mesh();
    const int ne = static_cast<int>(m.edges.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (!m.alive(static_cast<int>(f))) continue;
        int e0 = m.faces[f].edge, e = e0, n = 0;
        do {
            if (e < 0 || e >= ne) { r.add("next", "face " + std::to_string(f) + " reaches a bad edge"); break; }
            const HalfEdge& he = m.edges[e];
            if (he.face != static_cast<int>(f))
                r.add("face_loop", "half-edge " + std::to_string(e) + " in the loop of face " +
                                       std::to_string(f) + " names face " + std::to_string(he.face));
            if (he.next < 0 || m.edges[he.next].prev != e)
                r.add("next", "half-edge " + std::to_string(e) + "'s next does not point back");
            if (he.twin < 0 || he.twin >= ne || m.edges[he.twin].twin != e ||
                !m.alive(m.edges[he.twin].face))
                r.add("twin", "half-edge " + std::to_string(e) + " of face " + std::to_string(f) +
                                  " has no live twin pointing back");
            e = he.next;
        } while (e != e0 && ++n <= ne);
        if (!report.issues.empty()) return report;
    }
    Hull hull = builder.hull();
    // Points still in a conflict list are not yet processed: they are checked to be above.
    std::vector<char> pending(builder.points().size(), 0);
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (!m.alive(static_cast<int>(f))) continue;
        for (int p : builder.conflict_points(static_cast<int>(f))) {
            pending[p] = 1;
            double d = m.faces[f].plane.distance(builder.points()[p]);
            if (!(d > builder.tolerance()))
                r.add("conflict", "point " + std::to_string(p) + " is in the conflict list of face " +
                                      std::to_string(f) + " but " + num(d) + " above it (tolerance " +
                                      num(builder.tolerance()) + ")");
        }
    }
    check_hull(hull, builder.points(), pending, r);
    return report;
}

}  // namespace hullscope
