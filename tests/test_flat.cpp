// Inputs of lower dimension: 2-D inputs (the 2-D QuickHull), coplanar 3-D inputs (their 2-D hull
// in the plane), collinear and coincident ones, and duplicates. Checked against Qhull in 2-D,
// against the independent checks of hull_checks.hpp, and through the event stream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hull_checks.hpp"
#include "hullscope/event_json.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_io.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"
#include "hullscope/qhull_reference.hpp"

namespace hullscope {
namespace {

HullOptions two_d() {
    HullOptions o;
    o.input_dimension = 2;
    return o;
}

// Hull vertex positions, sorted: duplicates may be kept as different copies by each program.
std::vector<std::tuple<double, double, double>> positions(std::span<const Vec3> pts,
                                                          const std::vector<int>& ids) {
    std::vector<std::tuple<double, double, double>> out;
    for (int i : ids) out.emplace_back(pts[i].x, pts[i].y, pts[i].z);
    std::sort(out.begin(), out.end());
    return out;
}

// Everything a finished lower-dimensional hull must satisfy, by both checkers.
void expect_valid(const Hull& hull, std::span<const Vec3> pts) {
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    const ValidationReport report = validate(hull, pts);
    for (const auto& issue : report.issues) ADD_FAILURE() << issue.invariant << ": " << issue.detail;
    const auto problems = test::check_hull(hull, pts);
    EXPECT_TRUE(problems.empty()) << test::join_lines(problems);
}

void expect_same_as_qhull_2d(const Hull& hull, std::span<const Vec3> pts) {
    const auto ref = qhull_hull_2d(pts);
    ASSERT_TRUE(ref.ok) << ref.message;
    EXPECT_EQ(positions(pts, hull.vertices), positions(pts, ref.vertices))
        << hull.vertices.size() << " vertices here, " << ref.vertices.size() << " for Qhull";
}

std::vector<Vec3> grid(int k, double step) {  // k x k points, z = 0, corners at 0 and (k-1)step
    std::vector<Vec3> pts;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) pts.push_back({i * step, j * step, 0});
    return pts;
}

TEST(Hull2D, MatchesQhullOnRandomInputs) {
    for (std::size_t n : {3u, 4u, 10u, 100u, 2000u}) {
        for (std::uint64_t seed = 1; seed <= 8; ++seed) {
            for (int kind = 0; kind < 2; ++kind) {
                const auto pts = kind == 0 ? gen::uniform_square(n, seed) : gen::uniform_disc(n, seed);
                SCOPED_TRACE((kind == 0 ? "square n=" : "disc n=") + std::to_string(n) +
                             " seed=" + std::to_string(seed));
                const Hull hull = QuickHull3D().build(pts, two_d());
                expect_valid(hull, pts);
                EXPECT_EQ(hull.dimension, 2);
                EXPECT_EQ(hull.fallback, Fallback::None);
                EXPECT_EQ(hull.dropped_axis, 2);
                expect_same_as_qhull_2d(hull, pts);
            }
        }
    }
}

TEST(Hull2D, CircleKeepsEveryPoint) {
    const auto pts = gen::on_circle(3000, 5);
    const Hull hull = QuickHull3D().build(pts, two_d());
    expect_valid(hull, pts);
    EXPECT_EQ(hull.vertices.size(), pts.size());
    expect_same_as_qhull_2d(hull, pts);
}

TEST(Hull2D, LatticeIsItsFourCorners) {
    for (int k : {2, 3, 7, 30}) {
        const auto pts = grid(k, 0.25);
        const Hull hull = QuickHull3D().build(pts, two_d());
        expect_valid(hull, pts);
        EXPECT_EQ(hull.vertices.size(), 4u) << "k = " << k;
        EXPECT_EQ(hull.faces.size(), 2u);
        EXPECT_EQ(hull.edge_count(), 4u);
        expect_same_as_qhull_2d(hull, pts);
    }
}

TEST(Hull2D, CollinearBoundaryPointsAreNotVertices) {
    // A triangle with many points on its sides and a few just inside them.
    std::vector<Vec3> pts = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
    for (int i = 1; i < 40; ++i) {
        const double t = i / 40.0;
        pts.push_back({4 * t, 0, 0});
        pts.push_back({0, 4 * t, 0});
        pts.push_back({4 * t, 4 - 4 * t, 0});
        pts.push_back({4 * t, 4 - 4 * t - 1e-9, 0});
    }
    EventLog log;
    const Hull hull = QuickHull3D().build(pts, two_d(), &log);
    expect_valid(hull, pts);
    EXPECT_EQ(hull.vertices, (std::vector<int>{0, 1, 2}));
    expect_same_as_qhull_2d(hull, pts);
}

TEST(Hull2D, NearlyCollinearVerticesAreMerged) {
    // Points along a very flat arc: the middle ones stand out of their neighbours' chord by
    // less than the tolerance, so they are merged away (a coplanar merge in 2-D).
    std::vector<Vec3> pts = {{-1, -1, 0}, {1, -1, 0}};
    for (int i = 0; i <= 20; ++i) {
        const double x = -1 + i * 0.1;
        pts.push_back({x, 1 + 1e-17 * (1 - x * x), 0});
    }
    EventLog log;
    const Hull hull = QuickHull3D().build(pts, two_d(), &log);
    expect_valid(hull, pts);
    EXPECT_EQ(hull.vertices.size(), 4u);
}

TEST(Flat, TiltedPlaneGivesItsPolygon) {
    // A disc mapped into a tilted plane far from the origin: every point within rounding of it.
    const Vec3 e1 = Vec3{2, 1, 2} * (1.0 / 3), e2 = Vec3{-1, 2, 0} * (1.0 / std::sqrt(5.0));
    for (double offset : {0.0, 1e3}) {
        const auto disc = gen::uniform_disc(500, 11);
        std::vector<Vec3> pts;
        for (const Vec3& d : disc) pts.push_back(Vec3{offset, -offset, 0.5 * offset} + e1 * d.x + e2 * d.y);
        EventLog log;
        const Hull hull = QuickHull3D().build(pts, {}, &log);
        SCOPED_TRACE("offset " + std::to_string(offset));
        expect_valid(hull, pts);
        EXPECT_EQ(hull.dimension, 2);
        EXPECT_EQ(hull.fallback, Fallback::Polygon);
        EXPECT_LE(hull.extents[2], hull.tolerance);
        EXPECT_NE(hull.message.find("coplanar"), std::string::npos) << hull.message;
        // The same vertices as Qhull's 2-D hull of the disc coordinates.
        const auto ref = qhull_hull_2d(disc);
        ASSERT_TRUE(ref.ok);
        EXPECT_EQ(hull.vertices, ref.vertices);
        // The front face's normal is the plane's, either way round.
        EXPECT_NEAR(std::fabs(dot(hull.faces[0].plane.normal, cross(e1, e2))), 1.0, 1e-9);
        const nlohmann::json j = hull_to_json(hull);
        EXPECT_EQ(j["fallback"], "polygon");
        EXPECT_EQ(j["dimension"], 2);
        EXPECT_EQ(j["faces"].size(), 2u);
        const auto& dim = std::get<DimensionEvent>(log.events()[2]);
        EXPECT_EQ(dim.fallback, Fallback::Polygon);
        EXPECT_EQ(dim.dimension, 2);
        EXPECT_EQ(dim.dropped_axis, hull.dropped_axis);
    }
}

// A regular polygon of a thousand or more points, all at one z that is not a short binary
// fraction: the polygon's plane comes from the mean of its vertices, which a plain sum of the
// same z a thousand times put 13 tolerances above them.
TEST(Flat, LargeRegularPolygonKeepsItsPlane) {
    for (int n : {1000, 3000}) {
        SCOPED_TRACE(std::to_string(n) + " points");
        std::vector<Vec3> pts;
        for (int k = 0; k < n; ++k) {
            const double t = 2 * std::numbers::pi * k / n;
            pts.push_back({0.3 * std::cos(t), 0.3 * std::sin(t), 0.3716470731235831});
        }
        const Hull hull = QuickHull3D().build(pts);
        expect_valid(hull, pts);
        EXPECT_EQ(hull.dimension, 2);
        EXPECT_EQ(hull.fallback, Fallback::Polygon);
        EXPECT_EQ(hull.vertices.size(), std::size_t(n));
        ASSERT_EQ(hull.faces.size(), 2u);
        for (const HullFace& f : hull.faces)
            for (int v : f.vertices)
                EXPECT_LE(std::fabs(f.plane.distance(hull.positions[v])), hull.tolerance);
        expect_same_as_qhull_2d(hull, pts);
    }
}

TEST(Flat, FewPoints) {
    QuickHull3D qh;
    Hull h = qh.build(std::vector<Vec3>{{1, 2, 3}});
    expect_valid(h, std::vector<Vec3>{{1, 2, 3}});
    EXPECT_EQ(h.fallback, Fallback::Point);
    EXPECT_EQ(h.vertices, (std::vector<int>{0}));

    const std::vector<Vec3> two = {{0, 0, 0}, {1, 1, 1}};
    h = qh.build(two);
    expect_valid(h, two);
    EXPECT_EQ(h.fallback, Fallback::Segment);
    EXPECT_EQ(h.vertices, (std::vector<int>{0, 1}));

    const std::vector<Vec3> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    h = qh.build(three);
    expect_valid(h, three);
    EXPECT_EQ(h.fallback, Fallback::Polygon);
    EXPECT_EQ(h.vertices.size(), 3u);
    EXPECT_EQ(h.faces.size(), 2u);
    EXPECT_EQ(h.edge_count(), 3u);

    const std::vector<Vec3> collinear3 = {{0, 0, 0}, {2, 2, 2}, {1, 1, 1}};
    h = qh.build(collinear3);
    expect_valid(h, collinear3);
    EXPECT_EQ(h.fallback, Fallback::Segment);
    EXPECT_EQ(h.vertices, (std::vector<int>{0, 1}));

    const std::vector<Vec3> same = {{5, 5, 5}, {5, 5, 5}, {5, 5, 5}, {5, 5, 5}, {5, 5, 5}};
    h = qh.build(same);
    expect_valid(h, same);
    EXPECT_EQ(h.fallback, Fallback::Point);
    EXPECT_EQ(h.dimension, 0);
    EXPECT_EQ(h.vertices.size(), 1u);
}

TEST(Flat, CollinearGivesTheEndPoints) {
    const auto pts = gen::on_segment(1000, 3);
    EventLog log;
    const Hull hull = QuickHull3D().build(pts, {}, &log);
    expect_valid(hull, pts);
    EXPECT_EQ(hull.dimension, 1);
    EXPECT_EQ(hull.fallback, Fallback::Segment);
    // The end points by brute force: smallest and largest x (the direction has x > 0).
    const auto [lo, hi] = std::minmax_element(pts.begin(), pts.end(),
                                              [](Vec3 a, Vec3 b) { return a.x < b.x; });
    std::vector<int> ends = {static_cast<int>(lo - pts.begin()), static_cast<int>(hi - pts.begin())};
    std::sort(ends.begin(), ends.end());
    EXPECT_EQ(hull.vertices, ends);
    EXPECT_NE(hull.message.find("collinear"), std::string::npos) << hull.message;
    // setup stage, search, dimension, the end points as vertices, the rest inside, finish, done.
    const auto ev = log.events();
    ASSERT_EQ(ev.size(), 7u);
    const auto& search = std::get<SimplexSearchEvent>(ev[1]);
    const auto& dim = std::get<DimensionEvent>(ev[2]);
    EXPECT_EQ(dim.dimension, 1);
    EXPECT_EQ(dim.fallback, Fallback::Segment);
    std::vector<int> named = {search.points[0], search.points[1]};
    std::sort(named.begin(), named.end());
    EXPECT_EQ(named, ends);  // the search names the end points first
    EXPECT_LE(search.line_distance, dim.tolerance);
    const auto& vertices = std::get<PointsMovedEvent>(ev[3]);
    EXPECT_EQ(vertices.status, PointStatus::Vertex);
    EXPECT_EQ(std::vector<int>(vertices.points.begin(), vertices.points.end()), ends);
    const auto& inside = std::get<PointsMovedEvent>(ev[4]);
    EXPECT_EQ(inside.status, PointStatus::Interior);
    EXPECT_EQ(inside.points.size(), pts.size() - 2);
    EXPECT_EQ(std::get<StageEvent>(ev[5]).kind, StageKind::Finish);
    EXPECT_EQ(std::get<DoneEvent>(ev[6]).vertices, 2);
}

TEST(Flat, DuplicatesAndNearDuplicatesAreOneVertex) {
    // The corners of a square, each repeated and jittered within a tenth of the tolerance,
    // and the same for a cube in 3-D.
    gen::Rng rng(9);
    for (int dim : {2, 3}) {
        std::vector<Vec3> corners;
        for (int i = 0; i < (dim == 2 ? 4 : 8); ++i)
            corners.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, dim == 3 && (i & 4) ? 1.0 : dim == 3 ? -1.0 : 0.0});
        const double tol = derived_tolerance(corners);
        std::vector<Vec3> pts;
        for (int copy = 0; copy < 6; ++copy)
            for (const Vec3& c : corners) {
                Vec3 p = c;
                if (copy % 2) {
                    p.x += 0.1 * tol * rng.uniform11();
                    p.y += 0.1 * tol * rng.uniform11();
                    if (dim == 3) p.z += 0.1 * tol * rng.uniform11();
                }
                pts.push_back(p);
            }
        HullOptions options;
        options.input_dimension = dim;
        const Hull hull = QuickHull3D().build(pts, options);
        expect_valid(hull, pts);
        EXPECT_EQ(hull.vertices.size(), corners.size()) << dim << "-D";
        for (std::size_t i = 0; i < hull.positions.size(); ++i)
            for (std::size_t j = i + 1; j < hull.positions.size(); ++j)
                EXPECT_GT(length(hull.positions[i] - hull.positions[j]), hull.tolerance);
    }
    // Clusters of exact and near copies in a plane.
    std::vector<Vec3> flat;
    for (const Vec3& p : gen::clusters(3000, 4, 1e-16)) flat.push_back({p.x, p.y, 0});
    const Hull hull = QuickHull3D().build(flat, two_d());
    expect_valid(hull, flat);
    for (std::size_t i = 0; i < hull.positions.size(); ++i)
        for (std::size_t j = i + 1; j < hull.positions.size(); ++j)
            EXPECT_GT(length(hull.positions[i] - hull.positions[j]), hull.tolerance);
}

// The event stream of a 2-D run, rebuilt by the replay state, ends at the polygon.
TEST(Flat, EventsRebuildThePolygon) {
    for (int kind = 0; kind < 3; ++kind) {
        std::vector<Vec3> pts = kind == 0   ? gen::uniform_square(2000, 2)
                                : kind == 1 ? grid(12, 0.5)
                                            : gen::on_circle(300, 4);
        if (kind == 2)  // the circle, coplanar in 3-D: a plane x = 2 (dropped axis x)
            for (Vec3& p : pts) p = {2, p.x, p.y};
        SCOPED_TRACE("kind " + std::to_string(kind));
        EventLog log;
        const Hull hull = QuickHull3D().build(pts, kind == 2 ? HullOptions{} : two_d(), &log);
        expect_valid(hull, pts);
        const auto ev = log.events();
        ASSERT_GE(ev.size(), 7u);
        const auto& dim = std::get<DimensionEvent>(ev[2]);
        EXPECT_EQ(dim.dimension, 2);
        EXPECT_EQ(dim.input_dimension, kind == 2 ? 3 : 2);
        EXPECT_EQ(dim.dropped_axis, kind == 2 ? 0 : 2);
        // The 2-D run's own search, then the triangle's edges, then its corners as vertices.
        const auto& search = std::get<SimplexSearchEvent>(ev[3]);
        EXPECT_EQ(search.points.size(), 3u);
        const auto& simplex = std::get<FacesCreatedEvent>(ev[4]);
        EXPECT_EQ(simplex.faces.size(), 3u);
        EXPECT_EQ(simplex.vertices.size(), 6u);
        EXPECT_EQ(std::vector<int>(simplex.sizes.begin(), simplex.sizes.end()), std::vector<int>(3, 2));
        EXPECT_EQ(event_type_name(ev[4], 2), "edges_created");

        HullState state(pts.size());
        int iterations = 0, merges = 0;
        for (std::size_t i = 0; i < ev.size(); ++i) {
            state.apply(ev[i]);
            if (const auto* ep = std::get_if<ExtremePointEvent>(&ev[i])) {
                ++iterations;
                ASSERT_LT(i + 5, ev.size());
                const auto& vis = std::get<VisibleFacesEvent>(ev[i + 1]);
                const auto& hor = std::get<HorizonEvent>(ev[i + 2]);
                const auto& gone = std::get<FacesDeletedEvent>(ev[i + 3]);
                const auto& cone = std::get<FacesCreatedEvent>(ev[i + 4]);
                const auto& apex = std::get<PointsMovedEvent>(ev[i + 5]);
                EXPECT_EQ(vis.faces.front(), ep->face);
                EXPECT_EQ(gone.faces.size(), vis.faces.size());
                ASSERT_EQ(hor.edges.size(), 2u);
                for (const HorizonEdge& e : hor.edges) {
                    EXPECT_EQ(e.tail, e.head);
                    EXPECT_LE(e.outside_distance, search.tolerance);  // the edge that stays does not see EP
                }
                ASSERT_EQ(cone.faces.size(), 2u);
                EXPECT_EQ(apex.points[0], ep->point);
                EXPECT_EQ(cone.vertices[0], hor.edges[0].tail);
                EXPECT_EQ(cone.vertices[1], ep->point);
                EXPECT_EQ(cone.vertices[3], hor.edges[1].head);
                // Each edge's line, as the builder fits it: through both ends, unit normal in the plane.
                for (int k = 0; k < 2; ++k) {
                    const Plane& line = cone.planes[static_cast<std::size_t>(k)];
                    EXPECT_NEAR(length(line.normal), 1.0, 1e-12);
                    EXPECT_EQ(component(line.normal, dim.dropped_axis), 0.0);
                    for (int c = 0; c < 2; ++c)
                        EXPECT_LE(std::fabs(line.distance(pts[cone.vertices[2 * k + c]])), search.tolerance);
                }
                // The vertices inside the chain leave the hull (the visible edges' inner ends).
                if (vis.faces.size() > 1) {
                    ASSERT_LT(i + 6, ev.size());
                    const auto& inside = std::get<PointsMovedEvent>(ev[i + 6]);
                    EXPECT_EQ(inside.status, PointStatus::Interior);
                    EXPECT_EQ(inside.points.size() + 1, vis.faces.size());
                }
            }
            if (const auto* m = std::get_if<MergeEvent>(&ev[i])) {
                ++merges;
                EXPECT_EQ(m->rule, MergeRule::Corner);
                const auto& changed = std::get<FacesChangedEvent>(ev[i + 2]);
                ASSERT_EQ(changed.faces.size(), 1u);
                EXPECT_EQ(changed.vertices.size(), 2u);
                EXPECT_EQ(std::get<PointsMovedEvent>(ev[i + 3]).points.size(), 1u);
                if (m->reason == MergeReason::Coplanar) {
                    EXPECT_LE(std::fabs(m->distance), m->limit);
                } else {
                    EXPECT_EQ(m->reason, MergeReason::Concave);
                    EXPECT_GT(m->distance, m->limit);
                }
            }
        }
        EXPECT_TRUE(state.done());
        EXPECT_EQ(iterations, hull.iterations);
        EXPECT_EQ(merges, hull.merges);
        // The live edges form one cycle through exactly the hull's vertices.
        const auto live = state.live_faces();
        ASSERT_EQ(live.size(), hull.vertices.size());
        std::map<int, int> next;
        for (int f : live) {
            ASSERT_EQ(state.polygon(f).size(), 2u);
            EXPECT_TRUE(next.emplace(state.polygon(f)[0], state.polygon(f)[1]).second);
        }
        std::set<int> cycle;
        int v = next.begin()->first;
        for (std::size_t k = 0; k < live.size(); ++k) { cycle.insert(v); v = next[v]; }
        EXPECT_EQ(v, next.begin()->first);
        EXPECT_EQ(std::vector<int>(cycle.begin(), cycle.end()), hull.vertices);
        EXPECT_EQ(state.vertices(), hull.vertices);
        // The same stream again, byte for byte.
        EventLog again;
        QuickHull3D().build(pts, kind == 2 ? HullOptions{} : two_d(), &again);
        ASSERT_EQ(again.size(), log.size());
        for (std::size_t i = 0; i < log.size(); ++i)
            ASSERT_EQ(event_to_json(again.events()[i]).dump(), event_to_json(ev[i]).dump());
    }
}

TEST(Hull2D, CollinearInputGivesItsEndPoints) {
    std::vector<Vec3> pts;
    for (const Vec3& p : gen::on_segment(200, 8)) pts.push_back({p.x, p.y, 0});
    const Hull hull = QuickHull3D().build(pts, two_d());
    expect_valid(hull, pts);
    EXPECT_EQ(hull.dimension, 1);
    EXPECT_EQ(hull.fallback, Fallback::Segment);
    EXPECT_EQ(hull.vertices.size(), 2u);
}

// Thousands of small sets drawn from tiny integer grids: duplicates, collinear runs and exact
// planes everywhere. In the plane z = 0 (against Qhull's 2-D hull), in a tilted plane, and in a
// plane through points a million from the origin (where the flat faces' plane once came out
// off by more than the limit: the Newell sums cancelled).
TEST(Flat, SmallIntegerSetsAgainstQhull) {
    gen::Rng rng(42);
    int compared = 0;
    for (int it = 0; it < 30000; ++it) {
        const int n = 1 + static_cast<int>(rng.below(40)), g = 1 + static_cast<int>(rng.below(6));
        const int mode = static_cast<int>(rng.below(3));
        std::vector<Vec3> pts;
        for (int i = 0; i < n; ++i) {
            const double a = static_cast<double>(rng.below(g + 1)), b = static_cast<double>(rng.below(g + 1));
            if (mode == 0) pts.push_back({a, b, 0});
            else if (mode == 1) pts.push_back({a, b, a + 2 * b});
            else pts.push_back({1e6 + a * 1e-3, 3 * a - b, -b});
        }
        HullOptions options;
        options.input_dimension = mode == 0 ? 2 : 3;
        const Hull hull = QuickHull3D().build(pts, options);
        ASSERT_EQ(hull.status, HullStatus::Ok) << "set " << it << ": " << hull.message;
        const ValidationReport report = validate(hull, pts);
        ASSERT_TRUE(report.ok()) << "set " << it << ": " << report.issues[0].invariant << ": "
                                 << report.issues[0].detail;
        if (mode != 0 || hull.dimension != 2) continue;
        const auto ref = qhull_hull_2d(pts);
        if (!ref.ok) continue;
        ++compared;
        ASSERT_EQ(positions(pts, hull.vertices), positions(pts, ref.vertices)) << "set " << it;
    }
    EXPECT_GT(compared, 5000);
}

TEST(Flat, ValidatorCatchesAPointOutside) {
    const auto pts = gen::uniform_square(200, 3);
    const Hull hull = QuickHull3D().build(pts, two_d());
    ASSERT_TRUE(validate(hull, pts).ok());
    std::vector<Vec3> more = pts;
    more.push_back({1.5, 0, 0});  // in the plane, outside the square
    const ValidationReport in_plane = validate(hull, more);
    ASSERT_FALSE(in_plane.ok());
    EXPECT_EQ(in_plane.issues[0].invariant, "outside");
    EXPECT_FALSE(test::check_hull(hull, more).empty());
    more.back() = {0, 0, 1e-6};  // inside the square, off its plane
    EXPECT_FALSE(validate(hull, more).ok());

    const auto line = gen::on_segment(50, 1);
    const Hull seg = QuickHull3D().build(line);
    ASSERT_TRUE(validate(seg, line).ok());
    std::vector<Vec3> off = line;
    off.push_back({0, 0, 1e-9});
    EXPECT_FALSE(validate(seg, off).ok());
    EXPECT_FALSE(test::check_hull(seg, off).empty());
}

}  // namespace
}  // namespace hullscope
