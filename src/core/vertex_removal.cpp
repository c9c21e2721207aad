// A vertex taken out of a finished 3-D hull by closing only the hole it leaves (EditableHull's
// removal), the reverse of an iteration: there the faces that see a point go and a cone to the
// point closes their horizon; here the faces around the vertex (its star) go and a lid closes
// their boundary (its link).
//
// Why the lid is right: every face not around v keeps all the other points behind it, so it is
// a face of the new hull, which differs from the old only inside the star. Adding v back to the
// new hull would delete the faces v sees and build the star as their cone, whose horizon is the
// link; so without the points under the star, what closes the hole is the part of conv(link)
// that v sees. The points that can now reach the surface lie above that lid (between it and
// the old star): they are sorted onto the lid as orphans are onto a cone, and the builder's
// ordinary iterations take them up, merges and repairs included.

#include <algorithm>
#include <climits>
#include <cmath>

#include "face_geometry.hpp"
#include "quickhull_impl.hpp"

namespace hullscope {

// The hint kept for p when it still names an edge leaving p; none once every vertex has one
// (only a cone makes vertices, and build_cone gives each its hint); else every vertex's hint is
// made again in one pass over the edges (a hint goes stale when a merge frees its edge).
int QuickHull3D::Impl::edge_leaving(int p) {
    const int hint = p < static_cast<int>(edge_hint.size()) ? edge_hint[static_cast<std::size_t>(p)] : kNone;
    if (hint >= 0 && hint < static_cast<int>(mesh.edges.size()) && mesh.edges[hint].face != kNone &&
        mesh.edges[hint].vert == p)
        return hint;
    if (hint == kNone && hints_complete) return kNone;
    edge_hint.assign(pts.size(), kNone);
    for (int e = 0; e < static_cast<int>(mesh.edges.size()); ++e)
        if (mesh.edges[e].face != kNone) edge_hint[static_cast<std::size_t>(mesh.edges[e].vert)] = e;
    hints_complete = true;
    return edge_hint[static_cast<std::size_t>(p)];
}

// The faces around v in turn, and their edges that do not touch v (the link, a loop in the
// faces' own direction). False when they do not form a disc around v.
bool QuickHull3D::Impl::find_star(int v) {
    star.clear();
    horizon.clear();
    const int e0 = edge_leaving(v);
    if (e0 == kNone) return false;
    ++visit_stamp;
    const int limit = static_cast<int>(mesh.edges.size());
    int e = e0;
    do {
        const int f = mesh.edges[e].face;
        if (mesh.faces[f].visit == visit_stamp) return false;  // a face twice around v
        mesh.faces[f].visit = visit_stamp;
        star.push_back(f);
        int x = mesh.edges[e].next;
        while (mesh.head(x) != v) {
            horizon.push_back(x);
            x = mesh.edges[x].next;
            if (static_cast<int>(horizon.size()) > limit) return false;
        }
        e = mesh.edges[x].twin;  // the next edge leaving v, in the next face around it
    } while (e != e0 && static_cast<int>(star.size()) <= limit);
    if (e != e0 || horizon.size() < 3) return false;
    for (int h : horizon)
        if (mesh.faces[mesh.twin_face(h)].visit == visit_stamp) return false;  // the star touches itself
    if (!horizon_is_simple()) return false;  // each corner of the link once, as a cone's horizon
    link_corners.clear();
    for (int h : horizon) link_corners.push_back(mesh.tail(h));
    return true;
}

// Into lid_triangles (builder indices, three a triangle, facing away from the hull), lid_planes
// (theirs) and lid_twins (per triangle corner k, for its edge k -> k+1: 3 * triangle + corner
// of the twin within the lid, or -1 - i for the link's edge i): the faces of conv(link) that v
// sees, the part adding v back would delete, and those whose plane v lies on (what is left of a
// face of four corners or more around v). A flat link is its own lid. False when they are not a
// disc spanning the link.
bool QuickHull3D::Impl::find_lid(int v, QuickHull3D& lid_builder) {
    const int n = static_cast<int>(link_corners.size());
    lid_points.clear();
    for (int c : link_corners) lid_points.push_back(pts[c]);
    lid_triangles.clear();
    const bool small = n <= kSmallLink && small_lid(v) && stitch_lid(n);
    if (!small && !(built_lid(v, lid_builder) && stitch_lid(n))) return false;
    for (int& c : lid_triangles) c = link_corners[static_cast<std::size_t>(c)];
    // No triangle may face away from v, and the interior reference point, which the repair of
    // inverted faces tests new faces against, must stay behind each, as in every iteration.
    lid_planes.clear();
    for (std::size_t t = 0; t < lid_triangles.size(); t += 3) {
        Face probe;
        detail::triangle_plane(pts[lid_triangles[t]], pts[lid_triangles[t + 1]], pts[lid_triangles[t + 2]], probe);
        if (!(probe.plane.distance(pts[v]) > -eps) || !(probe.plane.distance(reference) < -eps)) return false;
        lid_planes.push_back(probe.plane);
    }
    return true;
}

// The lid of a few corners by brute force: every triangle of corners with all the others more
// than the tolerance below its plane is a face of conv(link); those v is not below are the lid.
// False when some corner lies within the tolerance of such a plane (a face of four corners or
// more, which the small builder merges).
bool QuickHull3D::Impl::small_lid(int v) {
    const int n = static_cast<int>(lid_points.size());
    lid_triangles.clear();
    if (n == 3) {  // the link's triangle itself, in the link's order (find_lid checks it faces v)
        lid_triangles = {0, 1, 2};
        return true;
    }
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            for (int k = j + 1; k < n; ++k) {
                Face probe;
                detail::triangle_plane(lid_points[i], lid_points[j], lid_points[k], probe);
                double lo = INFINITY, hi = -INFINITY;
                for (int m = 0; m < n; ++m) {
                    if (m == i || m == j || m == k) continue;
                    const double d = probe.plane.distance(lid_points[m]);
                    lo = std::min(lo, d), hi = std::max(hi, d);
                }
                if (hi > -eps && lo < eps) {
                    if (hi <= eps || lo >= -eps) return false;  // a corner on the plane
                    continue;                                   // corners on both sides
                }
                // The face's outward side is away from the other corners.
                const bool flip = lo >= eps;
                const double dv = flip ? -probe.plane.distance(pts[v]) : probe.plane.distance(pts[v]);
                if (dv <= -eps) continue;
                if (flip) lid_triangles.insert(lid_triangles.end(), {i, k, j});
                else lid_triangles.insert(lid_triangles.end(), {i, j, k});
            }
    return !lid_triangles.empty();
}

// The lid from the small builder's hull of the corners (a flat link is its own lid).
bool QuickHull3D::Impl::built_lid(int v, QuickHull3D& lid_builder) {
    const int n = static_cast<int>(lid_points.size());
    lid_triangles.clear();
    HullOptions options;
    options.tolerance = eps;
    // Read from the small builder's mesh, not its Hull: that would allocate a dozen vectors.
    if (lid_builder.start(lid_points, options) != HullStatus::Ok) return false;
    while (lid_builder.step()) {}
    const Impl& small = *lid_builder.impl_;
    if (small.status != HullStatus::Ok) return false;
    auto add_fan = [&](std::span<const int> polygon) {  // local indices, a convex polygon
        for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
            lid_triangles.insert(lid_triangles.end(), {polygon[0], polygon[i], polygon[i + 1]});
    };
    if (small.dimension == 2) {
        if (static_cast<int>(small.flat.size()) != n) return false;  // a corner is not extreme
        corners.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) corners[static_cast<std::size_t>(i)] = i;
        add_fan(corners);
    } else {
        if (small.dimension != 3 || small.live_vertices() != n) return false;
        for (int f = 0; f < static_cast<int>(small.mesh.faces.size()); ++f) {
            const Face& face = small.mesh.faces[f];
            if (!small.mesh.in_hull(f)) continue;
            if (face.plane.distance(pts[v]) <= -eps) continue;
            corners.clear();
            int e = face.edge;
            do {
                corners.push_back(small.mesh.edges[e].vert);
                e = small.mesh.edges[e].next;
            } while (e != face.edge);
            add_fan(corners);
        }
    }
    return true;
}

// lid_twins from lid_triangles (local indices, n corners): false unless every edge has its
// reverse in the lid or is one of the link's edges i -> i+1, each of those once.
bool QuickHull3D::Impl::stitch_lid(int n) {
    const int triangles = static_cast<int>(lid_triangles.size()) / 3;
    std::vector<LidEdge>& edges = lid_edges;
    edges.clear();
    for (int t = 0; t < triangles; ++t)
        for (int k = 0; k < 3; ++k)
            edges.push_back({lid_triangles[3 * t + k], lid_triangles[3 * t + (k + 1) % 3], t, k});
    auto before = [](const LidEdge& x, const LidEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; };
    std::sort(edges.begin(), edges.end(), before);
    lid_twins.assign(lid_triangles.size(), 0);
    int boundary = 0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const LidEdge& edge = edges[i];
        if (i > 0 && !before(edges[i - 1], edge)) return false;  // an edge twice
        const auto it = std::lower_bound(edges.begin(), edges.end(), LidEdge{edge.b, edge.a, 0, 0}, before);
        int& twin = lid_twins[static_cast<std::size_t>(3 * edge.triangle + edge.corner)];
        if (it != edges.end() && it->a == edge.b && it->b == edge.a) {
            twin = 3 * it->triangle + it->corner;
        } else if (edge.b == (edge.a + 1) % n) {
            twin = -1 - edge.a;
            ++boundary;
        } else {
            return false;
        }
    }
    return boundary == n;
}

// Into orphans: the points under the star that are not more than the tolerance below every lid
// triangle (the rest stay inside), neither vertices nor in a coplanar list (the star's own
// coplanar points are orphaned with its faces). The grid gives the points in the star's
// bounding box, where all of them lie (gone ones included, skipped here); every point is marked as a vertex or listed only when
// some point there passes the planes, which no point does on a hull with nothing inside it.
void QuickHull3D::Impl::gather_under_star(int v) {
    if (point_mark.size() < pts.size()) point_mark.resize(pts.size(), 0);
    if (point_stamp > INT_MAX - 2) {  // two stamps a removal; start again rather than wrap
        std::fill(point_mark.begin(), point_mark.end(), 0);
        point_stamp = 0;
    }
    const int own = ++point_stamp;
    Vec3 lo = pts[v], hi = lo;
    for (int c : link_corners) {
        point_mark[c] = own;
        const Vec3 q = pts[c];
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    for (int f : star)
        if (mesh.faces[f].coplanar != kNone)
            for (int p : lists[mesh.faces[f].coplanar]) point_mark[p] = own;
    for (const Plane& plane : lid_planes)
        if (inscribed > 0) inscribed = std::min(inscribed, -plane.distance(centre));
    const Vec3 margin{2 * eps, 2 * eps, 2 * eps};
    nearby.clear();
    grid.find(lo - margin, hi + margin, pts, nearby);
    under.clear();
    for (int p : nearby) {
        if (gone[static_cast<std::size_t>(p)] || point_mark[p] == own) continue;
        for (const Plane& plane : lid_planes)
            if (plane.distance(pts[p]) > -eps) {
                under.push_back(p);
                break;
            }
    }
    if (under.empty()) return;
    const int listed = ++point_stamp;
    for (int e = 0; e < static_cast<int>(mesh.edges.size()); ++e)
        if (mesh.edges[e].face != kNone) point_mark[mesh.edges[e].vert] = listed;
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
        const Face& face = mesh.faces[f];
        if (face.edge == kNone || face.coplanar == kNone) continue;
        for (int p : lists[face.coplanar]) point_mark[p] = listed;
    }
    for (int p : under)
        if (point_mark[p] != listed) orphans.push_back(p);
}

// The star's faces go (their coplanar points orphaned), the lid comes, stitched to the faces
// across the link.
void QuickHull3D::Impl::replace_star_with_lid() {
    const int n = static_cast<int>(horizon.size());
    link_outer.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) link_outer[static_cast<std::size_t>(i)] = mesh.edges[horizon[i]].twin;
    star_ids.clear();
    for (int f : star) star_ids.push_back(mesh.faces[f].id);
    delete_faces(star);
    new_faces.clear();
    const int triangles = static_cast<int>(lid_triangles.size()) / 3;
    for (int t = 0; t < triangles; ++t) {
        const int* tri = &lid_triangles[3 * t];
        const int f = add_face(std::span<const int>(tri, 3));
        detail::triangle_plane(pts[tri[0]], pts[tri[1]], pts[tri[2]], mesh.faces[f]);
        new_faces.push_back(f);
        for (int k = 0, e = mesh.faces[f].edge; k < 3; ++k, e = mesh.edges[e].next)
            edge_hint[static_cast<std::size_t>(tri[k])] = e;
    }
    for (int t = 0; t < triangles; ++t) {
        int e = mesh.faces[new_faces[t]].edge;
        for (int k = 0; k < 3; ++k, e = mesh.edges[e].next) {
            const int twin = lid_twins[3 * t + k];
            int other;
            if (twin < 0) {
                other = link_outer[static_cast<std::size_t>(-1 - twin)];
            } else {
                other = mesh.faces[new_faces[twin / 3]].edge;
                for (int j = 0; j < twin % 3; ++j) other = mesh.edges[other].next;
            }
            mesh.edges[e].twin = other;
            mesh.edges[other].twin = e;
        }
    }
    narrate.hole_closed(star_ids, mesh, new_faces);
}

void QuickHull3D::Impl::forget_point(int p) {
    if (gone.size() < pts.size()) gone.resize(pts.size(), 0);
    gone[static_cast<std::size_t>(p)] = 1;
}

bool QuickHull3D::Impl::remove_vertex(int v, QuickHull3D& lid_builder) {
    if (!find_star(v) || !find_lid(v, lid_builder)) return false;
    orphans.clear();
    gather_under_star(v);
    replace_star_with_lid();
    // Every pair of a lid face and a face beside it may meet at a small sine.
    shallow_horizon = true;
    repair_inverted();
    if (finished) return false;
    merge_new_faces();
    if (finished) return false;
    reassign_orphans();
    recheck_coplanar_beside_cone();
    return status == HullStatus::Ok;
}

}  // namespace hullscope
