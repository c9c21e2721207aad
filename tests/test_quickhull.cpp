// The builder, its event stream, the validator and the replay state.

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "hullscope/event_json.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"

using namespace hullscope;

namespace {

// A polygon as a canonical cycle of input indices: rotated to start at its smallest index, so
// two polygons compare equal exactly when they are the same cycle in the same direction.
std::vector<int> canonical(std::vector<int> cycle) {
    auto smallest = std::min_element(cycle.begin(), cycle.end());
    std::rotate(cycle.begin(), smallest, cycle.end());
    return cycle;
}

std::set<std::vector<int>> hull_polygons(const Hull& hull) {
    std::set<std::vector<int>> out;
    for (const HullFace& f : hull.faces) {
        std::vector<int> cycle;
        for (int v : f.vertices) cycle.push_back(hull.vertices[v]);
        out.insert(canonical(cycle));
    }
    return out;
}

std::vector<std::string> as_json_lines(const EventLog& log) {
    std::vector<std::string> lines;
    for (const Event& e : log.events()) lines.push_back(event_to_json(e).dump());
    return lines;
}

std::vector<Vec3> jittered_cube() {
    std::vector<Vec3> pts = gen::lattice(4);
    for (Vec3 p : gen::uniform_cube(200, 11)) pts.push_back(p * 1.4 + Vec3{1.5, 1.5, 1.5});
    return pts;
}

}  // namespace

TEST(QuickHull, TetrahedronIsItself) {
    std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 0.1}};
    Hull hull = QuickHull3D().build(pts);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    EXPECT_EQ(hull.vertices, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(hull.faces.size(), 4u);
    EXPECT_EQ(hull.edge_count(), 6u);
    // Every face's normal points away from the interior point.
    for (const HullFace& f : hull.faces) EXPECT_LT(f.plane.distance(pts[4]), 0);
}

TEST(QuickHull, DerivedToleranceFollowsTheDataScale) {
    std::vector<Vec3> pts = gen::uniform_cube(100, 1);
    for (Vec3& p : pts) p = p * 1000.0 + Vec3{5000, 0, 0};
    double mx = 0, my = 0, mz = 0;
    for (Vec3 p : pts) {
        mx = std::max(mx, std::fabs(p.x));
        my = std::max(my, std::fabs(p.y));
        mz = std::max(mz, std::fabs(p.z));
    }
    Hull hull = QuickHull3D().build(pts);
    EXPECT_DOUBLE_EQ(hull.tolerance, 3 * (mx + my + mz) * DBL_EPSILON);
    EXPECT_DOUBLE_EQ(derived_tolerance(pts), hull.tolerance);
    HullOptions options;
    options.tolerance = 1e-3;
    EXPECT_EQ(QuickHull3D().build(pts, options).tolerance, 1e-3);
}

TEST(QuickHull, ReportsInputItCannotHull) {
    QuickHull3D qh;
    EXPECT_EQ(qh.build(std::vector<Vec3>{}).status, HullStatus::TooFewPoints);

    std::vector<Vec3> nan = gen::uniform_cube(10, 2);
    nan[5].y = std::numeric_limits<double>::quiet_NaN();
    Hull h = qh.build(nan);
    EXPECT_EQ(h.status, HullStatus::Invalid);
    EXPECT_NE(h.message.find("point 5"), std::string::npos) << h.message;
    nan[5].y = std::numeric_limits<double>::infinity();
    EXPECT_EQ(qh.build(nan).status, HullStatus::Invalid);
    // Lower-dimensional inputs are not refused: see test_flat.cpp.
}

TEST(QuickHull, LatticeIsExactlyTheCube) {
    std::vector<Vec3> pts = gen::lattice(5);
    Hull hull = QuickHull3D().build(pts);
    ASSERT_EQ(hull.status, HullStatus::Ok);
    EXPECT_EQ(hull.vertices.size(), 8u);
    ASSERT_EQ(hull.faces.size(), 6u);
    for (const HullFace& f : hull.faces) EXPECT_EQ(f.vertices.size(), 4u);
    for (Vec3 p : hull.positions)
        for (double c : {p.x, p.y, p.z}) EXPECT_TRUE(c == 0 || c == 4);
    EXPECT_GT(hull.merges, 0);
}

TEST(QuickHull, ListenerChangesNothing) {
    std::vector<Vec3> pts = jittered_cube();
    QuickHull3D qh;
    Hull quiet = qh.build(pts);
    EventLog log;
    Hull heard = qh.build(pts, {}, &log);
    EXPECT_EQ(quiet.vertices, heard.vertices);
    EXPECT_EQ(hull_polygons(quiet), hull_polygons(heard));
    EXPECT_GT(log.size(), 10u);
}

TEST(Events, SameInputSameStream) {
    std::vector<Vec3> pts = jittered_cube();
    EventLog a, b;
    QuickHull3D().build(pts, {}, &a);
    QuickHull3D().build(pts, {}, &b);
    EXPECT_EQ(as_json_lines(a), as_json_lines(b));
}

TEST(Events, StreamHasTheDocumentedShape) {
    std::vector<Vec3> pts = jittered_cube();
    EventLog log;
    Hull hull = QuickHull3D().build(pts, {}, &log);
    const auto ev = log.events();
    ASSERT_GE(ev.size(), 6u);
    // The setup stage: the search, the dimension, the simplex and its vertices.
    const auto* setup = std::get_if<StageEvent>(&ev[0]);
    ASSERT_TRUE(setup);
    EXPECT_EQ(setup->kind, StageKind::Setup);
    const auto* search = std::get_if<SimplexSearchEvent>(&ev[1]);
    const auto* dim = std::get_if<DimensionEvent>(&ev[2]);
    const auto* simplex = std::get_if<FacesCreatedEvent>(&ev[3]);
    const auto* corners = std::get_if<PointsMovedEvent>(&ev[4]);
    ASSERT_TRUE(search && dim && simplex && corners);
    EXPECT_EQ(dim->dimension, 3);
    EXPECT_EQ(dim->fallback, Fallback::None);
    EXPECT_EQ(dim->tolerance, hull.tolerance);
    EXPECT_EQ(std::set<int>(search->points.begin(), search->points.end()).size(), 4u);
    EXPECT_GT(search->pair_distance, 0);
    EXPECT_GT(search->line_distance, 0);
    EXPECT_GT(search->plane_distance, hull.tolerance);
    EXPECT_EQ(search->tolerance, hull.tolerance);
    EXPECT_EQ(simplex->faces.size(), 4u);
    EXPECT_EQ(simplex->planes.size(), 4u);
    EXPECT_EQ(corners->status, PointStatus::Vertex);
    EXPECT_EQ(std::set<int>(corners->points.begin(), corners->points.end()),
              std::set<int>(search->points.begin(), search->points.end()));
    ASSERT_TRUE(std::holds_alternative<DoneEvent>(ev.back()));
    const auto* finish = std::get_if<StageEvent>(&ev[ev.size() - 2]);
    ASSERT_TRUE(finish);
    EXPECT_EQ(finish->kind, StageKind::Finish);

    int iterations = 0, merges = 0;
    for (std::size_t i = 0; i < ev.size(); ++i) {
        if (const auto* stage = std::get_if<StageEvent>(&ev[i]); stage && stage->kind == StageKind::Iteration) {
            ++iterations;
            EXPECT_EQ(stage->number, iterations);
            // An iteration is narrated in order: extreme point, visible faces, horizon, the
            // visible faces deleted, the cone created, its apex a vertex.
            ASSERT_LT(i + 6, ev.size());
            const auto* ep = std::get_if<ExtremePointEvent>(&ev[i + 1]);
            const auto* vis = std::get_if<VisibleFacesEvent>(&ev[i + 2]);
            const auto* hor = std::get_if<HorizonEvent>(&ev[i + 3]);
            const auto* gone = std::get_if<FacesDeletedEvent>(&ev[i + 4]);
            const auto* cone = std::get_if<FacesCreatedEvent>(&ev[i + 5]);
            const auto* apex = std::get_if<PointsMovedEvent>(&ev[i + 6]);
            ASSERT_TRUE(ep && vis && hor && gone && cone && apex);
            EXPECT_GT(ep->distance, hull.tolerance);
            EXPECT_EQ(vis->faces.front(), ep->face);  // the walk starts at the picked face
            for (double d : vis->distances) EXPECT_GT(d, hull.tolerance);
            EXPECT_TRUE(std::equal(vis->faces.begin(), vis->faces.end(), gone->faces.begin(), gone->faces.end()));
            // The horizon is one closed loop: each edge starts where the previous ended.
            for (std::size_t k = 0; k < hor->edges.size(); ++k)
                EXPECT_EQ(hor->edges[k].head, hor->edges[(k + 1) % hor->edges.size()].tail);
            // The faces across the horizon failed the visibility test, and say by how much.
            for (const HorizonEdge& e : hor->edges) {
                EXPECT_LE(e.outside_distance, hull.tolerance) << "face " << e.outside;
                EXPECT_EQ(std::count(vis->faces.begin(), vis->faces.end(), e.outside), 0) << "face " << e.outside;
            }
            // The cone: a triangle on each horizon edge, to the extreme point, with its plane.
            ASSERT_EQ(cone->faces.size(), hor->edges.size());
            ASSERT_EQ(cone->planes.size(), cone->faces.size());
            for (std::size_t k = 0; k < cone->faces.size(); ++k) {
                EXPECT_EQ(cone->sizes[k], 3);
                EXPECT_EQ(cone->vertices[3 * k + 2], ep->point);
                EXPECT_NEAR(length(cone->planes[k].normal), 1.0, 1e-12);
                for (int c = 0; c < 3; ++c)
                    EXPECT_LE(std::fabs(cone->planes[k].distance(pts[cone->vertices[3 * k + c]])), hull.tolerance);
            }
            EXPECT_EQ(apex->status, PointStatus::Vertex);
            ASSERT_EQ(apex->points.size(), 1u);
            EXPECT_EQ(apex->points[0], ep->point);
        }
        if (const auto* m = std::get_if<MergeEvent>(&ev[i])) {
            ++merges;
            EXPECT_EQ(m->limit, hull.tolerance);
            if (m->reason == MergeReason::Coplanar) {
                EXPECT_LE(std::fabs(m->distance), m->limit);
            }
            if (m->reason == MergeReason::Concave) {
                EXPECT_GT(m->distance, m->limit);
            }
            EXPECT_EQ(m->rule == MergeRule::Repair, m->reason == MergeReason::Inverted);
            // Its mutations follow: the absorbed faces deleted, the survivor reshaped first.
            ASSERT_LT(i + 2, ev.size());
            const auto* gone = std::get_if<FacesDeletedEvent>(&ev[i + 1]);
            const auto* changed = std::get_if<FacesChangedEvent>(&ev[i + 2]);
            ASSERT_TRUE(gone && changed);
            ASSERT_EQ(gone->faces.size(), 1 + m->also_absorbed.size());
            EXPECT_EQ(gone->faces[0], m->absorbed);
            ASSERT_FALSE(changed->faces.empty());
            EXPECT_EQ(changed->faces[0], m->face);
            EXPECT_GE(changed->sizes[0], 3);
        }
    }
    EXPECT_EQ(iterations, hull.iterations);
    EXPECT_EQ(merges, hull.merges);
    const auto& done = std::get<DoneEvent>(ev.back());
    EXPECT_EQ(done.vertices, static_cast<int>(hull.vertices.size()));
    EXPECT_EQ(done.faces, static_cast<int>(hull.faces.size()));
}

// The replay contract: the events alone rebuild the hull, face by face.
class Rebuild : public ::testing::TestWithParam<int> {};

TEST_P(Rebuild, FinalHullFromEventsAlone) {
    std::vector<Vec3> pts;
    switch (GetParam()) {
        case 0: pts = jittered_cube(); break;
        case 1: pts = gen::on_sphere(2000, 5); break;
        case 2: pts = gen::cylinder(20, 48); break;
        case 3: pts = gen::cube_surface(3000, 8); break;
        case 4: pts = gen::uniform_ball(20000, 9); break;
    }
    EventLog log;
    Hull hull = QuickHull3D().build(pts, {}, &log);
    ASSERT_EQ(hull.status, HullStatus::Ok);
    HullState state(pts.size());
    for (const Event& e : log.events()) state.apply(e);
    EXPECT_TRUE(state.done());
    std::set<std::vector<int>> replayed;
    for (int f : state.live_faces()) replayed.insert(canonical(state.polygon(f)));
    EXPECT_EQ(replayed, hull_polygons(hull));
    EXPECT_EQ(state.vertices(), hull.vertices);
    // Every other point ended inside or on a live face within tolerance: nothing is left
    // assigned or unprocessed.
    for (std::size_t p = 0; p < pts.size(); ++p) {
        PointStatus s = state.status(static_cast<int>(p));
        bool vertex = std::binary_search(hull.vertices.begin(), hull.vertices.end(), static_cast<int>(p));
        if (vertex) {
            EXPECT_EQ(s, PointStatus::Vertex) << "point " << p;
        } else if (s == PointStatus::Coplanar) {
            int f = state.assigned_face(static_cast<int>(p));
            ASSERT_TRUE(state.face_live(f)) << "point " << p << " is coplanar to dead face " << f;
        } else {
            EXPECT_EQ(s, PointStatus::Interior) << "point " << p;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Inputs, Rebuild, ::testing::Range(0, 5));

// A thin slab (7 tolerances thick) and near-duplicates: inputs where faces are refitted and
// vertices merged away within one iteration, which is where the replay once fell out of step
// and outside points were lost.
std::vector<Vec3> thin_slab(std::uint64_t seed) {
    gen::Rng rng(seed);
    std::vector<Vec3> pts;
    for (int i = 0; i < 1000; ++i) pts.push_back({rng.uniform11(), rng.uniform11(), 1e-14 * rng.uniform11()});
    return pts;
}

std::vector<Vec3> jittered_copies(std::uint64_t seed) {
    gen::Rng rng(seed);
    std::vector<Vec3> pts;
    for (Vec3 p : gen::on_sphere(30, seed))
        for (int copy = 0; copy < 30; ++copy)
            pts.push_back({p.x * (1 + 1e-14 * rng.uniform11()), p.y * (1 + 1e-14 * rng.uniform11()),
                           p.z * (1 + 1e-14 * rng.uniform11())});
    return pts;
}

// Slabs 45 and 15 tolerances thick (the second kept in 3-D by an explicit tolerance), where
// chains of coplanar merges once left points and corners tens to thousands of tolerances off
// (README, Known limits): every finished hull now keeps every invariant.
TEST(QuickHull, ThinSlabsKeepEveryInvariant) {
    for (auto [thickness, explicit_tolerance] : {std::pair{3e-14, false}, std::pair{1e-14, true}}) {
        for (std::uint64_t seed = 1; seed <= 40; ++seed) {
            gen::Rng rng(seed);
            std::vector<Vec3> pts(1000);
            for (Vec3& p : pts) p = {rng.uniform11(), rng.uniform11(), thickness * rng.uniform11()};
            HullOptions options;
            if (explicit_tolerance) options.tolerance = derived_tolerance(pts);
            const Hull hull = QuickHull3D().build(pts, options);
            ASSERT_EQ(hull.status, HullStatus::Ok) << "t " << thickness << ", seed " << seed;
            const ValidationReport report = validate(hull, pts);
            EXPECT_TRUE(report.ok()) << "t " << thickness << ", seed " << seed << ": "
                                     << (report.ok() ? "" : report.issues[0].detail);
        }
    }
}

class ReplayEveryIteration : public ::testing::TestWithParam<int> {};

TEST_P(ReplayEveryIteration, MatchesTheBuilder) {
    std::vector<Vec3> pts;
    switch (GetParam()) {
        case 0: pts = jittered_cube(); break;
        case 1: pts = thin_slab(1); break;
        case 2: pts = jittered_copies(1); break;
    }
    EventLog log;
    QuickHull3D qh;
    // An explicit tolerance keeps the thin slab in 3-D (with the derived one it is taken as flat).
    HullOptions options;
    options.tolerance = derived_tolerance(pts);
    ASSERT_EQ(qh.start(pts, options, &log), HullStatus::Ok);
    HullState state(pts.size());
    std::size_t applied = 0;
    auto catch_up = [&] {
        for (; applied < log.size(); ++applied) state.apply(log.events()[applied]);
    };
    do {
        catch_up();
        Hull now = qh.hull();
        std::set<std::vector<int>> replayed;
        for (int f : state.live_faces()) replayed.insert(canonical(state.polygon(f)));
        ASSERT_EQ(replayed, hull_polygons(now)) << "iteration " << qh.iteration();
        // Points in a conflict list are exactly those the replay shows as assigned there.
        const HalfEdgeMesh& m = qh.mesh();
        std::vector<char> listed(pts.size(), 0);
        for (std::size_t slot = 0; slot < m.faces.size(); ++slot) {
            if (!m.alive(static_cast<int>(slot))) continue;
            for (int p : qh.conflict_points(static_cast<int>(slot))) {
                listed[p] = 1;
                ASSERT_EQ(state.status(p), PointStatus::Assigned) << "point " << p << ", iteration " << qh.iteration();
                ASSERT_EQ(state.assigned_face(p), m.faces[slot].id);
            }
        }
        for (std::size_t p = 0; p < pts.size(); ++p) {
            if (state.status(static_cast<int>(p)) != PointStatus::Assigned) continue;
            ASSERT_TRUE(listed[p]) << "the replay has point " << p << " assigned to face "
                                   << state.assigned_face(static_cast<int>(p))
                                   << " but no conflict list holds it, iteration " << qh.iteration();
        }
    } while (qh.step());
}

INSTANTIATE_TEST_SUITE_P(Inputs, ReplayEveryIteration, ::testing::Range(0, 3));

TEST(QuickHull, CoordinateRange) {
    for (double scale : {1e-60, 1e-20, 1e20, 1e60}) {
        std::vector<Vec3> pts = gen::on_sphere(300, 1);
        for (Vec3& p : pts) p = p * scale;
        Hull hull = QuickHull3D().build(pts);
        ASSERT_EQ(hull.status, HullStatus::Ok) << scale << ": " << hull.message;
        EXPECT_EQ(hull.vertices.size(), pts.size()) << scale;
        EXPECT_TRUE(validate(hull, pts).ok()) << scale;
    }
    for (double scale : {1e-80, 1e80, 1e300}) {
        std::vector<Vec3> pts = gen::on_sphere(300, 1);
        for (Vec3& p : pts) p = p * scale;
        Hull hull = QuickHull3D().build(pts);
        EXPECT_EQ(hull.status, HullStatus::Invalid) << scale;
        EXPECT_NE(hull.message.find("supported range"), std::string::npos) << hull.message;
    }
}

TEST(Validator, PassesAfterEveryIteration) {
    for (auto pts : {jittered_cube(), gen::on_sphere(500, 3), gen::cube_surface(2000, 4)}) {
        QuickHull3D qh;
        ASSERT_EQ(qh.start(pts), HullStatus::Ok);
        do {
            ValidationReport report = validate(qh);
            ASSERT_TRUE(report.ok()) << "iteration " << qh.iteration() << ": "
                                     << report.issues[0].invariant << ": " << report.issues[0].detail;
        } while (qh.step());
        EXPECT_TRUE(validate(qh.hull(), pts).ok());
    }
}

TEST(Validator, CatchesAPointOutside) {
    std::vector<Vec3> pts = gen::uniform_cube(300, 6);
    Hull hull = QuickHull3D().build(pts);
    pts.push_back({3, 0, 0});
    ValidationReport report = validate(hull, pts);
    ASSERT_FALSE(report.ok());
    EXPECT_EQ(report.issues[0].invariant, "outside");
    EXPECT_NE(report.issues[0].detail.find("point 300"), std::string::npos);
}

// A point a hair beyond the limit: the message must show a distance that reads larger than
// the limit it names (at three digits both read 0.5).
TEST(Validator, MessageTellsTheDistanceFromTheLimit) {
    std::vector<Vec3> pts;
    for (double x : {-1.0, 1.0})
        for (double y : {-1.0, 1.0})
            for (double z : {-1.0, 1.0}) pts.push_back({x, y, z});
    const Hull hull = QuickHull3D().build(pts);
    ASSERT_EQ(hull.faces.size(), 6u);
    pts.push_back({0, 0, 1.5});  // 0.5 above the top face, exactly
    ValidationLimits limits;
    limits.factor = 0.5 / hull.tolerance * (1 - 1e-12);
    const double limit = hull.tolerance * limits.factor;
    ASSERT_LT(limit, 0.5);
    const ValidationReport report = validate(hull, pts, limits);
    ASSERT_FALSE(report.ok());
    const std::string& detail = report.issues[0].detail;
    EXPECT_EQ(report.issues[0].invariant, "outside");
    const std::size_t is = detail.find(" is "), limit_at = detail.find("(limit ");
    ASSERT_NE(is, std::string::npos) << detail;
    ASSERT_NE(limit_at, std::string::npos) << detail;
    const double shown = std::stod(detail.substr(is + 4));
    const double shown_limit = std::stod(detail.substr(limit_at + 7));
    EXPECT_EQ(shown, 0.5) << detail;
    EXPECT_LT(shown_limit, shown) << detail;
    EXPECT_NEAR(shown_limit, limit, 1e-15) << detail;
}

TEST(Validator, CatchesBrokenTopology) {
    std::vector<Vec3> pts = gen::uniform_cube(300, 6);
    Hull hull = QuickHull3D().build(pts);
    Hull broken = hull;
    std::swap(broken.edges[0].twin, broken.edges[1].twin);
    EXPECT_FALSE(validate(broken, pts).ok());

    Hull missing = hull;  // drop one face and its half-edges: Euler's formula breaks
    missing.faces.pop_back();
    std::erase_if(missing.edges, [&](const HullEdge& e) {
        return e.face == static_cast<int>(missing.faces.size());
    });
    EXPECT_FALSE(validate(missing, pts).ok());
}

TEST(Validator, CatchesAConcaveEdge) {
    std::vector<Vec3> pts = gen::uniform_cube(300, 6);
    Hull hull = QuickHull3D().build(pts);
    // Push one vertex far outward: faces around it stay, so some edge turns concave or the
    // moved point's faces are no longer flat.
    hull.positions[0] = hull.positions[0] * 3.0;
    ValidationReport report = validate(hull, {});
    ASSERT_FALSE(report.ok());
    std::set<std::string> kinds;
    for (const auto& i : report.issues) kinds.insert(i.invariant);
    EXPECT_TRUE(kinds.count("convex") || kinds.count("flat"));
}

// The incremental validator (what --check runs) agrees with the full one after every iteration.
// Every (point, face) pair of the end state was measured by some incremental check while that
// face already stood, so the incremental maximum covers the final full one.
TEST(Validator, IncrementalAgreesWithFull) {
    for (auto pts : {jittered_cube(), gen::on_sphere(800, 13), gen::cube_surface(3000, 14),
                     gen::gaussian(2000, 15)}) {
        QuickHull3D qh;
        ASSERT_EQ(qh.start(pts), HullStatus::Ok);
        IncrementalValidator incremental(qh);
        double seen_outside = -1;
        do {
            ValidationReport full = validate(qh);
            ValidationReport step = incremental.check();
            ASSERT_EQ(full.ok(), step.ok()) << "iteration " << qh.iteration();
            seen_outside = std::max(seen_outside, step.max_outside);
        } while (qh.step());
        EXPECT_GE(seen_outside, validate(qh).max_outside);
    }
}

namespace {

bool names(const ValidationReport& report, const std::string& invariant) {
    return std::any_of(report.issues.begin(), report.issues.end(),
                       [&](const ValidationIssue& i) { return i.invariant == invariant; });
}

std::set<int> pending_points(const QuickHull3D& qh) {
    std::set<int> pending;
    for (std::size_t f = 0; f < qh.mesh().faces.size(); ++f)
        if (qh.mesh().alive(static_cast<int>(f)))
            for (int p : qh.conflict_points(static_cast<int>(f))) pending.insert(p);
    return pending;
}

}  // namespace

// A validator that always said "ok" would pass IncrementalAgreesWithFull on valid runs. Here a
// fault goes into what each iteration made, before either validator looks: a twin pointer of a
// new face, a new face's plane pushed outward (its vertices then lie below it), a point the
// iteration processed moved outside the hull. Both must name each one; the fault is then undone
// and the run goes on.
TEST(Validator, BothNameAFaultInjectedAtEveryIteration) {
    int point_faults = 0;
    for (std::vector<Vec3> pts : {gen::on_sphere(150, 21), gen::cube_surface(400, 22), gen::gaussian(300, 23)}) {
        QuickHull3D qh;
        ASSERT_EQ(qh.start(pts), HullStatus::Ok);
        // Writable through const_cast because the builder's own mesh is not const: the test
        // corrupts it on purpose, then restores every byte it changed.
        auto& mesh = const_cast<HalfEdgeMesh&>(qh.mesh());
        IncrementalValidator incremental(qh);
        ASSERT_TRUE(incremental.check().ok());
        std::set<int> pending = pending_points(qh);
        int faults = 0;
        while (qh.step()) {
            const int iteration = qh.iteration();
            int made = kNone;
            for (std::size_t f = 0; f < mesh.faces.size(); ++f)
                if (mesh.alive(static_cast<int>(f)) && mesh.faces[f].created == iteration) made = static_cast<int>(f);
            const std::set<int> now = pending_points(qh);
            int processed = kNone;  // left a conflict list this iteration, not a vertex
            std::set<int> vertices;
            for (const HalfEdge& e : mesh.edges)
                if (e.face != kNone) vertices.insert(e.vert);
            for (int p : pending)
                if (!now.count(p) && !vertices.count(p)) processed = p;
            pending = now;
            ASSERT_NE(made, kNone) << "iteration " << iteration << " made no face";

            enum class Fault { Twin, Plane, Point };
            // The point first: the incremental check tests a point against every face only the first
            // time it sees it processed.
            for (Fault fault : {Fault::Point, Fault::Plane, Fault::Twin}) {
                if (fault == Fault::Point && processed == kNone) continue;
                const int e = mesh.faces[made].edge;
                const int twin = mesh.edges[e].twin;
                const Plane plane = mesh.faces[made].plane;
                const Vec3 point = fault == Fault::Point ? pts[processed] : Vec3{};
                const char* invariant = fault == Fault::Twin ? "twin" : fault == Fault::Plane ? "flat" : "outside";
                if (fault == Fault::Twin) mesh.edges[e].twin = mesh.edges[e].next;
                if (fault == Fault::Plane) mesh.faces[made].plane.offset += 100 * qh.tolerance();
                if (fault == Fault::Point) pts[processed] = point * 3.0 + Vec3{1, 1, 1};  // well outside
                const ValidationReport step = incremental.check();
                const ValidationReport full = validate(qh);
                EXPECT_TRUE(names(step, invariant)) << "incremental missed " << invariant << " at iteration " << iteration;
                EXPECT_TRUE(names(full, invariant)) << "full missed " << invariant << " at iteration " << iteration;
                mesh.edges[e].twin = twin;
                mesh.faces[made].plane = plane;
                if (fault == Fault::Point) pts[processed] = point, ++point_faults;
                ++faults;
            }
            // Undone: the incremental validator sees the restored plane as a change and checks
            // the face again; what it reports now must be what the full check reports.
            EXPECT_EQ(incremental.check().ok(), validate(qh).ok()) << "iteration " << iteration;
        }
        EXPECT_GE(faults, 2 * qh.iteration());
    }
    EXPECT_GT(point_faults, 40);  // the sphere has no interior points; the others have some
}

TEST(Validator, IncrementalCatchesPointsOffThePlanes) {
    // A tolerance of 1e-2 on a sphere: points up to 1e-2 inside the hull's planes are taken as
    // coplanar and merged away. Checked against a limit a million times smaller, both
    // validators must object.
    std::vector<Vec3> pts = gen::on_sphere(2000, 16);
    HullOptions options;
    options.tolerance = 1e-2;
    QuickHull3D qh;
    ASSERT_EQ(qh.start(pts, options), HullStatus::Ok);
    while (qh.step()) {}
    ValidationLimits strict;
    strict.factor = 1e-6;
    IncrementalValidator incremental(qh, strict);
    EXPECT_FALSE(incremental.check().ok());
    EXPECT_FALSE(validate(qh, strict).ok());
}
