// Mesh surgery: faces made from loops of points, the cone of new faces over the horizon, two
// faces joined into one, and the degree-two vertices a join leaves removed. Planes are kept
// accurate as faces grow (face_geometry.hpp).

#include <algorithm>
#include <cmath>
#include <string>

#include "face_geometry.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

// A face from a closed loop of points; twins are left unset.
int QuickHull3D::Impl::add_face(std::span<const int> loop) {
    int f = mesh.new_face();
    mesh.faces[f].id = next_face_id++;
    int first = kNone, prev = kNone;
    for (int v : loop) {
        int e = mesh.new_edge();
        mesh.edges[e].vert = v;
        mesh.edges[e].face = f;
        if (prev == kNone) first = e;
        else { mesh.edges[prev].next = e; mesh.edges[e].prev = prev; }
        prev = e;
    }
    mesh.edges[prev].next = first;
    mesh.edges[first].prev = prev;
    Face& face = mesh.faces[f];
    face.edge = first;
    face.created = iteration;
    return f;
}

void QuickHull3D::Impl::compute_plane(int f) {
    Face& face = mesh.faces[f];
    int e0 = face.edge;
    int e1 = mesh.edges[e0].next, e2 = mesh.edges[e1].next;
    if (mesh.edges[e2].next == e0) {
        detail::triangle_plane(pts[mesh.edges[e0].vert], pts[mesh.edges[e1].vert], pts[mesh.edges[e2].vert], face);
        return;
    }
    // A polygon made by merging: its area vector is the sum of its parts' (kept by merge()),
    // which is Newell's vector of the polygon, but summed from triangles whose normals were
    // computed accurately. Newell's sum over the polygon itself loses all precision on a
    // sliver between two pairs of near-duplicate points. That sum and the vertices' (for
    // the centroid) are compensated.
    detail::AccurateSum sum;
    int n = 0, e = e0;
    do { sum.add(pts[mesh.edges[e].vert]); ++n; e = mesh.edges[e].next; } while (e != e0);
    const Vec3 c = sum.value() * (1.0 / n);
    const Vec3 area_vector = face.area_vector + area_rounded_off[f];
    const double len = length(area_vector);
    face.area = 0.5 * len;
    face.centroid = c;
    face.plane.normal = len > 0 ? area_vector * (1.0 / len) : Vec3{};
    face.plane.offset = dot(face.plane.normal, c);
}

// What face f's area sum has rounded off. Every face is made a triangle, whose area vector
// is one cross product with nothing kept, and only merge() gives a face more corners.
Vec3 QuickHull3D::Impl::rounded_off_of(int f) const {
    const int e = mesh.faces[f].edge;
    const bool triangle = mesh.edges[mesh.edges[mesh.edges[e].next].next].next == e;
    return triangle ? Vec3{} : area_rounded_off[f];
}

// Adds a part's area vector (a face being absorbed, or a triangle cut off) to f's.
void QuickHull3D::Impl::add_area(int f, const Vec3& part, const Vec3& part_rounded_off) {
    detail::add_compensated(mesh.faces[f].area_vector, area_rounded_off[f], part);
    area_rounded_off[f] += part_rounded_off;
}

// The faces go: their points orphaned, their loops freed, their slots free (in that order, once
// all are freed). The caller has kept what it needs of what lies across their boundary.
void QuickHull3D::Impl::delete_faces(std::span<const int> faces) {
    for (int f : faces) {
        Face& face = mesh.faces[f];
        lists.orphan(face);
        int e0 = face.edge, e = e0;
        do {
            int next = mesh.edges[e].next;
            mesh.free_edge(e);
            e = next;
        } while (e != e0);
        face.edge = kNone;
        face.state = FaceState::Visible;
    }
    for (int f : faces) mesh.free_faces.push_back(f);
}

// Deletes the visible faces and joins each horizon edge to the extreme point.
void QuickHull3D::Impl::build_cone(int ep, Vec3 apex) {
    // Remember each horizon edge's ends and the edge across it before freeing.
    const int h = static_cast<int>(horizon.size());
    cone_outer.resize(3 * h);
    for (int i = 0; i < h; ++i) {
        int e = horizon[i];
        cone_outer[3 * i] = mesh.tail(e);
        cone_outer[3 * i + 1] = mesh.head(e);
        cone_outer[3 * i + 2] = mesh.edges[e].twin;
    }
    delete_faces(visible);
    new_faces.clear();
    for (int i = 0; i < h; ++i) {
        const int tri[3] = {cone_outer[3 * i], cone_outer[3 * i + 1], ep};
        int f = add_face(tri);
        int e = mesh.faces[f].edge;
        int outer = cone_outer[3 * i + 2];
        mesh.edges[e].twin = outer;
        mesh.edges[outer].twin = e;
        detail::triangle_plane(pts[tri[0]], pts[tri[1]], apex, mesh.faces[f]);
        new_faces.push_back(f);
        if (!edge_hint.empty()) edge_hint[static_cast<std::size_t>(tri[0])] = e;  // an edited hull's
    }
    if (!edge_hint.empty() && h > 0)  // the apex leaves by the last edge of any cone face
        edge_hint[static_cast<std::size_t>(ep)] = mesh.edges[mesh.faces[new_faces[0]].edge].prev;
    for (int i = 0; i < h; ++i) {  // face i's edge head->apex is face i+1's apex->tail
        int ei = mesh.edges[mesh.faces[new_faces[i]].edge].next;
        int ej = mesh.edges[mesh.edges[mesh.faces[new_faces[(i + 1) % h]].edge].next].next;
        mesh.edges[ei].twin = ej;
        mesh.edges[ej].twin = ei;
    }
    narrate.cone_built(mesh, new_faces, ep);
}

// f absorbs the face across its edge e. Returns false (and changes nothing) when the two
// faces touch along more than one chain of edges, which no convex pair does.
bool QuickHull3D::Impl::merge(int f, int e, MergeReason reason, MergeRule rule, double measured) {
    const int g = mesh.twin_face(e);
    auto& E = mesh.edges;
    // The maximal chain of f's edges bordering g, first..last in f's order.
    int first = e, last = e;
    int guard = 0;
    while (mesh.twin_face(E[first].prev) == g && E[first].prev != e) {
        first = E[first].prev;
        if (++guard > 1 << 20) break;
    }
    while (mesh.twin_face(E[last].next) == g && E[last].next != first) last = E[last].next;
    if (E[last].next == first) {
        fail("faces " + std::to_string(id_of(f)) + " and " + std::to_string(id_of(g)) + " share every edge");
        return false;
    }
    for (int x = E[last].next; x != first; x = E[x].next)
        if (mesh.twin_face(x) == g) return false;

    if (area_rounded_off.size() < mesh.faces.size()) area_rounded_off.resize(mesh.faces.size());
    area_rounded_off[f] = rounded_off_of(f);  // before the loops are joined
    const Vec3 g_rounded_off = rounded_off_of(g);
    merge_removed.clear();
    merge_also_absorbed.clear();
    // Vertices strictly inside the chain belong only to f and g: they leave the hull.
    for (int x = first; x != last; x = E[x].next) merge_removed.push_back(mesh.head(x));

    const int f_before = E[first].prev, f_after = E[last].next;
    const int g_first = E[last].twin, g_last = E[first].twin;  // g's chain, in g's order
    const int g_after = E[g_last].next, g_before = E[g_first].prev;
    for (int x = g_after; x != g_first; x = E[x].next) E[x].face = f;
    E[f_before].next = g_after;
    E[g_after].prev = f_before;
    E[g_before].next = f_after;
    E[f_after].prev = g_before;
    for (int x = first;;) {  // free both sides of the chain
        int next = E[x].next;
        mesh.free_edge(E[x].twin);
        mesh.free_edge(x);
        if (x == last) break;
        x = next;
    }
    Face& gf = mesh.faces[g];
    const int g_id = gf.id;
    // A coplanar merge keeps the larger face's plane, the one the smaller was judged
    // against: refitting to the union let each merge of a chain tilt the plane by up to a
    // tolerance, and on thin slabs and near-duplicate clusters points ended tens of
    // tolerances outside (README, Known limits; tests/data/fuzz). Concave and inverted
    // merges refit, since neither plane describes the union there.
    const Plane kept_plane = first_is_larger(f, g) ? mesh.faces[f].plane : gf.plane;
    add_area(f, gf.area_vector, g_rounded_off);
    gf.state = FaceState::Merged;
    gf.edge = kNone;
    lists.absorb(mesh.faces[f], gf);
    mesh.free_faces.push_back(g);
    mesh.faces[f].edge = f_after;
    ++merges;

    if (!remove_redundant_vertices(f)) return true;  // failed; finished is set
    compute_plane(f);
    if (reason == MergeReason::Coplanar) mesh.faces[f].plane = kept_plane;
    narrate.faces_merged(mesh, f, g_id, reason, rule, measured, eps, merge_also_absorbed, merge_removed);
    requeue_merged_vertices();
    return true;
}

// After a merge, a vertex of f whose two edges border the same face h has degree two.
// It is removed from h, or, if h is a triangle (which would collapse), h is absorbed.
bool QuickHull3D::Impl::remove_redundant_vertices(int f) {
    auto& E = mesh.edges;
    for (bool changed = true; changed;) {
        changed = false;
        int e0 = mesh.faces[f].edge, a = e0;
        do {
            int b = E[a].next;
            int h = mesh.twin_face(a);
            if (h == mesh.twin_face(b)) {
                fix_degree_two(f, a, b, h);
                changed = true;
                break;
            }
            a = b;
        } while (a != e0);
        if (finished) return false;
        if (mesh.vertex_count(f) < 3) {
            fail("face " + std::to_string(id_of(f)) + " collapsed to fewer than three vertices");
            return false;
        }
    }
    return true;
}

// The vertex between f's edges a and b, both bordering h.
void QuickHull3D::Impl::fix_degree_two(int f, int a, int b, int h) {
    auto& E = mesh.edges;
    const int ta = E[a].twin, tb = E[b].twin;
    if (E[tb].next != ta) {
        fail("faces " + std::to_string(id_of(f)) + " and " + std::to_string(id_of(h)) +
             " meet at a vertex in an inconsistent order");
        return;
    }
    merge_removed.push_back(E[b].vert);
    Face& hf = mesh.faces[h];
    if (mesh.vertex_count(h) == 3) {
        // h = (tb, ta, c); c runs from tail(a) to head(b), exactly what f needs.
        int c = E[ta].next;
        if (mesh.twin_face(c) == f) {
            fail("face " + std::to_string(id_of(h)) + " is enclosed by face " + std::to_string(id_of(f)));
            return;
        }
        int before = E[a].prev, after = E[b].next;
        E[c].face = f;
        E[before].next = c; E[c].prev = before;
        E[c].next = after; E[after].prev = c;
        mesh.faces[f].edge = c;
        for (int x : {a, b, ta, tb}) mesh.free_edge(x);
        add_area(f, hf.area_vector, {});  // h is a triangle
        hf.state = FaceState::Merged;
        hf.edge = kNone;
        lists.absorb(mesh.faces[f], hf);
        merge_also_absorbed.push_back(hf.id);
        mesh.free_faces.push_back(h);
        return;
    }
    // Drop the vertex: b starts where a did, tb skips ta. The triangle (u, v, w) cut off
    // at the vertex moves from f's area to h's (it bulged into f; now h covers it).
    {
        const Vec3 cut = detail::triangle_area_vector(pts[E[a].vert], pts[E[b].vert], pts[mesh.head(b)]);
        add_area(f, cut * -1.0, {});
        add_area(h, cut, {});
    }
    int before = E[a].prev;
    E[b].vert = E[a].vert;
    E[before].next = b; E[b].prev = before;
    if (mesh.faces[f].edge == a) mesh.faces[f].edge = b;
    int after = E[ta].next;
    E[tb].next = after; E[after].prev = tb;
    if (hf.edge == ta) hf.edge = tb;
    mesh.free_edge(a);
    mesh.free_edge(ta);
    // h is refitted to what is left, but nothing judges h's edges with its other neighbours
    // again: a refit that tilts h over one of them leaves a concave edge, and processed points
    // above h with no list to hold them. What is left can fix no plane at all: three corners
    // nearly on a line, two of them near-duplicates, gave a normal 82 degrees off
    // (tests/data/near_duplicate_square_corners.txt). So the refit is kept only when it is
    // within the tolerance of h's corners and its neighbours' corners beside it, or the plane
    // h had is no better; the old plane holds what is left of h, a subset of its corners.
    const Plane had = hf.plane;
    compute_plane(h);
    const double refit_error = plane_error(h, hf.plane);
    if (refit_error > eps && plane_error(h, had) < refit_error) {
        // A triangle left whose own plane misses that far is flat: two planes far apart both
        // hold its corners, so they lie on a line. Lying along f's new edge, it is absorbed
        // as a triangle h would be (its orientation, as much noise as its plane, would
        // otherwise stay on the hull as a face of no area).
        if (mesh.vertex_count(h) == 3 && absorb_flat_triangle(f, b, h)) return;
        hf.plane = had;  // h's lists were sorted against it: they stand
        narrate.face_lost_vertex(h);
        return;
    }
    narrate.face_lost_vertex(h);
    refit_lists(h);
}

// f absorbs the triangle h across f's edge b, when b is not h's shortest edge (h's third
// corner then lies on b's line, or on it extended by no more than b's length). Returns false,
// changing nothing, otherwise.
bool QuickHull3D::Impl::absorb_flat_triangle(int f, int b, int h) {
    auto& E = mesh.edges;
    const int tb = E[b].twin, n1 = E[tb].next, n2 = E[n1].next;  // h: tb (w -> u), u -> x, x -> w
    const double ub = length_squared(pts[mesh.head(b)] - pts[E[b].vert]);
    const double u_x = length_squared(pts[mesh.head(n1)] - pts[E[n1].vert]);
    const double x_w = length_squared(pts[mesh.head(n2)] - pts[E[n2].vert]);
    if (ub < std::min(u_x, x_w) || mesh.twin_face(n1) == f || mesh.twin_face(n2) == f) return false;
    Face& hf = mesh.faces[h];
    const int before = E[b].prev, after = E[b].next;
    E[n1].face = f, E[n2].face = f;
    E[before].next = n1; E[n1].prev = before;
    E[n2].next = after; E[after].prev = n2;
    mesh.faces[f].edge = n1;
    mesh.free_edge(b);
    mesh.free_edge(tb);
    add_area(f, hf.area_vector, {});  // h is a triangle (compute_plane made its area vector)
    hf.state = FaceState::Merged;
    hf.edge = kNone;
    lists.absorb(mesh.faces[f], hf);
    merge_also_absorbed.push_back(hf.id);
    mesh.free_faces.push_back(h);
    return true;
}

// How far a plane for face f misses: the largest distance of f's corners from it, or height
// above it of a neighbour's corner next to f (either end of each shared edge).
double QuickHull3D::Impl::plane_error(int f, const Plane& plane) const {
    const auto& E = mesh.edges;
    double worst = 0;
    int e0 = mesh.faces[f].edge, e = e0;
    do {
        const int t = E[e].twin;
        worst = std::max({worst, std::fabs(plane.distance(pts[E[e].vert])), plane.distance(pts[mesh.head(E[t].next)]),
                          plane.distance(pts[E[E[t].prev].vert])});
        e = E[e].next;
    } while (e != e0);
    return worst;
}

}  // namespace hullscope
