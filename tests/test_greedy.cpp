// Greedy hulls (HullOptions::max_vertices): a valid hull of at most K vertices, its reported
// error checked against a brute-force distance, monotone in K, the full hull once K reaches it,
// the points left outside in the stream, and limits below 4 refused.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hullscope/event_json.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/stream_check.hpp"

#include "hull_checks.hpp"

using namespace hullscope;

namespace {

Hull greedy(std::span<const Vec3> points, int k, HullListener* listener = nullptr) {
    HullOptions options;
    options.max_vertices = k;
    return QuickHull3D().build(points, options, listener);
}

// The Euclidean distance from p to a face's polygon, written apart from the builder's.
double polygon_distance(const Hull& hull, const HullFace& face, Vec3 p) {
    const std::size_t m = face.vertices.size();
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (std::size_t i = 0; i < m; ++i) {
        const Vec3 a = hull.positions[static_cast<std::size_t>(face.vertices[i])];
        const Vec3 b = hull.positions[static_cast<std::size_t>(face.vertices[(i + 1) % m])];
        inside = inside && dot(cross(b - a, p - a), face.plane.normal) >= 0;
        const Vec3 ab = b - a;
        const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
        nearest = std::min(nearest, length(p - (a + ab * t)));
    }
    return inside ? std::fabs(face.plane.distance(p)) : nearest;
}

// 0 for a point inside or on the hull; else the least distance to a face it lies above.
double distance_to_hull(const Hull& hull, Vec3 p) {
    double nearest = std::numeric_limits<double>::infinity();
    bool outside = false;
    for (const HullFace& f : hull.faces)
        if (f.plane.distance(p) > 0) outside = true, nearest = std::min(nearest, polygon_distance(hull, f, p));
    return outside ? nearest : 0;
}

struct Error {
    double distance = 0;
    int point = -1;
    int outside = 0;  // more than the tolerance above some face
};

Error brute_force_error(const Hull& hull, std::span<const Vec3> points) {
    Error e;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (test::distance_above(hull, points[i]) > hull.tolerance) ++e.outside;
        const double d = distance_to_hull(hull, points[i]);
        if (d > e.distance) e.distance = d, e.point = static_cast<int>(i);
    }
    return e;
}

}  // namespace

TEST(Greedy, TheErrorIsTheFarthestPointsDistanceToTheHull) {
    for (const auto& points : {gen::uniform_ball(3000, 7), gen::gaussian(3000, 2), gen::uniform_cube(3000, 5)}) {
        for (int k : {4, 6, 12, 40}) {
            const Hull h = greedy(points, k);
            ASSERT_EQ(h.status, HullStatus::Ok) << h.message;
            ASSERT_EQ(h.stop, HullStop::VertexLimit) << "K = " << k;
            EXPECT_EQ(h.vertices.size(), static_cast<std::size_t>(k));
            const Error e = brute_force_error(h, points);
            EXPECT_NEAR(h.max_error, e.distance, 1e-12) << "K = " << k;
            EXPECT_EQ(h.max_error_point, e.point) << "K = " << k;
            EXPECT_EQ(h.outside_points, e.outside) << "K = " << k;
            // No input point lies beyond the hull by more than the error.
            for (const Vec3& p : points) ASSERT_LE(test::distance_above(h, p), h.max_error + 1e-12);
        }
    }
}

TEST(Greedy, EveryGreedyHullIsAValidHullOfItsVertices) {
    for (const auto& points : {gen::uniform_ball(4000, 3), gen::on_sphere(2000, 4), gen::lattice(9)}) {
        for (int k : {4, 5, 9, 17, 33, 64}) {
            const Hull h = greedy(points, k);
            ASSERT_EQ(h.status, HullStatus::Ok) << h.message;
            EXPECT_LE(h.vertices.size(), static_cast<std::size_t>(k));
            // Its vertices as the input: numbered 0, 1, ... (faces index Hull::vertices).
            Hull own = h;
            for (std::size_t i = 0; i < own.vertices.size(); ++i) own.vertices[i] = static_cast<int>(i);
            const std::vector<std::string> problems = test::check_hull(own, own.positions);
            EXPECT_TRUE(problems.empty()) << "K = " << k << ":\n" << test::join_lines(problems);
        }
    }
}

TEST(Greedy, TheErrorNeverGrowsWithK) {
    const auto points = gen::uniform_ball(5000, 11);
    double previous = std::numeric_limits<double>::infinity();
    for (int k = 4; k <= 120; ++k) {
        const Hull h = greedy(points, k);
        ASSERT_EQ(h.status, HullStatus::Ok) << h.message;
        EXPECT_LE(h.max_error, previous + 1e-12) << "K = " << k;
        previous = h.max_error;
    }
}

TEST(Greedy, ALimitAtTheFullHullsSizeGivesTheFullHull) {
    for (const auto& points : {gen::uniform_ball(3000, 1), gen::on_sphere(300, 2)}) {
        const Hull full = QuickHull3D().build(points);
        ASSERT_EQ(full.status, HullStatus::Ok);
        const int v = static_cast<int>(full.vertices.size());
        for (int k : {v, v + 1, 10 * v}) {
            const Hull h = greedy(points, k);
            EXPECT_EQ(h.stop, HullStop::Complete) << "K = " << k;
            EXPECT_EQ(h.vertices, full.vertices) << "K = " << k;
            EXPECT_EQ(h.outside_points, 0);
            EXPECT_EQ(h.max_error, 0);
            EXPECT_EQ(h.max_error_point, -1);
        }
        // One short of it leaves a point outside.
        const Hull one_short = greedy(points, v - 1);
        EXPECT_EQ(one_short.stop, HullStop::VertexLimit);
        EXPECT_GT(one_short.outside_points, 0);
        EXPECT_GT(one_short.max_error, 0);
    }
}

TEST(Greedy, EachStepTakesTheFarthestPointOverTheWholeHull) {
    // The extreme point of every iteration is at least as far above its face as any point
    // still outside is above the face it is assigned to.
    const auto points = gen::uniform_ball(2000, 5);
    EventLog log;
    greedy(points, 30, &log);
    HullState state(points.size());
    for (const Event& e : log.events()) {
        if (const auto* x = std::get_if<ExtremePointEvent>(&e)) {
            for (std::size_t p = 0; p < points.size(); ++p) {
                if (state.status(static_cast<int>(p)) != PointStatus::Assigned) continue;
                const double d = state.plane(state.assigned_face(static_cast<int>(p))).distance(points[p]);
                ASSERT_LE(d, x->distance) << "point " << p << " was farther than the extreme point " << x->point;
            }
        }
        state.apply(e);
    }
}

TEST(Greedy, ThePointsLeftOutsideAreToldAndTheStreamChecks) {
    const auto points = gen::uniform_ball(2000, 9);
    EventLog log;
    const Hull h = greedy(points, 20, &log);
    HullState state(points.size());
    for (const Event& e : log.events()) state.apply(e);
    int left = 0;
    for (std::size_t p = 0; p < points.size(); ++p) {
        const PointStatus s = state.status(static_cast<int>(p));
        EXPECT_NE(s, PointStatus::Assigned) << "point " << p << " is still assigned at the end";
        if (s == PointStatus::Outside) {
            ++left;
            EXPECT_TRUE(state.face_live(state.assigned_face(static_cast<int>(p))));
        }
    }
    EXPECT_EQ(left, h.outside_points);
    const StreamCheckReport report = check_stream(points, log);
    EXPECT_TRUE(report.ok()) << report.finding->detail;
    EXPECT_TRUE(report.finished);

    // The same run twice gives the same events.
    EventLog again;
    greedy(points, 20, &again);
    ASSERT_EQ(again.size(), log.size());
    for (std::size_t i = 0; i < log.size(); ++i)
        ASSERT_EQ(event_to_json(again.events()[i]).dump(), event_to_json(log.events()[i]).dump()) << "event " << i;
}

TEST(Greedy, ALimitBelowFourIsRefused) {
    const auto points = gen::uniform_ball(100, 1);
    for (int k : {1, 2, 3, -5}) {
        const Hull h = greedy(points, k);
        EXPECT_EQ(h.status, HullStatus::Invalid) << "K = " << k;
        EXPECT_NE(h.message.find("at least 4"), std::string::npos) << h.message;
    }
}

TEST(Greedy, AFlatInputGetsItsWholePolygon) {
    const auto points = gen::uniform_disc(500, 1);
    HullOptions options;
    options.max_vertices = 4;
    options.input_dimension = 2;
    const Hull h = QuickHull3D().build(points, options);
    const Hull full = QuickHull3D().build(points, {0, 2});
    EXPECT_EQ(h.status, HullStatus::Ok);
    EXPECT_EQ(h.vertices, full.vertices);
    EXPECT_EQ(h.stop, HullStop::Complete);
}
