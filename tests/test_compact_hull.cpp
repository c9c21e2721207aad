// The compact hull (8/16/32-bit indices), its .hull file, the point and ray queries, and the
// seed's hull properties on good and broken hulls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "hullscope/compact_hull.hpp"
#include "hullscope/compact_hull_io.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_io.hpp"
#include "hullscope/hull_properties.hpp"
#include "hullscope/hull_queries.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/polygon_mesh_io.hpp"
#include "hullscope/quickhull.hpp"

#include "hull_checks.hpp"

using namespace hullscope;

namespace {

Hull greedy(std::span<const Vec3> points, int k) {
    HullOptions o;
    o.max_vertices = k;
    return QuickHull3D().build(points, o);
}

std::string bits(const Plane& p) {
    std::string s(32, '\0');
    std::memcpy(s.data(), &p, 32);
    return s;
}

// The same arrays, bit for bit.
template <class A, class B> void expect_same(const A& a, const B& b) {
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.planes.size(), b.planes.size());
    ASSERT_EQ(a.edges.size(), b.edges.size());
    EXPECT_EQ(std::memcmp(&a.centroid, &b.centroid, sizeof(Vec3)), 0);
    EXPECT_EQ(a.tolerance, b.tolerance);
    for (std::size_t v = 0; v < a.vertices.size(); ++v) EXPECT_EQ(std::memcmp(&a.vertices[v], &b.vertices[v], sizeof(Vec3)), 0);
    for (std::size_t f = 0; f < a.planes.size(); ++f) {
        EXPECT_EQ(bits(a.planes[f]), bits(b.planes[f]));
        EXPECT_EQ(a.face_edge[f], b.face_edge[f]);
    }
    for (std::size_t e = 0; e < a.edges.size(); ++e) {
        EXPECT_EQ(a.edges[e].vert, b.edges[e].vert);
        EXPECT_EQ(a.edges[e].next, b.edges[e].next);
        EXPECT_EQ(a.edges[e].twin, b.edges[e].twin);
        EXPECT_EQ(a.edges[e].face, b.edges[e].face);
    }
}

std::string off_of(const Hull& h) {
    std::ostringstream out;
    write_off(out, h);
    return out.str();
}

Hull from_off(const std::string& text) {
    PolygonMesh m = parse_polygon_mesh(text, "t.off", false);
    return hull_from_polygons(std::move(m.positions), m.faces);
}

std::string properties_failed(const PropertyReport& r) {
    std::string out;
    for (const PropertyFinding& f : r.findings) out += f.property + ": " + f.detail + "\n";
    return out;
}

}  // namespace

TEST(CompactHull, TheIndexWidthIsTheNarrowestThatHoldsTheCounts) {
    EXPECT_EQ(compact_index_bytes(4, 4, 12), 1);
    EXPECT_EQ(compact_index_bytes(100, 196, 256), 1);
    EXPECT_EQ(compact_index_bytes(100, 196, 257), 2);
    EXPECT_EQ(compact_index_bytes(20000, 40000, 65536), 2);
    EXPECT_EQ(compact_index_bytes(20000, 40000, 65537), 4);
    const auto ball = gen::uniform_ball(5000, 1);
    EXPECT_EQ(make_compact_hull(greedy(ball, 44)).index_bytes(), 1);  // 252 half-edges
    EXPECT_EQ(make_compact_hull(greedy(ball, 45)).index_bytes(), 2);  // 258
    EXPECT_EQ(make_compact_hull(QuickHull3D().build(gen::on_sphere(12000, 1))).index_bytes(), 4);
}

TEST(CompactHull, WalksGiveTheHullsFacesAndNeighbours) {
    const Hull h = greedy(gen::uniform_ball(3000, 2), 40);
    const CompactHull c = make_compact_hull(h);
    ASSERT_EQ(c.index_bytes(), 1);
    const auto& c8 = std::get<CompactHull8>(c.any());
    for (std::size_t f = 0; f < h.faces.size(); ++f) {
        std::vector<int> loop;
        c8.for_each_face_vertex(f, [&](std::size_t v) { loop.push_back(static_cast<int>(v)); });
        EXPECT_EQ(loop, h.faces[f].vertices) << "face " << f;
        // Each neighbour holds the face's edge the other way round.
        std::size_t k = 0;
        c8.for_each_neighbour(f, [&](std::size_t g) {
            const int a = loop[k], b = loop[(k + 1) % loop.size()];
            const auto& other = h.faces[g].vertices;
            bool reverse = false;
            for (std::size_t i = 0; i < other.size(); ++i) reverse |= other[i] == b && other[(i + 1) % other.size()] == a;
            EXPECT_TRUE(reverse) << "face " << f << " edge " << a << "->" << b << " neighbour " << g;
            EXPECT_NE(g, f);
            ++k;
        });
    }
    // What is kept: 8-bit indices against 32-bit.
    const std::size_t v = h.positions.size(), fc = h.faces.size(), he = h.edges.size();
    EXPECT_EQ(c.bytes(), 24 + 24 * v + 33 * fc + 4 * he);
    EXPECT_EQ(c.bytes_with_32_bit_indices(), 24 + 24 * v + 36 * fc + 16 * he);
}

TEST(CompactHull, AFileReadsBackAsTheSameHull) {
    for (const Hull& h : {greedy(gen::uniform_ball(2000, 3), 30), QuickHull3D().build(gen::uniform_ball(2000, 3)),
                          QuickHull3D().build(gen::on_sphere(12000, 2)), QuickHull3D().build(gen::lattice(5))}) {
        const CompactHull c = make_compact_hull(h);
        const CompactHull back = decode_compact_hull(encode_compact_hull(c), "t.hull");
        ASSERT_EQ(back.index_bytes(), c.index_bytes());
        std::visit([&](const auto& a) { expect_same(a, std::get<std::decay_t<decltype(a)>>(back.any())); }, c.any());
        // And back to a hull with the same faces.
        const Hull again = to_hull(back);
        ASSERT_EQ(again.faces.size(), h.faces.size());
        for (std::size_t f = 0; f < h.faces.size(); ++f) EXPECT_EQ(again.faces[f].vertices, h.faces[f].vertices);
    }
}

TEST(CompactHull, ABrokenFileIsAnErrorNamingTheByte) {
    const std::string good = encode_compact_hull(make_compact_hull(greedy(gen::uniform_ball(500, 4), 12)));
    auto message = [](const std::string& bytes) {
        try {
            decode_compact_hull(bytes, "t.hull");
        } catch (const ReadError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_NE(message("OFF\n").find("t.hull: byte 0: not a hullscope .hull file"), std::string::npos);
    EXPECT_NE(message(good.substr(0, 40)).find("truncated"), std::string::npos) << message(good.substr(0, 40));
    EXPECT_NE(message(good + "x").find("trailing"), std::string::npos);
    std::string v = good;
    v[8] = 7;
    EXPECT_NE(message(v).find("byte 8: unsupported .hull format version 7"), std::string::npos);
    std::string w = good;
    w[12] = 3;
    EXPECT_NE(message(w).find("byte 12: index bytes 3"), std::string::npos);
    std::string x = good;
    x[70] ^= 0x10;  // a vertex coordinate
    EXPECT_NE(message(x).find("checksum mismatch"), std::string::npos) << message(x);
    // Every byte flipped: an error or a valid hull, never a crash.
    for (std::size_t i = 0; i < good.size(); ++i) {
        std::string y = good;
        y[i] ^= 0x5A;
        try {
            decode_compact_hull(y, "t.hull");
        } catch (const ReadError&) {
        }
    }
}

TEST(Queries, APointsSideAgreesWithItsDistanceToEveryPlane) {
    const auto ball = gen::uniform_ball(3000, 5);
    for (const Hull& h : {QuickHull3D().build(ball), greedy(ball, 24)}) {
        const std::vector<Plane> planes = hull_planes(h);
        const CompactHull c = make_compact_hull(h);
        for (const Vec3& p : gen::uniform_cube(2000, 6)) {
            const PointQuery q = query_point(planes, p, h.tolerance);
            const double above = test::distance_above(h, p);
            EXPECT_EQ(q.distance, above);
            EXPECT_EQ(q.side, above > h.tolerance ? PointSide::Outside : above < -h.tolerance ? PointSide::Inside : PointSide::Surface);
            EXPECT_EQ(h.faces[static_cast<std::size_t>(q.face)].plane.distance(p), above);
            // The compact hull answers the same.
            const PointQuery qc = query_point(c.planes(), p, c.tolerance());
            EXPECT_EQ(qc.side, q.side);
            EXPECT_EQ(qc.distance, q.distance);
            EXPECT_EQ(qc.face, q.face);
        }
        // Every vertex is on the surface.
        for (const Vec3& v : h.positions) EXPECT_EQ(query_point(planes, v, 4 * h.tolerance).side, PointSide::Surface);
    }
}

TEST(Queries, ARayEntersAndLeavesOnTheSurface) {
    const Hull h = QuickHull3D().build(gen::uniform_ball(2000, 7));
    const std::vector<Plane> planes = hull_planes(h);
    const auto targets = gen::uniform_ball(500, 8);
    const auto directions = gen::on_sphere(500, 9);
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const Vec3 target = targets[i] * 0.3, d = directions[i];
        const Vec3 origin = target - d * 5.0;
        const RayQuery r = query_ray(planes, origin, d);
        ASSERT_TRUE(r.hit) << i;
        EXPECT_LT(r.enter, 5.0);
        EXPECT_GT(r.exit, 5.0);
        const PointQuery in = query_point(planes, origin + d * r.enter, 1e-12);
        const PointQuery out = query_point(planes, origin + d * r.exit, 1e-12);
        EXPECT_EQ(in.side, PointSide::Surface) << in.distance;
        EXPECT_EQ(out.side, PointSide::Surface) << out.distance;
        EXPECT_LT(dot(planes[static_cast<std::size_t>(r.enter_face)].normal, d), 0);
        EXPECT_GT(dot(planes[static_cast<std::size_t>(r.exit_face)].normal, d), 0);
        // Turned away, it misses; started inside, it enters at once.
        EXPECT_FALSE(query_ray(planes, origin, d * -1.0).hit);
        const RayQuery inside = query_ray(planes, target, d);
        ASSERT_TRUE(inside.hit);
        EXPECT_EQ(inside.enter, 0);
        EXPECT_EQ(inside.enter_face, -1);
        EXPECT_EQ(inside.exit_face, r.exit_face);
    }
    // A point as a ray: inside or not.
    EXPECT_TRUE(query_ray(planes, {0, 0, 0}, {0, 0, 0}).hit);
    EXPECT_FALSE(query_ray(planes, {5, 0, 0}, {0, 0, 0}).hit);
}

TEST(Properties, OurHullsHaveThemAll) {
    for (const Hull& h : {QuickHull3D().build(gen::uniform_ball(3000, 1)), greedy(gen::uniform_ball(3000, 1), 20),
                          QuickHull3D().build(gen::lattice(6)), QuickHull3D().build(gen::cube_surface(2000, 3))}) {
        const PropertyReport r = check_hull_properties(h);
        EXPECT_TRUE(r.ok()) << properties_failed(r);
        EXPECT_EQ(r.rays, 1000u);
        // Also as a user's OFF, its planes made again from the polygons, and as a compact hull.
        Hull off = from_off(off_of(h));
        EXPECT_TRUE(check_hull_properties(off).ok()) << properties_failed(check_hull_properties(off));
        EXPECT_TRUE(check_hull_properties(to_hull(make_compact_hull(h))).ok());
    }
}

TEST(Properties, BrokenHullsAreNamed) {
    const Hull cube = QuickHull3D().build(gen::lattice(2));  // 8 vertices, 6 quads
    ASSERT_EQ(cube.faces.size(), 6u);
    auto findings = [](const Hull& h) {
        std::string names;
        for (const PropertyFinding& f : check_hull_properties(h).findings) names += f.property + " ";
        return names;
    };
    // A face turned inside out: its edges no longer meet their twins, its normal points in.
    PolygonMesh m = parse_polygon_mesh(off_of(cube), "t.off", false);
    std::reverse(m.faces[2].begin(), m.faces[2].end());
    const std::string flipped = findings(hull_from_polygons(m.positions, m.faces));
    EXPECT_NE(flipped.find("closed"), std::string::npos) << flipped;
    EXPECT_NE(flipped.find("outward"), std::string::npos) << flipped;
    // An open box.
    PolygonMesh open = parse_polygon_mesh(off_of(cube), "t.off", false);
    open.faces.pop_back();
    EXPECT_NE(findings(hull_from_polygons(open.positions, open.faces)).find("closed"), std::string::npos);
    // A dent: one corner pushed in makes its three faces non-planar and its edges concave.
    PolygonMesh dent = parse_polygon_mesh(off_of(cube), "t.off", false);
    dent.positions[0] = dent.positions[0] * 0.2 + Vec3{0.4, 0.4, 0.4};
    const std::string dented = findings(hull_from_polygons(dent.positions, dent.faces));
    EXPECT_NE(dented.find("behind"), std::string::npos) << dented;
    // A pyramid over one face: points beyond a plane, an edge that is not convex.
    PolygonMesh bump = parse_polygon_mesh(off_of(cube), "t.off", false);
    bump.positions.push_back({0.5, 0.5, 3});
    std::vector<int> top;
    for (std::size_t f = 0; f < bump.faces.size(); ++f) {
        bool all_top = true;
        for (int v : bump.faces[f]) all_top &= bump.positions[static_cast<std::size_t>(v)].z == 1;
        if (all_top) top = bump.faces[f], bump.faces.erase(bump.faces.begin() + static_cast<long>(f)), f = bump.faces.size();
    }
    ASSERT_EQ(top.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) bump.faces.push_back({top[i], top[(i + 1) % 4], 8});
    const Hull bumped = hull_from_polygons(bump.positions, bump.faces);
    EXPECT_TRUE(check_hull_properties(bumped).ok()) << "a convex roof is still a convex hull: " << findings(bumped);
    bump.positions[8] = {0.5, 0.5, 0.9};  // the roof pushed below the rim: concave
    const std::string sunk = findings(hull_from_polygons(bump.positions, bump.faces));
    EXPECT_NE(sunk.find("apart"), std::string::npos) << sunk;
    EXPECT_NE(sunk.find("behind"), std::string::npos) << sunk;
}

TEST(Properties, AFlatHullIsCheckedAsAPolygon) {
    const Hull flat = QuickHull3D().build(gen::uniform_disc(300, 2), {0, 2});
    ASSERT_EQ(flat.faces.size(), 2u);
    const PropertyReport r = check_hull_properties(flat);
    EXPECT_TRUE(r.flat);
    EXPECT_TRUE(r.ok()) << properties_failed(r);
    EXPECT_EQ(r.rays, 0u);
}

TEST(PolygonMesh, BadFilesNameTheLine) {
    auto message = [](const std::string& text, bool obj) {
        try {
            parse_polygon_mesh(text, obj ? "t.obj" : "t.off", obj);
        } catch (const ReadError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_NE(message("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", false).find("t.off:6: vertex index 5 is out of range"),
              std::string::npos);
    EXPECT_NE(message("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", false).find("t.off:6: a face of 2 vertices"), std::string::npos);
    EXPECT_NE(message("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", false).find("says 2 faces but the file ends"), std::string::npos);
    EXPECT_NE(message("OFF\n3 1 0\n0 0 nan\n", false).find("t.off:3: z 'nan' is not finite"), std::string::npos);
    EXPECT_NE(message("v 0 0 0\nv 1 0 0\nf 1 2 3\n", true).find("t.obj:3: vertex index 3 is out of range"), std::string::npos);
    const PolygonMesh m = parse_polygon_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1 2//2 -1\n", "t.obj", true);
    ASSERT_EQ(m.faces.size(), 1u);
    EXPECT_EQ(m.faces[0], (std::vector<int>{0, 1, 2}));
}
