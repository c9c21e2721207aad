// Reproducible point sets. Every random value comes from Rng (xoshiro256** seeded by
// splitmix64) through transforms written out here, because std:: distributions are
// implementation-defined and differ between standard libraries. The only libm calls are sqrt
// (correctly rounded by IEEE 754), log (Gaussian) and cos/sin (cylinder, not random).
#include "hullscope/generators.hpp"

#include <algorithm>
#include <variant>

#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"
#include <cmath>
#include <numbers>
#include <utility>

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

namespace {

// A uniform point of the unit disc (z = 0), by rejection from the square.
Vec3 disc_point(Rng& rng) {
    Vec3 p;
    do {
        p = {rng.uniform11(), rng.uniform11(), 0.0};
    } while (length_squared(p) > 1.0);
    return p;
}

// A uniform point of the unit ball, by rejection from the cube.
Vec3 ball_point(Rng& rng) {
    Vec3 p;
    do {
        p = {rng.uniform11(), rng.uniform11(), rng.uniform11()};
    } while (length_squared(p) > 1.0);
    return p;
}

// A uniform unit vector in the plane (z = 0) or in space: a disc or ball point scaled to length
// 1. Points near the centre are rejected too, so the division never magnifies much; only sqrt is
// used, which IEEE 754 rounds correctly, so the values are the same on every machine.
Vec3 unit_vector(Rng& rng, bool planar) {
    Vec3 p;
    double s;
    do {
        p = planar ? Vec3{rng.uniform11(), rng.uniform11(), 0.0}
                   : Vec3{rng.uniform11(), rng.uniform11(), rng.uniform11()};
        s = length_squared(p);
    } while (s > 1.0 || s < 1e-4);
    const double len = std::sqrt(s);
    return {p.x / len, p.y / len, p.z / len};
}

}  // namespace

std::vector<Vec3> uniform_disc(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) p = disc_point(rng);
    return pts;
}

std::vector<Vec3> uniform_square(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        p.x = rng.uniform11();
        p.y = rng.uniform11();
    }
    return pts;
}

std::vector<Vec3> on_circle(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) p = unit_vector(rng, true);
    return pts;
}

std::vector<Vec3> on_segment(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        const double t = rng.uniform11();
        p = {t, 0.5 * t, -0.25 * t};  // exact: scaling by a power of two does not round
    }
    return pts;
}

std::vector<Vec3> clusters(std::size_t n, std::uint64_t seed, double spread, std::size_t centres) {
    Rng rng(seed);
    const std::size_t c = std::min(n, std::max<std::size_t>(centres, 1));
    std::vector<Vec3> pts;
    pts.reserve(n);
    for (std::size_t i = 0; i < c; ++i) pts.push_back({rng.uniform11(), rng.uniform11(), rng.uniform11()});
    // Round r of the remaining points visits every centre once: exact copies in even rounds,
    // near-duplicates in odd ones.
    for (std::size_t j = 0; pts.size() < n; ++j) {
        const Vec3 centre = pts[j % c];
        if ((j / c) % 2 == 0) {
            pts.push_back(centre);
        } else {
            const double m = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)});
            const double r = spread * m;
            const double dx = rng.uniform11(), dy = rng.uniform11(), dz = rng.uniform11();
            pts.push_back({centre.x + r * dx, centre.y + r * dy, centre.z + r * dz});
        }
    }
    // Fisher-Yates, so copies of a centre are scattered through the input.
    for (std::size_t i = n; i > 1; --i) std::swap(pts[i - 1], pts[rng.below(i)]);
    return pts;
}

std::vector<Vec3> spherical_shell(std::size_t n, std::uint64_t seed, double width) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    for (auto& p : pts) {
        const Vec3 d = unit_vector(rng, false);
        const double r = 1.0 + width * (rng.uniform01() - 0.5);
        p = d * r;
    }
    return pts;
}

std::vector<Vec3> far_ball(std::size_t n, std::uint64_t seed, double offset) {
    Rng rng(seed);
    std::vector<Vec3> pts(n);
    const Vec3 centre{offset, offset, offset};
    for (auto& p : pts) p = centre + ball_point(rng);
    return pts;
}

namespace {

// What a build of a candidate for inverted_repair() narrated.
struct RepairCounter final : HullListener {
    int inverted = 0, coplanar_merges = 0;
    void on_event(const Event& e) override {
        if (std::holds_alternative<InvertedFaceEvent>(e)) ++inverted;
        if (const auto* m = std::get_if<MergeEvent>(&e); m && m->reason == MergeReason::Coplanar) ++coplanar_merges;
    }
};

// One candidate: the square face, the points below it, the near-duplicates, the filling.
std::vector<Vec3> repair_candidate(Rng& rng, std::size_t n) {
    std::vector<Vec3> pts;
    pts.reserve(n);
    constexpr double top = 0.75, half = 0.7;
    for (int corner = 0; corner < 4 && pts.size() < n; ++corner)
        pts.push_back({corner & 1 ? half : -half, corner & 2 ? half : -half, top});
    for (int i = 0; i < 3 && pts.size() < n; ++i) pts.push_back({rng.uniform11() * 0.6, rng.uniform11() * 0.6, top});
    while (pts.size() < std::min<std::size_t>(n, 17)) {
        const Vec3 p = ball_point(rng);
        if (p.z < top - 0.1) pts.push_back(p);
    }
    const std::size_t base = pts.size();
    constexpr double spread = 0x1p-49;  // 1.8e-15: about the tolerance derived for these points
    for (int i = 0; i < 16 && pts.size() < n; ++i) {
        const Vec3 c = pts[rng.below(base)];
        const double dx = rng.uniform11(), dy = rng.uniform11(), dz = rng.uniform11();
        pts.push_back({c.x + spread * dx, c.y + spread * dy, c.z + spread * dz});
    }
    while (pts.size() < n) pts.push_back(ball_point(rng) * 0.4);
    return pts;
}

}  // namespace

std::vector<Vec3> inverted_repair(std::size_t n, std::uint64_t seed, int* attempts) {
    Rng rng(seed);
    std::vector<Vec3> pts;
    for (int attempt = 1; attempt <= kInvertedRepairAttempts; ++attempt) {
        pts = repair_candidate(rng, n);
        RepairCounter counter;
        QuickHull3D builder;
        const Hull hull = builder.build(pts, {}, &counter);
        if (counter.inverted > 0 && counter.coplanar_merges > 0 && hull.status == HullStatus::Ok &&
            validate(hull, pts).ok() && check_build(pts, {}).ok()) {
            if (attempts) *attempts = attempt;
            return pts;
        }
    }
    if (attempts) *attempts = 0;
    return pts;
}

}  // namespace hullscope::gen
