// The hull a game keeps once it is built: the seed's "final hull". Centroid, vertex positions,
// faces (each by its first half-edge), their planes and the half-edges {vert, next, twin,
// face}, with the narrowest indices that hold the counts: 8-bit when the hull has at most 256
// vertices, faces and half-edges, 16-bit up to 65,536, else 32-bit. Small enough to sit in a
// few cache lines, and still walkable both ways SAT with the Gauss map needs: face -> edges ->
// vertices, and edge -> twin -> the face across.
//
//   CompactHull c = make_compact_hull(hull);    // any finished hull with faces, full or greedy
//   c.visit([](const auto& h) { h.for_each_neighbour(0, [](std::size_t g) { ... }); });
//   query_point(c.planes(), p, c.tolerance());  // hull_queries.hpp
//
// The binary file form (`hull --out x.hull`) is in src/io (compact_hull_io.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <variant>
#include <vector>

#include "hullscope/quickhull.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope {

template <class Index> struct CompactHullOf {
    struct Edge {
        Index vert;  // tail: an index into vertices
        Index next;  // the next half-edge of the same face, counter-clockwise seen from outside
        Index twin;  // the opposite half-edge, in the face across
        Index face;
    };
    static constexpr std::size_t kIndexBytes = sizeof(Index);

    Vec3 centroid;               // of the vertices: inside the hull
    double tolerance = 0;        // of the build that made it: "on the surface" within this
    std::vector<Vec3> vertices;  // positions
    std::vector<Index> face_edge;  // per face: its first half-edge
    std::vector<Plane> planes;     // per face: unit normal pointing outward, offset
    std::vector<Edge> edges;       // grouped by face, each face's in order from its first

    // What a game keeps of it in memory: the arrays and the centroid.
    std::size_t bytes() const {
        return sizeof(Vec3) + vertices.size() * sizeof(Vec3) + planes.size() * (sizeof(Plane) + sizeof(Index)) +
               edges.size() * sizeof(Edge);
    }
    // Face f's vertices (indices into vertices), counter-clockwise seen from outside.
    template <class Visit> void for_each_face_vertex(std::size_t f, Visit&& visit) const {
        const Index first = face_edge[f];
        Index e = first;
        do {
            visit(static_cast<std::size_t>(edges[e].vert));
            e = edges[e].next;
        } while (e != first);
    }
    // The faces across face f's edges, in the same order.
    template <class Visit> void for_each_neighbour(std::size_t f, Visit&& visit) const {
        const Index first = face_edge[f];
        Index e = first;
        do {
            visit(static_cast<std::size_t>(edges[edges[e].twin].face));
            e = edges[e].next;
        } while (e != first);
    }
};

using CompactHull8 = CompactHullOf<std::uint8_t>;
using CompactHull16 = CompactHullOf<std::uint16_t>;
using CompactHull32 = CompactHullOf<std::uint32_t>;

// One of the three widths, chosen by the counts.
class CompactHull {
public:
    using Any = std::variant<CompactHull8, CompactHull16, CompactHull32>;
    explicit CompactHull(Any hull) : any_(std::move(hull)) {}

    template <class F> decltype(auto) visit(F&& f) const { return std::visit(std::forward<F>(f), any_); }
    const Any& any() const { return any_; }

    int index_bytes() const {
        return visit([](const auto& h) { return static_cast<int>(h.kIndexBytes); });
    }
    std::size_t bytes() const {
        return visit([](const auto& h) { return h.bytes(); });
    }
    // The same hull with 32-bit indices, for comparison.
    std::size_t bytes_with_32_bit_indices() const {
        return visit([](const auto& h) {
            return sizeof(Vec3) + h.vertices.size() * sizeof(Vec3) + h.planes.size() * (sizeof(Plane) + 4) +
                   h.edges.size() * 16;
        });
    }
    std::span<const Plane> planes() const {
        return visit([](const auto& h) { return std::span<const Plane>(h.planes); });
    }
    std::span<const Vec3> vertices() const {
        return visit([](const auto& h) { return std::span<const Vec3>(h.vertices); });
    }
    Vec3 centroid() const {
        return visit([](const auto& h) { return h.centroid; });
    }
    double tolerance() const {
        return visit([](const auto& h) { return h.tolerance; });
    }
    std::size_t face_count() const { return planes().size(); }
    std::size_t edge_count() const {  // half-edges
        return visit([](const auto& h) { return h.edges.size(); });
    }

private:
    Any any_;
};

// The narrowest width that holds every index of a hull with these counts: 1, 2 or 4 bytes.
int compact_index_bytes(std::size_t vertices, std::size_t faces, std::size_t half_edges);

// A finished hull (full or greedy) made compact. Throws std::invalid_argument when it has no
// faces (a segment or a point: nothing to keep but its vertices).
CompactHull make_compact_hull(const Hull& hull);

// Back to a Hull: positions, faces with their planes, half-edges; the vertices' input indices
// are 0, 1, ... (the compact hull keeps positions only).
Hull to_hull(const CompactHull& compact);

}  // namespace hullscope
