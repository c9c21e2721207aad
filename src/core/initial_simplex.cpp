// The start of a run: the input checked, the tolerance derived from its scale, the extreme
// points that decide its dimension, and, for a 3-D input, the tetrahedron they span with every
// other point sorted onto its faces.

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "face_geometry.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

namespace {

// Dirk Gregorius' (GDC 2014) tolerance: the rounding error of a plane distance at this scale.
double tolerance_for_scale(double max_x, double max_y, double max_z) {
    return 3.0 * (max_x + max_y + max_z) * DBL_EPSILON;
}

constexpr double kMaxCoordinate = kMaxCoordinateMagnitude, kMinCoordinate = kMinCoordinateMagnitude;

struct FarthestPair {
    int a, b;
    double distance;
};

// The farthest pair among the extreme points on the axes.
FarthestPair farthest_pair(std::span<const Vec3> points, const int (&ext)[6]) {
    int a = ext[0], b = ext[1];
    double best = -1;
    for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j) {
            double d = length_squared(points[ext[i]] - points[ext[j]]);
            if (d > best) { best = d; a = ext[i]; b = ext[j]; }
        }
    return {a, b, std::sqrt(best)};
}

struct Farthest {
    int point;
    double distance;
};

// The point farthest from the line a-b, the pair a distance apart.
Farthest farthest_from_line(std::span<const Vec3> points, int a, int b, double pair_distance) {
    const Vec3 pa = points[a], ab = points[b] - pa;
    const int n = static_cast<int>(points.size());
    int c = -1;
    double best = -1;
    for (int i = 0; i < n; ++i) {
        double d = length_squared(cross(points[i] - pa, ab));
        if (d > best) { best = d; c = i; }
    }
    return {c, std::sqrt(best) / pair_distance};
}

struct OffPlane {
    int point;
    double distance, signed_distance;
    Vec3 normal;  // of the plane a-b-c
};

// The point farthest from the plane a-b-c, whose normal comes from the two shorter edges of the
// triangle: a and b are the farthest pair, so ab is nearly its longest edge, and on a needle
// (c near a) the cross product of ab and ac lost all precision; b, a vertex, was then 1e-2 off
// the plane and chosen as the fourth point (tests/data/fuzz).
OffPlane farthest_from_plane(std::span<const Vec3> points, int a, int b, int c) {
    const Vec3 pa = points[a];
    // divided, so an axis comes out exactly 1
    const Vec3 area = detail::triangle_area_vector(pa, points[b], points[c]);
    const double area_length = length(area);
    const Vec3 normal{area.x / area_length, area.y / area_length, area.z / area_length};
    const int n = static_cast<int>(points.size());
    int d = -1;
    double signed_best = 0, best = -1;
    for (int i = 0; i < n; ++i) {
        double s = dot(normal, points[i] - pa);
        if (std::fabs(s) > best) { best = std::fabs(s); signed_best = s; d = i; }
    }
    return {d, best, signed_best, normal};
}

}  // namespace

double derived_tolerance(std::span<const Vec3> points) {
    double mx = 0, my = 0, mz = 0;
    for (const Vec3& p : points) {
        mx = std::max(mx, std::fabs(p.x));
        my = std::max(my, std::fabs(p.y));
        mz = std::max(mz, std::fabs(p.z));
    }
    return tolerance_for_scale(mx, my, mz);
}

// The extreme points on the axes, and the largest magnitude along each (the scale for the
// tolerance).
struct QuickHull3D::Impl::AxisExtremes {
    int at[6] = {0, 0, 0, 0, 0, 0};  // min x, max x, min y, max y, min z, max z
    double max_x = 0, max_y = 0, max_z = 0;
};

HullStatus QuickHull3D::Impl::start(std::span<const Vec3> points, const HullOptions& options,
                                    HullListener* listener) {
    reset();
    pts = points;
    narrate.start(listener, points);
    if (options.max_vertices != 0 && options.max_vertices < 4)
        return refuse(HullStatus::Invalid, -1,
                      "a hull has at least 4 vertices; max_vertices " + std::to_string(options.max_vertices) +
                          " cannot be met (0 means no limit)");
    max_vertices = options.max_vertices;
    queue.set_greedy(max_vertices > 0);
    AxisExtremes axes;
    if (!accept_input(axes)) return status;
    eps = options.tolerance > 0 ? options.tolerance : tolerance_for_scale(axes.max_x, axes.max_y, axes.max_z);
    return find_simplex(axes, options);
}

// Refuses an input that has no hull (too many points, none, a coordinate not finite or beyond
// the supported range), else finds its extremes on the axes. One pass: the extremes, and
// finiteness, summed as x - x, which is NaN only for NaN or infinity.
bool QuickHull3D::Impl::accept_input(AxisExtremes& axes) {
    // Indices are ints: a hull of n points has up to 6n half-edge slots and face ids.
    if (pts.size() > static_cast<std::size_t>(INT32_MAX / 8)) {
        refuse(HullStatus::Invalid, 3, "too many points (the limit is " + std::to_string(INT32_MAX / 8) + ")");
        return false;
    }
    const int n = static_cast<int>(pts.size());
    if (n == 0) {
        refuse(HullStatus::TooFewPoints, -1, "the input has no points");
        return false;
    }
    // Fewer than four points still go through find_simplex, which finds their dimension.
    int* ext = axes.at;
    double lo_x = pts[0].x, hi_x = lo_x, lo_y = pts[0].y, hi_y = lo_y;
    double lo_z = pts[0].z, hi_z = lo_z, finite = 0;
    for (int i = 0; i < n; ++i) {
        const Vec3 p = pts[i];
        finite += (p.x - p.x) + (p.y - p.y) + (p.z - p.z);
        if (p.x < lo_x) { lo_x = p.x; ext[0] = i; }
        if (p.x > hi_x) { hi_x = p.x; ext[1] = i; }
        if (p.y < lo_y) { lo_y = p.y; ext[2] = i; }
        if (p.y > hi_y) { hi_y = p.y; ext[3] = i; }
        if (p.z < lo_z) { lo_z = p.z; ext[4] = i; }
        if (p.z > hi_z) { hi_z = p.z; ext[5] = i; }
    }
    if (finite != 0) {  // NaN: name the first offending point
        int bad = 0;
        while (std::isfinite(pts[bad].x) && std::isfinite(pts[bad].y) && std::isfinite(pts[bad].z)) ++bad;
        refuse(HullStatus::Invalid, 3,
               "point " + std::to_string(bad) + " has a coordinate that is not finite (NaN or infinity)");
        return false;
    }
    // hi first: at an all-zero axis std::max keeps it, +0, not -lo's -0 ("tolerance":-0.0).
    axes.max_x = std::max(hi_x, -lo_x), axes.max_y = std::max(hi_y, -lo_y);
    axes.max_z = std::max(hi_z, -lo_z);
    // Plane normals are cross products whose squared lengths go as the fourth power of the
    // coordinates: beyond this range they overflow or vanish in double precision.
    const double scale = std::max({axes.max_x, axes.max_y, axes.max_z});
    if (scale > kMaxCoordinate || (scale > 0 && scale < kMinCoordinate)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "the largest coordinate magnitude is %.3g, outside the supported range "
                      "%.0e to %.0e (the squares of areas would overflow or underflow)",
                      scale, kMinCoordinate, kMaxCoordinate);
        refuse(HullStatus::Invalid, 3, buf);
        return false;
    }
    return true;
}

// The farthest pair, the point farthest from their line, the point farthest from their plane:
// the search stops at the first distance not above the tolerance, and the input falls back to
// a lower dimension there (lower_dimension.cpp).
HullStatus QuickHull3D::Impl::find_simplex(const AxisExtremes& axes, const HullOptions& options) {
    const FarthestPair pair = farthest_pair(pts, axes.at);
    const int a = pair.a, b = pair.b;
    extents[0] = pair.distance;
    if (pair.distance <= eps) {
        const int ends[2] = {a, b};
        return point_hull(ends, options.input_dimension);
    }
    const Farthest off_line = farthest_from_line(pts, a, b, pair.distance);
    const int c = off_line.point;
    extents[1] = off_line.distance;
    if (off_line.distance <= eps) return segment_hull(a, b, c, options.input_dimension);
    const OffPlane off_plane = farthest_from_plane(pts, a, b, c);
    extents[2] = off_plane.distance;
    const int simplex[4] = {a, b, c, off_plane.point};
    if (off_plane.distance <= eps) return polygon_hull(simplex, off_plane.normal, options.input_dimension);
    // A slab only a few tolerances thick has no reliable 3-D hull: its side faces are a few
    // tolerances tall, and chains of coplanar merges tilt the big faces until points end up
    // tens of tolerances outside, or the mesh cannot be kept consistent (Qhull fails on the
    // same inputs). With a derived tolerance such a slab is taken as flat and the tolerance
    // raised to its thickness, which the message and the summary report.
    if (options.tolerance <= 0 && off_plane.distance <= kThinSlab * eps) {
        thin_slab_tolerance = eps;
        eps = off_plane.distance;
        return polygon_hull(simplex, off_plane.normal, options.input_dimension);
    }
    return build_simplex(simplex, off_plane.signed_distance > 0, options.input_dimension);
}

// The tetrahedron a, b, c, d: the base faces away from d; each side face holds the reverse of a
// base edge. Every other point goes to the face it is farthest above, or is inside.
HullStatus QuickHull3D::Impl::build_simplex(const int (&simplex)[4], bool d_above_base, int input_dimension) {
    const detail::DimensionFacts facts = dimension_facts(3, Fallback::None, simplex, input_dimension);
    narrate.dimension_found(facts);
    const auto [a, b, c, d] = simplex;
    dimension = 3;
    reference = (pts[a] + pts[b] + pts[c] + pts[d]) * 0.25;
    int base[3] = {a, b, c};
    if (d_above_base) std::swap(base[1], base[2]);
    const int tris[4][3] = {{base[0], base[1], base[2]},
                            {base[1], base[0], d},
                            {base[2], base[1], d},
                            {base[0], base[2], d}};
    mesh.edges.reserve(64);
    mesh.faces.reserve(64);
    for (const auto& t : tris) compute_plane(add_face(t));
    for (int e = 0; e < 12; ++e)  // pair twins: the edge with swapped ends
        for (int t = 0; t < 12; ++t)
            if (mesh.tail(e) == mesh.head(t) && mesh.head(e) == mesh.tail(t)) mesh.edges[e].twin = t;
    const int faces[4] = {0, 1, 2, 3};
    narrate.simplex_chosen(mesh, faces, facts.search);
    distribute_remaining(simplex, faces);
    return status;
}

// No hull at all: no points, non-finite or out-of-range coordinates.
HullStatus QuickHull3D::Impl::refuse(HullStatus s, int dim, std::string why) {
    status = s;
    dimension = dim;
    message = std::move(why);
    finished = true;
    return status;
}

}  // namespace hullscope
