// The instrumented 3-D QuickHull.
//
// Any input goes in: one whose points span less than three dimensions (within the tolerance)
// is found while the initial simplex is chosen and falls back, reported in Hull::fallback and
// the first event: coplanar points get their 2-D hull (QuickHull2D) in that plane, collinear
// points their two end points, coincident points one.
//
//   QuickHull3D qh;
//   Hull hull = qh.build(points);              // no listener: nothing is recorded
//   EventLog log; qh.build(points, {}, &log);  // every step narrated
//
// Or step by step (what --check does): start(), then step() until it returns false, then hull().
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/mesh.hpp"
#include "hullscope/quickhull2d.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

// The largest coordinate magnitude of an input must lie in this range (or be 0) for a build:
// beyond it plane normals, whose squared lengths go as the fourth power of the coordinates,
// overflow or vanish in double precision. QuickHull3D::start() refuses other inputs, and the
// trace reader traces that claim a build of them.
constexpr double kMaxCoordinateMagnitude = 1e70, kMinCoordinateMagnitude = 1e-70;

struct HullOptions {
    // Distance below which a point counts as on a plane. <= 0: derived from the data,
    // 3 * (max|x| + max|y| + max|z|) * DBL_EPSILON.
    double tolerance = 0;
    // 2 for a 2-D input (points read with z = 0): its 2-D hull is the run, not a fall-back.
    int input_dimension = 3;
    // > 0: a greedy hull of at most this many vertices (at least 4). Each iteration then takes
    // the point farthest above its face over the whole hull, and the run stops once the hull has
    // max_vertices vertices; what is still outside is left outside (Hull::outside_points).
    // 3-D runs only: a flat input's polygon is complete whatever the limit.
    int max_vertices = 0;
};

// Why a build ended.
enum class HullStop : std::uint8_t {
    Complete,     // no point is outside the hull
    VertexLimit,  // HullOptions::max_vertices reached, points left outside
};

enum class HullStatus : std::uint8_t {
    Ok,
    TooFewPoints,  // no input points
    Invalid,       // NaN or infinite coordinates
    Failed,        // the mesh could not be kept consistent (reported, never silent)
};

struct HullFace {
    std::vector<int> vertices;  // indices into Hull::vertices, CCW seen from outside
    Plane plane;
};

struct HullEdge {         // a compact half-edge of the output
    int vert = kNone;     // index into Hull::vertices (tail)
    int next = kNone, twin = kNone, face = kNone;
};

struct Hull {
    HullStatus status = HullStatus::Ok;
    std::string message;     // one plain sentence when status != Ok
    int dimension = 3;       // affine dimension found (0..3)
    // What was done about a lower dimension. Polygon: the 2-D hull in its plane, written as two
    // faces (front counter-clockwise seen from the plane's normal, back reversed). Segment: the
    // two end points as the vertices, no faces. Point: one vertex, no faces. A 2-D input's
    // polygon has fallback None and the same two faces, in the plane z = 0.
    Fallback fallback = Fallback::None;
    // The extents that decided the dimension: the farthest pair's distance, the farthest
    // point's from their line, the farthest point's from their plane (0 when not reached).
    double extents[3] = {0, 0, 0};
    int dropped_axis = -1;   // 2-D hulls: the coordinate axis the 2-D run projected along
    std::vector<int> vertices;    // input index of each hull vertex, ascending
    std::vector<Vec3> positions;  // coordinates of each hull vertex
    std::vector<HullFace> faces;
    std::vector<HullEdge> edges;
    double tolerance = 0;
    // > 0: the tolerance derived from the data, which the build raised to `tolerance` (a slab
    // too thin for a reliable 3-D hull; Hull::message says so).
    double tolerance_raised_from = 0;
    int iterations = 0;
    int merges = 0;
    int inverted_repairs = 0;
    HullStop stop = HullStop::Complete;
    // A greedy hull's error: how many input points it leaves outside (more than the tolerance
    // above a face), and the largest Euclidean distance of one of them to the hull, with its
    // input index (-1 when none is outside).
    int outside_points = 0;
    double max_error = 0;
    int max_error_point = -1;
    std::size_t edge_count() const { return edges.size() / 2; }
};

class QuickHull3D {
public:
    QuickHull3D();
    ~QuickHull3D();
    QuickHull3D(const QuickHull3D&) = delete;
    QuickHull3D& operator=(const QuickHull3D&) = delete;

    Hull build(std::span<const Vec3> points, const HullOptions& options = {},
               HullListener* listener = nullptr);

    // Step-wise use. The points must outlive the steps.
    HullStatus start(std::span<const Vec3> points, const HullOptions& options = {},
                     HullListener* listener = nullptr);
    bool step();  // one iteration; false when no outside point is left (or on failure)
    Hull hull() const;

    // State between steps, for the validator and the viewer.
    const HalfEdgeMesh& mesh() const;
    std::span<const Vec3> points() const;
    double tolerance() const;
    int iteration() const;
    HullStatus status() const;
    // The conflict list of a live face (input indices), empty when none.
    std::vector<int> conflict_points(int face) const;
    // The interior reference point (average of the initial simplex).
    Vec3 reference_point() const;

private:
    friend class EditableHull;  // takes a finished run up again (editable_hull.hpp)
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The tolerance the builder derives from the data when none is given.
double derived_tolerance(std::span<const Vec3> points);

const char* hull_status_name(HullStatus status);
const char* hull_stop_name(HullStop stop);  // "complete", "vertex_limit"

}  // namespace hullscope
