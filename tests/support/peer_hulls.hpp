// Two other convex-hull implementations, for the benchmark only: akuukka's quickhull and Jolt's
// ConvexHullBuilder, compiled from ../shared/peers when it is there (tests/CMakeLists.txt
// defines HULLSCOPE_HAVE_PEERS then). Never linked into hullscope itself.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "hullscope/vec3.hpp"

namespace hullscope::test {

struct PeerHull {
    bool ok = false;
    std::size_t vertices = 0;
    std::string message;  // when !ok
};


// akuukka/quickhull in double precision, reading the points in place (it does not merge
// coplanar faces, so points on flat sides may count as vertices).
PeerHull akuukka_hull(std::span<const Vec3> points);

// Jolt works in float, on its own SIMD Vec3 (16 bytes a point): the points are converted once,
// by jolt_points, outside the timing.
struct JoltPoints;
struct JoltPointsDeleter {
    void operator()(JoltPoints* p) const;
};
std::unique_ptr<JoltPoints, JoltPointsDeleter> jolt_points(std::span<const Vec3> points);
// No vertex limit; the tolerance is 1e-5 of the largest coordinate magnitude.
PeerHull jolt_hull(const JoltPoints& points);

// The greedy hull Jolt keeps (its max_vertices limit), and its error as Jolt measures it
// (DetermineMaxError: the largest distance of an input point outside the hull), apart so that
// a caller can time the build alone.
class JoltGreedyHull {
public:
    JoltGreedyHull(const JoltPoints& points, int max_vertices);
    ~JoltGreedyHull();
    PeerHull result;
    double max_error() const;
private:
    struct Builder;
    std::unique_ptr<Builder> builder_;
};

}  // namespace hullscope::test
