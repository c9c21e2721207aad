#include "mesh_to_hull.hpp"

#include <utility>

namespace hullscope::detail {

void mesh_to_hull(HalfEdgeMesh& mesh, std::span<const Vec3> points, bool consume, Hull& hull) {
    const auto& edges = mesh.edges;
    const auto& faces = mesh.faces;
    // Each point's vertex number (kNone: not a vertex), ascending with the input index.
    BigVector<int> vertex_of(points.size(), kNone);
    for (const HalfEdge& e : edges)
        if (e.face != kNone) vertex_of[e.vert] = 0;
    for (std::size_t p = 0; p < points.size(); ++p)
        if (vertex_of[p] == 0) {
            vertex_of[p] = static_cast<int>(hull.vertices.size());
            hull.vertices.push_back(static_cast<int>(p));
        }
    // Compact ids for faces and half-edges, in face order.
    BigVector<int> face_id(faces.size(), kNone), edge_id(edges.size(), kNone);
    int face_count = 0, edge_count = 0;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        if (faces[f].state != FaceState::Live) continue;
        face_id[f] = face_count++;
        int e = faces[f].edge;
        do { edge_id[e] = edge_count++; e = edges[e].next; } while (e != faces[f].edge);
    }

    hull.faces.reserve(static_cast<std::size_t>(face_count));
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const Face& face = faces[f];
        if (face.state == FaceState::Live) {
            HullFace out;
            out.plane = face.plane;
            int e = face.edge;
            do { out.vertices.push_back(vertex_of[edges[e].vert]); e = edges[e].next; } while (e != face.edge);
            hull.faces.push_back(std::move(out));
        }
        if (consume) mesh.faces.forget_front(f + 1);
    }
    hull.edges.resize(static_cast<std::size_t>(edge_count));
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const HalfEdge& he = edges[e];
        if (edge_id[e] != kNone)
            hull.edges[static_cast<std::size_t>(edge_id[e])] = {vertex_of[he.vert], edge_id[he.next], edge_id[he.twin],
                                                                 face_id[he.face]};
        if (consume) mesh.edges.forget_front(e + 1);
    }
    if (consume) mesh.clear();  // the arrays keep their capacity, not their pages

    hull.positions.reserve(hull.vertices.size());
    for (int p : hull.vertices) hull.positions.push_back(points[p]);
}

}  // namespace hullscope::detail
