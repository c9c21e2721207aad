#include "hullscope/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace hullscope {

namespace {

struct Reporter {
    ValidationReport& report;
    const ValidationLimits& limits;
    // `face`, `point`, `distance` and `limit` as ValidationIssue has them (-1: none).
    void add(const char* invariant, std::string detail, int face = -1, int point = -1,
             double distance = std::numeric_limits<double>::quiet_NaN(),
             double limit = std::numeric_limits<double>::quiet_NaN()) {
        if (static_cast<int>(report.issues.size()) < limits.max_issues)
            report.issues.push_back({invariant, std::move(detail), face, point, distance, limit});
        else if (static_cast<int>(report.issues.size()) == limits.max_issues)
            report.issues.push_back({"more", "further issues were not listed"});
    }
};

// A distance and the bound it was judged against, each with the fewest significant digits
// (three at least) that tell them apart: at a fixed three, a vertex just beyond its limit
// printed the same number as the limit.
struct Compared {
    std::string value, bound;
};
Compared compared(double value, double bound) {
    auto text = [](double v, int digits) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        return std::string(buf);
    };
    Compared c;
    for (int digits = 3; digits <= 17; ++digits) {
        c = {text(value, digits), text(bound, digits)};
        if (c.value != c.bound) break;
    }
    return c;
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
            if (d > limit) {
                const Compared c = compared(d, limit);
                r.add("flat", "vertex of point " + std::to_string(hull.vertices[vi]) + " is " +
                                  c.value + " off the plane of face " + std::to_string(fi) +
                                  " (limit " + c.bound + ")",
                      static_cast<int>(fi), hull.vertices[vi], d, limit);
            }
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
                const Compared c = compared(d, limit);
                r.add("convex", "the edge between faces " + std::to_string(E[e].face) + " and " +
                                    std::to_string(E[E[e].twin].face) + " is concave: point " +
                                    std::to_string(hull.vertices[vi]) + " is " + c.value +
                                    " above (limit " + c.bound + ")",
                      E[e].face, hull.vertices[vi], d, limit);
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
                const Compared c = compared(d, limit);
                r.add("outside", "point " + std::to_string(i) + " is " + c.value +
                                     " above face " + std::to_string(fi) + " (limit " + c.bound + ")",
                      static_cast<int>(fi), static_cast<int>(i), d, limit);
                break;
            }
        }
    }
}

// A hull of lower dimension: a polygon (two faces back to back, each point within the limit of
// their plane and inside every edge's line in it), a segment, or a point, with every input
// point within the limit of it.
void check_lower(const Hull& hull, std::span<const Vec3> points, Reporter& r) {
    const double limit = hull.tolerance * r.limits.factor;
    const std::size_t expected_vertices = hull.dimension == 0 ? 1 : hull.dimension == 1 ? 2 : 3;
    const bool counts_ok = hull.dimension == 2
                               ? hull.vertices.size() >= 3 && hull.faces.size() == 2
                               : hull.vertices.size() == expected_vertices && hull.faces.empty();
    if (!counts_ok || hull.positions.size() != hull.vertices.size()) {
        r.add("shape", "a hull of dimension " + std::to_string(hull.dimension) + " with " +
                           std::to_string(hull.vertices.size()) + " vertices and " +
                           std::to_string(hull.faces.size()) + " faces");
        return;
    }
    // `what` names the feature, built only for a failure: this runs for every point and edge.
    auto outside = [&](std::size_t i, double d, auto&& what) {
        if (d > r.report.max_outside) r.report.max_outside = d;
        if (d <= limit) return false;
        const Compared c = compared(d, limit);
        r.add("outside", "point " + std::to_string(i) + " is " + c.value + " " + what() + " (limit " + c.bound + ")",
              -1, static_cast<int>(i), d, limit);
        return true;
    };
    if (hull.dimension == 0) {
        for (std::size_t i = 0; i < points.size(); ++i)
            if (outside(i, length(points[i] - hull.positions[0]), [] { return std::string("from the hull's one point"); })) break;
        return;
    }
    if (hull.dimension == 1) {
        const Vec3 a = hull.positions[0], ab = hull.positions[1] - a;
        const double ab2 = dot(ab, ab);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double t = ab2 > 0 ? std::clamp(dot(points[i] - a, ab) / ab2, 0.0, 1.0) : 0.0;
            if (outside(i, length(points[i] - (a + ab * t)), [] { return std::string("from the hull's segment"); })) break;
        }
        return;
    }
    check_hull(hull, points, {}, r);  // the two faces: topology, flatness, the plane's slab
    const HullFace& front = hull.faces[0];
    const Vec3 n = front.plane.normal;
    const std::size_t m = front.vertices.size();
    std::vector<Plane> sides(m);  // each edge's line as a plane along n, normal outward
    for (std::size_t k = 0; k < m; ++k) {
        const Vec3 p = hull.positions[front.vertices[k]], q = hull.positions[front.vertices[(k + 1) % m]];
        Vec3 out = cross(q - p, n);
        const double len = length(out);
        if (!(len > 0)) { r.add("shape", "polygon edge " + std::to_string(k) + " has no length"); return; }
        out = out * (1.0 / len);
        sides[k] = {out, dot(out, (p + q) * 0.5)};
    }
    auto inside_all = [&](std::size_t i) {
        for (std::size_t k = 0; k < m; ++k)
            if (outside(i, sides[k].distance(points[i]), [k] { return "outside polygon edge " + std::to_string(k); }))
                return false;
        return true;
    };
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!inside_all(i)) break;  // one point named is enough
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
    if (hull.dimension < 3) check_lower(hull, points, r);
    else check_hull(hull, points, {}, r);
    return report;
}

namespace {

// One live face of the working mesh: a closed loop of at least three edges that name it,
// next/prev pointing back, twins pointing back from live faces. Appends its vertices to loop.
bool check_face(const HalfEdgeMesh& m, int f, Reporter& r, std::vector<int>& loop) {
    const int ne = static_cast<int>(m.edges.size());
    const std::string name = "face " + std::to_string(m.faces[f].id);
    int e0 = m.faces[f].edge, e = e0, n = 0;
    do {
        if (e < 0 || e >= ne) { r.add("next", name + " reaches a bad edge"); return false; }
        const HalfEdge& he = m.edges[e];
        if (he.face != f) { r.add("face_loop", "half-edge " + std::to_string(e) + " in the loop of " + name + " names another face"); return false; }
        if (he.next < 0 || he.next >= ne || m.edges[he.next].prev != e) { r.add("next", "half-edge " + std::to_string(e) + "'s next does not point back"); return false; }
        if (he.twin < 0 || he.twin >= ne || m.edges[he.twin].twin != e || !m.alive(m.edges[he.twin].face)) {
            r.add("twin", "half-edge " + std::to_string(e) + " of " + name + " has no live twin pointing back");
            return false;
        }
        loop.push_back(he.vert);
        ++n;
        e = he.next;
    } while (e != e0 && n <= ne);
    if (n < 3 || e != e0) { r.add("face_loop", name + " is not a closed loop of at least three edges"); return false; }
    return true;
}

// Whether face f's loop still has exactly the vertices last checked, in order (it may start
// at another edge). Bounded by the stored loop, so a broken loop cannot make it run forever.
bool same_loop(const HalfEdgeMesh& m, int f, const std::vector<int>& loop) {
    const int ne = static_cast<int>(m.edges.size());
    const int first = m.faces[f].edge;
    if (loop.empty() || first < 0 || first >= ne) return false;
    auto at = std::find(loop.begin(), loop.end(), m.edges[first].vert);
    if (at == loop.end()) return false;
    const std::size_t start = static_cast<std::size_t>(at - loop.begin());
    int e = first;
    for (std::size_t k = 0; k < loop.size(); ++k) {
        if (e < 0 || e >= ne || m.edges[e].vert != loop[(start + k) % loop.size()]) return false;
        e = m.edges[e].next;
    }
    return e == first;
}

void check_euler(long v, long half_edges, long faces, Reporter& r) {
    if (half_edges % 2 != 0 || v - half_edges / 2 + faces != 2)
        r.add("euler", "V - E + F = " + std::to_string(v) + " - " + std::to_string(half_edges / 2) +
                           " + " + std::to_string(faces) + " = " +
                           std::to_string(v - half_edges / 2 + faces) + ", not 2");
}

// The working mesh itself (the compact hull hides free slots and dead faces), and Euler's
// formula over its live faces, their edges and vertices.
void check_mesh(const QuickHull3D& builder, Reporter& r) {
    const HalfEdgeMesh& m = builder.mesh();
    long faces = 0, half_edges = 0, v = 0;
    std::vector<char> is_vertex(builder.points().size(), 0);
    std::vector<int> loop;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (!m.alive(static_cast<int>(f))) continue;
        loop.clear();
        if (!check_face(m, static_cast<int>(f), r, loop)) return;
        ++faces;
        half_edges += static_cast<long>(loop.size());
        for (int p : loop)
            if (!is_vertex[p]) { is_vertex[p] = 1; ++v; }
    }
    check_euler(v, half_edges, faces, r);
}

// Marks the points in conflict lists, and checks that each is above its face.
std::vector<char> pending_points(const QuickHull3D& builder, Reporter& r) {
    const HalfEdgeMesh& m = builder.mesh();
    std::vector<char> pending(builder.points().size(), 0);
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (!m.alive(static_cast<int>(f))) continue;
        for (int p : builder.conflict_points(static_cast<int>(f))) {
            pending[p] = 1;
            double d = m.faces[f].plane.distance(builder.points()[p]);
            if (!(d > builder.tolerance())) {
                const Compared c = compared(d, builder.tolerance());
                r.add("conflict", "point " + std::to_string(p) + " is in the conflict list of face " +
                                      std::to_string(m.faces[f].id) + " but " + c.value +
                                      " above it (tolerance " + c.bound + ")",
                      m.faces[f].id, p, d, builder.tolerance());
            }
        }
    }
    return pending;
}

}  // namespace

ValidationReport validate(const QuickHull3D& builder, const ValidationLimits& limits) {
    ValidationReport report;
    Reporter r{report, limits};
    if (builder.status() != HullStatus::Ok) {
        r.add("status", std::string("the builder stopped: ") + hull_status_name(builder.status()));
        return report;
    }
    check_mesh(builder, r);
    if (!report.issues.empty()) return report;
    std::vector<char> pending = pending_points(builder, r);
    Hull hull = builder.hull();
    check_hull(hull, builder.points(), pending, r);
    return report;
}

IncrementalValidator::IncrementalValidator(const QuickHull3D& builder, ValidationLimits limits)
    : builder_(builder), limits_(limits) {}

ValidationReport IncrementalValidator::check() {
    ValidationReport report;
    Reporter r{report, limits_};
    if (builder_.status() != HullStatus::Ok) {
        r.add("status", std::string("the builder stopped: ") + hull_status_name(builder_.status()));
        return report;
    }
    const HalfEdgeMesh& m = builder_.mesh();
    const auto pts = builder_.points();
    const double limit = builder_.tolerance() * limits_.factor;
    if (pending_before_.empty()) {  // nothing checked yet
        pending_before_.assign(pts.size(), 1);
        corners_.assign(pts.size(), 0);
    }
    auto forget = [&](Seen& s) {  // take a face's last checked loop out of the counts
        if (s.id < 0) return;
        --faces_;
        half_edges_ -= static_cast<long>(s.loop.size());
        for (int p : s.loop)
            if (--corners_[p] == 0) --vertices_;
        s = Seen{};
    };
    std::vector<int> live, changed;
    seen_.resize(m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        Seen& s = seen_[f];
        if (!m.alive(static_cast<int>(f))) { forget(s); continue; }
        live.push_back(static_cast<int>(f));
        const Face& face = m.faces[f];
        if (s.id == face.id && s.plane.normal == face.plane.normal &&
            s.plane.offset == face.plane.offset && same_loop(m, static_cast<int>(f), s.loop))
            continue;
        forget(s);
        if (!check_face(m, static_cast<int>(f), r, s.loop)) return report;
        s.id = face.id;
        s.plane = face.plane;
        ++faces_;
        half_edges_ += static_cast<long>(s.loop.size());
        for (int p : s.loop)
            if (corners_[p]++ == 0) ++vertices_;
        changed.push_back(static_cast<int>(f));
    }
    check_euler(vertices_, half_edges_, faces_, r);
    std::vector<char> pending = pending_points(builder_, r);
    auto each_vertex = [&](int f, auto&& fn) {
        int e0 = m.faces[f].edge, e = e0;
        do { fn(m.edges[e].vert); e = m.edges[e].next; } while (e != e0);
    };
    for (int f : changed) {
        const Face& face = m.faces[f];
        each_vertex(f, [&](int v) {
            double d = std::fabs(face.plane.distance(pts[v]));
            report.max_unflatness = std::max(report.max_unflatness, d);
            if (d > limit) {
                const Compared c = compared(d, limit);
                r.add("flat", "vertex of point " + std::to_string(v) + " is " + c.value +
                                  " off the plane of face " + std::to_string(face.id) +
                                  " (limit " + c.bound + ")",
                      face.id, v, d, limit);
            }
        });
        // Both sides of each edge: the neighbour may be unchanged but border a new face.
        int e0 = face.edge, e = e0;
        do {
            const int g = m.edges[m.edges[e].twin].face;
            for (const auto& pair : {std::pair{f, g}, std::pair{g, f}}) {
                const int a = pair.first, b = pair.second;  // named: clang < 16 cannot capture bindings
                bool bad = false;
                each_vertex(b, [&](int v) {
                    double d = m.faces[a].plane.distance(pts[v]);
                    report.max_concavity = std::max(report.max_concavity, d);
                    if (d > limit && !bad) {
                        bad = true;
                        const Compared c = compared(d, limit);
                        r.add("convex", "the edge between faces " + std::to_string(m.faces[a].id) +
                                            " and " + std::to_string(m.faces[b].id) +
                                            " is concave: point " + std::to_string(v) + " is " +
                                            c.value + " above (limit " + c.bound + ")",
                              m.faces[a].id, v, d, limit);
                    }
                });
            }
            e = m.edges[e].next;
        } while (e != e0);
    }
    // Processed points: against changed faces if checked before, against every face if new.
    for (std::size_t p = 0; p < pts.size(); ++p) {
        if (pending[p]) continue;
        const bool fresh = pending_before_[p];
        for (int f : fresh ? live : changed) {
            double d = m.faces[f].plane.distance(pts[p]);
            report.max_outside = std::max(report.max_outside, d);
            if (d > limit) {
                const Compared c = compared(d, limit);
                r.add("outside", "point " + std::to_string(p) + " is " + c.value + " above face " +
                                     std::to_string(m.faces[f].id) + " (limit " + c.bound + ")",
                      m.faces[f].id, static_cast<int>(p), d, limit);
                break;
            }
        }
    }
    pending_before_ = std::move(pending);
    return report;
}

StepwiseCheck check_build(std::span<const Vec3> points, const HullOptions& options,
                          const std::function<bool(int)>& on_step, const ValidationLimits& limits) {
    StepwiseCheck out;
    QuickHull3D qh;
    auto status_issue = [&](const char* when) {
        out.broken_iteration = std::max(0, qh.iteration());
        out.issues.push_back({"status", std::string(when) + hull_status_name(qh.status()) +
                                            (qh.hull().message.empty() ? "" : ": " + qh.hull().message)});
    };
    const HullStatus started = qh.start(points, options);
    if (started == HullStatus::TooFewPoints) return out;
    if (started != HullStatus::Ok) {
        status_issue("the build failed to start: ");
        return out;
    }
    // A lower-dimensional run is finished by start(), with no mesh to check step by step.
    if (const Hull flat = qh.hull(); flat.dimension < 3) {
        ValidationReport report = validate(flat, points, limits);
        if (report.ok()) {
            out.checked = flat.iterations;
        } else {
            out.broken_iteration = flat.iterations;
            out.issues = std::move(report.issues);
        }
        return out;
    }
    IncrementalValidator validator(qh, limits);
    auto passed = [&](ValidationReport report) {
        if (report.ok()) {
            out.checked = qh.iteration();
            if (on_step && !on_step(qh.iteration())) out.cancelled = true;
            return !out.cancelled;
        }
        out.broken_iteration = qh.iteration();
        out.issues = std::move(report.issues);
        return false;
    };
    if (!passed(validator.check())) return out;
    while (qh.step())
        if (!passed(validator.check())) return out;
    if (qh.status() != HullStatus::Ok) status_issue("the build failed: ");
    return out;
}

}  // namespace hullscope
