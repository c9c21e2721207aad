// Polygon meshes read from OFF and OBJ files: vertices and faces, so that a hull made by other
// code can be checked (`hullscope validate`). The point readers (point_io.hpp) skip faces.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope {

struct PolygonMesh {
    std::vector<Vec3> positions;
    std::vector<std::vector<int>> faces;  // indices into positions, 0-based
};

// OFF ("OFF" or a variant such as COFF, then "nv nf ne", nv vertex lines whose first three
// numbers are x y z, nf face lines "k i0 ... ik-1" with anything after the indices ignored) or
// OBJ ("v x y z", "f a b c ..." with a, a/t, a/t/n or a//n, 1-based or negative relative;
// every other line ignored). Throws ReadError naming FILE:LINE and the problem: a number that
// is not one, a coordinate not finite, an index out of range, a face of fewer than 3 vertices,
// counts that do not match the body.
PolygonMesh parse_polygon_mesh(std::string_view text, const std::string& source, bool obj);
// By extension: .obj is OBJ, anything else OFF.
PolygonMesh read_polygon_mesh(const std::string& path);

}  // namespace hullscope
