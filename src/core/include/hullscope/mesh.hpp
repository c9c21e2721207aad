// Half-edge mesh of the hull under construction, in flat arrays with index references.
//
// Face and half-edge slots are recycled through free lists, which keeps the working set small
// and hot in cache; each face also carries an `id` that is never reused within a run, and that
// id is what the event stream names. A half-edge runs from its `vert` (tail) to next's `vert`.
#pragma once

#include <cstdint>
#include <vector>

#include "hullscope/big_memory.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

inline constexpr int kNone = -1;

struct HalfEdge {
    int vert = kNone;  // input index of the tail point
    int next = kNone;
    int prev = kNone;
    int twin = kNone;
    int face = kNone;  // kNone for a free slot
};

enum class FaceState : std::uint8_t { Live, Visible, Merged };

// Two cache lines: the walk over the mesh (plane, visit, state, edge) reads only the first.
// On a 10^5-point sphere the faces fill 25 MB, and each face the walk looked at cost three
// cache lines when these fields were spread over the struct.
struct alignas(64) Face {
    Plane plane;          // unit normal pointing outward
    int edge = kNone;     // any half-edge of the polygon
    int visit = 0;        // walk stamp, private to the builder
    int id = kNone;       // unique within the run (slots are reused, ids are not)
    int conflict = kNone; // index of its conflict list (outside points) in the pool, or kNone
    int coplanar = kNone; // index of its list of points within tolerance of its plane
    int farthest = kNone; // position of the farthest point in that list
    int created = 0;      // iteration that made it (0: the initial simplex), for the viewer
    FaceState state = FaceState::Live;
    bool flagged = false; // seen non-convex during the first merge pass
    Vec3 centroid;        // of the polygon's vertices
    Vec3 area_vector;     // twice the area along the normal (Newell's vector); of a merged
                          // face, the rounded sum of its parts' (the builder keeps the rest)
    double area = 0;
    double farthest_distance = 0;
};
static_assert(sizeof(Face) == 128);

struct HalfEdgeMesh {
    MeshArray<HalfEdge> edges;  // pages of their own (big_memory.hpp)
    MeshArray<Face> faces;
    std::vector<int> free_edges;
    std::vector<int> free_faces;

    int new_edge() {
        if (!free_edges.empty()) {
            int e = free_edges.back();
            free_edges.pop_back();
            return e;
        }
        edges.emplace_back();
        return static_cast<int>(edges.size()) - 1;
    }
    void free_edge(int e) {
        edges[e] = HalfEdge{};
        free_edges.push_back(e);
    }
    int new_face() {
        if (!free_faces.empty()) {
            int f = free_faces.back();
            free_faces.pop_back();
            faces[f] = Face{};
            return f;
        }
        faces.emplace_back();
        return static_cast<int>(faces.size()) - 1;
    }
    int tail(int e) const { return edges[e].vert; }
    int head(int e) const { return edges[edges[e].next].vert; }
    int twin_face(int e) const { return edges[edges[e].twin].face; }
    bool alive(int f) const { return faces[f].state == FaceState::Live; }
    // Slot f holds a face of the hull: live, with its loop (a freed slot keeps its state until
    // it is reused, and a new Face{} reads Live).
    bool in_hull(int f) const { return faces[f].state == FaceState::Live && faces[f].edge != kNone; }
    int vertex_count(int f) const {
        int n = 0, e = faces[f].edge;
        do { ++n; e = edges[e].next; } while (e != faces[f].edge);
        return n;
    }
    void clear() { edges.clear(); faces.clear(); free_edges.clear(); free_faces.clear(); }
};

}  // namespace hullscope
