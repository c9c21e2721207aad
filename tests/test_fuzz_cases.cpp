// Every point set the hull fuzzer found (tests/data/fuzz, described in its README) must now give
// a valid hull that contains all of its points, by both checkers, and keep every invariant
// after every iteration (what `hullscope hull --check` checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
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
        QuickHull3D stepped;
        ASSERT_EQ(stepped.start(set.points, options), HullStatus::Ok);
        IncrementalValidator validator(stepped);
        do {
            const ValidationReport now = validator.check();
            ASSERT_TRUE(now.ok()) << "iteration " << stepped.iteration() << ": " << now.issues[0].invariant
                                  << ": " << now.issues[0].detail;
        } while (stepped.step());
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
    QuickHull3D stepped;
    ASSERT_EQ(stepped.start(set.points), HullStatus::Ok);
    IncrementalValidator validator(stepped);
    do {
        const ValidationReport now = validator.check();
        ASSERT_TRUE(now.ok()) << "iteration " << stepped.iteration() << ": " << now.issues[0].invariant << ": "
                              << now.issues[0].detail;
    } while (stepped.step());

    const Hull hull = QuickHull3D().build(set.points);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    ASSERT_EQ(hull.dimension, 3);
    const ValidationReport report = validate(hull, set.points);  // twins, Euler, convex, every point inside
    for (const auto& issue : report.issues) ADD_FAILURE() << issue.invariant << ": " << issue.detail;
    const auto problems = test::check_hull(hull, set.points);
    EXPECT_TRUE(problems.empty()) << test::join_lines(problems);
    const PropertyReport properties = check_hull_properties(hull);  // what `hullscope validate` checks
    for (const auto& finding : properties.findings) ADD_FAILURE() << finding.property << ": " << finding.detail;

    // Qhull's 7 vertices: point 5 lies on the square, and 2 and 4 are one corner.
    const QhullResult ref = qhull_hull(set.points);
    ASSERT_TRUE(ref.ok) << ref.message;
    std::vector<int> ours = hull.vertices;
    std::sort(ours.begin(), ours.end());
    EXPECT_EQ(ours, ref.vertices);
    EXPECT_EQ(ours.size(), 7u);
}

}  // namespace
}  // namespace hullscope
