// The 2-D QuickHull run (quickhull2d.cpp) told by a narrator its caller holds: QuickHull3D's for
// a coplanar input, whose narrator tells the dimension first once the run has its triangle.
// Internal to the core; QuickHull2D (quickhull2d.hpp) is the public way in.
#pragma once

#include <span>

#include "hullscope/quickhull2d.hpp"
#include "hullscope/vec3.hpp"
#include "narration.hpp"

namespace hullscope::detail {

Polygon2D polygon_run(std::span<const Vec3> points, int dropped_axis, double tolerance, Narrator& narrate);

}  // namespace hullscope::detail
