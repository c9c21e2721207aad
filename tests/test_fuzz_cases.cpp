// Every point set the hull fuzzer found (tests/data/fuzz, described in its README) must now give
// a valid hull that contains all of its points, by both checkers, and keep every invariant
// after every iteration (what `hullscope hull --check` checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "hull_checks.hpp"
#include "hullscope/hull_properties.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/qhull_reference.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"

namespace fs = std::filesystem;

namespace hullscope {
namespace {

// Every iteration of a stepped build passes the incremental validator (as hull --check).
void expect_every_iteration_valid(std::span<const Vec3> points, const HullOptions& options = {}) {
    QuickHull3D stepped;
    ASSERT_EQ(stepped.start(points, options), HullStatus::Ok);
    IncrementalValidator validator(stepped);
    do {
        const ValidationReport now = validator.check();
        ASSERT_TRUE(now.ok()) << "iteration " << stepped.iteration() << ": " << now.issues[0].invariant << ": "
                              << now.issues[0].detail;
    } while (stepped.step());
}

// The finished hull passes validate() (twins, Euler, convex, every point inside), the
// independent check_hull and the properties `hullscope validate` checks.
void expect_valid_hull(const Hull& hull, std::span<const Vec3> points) {
    const ValidationReport report = validate(hull, points);
    for (const auto& issue : report.issues) ADD_FAILURE() << issue.invariant << ": " << issue.detail;
    const auto problems = test::check_hull(hull, points);
    EXPECT_TRUE(problems.empty()) << test::join_lines(problems);
    const PropertyReport properties = check_hull_properties(hull);
    for (const auto& finding : properties.findings) ADD_FAILURE() << finding.property << ": " << finding.detail;
}

TEST(FuzzCases, EveryReproducerGivesAValidHull) {
    const fs::path dir = fs::path(HULLSCOPE_TEST_DATA_DIR) / "fuzz";
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".txt") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 8u) << "the reproducers in " << dir;
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const PointSet set = read_points(file.string());
        HullOptions options;
        options.input_dimension = set.dimension;
        const Hull hull = QuickHull3D().build(set.points, options);
        ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
        const ValidationReport report = validate(hull, set.points);
        for (const auto& issue : report.issues) ADD_FAILURE() << issue.invariant << ": " << issue.detail;
        const auto problems = test::check_hull(hull, set.points);
        EXPECT_TRUE(problems.empty()) << test::join_lines(problems);
        if (hull.dimension < 3) continue;  // no mesh to check step by step (as --check)
        expect_every_iteration_valid(set.points, options);
    }
}

// tests/data/near_duplicate_square_corners.txt: a square at z = 0.75 whose corners 2 and 4 (and
// 0 and 6) are about 1e-15 apart, a point (5) on it and three below. At iteration 5 a merge left
// vertex 5 with two faces; removing it left face 17 the triangle 4, 2, 6, three corners on a
// line, and its refitted plane came out 82 degrees off, with points 3 and 8 0.3 and 0.13 above
// it: status ok, a concave hull. Now that triangle, flat, is absorbed by the merging face.
TEST(FuzzCases, NearDuplicateSquareCornersKeepTheHullConvex) {
    const PointSet set = read_points(std::string(HULLSCOPE_TEST_DATA_DIR) + "/near_duplicate_square_corners.txt");
    ASSERT_EQ(set.points.size(), 9u);
    expect_every_iteration_valid(set.points);
    const Hull hull = QuickHull3D().build(set.points);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    ASSERT_EQ(hull.dimension, 3);
    expect_valid_hull(hull, set.points);

    // Qhull's 7 vertices: point 5 lies on the square, and 2 and 4 are one corner.
    const QhullResult ref = qhull_hull(set.points);
    ASSERT_TRUE(ref.ok) << ref.message;
    std::vector<int> ours = hull.vertices;
    std::sort(ours.begin(), ours.end());
    EXPECT_EQ(ours, ref.vertices);
}

// tests/data/concave_merge_fold.txt: 12 points, a square at z = 0.75 whose corner points 0, 2
// and 4 lie within 4e-15 of each other (the tolerance is 1.4e-15). At iteration 5 the apex 4
// made three cone faces, each a sliver whose plane is rounding noise; face 20 (0, 2, 4) absorbed
// the sliver 15 (0, 6, 2), then, concave, the sliver 21 (2, 5, 4). Removing vertex 4 left the
// quad 5, 0, 6, 2, folded on itself (0 and 2 are near-duplicates), and its plane, refitted from
// the slivers' area vectors, was noise: its corners 0.33 off, status ok, a concave hull, point 4
// 0.33 outside. Now a concave merge whose union fits no plane is not made.
TEST(FuzzCases, ConcaveMergeOfSliversDoesNotFoldAFace) {
    const PointSet set = read_points(std::string(HULLSCOPE_TEST_DATA_DIR) + "/concave_merge_fold.txt");
    ASSERT_EQ(set.points.size(), 12u);
    expect_every_iteration_valid(set.points);
    const Hull hull = QuickHull3D().build(set.points);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    ASSERT_EQ(hull.dimension, 3);
    expect_valid_hull(hull, set.points);
    for (const HullFace& face : hull.faces)  // every face flat
        for (int v : face.vertices)
            EXPECT_LE(std::fabs(face.plane.distance(set.points[hull.vertices[v]])), 4 * hull.tolerance);

    // Against Qhull's 7 vertices (it keeps one of 0, 2, 4): each of its vertices lies on or
    // inside our hull, and each of ours on or inside its, within the validator's limit.
    const QhullResult ref = qhull_hull(set.points);
    ASSERT_TRUE(ref.ok) << ref.message;
    const double limit = 4 * hull.tolerance;
    for (int v : ref.vertices)
        for (const HullFace& face : hull.faces)
            EXPECT_LE(face.plane.distance(set.points[v]), limit) << "Qhull's vertex " << v;
    for (int v : hull.vertices)
        for (const Plane& plane : ref.planes) EXPECT_LE(plane.distance(set.points[v]), limit) << "our vertex " << v;
}

}  // namespace
}  // namespace hullscope
