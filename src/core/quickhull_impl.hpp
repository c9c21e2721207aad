// The 3-D builder's state, and its steps grouped by the file that defines them. Internal to the
// core: QuickHull3D (quickhull.hpp) is its only user.
//
//   initial_simplex.cpp    checks the input, derives the tolerance, finds the extreme points
//                          that decide the dimension, builds the tetrahedron
//   quickhull.cpp          one iteration (extreme point, visible faces, horizon), the end of a
//                          run, the hull written out, the public methods
//   mesh_surgery.cpp       faces made, joined and cut: the cone, merges, degree-two vertices
//   face_merging.cpp       which new faces are merged, and why: inverted, concave, coplanar
//   point_distribution.cpp which face's list each point goes to (the hottest loop)
//   lower_dimension.cpp    coincident, collinear and coplanar inputs, and their messages
//   greedy_stop.cpp        a greedy build's end: the points left outside and their distances
//   editable_hull.cpp      a finished run taken up again: points added, located, dropped
//   vertex_removal.cpp     a vertex taken out of a finished run, only its hole closed
//   narration.cpp          every event (Narrator)
//
// Structure follows the seed (Randy Gaul, "Convex Hull Generation with Quick Hull") and the
// merging scheme of John Lloyd's QuickHull3D. Nothing is allocated for events unless a listener
// is attached.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "conflict_lists.hpp"
#include "face_queue.hpp"
#include "farthest_plane.hpp"
#include "hullscope/mesh.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/vec3.hpp"
#include "narration.hpp"
#include "point_grid.hpp"

namespace hullscope {

struct QuickHull3D::Impl {
    // ---- the run --------------------------------------------------------------------------
    std::span<const Vec3> pts;
    double eps = 0;
    Vec3 reference;  // interior: the average of the initial simplex
    HullStatus status = HullStatus::Ok;
    std::string message;
    int dimension = 3;
    int iteration = 0;
    bool finished = false;
    int merges = 0, repairs = 0;
    detail::Narrator narrate;

    // ---- a greedy build (greedy_stop.cpp) -------------------------------------------------
    int max_vertices = 0;  // > 0: stop at this many vertices
    HullStop stop = HullStop::Complete;
    int outside_points = 0;  // left outside at a vertex limit, and the farthest of them
    double max_error = 0;
    int max_error_point = kNone;

    // ---- lower-dimensional inputs (lower_dimension.cpp) -----------------------------------
    // The hull's vertices (the polygon counter-clockwise seen from flat_normal), and what
    // decided the dimension.
    Fallback fallback = Fallback::None;
    std::vector<int> flat;
    Vec3 flat_normal{};
    int dropped_axis = -1;
    // The farthest pair's distance, the farthest point's from their line, from their plane.
    double extents[3] = {0, 0, 0};
    double thin_slab_tolerance = 0;  // > 0: the derived tolerance, before a thin slab raised it
    static constexpr double kThinSlab = 32;

    // ---- the mesh (mesh_surgery.cpp) ------------------------------------------------------
    HalfEdgeMesh mesh;
    int next_face_id = 0;
    // Per face slot: what the running sum in Face::area_vector has rounded off. Kept for
    // polygons only (see rounded_off_of), so that making a face costs nothing more.
    std::vector<Vec3> area_rounded_off;
    std::vector<int> cone_outer;  // per horizon edge: its tail, its head, the edge across it
    // What the merge in progress did besides joining two faces: the vertices that left the hull,
    // and the ids of the triangles it absorbed as well.
    std::vector<int> merge_removed, merge_also_absorbed;

    // ---- conflict lists and their distribution (point_distribution.cpp) -------------------
    detail::ConflictLists lists;  // indexed by Face::conflict and Face::coplanar
    detail::FaceQueue queue;      // faces with outside points
    std::vector<int> orphans;     // single points to sort again: dropped by a refitted face, or merged away
    static constexpr std::uint8_t kRequeues = 3;
    std::vector<std::uint8_t> requeued;  // per point: times merged away and sorted again
    std::vector<int> refit_scratch;
    struct Lifted {
        int face;
        double distance;
        int point;
    };
    std::vector<int> beside, beside_new;
    std::vector<Lifted> lifted;
    // The counting sort's scratch (see distribute).
    std::vector<int> cand_count, cand_best_at;
    std::vector<double> cand_best;
    std::vector<detail::PointList*> cand_list;
    std::vector<int*> cand_out;
    detail::PlaneSet plane_set;  // the candidates' planes, arranged for farthest_plane
    int interior_sink = 0;
    detail::Scratch<int> target;  // per point being distributed: its slot

    // ---- one iteration (quickhull.cpp) ----------------------------------------------------
    std::vector<int> visible, stack, new_faces, horizon;  // horizon: half-edges of visible faces
    std::vector<int> horizon_tails;
    std::vector<double> visible_dist;
    int visit_stamp = 0;
    bool shallow_horizon = false;  // a horizon edge joins two faces at a small sine (see shallow)

    // initial_simplex.cpp
    HullStatus start(std::span<const Vec3> points, const HullOptions& options, HullListener* listener);
    struct AxisExtremes;
    bool accept_input(AxisExtremes& axes);
    HullStatus find_simplex(const AxisExtremes& axes, const HullOptions& options);
    HullStatus build_simplex(const int (&simplex)[4], bool d_above_base, int input_dimension);
    HullStatus refuse(HullStatus s, int dim, std::string why);
    // What the search found, as the narrator is told it (inline: a run without a listener only
    // fills it).
    detail::DimensionFacts dimension_facts(int dim, Fallback fb, std::span<const int> extremes,
                                           int input_dimension) const {
        return {dim, input_dimension, fb, dropped_axis, flat_normal, {extremes, extents[0], extents[1], extents[2], eps}};
    }

    // quickhull.cpp
    bool step();
    void find_visible(int start_face, Vec3 p);
    bool find_horizon(Vec3 p);
    bool horizon_is_simple();
    void finish();
    void fail(const std::string& why);
    // The hull's vertices between iterations, by Euler's formula from the live slots.
    int live_vertices() const {
        const auto faces = static_cast<int>(mesh.faces.size() - mesh.free_faces.size());
        const auto half_edges = static_cast<int>(mesh.edges.size() - mesh.free_edges.size());
        return half_edges / 2 - faces + 2;
    }

    // greedy_stop.cpp
    void measure_points_left_outside(std::vector<int>& points, std::vector<int>& face_ids);
    double distance_to_hull(int face, Vec3 p, double floor);
    double distance_to_polygon(int face, Vec3 p) const;
    void reset();
    Hull make_hull(bool consume);
    void release_working_memory();
    int id_of(int slot) const { return slot == kNone ? kNone : mesh.faces[slot].id; }

    // mesh_surgery.cpp
    int add_face(std::span<const int> loop);
    void compute_plane(int f);
    Vec3 rounded_off_of(int f) const;
    void add_area(int f, const Vec3& part, const Vec3& part_rounded_off);
    void delete_faces(std::span<const int> faces);
    void build_cone(int ep, Vec3 apex);
    bool merge(int f, int e, MergeReason reason, MergeRule rule, double measured);
    bool remove_redundant_vertices(int f);
    void fix_degree_two(int f, int a, int b, int h);
    double plane_error(int f, const Plane& plane) const;
    bool absorb_flat_triangle(int f, int b, int h);
    // Of two faces about to merge, the one whose plane a coplanar merge keeps and the other is
    // judged against: the larger, and g on equal areas.
    bool first_is_larger(int f, int g) const { return mesh.faces[f].area > mesh.faces[g].area; }

    // face_merging.cpp
    enum class MergeTest { AgainstLarger, Either };
    void repair_inverted();
    void merge_new_faces();
    bool merge_adjacent(int f, MergeTest test);
    std::pair<double, double> corner_range(int f, const Plane& plane) const;
    double union_error(int f, int g);
    std::vector<int> union_corners;  // union_error's scratch

    // point_distribution.cpp
    template <class Visit> void distribute(Visit&& visit, std::size_t expected, std::span<const int> candidates);
    void distribute_remaining(const int (&simplex)[4], std::span<const int> faces);
    void reassign_orphans();
    void requeue_merged_vertices();
    void refit_lists(int h);
    void push_outside(Face& hf, int p, double d);
    void recheck_coplanar_beside_cone();
    void find_coplanar_beside_cone();
    void lift_coplanar_points(int g);
    void queue_face(int slot, std::size_t points) { queue.push(slot, mesh.faces[slot], points); }
    static constexpr double kShallowCos = 1 - 1e-9;  // sines under about 4.5e-5
    bool shallow(int f, int g) const {  // planes meeting at a small sine
        return std::fabs(dot(mesh.faces[f].plane.normal, mesh.faces[g].plane.normal)) > kShallowCos;
    }

    // editable_hull.cpp: a finished 3-D run taken up again by an edit
    void points_grew(std::span<const Vec3> points);  // the same points and more, maybe moved
    int farthest_live_face(Vec3 p, double& distance) const;  // kNone when there is no face
    int locate(Vec3 p, double& distance);  // the face an added point goes to; kNone: inside
    Vec3 centre{0, 0, 0};   // prepare_edits: the middle of the hull, where the cells and the ball are about
    double inscribed = -1;  // the radius of a ball about `centre` inside every plane (<= 0: none known)
    int walk_hint = kNone;  // the face the last walk of locate() ended on
    static constexpr int kDirectionSide = 16, kDirectionCells = 6 * kDirectionSide * kDirectionSide;
    static int direction_cell(Vec3 d);  // cells of directions about the centre
    void index_directions();            // a live face for each cell, where walks start
    void prepare_edits();               // after a full build: index_directions, the grid
    std::vector<int> direction_faces;   // per cell: a face (maybe dead since) that way
    void take_point(int p);       // an added point sorted: outside (its face queued), coplanar or interior
    void drop_coplanar(int p);    // p leaves the coplanar list that holds it, if one does
    void resume() { finished = false; }

    // vertex_removal.cpp: a vertex taken out of a finished 3-D run, only its hole closed.
    // lid_builder makes the small hull that gives the lid. False: the hull must be rebuilt.
    bool remove_vertex(int v, QuickHull3D& lid_builder);
    void forget_point(int p);  // p left the set (its index stays in pts until a rebuild)
    int edge_leaving(int p);   // a half-edge whose tail is p, kNone when p is no vertex
    bool find_star(int v);
    bool find_lid(int v, QuickHull3D& lid_builder);
    static constexpr int kSmallLink = 9;  // links of up to this many corners: small_lid
    bool small_lid(int v);
    bool built_lid(int v, QuickHull3D& lid_builder);
    bool stitch_lid(int n);
    void gather_under_star(int v);
    void replace_star_with_lid();
    std::vector<int> star, star_ids, link_outer, link_corners, corners, lid_triangles, lid_twins, nearby, under;
    std::vector<Vec3> lid_points;
    struct LidEdge {  // a lid triangle's edge a -> b (the link's corners numbered in order)
        int a, b, triangle, corner;
    };
    std::vector<LidEdge> lid_edges;
    std::vector<Plane> lid_planes;
    std::vector<int> point_mark;  // per point: point_stamp when marked
    int point_stamp = 0;
    std::vector<int> edge_hint;         // per point: an edge that left it when last looked at
    bool hints_complete = false;        // every vertex has a hint (kNone: not a vertex)
    std::vector<std::uint8_t> gone;     // per point: removed from the set
    detail::PointGrid grid;             // the points, for removals (made by prepare_edits)

    // lower_dimension.cpp
    HullStatus fall_back(int dim, Fallback fb, std::span<const int> extremes, int input_dimension,
                         std::string why);
    HullStatus point_hull(std::span<const int> pair, int input_dimension);
    HullStatus segment_hull(int a, int b, int c, int input_dimension);
    HullStatus polygon_hull(std::span<const int> simplex, Vec3 normal, int input_dimension);
    std::string polygon_message(Fallback fb) const;
    std::string raised_tolerance_note() const;
    void flat_hull(Hull& h) const;
    Plane flat_plane() const;
};

}  // namespace hullscope
