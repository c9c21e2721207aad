#include "hullscope/hull_queries.hpp"

#include <cmath>
#include <limits>

namespace hullscope {

const char* point_side_name(PointSide side) {
    switch (side) {
        case PointSide::Inside: return "inside";
        case PointSide::Surface: return "surface";
        case PointSide::Outside: return "outside";
    }
    return "unknown";
}

namespace {

// One test for every layout of planes: plane(f) for f < count. The same arithmetic in the same
// order, so every layout gives the same answers, bit for bit.
template <class PlaneOf> PointQuery point_test(std::size_t count, PlaneOf plane, Vec3 point, double tolerance) {
    PointQuery q;
    q.distance = -std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < count; ++f)
        if (const double d = plane(f).distance(point); d > q.distance) q.distance = d, q.face = static_cast<int>(f);
    q.side = q.distance > tolerance ? PointSide::Outside : q.distance < -tolerance ? PointSide::Inside : PointSide::Surface;
    return q;
}

template <class PlaneOf> RayQuery ray_test(std::size_t count, PlaneOf plane, Vec3 origin, Vec3 direction) {
    RayQuery r;
    double enter = 0, exit = std::numeric_limits<double>::infinity();
    int enter_face = -1, exit_face = -1;
    for (std::size_t f = 0; f < count; ++f) {
        const Plane& p = plane(f);
        const double along = dot(p.normal, direction);
        const double above = p.distance(origin);  // > 0: the origin is outside this plane
        if (along == 0) {
            if (above > 0) return r;  // parallel, outside: never in
            continue;
        }
        const double t = -above / along;
        if (along < 0) {  // going in through this plane
            if (t > enter) enter = t, enter_face = static_cast<int>(f);
        } else if (t < exit) {  // coming out
            exit = t, exit_face = static_cast<int>(f);
        }
        if (enter > exit) return r;
    }
    if (exit == std::numeric_limits<double>::infinity()) {
        // No plane to come out of: a zero direction (a point) or an unbounded hull.
        if (length_squared(direction) != 0) return r;
        exit = 0;
    }
    r.hit = true;
    r.enter = enter, r.exit = exit;
    r.enter_face = enter_face, r.exit_face = exit_face;
    return r;
}

}  // namespace

PointQuery query_point(std::span<const Plane> planes, Vec3 point, double tolerance) {
    return point_test(planes.size(), [&](std::size_t f) -> const Plane& { return planes[f]; }, point, tolerance);
}
PointQuery query_point(const Hull& hull, Vec3 point, double tolerance) {
    return point_test(hull.faces.size(), [&](std::size_t f) -> const Plane& { return hull.faces[f].plane; }, point,
                      tolerance);
}
RayQuery query_ray(std::span<const Plane> planes, Vec3 origin, Vec3 direction) {
    return ray_test(planes.size(), [&](std::size_t f) -> const Plane& { return planes[f]; }, origin, direction);
}
RayQuery query_ray(const Hull& hull, Vec3 origin, Vec3 direction) {
    return ray_test(hull.faces.size(), [&](std::size_t f) -> const Plane& { return hull.faces[f].plane; }, origin,
                    direction);
}

std::vector<Plane> hull_planes(const Hull& hull) {
    std::vector<Plane> planes;
    planes.reserve(hull.faces.size());
    for (const HullFace& f : hull.faces) planes.push_back(f.plane);
    return planes;
}

}  // namespace hullscope
