// The generators by name, with their parameters: what `hullscope gen` and the viewer's run
// settings offer, from one table.
#pragma once

#include <cstdint>
#include <functional>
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

}  // namespace hullscope::gen
