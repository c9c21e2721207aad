// A face's plane, area and centroid, computed so that nearly cancelling terms keep their
// precision: the cross product of a triangle's two shorter edges, and compensated sums for the
// polygons that merges make. Internal to the core.
#pragma once

#include "hullscope/mesh.hpp"
#include "hullscope/planes.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::detail {

// Twice a triangle's area along its normal (planes.hpp, where readers of traces find it too).
using hullscope::triangle_area_vector;

// sum += v, with what that rounded off (exactly, by Knuth's two-sum) added to rounded_off:
// sum + rounded_off is then correct to about an ulp however many terms went in (compensated
// summation). A plain running sum rounds away up to half an ulp of the partial sum at every
// term, which over a face of hundreds of vertices moves its plane by several tolerances.
inline void add_compensated(Vec3& sum, Vec3& rounded_off, const Vec3& v) {
    auto add = [](double& s, double& e, double x) {
        const double t = s + x, x_part = t - s;
        e += (s - (t - x_part)) + (x - x_part);
        s = t;
    };
    add(sum.x, rounded_off.x, v.x), add(sum.y, rounded_off.y, v.y), add(sum.z, rounded_off.z, v.z);
}

struct AccurateSum {
    Vec3 sum, rounded_off;
    void add(const Vec3& v) { add_compensated(sum, rounded_off, v); }
    Vec3 value() const { return sum + rounded_off; }
};

// A triangle's plane (as hullscope::triangle_plane makes it, bit for bit), area and centroid.
inline void triangle_plane(const Vec3& a, const Vec3& b, const Vec3& c, Face& face) {
    const Vec3 n = triangle_area_vector(a, b, c);
    double len = length(n);
    face.area_vector = n;
    face.area = 0.5 * len;
    face.centroid = (a + b + c) * (1.0 / 3.0);
    face.plane.normal = len > 0 ? n * (1.0 / len) : Vec3{};
    face.plane.offset = dot(face.plane.normal, face.centroid);
}

}  // namespace hullscope::detail
