// EditableHull: long random edit sequences checked after every edit against the validator and a
// fresh build of the current points; the event stream of an edit run checked and replayed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "hullscope/editable_hull.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/stream_check.hpp"
#include "hullscope/validate.hpp"

namespace hullscope {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Vec3 on_sphere(Rng& rng) {
    for (;;) {
        const Vec3 v{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        const double l = length(v);
        if (l > 0.1 && l <= 1) return v * (1 / l);
    }
}

struct Shape {
    std::string name;
    std::vector<Vec3> points;
    // A point of the shape's kind: scale < 1 inside, > 1 outside.
    Vec3 (*make)(Rng&, double scale);
};

Vec3 ball_point(Rng& rng, double scale) { return on_sphere(rng) * (scale * std::cbrt(uniform(rng, 0.2, 1))); }
Vec3 cube_face_point(Rng& rng, double scale) {  // on a face of the cube [-scale, scale]^3
    Vec3 p{uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -scale, scale)};
    const int axis = static_cast<int>(rng() % 3);
    const double s = (rng() & 1) ? scale : -scale;
    (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = s;
    return p;
}
Vec3 lattice_point(Rng& rng, double scale) {  // a lattice point of spacing 0.25, scaled
    auto c = [&] { return (static_cast<double>(rng() % 9) - 4) * 0.25 * scale; };
    return {c(), c(), c()};
}
Vec3 slab_point(Rng& rng, double scale) {  // nearly coplanar: z within 1e-9 of 0
    return {uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -1e-9, 1e-9) * scale + 0.3 * (scale - 1)};
}

std::vector<Shape> shapes() {
    Rng rng(5);
    std::vector<Shape> out;
    auto fill = [&](std::string name, Vec3 (*make)(Rng&, double), int n) {
        Shape s{std::move(name), {}, make};
        for (int i = 0; i < n; ++i) s.points.push_back(make(rng, 1));
        out.push_back(std::move(s));
    };
    fill("ball", ball_point, 200);
    fill("cube faces", cube_face_point, 200);
    fill("lattice", lattice_point, 150);
    fill("near-coplanar slab", slab_point, 120);
    // the slab needs a point off it, or it is flat
    out.back().points.push_back({0, 0, 0.5});
    return out;
}

// The hull with its vertices as indices into points() (ids compacted), for validate().
Hull compacted(const EditableHull& h) {
    Hull hull = h.hull();
    const std::vector<int> ids = h.ids();
    for (int& v : hull.vertices)
        v = static_cast<int>(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin());
    return hull;
}

// The vertex set of a fresh build of the current points, as ids.
std::vector<int> fresh_vertices(const EditableHull& h, Hull* out = nullptr) {
    HullOptions options;
    options.tolerance = h.tolerance();
    const std::vector<Vec3> pts = h.points();
    const std::vector<int> ids = h.ids();
    QuickHull3D qh;
    Hull fresh = qh.build(pts, options);
    std::vector<int> v;
    for (int i : fresh.vertices) v.push_back(ids[static_cast<std::size_t>(i)]);
    if (out) *out = std::move(fresh);
    return v;
}

// One random edit: an add outside or inside, a removal of a vertex or of a non-vertex, a move,
// a merge of a few points.
std::string random_edit(EditableHull& h, const Shape& s, Rng& rng) {
    const Hull now = h.hull();
    const std::vector<int> ids = h.ids();
    const std::set<int> vertices(now.vertices.begin(), now.vertices.end());
    const int kind = static_cast<int>(rng() % 7);
    auto pick = [&](bool vertex) {
        std::vector<int> c;
        for (int id : ids)
            if (vertices.count(id) == (vertex ? 1u : 0u)) c.push_back(id);
        return c.empty() ? -1 : c[rng() % c.size()];
    };
    switch (kind) {
        case 0: return "add outside " + std::to_string(h.add(s.make(rng, uniform(rng, 1.01, 1.3))));
        case 1: return "add inside " + std::to_string(h.add(s.make(rng, uniform(rng, 0.2, 0.95))));
        case 2: {
            const int v = pick(true);
            if (v < 0 || ids.size() < 12) return "none";
            h.remove(v);
            return "remove vertex " + std::to_string(v);
        }
        case 3: {
            const int v = pick(false);
            if (v < 0) return "none";
            h.remove(v);
            return "remove interior " + std::to_string(v);
        }
        case 4: {
            const int v = ids[rng() % ids.size()];
            return "move " + std::to_string(v) + " to " + std::to_string(h.move(v, s.make(rng, uniform(rng, 0.5, 1.2))));
        }
        case 5: {
            std::vector<Vec3> more;
            for (int i = 0; i < 8; ++i) more.push_back(s.make(rng, uniform(rng, 0.5, 1.25)));
            h.merge(more);
            return "merge 8";
        }
        default: return "add on the surface " + std::to_string(h.add(s.make(rng, 1)));
    }
}

TEST(EditableHull, EveryEditGivesTheFreshHull) {
    for (const Shape& s : shapes()) {
        SCOPED_TRACE(s.name);
        EditableHull h(s.points);
        ASSERT_EQ(h.status(), HullStatus::Ok);
        Rng rng(17);
        int incremental = 0, bookkeeping = 0, holes_closed = 0;
        for (int edit = 0; edit < 150; ++edit) {
            const std::string what = random_edit(h, s, rng);
            SCOPED_TRACE("edit " + std::to_string(edit) + ": " + what);
            incremental += h.last_work() == EditWork::Incremental;
            bookkeeping += h.last_work() == EditWork::Bookkeeping;
            holes_closed += what.starts_with("remove vertex") && h.last_work() == EditWork::Incremental;
            const Hull hull = compacted(h);
            ASSERT_EQ(hull.status, HullStatus::Ok);
            const std::vector<Vec3> pts = h.points();
            const ValidationReport report = validate(hull, pts);
            ASSERT_TRUE(report.ok()) << report.issues.front().detail;
            Hull fresh;
            const std::vector<int> expected = fresh_vertices(h, &fresh);
            ASSERT_EQ(h.hull().vertices, expected);
            ASSERT_EQ(hull.faces.size(), fresh.faces.size());
            ASSERT_EQ(h.check_bookkeeping(), "");
        }
        // The sequences exercise every path but the rebuild (RemovalFallsBackToARebuild).
        EXPECT_GT(incremental, 10);
        EXPECT_GT(bookkeeping, 10);
        EXPECT_GT(holes_closed, 5);
    }
}

// Vertices removed one after another until the hull is a tetrahedron: the holes are closed in
// place while they can be, and rebuilt where not (the interior reference point left outside,
// a flat link that is not convex...), each time the fresh hull.
TEST(EditableHull, RemovalFallsBackToARebuild) {
    Rng rng(11);
    std::vector<Vec3> pts;
    for (int i = 0; i < 60; ++i) pts.push_back(ball_point(rng, 1));
    for (int i = 0; i < 40; ++i) pts.push_back(cube_face_point(rng, 1));
    EditableHull h(pts);
    int holes_closed = 0, rebuilds = 0;
    for (int edit = 0; h.hull().vertices.size() > 4; ++edit) {
        const std::vector<int> vertices = h.hull().vertices;
        const int v = vertices[rng() % vertices.size()];
        SCOPED_TRACE("edit " + std::to_string(edit) + ": remove " + std::to_string(v));
        ASSERT_TRUE(h.remove(v));
        holes_closed += h.last_work() == EditWork::Incremental;
        rebuilds += h.last_work() == EditWork::Rebuild;
        const Hull hull = compacted(h);
        ASSERT_EQ(hull.status, HullStatus::Ok);
        if (hull.dimension < 3) break;
        const ValidationReport report = validate(hull, h.points());
        ASSERT_TRUE(report.ok()) << report.issues.front().detail;
        Hull fresh;
        ASSERT_EQ(h.hull().vertices, fresh_vertices(h, &fresh));
        ASSERT_EQ(hull.faces.size(), fresh.faces.size());
        ASSERT_EQ(h.check_bookkeeping(), "");
    }
    EXPECT_GT(holes_closed, 20);
    EXPECT_GT(rebuilds, 0);
}

// A merge of many points at once (more than the grid takes one at a time) just inside the
// sphere, then removals that uncover them: each point is sorted once, no removed point comes back.
TEST(EditableHull, RemovalsAfterABigMerge) {
    Rng rng(29);
    std::vector<Vec3> sphere, inside;
    for (int i = 0; i < 300; ++i) sphere.push_back(on_sphere(rng));
    for (int i = 0; i < 600; ++i) inside.push_back(on_sphere(rng) * uniform(rng, 0.99, 0.9999));  // under the lids
    EditableHull h(sphere);
    h.merge(inside);
    int holes_closed = 0;
    for (int edit = 0; edit < 120; ++edit) {
        const std::vector<int> vertices = h.hull().vertices;
        const int v = vertices[rng() % vertices.size()];
        SCOPED_TRACE("edit " + std::to_string(edit) + ": remove " + std::to_string(v));
        ASSERT_TRUE(h.remove(v));
        holes_closed += h.last_work() == EditWork::Incremental;
        ASSERT_EQ(h.check_bookkeeping(), "");
        const Hull now = h.hull();
        EXPECT_FALSE(std::count(now.vertices.begin(), now.vertices.end(), v));
        Hull fresh;
        ASSERT_EQ(now.vertices, fresh_vertices(h, &fresh));
        ASSERT_EQ(now.faces.size(), fresh.faces.size());
    }
    EXPECT_GT(holes_closed, 100);
}

// Vertices with ten and more neighbours, whose lids the small builder makes: the apex of a
// cone over a flat 12-gon (its link flat, one polygon) and over a crown of 12 points at two
// heights, and a corner of a cube whose faces are lattices of points.
TEST(EditableHull, LargeLinksCloseInPlace) {
    auto ring = [](double wave) {
        std::vector<Vec3> pts{{0, 0, 1}, {0, 0, -3}};  // deep below: the reference point stays inside
        for (int i = 0; i < 12; ++i) {
            const double a = 2 * M_PI * i / 12;
            pts.push_back({std::cos(a), std::sin(a), (i % 2) ? wave : 0.0});
        }
        return pts;
    };
    for (const double wave : {0.0, 0.05}) {
        SCOPED_TRACE(wave);
        EditableHull h(ring(wave));
        ASSERT_TRUE(h.remove(0));
        EXPECT_EQ(h.last_work(), EditWork::Incremental);
        Hull fresh;
        EXPECT_EQ(h.hull().vertices, fresh_vertices(h, &fresh));
        EXPECT_EQ(h.hull().faces.size(), fresh.faces.size());
        EXPECT_EQ(h.check_bookkeeping(), "");
    }
    std::vector<Vec3> lattice;
    for (int x = 0; x <= 4; ++x)
        for (int y = 0; y <= 4; ++y)
            for (int z = 0; z <= 4; ++z)
                if (x == 0 || x == 4 || y == 0 || y == 4 || z == 0 || z == 4) lattice.push_back({x * 0.25, y * 0.25, z * 0.25});
    EditableHull cube(lattice);
    ASSERT_EQ(cube.hull().faces.size(), 6u);
    ASSERT_TRUE(cube.remove(0));  // the corner (0, 0, 0)
    EXPECT_EQ(cube.last_work(), EditWork::Incremental);
    Hull fresh;
    EXPECT_EQ(cube.hull().vertices, fresh_vertices(cube, &fresh));
    EXPECT_EQ(cube.hull().faces.size(), fresh.faces.size());
    EXPECT_EQ(cube.check_bookkeeping(), "");
}

TEST(EditableHull, IdsAreInputIndicesAndNeverReused) {
    const std::vector<Vec3> cube{{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}, {0, 0, 0}};
    EditableHull h(cube);
    EXPECT_EQ(h.hull().vertices, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(h.add({0.5, 0, 0}), 9);
    EXPECT_EQ(h.last_work(), EditWork::Bookkeeping);
    EXPECT_EQ(h.add({2, 0, 0}), 10);
    EXPECT_EQ(h.last_work(), EditWork::Incremental);
    EXPECT_TRUE(h.remove(8));
    EXPECT_EQ(h.last_work(), EditWork::Bookkeeping);
    EXPECT_FALSE(h.remove(8));
    EXPECT_FALSE(h.remove(99));
    EXPECT_EQ(h.move(99, {0, 0, 0}), -1);
    EXPECT_EQ(h.move(10, {0.1, 0, 0}), 11);
    EXPECT_EQ(h.last_work(), EditWork::Incremental);  // the vertex's hole closed in place
    EXPECT_EQ(h.hull().vertices, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(h.point_count(), 10);  // 9, two added, 8 removed, 10 moved to 11
    EXPECT_EQ(h.id_count(), 12);
    EXPECT_FALSE(h.contains(10));
    EXPECT_TRUE(h.contains(11));
}

TEST(EditableHull, GrowsFromNothingAndFromFlat) {
    EditableHull h(std::vector<Vec3>{});
    h.add({0, 0, 0});
    h.add({1, 0, 0});
    h.add({0, 1, 0});
    EXPECT_EQ(h.hull().dimension, 2);
    h.add({0, 0, 1});
    EXPECT_EQ(h.hull().dimension, 3);
    EXPECT_EQ(h.hull().vertices.size(), 4u);
    h.add({1, 1, 1});
    EXPECT_EQ(h.hull().vertices.size(), 5u);
}

// The stream of an edit run passes the checker and replays to the same hull.
TEST(EditableHull, EditRunStreamChecksAndReplays) {
    for (const Shape& s : shapes()) {
        SCOPED_TRACE(s.name);
        EventLog log;
        EditableHull h(s.points, {}, &log);
        Rng rng(23);
        for (int edit = 0; edit < 40; ++edit) random_edit(h, s, rng);
        h.finish_narration();
        StreamCheckOptions options;
        options.tolerance = h.tolerance();
        const StreamCheckReport report = check_stream(s.points, log, options);
        ASSERT_TRUE(report.ok()) << report.finding->what << ": " << report.finding->detail << " at step "
                                 << report.finding->step;
        EXPECT_TRUE(report.finished);
        EXPECT_GT(report.stages, 40u);

        Replay replay(s.points, std::move(log));
        replay.seek(replay.step_count() - 1);
        std::set<int> replayed;
        for (const ReplayFace& f : replay.state().faces()) replayed.insert(f.polygon.begin(), f.polygon.end());
        const Hull hull = h.hull();
        EXPECT_EQ(std::vector<int>(replayed.begin(), replayed.end()), hull.vertices);
        EXPECT_EQ(replay.state().face_count(), hull.faces.size());
        for (int id : h.ids()) {
            const PointStatus st = replay.state().point_status(id);
            EXPECT_TRUE(st == PointStatus::Vertex || st == PointStatus::Interior || st == PointStatus::Coplanar)
                << "point " << id;
        }
    }
}

TEST(EditableHull, SplitGivesTwoConvexPieces) {
    Rng rng(3);
    std::vector<Vec3> pts;
    for (int i = 0; i < 300; ++i) pts.push_back(ball_point(rng, 1));
    EditableHull h(pts);
    const auto pieces = h.split_points({0, 0, 1}, 0.1);
    ASSERT_FALSE(pieces[0].empty());
    ASSERT_FALSE(pieces[1].empty());
    HullOptions options;
    options.tolerance = h.tolerance();
    for (int side = 0; side < 2; ++side) {
        QuickHull3D qh;
        const Hull piece = qh.build(pieces[static_cast<std::size_t>(side)], options);
        ASSERT_EQ(piece.status, HullStatus::Ok);
        EXPECT_TRUE(validate(piece, pieces[static_cast<std::size_t>(side)]).ok());
        for (const Vec3& p : piece.positions) {
            const double s = p.z - 0.1;
            EXPECT_TRUE(side == 0 ? s <= 1e-12 : s >= -1e-12);
        }
    }
    // The plane missing the hull: one piece, the whole.
    const auto miss = h.split_points({0, 0, 1}, 5);
    EXPECT_EQ(miss[0].size(), pts.size());
    EXPECT_TRUE(miss[1].empty());
}

TEST(EditableHull, FractureCellsTileTheHull) {
    const std::vector<Vec3> cube{{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
    EditableHull h(cube);
    const auto cells = h.fracture_points(5, 42);
    ASSERT_EQ(cells.size(), 5u);
    EXPECT_EQ(h.fracture_points(5, 42), cells);  // the same seed, the same cells
    double volume = 0;
    for (const auto& cell : cells) {
        QuickHull3D qh;
        const Hull c = qh.build(cell);
        ASSERT_EQ(c.status, HullStatus::Ok);
        // Volume by the divergence theorem over the faces.
        for (const HullFace& f : c.faces) {
            const Vec3 a = c.positions[static_cast<std::size_t>(f.vertices[0])];
            for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i) {
                const Vec3 b = c.positions[static_cast<std::size_t>(f.vertices[i])];
                const Vec3 d = c.positions[static_cast<std::size_t>(f.vertices[i + 1])];
                volume += dot(a, cross(b, d)) / 6;
            }
        }
    }
    EXPECT_NEAR(volume, 8.0, 1e-9);
}

}  // namespace
}  // namespace hullscope
