// A finished hull made compact, and back.

#include "hullscope/compact_hull.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hullscope {

namespace {

template <class Index> CompactHullOf<Index> compact(const Hull& hull) {
    CompactHullOf<Index> c;
    c.tolerance = hull.tolerance;
    c.vertices = hull.positions;
    Vec3 sum;
    for (const Vec3& p : hull.positions) sum += p;
    c.centroid = sum * (1.0 / static_cast<double>(hull.positions.size()));
    c.planes.reserve(hull.faces.size());
    for (const HullFace& f : hull.faces) c.planes.push_back(f.plane);
    c.face_edge.assign(hull.faces.size(), 0);
    std::vector<char> seen(hull.faces.size(), 0);
    c.edges.reserve(hull.edges.size());
    for (std::size_t e = 0; e < hull.edges.size(); ++e) {
        const HullEdge& he = hull.edges[e];
        // mesh_to_hull writes each face's edges together, from the one at its first vertex.
        if (!seen[static_cast<std::size_t>(he.face)]) {
            seen[static_cast<std::size_t>(he.face)] = 1;
            c.face_edge[static_cast<std::size_t>(he.face)] = static_cast<Index>(e);
        }
        c.edges.push_back({static_cast<Index>(he.vert), static_cast<Index>(he.next), static_cast<Index>(he.twin),
                           static_cast<Index>(he.face)});
    }
    return c;
}

}  // namespace

int compact_index_bytes(std::size_t vertices, std::size_t faces, std::size_t half_edges) {
    const std::size_t most = std::max({vertices, faces, half_edges});
    return most <= 256 ? 1 : most <= 65536 ? 2 : 4;
}

CompactHull make_compact_hull(const Hull& hull) {
    if (hull.faces.empty() || hull.edges.empty() || hull.positions.empty())
        throw std::invalid_argument("the hull has no faces (" + std::to_string(hull.positions.size()) +
                                    " vertices, a segment or a point): a compact hull keeps faces");
    switch (compact_index_bytes(hull.positions.size(), hull.faces.size(), hull.edges.size())) {
        case 1: return CompactHull(compact<std::uint8_t>(hull));
        case 2: return CompactHull(compact<std::uint16_t>(hull));
        default: return CompactHull(compact<std::uint32_t>(hull));
    }
}

Hull to_hull(const CompactHull& compact_hull) {
    return compact_hull.visit([](const auto& c) {
        Hull h;
        h.tolerance = c.tolerance;
        h.positions = c.vertices;
        for (std::size_t v = 0; v < c.vertices.size(); ++v) h.vertices.push_back(static_cast<int>(v));
        h.faces.resize(c.planes.size());
        for (std::size_t f = 0; f < c.planes.size(); ++f) {
            h.faces[f].plane = c.planes[f];
            c.for_each_face_vertex(f, [&](std::size_t v) { h.faces[f].vertices.push_back(static_cast<int>(v)); });
        }
        for (const auto& e : c.edges)
            h.edges.push_back({static_cast<int>(e.vert), static_cast<int>(e.next), static_cast<int>(e.twin),
                               static_cast<int>(e.face)});
        return h;
    });
}

}  // namespace hullscope
