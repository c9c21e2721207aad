// Small double-precision vector type used by the whole core.
#pragma once

#include <cmath>

namespace hullscope {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, Vec3 a) { return a * s; }
inline Vec3& operator+=(Vec3& a, Vec3 b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
inline bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
// x, then y, then z: an order for sorting positions and finding equal ones.
inline bool position_less(Vec3 a, Vec3 b) { return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// a*b - c*d to within a few ulps even when the products nearly cancel (Kahan's algorithm with
// fused multiply-adds): the plain difference loses all precision on needle-shaped triangles.
inline double difference_of_products(double a, double b, double c, double d) {
    const double w = c * d;
    const double e = std::fma(-c, d, w);  // the rounding error of w, exactly
    const double f = std::fma(a, b, -w);
    return f + e;
}
// cross(a, b) with each component computed that way.
inline Vec3 accurate_cross(Vec3 a, Vec3 b) {
    return {difference_of_products(a.y, b.z, a.z, b.y), difference_of_products(a.z, b.x, a.x, b.z),
            difference_of_products(a.x, b.y, a.y, b.x)};
}
inline double length_squared(Vec3 a) { return dot(a, a); }
inline double component(Vec3 a, int axis) { return axis == 0 ? a.x : axis == 1 ? a.y : a.z; }
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }

// An oriented plane: dot(normal, p) - offset is the signed distance of p, positive outside.
struct Plane {
    Vec3 normal;
    double offset = 0;
    double distance(Vec3 p) const { return dot(normal, p) - offset; }
};

}  // namespace hullscope
