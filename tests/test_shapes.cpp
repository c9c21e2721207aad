// Shapes whose hull is known exactly (lattices, cubes, prisms, cones and pyramids with caps of
// thousands of vertices), and the same shapes made hard: duplicated, far from the origin, tiny.
// Each hull is checked by hullscope::validate and again by the independent checks of
// hull_checks.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <set>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include "hull_checks.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"
#include "hullscope/qhull_reference.hpp"

namespace hullscope {
namespace {

using test::check_hull;
using test::join_lines;

// Distances are judged against hull.tolerance times this, as validate() does by default.
constexpr double kFactor = 4.0;

Hull build(std::span<const Vec3> points) {
    QuickHull3D qh;
    return qh.build(points);
}

std::string issues_text(const ValidationReport& r) {
    std::string s;
    for (const auto& i : r.issues) s += "  " + i.invariant + ": " + i.detail + "\n";
    return s;
}

// A built hull that both validate() and the independent checks accept.
void expect_valid(const Hull& hull, std::span<const Vec3> points, double factor = kFactor) {
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull_status_name(hull.status) << ": " << hull.message;
    const ValidationReport report = validate(hull, points, ValidationLimits{factor, 20});
    EXPECT_TRUE(report.ok()) << "validate():\n" << issues_text(report);
    const auto problems = check_hull(hull, points, factor);
    EXPECT_TRUE(problems.empty()) << "independent checks:\n" << join_lines(problems);
}

// Exactly the box [lo, hi]^3: its 8 corners, 6 quadrilaterals with axis normals, 12 edges.
void expect_box(const Hull& hull, Vec3 lo, Vec3 hi) {
    ASSERT_EQ(hull.vertices.size(), 8u);
    for (const Vec3& p : hull.positions) {
        EXPECT_TRUE((p.x == lo.x || p.x == hi.x) && (p.y == lo.y || p.y == hi.y) &&
                    (p.z == lo.z || p.z == hi.z))
            << "vertex (" << p.x << ", " << p.y << ", " << p.z << ") is not a corner";
    }
    ASSERT_EQ(hull.faces.size(), 6u);
    std::set<std::pair<int, int>> normals;  // (axis, sign)
    for (const HullFace& f : hull.faces) {
        EXPECT_EQ(f.vertices.size(), 4u);
        const Vec3 n = f.plane.normal;
        const double c[3] = {n.x, n.y, n.z};
        for (int axis = 0; axis < 3; ++axis)
            if (std::abs(c[axis]) > 0.999) normals.insert({axis, c[axis] > 0 ? 1 : -1});
    }
    EXPECT_EQ(normals.size(), 6u) << "the faces' normals are not the six axis directions";
    EXPECT_EQ(hull.edge_count(), 12u);
}

std::vector<Vec3> corners(double lo, double hi) {
    std::vector<Vec3> c;
    for (double x : {lo, hi})
        for (double y : {lo, hi})
            for (double z : {lo, hi}) c.push_back({x, y, z});
    return c;
}

// ---------------------------------------------------------------------------------------------
// The generators themselves: the properties the tests below rely on, and reproducibility.

TEST(Generators, SameSeedSamePoints) {
    EXPECT_EQ(gen::uniform_cube(100, 5), gen::uniform_cube(100, 5));
    EXPECT_EQ(gen::gaussian(100, 5), gen::gaussian(100, 5));
    EXPECT_NE(gen::uniform_cube(100, 5), gen::uniform_cube(100, 6));
    // Pinned values: a change here changes every seeded input of every test and benchmark.
    // (Uniform values are exact integer arithmetic; Gaussian ones go through libm's log, so
    // they are not pinned to the bit.)
    const auto p = gen::uniform_cube(1, 42);
    EXPECT_EQ(p[0].x, -0x1.aa1fd347cf45p-1);
    EXPECT_EQ(p[0].y, -0x1.efb267992eec8p-3);
    EXPECT_EQ(p[0].z, 0x1.70ba9991cf24cp-2);
    gen::Rng rng(0);
    EXPECT_EQ(rng.next(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Generators, Shapes) {
    for (const Vec3& p : gen::uniform_cube(1000, 1))
        EXPECT_TRUE(std::abs(p.x) <= 1 && std::abs(p.y) <= 1 && std::abs(p.z) <= 1);
    for (const Vec3& p : gen::uniform_ball(1000, 1)) EXPECT_LE(length_squared(p), 1.0);
    for (const Vec3& p : gen::on_sphere(1000, 1)) EXPECT_NEAR(length(p), 1.0, 1e-15);
    for (const Vec3& p : gen::cube_surface(1000, 1)) {
        const int on = (std::abs(p.x) == 1) + (std::abs(p.y) == 1) + (std::abs(p.z) == 1);
        EXPECT_GE(on, 1) << "not exactly on a face";
    }
    const auto l = gen::lattice(3);
    ASSERT_EQ(l.size(), 27u);
    EXPECT_EQ(l[5], (Vec3{2, 1, 0}));  // x fastest
    const auto c = gen::cylinder(3, 8);
    ASSERT_EQ(c.size(), 24u);
    EXPECT_EQ(c[0].z, 0.0);
    EXPECT_EQ(c[8].z, 0.5);
    EXPECT_EQ(c[23].z, 1.0);
    for (const Vec3& p : c) EXPECT_NEAR(p.x * p.x + p.y * p.y, 1.0, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Lattices: all k^3 integer points of a cube; the hull is the cube, with every other point on
// a face, an edge or inside.

class LatticeTest : public testing::TestWithParam<int> {};

TEST_P(LatticeTest, IsTheCube) {
    const int k = GetParam();
    const auto pts = gen::lattice(k);
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    expect_box(hull, {0, 0, 0}, {double(k - 1), double(k - 1), double(k - 1)});
}

INSTANTIATE_TEST_SUITE_P(Shapes, LatticeTest, testing::Values(2, 3, 4, 5, 6, 50));

// ---------------------------------------------------------------------------------------------
// Points exactly on the faces of [-1,1]^3 plus its corners: no face point may become a vertex.

class CubeSurfaceTest : public testing::TestWithParam<int> {};

TEST_P(CubeSurfaceTest, IsTheCube) {
    auto pts = gen::cube_surface(static_cast<std::size_t>(GetParam()), 11);
    for (const Vec3& c : corners(-1, 1)) pts.push_back(c);
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    expect_box(hull, {-1, -1, -1}, {1, 1, 1});
}

INSTANTIATE_TEST_SUITE_P(Shapes, CubeSurfaceTest, testing::Values(1000, 10000, 100000));

// ---------------------------------------------------------------------------------------------
// Duplicates.

std::vector<Vec3> random_set(int which, std::size_t n, std::uint64_t seed) {
    return which == 0 ? gen::uniform_cube(n, seed) : gen::uniform_ball(n, seed);
}

class DuplicateTest : public testing::TestWithParam<int> {};  // 0: cube, 1: ball

// pts is base followed by copies of it (point i's copies at i + k * base.size()): the hull must
// be valid, with as many vertices as base's hull, each a copy of one of base's hull vertices.
void expect_copies_collapse(const std::vector<Vec3>& base, const std::vector<Vec3>& pts) {
    const int n = static_cast<int>(base.size());
    const Hull ref = build(base);
    ASSERT_EQ(ref.status, HullStatus::Ok) << ref.message;
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    EXPECT_EQ(hull.vertices.size(), ref.vertices.size());
    std::set<int> from_base;
    for (int v : hull.vertices) from_base.insert(v % n);
    EXPECT_EQ(std::vector<int>(from_base.begin(), from_base.end()), ref.vertices)
        << "the hull of the copies has other points than the hull of the originals";
}

// Every point three times: each hull vertex once, the same vertices as without the copies.
TEST_P(DuplicateTest, ExactCopies) {
    const std::size_t n = 1000;
    const auto base = random_set(GetParam(), n, 21);
    std::vector<Vec3> pts;
    for (int copy = 0; copy < 3; ++copy) pts.insert(pts.end(), base.begin(), base.end());
    expect_copies_collapse(base, pts);
}

// Copies moved by a quarter of the tolerance: within the tolerance of the original, so they
// must collapse into it exactly as exact copies do.
TEST_P(DuplicateTest, CopiesWithinTolerance) {
    const std::size_t n = 1000;
    const auto base = random_set(GetParam(), n, 22);
    const double shift = 0.25 * derived_tolerance(base) / std::sqrt(3.0);
    gen::Rng rng(99);
    std::vector<Vec3> pts = base;
    for (int copy = 0; copy < 2; ++copy)
        for (const Vec3& p : base)
            pts.push_back(p + Vec3{rng.uniform11(), rng.uniform11(), rng.uniform11()} * shift);
    expect_copies_collapse(base, pts);
}

INSTANTIATE_TEST_SUITE_P(Shapes, DuplicateTest, testing::Values(0, 1),
                         [](const auto& test_info) {
                             return test_info.param == 0 ? "Cube" : "Ball";
                         });

// Copies moved by 1e-14 .. 1e-12 relative, far more than the tolerance (about 2e-15 here):
// such a copy can be truly outside the original hull, so the exact hull may have a few
// vertices more (Qhull too keeps them). What must hold: a valid hull, no two vertices at one
// place (checked by expect_valid), every vertex a copy of an original vertex, every original
// vertex represented.
class NearCopyTest : public testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(NearCopyTest, ValidAndSameCorners) {
    const auto [which, rel] = GetParam();
    const std::size_t n = 1000;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const auto base = random_set(which, n, seed);
        gen::Rng rng(seed + 100);
        std::vector<Vec3> pts = base;
        for (int copy = 0; copy < 2; ++copy)
            for (const Vec3& p : base)
                pts.push_back({p.x * (1 + rel * rng.uniform11()),
                               p.y * (1 + rel * rng.uniform11()),
                               p.z * (1 + rel * rng.uniform11())});
        const Hull ref = build(base);
        ASSERT_EQ(ref.status, HullStatus::Ok) << ref.message;
        const Hull hull = build(pts);
        // Clusters of copies a few tolerances wide are where tolerance-based merging decides
        // the most: merged planes through such a cluster leave its points up to about five
        // tolerances off (measured: 5.2 at worst over 120 such builds), so here 8, not 4.
        expect_valid(hull, pts, 2 * kFactor);
        std::set<int> from_base;
        for (int v : hull.vertices) from_base.insert(v % static_cast<int>(n));
        EXPECT_EQ(std::vector<int>(from_base.begin(), from_base.end()), ref.vertices);
        const auto qh = qhull_hull(pts, kQhullOptions, false);
        std::cout << "[ info ] near-copies " << rel << " seed " << seed << ": "
                  << ref.vertices.size() << " original vertices, " << hull.vertices.size()
                  << " with copies (Qhull: " << qh.vertices.size() << ")\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, NearCopyTest,
                         testing::Combine(testing::Values(0, 1),
                                          testing::Values(1e-14, 1e-13, 1e-12)),
                         [](const auto& test_info) {
                             const int which = std::get<0>(test_info.param);
                             const double rel = std::get<1>(test_info.param);
                             return std::string(which == 0 ? "Cube" : "Ball") + "_rel1em" +
                                    std::to_string(static_cast<int>(std::lround(-std::log10(rel))));
                         });

// ---------------------------------------------------------------------------------------------
// Cylinders: a prism over a regular polygon.

// Two rings: the hull is the prism itself, two per_ring-gons and per_ring rectangles.
TEST(Cylinder, TwoRingsIsAPrism) {
    const int m = 1000;
    const auto pts = gen::cylinder(2, m);
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    EXPECT_EQ(hull.vertices.size(), 2u * m);
    EXPECT_EQ(hull.faces.size(), std::size_t(m) + 2);
    EXPECT_EQ(hull.edge_count(), 3u * m);
    int caps = 0, sides = 0;
    for (const HullFace& f : hull.faces) {
        if (f.vertices.size() == std::size_t(m)) ++caps;
        if (f.vertices.size() == 4) ++sides;
    }
    EXPECT_EQ(caps, 2) << "top and bottom must each be one face of " << m << " vertices";
    EXPECT_EQ(sides, m);
}

// Fine rings: containment, convexity, every end-ring point a vertex, and agreement with Qhull.
TEST(Cylinder, FineRingsValid) {
    const int rings = 50, m = 64;
    const auto pts = gen::cylinder(rings, m);
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    const std::set<int> vs(hull.vertices.begin(), hull.vertices.end());
    for (int j = 0; j < m; ++j) {
        EXPECT_TRUE(vs.count(j)) << "bottom ring point " << j << " is not a vertex";
        EXPECT_TRUE(vs.count((rings - 1) * m + j)) << "top ring point " << j << " is not a vertex";
    }
    const auto qh = qhull_hull(pts, kQhullOptions, false);
    ASSERT_TRUE(qh.ok) << qh.message;
    EXPECT_EQ(hull.vertices, qh.vertices);
}

// The middle rings' points lie exactly on the vertical edges (same x, y as the end rings), so
// the exact hull is the same prism as with two rings: they must not be vertices.
TEST(Cylinder, FineRingsExactPrism) {
    const int rings = 50, m = 64;
    const auto pts = gen::cylinder(rings, m);
    const Hull hull = build(pts);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    EXPECT_EQ(hull.vertices.size(), 2u * m);
    EXPECT_EQ(hull.faces.size(), std::size_t(m) + 2);
    EXPECT_EQ(hull.edge_count(), 3u * m);
}

// ---------------------------------------------------------------------------------------------
// Large flat faces: caps of hundreds or thousands of points that lie exactly, or within the
// rounding of a rotation, in one plane. A merged face's plane comes from sums over its vertices
// and its parts; plain sums lose about an ulp a term, and the cap of rbox's 1000-point cone
// ended 7 tolerances from its own plane.

// rbox's cone ('rbox n r s Z1 G<gap> D3'), made as rbox makes it: the apex (0, 0, -1/2), then
// at each of n angles (a running sum of 2 pi / n) two points, (cos t, sin t, 1) and
// ((1 - gap) cos t, (1 - gap) sin t, 1), each scaled to length 1/2. Each ring lies in a plane
// z = const up to the rounding of its scale (an ulp); the inner ring is the cap.
std::vector<Vec3> rbox_cone(int n, double gap) {
    std::vector<Vec3> pts{{0, 0, -0.5}};
    double t = 0;
    for (int k = 0; k < n; ++k) {
        t += 2 * std::numbers::pi / n;
        for (double r : {1.0, 1 - gap}) {
            const Vec3 p{r * std::cos(t), r * std::sin(t), 1};
            pts.push_back(p * (0.5 / length(p)));
        }
    }
    return pts;
}

// A regular n-gon of radius `radius` at height z.
std::vector<Vec3> regular_polygon(int n, double radius, double z) {
    std::vector<Vec3> pts;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        pts.push_back({radius * std::cos(t), radius * std::sin(t), z});
    }
    return pts;
}

// Turned by 0.7 radians about (1, 2, 3): no face is along an axis any more, and rounding
// leaves each point within an ulp or so of its exact plane.
std::vector<Vec3> rotated(std::vector<Vec3> pts) {
    const double l = std::sqrt(14.0), ux = 1 / l, uy = 2 / l, uz = 3 / l;
    const double c = std::cos(0.7), s = std::sin(0.7), C = 1 - c;
    const Vec3 row[3] = {{c + ux * ux * C, ux * uy * C - uz * s, ux * uz * C + uy * s},
                         {uy * ux * C + uz * s, c + uy * uy * C, uy * uz * C - ux * s},
                         {uz * ux * C - uy * s, uz * uy * C + ux * s, c + uz * uz * C}};
    for (Vec3& p : pts) p = {dot(row[0], p), dot(row[1], p), dot(row[2], p)};
    return pts;
}

// A prism over a regular n-gon: two caps of n vertices, n rectangles.
std::vector<Vec3> prism(int n) {
    std::vector<Vec3> pts = regular_polygon(n, 0.5, -0.5);
    for (const Vec3& p : regular_polygon(n, 0.5, 0.5)) pts.push_back(p);
    return pts;
}

// A pyramid over a regular n-gon: its base of n vertices, n triangles.
std::vector<Vec3> pyramid(int n) {
    std::vector<Vec3> pts = regular_polygon(n, 1, 0);
    pts.push_back({0, 0, -0.3});
    return pts;
}

struct FlatFaceCase {
    std::string name;
    std::function<std::vector<Vec3>()> points;
    std::size_t faces;     // of the exact hull, every point a vertex
    std::size_t cap;       // vertices of its largest face
    bool every_iteration;  // also checked by the incremental validator after every iteration
};

void PrintTo(const FlatFaceCase& c, std::ostream* os) { *os << c.name; }

std::vector<Vec3> rbox_file(const std::string& name) {
    const auto path = std::filesystem::path(HULLSCOPE_TEST_DATA_DIR) / "rbox" / name;
    return read_points(path.string()).points;
}

// A cone of n points a ring: the cap, n quadrilaterals and n triangles.
FlatFaceCase cone_case(const std::string& name, std::function<std::vector<Vec3>()> points,
                       int n, bool every_iteration) {
    return {name, std::move(points), std::size_t(2 * n + 1), std::size_t(n), every_iteration};
}

// The stepwise check costs the square of the cap's size a step (every edge of a changed face
// against every vertex of the face across it), so the 3000-gons are checked when finished.
std::vector<FlatFaceCase> flat_face_cases() {
    std::vector<FlatFaceCase> all;
    all.push_back(cone_case("RboxCone1000", [] { return rbox_file("cone_1000.txt"); }, 1000, true));
    all.push_back(cone_case("RboxCone1000Gap05", [] { return rbox_file("cone_1000_G0.5.txt"); },
                            1000, true));
    for (int n : {100, 700, 3000})
        all.push_back(cone_case("Cone" + std::to_string(n), [n] { return rbox_cone(n, 0.1); }, n,
                                n <= 1000));
    all.push_back(cone_case("Cone3000Gap05", [] { return rbox_cone(3000, 0.5); }, 3000, false));
    for (int n : {300, 1000, 3000}) {
        const std::size_t m = static_cast<std::size_t>(n);
        all.push_back({"RotatedPrism" + std::to_string(n), [n] { return rotated(prism(n)); },
                       m + 2, m, n <= 1000});
        all.push_back({"RotatedPyramid" + std::to_string(n), [n] { return rotated(pyramid(n)); },
                       m + 1, m, n <= 1000});
    }
    return all;
}

class FlatFaceTest : public testing::TestWithParam<FlatFaceCase> {};

// Every vertex of every face within the validator's limit of its plane (after every iteration
// where asked), the caps one face each, every point a vertex, as Qhull has it.
TEST_P(FlatFaceTest, CapsStayFlat) {
    const FlatFaceCase& c = GetParam();
    const std::vector<Vec3> pts = c.points();
    if (c.every_iteration) {
        QuickHull3D stepped;
        ASSERT_EQ(stepped.start(pts), HullStatus::Ok);
        IncrementalValidator validator(stepped);
        do {
            const ValidationReport now = validator.check();
            ASSERT_TRUE(now.ok()) << "iteration " << stepped.iteration() << ":\n" << issues_text(now);
        } while (stepped.step());
    }
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    const ValidationReport report = validate(hull, pts);
    EXPECT_LE(report.max_unflatness, hull.tolerance) << "a vertex is that far off its face's plane";
    EXPECT_EQ(hull.vertices.size(), pts.size());
    EXPECT_EQ(hull.faces.size(), c.faces);
    std::size_t largest = 0;
    for (const HullFace& f : hull.faces) largest = std::max(largest, f.vertices.size());
    EXPECT_EQ(largest, c.cap) << "a cap split into several faces";
    const auto qh = qhull_hull(pts, kQhullOptions, false);
    ASSERT_TRUE(qh.ok) << qh.message;
    EXPECT_EQ(hull.vertices, qh.vertices);
    EXPECT_EQ(static_cast<std::size_t>(qh.facet_count), c.faces);
}

INSTANTIATE_TEST_SUITE_P(Shapes, FlatFaceTest, testing::ValuesIn(flat_face_cases()),
                         [](const auto& test_info) { return test_info.param.name; });

// ---------------------------------------------------------------------------------------------
// Far from the origin and tiny: the tolerance grows (shrinks) with the coordinates.

struct Placement {
    const char* name;
    double scale;
    double shift;
    bool same_vertices;  // well conditioned: the vertex set must match the unmoved input's
};

// For gtest's test names and messages (else it prints the struct's bytes).
void PrintTo(const Placement& where, std::ostream* os) { *os << where.name; }

std::vector<Vec3> place(std::vector<Vec3> pts, const Placement& where) {
    for (Vec3& p : pts)
        p = Vec3{p.x * where.scale + where.shift, p.y * where.scale + where.shift,
                 p.z * where.scale + where.shift};
    return pts;
}

class PlacementTest : public testing::TestWithParam<Placement> {};

// The cube's face coordinates stay exact under these moves (1e9 + 1 is a double; all the points
// of a face scale to the same value), so the hull is still exactly the box.
TEST_P(PlacementTest, CubeSurface) {
    const Placement where = GetParam();
    auto base = gen::cube_surface(10000, 31);
    for (const Vec3& c : corners(-1, 1)) base.push_back(c);
    const auto pts = place(base, where);
    const Hull hull = build(pts);
    expect_valid(hull, pts);
    const double lo = -1 * where.scale + where.shift, hi = 1 * where.scale + where.shift;
    expect_box(hull, {lo, lo, lo}, {hi, hi, hi});
}

TEST_P(PlacementTest, RandomClouds) {
    const Placement where = GetParam();
    for (int which : {0, 1}) {
        SCOPED_TRACE(which == 0 ? "uniform cube" : "uniform ball");
        const auto base = random_set(which, 2000, 32);
        const auto pts = place(base, where);
        const Hull ref = build(base);
        ASSERT_EQ(ref.status, HullStatus::Ok) << ref.message;
        const Hull hull = build(pts);
        expect_valid(hull, pts);
        if (where.same_vertices) {
            EXPECT_EQ(hull.vertices, ref.vertices);
        } else {
            // Rounding the moved coordinates may flip points that were within a tolerance of
            // the boundary, but no point deep inside may become a vertex.
            const double limit = 2 * kFactor * hull.tolerance / where.scale;
            for (int v : hull.vertices) {
                const double d = test::distance_above(ref, base[static_cast<std::size_t>(v)]);
                EXPECT_GE(d, -limit) << "vertex " << v << " lies " << -d
                                     << " inside the unmoved hull (in unmoved units)";
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, PlacementTest,
                         testing::Values(Placement{"Shift1e6", 1, 1e6, true},
                                         Placement{"Shift1e9", 1, 1e9, false},
                                         Placement{"Scale1em9", 1e-9, 0, true},
                                         Placement{"Scale1em9Shift1em3", 1e-9, 1e-3, false}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

}  // namespace
}  // namespace hullscope
