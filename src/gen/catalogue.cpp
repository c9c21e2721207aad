#include "hullscope/catalogue.hpp"

#include <algorithm>
#include <cmath>

#include "hullscope/generators.hpp"

namespace hullscope::gen {

const std::vector<Kind>& kinds() {
    static const std::vector<Kind> all = {
        {"cube", 3, "uniform in the cube [-1,1]^3", [](const Params& p) { return uniform_cube(p.n, p.seed); }},
        {"ball", 3, "uniform in the unit ball", [](const Params& p) { return uniform_ball(p.n, p.seed); }},
        {"sphere", 3, "on the unit sphere", [](const Params& p) { return on_sphere(p.n, p.seed); }},
        {"gauss", 3, "standard Gaussian in each coordinate", [](const Params& p) { return gaussian(p.n, p.seed); }},
        {"lattice", 3, "the k^3 integer points {0..k-1}^3, k = round(cbrt(n)) or --k (no seed)",
         [](const Params& p) { return lattice(p.k); }},
        {"cube-surface", 3, "uniform on the six faces of [-1,1]^3",
         [](const Params& p) { return cube_surface(p.n, p.seed); }},
        {"cylinder", 3,
         "--rings rings of --per-ring points on a cylinder of radius 1 and height 1,\n"
         "               about n points unless both are given (no seed)",
         [](const Params& p) { return cylinder(p.rings, p.per_ring); }},
        {"disc", 3, "flat: uniform in the unit disc in the plane z = 0",
         [](const Params& p) { return uniform_disc(p.n, p.seed); }},
        {"line", 3, "collinear: uniform on the segment (-1,-1/2,1/4)-(1,1/2,-1/4)",
         [](const Params& p) { return on_segment(p.n, p.seed); }},
        {"clusters", 3,
         "--centres centres (32) in [-1,1]^3, each repeated exactly and as\n"
         "               near-duplicates at relative distance --spread (1e-13)",
         [](const Params& p) { return clusters(p.n, p.seed, p.spread, p.centres); }},
        {"shell", 3, "on the unit sphere with radial noise: radius in 1 +- --width/2 (1e-3)",
         [](const Params& p) { return spherical_shell(p.n, p.seed, p.width); }},
        {"far", 3, "the unit ball centred at (--offset, --offset, --offset) (1e6)",
         [](const Params& p) { return far_ball(p.n, p.seed, p.offset); }},
        {"inverted", 3,
         "a small input whose run repairs an inverted face and merges coplanar\n"
         "               faces (near-duplicates 2^-49 apart; n >= 20, 32 unless --n)",
         [](const Params& p) { return inverted_repair(p.n, p.seed); }, 32},
        {"square", 2, "2-D: uniform in the square [-1,1]^2", [](const Params& p) { return uniform_square(p.n, p.seed); }},
        {"disk", 2, "2-D: uniform in the unit disk", [](const Params& p) { return uniform_disc(p.n, p.seed); }},
        {"circle", 2, "2-D: on the unit circle", [](const Params& p) { return on_circle(p.n, p.seed); }},
    };
    return all;
}

const Kind* find_kind(std::string_view name) {
    for (const Kind& k : kinds())
        if (name == k.name) return &k;
    return nullptr;
}

int lattice_side(std::size_t n) {
    return std::max(1, static_cast<int>(std::lround(std::cbrt(static_cast<double>(n)))));
}

void cylinder_shape(std::size_t n_points, int& rings, int& per_ring) {
    const double n = static_cast<double>(n_points);
    // Rings 1 apart in height, points 2 pi / per_ring apart round: about square cells when
    // per_ring = 2 pi rings, so rings = sqrt(n / (2 pi)).
    if (rings <= 0 && per_ring <= 0)
        rings = std::max(2, static_cast<int>(std::lround(std::sqrt(n / (2 * 3.141592653589793)))));
    if (rings <= 0) rings = std::max(1, static_cast<int>(std::lround(n / per_ring)));
    if (per_ring <= 0) per_ring = std::max(3, static_cast<int>(std::lround(n / rings)));
}

std::vector<Vec3> demo_points() {
    std::vector<Vec3> points;
    for (Vec3 p : lattice(5)) points.push_back((p - Vec3{2, 2, 2}) * 0.5);
    for (Vec3 p : uniform_cube(64, 7)) points.push_back(p * 0.9);
    return points;
}

std::span<const std::string_view> lecture_names() {
    static constexpr std::string_view names[] = {"2d", "3d"};
    return names;
}

std::optional<LectureInput> lecture_input(std::string_view name) {
    if (name == "2d") {
        // Quarters and halves, exact in binary: the hull's 8 corners counter-clockwise from
        // the left, then the 6 inside.
        return LectureInput{"2d", "QuickHull in 2-D: edge by edge", 2,
                            {{-4, 0.5, 0},       {-3.5, -2, 0},   {-1, -3.25, 0},  {2.25, -2.75, 0},
                             {4.5, -0.25, 0},    {3.25, 2.25, 0}, {0.5, 3.5, 0},   {-2.75, 2.75, 0},
                             {-1.5, 1, 0},       {1, 1.5, 0},     {0.25, -0.75, 0}, {-2.25, -0.5, 0},
                             {2.5, 0, 0},        {-0.5, -2, 0}}};
    }
    if (name == "3d")
        return LectureInput{"3d", "QuickHull in 3-D: the simplex, cones, merges, a repair", 3, inverted_repair(32, 30)};
    return std::nullopt;
}

}  // namespace hullscope::gen
