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

}  // namespace hullscope::gen
