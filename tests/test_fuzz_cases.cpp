// Every point set the hull fuzzer found (tests/data/fuzz, described in its README) must now give
// a valid hull that contains all of its points, by both checkers, and keep every invariant
// after every iteration (what `hullscope hull --check` checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "hull_checks.hpp"
#include "hullscope/point_io.hpp"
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

}  // namespace
}  // namespace hullscope
