// CGAL's dynamic hull (cgal_dynamic_hull.hpp): the only file that includes CGAL.
#include "cgal_dynamic_hull.hpp"

#include <iterator>
#include <utility>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace hullscope::test {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;  // info: the id
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
using Point = Delaunay::Point;

Point to_point(Vec3 p) { return {p.x, p.y, p.z}; }

}  // namespace

struct CgalDynamicHull::Impl {
    Delaunay dt;
    std::vector<Delaunay::Vertex_handle> by_id;  // a default handle once removed
};

CgalDynamicHull::CgalDynamicHull(std::span<const Vec3> points) : impl_(std::make_unique<Impl>()) {
    std::vector<std::pair<Point, int>> with_ids;
    with_ids.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) with_ids.emplace_back(to_point(points[i]), static_cast<int>(i));
    impl_->dt.insert(with_ids.begin(), with_ids.end());
    impl_->by_id.assign(points.size(), Delaunay::Vertex_handle());
    for (auto v = impl_->dt.finite_vertices_begin(); v != impl_->dt.finite_vertices_end(); ++v)
        impl_->by_id[static_cast<std::size_t>(v->info())] = v;
}

CgalDynamicHull::~CgalDynamicHull() = default;

int CgalDynamicHull::insert(Vec3 p) {
    // A point equal to a vertex's would come back as that vertex; the benchmark's random points
    // never are.
    const int id = static_cast<int>(impl_->by_id.size());
    const Delaunay::Vertex_handle v = impl_->dt.insert(to_point(p));
    v->info() = id;
    impl_->by_id.push_back(v);
    return id;
}

bool CgalDynamicHull::remove(int id) {
    if (id < 0 || id >= static_cast<int>(impl_->by_id.size())) return false;
    Delaunay::Vertex_handle& v = impl_->by_id[static_cast<std::size_t>(id)];
    if (v == Delaunay::Vertex_handle()) return false;
    impl_->dt.remove(v);
    v = Delaunay::Vertex_handle();
    return true;
}

int CgalDynamicHull::move(int id, Vec3 p) { return remove(id) ? insert(p) : -1; }

std::vector<int> CgalDynamicHull::hull_vertices() const {
    std::vector<Delaunay::Vertex_handle> adjacent;
    impl_->dt.adjacent_vertices(impl_->dt.infinite_vertex(), std::back_inserter(adjacent));
    std::vector<int> ids;
    ids.reserve(adjacent.size());
    for (const Delaunay::Vertex_handle& v : adjacent) ids.push_back(v->info());
    return ids;
}

int CgalDynamicHull::hull_vertex_count() const {
    return static_cast<int>(impl_->dt.degree(impl_->dt.infinite_vertex()));
}

int CgalDynamicHull::point_count() const { return static_cast<int>(impl_->dt.number_of_vertices()); }

std::vector<Vec3> CgalDynamicHull::points() const {
    std::vector<Vec3> out;
    out.reserve(impl_->dt.number_of_vertices());
    for (auto v = impl_->dt.finite_vertices_begin(); v != impl_->dt.finite_vertices_end(); ++v)
        out.push_back({v->point().x(), v->point().y(), v->point().z()});
    return out;
}

}  // namespace hullscope::test
