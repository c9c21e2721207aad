// The reduction library (src/reduce): ddmin on planted and random predicates, then the whole
// point-set reduction. Every result is checked on its own terms: it fails, and each set one
// point smaller (and each coordinate a digit shorter) passes, asked of the predicate afresh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include "hullscope/generators.hpp"
#include "hullscope/reduce/ddmin.hpp"
#include "hullscope/reduce/reduce.hpp"

namespace hullscope::reduce {
namespace {

using Items = std::vector<std::size_t>;

bool contains_all(std::span<const std::size_t> set, const Items& wanted) {
    return std::all_of(wanted.begin(), wanted.end(),
                       [&](std::size_t w) { return std::find(set.begin(), set.end(), w) != set.end(); });
}

// The independent check: the subset fails, and no subset one item smaller does.
void expect_one_minimal(const Items& result, const SubsetFails& fails) {
    ASSERT_FALSE(result.empty());
    EXPECT_TRUE(std::is_sorted(result.begin(), result.end()));
    EXPECT_TRUE(fails(result)) << "the result does not fail";
    if (result.size() < 2) return;
    for (std::size_t i = 0; i < result.size(); ++i) {
        Items smaller = result;
        smaller.erase(smaller.begin() + static_cast<std::ptrdiff_t>(i));
        EXPECT_FALSE(fails(smaller)) << "still fails without item " << result[i];
    }
}

TEST(Ddmin, FindsAPlantedPair) {
    std::size_t tests = 0;
    const Items pair = {17, 123};
    const SubsetFails fails = [&](std::span<const std::size_t> s) {
        ++tests;
        EXPECT_FALSE(s.empty());
        return contains_all(s, pair);
    };
    const Items result = ddmin(200, fails);
    EXPECT_EQ(result, pair);
    std::printf("planted pair in 200 items: %zu tests\n", tests);
    expect_one_minimal(result, fails);
}

TEST(Ddmin, TestCountGrowsWithLogN) {
    // A pair planted in n items: the tests grow by about 2 * log2 a doubling of n.
    std::map<std::size_t, std::size_t> counts;
    for (std::size_t n : {64, 1024, 16384}) {
        std::size_t tests = 0;
        const Items pair = {n / 3, n - 2};
        const Items result = ddmin(n, [&](std::span<const std::size_t> s) {
            ++tests;
            return contains_all(s, pair);
        });
        EXPECT_EQ(result, pair);
        counts[n] = tests;
        std::printf("pair in %zu items: %zu tests\n", n, tests);
    }
    // Logarithmic, not linear: 256 times the items, far less than 256 times the tests.
    EXPECT_LT(counts[16384], 4 * counts[64]);
}

TEST(Ddmin, AnyThreeOfAPlantedFour) {
    const Items planted = {3, 40, 41, 97};
    const SubsetFails fails = [&](std::span<const std::size_t> s) {
        return std::count_if(planted.begin(), planted.end(), [&](std::size_t p) {
                   return std::find(s.begin(), s.end(), p) != s.end();
               }) >= 3;
    };
    const Items result = ddmin(100, fails);
    EXPECT_EQ(result.size(), 3u);
    expect_one_minimal(result, fails);
}

TEST(Ddmin, EverythingNeeded) {
    const SubsetFails fails = [](std::span<const std::size_t> s) { return s.size() == 9; };
    const Items result = ddmin(9, fails);
    EXPECT_EQ(result.size(), 9u);
    expect_one_minimal(result, fails);
}

TEST(Ddmin, OneItemAlone) {
    std::size_t tests = 0;
    const Items result = ddmin(1, [&](std::span<const std::size_t>) {
        ++tests;
        return true;
    });
    EXPECT_EQ(result, Items{0});
    EXPECT_EQ(tests, 0u);  // nothing smaller to ask about but the empty set, never asked
}

// Random, not monotone: whether a subset fails is a hash of it, except that it must contain a
// planted item (so that small sets pass often enough to stop somewhere).
TEST(Ddmin, RandomPredicatesGiveOneMinimalResults) {
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        const std::size_t n = 2 + seed % 40;
        const std::size_t planted = seed % n;
        const SubsetFails fails = [&](std::span<const std::size_t> s) {
            if (s.size() == n) return true;
            if (std::find(s.begin(), s.end(), planted) == s.end()) return false;
            std::uint64_t h = seed * 0x9e3779b97f4a7c15ull;
            for (std::size_t i : s) h = (h ^ i) * 0x100000001b3ull;
            return (h >> 33) % 3 != 0;
        };
        SCOPED_TRACE("seed " + std::to_string(seed) + ", n " + std::to_string(n));
        expect_one_minimal(ddmin(n, fails), fails);
    }
}

TEST(Digits, SignificantDigitsAndRounding) {
    EXPECT_EQ(significant_digits(0.0), 0);
    EXPECT_EQ(significant_digits(0.25), 2);
    EXPECT_EQ(significant_digits(1e17), 1);
    EXPECT_EQ(significant_digits(-120.0), 2);
    EXPECT_EQ(significant_digits(0.1), 1);
    EXPECT_EQ(significant_digits(1.0 / 3.0), 16);
    EXPECT_EQ(significant_digits(142989288169016992.0), 15);  // 1.42989288169017e+17
    EXPECT_EQ(round_to_digits(123.456, 2), 120.0);
    EXPECT_EQ(round_to_digits(123.456, 5), 123.46);
    EXPECT_EQ(round_to_digits(-0.0456, 1), -0.05);
    EXPECT_EQ(round_to_digits(7.5, 0), 0.0);
    EXPECT_EQ(round_to_digits(1.0 / 3.0, 16), 1.0 / 3.0);
}

// Four points on the plane x + y + z = 1 among random points: fails when any four points are
// coplanar (exactly, by the determinant in doubles: the planted coordinates are dyadic).
bool any_four_coplanar(std::span<const Vec3> p) {
    const std::size_t n = p.size();
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            for (std::size_t c = b + 1; c < n; ++c)
                for (std::size_t d = c + 1; d < n; ++d) {
                    const Vec3 u = p[b] - p[a], v = p[c] - p[a], w = p[d] - p[a];
                    const double det = u.x * (v.y * w.z - v.z * w.y) - u.y * (v.x * w.z - v.z * w.x) +
                                       u.z * (v.x * w.y - v.y * w.x);
                    if (det == 0) return true;
                }
    return false;
}

Candidate planted_coplanar(std::vector<std::size_t>& planted_ids) {
    Candidate c;
    c.points = gen::uniform_ball(20, 5);
    const Vec3 plane_points[4] = {{0.5, 0.25, 0.25}, {0.25, 0.5, 0.25}, {0.125, 0.125, 0.75}, {0.625, 0.25, 0.125}};
    const std::size_t at[4] = {2, 9, 13, 21};
    for (int k = 0; k < 4; ++k) c.points.insert(c.points.begin() + static_cast<std::ptrdiff_t>(at[k]), plane_points[k]);
    planted_ids.assign(std::begin(at), std::end(at));
    return c;
}

// The independent checks of a reduced point set: it fails; it passes without any one point;
// it passes with any one coordinate rounded to one significant digit fewer (printf's rounding,
// not the library's).
void expect_reduced(const Candidate& c, const PointsFail& fails, int dimension = 3) {
    ASSERT_EQ(c.points.size(), c.ids.size());
    EXPECT_TRUE(fails(c.points));
    for (std::size_t i = 0; i < c.points.size() && c.points.size() > 1; ++i) {
        std::vector<Vec3> smaller = c.points;
        smaller.erase(smaller.begin() + static_cast<std::ptrdiff_t>(i));
        EXPECT_FALSE(fails(smaller)) << "still fails without point " << i << " (id " << c.ids[i] << ")";
    }
    for (std::size_t i = 0; i < c.points.size(); ++i)
        for (int axis = 0; axis < dimension; ++axis) {
            std::vector<Vec3> shorter = c.points;
            double& v = axis == 0 ? shorter[i].x : axis == 1 ? shorter[i].y : shorter[i].z;
            if (v == 0) continue;
            char buf[64];
            int digits = 1;  // of v, by printf: the fewest that read back as v
            for (; digits <= 17; ++digits) {
                std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
                if (std::strtod(buf, nullptr) == v) break;
            }
            if (digits == 1) {
                v = 0;
            } else {
                std::snprintf(buf, sizeof buf, "%.*e", digits - 2, v);
                v = std::strtod(buf, nullptr);
            }
            EXPECT_FALSE(fails(shorter)) << "still fails with point " << i << "'s coordinate " << axis
                                         << " one digit shorter";
        }
}

TEST(Reduce, FindsFourPlantedCoplanarPoints) {
    std::vector<std::size_t> planted;
    const Candidate input = planted_coplanar(planted);
    ASSERT_TRUE(any_four_coplanar(input.points));
    std::set<std::vector<double>> asked;
    std::size_t repeats = 0;
    const PointsFail fails = [&](std::span<const Vec3> pts) {
        EXPECT_FALSE(pts.empty());
        std::vector<double> key;
        for (const Vec3& p : pts) key.insert(key.end(), {p.x, p.y, p.z});
        repeats += !asked.insert(key).second;
        return any_four_coplanar(pts);
    };
    const ReduceResult r = reduce(input, fails);
    EXPECT_EQ(repeats, 0u) << "the same candidate was asked about twice";
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(r.smallest.ids, planted);
    EXPECT_EQ(r.runs, asked.size());
    std::printf("coplanar four of 24: %zu runs, %zu cached, %d rounds; the points:\n", r.runs, r.cached, r.rounds);
    for (const Vec3& p : r.smallest.points) std::printf("  %.17g %.17g %.17g\n", p.x, p.y, p.z);
    expect_reduced(r.smallest, any_four_coplanar);
}

TEST(Reduce, ShortensDigitsToWhatTheFailureNeeds) {
    // Fails when some point has x in [0.3, 0.4) and another has y above 0.77.
    const PointsFail fails = [](std::span<const Vec3> pts) {
        bool a = false, b = false;
        for (const Vec3& p : pts) {
            a |= p.x >= 0.3 && p.x < 0.4;
            b |= p.y > 0.77;
        }
        return a && b;
    };
    Candidate input;
    input.points = {{0.123456789, 0.5, 0.1}, {0.3456789012345, -0.25, 0.987654321}, {0.9, 0.7890123456, 0.3}};
    const ReduceResult r = reduce(input, fails);
    ASSERT_EQ(r.smallest.points.size(), 2u);
    EXPECT_EQ(r.smallest.ids, (std::vector<std::size_t>{1, 2}));
    EXPECT_EQ(r.smallest.points[0].x, 0.3);
    EXPECT_EQ(r.smallest.points[0].y, 0.0);
    EXPECT_EQ(r.smallest.points[0].z, 0.0);
    EXPECT_EQ(r.smallest.points[1].y, 0.8);  // one digit is enough to stay above 0.77
    expect_reduced(r.smallest, fails);
}

TEST(Reduce, DropsDuplicatesTheDigitsMade) {
    // Four roles, each filled by a point in a range: x in [0.5, 0.6] and in [0.6, 0.7], y the
    // same. Point 0 fills the lower two, 1 and 2 one upper each, so ddmin keeps all three; the
    // digits take point 0 to (0.6, 0.6), which fills all four, and then 1 and 2 to the origin,
    // where they are one point twice.
    const PointsFail fails = [](std::span<const Vec3> pts) {
        bool roles[4] = {false, false, false, false};
        for (const Vec3& p : pts) {
            roles[0] |= p.x >= 0.5 && p.x <= 0.6;
            roles[1] |= p.x >= 0.6 && p.x <= 0.7;
            roles[2] |= p.y >= 0.5 && p.y <= 0.6;
            roles[3] |= p.y >= 0.6 && p.y <= 0.7;
        }
        return roles[0] && roles[1] && roles[2] && roles[3];
    };
    Candidate input;
    input.points = {{0.58, 0.58, 0}, {0.68, 0.1, 0}, {0.1, 0.68, 0}};
    const ReduceResult r = reduce(input, fails);
    EXPECT_EQ(r.duplicates_dropped, 1u);
    ASSERT_EQ(r.smallest.points.size(), 1u);
    EXPECT_EQ(r.smallest.ids, std::vector<std::size_t>{0});
    EXPECT_TRUE(r.smallest.points[0] == (Vec3{0.6, 0.6, 0}));
    expect_reduced(r.smallest, fails);
}

TEST(Reduce, TwoDimensionalInputsKeepZ) {
    const PointsFail fails = [](std::span<const Vec3> pts) {
        int inside = 0;
        for (const Vec3& p : pts) inside += p.x * p.x + p.y * p.y < 0.25;
        return inside >= 2;
    };
    Candidate input;
    for (const Vec3& p : gen::uniform_ball(40, 3)) input.points.push_back({p.x, p.y, 0});
    ASSERT_TRUE(fails(input.points));
    ReduceOptions options;
    options.dimension = 2;
    const ReduceResult r = reduce(input, fails, options);
    EXPECT_EQ(r.smallest.points.size(), 2u);
    for (const Vec3& p : r.smallest.points) EXPECT_EQ(p.z, 0.0);
    expect_reduced(r.smallest, fails, 2);
}

TEST(Reduce, SameInputSameResult) {
    std::vector<std::size_t> planted;
    const Candidate input = planted_coplanar(planted);
    const ReduceResult a = reduce(input, any_four_coplanar), b = reduce(input, any_four_coplanar);
    EXPECT_EQ(a.smallest.ids, b.smallest.ids);
    ASSERT_EQ(a.smallest.points.size(), b.smallest.points.size());
    for (std::size_t i = 0; i < a.smallest.points.size(); ++i) EXPECT_TRUE(a.smallest.points[i] == b.smallest.points[i]);
    EXPECT_EQ(a.runs, b.runs);
}

TEST(Reduce, InterruptedKeepsTheSmallestFailingSetSoFar) {
    std::vector<std::size_t> planted;
    const Candidate input = planted_coplanar(planted);
    std::size_t runs = 0;
    const ReduceResult r = reduce(input, [&](std::span<const Vec3> pts) {
        if (++runs > 30) throw Interrupted{};
        return any_four_coplanar(pts);
    });
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.runs, 30u);
    EXPECT_LT(r.smallest.points.size(), input.points.size());
    EXPECT_TRUE(any_four_coplanar(r.smallest.points));
    for (std::size_t i = 0; i < r.smallest.points.size(); ++i)
        EXPECT_TRUE(r.smallest.points[i] == input.points[r.smallest.ids[i]]);
}

TEST(Reduce, ReportsProgress) {
    std::vector<std::size_t> planted;
    const Candidate input = planted_coplanar(planted);
    std::vector<Progress> seen;
    ReduceOptions options;
    options.on_progress = [&](const Progress& p) { seen.push_back(p); };
    const ReduceResult r = reduce(input, any_four_coplanar, options);
    ASSERT_EQ(seen.size(), r.runs);
    for (std::size_t i = 0; i < seen.size(); ++i) {
        EXPECT_EQ(seen[i].runs, i + 1);
        EXPECT_LE(seen[i].step, seen[i].steps);
        if (i > 0) {
            EXPECT_LE(seen[i].points, seen[i - 1].points);
        }
    }
    EXPECT_EQ(seen.front().stage, Stage::Points);
    EXPECT_EQ(seen.back().points, r.smallest.points.size());
    EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](const Progress& p) { return p.stage == Stage::Digits; }));
}

}  // namespace
}  // namespace hullscope::reduce
