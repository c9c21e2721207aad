// Two runs compared (run_diff.hpp): a run against itself, the same points shuffled, renumbered
// faces, another tolerance, a point moved out, another program's sparser stream, and the map of
// points by position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/run_diff.hpp"

using namespace hullscope;

namespace {

EventLog build(std::span<const Vec3> points, double tolerance = 0) {
    HullOptions options;
    options.tolerance = tolerance;
    EventLog log;
    QuickHull3D().build(points, options, &log);
    return log;
}

// The step the first event of type T leads to (0: none).
template <class T> std::size_t first_step_of(const EventLog& log) {
    const auto events = log.events();
    for (std::size_t i = 0; i < events.size(); ++i)
        if (std::holds_alternative<T>(events[i])) return i + 1;
    return 0;
}

// The same events with every face id moved by `shift`: what another program's numbering looks
// like. Spans are rebuilt in local vectors; the log copies them.
EventLog renumber_faces(const EventLog& in, int shift) {
    EventLog out;
    const auto moved = [shift](std::span<const int> ids) {
        std::vector<int> v(ids.begin(), ids.end());
        for (int& f : v)
            if (f >= 0) f += shift;
        return v;
    };
    const auto one = [shift](int f) { return f >= 0 ? f + shift : f; };
    // Every face id an event carries, in the fields that carry them.
    for (const Event& event : in.events()) {
        std::visit(
            [&](auto e) {
                std::vector<int> faces, also;
                std::vector<HorizonEdge> edges;
                using E = decltype(e);
                if constexpr (requires { requires std::is_same_v<decltype(E::faces), std::span<const int>>; })
                    faces = moved(e.faces), e.faces = faces;
                if constexpr (requires { e.face; }) e.face = one(e.face);
                if constexpr (requires { e.into; }) e.into = one(e.into);
                if constexpr (requires { e.absorbed; }) e.absorbed = one(e.absorbed);
                if constexpr (requires { e.also_absorbed; }) also = moved(e.also_absorbed), e.also_absorbed = also;
                if constexpr (requires { e.neighbor; }) e.neighbor = one(e.neighbor);
                if constexpr (requires { requires std::is_same_v<decltype(E::edges), std::span<const HorizonEdge>>; }) {
                    edges.assign(e.edges.begin(), e.edges.end());
                    for (HorizonEdge& h : edges) h.inside = one(h.inside), h.outside = one(h.outside);
                    e.edges = edges;
                }
                out.on_event(e);
            },
            event);
    }
    return out;
}

TEST(RunDiff, ARunAgreesWithItself) {
    const auto points = gen::uniform_ball(3000, 5);
    const EventLog a = build(points), b = build(points);
    DiffOptions options;
    options.align = true;
    const RunDiff d = diff_runs({points, &a}, {points, &b}, options);
    EXPECT_TRUE(d.agree());
    EXPECT_FALSE(d.divergence.has_value());
    EXPECT_EQ(d.compared, a.size());
    ASSERT_EQ(d.b_step_at.size(), a.size() + 1);
    for (std::size_t k = 0; k < d.b_step_at.size(); ++k) ASSERT_EQ(d.b_step_at[k], k);
    EXPECT_EQ(d.vertices_a, d.vertices_b);
    EXPECT_GT(d.vertices_a, 50u);
}

// Another program's face ids: the faces are matched by their polygons, so nothing differs; and
// when one event is changed after the renumbering, the comparison finds that one.
TEST(RunDiff, FacesAreMatchedByPolygonNotById) {
    const auto points = gen::uniform_cube(2000, 9);
    const EventLog a = build(points);
    const EventLog b = renumber_faces(a, 1000);
    const RunDiff d = diff_runs({points, &a}, {points, &b});
    EXPECT_TRUE(d.agree()) << (d.divergence ? d.divergence->detail : "");
    EXPECT_EQ(d.compared, a.size());

    // The same renumbering, but the 5th extreme point names the wrong face.
    EventLog wrong;
    int seen = 0;
    std::size_t wrong_step = 0;
    for (const Event& event : b.events()) {
        if (const auto* ep = std::get_if<ExtremePointEvent>(&event); ep && ++seen == 5) {
            ExtremePointEvent e = *ep;
            e.face += 1;
            wrong.on_event(e);
            wrong_step = wrong.size();
        } else {
            wrong.on_event(event);
        }
    }
    const RunDiff w = diff_runs({points, &a}, {points, &wrong});
    ASSERT_TRUE(w.divergence.has_value());
    EXPECT_EQ(w.divergence->what, "extreme_point");
    // The same point, another face: only the faces are marked, each in its own run's ids.
    const auto& ep_a = std::get<ExtremePointEvent>(a.events()[wrong_step - 1]);
    const auto& ep_b = std::get<ExtremePointEvent>(wrong.events()[wrong_step - 1]);
    EXPECT_TRUE(w.divergence->points_a.empty());
    EXPECT_TRUE(w.divergence->points_b.empty());
    EXPECT_EQ(w.divergence->faces_a, std::vector<int>{ep_a.face});
    EXPECT_EQ(w.divergence->faces_b, std::vector<int>{ep_b.face});
    EXPECT_GE(ep_b.face, 1000);
    EXPECT_EQ(w.divergence->step_a, wrong_step);
    EXPECT_EQ(w.divergence->step_b, wrong_step);
    EXPECT_TRUE(w.same_hull());
}

// Points in another order: a generic input makes the same decisions (they depend on positions,
// not ids), so the runs agree through the permutation; a lattice, whose farthest pair is a tie,
// parts at the simplex search and still ends with the same hull.
TEST(RunDiff, ShuffledPointsAreComparedThroughThePermutation) {
    const auto shuffled = [](const std::vector<Vec3>& points, std::vector<int>& order) {
        order.resize(points.size());
        std::iota(order.begin(), order.end(), 0);
        gen::Rng rng(7);
        for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
        std::vector<Vec3> out;
        for (int i : order) out.push_back(points[static_cast<std::size_t>(i)]);
        return out;
    };
    {
        const auto points = gen::uniform_ball(2000, 3);
        std::vector<int> order;
        const auto other = shuffled(points, order);
        const EventLog a = build(points), b = build(other);
        DiffOptions options;
        options.b_to_a = order;
        const RunDiff d = diff_runs({points, &a}, {other, &b}, options);
        EXPECT_TRUE(d.agree()) << (d.divergence ? d.divergence->detail : "");
        // Without the permutation the ids mean other points: they part at once.
        const RunDiff blind = diff_runs({points, &a}, {other, &b});
        ASSERT_TRUE(blind.divergence.has_value());
        EXPECT_LE(blind.divergence->step_a, 3u);
    }
    {
        const auto points = gen::lattice(8);
        std::vector<int> order;
        const auto other = shuffled(points, order);
        const EventLog a = build(points), b = build(other);
        DiffOptions options;
        options.b_to_a = order;
        const RunDiff d = diff_runs({points, &a}, {other, &b}, options);
        ASSERT_TRUE(d.divergence.has_value());
        EXPECT_EQ(d.divergence->what, "simplex_search");
        EXPECT_EQ(d.divergence->step_a, first_step_of<SimplexSearchEvent>(a));
        EXPECT_TRUE(d.same_hull());
        EXPECT_EQ(d.vertices_a, 8u);
        EXPECT_FALSE(d.agree());
    }
}

// A thin shell with a tolerance that makes its faces coplanar: the runs part at the larger
// tolerance's first merge, a merge on one side only.
TEST(RunDiff, AnotherToleranceDivergesAtItsFirstMerge) {
    std::vector<Vec3> points;
    gen::Rng rng(11);
    for (const Vec3& p : gen::on_sphere(400, 4)) points.push_back(p * (1 + 1e-7 * rng.uniform11()));
    const EventLog a = build(points), b = build(points, 1e-4);
    ASSERT_EQ(first_step_of<MergeEvent>(a), 0u) << "the derived tolerance merges nothing here";
    const std::size_t merge_step = first_step_of<MergeEvent>(b);
    ASSERT_GT(merge_step, 0u);
    DiffOptions options;
    options.align = true;
    const RunDiff d = diff_runs({points, &a}, {points, &b}, options);
    ASSERT_TRUE(d.divergence.has_value());
    EXPECT_EQ(d.divergence->what, "event");
    EXPECT_EQ(d.divergence->type_b, "merge");
    const auto& merge = std::get<MergeEvent>(b.events()[merge_step - 1]);
    EXPECT_NE(std::find(d.divergence->faces_b.begin(), d.divergence->faces_b.end(), merge.face), d.divergence->faces_b.end());
    EXPECT_NE(std::find(d.divergence->faces_b.begin(), d.divergence->faces_b.end(), merge.absorbed),
              d.divergence->faces_b.end());
    // Stepped together: in step up to the divergence, then one step at a time.
    ASSERT_EQ(d.b_step_at.size(), a.size() + 1);
    for (std::size_t k = 0; k < merge_step; ++k) ASSERT_EQ(d.b_step_at[k], k);
    for (std::size_t k = merge_step; k < d.b_step_at.size(); ++k) ASSERT_EQ(d.b_step_at[k], std::min(k, b.size()));
    EXPECT_EQ(d.divergence->step_b, merge_step);
    EXPECT_NE(d.divergence->detail.find("a merge on one side only"), std::string::npos) << d.divergence->detail;
    EXPECT_EQ(d.compared, merge_step - 1);
}

// One point pushed out of the ball: B's hull has it as a vertex, outside A's hull by about
// what it was pushed, and A's vertices it hides are inside B's.
TEST(RunDiff, TheFinalHullsDifferByTheMovedPoint) {
    auto points = gen::uniform_ball(1500, 21);
    auto moved = points;
    moved[100] = Vec3{3, 0, 0};
    const EventLog a = build(points), b = build(moved);
    DiffOptions options;
    options.b_to_a.assign(points.size(), 0);
    std::iota(options.b_to_a.begin(), options.b_to_a.end(), 0);
    options.b_to_a[100] = -1;  // not A's point 100 any more
    const RunDiff d = diff_runs({points, &a}, {moved, &b}, options);
    ASSERT_TRUE(d.divergence.has_value());
    EXPECT_FALSE(d.same_hull());
    EXPECT_EQ(d.unmapped_points, 1u);
    ASSERT_EQ(d.only_in_b.size(), 1u);
    EXPECT_EQ(d.only_in_b[0].point, 100);
    EXPECT_EQ(d.only_in_b[0].point_a, -1);
    EXPECT_GE(d.only_in_b[0].distance, 2.0) << "A's hull reaches no farther than x = 1";
    EXPECT_LT(d.only_in_b[0].distance, 2.1);
    EXPECT_FALSE(d.only_in_b[0].within_tolerance);
    ASSERT_FALSE(d.only_in_a.empty());
    for (const HullVertexDifference& v : d.only_in_a) EXPECT_LT(v.distance, 0) << "A's vertex " << v.point;
}

// The distance to the other hull is Euclidean: a point off a cube's corner is sqrt(3) from it
// along the diagonal (its planes say 1), one off a face's middle 1, one inside minus the
// distance to the nearest face.
TEST(RunDiff, DistancesToTheOtherHullAreEuclidean) {
    std::vector<Vec3> cube;
    for (int i = 0; i < 8; ++i) cube.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
    const EventLog a = build(cube);
    const auto with = [&](Vec3 extra) {
        std::vector<Vec3> points = cube;
        points.push_back(extra);
        return points;
    };
    struct Case {
        Vec3 extra;
        double distance;
    };
    for (const Case& c : {Case{{2, 2, 2}, std::sqrt(3.0)}, Case{{0, 0, 3}, 2.0}, Case{{2, 0.5, 0}, 1.0}}) {
        const auto points = with(c.extra);
        const EventLog b = build(points);
        DiffOptions options;
        options.b_to_a = {0, 1, 2, 3, 4, 5, 6, 7, -1};
        const RunDiff d = diff_runs({cube, &a}, {points, &b}, options);
        ASSERT_EQ(d.only_in_b.size(), 1u);
        EXPECT_NEAR(d.only_in_b[0].distance, c.distance, 1e-12);
        // A's corners the new point hides are inside B's hull.
        for (const auto& v : d.only_in_a) EXPECT_LE(v.distance, 0);
    }
    // The other way: B is the cube, A has the point; A's point is the one outside.
    const auto points = with({2, 2, 2});
    const EventLog big = build(points);
    DiffOptions options;
    options.b_to_a = {0, 1, 2, 3, 4, 5, 6, 7};
    const RunDiff d = diff_runs({points, &big}, {cube, &a}, options);
    ASSERT_EQ(d.only_in_a.size(), 1u);
    EXPECT_EQ(d.only_in_a[0].point, 8);
    EXPECT_NEAR(d.only_in_a[0].distance, std::sqrt(3.0), 1e-12);
    ASSERT_EQ(d.only_in_b.size(), 1u);  // the corner (1, 1, 1), which the point hides
    EXPECT_EQ(d.only_in_b[0].point, 7);
    EXPECT_LT(d.only_in_b[0].distance, 0);
}

// B scaled and moved: its planes are brought back into A's frame, so the hull is the same; a
// wrong frame makes every vertex differ, far outside.
TEST(RunDiff, AScaledRunIsMeasuredInAsFrame) {
    const auto points = gen::uniform_ball(1500, 8);
    std::vector<Vec3> other;
    const Vec3 offset{1e3, 1e3, 1e3};
    for (const Vec3& p : points) other.push_back(p * 1000.0 + offset);
    const EventLog a = build(points), b = build(other);
    DiffOptions options;
    options.scale = 1000;
    options.offset = offset;
    const RunDiff d = diff_runs({points, &a}, {other, &b}, options);
    EXPECT_TRUE(d.same_hull());
    EXPECT_FALSE(d.divergence.has_value()) << d.divergence->detail;

    DiffOptions wrong = options;
    wrong.b_to_a.assign(points.size(), -1);  // no point of B known in A: positions compared
    const RunDiff w = diff_runs({points, &a}, {other, &b}, wrong);
    // Moved back, B's vertices are A's but for rounding: most not bit for bit the same positions,
    // each within tolerance of A's planes (and A's of B's planes, brought back).
    EXPECT_FALSE(w.only_in_b.empty());
    for (const auto& v : w.only_in_b) EXPECT_TRUE(v.within_tolerance) << v.point << " " << v.distance;
    for (const auto& v : w.only_in_a) EXPECT_TRUE(v.within_tolerance) << v.point << " " << v.distance;
    wrong.scale = 1;
    wrong.offset = {};
    const RunDiff far = diff_runs({points, &a}, {other, &b}, wrong);
    EXPECT_EQ(far.only_in_b.size(), far.vertices_b);
    for (const auto& v : far.only_in_b) EXPECT_GT(v.distance, 100);
}

// Another program that says less (no decisions, no points_moved): of two programs, only the
// types both use are compared; of one program, a type one run lacks is a difference.
TEST(RunDiff, TypesOneProgramDoesNotSpeakAreLeftOut) {
    const auto points = gen::gaussian(1000, 2);
    const EventLog a = build(points);
    EventLog sparse;
    for (const Event& e : a.events())
        if (event_info(e).layer != Layer::Decision && !std::holds_alternative<PointsMovedEvent>(e)) sparse.on_event(e);
    DiffOptions two_programs;
    two_programs.same_program = false;
    two_programs.align = true;
    const RunDiff d = diff_runs({points, &a}, {points, &sparse}, two_programs);
    EXPECT_TRUE(d.agree()) << (d.divergence ? d.divergence->detail : "");
    EXPECT_EQ(d.compared, sparse.size());
    // A's events that B lacks stand with B's last paired step: B never runs ahead of A.
    ASSERT_EQ(d.b_step_at.size(), a.size() + 1);
    EXPECT_EQ(d.b_step_at.back(), sparse.size());
    for (std::size_t k = 1; k < d.b_step_at.size(); ++k) {
        ASSERT_GE(d.b_step_at[k], d.b_step_at[k - 1]);
        ASSERT_LE(d.b_step_at[k], k);
    }
    EXPECT_TRUE(d.only_types_b.empty());
    EXPECT_NE(std::find(d.only_types_a.begin(), d.only_types_a.end(), "extreme_point"), d.only_types_a.end());
    EXPECT_NE(std::find(d.only_types_a.begin(), d.only_types_a.end(), "points_moved"), d.only_types_a.end());
    EXPECT_TRUE(d.same_hull()) << "the vertices come from the live polygons, not from points_moved";

    const RunDiff one = diff_runs({points, &a}, {points, &sparse});
    ASSERT_TRUE(one.divergence.has_value());
    EXPECT_EQ(one.divergence->what, "event");
}

TEST(RunDiff, PointsAreMappedByPosition) {
    const std::vector<Vec3> a = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<Vec3> b = {{0, 0, 1}, {1, 0, 0}, {2, 2, 2}, {0, 0, 0}, {1, 0, 0}};
    const std::vector<int> map = map_points_by_position(a, b);
    EXPECT_EQ(map, (std::vector<int>{4, 1, -1, 0, 2}));  // duplicates paired in id order
}

}  // namespace
