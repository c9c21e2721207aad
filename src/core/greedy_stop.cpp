// The end of a greedy build (HullOptions::max_vertices): the points still outside, and how far
// each lies from the hull, whose largest value is the greedy hull's error.

#include <algorithm>
#include <cmath>
#include <vector>

#include "quickhull_impl.hpp"

namespace hullscope {

// Every point still in a conflict list is outside; its distance is measured to the whole hull,
// not only to its face. Into points and face_ids (for the narrator, listening only): each point
// and the id of the face it lies above.
void QuickHull3D::Impl::measure_points_left_outside(std::vector<int>& points, std::vector<int>& face_ids) {
    outside_points = 0;
    max_error = 0;
    max_error_point = kNone;
    // Most points lie over their own face's polygon, where the distance is the plane's: tested
    // against each edge's inward normal in the face's plane, made once a face.
    struct EdgeLine {
        Vec3 from, inward;
    };
    std::vector<EdgeLine> lines;
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
        const Face& face = mesh.faces[f];
        if (!mesh.in_hull(f) || face.conflict == kNone) continue;
        lines.clear();
        int e = face.edge;
        do {
            const Vec3 a = pts[mesh.tail(e)];
            lines.push_back({a, cross(face.plane.normal, pts[mesh.head(e)] - a)});
            e = mesh.edges[e].next;
        } while (e != face.edge);
        for (int p : lists[face.conflict]) {
            ++outside_points;
            const Vec3 x = pts[p];
            bool over = true;
            for (const EdgeLine& line : lines)
                if (dot(x - line.from, line.inward) < 0) {
                    over = false;
                    break;
                }
            const double d = over ? face.plane.distance(x) : distance_to_hull(f, x, max_error);
            // Ties go to the lower index, so the error names the same point whatever the order.
            if (d > max_error || (d == max_error && max_error_point != kNone && p < max_error_point)) {
                max_error = d;
                max_error_point = p;
            }
            if (narrate.listening()) points.push_back(p), face_ids.push_back(face.id);
        }
    }
}

// A point outside a convex hull is nearest to a point of a face it sees (one whose plane it is
// above), and the faces it sees form one connected patch around `face`, which it sees: the
// distance is the least over that patch of the distance to each face's polygon. Where p lies
// over face's polygon that is its plane distance, found at once (most points); else the walk is
// needed only when the distance to face's polygon, an upper bound, exceeds `floor` (the
// result is then a value at most floor, which the caller looking for a maximum ignores).
double QuickHull3D::Impl::distance_to_hull(int face, Vec3 p, double floor) {
    const double to_face = distance_to_polygon(face, p);
    if (to_face <= floor || to_face == mesh.faces[face].plane.distance(p)) return to_face;
    ++visit_stamp;
    stack.clear();
    stack.push_back(face);
    mesh.faces[face].visit = visit_stamp;
    double nearest = INFINITY;
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        nearest = std::min(nearest, distance_to_polygon(f, p));
        const int e0 = mesh.faces[f].edge;
        int e = e0;
        do {
            const int g = mesh.twin_face(e);
            Face& gf = mesh.faces[g];
            if (gf.visit != visit_stamp) {
                gf.visit = visit_stamp;
                if (gf.plane.distance(p) > 0) stack.push_back(g);
            }
            e = mesh.edges[e].next;
        } while (e != e0);
    }
    return nearest;
}

// The distance from p (above the face's plane) to the face's polygon: to the plane where p lies
// over the polygon, else to its nearest edge.
double QuickHull3D::Impl::distance_to_polygon(int face, Vec3 p) const {
    const Face& f = mesh.faces[face];
    const int e0 = f.edge;
    bool over = true;
    int e = e0;
    do {
        const Vec3 a = pts[mesh.tail(e)];
        over = dot(cross(pts[mesh.head(e)] - a, p - a), f.plane.normal) >= 0;
        e = mesh.edges[e].next;
    } while (over && e != e0);
    if (over) return std::max(f.plane.distance(p), 0.0);
    double nearest_squared = INFINITY;
    e = e0;
    do {
        const Vec3 a = pts[mesh.tail(e)], ab = pts[mesh.head(e)] - a, ap = p - a;
        const double len2 = length_squared(ab);
        const double t = len2 > 0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
        nearest_squared = std::min(nearest_squared, length_squared(ap - ab * t));
        e = mesh.edges[e].next;
    } while (e != e0);
    return std::sqrt(nearest_squared);
}

}  // namespace hullscope
