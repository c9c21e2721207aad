// The planes the builders give their faces, for whoever must predict them bit for bit (the trace
// codec stores a face's plane as its difference from these) or compute them the same way.
#pragma once

#include <span>

#include "hullscope/vec3.hpp"

namespace hullscope {

// Twice triangle abc's area along its normal, from the two edges that meet at the vertex
// opposite the longest edge: the cross product of the two shorter edges loses the least
// precision (accurate_cross).
Vec3 triangle_area_vector(const Vec3& a, const Vec3& b, const Vec3& c);

// Newell's vector of the polygon (twice its area along its normal), summed about its centroid,
// which is written to *centroid: robust for polygons that are not quite planar. The indices
// must be points.
Vec3 polygon_area_vector(std::span<const Vec3> points, std::span<const int> polygon, Vec3* centroid = nullptr);

// Triangle abc's plane as the 3-D builder makes it: the area vector times the reciprocal of its
// length, through the centroid (a + b + c) / 3. A zero normal for a degenerate triangle.
Plane triangle_plane(const Vec3& a, const Vec3& b, const Vec3& c);

// A 2-D run's edge from tail to head, as the 2-D builder makes it: its outward unit normal in the
// run's coordinate plane (the two axes after `dropped_axis`, in cyclic order; the dropped
// component zero), through the edge's midpoint.
Plane edge_plane(const Vec3& tail, const Vec3& head, int dropped_axis);

}  // namespace hullscope
