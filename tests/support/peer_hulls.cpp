#include "peer_hulls.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include <Jolt/Jolt.h>
#include <Jolt/Core/Memory.h>
#include <Jolt/Geometry/ConvexHullBuilder.h>
#include <QuickHull.hpp>

namespace hullscope::test {

PeerHull akuukka_hull(std::span<const Vec3> points) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    quickhull::QuickHull<double> qh;
    auto hull = qh.getConvexHull(&points.data()->x, points.size(), true, false);
    PeerHull result;
    result.ok = true;
    result.vertices = hull.getVertexBuffer().size();
    return result;
}

struct JoltPoints {
    JPH::ConvexHullBuilder::Positions positions;
    float tolerance = 0;
};

void JoltPointsDeleter::operator()(JoltPoints* p) const { delete p; }

std::unique_ptr<JoltPoints, JoltPointsDeleter> jolt_points(std::span<const Vec3> points) {
    static const bool registered = [] {
        JPH::RegisterDefaultAllocator();
        return true;
    }();
    (void)registered;
    std::unique_ptr<JoltPoints, JoltPointsDeleter> out(new JoltPoints);
    out->positions.reserve(points.size());
    double scale = 0;
    for (const Vec3& p : points) {
        out->positions.push_back(JPH::Vec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)));
        scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    }
    out->tolerance = static_cast<float>(1e-5 * scale);
    return out;
}

PeerHull jolt_hull(const JoltPoints& points) {
    JPH::ConvexHullBuilder builder(points.positions);
    const char* error = nullptr;
    const auto status = builder.Initialize(INT_MAX, points.tolerance, error);
    PeerHull result;
    result.ok = status == JPH::ConvexHullBuilder::EResult::Success;
    result.vertices = static_cast<std::size_t>(builder.GetNumVerticesUsed());
    if (!result.ok) result.message = error ? error : "failed";
    return result;
}

struct JoltGreedyHull::Builder {
    JPH::ConvexHullBuilder builder;
    explicit Builder(const JPH::ConvexHullBuilder::Positions& positions) : builder(positions) {}
};

JoltGreedyHull::JoltGreedyHull(const JoltPoints& points, int max_vertices)
    : builder_(std::make_unique<Builder>(points.positions)) {
    const char* error = nullptr;
    const auto status = builder_->builder.Initialize(max_vertices, points.tolerance, error);
    result.ok = status == JPH::ConvexHullBuilder::EResult::Success ||
                status == JPH::ConvexHullBuilder::EResult::MaxVerticesReached;
    result.vertices = static_cast<std::size_t>(builder_->builder.GetNumVerticesUsed());
    if (!result.ok) result.message = error ? error : "failed";
}

JoltGreedyHull::~JoltGreedyHull() = default;

double JoltGreedyHull::max_error() const {
    JPH::ConvexHullBuilder::Face* face = nullptr;
    float error = 0, coplanar = 0;
    int point = -1;
    builder_->builder.DetermineMaxError(face, error, point, coplanar);
    return error;
}

}  // namespace hullscope::test
