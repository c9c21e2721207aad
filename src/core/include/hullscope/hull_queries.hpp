// What a kept hull is for: the point test (against each plane) and the ray test (the ray
// trimmed against every plane), as the seed gives them. Both take the hull's planes only, so a
// Hull and a CompactHull give the same answers for the same planes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hullscope/quickhull.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

enum class PointSide : std::uint8_t { Inside, Surface, Outside };
const char* point_side_name(PointSide side);  // "inside", "surface", "outside"

struct PointQuery {
    PointSide side = PointSide::Outside;
    // The largest signed distance of the point to a face plane (negative inside), and that face:
    // outside, how far beyond the farthest plane; inside, how deep below the nearest.
    double distance = 0;
    int face = -1;
};

// Inside: below every plane by more than the tolerance; on the surface: within it of the
// plane it is farthest above; else outside.
PointQuery query_point(std::span<const Plane> planes, Vec3 point, double tolerance);
// The same test over a Hull's faces, where each plane sits in its HullFace.
PointQuery query_point(const Hull& hull, Vec3 point, double tolerance);

struct RayQuery {
    bool hit = false;
    // The ray origin + t * direction for t >= 0 meets the hull for enter <= t <= exit, entering
    // through enter_face and leaving through exit_face. An origin inside has enter 0 and
    // enter_face -1.
    double enter = 0, exit = 0;
    int enter_face = -1, exit_face = -1;
};

// The slab method over every plane: each plane the ray goes into bounds t from below, each it
// comes out of from above; a ray parallel to a plane and outside it misses. A direction of zero
// length is a point: hit when the origin is inside (enter = exit = 0).
RayQuery query_ray(std::span<const Plane> planes, Vec3 origin, Vec3 direction);
RayQuery query_ray(const Hull& hull, Vec3 origin, Vec3 direction);

// A hull's planes in face order, for the queries.
std::vector<Plane> hull_planes(const Hull& hull);

}  // namespace hullscope
