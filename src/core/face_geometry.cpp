#include "face_geometry.hpp"

namespace hullscope::detail {

// Built twice where the compiler can dispatch on the CPU: without FMA in the baseline x86-64
// instruction set every std::fma is a call into libm, which made this function 9% of a
// 10^5-point sphere's build. Both clones give the same bits (a fused multiply-add is exactly
// rounded either way; the core is built with -ffp-contract=off, so nothing else is fused).
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("fma", "default")))
#endif
Vec3 triangle_area_vector(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 edge[3] = {b - a, c - b, a - c};  // ab, bc, ca
    const double lab = length_squared(edge[0]), lbc = length_squared(edge[1]);
    const double lca = length_squared(edge[2]);
    // The longest edge (ties to ab, then bc), picked by arithmetic: which one it is is random,
    // and the branches mispredicted. Its two successors meet at the opposite vertex.
    const int not_ab = !((lab >= lbc) & (lab >= lca));
    const int longest = not_ab * (2 - static_cast<int>(lbc >= lca));
    static constexpr int kNext[3] = {1, 2, 0}, kAfter[3] = {2, 0, 1};
    return accurate_cross(edge[kNext[longest]], edge[kAfter[longest]]);
}

}  // namespace hullscope::detail
