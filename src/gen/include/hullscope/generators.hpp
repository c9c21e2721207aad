// Reproducible point-set generators: the same kind, size and seed give the same points on
// every machine (a fixed 64-bit generator, no std:: distributions, whose output varies).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope::gen {

// The generator behind every function below, public so that tests and tools can derive further
// reproducible data (perturbations, shuffles). xoshiro256** (Blackman & Vigna), its state filled
// from the seed by splitmix64; both are fixed algorithms, so a seed means the same stream
// everywhere.
class Rng {
public:
    explicit Rng(std::uint64_t seed);
    std::uint64_t next();   // 64 uniform bits
    double uniform01();     // [0, 1), the top 53 bits scaled by 2^-53: exact, no rounding
    double uniform11();     // [-1, 1), 2 * uniform01() - 1, also exact
    double normal();        // standard normal, Marsaglia's polar method (only sqrt and log)
    std::uint64_t below(std::uint64_t bound);  // [0, bound), unbiased (rejection); bound > 0

private:
    std::uint64_t s_[4];
    double spare_ = 0;
    bool has_spare_ = false;
};

std::vector<Vec3> uniform_cube(std::size_t n, std::uint64_t seed);    // in [-1, 1]^3
std::vector<Vec3> uniform_ball(std::size_t n, std::uint64_t seed);    // in the unit ball
std::vector<Vec3> on_sphere(std::size_t n, std::uint64_t seed);       // on the unit sphere
std::vector<Vec3> gaussian(std::size_t n, std::uint64_t seed);        // standard normal
std::vector<Vec3> lattice(int k);                                     // k^3 points, {0..k-1}^3
std::vector<Vec3> cube_surface(std::size_t n, std::uint64_t seed);    // on the faces of [-1,1]^3
// `rings` rings of `per_ring` points on a cylinder of radius 1, height 1.
std::vector<Vec3> cylinder(int rings, int per_ring);

// Degenerate and hard inputs (`hullscope gen`). Every one is a pure function of its arguments.
std::vector<Vec3> uniform_disc(std::size_t n, std::uint64_t seed);    // in the unit disc, z = 0
std::vector<Vec3> uniform_square(std::size_t n, std::uint64_t seed);  // in [-1, 1]^2, z = 0
std::vector<Vec3> on_circle(std::size_t n, std::uint64_t seed);       // on the unit circle, z = 0
// Exactly collinear: t * (1, 1/2, -1/4) with t uniform in [-1, 1) (the factors are powers of
// two, so no rounding), on the segment from (-1, -1/2, 1/4) to (1, 1/2, -1/4).
std::vector<Vec3> on_segment(std::size_t n, std::uint64_t seed);
// min(n, centres) centres uniform in [-1, 1]^3, each present exactly; the other points are, in
// equal shares, exact copies of a centre and near-duplicates c + spread * m * u (m = the
// centre's largest |coordinate|, u uniform in [-1, 1)^3), dealt round the centres and then
// shuffled. With n >= 3 * centres every centre has an exact copy and a near-duplicate.
std::vector<Vec3> clusters(std::size_t n, std::uint64_t seed, double spread = 1e-13,
                           std::size_t centres = 32);
// Uniform direction, radius uniform in [1 - width / 2, 1 + width / 2); width in [0, 2].
std::vector<Vec3> spherical_shell(std::size_t n, std::uint64_t seed, double width = 1e-3);
// Uniform in the unit ball centred at (offset, offset, offset).
std::vector<Vec3> far_ball(std::size_t n, std::uint64_t seed, double offset = 1e6);

// A small input on which this project's QuickHull repairs an inverted face and merges coplanar
// faces, with a valid hull at the end (validate(hull, points)): a square face at z = 0.75 (its
// corners (+-0.7, +-0.7) and 3 points on it), points of the unit ball below it up to 17 in
// all, then up to 16 near-duplicates of those, each coordinate moved by at most 2^-49 (about
// the derived tolerance), and the rest uniform in the ball of radius 0.4 (inside). A
// near-duplicate just outside the hull makes a cone face whose height over its longest edge
// is within the tolerance, or whose plane has the interior reference point above it: an
// inverted face. Whether a candidate does depends on rounding, so candidates are drawn from
// the seed one after another and the first whose build (QuickHull3D, default options) has an
// inverted_face event, a coplanar merge, a valid hull (validate) and every iteration whole
// (check_build, as `hull --check`) is returned; *attempts (if given)
// says which one it was, 0 when none of kInvertedRepairAttempts was (the last is returned
// then). Every seed tried from n = 20 up finds one, in 13 attempts on average at n = 32; below
// 18 points there are no near-duplicates. Pure in its arguments for a given QuickHull: a
// change to the builder's arithmetic may pick another candidate.
inline constexpr int kInvertedRepairAttempts = 2000;
std::vector<Vec3> inverted_repair(std::size_t n, std::uint64_t seed, int* attempts = nullptr);

}  // namespace hullscope::gen
