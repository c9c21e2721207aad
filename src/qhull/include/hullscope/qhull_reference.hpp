// Qhull (reentrant libqhull_r) as the reference hull: for the tests, the benchmark and
// `hullscope reduce --vertices-differ-from-qhull`. The one place that calls libqhull_r.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope {

// Plain "qhull": in 3-D Qhull then pre-merges with a zero centrum radius ('C-0'), merging
// facets that are coplanar or concave within its computed roundoff, so a flat face of the input
// comes back as one (non-simplicial) facet and points inside it or on its edges are not
// vertices. This is the behaviour hullscope's merging is meant to match. 'Qt' (triangulated
// output) would split those facets again, so it is not used.
inline constexpr const char* kQhullOptions = "qhull";

struct QhullResult {
    bool ok = false;
    int exit_code = 0;              // Qhull's (qh_ERRsingular = 2 for flat input, ...)
    std::string message;            // what Qhull wrote to its error stream, when !ok
    std::vector<int> vertices;      // input indices of the hull's vertices, ascending
    int facet_count = 0;            // merged facets
    // Filled only when asked for (with_facets): per facet its outward plane, in hullscope's
    // convention (distance = dot(normal, p) - offset), and its vertices' input indices
    // (ascending: Qhull does not order a merged facet's vertices around it).
    std::vector<Plane> planes;
    std::vector<std::vector<int>> facets;
};

// Runs Qhull on the points. Never throws on a Qhull error and never prints: errors come back in
// ok / exit_code / message.
QhullResult qhull_hull(std::span<const Vec3> points, const char* options = kQhullOptions,
                       bool with_facets = true);

// The same without facets, on the points where they are: no copy into Qhull's coordinate array
// (a Vec3 is three doubles), for measuring Qhull's own memory.
QhullResult qhull_hull_in_place(std::span<const Vec3> points, const char* options = kQhullOptions);

// Qhull in 2-D on the points' x and y (z ignored). Facets are edges; planes have z = 0.
QhullResult qhull_hull_2d(std::span<const Vec3> points, const char* options = kQhullOptions);

struct QhullTiming {
    QhullResult result;            // of the last run, without facets
    std::vector<double> runs_ms;   // each run: qh_new_qhull, collecting the vertices, freeing
    double median_ms = 0;
};

// Times `repeats` (>= 1) runs of Qhull on the points. The conversion to Qhull's coordinate
// array is done once, outside the timing, as the caller's points already sit in memory.
QhullTiming time_qhull(std::span<const Vec3> points, int repeats,
                       const char* options = kQhullOptions);

// The largest signed distance of p above the planes: > 0 outside their intersection (a lower
// bound of the distance to it), <= 0 inside (then minus the distance to the nearest plane).
double max_plane_distance(std::span<const Plane> planes, Vec3 p);

}  // namespace hullscope
