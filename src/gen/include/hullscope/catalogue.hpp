// The generators by name, with their parameters: what `hullscope gen` and the viewer's run
// settings offer, from one table.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope::gen {

// Every kind's parameters; a kind reads the ones it names (see Kind::what).
struct Params {
    std::size_t n = 1000;
    std::uint64_t seed = 1;
    int k = 0;                    // lattice: points a side
    int rings = 0, per_ring = 0;  // cylinder
    double width = 1e-3;          // shell
    double spread = 1e-13;        // clusters
    std::size_t centres = 32;     // clusters
    double offset = 1e6;          // far
};

struct Kind {
    const char* name;
    int dimension;  // of the points: 2 (z = 0) or 3
    const char* what;
    std::function<std::vector<Vec3>(const Params&)> make;
    std::size_t default_n = 0;  // the kind's own --n when none is given (0: Params::n)
};

const std::vector<Kind>& kinds();
const Kind* find_kind(std::string_view name);  // nullptr when unknown

// The sides that --n stands for when they are not given: the lattice's k = round(cbrt(n)),
// the cylinder's rings and points a ring making about square cells (rings and per_ring left
// at 0 are derived; one given derives the other).
int lattice_side(std::size_t n);
void cylinder_shape(std::size_t n, int& rings, int& per_ring);

// The built-in demo: a 5x5x5 lattice on [-1,1]^3, whose faces are full of coplanar points (so
// faces merge), plus 64 random points strictly inside.
std::vector<Vec3> demo_points();

// The lecture demo's inputs (`hullscope view --lecture 2d|3d`), small enough that every step
// of the run can be shown and talked through.
struct LectureInput {
    std::string_view name;   // "2d" or "3d"
    std::string_view title;  // a short title for the window or the slide
    int dimension = 3;       // 2: points in the plane z = 0, to be built as a 2-D input
                             // (HullOptions::input_dimension 2); 3: a 3-D input
    std::vector<Vec3> points;
};
// "2d": 14 points in the plane, as in the QuickHull talks' slides (Dirk Gregorius, Randy
// Gaul): 8 on the hull, 6 inside, so that the farthest pair, the triangle and each of the 5
// iterations after it (one new vertex each) can be seen. "3d": inverted_repair(32, 30) (as
// `hullscope gen inverted --seed 30`): 32 points whose run shows the simplex's stages, 10
// iterations, 5 coplanar merges and, at iteration 5, the repair of an inverted face. Nothing
// for any other name.
std::optional<LectureInput> lecture_input(std::string_view name);
// The names lecture_input() knows, in order: "2d", "3d".
std::span<const std::string_view> lecture_names();

}  // namespace hullscope::gen
