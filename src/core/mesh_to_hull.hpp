// The finished mesh written out as a Hull's vertices, faces and half-edges. Internal to the core.
#pragma once

#include <span>

#include "hullscope/mesh.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::detail {

// Fills hull.vertices, positions, faces and edges from the live faces of `mesh`: vertices in
// ascending input order, faces in slot order, each face's half-edges consecutive in its loop's
// order. With `consume`, the mesh is handed back as it is read and left empty: its face and
// half-edge arrays are each read once, front to back, and the pages read are returned to the
// kernel as the hull is written, so that the mesh and the hull are never both held whole (the
// arrays keep their capacity, for the next run, but not their memory).
void mesh_to_hull(HalfEdgeMesh& mesh, std::span<const Vec3> points, bool consume, Hull& hull);

}  // namespace hullscope::detail
