// The instrumented 2-D QuickHull, as the lecture tells it: the two farthest extreme points, the
// point farthest from their line, the triangle, then for each outside point the visible edges,
// deleted and replaced by the two edges to the point. Points within the tolerance of an edge
// are dropped as collinear; a hull vertex left within the tolerance of the edge that would
// replace it is merged away.
//
// It works on two of the three coordinates (the plane of a 2-D input, or the coordinate plane a
// coplanar 3-D input projects onto without folding). QuickHull3D::build runs it for such inputs;
// it is public so that tests can run it alone.
#pragma once

#include <span>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

struct Polygon2D {
    bool ok = false;            // false: the points are collinear in this projection
    std::vector<int> vertices;  // input indices, counter-clockwise seen from +dropped axis,
                                // starting at the lowest index
    int iterations = 0;
    int merges = 0;
    int extremes[3] = {-1, -1, -1};  // the farthest pair and the point farthest off their line
    double pair_distance = 0, line_distance = 0;
};

class QuickHull2D {
public:
    // dropped_axis: 0, 1 or 2; the run uses the other two in cyclic order (y,z / z,x / x,y).
    // Events, when a listener is given, follow the 2-D conventions of events.hpp, starting
    // with `first` (the caller's DimensionEvent) once the triangle is found. On collinear input
    // (in this projection) nothing is emitted and ok is false.
    Polygon2D build(std::span<const Vec3> points, int dropped_axis, double tolerance,
                    HullListener* listener = nullptr, const DimensionEvent* first = nullptr);
};

}  // namespace hullscope
