#include "hullscope/planes.hpp"

namespace hullscope {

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

Vec3 polygon_area_vector(std::span<const Vec3> points, std::span<const int> polygon, Vec3* centroid) {
    auto at = [&](std::size_t i) { return points[static_cast<std::size_t>(polygon[i])]; };
    Vec3 c{};
    for (std::size_t i = 0; i < polygon.size(); ++i) c += at(i);
    c = c * (1.0 / static_cast<double>(polygon.size()));
    Vec3 n{};
    for (std::size_t i = 0; i < polygon.size(); ++i) n += cross(at(i) - c, at((i + 1) % polygon.size()) - c);
    if (centroid) *centroid = c;
    return n;
}

Plane triangle_plane(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = triangle_area_vector(a, b, c);
    const double len = length(n);
    const Vec3 normal = len > 0 ? n * (1.0 / len) : Vec3{};
    return {normal, dot(normal, (a + b + c) * (1.0 / 3.0))};
}

Plane edge_plane(const Vec3& tail, const Vec3& head, int dropped_axis) {
    const int ua = (dropped_axis + 1) % 3, va = (dropped_axis + 2) % 3;
    const double tu = component(tail, ua), tv = component(tail, va);
    const double hu = component(head, ua), hv = component(head, va);
    const double du = hu - tu, dv = hv - tv, len = std::hypot(du, dv);
    const double nu = dv / len, nv = -du / len;
    Vec3 normal{};
    (ua == 0 ? normal.x : ua == 1 ? normal.y : normal.z) = nu;
    (va == 0 ? normal.x : va == 1 ? normal.y : normal.z) = nv;
    return {normal, nu * 0.5 * (tu + hu) + nv * 0.5 * (tv + hv)};
}

}  // namespace hullscope
