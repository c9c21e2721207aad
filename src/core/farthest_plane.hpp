// Which of a few planes a point is farthest above: the innermost question of QuickHull, asked
// of every point each time its face is deleted (most of a large build's time). Internal to the
// core; a header only so that a test can hold the SSE2 path to the plain one.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "hullscope/vec3.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hullscope::detail {

// The planes, one array per coefficient, padded to an even count with a plane every point is
// infinitely far below (zero normal, offset +inf), so that the SSE2 path takes them two at a time.
class PlaneSet {
public:
    // Room for count planes (the pad included); set() each of them next.
    void resize(int count) {
        count_ = count;
        const std::size_t padded = (static_cast<std::size_t>(count) + 1) / 2 * 2;
        if (nx_.size() < padded) {  // grows only: set once an iteration, a few planes each
            nx_.resize(padded);
            ny_.resize(padded);
            nz_.resize(padded);
            off_.resize(padded);
        }
        if (padded > static_cast<std::size_t>(count)) set(count, Plane{{0, 0, 0}, HUGE_VAL});
    }
    void set(int j, const Plane& plane) {
        nx_[j] = plane.normal.x;
        ny_[j] = plane.normal.y;
        nz_[j] = plane.normal.z;
        off_[j] = plane.offset;
    }
    void assign(std::span<const Plane> planes) {
        resize(static_cast<int>(planes.size()));
        for (std::size_t j = 0; j < planes.size(); ++j) set(static_cast<int>(j), planes[j]);
    }
    int count() const { return count_; }
    const double* nx() const { return nx_.data(); }
    const double* ny() const { return ny_.data(); }
    const double* nz() const { return nz_.data(); }
    const double* off() const { return off_.data(); }

private:
    std::vector<double> nx_, ny_, nz_, off_;
    int count_ = 0;
};

struct FarthestPlane {
    double distance;  // the largest signed distance, as Plane::distance computes it
    int plane;        // the first plane at that distance
};

// The reference: each distance as Plane::distance rounds it, ((nx x + ny y) + nz z) - offset,
// and the first plane at the largest. Needs at least one plane; the point must be finite.
inline FarthestPlane farthest_plane_plain(const PlaneSet& s, double x, double y, double z) {
    const double *nx = s.nx(), *ny = s.ny(), *nz = s.nz(), *off = s.off();
    FarthestPlane best{nx[0] * x + ny[0] * y + nz[0] * z - off[0], 0};
    for (int j = 1; j < s.count(); ++j) {
        const double d = nx[j] * x + ny[j] * y + nz[j] * z - off[j];
        if (d > best.distance) best = {d, j};
    }
    return best;
}

// The same answer, two planes at a time. kPlanes > 0 fixes the count at compile time, so the
// loops unroll; 0 takes it from the set. The same products and sums in the same order give the
// same distances; max is exact (though a zero may come back with the other sign, which nothing
// sees: the builder compares it only with the tolerance), and the first plane at the largest
// distance is found from a mask of the equal ones, with no branch (the winner is random, a
// branch would mispredict: measured,
// the plain loop with branches took twice as long as one with arithmetic choices). Always
// inlined: a call a point cost 5% of a 10^6-point build.
template <int kPlanes = 0>
[[gnu::always_inline]] inline FarthestPlane farthest_plane(const PlaneSet& s, double x, double y, double z) {
#if defined(__SSE2__)
    constexpr int kMaxGroups = 4;  // up to 8 planes kept in registers; more are computed again
    const int groups = ((kPlanes > 0 ? kPlanes : s.count()) + 1) / 2;
    const __m128d vx = _mm_set1_pd(x), vy = _mm_set1_pd(y), vz = _mm_set1_pd(z);
    auto distances = [&](int g) {
        const __m128d a = _mm_mul_pd(_mm_loadu_pd(s.nx() + 2 * g), vx);
        const __m128d b = _mm_mul_pd(_mm_loadu_pd(s.ny() + 2 * g), vy);
        const __m128d c = _mm_mul_pd(_mm_loadu_pd(s.nz() + 2 * g), vz);
        return _mm_sub_pd(_mm_add_pd(_mm_add_pd(a, b), c), _mm_loadu_pd(s.off() + 2 * g));
    };
    auto largest = [](__m128d top) { return _mm_cvtsd_f64(_mm_max_sd(top, _mm_unpackhi_pd(top, top))); };
    if constexpr (kPlanes > 0 && kPlanes <= 2 * kMaxGroups) {
        __m128d d[kMaxGroups];
        __m128d top = d[0] = distances(0);
        for (int g = 1; g < groups; ++g) top = _mm_max_pd(top, d[g] = distances(g));
        const double best = largest(top);
        const __m128d vb = _mm_set1_pd(best);
        unsigned equal = 0;
        for (int g = 0; g < groups; ++g)
            equal |= static_cast<unsigned>(_mm_movemask_pd(_mm_cmpeq_pd(d[g], vb))) << (2 * g);
        return {best, __builtin_ctz(equal)};
    }
    __m128d top = distances(0);
    for (int g = 1; g < groups; ++g) top = _mm_max_pd(top, distances(g));
    const double best = largest(top);
    const __m128d vb = _mm_set1_pd(best);
    for (int g = 0;; ++g) {  // some plane is at the largest distance
        const int equal = _mm_movemask_pd(_mm_cmpeq_pd(distances(g), vb));
        if (equal) return {best, 2 * g + __builtin_ctz(static_cast<unsigned>(equal))};
    }
#else
    (void)kPlanes;
    return farthest_plane_plain(s, x, y, z);
#endif
}

}  // namespace hullscope::detail
