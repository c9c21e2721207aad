// CGAL 5.5's dynamic convex hull, for bench_edit's CGAL columns: a
// CGAL::Delaunay_triangulation_3 of Exact_predicates_inexact_constructions_kernel, whose hull
// vertices are the vertices adjacent to its infinite vertex. Points are added and removed one
// at a time (insert, remove); a move is a removal and an insert. The CGAL headers are seen by
// cgal_dynamic_hull.cpp alone, so that only that file pays their compile time; this one names
// nothing of CGAL.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope::test {

class CgalDynamicHull {
public:
    // The triangulation of points (ids 0..n-1), inserted at once (CGAL sorts them spatially).
    explicit CgalDynamicHull(std::span<const Vec3> points);
    ~CgalDynamicHull();
    CgalDynamicHull(const CgalDynamicHull&) = delete;
    CgalDynamicHull& operator=(const CgalDynamicHull&) = delete;

    int insert(Vec3 p);   // the point's id: the next free one (ids are never reused)
    bool remove(int id);  // false when there is no point `id`
    int move(int id, Vec3 p);  // remove(id), then insert(p); -1 when there is no point `id`

    std::vector<int> hull_vertices() const;  // ids of the vertices adjacent to the infinite vertex
    int hull_vertex_count() const;
    int point_count() const;  // the triangulation's finite vertices
    std::vector<Vec3> points() const;  // their positions

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hullscope::test
