// Inputs of lower dimension: points that coincide, lie on a line or in a plane within the
// tolerance. Found while the initial simplex is sought (initial_simplex.cpp), they end the run
// at once with the hull of their dimension and one plain sentence saying what was done; a plane's
// points get their 2-D hull (quickhull2d.cpp). Also their hull written out.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "face_geometry.hpp"
#include "polygon_run.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

}  // namespace

// Ends a run without a mesh: the hull is `flat` (its vertices), the message one sentence.
HullStatus QuickHull3D::Impl::fall_back(int dim, Fallback fb, std::span<const int> extremes, int input_dimension,
                                        std::string why) {
    dimension = dim;
    fallback = fb;
    message = std::move(why);
    finished = true;
    narrate.fell_back(dimension_facts(dim, fb, extremes, input_dimension), flat);
    return status;
}

// All points within the tolerance of point a: a is the hull.
HullStatus QuickHull3D::Impl::point_hull(std::span<const int> pair, int input_dimension) {
    flat = {pair[0]};
    return fall_back(0, Fallback::Point, pair, input_dimension,
                     "the points coincide within the tolerance (the farthest extreme points are " +
                         num(extents[0]) + " apart, tolerance " + num(eps) +
                         "): their hull is the single point " + std::to_string(pair[0]));
}

// All points within the tolerance of the line a-b (c is the farthest from it): the hull is
// the two points farthest apart along it, which then also name the pair in the event.
HullStatus QuickHull3D::Impl::segment_hull(int a, int b, int c, int input_dimension) {
    const Vec3 pa = pts[a], dir = pts[b] - pa;
    int lo = a, hi = b;
    double tlo = 0, thi = dot(dir, dir);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double t = dot(dir, pts[i] - pa);
        if (t < tlo) { tlo = t; lo = static_cast<int>(i); }
        if (t > thi) { thi = t; hi = static_cast<int>(i); }
    }
    extents[0] = length(pts[hi] - pts[lo]);
    flat = {std::min(lo, hi), std::max(lo, hi)};
    const int extremes[3] = {lo, hi, c};
    return fall_back(1, Fallback::Segment, extremes, input_dimension,
                     "the points are collinear within the tolerance (the farthest is " +
                         num(extents[1]) + " from the line, tolerance " + num(eps) +
                         "): their hull is the segment from point " + std::to_string(lo) +
                         " to point " + std::to_string(hi) + raised_tolerance_note());
}

// What every message of a thin slab's hull adds: the tolerance it was built with is not
// the one derived from the data, and why.
std::string QuickHull3D::Impl::raised_tolerance_note() const {
    if (thin_slab_tolerance <= 0) return "";
    return "; the tolerance was raised from " + num(thin_slab_tolerance) + " (derived from the "
           "coordinates) to " + num(eps) + ", the points' distance from a plane, since a slab less "
           "than " + num(kThinSlab) + " tolerances thick has no reliable 3-D hull (give --eps to "
           "insist on 3-D)";
}

// All points within the tolerance of the plane: their 2-D hull, computed on the coordinate
// plane the normal is most nearly along (the projection is then one-to-one and exact).
HullStatus QuickHull3D::Impl::polygon_hull(std::span<const int> simplex, Vec3 normal, int input_dimension) {
    const double nx = std::fabs(normal.x), ny = std::fabs(normal.y), nz = std::fabs(normal.z);
    dropped_axis = nz >= nx && nz >= ny ? 2 : ny >= nx ? 1 : 0;
    flat_normal = component(normal, dropped_axis) < 0 ? normal * -1.0 : normal;
    const Fallback fb = input_dimension == 2 && thin_slab_tolerance == 0 ? Fallback::None : Fallback::Polygon;
    narrate.dimension_found_if_polygon(dimension_facts(2, fb, simplex, input_dimension));
    Polygon2D poly = detail::polygon_run(pts, dropped_axis, eps, narrate);
    if (!poly.ok) {  // collinear after all, within the tolerance of the projection
        dropped_axis = -1;
        flat_normal = Vec3{};
        extents[1] = poly.line_distance;
        extents[2] = 0;
        return segment_hull(simplex[0], simplex[1], simplex[2], input_dimension);
    }
    dimension = 2;
    fallback = fb;
    flat = std::move(poly.vertices);
    iteration = poly.iterations;
    merges = poly.merges;
    finished = true;
    message = polygon_message(fb);
    return status;
}

// The sentence on a flat polygon, empty for a 2-D input's (not a fall-back).
std::string QuickHull3D::Impl::polygon_message(Fallback fb) const {
    if (thin_slab_tolerance > 0)
        return "the points lie within " + num(extents[2]) + " of a plane: their hull is a flat polygon of " +
               std::to_string(flat.size()) + " vertices in that plane" + raised_tolerance_note();
    if (fb == Fallback::Polygon)
        return "the points are coplanar within the tolerance (the farthest is " + num(extents[2]) +
               " from the plane, tolerance " + num(eps) + "): their hull is a flat polygon of " +
               std::to_string(flat.size()) + " vertices in that plane";
    return "";
}

// A lower-dimensional hull: its vertices, and a polygon as two faces back to back.
void QuickHull3D::Impl::flat_hull(Hull& h) const {
    std::vector<int> sorted = flat;
    std::sort(sorted.begin(), sorted.end());
    for (int p : sorted) {
        h.vertices.push_back(p);
        h.positions.push_back(pts[p]);
    }
    if (dimension != 2) return;
    const int n = static_cast<int>(flat.size());
    std::vector<int> front(n);
    for (int i = 0; i < n; ++i)
        front[i] = static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), flat[i]) - sorted.begin());
    const Plane plane = flat_plane();
    HullFace f0, f1;
    f0.vertices = front;
    f0.plane = plane;
    f1.vertices.assign(front.rbegin(), front.rend());
    f1.plane = {plane.normal * -1.0, -plane.offset};
    h.faces = {std::move(f0), std::move(f1)};
    // Half-edge i of the front runs front[i] -> front[i+1]; half-edge n + j of the back runs
    // back[j] -> back[j+1] with back[j] = front[n-1-j], so its twin is front edge n-2-j.
    h.edges.resize(2 * n);
    for (int i = 0; i < n; ++i) {
        h.edges[i] = {front[i], (i + 1) % n, n + ((2 * n - 2 - i) % n), 0};
        const int j = i;
        h.edges[n + j] = {front[n - 1 - j], n + (j + 1) % n, (2 * n - 2 - j) % n, 1};
    }
}

// The polygon's plane, from its area vector summed over a fan of triangles from the first
// vertex, each normal computed without cancellation: a needle-shaped polygon, or one far from
// the origin, would otherwise get a plane its own vertices are far from. Both sums are
// compensated, as for a merged face.
Plane QuickHull3D::Impl::flat_plane() const {
    const int n = static_cast<int>(flat.size());
    detail::AccurateSum area_sum, vertex_sum;
    for (int i = 0; i < n; ++i) vertex_sum.add(pts[flat[i]]);
    const Vec3 centroid = vertex_sum.value() * (1.0 / n);
    for (int i = 1; i + 1 < n; ++i)
        area_sum.add(accurate_cross(pts[flat[i]] - pts[flat[0]], pts[flat[i + 1]] - pts[flat[0]]));
    const Vec3 area = area_sum.value();
    const double len = length(area);
    const Vec3 normal = len > 0 ? area * (1.0 / len) : flat_normal;
    return {normal, dot(normal, centroid)};
}

}  // namespace hullscope
