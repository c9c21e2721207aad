// The core's innermost test, which plane a point is farthest above (src/core/farthest_plane.hpp):
// the SSE2 path must give exactly the plain loop's answer, or hulls would differ between builds.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "farthest_plane.hpp"

using namespace hullscope;
using detail::farthest_plane;
using detail::farthest_plane_plain;
using detail::FarthestPlane;
using detail::PlaneSet;

namespace {

template <int K> FarthestPlane fixed(const PlaneSet& s, Vec3 p) {
    return farthest_plane<K>(s, p.x, p.y, p.z);
}

// The fast answer for this set's count, through the same dispatch the builder uses.
FarthestPlane fast(const PlaneSet& s, Vec3 p) {
    switch (s.count()) {
        case 1: return fixed<1>(s, p);
        case 2: return fixed<2>(s, p);
        case 3: return fixed<3>(s, p);
        case 4: return fixed<4>(s, p);
        case 5: return fixed<5>(s, p);
        case 6: return fixed<6>(s, p);
        case 7: return fixed<7>(s, p);
        case 8: return fixed<8>(s, p);
        default: return fixed<0>(s, p);
    }
}

// The same plane, and the same distance as a number (a zero's sign may differ, see the header).
void expect_same(const PlaneSet& s, Vec3 p, const char* what) {
    const FarthestPlane want = farthest_plane_plain(s, p.x, p.y, p.z);
    const FarthestPlane got = fast(s, p), generic = fixed<0>(s, p);
    ASSERT_EQ(got.plane, want.plane) << what << ", " << s.count() << " planes";
    ASSERT_EQ(got.distance, want.distance) << what << ", " << s.count() << " planes";
    ASSERT_EQ(generic.plane, want.plane) << what << ", " << s.count() << " planes (generic)";
    ASSERT_EQ(generic.distance, want.distance) << what << ", " << s.count() << " planes (generic)";
}

}  // namespace

TEST(FarthestPlane, MatchesThePlainLoopOnRandomPlanes) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> uni(-1, 1);
    PlaneSet set;
    // Up to 13 planes and down again: a set reused with fewer planes must not see the old ones.
    for (int step = 0; step < 25; ++step) {
        const int count = step < 13 ? step + 1 : 25 - step;
        for (int trial = 0; trial < 200; ++trial) {
            std::vector<Plane> planes(count);
            for (Plane& pl : planes) {
                Vec3 n{gauss(rng), gauss(rng), gauss(rng)};
                pl.normal = n * (1.0 / length(n));
                pl.offset = uni(rng);
            }
            set.assign(planes);
            const double scale = std::pow(10.0, static_cast<int>(rng() % 21) - 10);
            for (int i = 0; i < 20; ++i)
                expect_same(set, Vec3{uni(rng), uni(rng), uni(rng)} * scale, "random point");
        }
    }
}

TEST(FarthestPlane, TiesGoToTheFirstPlane) {
    // The same plane several times, planes with no normal (a face of no area), and points on
    // planes: equal distances, where the first plane must win as in the plain loop.
    PlaneSet set;
    const Plane up{{0, 0, 1}, 0.5}, flat{{0, 0, 0}, 0}, side{{1, 0, 0}, 0.5};
    for (int count = 1; count <= 11; ++count) {
        for (int first_up = 0; first_up < count; ++first_up) {
            std::vector<Plane> planes(count, flat);
            for (int j = first_up; j < count; j += 2) planes[j] = up;
            if (count > 2) planes[count - 1] = side;
            set.assign(planes);
            expect_same(set, {0, 0, 0.5}, "on the repeated plane");
            expect_same(set, {0, 0, 0}, "on the planes without a normal");
            expect_same(set, {0.5, 0, 0.5}, "on two planes");
            expect_same(set, {-3, 2, -7}, "below all");
        }
    }
}
