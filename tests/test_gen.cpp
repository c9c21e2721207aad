// The generators added for `hullscope gen`: counts, where the points lie, determinism, and that
// the seed matters. (The older generators are covered, and pinned, in test_shapes.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "hullscope/catalogue.hpp"
#include "hullscope/events.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"

namespace hullscope {
namespace {

using Generator = std::function<std::vector<Vec3>(std::size_t, std::uint64_t)>;

struct Named {
    const char* name;
    Generator make;
};

std::vector<Named> seeded_generators() {
    return {
        {"uniform_disc", gen::uniform_disc},
        {"uniform_square", gen::uniform_square},
        {"on_circle", gen::on_circle},
        {"on_segment", gen::on_segment},
        {"clusters", [](std::size_t n, std::uint64_t s) { return gen::clusters(n, s); }},
        {"clusters_wide", [](std::size_t n, std::uint64_t s) { return gen::clusters(n, s, 0.1, 5); }},
        {"spherical_shell", [](std::size_t n, std::uint64_t s) { return gen::spherical_shell(n, s); }},
        {"far_ball", [](std::size_t n, std::uint64_t s) { return gen::far_ball(n, s); }},
    };
}

std::tuple<double, double, double> key(const Vec3& p) { return {p.x, p.y, p.z}; }

TEST(Gen, CountsAndDeterminism) {
    for (const Named& g : seeded_generators()) {
        SCOPED_TRACE(g.name);
        for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}})
            EXPECT_EQ(g.make(n, 3).size(), n);
        const auto a = g.make(500, 3);
        EXPECT_EQ(a, g.make(500, 3)) << "the same seed gave different points";
        EXPECT_NE(a, g.make(500, 4)) << "another seed gave the same points";
        // Every point finite.
        for (const Vec3& p : a) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        // Not all the same point (clusters repeat points, but have many centres).
        std::set<std::tuple<double, double, double>> distinct;
        for (const Vec3& p : a) distinct.insert(key(p));
        EXPECT_GE(distinct.size(), 5u);
    }
}

TEST(Gen, DiscIsFlatAndInside) {
    const auto pts = gen::uniform_disc(5000, 1);
    double max_r2 = 0;
    for (const Vec3& p : pts) {
        EXPECT_EQ(p.z, 0.0);
        EXPECT_LE(p.x * p.x + p.y * p.y, 1.0);
        max_r2 = std::max(max_r2, p.x * p.x + p.y * p.y);
    }
    EXPECT_GT(max_r2, 0.99) << "the disc is not filled to its rim";
    // Uniform in area: about a quarter inside radius 1/2.
    const auto inner = std::count_if(pts.begin(), pts.end(),
                                     [](const Vec3& p) { return p.x * p.x + p.y * p.y < 0.25; });
    EXPECT_NEAR(double(inner) / double(pts.size()), 0.25, 0.03);
}

TEST(Gen, SquareIsFlatAndInside) {
    const auto pts = gen::uniform_square(5000, 2);
    bool outside_disc = false;
    for (const Vec3& p : pts) {
        EXPECT_EQ(p.z, 0.0);
        EXPECT_TRUE(p.x >= -1 && p.x < 1 && p.y >= -1 && p.y < 1);
        outside_disc |= p.x * p.x + p.y * p.y > 1.0;
    }
    EXPECT_TRUE(outside_disc) << "points only in the disc: not the whole square";
}

TEST(Gen, CircleIsOnTheCircle) {
    const auto pts = gen::on_circle(5000, 3);
    int upper = 0, right = 0;
    for (const Vec3& p : pts) {
        EXPECT_EQ(p.z, 0.0);
        EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 4 * DBL_EPSILON);
        upper += p.y > 0;
        right += p.x > 0;
    }
    EXPECT_NEAR(upper / 5000.0, 0.5, 0.03);
    EXPECT_NEAR(right / 5000.0, 0.5, 0.03);
}

TEST(Gen, SegmentIsExactlyCollinear) {
    const auto pts = gen::on_segment(2000, 4);
    double lo = 1, hi = -1;
    for (const Vec3& p : pts) {
        EXPECT_TRUE(p.x >= -1 && p.x < 1);
        // On the line t (1, 1/2, -1/4), exactly: the factors are powers of two.
        EXPECT_EQ(p.y, 0.5 * p.x);
        EXPECT_EQ(p.z, -0.25 * p.x);
        lo = std::min(lo, p.x);
        hi = std::max(hi, p.x);
    }
    EXPECT_LT(lo, -0.99);
    EXPECT_GT(hi, 0.99);
}

TEST(Gen, ShellIsWithinItsWidth) {
    for (double width : {0.0, 1e-3, 0.5}) {
        SCOPED_TRACE(width);
        const auto pts = gen::spherical_shell(5000, 5, width);
        double lo = 2, hi = 0;
        for (const Vec3& p : pts) {
            const double r = length(p);
            EXPECT_LE(std::abs(r - 1.0), width / 2 + 4 * DBL_EPSILON);
            lo = std::min(lo, r);
            hi = std::max(hi, r);
        }
        // The noise fills the width (a shell of width 0 is the sphere).
        EXPECT_GE(hi - lo, 0.9 * width);
        // Directions cover the sphere: every octant is used.
        std::set<int> octants;
        for (const Vec3& p : pts) octants.insert((p.x > 0) + 2 * (p.y > 0) + 4 * (p.z > 0));
        EXPECT_EQ(octants.size(), 8u);
    }
    // The width is used: a wider shell gives other points from the same seed.
    EXPECT_NE(gen::spherical_shell(10, 5, 1e-3), gen::spherical_shell(10, 5, 1e-2));
}

TEST(Gen, FarIsAUnitBallAroundTheOffset) {
    for (double offset : {1e6, -3e9, 0.0}) {
        SCOPED_TRACE(offset);
        const Vec3 c{offset, offset, offset};
        const auto pts = gen::far_ball(3000, 6, offset);
        double max_d = 0;
        for (const Vec3& p : pts) {
            const double d = length(p - c);
            // Rounding to the coordinates' precision may move a point by half an ulp of offset.
            EXPECT_LE(d, 1.0 + 2 * std::abs(offset) * DBL_EPSILON);
            max_d = std::max(max_d, d);
        }
        EXPECT_GT(max_d, 0.95) << "the ball is not filled";
    }
}

TEST(Gen, ClustersRepeatTheirCentres) {
    const std::size_t n = 1000, centres = 32;
    const double spread = 1e-13;
    const auto pts = gen::clusters(n, 7, spread, centres);
    ASSERT_EQ(pts.size(), n);
    // Count the exact values: the centres (present several times each) and the near-duplicates
    // (present once each, usually).
    std::map<std::tuple<double, double, double>, int> count;
    for (const Vec3& p : pts) ++count[key(p)];
    std::vector<Vec3> repeated;
    for (const auto& [k, c] : count)
        if (c >= 2) repeated.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k)});
    EXPECT_EQ(repeated.size(), centres) << "every centre, and nothing else, is repeated exactly";
    int near = 0;
    for (const Vec3& p : pts) {
        // Every point is a centre or within spread (relative to the centre's size) of one.
        double best = 1e300;
        const Vec3* nearest = nullptr;
        for (const Vec3& c : repeated) {
            const double d = std::max({std::abs(p.x - c.x), std::abs(p.y - c.y), std::abs(p.z - c.z)});
            if (d < best) best = d, nearest = &c;
        }
        ASSERT_NE(nearest, nullptr);
        const Vec3& c = *nearest;
        const double m = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
        EXPECT_LE(best, spread * m + m * DBL_EPSILON);
        if (best > 0) ++near;
        EXPECT_TRUE(std::abs(c.x) <= 1 && std::abs(c.y) <= 1 && std::abs(c.z) <= 1);
    }
    // (n - centres) / 2 near-duplicates; a few may round back onto their centre.
    EXPECT_GT(near, 400);
    EXPECT_LE(near, 484);
    // Shuffled: the first `centres` points are not the centres in the order they were drawn
    // (about half of all points are exact centres, so about half of the first 32).
    std::set<std::tuple<double, double, double>> centre_set;
    for (const Vec3& c : repeated) centre_set.insert(key(c));
    const auto leading = std::count_if(pts.begin(), pts.begin() + centres,
                                       [&](const Vec3& p) { return centre_set.count(key(p)) > 0; });
    EXPECT_LT(leading, 28);
    // The spread is used.
    EXPECT_NE(gen::clusters(n, 7, spread, centres), gen::clusters(n, 7, 2 * spread, centres));
    // Fewer points than centres: every point a distinct centre.
    const auto few = gen::clusters(10, 7, spread, centres);
    std::set<std::tuple<double, double, double>> distinct;
    for (const Vec3& p : few) distinct.insert(key(p));
    EXPECT_EQ(distinct.size(), 10u);
    // A spread of 0 gives exact copies only.
    const auto exact = gen::clusters(200, 8, 0.0, 4);
    std::set<std::tuple<double, double, double>> values;
    for (const Vec3& p : exact) values.insert(key(p));
    EXPECT_EQ(values.size(), 4u);
}

// What a build narrated: inverted faces found, merges by reason.
struct Narrated {
    int inverted = 0, coplanar = 0, iterations = 0;
    bool valid = false;
};
Narrated narrated(const std::vector<Vec3>& points, int input_dimension = 3) {
    QuickHull3D builder;
    EventLog log;
    HullOptions options;
    options.input_dimension = input_dimension;
    const Hull hull = builder.build(points, options, &log);
    Narrated n;
    for (const Event& e : log.events()) {
        n.inverted += std::holds_alternative<InvertedFaceEvent>(e);
        if (const auto* m = std::get_if<MergeEvent>(&e)) n.coplanar += m->reason == MergeReason::Coplanar;
    }
    n.iterations = hull.iterations;
    n.valid = hull.status == HullStatus::Ok && validate(hull, points).ok();
    return n;
}

// The `inverted` kind: every seed's run repairs an inverted face and merges coplanar faces,
// and its hull is valid; the same arguments give the same points, another seed others.
TEST(Gen, InvertedRepairRepairsAndMerges) {
    for (std::size_t n : {std::size_t{20}, std::size_t{32}, std::size_t{300}}) {
        for (std::uint64_t seed = 1; seed <= (n == 300 ? 5u : 25u); ++seed) {
            SCOPED_TRACE("n " + std::to_string(n) + " seed " + std::to_string(seed));
            int attempts = -1;
            const auto points = gen::inverted_repair(n, seed, &attempts);
            ASSERT_EQ(points.size(), n);
            EXPECT_GT(attempts, 0) << "no candidate of " << gen::kInvertedRepairAttempts << " did";
            const Narrated run = narrated(points);
            EXPECT_GE(run.inverted, 1);
            EXPECT_GE(run.coplanar, 1);
            EXPECT_TRUE(run.valid);
            EXPECT_TRUE(check_build(points, {}).ok()) << "an iteration broken: hull --check would fail";
        }
    }
    EXPECT_EQ(gen::inverted_repair(32, 7), gen::inverted_repair(32, 7));
    EXPECT_NE(gen::inverted_repair(32, 7), gen::inverted_repair(32, 8));
    const gen::Kind* kind = gen::find_kind("inverted");
    ASSERT_NE(kind, nullptr);
    EXPECT_EQ(kind->dimension, 3);
    EXPECT_EQ(kind->default_n, 32u);
    gen::Params params;
    params.n = 40, params.seed = 3;
    EXPECT_EQ(kind->make(params), gen::inverted_repair(40, 3));
}

// The lecture inputs: small, valid, titled; the 3-D one shows the simplex, several iterations,
// a coplanar merge and an inverted-face repair; the 2-D one an iteration a hull vertex.
TEST(Gen, LectureInputs) {
    ASSERT_EQ(gen::lecture_names().size(), 2u);
    for (std::string_view name : gen::lecture_names()) {
        SCOPED_TRACE(std::string(name));
        const auto lecture = gen::lecture_input(name);
        ASSERT_TRUE(lecture);
        EXPECT_EQ(lecture->name, name);
        EXPECT_FALSE(lecture->title.empty());
        const Narrated run = narrated(lecture->points, lecture->dimension);
        EXPECT_TRUE(run.valid);
        if (name == "2d") {
            EXPECT_EQ(lecture->dimension, 2);
            EXPECT_GE(lecture->points.size(), 10u);
            EXPECT_LE(lecture->points.size(), 16u);
            for (const Vec3& p : lecture->points) EXPECT_EQ(p.z, 0);
            QuickHull3D builder;
            HullOptions options;
            options.input_dimension = 2;
            const Hull hull = builder.build(lecture->points, options);
            EXPECT_EQ(hull.vertices.size(), 8u);
            EXPECT_EQ(hull.iterations, 5) << "the triangle, then one vertex an iteration";
            EXPECT_EQ(hull.dimension, 2);
        } else {
            EXPECT_EQ(lecture->dimension, 3);
            EXPECT_GE(lecture->points.size(), 20u);
            EXPECT_LE(lecture->points.size(), 40u);
            EXPECT_GE(run.iterations, 6);
            EXPECT_GE(run.inverted, 1);
            EXPECT_GE(run.coplanar, 1);
        }
    }
    EXPECT_FALSE(gen::lecture_input("4d"));
    EXPECT_FALSE(gen::lecture_input(""));
}

}  // namespace
}  // namespace hullscope
