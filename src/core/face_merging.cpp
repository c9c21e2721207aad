// Which of the new faces are merged, and why. After each cone is built, a new face whose plane
// cannot be trusted (inverted or flat) is merged first; then new faces are merged with
// neighbours that are coplanar or concave within the tolerance, first judged against the larger
// face (a pair coplanar by its centroids by its corners as well), then against either, so the
// hull stays convex and its faces become true polygons (the scheme of John Lloyd's
// QuickHull3D). The joining itself is mesh surgery (mesh_surgery.cpp).

#include <algorithm>
#include <cmath>
#include <string>

#include "face_geometry.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

// A new face whose normal does not point away from the interior reference point, or that
// is flat within tolerance (its height over its longest edge), has no trustworthy plane. It
// is merged across its longest edge: into the old face when the apex lies on the horizon
// edge's line, into the next cone face when the horizon edge itself is tiny (an apex next to
// a near-duplicate of a horizon vertex).
void QuickHull3D::Impl::repair_inverted() {
    for (int f : new_faces) {
        Face& face = mesh.faces[f];
        if (face.state != FaceState::Live) continue;
        int longest = face.edge;
        // Compared squared: one square root a face, not one an edge, and two lengths whose
        // roots round to the same double are still told apart.
        double longest_squared = 0;
        int e = face.edge;
        do {
            double squared = length_squared(pts[mesh.head(e)] - pts[mesh.tail(e)]);
            if (squared > longest_squared) { longest_squared = squared; longest = e; }
            e = mesh.edges[e].next;
        } while (e != face.edge);
        const double longest_length = std::sqrt(longest_squared);
        double height = longest_length > 0 ? 2 * face.area / longest_length : 0;
        double ref_distance = face.plane.distance(reference);
        if (ref_distance < 0 && height > eps) continue;
        narrate.inverted_face_found(mesh, f, reference, ref_distance, mesh.twin_face(longest));
        ++repairs;
        if (!merge(f, longest, MergeReason::Inverted, MergeRule::Repair, ref_distance) && !finished)
            fail("inverted face " + std::to_string(face.id) + " cannot be merged across its longest edge");
        if (finished) return;
    }
}

void QuickHull3D::Impl::merge_new_faces() {
    for (int f : new_faces)
        while (mesh.faces[f].state == FaceState::Live && merge_adjacent(f, MergeTest::AgainstLarger))
            if (finished) return;
    for (int f : new_faces) {
        if (mesh.faces[f].state != FaceState::Live || !mesh.faces[f].flagged) continue;
        while (mesh.faces[f].state == FaceState::Live && merge_adjacent(f, MergeTest::Either))
            if (finished) return;
    }
}

// The least and greatest distance of face f's corners from a plane.
std::pair<double, double> QuickHull3D::Impl::corner_range(int f, const Plane& plane) const {
    double lo = INFINITY, hi = -INFINITY;
    int e0 = mesh.faces[f].edge, e = e0;
    do {
        const double d = plane.distance(pts[mesh.edges[e].vert]);
        lo = std::min(lo, d), hi = std::max(hi, d);
        e = mesh.edges[e].next;
    } while (e != e0);
    return {lo, hi};
}

// How far the union of faces f and g would miss the plane a concave merge refits to it: the
// largest distance of their corners from the plane along their summed area vectors through
// the corners' centroid (what compute_plane gives, before the join drops any corner).
double QuickHull3D::Impl::union_error(int f, int g) {
    union_corners.clear();
    for (int h : {f, g}) {
        int e0 = mesh.faces[h].edge, e = e0;
        do { union_corners.push_back(mesh.edges[e].vert); e = mesh.edges[e].next; } while (e != e0);
    }
    std::sort(union_corners.begin(), union_corners.end());
    union_corners.erase(std::unique(union_corners.begin(), union_corners.end()), union_corners.end());
    if (area_rounded_off.size() < mesh.faces.size()) area_rounded_off.resize(mesh.faces.size());
    detail::AccurateSum area, sum;
    area.add(mesh.faces[f].area_vector), area.add(rounded_off_of(f));
    area.add(mesh.faces[g].area_vector), area.add(rounded_off_of(g));
    for (int v : union_corners) sum.add(pts[v]);
    const Vec3 n = area.value();
    const double len = length(n);
    if (!(len > 0)) return INFINITY;
    Plane plane;
    plane.normal = n * (1.0 / len);
    plane.offset = dot(plane.normal, sum.value() * (1.0 / static_cast<double>(union_corners.size())));
    double worst = 0;
    for (int v : union_corners) worst = std::max(worst, std::fabs(plane.distance(pts[v])));
    return worst;
}

// Looks for one neighbour of f to merge with; merges it and returns true, or returns false.
bool QuickHull3D::Impl::merge_adjacent(int f, MergeTest test) {
    int e0 = mesh.faces[f].edge, e = e0;
    do {
        int g = mesh.twin_face(e);
        const Face& a = mesh.faces[f];
        const Face& b = mesh.faces[g];
        double g_above_f = a.plane.distance(b.centroid);
        double f_above_g = b.plane.distance(a.centroid);
        const bool f_larger = first_is_larger(f, g);
        bool do_merge = false;
        double measured = 0;
        MergeRule rule = MergeRule::Centroid;
        if (test == MergeTest::Either) {
            measured = std::max(g_above_f, f_above_g);
            do_merge = measured > -eps;
        } else {
            // Judge the smaller face against the larger face's plane, which is more
            // reliable; a doubt the other way only flags f for the second pass.
            measured = f_larger ? g_above_f : f_above_g;
            double other = f_larger ? f_above_g : g_above_f;
            if (measured > -eps) do_merge = true;
            else if (other > -eps) mesh.faces[f].flagged = true;
        }
        if (do_merge && measured <= eps) {
            // Coplanar by the centroids. A coplanar merge keeps the larger face's plane, so
            // the smaller face's corners must lie within the tolerance of it, not only its
            // centroid (a triangle's apex is three times as far off). A corner of either
            // face above the other's plane makes the pair concave (merged and refitted);
            // the smaller's corner below the larger plane leaves a convex edge. (The larger
            // face's corners matter when the smaller is a sliver: its plane, fixed by a
            // short height, can pass well below the larger face's far corners.)
            const int lesser = f_larger ? g : f, greater = f_larger ? f : g;
            auto [lo, hi] = corner_range(lesser, mesh.faces[greater].plane);
            hi = std::max(hi, corner_range(greater, mesh.faces[lesser].plane).second);
            if (hi > eps) measured = hi, rule = MergeRule::Corner;
            else if (lo <= -eps) do_merge = false;
        }
        // A concave merge refits the union's plane from the parts' area vectors. Where both
        // parts are slivers among near-duplicates, that sum is rounding noise and the union
        // (e.g. a face folded back on itself, two of its corners near-duplicates) fits no
        // plane: its corners ended 0.33 off it (tests/data/concave_merge_fold.txt). Such a
        // merge is not made; f may merge with another neighbour, and g with its own.
        if (do_merge && measured > eps && union_error(f, g) > 4 * eps) do_merge = false;
        if (do_merge) {
            MergeReason reason = measured > eps ? MergeReason::Concave : MergeReason::Coplanar;
            if (merge(f, e, reason, rule, measured)) return true;
            if (finished) return false;
        }
        e = mesh.edges[e].next;
    } while (e != e0);
    return false;
}

}  // namespace hullscope
