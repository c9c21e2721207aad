// hullscope and Qhull must find the same extreme points on random inputs in general position.
// A difference is printed point by point with its distance to the other program's hull, so
// that a failure says whose answer is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "hull_checks.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/qhull_reference.hpp"

namespace hullscope {
namespace {

enum class Dist { Cube, Ball, Sphere, Gaussian };

const char* dist_name(Dist d) {
    switch (d) {
    case Dist::Cube: return "Cube";
    case Dist::Ball: return "Ball";
    case Dist::Sphere: return "Sphere";
    case Dist::Gaussian: return "Gaussian";
    }
    return "?";
}

std::vector<Vec3> generate(Dist d, std::size_t n, std::uint64_t seed) {
    switch (d) {
    case Dist::Cube: return gen::uniform_cube(n, seed);
    case Dist::Ball: return gen::uniform_ball(n, seed);
    case Dist::Sphere: return gen::on_sphere(n, seed);
    case Dist::Gaussian: return gen::gaussian(n, seed);
    }
    return {};
}

struct Case {
    Dist dist;
    std::size_t n;
    std::uint64_t seed;
};

// Several seeds where runs are cheap, fewer as the sizes grow.
std::vector<Case> cases() {
    std::vector<Case> out;
    for (Dist d : {Dist::Cube, Dist::Ball, Dist::Sphere, Dist::Gaussian}) {
        for (std::size_t n : {10, 100, 1000})
            for (std::uint64_t seed = 1; seed <= 5; ++seed) out.push_back({d, n, seed});
        for (std::uint64_t seed = 1; seed <= 2; ++seed) out.push_back({d, 10000, seed});
        out.push_back({d, 100000, 1});
    }
    return out;
}

void PrintTo(const Case& c, std::ostream* os) {
    *os << dist_name(c.dist) << " n=" << c.n << " seed=" << c.seed;
}

class QhullCompare : public testing::TestWithParam<Case> {};

TEST_P(QhullCompare, SameVertices) {
    const Case c = GetParam();
    // The sanitizer build is several times slower; 10^4 points are enough to find memory bugs.
    if (std::getenv("HULLSCOPE_SANITIZED") && c.n > 10000)
        GTEST_SKIP() << "sizes above 10^4 are skipped under sanitizers";

    const auto pts = generate(c.dist, c.n, c.seed);
    QuickHull3D qh;
    const Hull hull = qh.build(pts);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull_status_name(hull.status) << ": " << hull.message;
    EXPECT_TRUE(std::is_sorted(hull.vertices.begin(), hull.vertices.end()))
        << "Hull::vertices must be ascending";

    const auto ref = qhull_hull(pts);
    ASSERT_TRUE(ref.ok) << "Qhull failed (exit " << ref.exit_code << "): " << ref.message;

    std::vector<int> ours = hull.vertices;
    std::sort(ours.begin(), ours.end());
    if (ours == ref.vertices) return;

    std::vector<int> only_ours, only_qhull;
    std::set_difference(ours.begin(), ours.end(), ref.vertices.begin(), ref.vertices.end(),
                        std::back_inserter(only_ours));
    std::set_difference(ref.vertices.begin(), ref.vertices.end(), ours.begin(), ours.end(),
                        std::back_inserter(only_qhull));
    std::ostringstream msg;
    msg.precision(17);
    msg << dist_name(c.dist) << " n=" << c.n << " seed=" << c.seed << ": hullscope has "
        << ours.size() << " vertices, Qhull " << ref.vertices.size() << "; tolerance "
        << hull.tolerance << "\n"
        << "  (distance = largest signed distance above the other hull's face planes: > 0 "
           "outside it, so a true vertex it missed; <= 0 inside or on it)\n";
    const std::size_t shown = 20;
    for (std::size_t i = 0; i < only_ours.size() && i < shown; ++i) {
        const Vec3 p = pts[static_cast<std::size_t>(only_ours[i])];
        msg << "  only hullscope: point " << only_ours[i] << " (" << p.x << ", " << p.y << ", "
            << p.z << "), distance to Qhull's hull " << max_plane_distance(ref.planes, p)
            << "\n";
    }
    for (std::size_t i = 0; i < only_qhull.size() && i < shown; ++i) {
        const Vec3 p = pts[static_cast<std::size_t>(only_qhull[i])];
        msg << "  only Qhull: point " << only_qhull[i] << " (" << p.x << ", " << p.y << ", "
            << p.z << "), distance to hullscope's hull " << test::distance_above(hull, p) << "\n";
    }
    if (only_ours.size() > shown || only_qhull.size() > shown)
        msg << "  (" << only_ours.size() << " only hullscope, " << only_qhull.size()
            << " only Qhull in all)\n";
    ADD_FAILURE() << msg.str();
}

INSTANTIATE_TEST_SUITE_P(Random, QhullCompare, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& test_info) {
                             const Case& c = test_info.param;
                             return std::string(dist_name(c.dist)) + "_n" + std::to_string(c.n) +
                                    "_seed" + std::to_string(c.seed);
                         });

}  // namespace
}  // namespace hullscope
