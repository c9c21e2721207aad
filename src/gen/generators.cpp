// Reproducible point sets. Every random value comes from Rng (xoshiro256** seeded by
// splitmix64) through transforms written out here, because std:: distributions are
// implementation-defined and differ between standard libraries. The only libm calls are sqrt
// (correctly rounded by IEEE 754), log (Gaussian) and cos/sin (cylinder, not random).
#include "hullscope/generators.hpp"

#include <cmath>
#include <numbers>

namespace hullscope::gen {

namespace {

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// splitmix64 (Steele, Lea, Flood): turns any seed, 0 included, into well-mixed state words.
std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace

Rng::Rng(std::uint64_t seed) {
    for (auto& word : s_) word = splitmix64(seed);
}

std::uint64_t Rng::next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

double Rng::uniform01() { return static_cast<double>(next() >> 11) * 0x1p-53; }

double Rng::uniform11() { return 2.0 * uniform01() - 1.0; }

double Rng::normal() {
    if (has_spare_) {
        has_spare_ = false;
        return spare_;
    }
    // A uniform point in the unit disc (origin excluded) gives two independent normals.
    double u, v, s;
    do {
        u = uniform11();
        v = uniform11();
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * m;
    has_spare_ = true;
    return u * m;
}

std::uint64_t Rng::below(std::uint64_t bound) {
    // Reject the top partial block so every residue is equally likely.
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % bound);
    std::uint64_t r;
    do r = next(); while (r >= limit);
    return r % bound;
}

std::vector<Vec3> uniform_cube(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        p.x = rng.uniform11();
        p.y = rng.uniform11();
        p.z = rng.uniform11();
    }
    return pts;
}

std::vector<Vec3> uniform_ball(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        do {  // accepts pi/6 of the cube's draws
            p = {rng.uniform11(), rng.uniform11(), rng.uniform11()};
        } while (length_squared(p) > 1.0);
    }
    return pts;
}

std::vector<Vec3> on_sphere(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        // A standard normal triple has a uniformly distributed direction.
        double len;
        do {
            p = {rng.normal(), rng.normal(), rng.normal()};
            len = length(p);
        } while (len < 1e-150);  // never in practice; keeps the division harmless
        p = {p.x / len, p.y / len, p.z / len};
    }
    return pts;
}

std::vector<Vec3> gaussian(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) p = {rng.normal(), rng.normal(), rng.normal()};
    return pts;
}

std::vector<Vec3> lattice(int k) {
    std::vector<Vec3> pts;
    if (k <= 0) return pts;
    pts.reserve(static_cast<std::size_t>(k) * k * k);
    // x varies fastest: point (x, y, z) has index x + k * (y + k * z).
    for (int z = 0; z < k; ++z)
        for (int y = 0; y < k; ++y)
            for (int x = 0; x < k; ++x) pts.push_back({double(x), double(y), double(z)});
    return pts;
}

std::vector<Vec3> cube_surface(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        // Face f: axis f / 2 fixed at -1 (f even) or +1 (f odd), exactly on the face.
        const auto f = rng.below(6);
        const double side = (f % 2) ? 1.0 : -1.0;
        const double a = rng.uniform11(), b = rng.uniform11();
        switch (f / 2) {
        case 0: p = {side, a, b}; break;
        case 1: p = {a, side, b}; break;
        default: p = {a, b, side}; break;
        }
    }
    return pts;
}

std::vector<Vec3> cylinder(int rings, int per_ring) {
    std::vector<Vec3> pts;
    if (rings <= 0 || per_ring <= 0) return pts;
    pts.reserve(static_cast<std::size_t>(rings) * per_ring);
    // Ring r is at height r / (rings - 1) (0 for a single ring), so the end rings are exactly at
    // 0 and 1; point j of a ring is at angle 2 pi j / per_ring. Index r * per_ring + j.
    for (int r = 0; r < rings; ++r) {
        const double h = rings > 1 ? double(r) / double(rings - 1) : 0.0;
        for (int j = 0; j < per_ring; ++j) {
            const double a = 2.0 * std::numbers::pi * double(j) / double(per_ring);
            pts.push_back({std::cos(a), std::sin(a), h});
        }
    }
    return pts;
}

}  // namespace hullscope::gen
