// The properties every convex hull must have, as the seed lists them, checked on any hull with
// faces: one of ours, a compact one read back, or a user's OFF. Written apart from the builder's
// validator (validate.hpp), which checks a run against its input points; this one has only the
// hull.
//
//   closed     every half-edge has a twin that runs the other way, in another face; V - E + F = 2
//   behind     every vertex on or behind every face's plane (within the limit)
//   rays       random rays through the hull enter it once and leave it once
//   outward    every face's normal points away from the centre of mass (the vertices' mean)
//   apart      neighbouring normals point away from each other: (n_f - n_g) . (c_f - c_g) > 0
//              for faces f and g across an edge, c their centroids (a convex edge)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hullscope/quickhull.hpp"

namespace hullscope {

struct PropertyFinding {
    std::string property;  // closed, behind, rays, outward, apart
    std::string detail;    // one sentence naming the face, edge, vertex or ray
    int face = -1;
    int vertex = -1;       // index into Hull::positions
    double distance = 0;   // behind: how far above the plane; apart: the product
};

struct PropertyReport {
    std::vector<PropertyFinding> findings;  // at most max_findings
    std::size_t rays = 0;                   // rays shot
    // A flat hull (a polygon as two faces back to back): only closed and behind apply; it has
    // no inside for rays, nor a centre off its plane.
    bool flat = false;
    bool ok() const { return findings.empty(); }
};

struct PropertyOptions {
    double limit = -1;            // distance allowed above a plane; < 0: 4 x the hull's tolerance
    std::size_t rays = 1000;
    std::uint64_t seed = 1;       // of the rays: the same seed, the same rays
    std::size_t max_findings = 20;
};

// The hull's faces, planes and half-edges (Hull::edges) as they are; a face needs 3 vertices.
PropertyReport check_hull_properties(const Hull& hull, const PropertyOptions& options = {});

// A hull from a polygon mesh (a user's OFF or OBJ): its half-edges paired by their end points
// (an edge without a partner, or used twice the same way, keeps twin -1 for the checks to
// name), each face's plane by Newell's normal through its vertices' mean.
Hull hull_from_polygons(std::vector<Vec3> positions, const std::vector<std::vector<int>>& faces);

}  // namespace hullscope
