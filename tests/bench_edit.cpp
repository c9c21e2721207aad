// Edits of a hull (EditableHull) against a full rebuild, and against CGAL 5.5's dynamic hull (a
// Delaunay_triangulation_3 with the Exact_predicates_inexact_constructions_kernel, whose hull
// vertices are those adjacent to its infinite vertex; support/cgal_dynamic_hull.hpp). For hulls
// of 100, 1,000 and 10,000 vertices (points on the unit sphere) and for a hull with 10^5 interior
// points (1,000 points on the unit sphere and 10^5 uniform in the ball of radius 0.95, all inside
// the sphere points' hull): the median and 99th percentile time of one add of an outside point
// (radius 1 + 1e-3), one add of an inside point (radius 0.5), one removal of a hull vertex and
// one move of a hull vertex to another point on the sphere (CGAL: a remove and an insert), and of
// a fresh build of the same set (hullscope: a new QuickHull3D; CGAL: a new triangulation). Then
// the edits a 16 ms frame holds: 16 ms over the median of each kind (not a count run back to
// back). README "Editing a hull".
//
//   bench_edit           every row, about two minutes (the 10^4 and 10^5 rows most of it,
//                        CGAL's adds inside a sphere most of those)
//   bench_edit --quick   the 100 and 1,000 rows, a few edits each (ctest's bench_edit_smoke)
//
// Both libraries see the same points and the same edits, one after the other inside each
// iteration, so that the machine's drift falls on both alike. Each is made again (untimed) every
// 10 outside adds, so that it keeps about its first vertex count; after a removal a point on the
// sphere is added (untimed) for the same reason. Without CGAL (libcgal-dev) its columns say so.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "hullscope/editable_hull.hpp"
#include "hullscope/quickhull.hpp"
#if defined(HULLSCOPE_HAVE_CGAL)
#include "cgal_dynamic_hull.hpp"
#endif

using namespace hullscope;

namespace {

using test::median;
using test::time_ms;

Vec3 on_sphere(std::mt19937_64& rng, double r) {
    std::normal_distribution<double> g;
    for (;;) {
        const Vec3 v{g(rng), g(rng), g(rng)};
        const double l = length(v);
        if (l > 1e-9) return v * (r / l);
    }
}

Vec3 in_ball(std::mt19937_64& rng, double r) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (;;) {
        const Vec3 v{u(rng), u(rng), u(rng)};
        if (dot(v, v) <= 1) return v * r;
    }
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// One library's times on one row, microseconds.
struct Times {
    std::vector<double> outside, inside, removal, move, rebuild;
    std::size_t vertices = 0;
};

struct Row {
    std::string name;
    int sphere = 0;  // points on the unit sphere
    int ball = 0;    // and uniform in the ball of radius 0.95
};

std::string us(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, t < 100 ? "%.1f" : "%.0f", t);
    return buf;
}
std::string with_p99(const std::vector<double>& v) { return us(median(v)) + " (" + us(percentile(v, 0.99)) + ")"; }
std::string per_frame(const std::vector<double>& v) {
    const double k = 16000 / median(v);
    char buf[32];
    std::snprintf(buf, sizeof buf, k < 1 ? "%.2f" : k < 10 ? "%.1f" : "%.0f", k);
    return buf;
}

// A pick among n vertices from a number in [0, 1).
int pick(const std::vector<int>& vertices, double u) {
    return vertices[std::min(vertices.size() - 1, static_cast<std::size_t>(u * static_cast<double>(vertices.size())))];
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
#if defined(HULLSCOPE_HAVE_CGAL)
    constexpr bool kCgal = true;
#else
    constexpr bool kCgal = false;
    std::printf("(no CGAL when this was built: libcgal-dev was not found; its columns are left out)\n\n");
#endif
    const std::vector<Row> rows = {{"100 on the sphere", 100, 0},
                                   {"1,000 on the sphere", 1000, 0},
                                   {"10,000 on the sphere", 10000, 0},
                                   {"1,000 on the sphere + 10^5 in the ball r 0.95", 1000, 100000}};
    std::vector<std::pair<Times, Times>> results;  // hullscope, CGAL
    for (const Row& row : rows) {
        if (quick && row.sphere + row.ball > 1000) break;
        std::mt19937_64 rng(static_cast<std::uint64_t>(row.sphere + row.ball));
        std::vector<Vec3> points;
        for (int i = 0; i < row.sphere; ++i) points.push_back(on_sphere(rng, 1));
        for (int i = 0; i < row.ball; ++i) points.push_back(in_ball(rng, 0.95));
        const int n = row.sphere + row.ball;
        const int reps = quick ? 5 : n >= 10000 ? 21 : 101;
        const int cheap_reps = quick ? 20 : 1000;
        Times hs, cg;

        // Adds, outside and inside, the hull made again (untimed) every 10 outside adds.
        auto h_ptr = std::make_unique<EditableHull>(points);
#if defined(HULLSCOPE_HAVE_CGAL)
        auto c_ptr = std::make_unique<test::CgalDynamicHull>(points);
#endif
        for (int i = 0; i < cheap_reps; ++i) {
            if (i % 10 == 0 && i > 0) {
                h_ptr = std::make_unique<EditableHull>(points);
#if defined(HULLSCOPE_HAVE_CGAL)
                c_ptr = std::make_unique<test::CgalDynamicHull>(points);
#endif
            }
            const Vec3 p = on_sphere(rng, 1 + 1e-3);
            const Vec3 q = on_sphere(rng, 0.5);
            hs.outside.push_back(1e3 * time_ms([&] { h_ptr->add(p); }));
#if defined(HULLSCOPE_HAVE_CGAL)
            cg.outside.push_back(1e3 * time_ms([&] { c_ptr->insert(p); }));
#endif
            hs.inside.push_back(1e3 * time_ms([&] { h_ptr->add(q); }));
#if defined(HULLSCOPE_HAVE_CGAL)
            cg.inside.push_back(1e3 * time_ms([&] { c_ptr->insert(q); }));
#endif
        }

        // Removals of a hull vertex, moves of one, and rebuilds, on the hulls the adds left.
        EditableHull& h = *h_ptr;
        int rebuilt = 0;  // removals and moves that fell back to a rebuild
        std::uniform_real_distribution<double> unit(0, 1);
        for (int i = 0; i < reps; ++i) {
            const double u_remove = unit(rng), u_move = unit(rng);
            const Vec3 readd = on_sphere(rng, 1), to = on_sphere(rng, 1);

            const int v = pick(h.hull().vertices, u_remove);
            hs.removal.push_back(1e3 * time_ms([&] { h.remove(v); }));
            rebuilt += h.last_work() == EditWork::Rebuild;
            h.add(readd);  // untimed: the hull keeps its size
            const int w = pick(h.hull().vertices, u_move);
            hs.move.push_back(1e3 * time_ms([&] { h.move(w, to); }));
            rebuilt += h.last_work() == EditWork::Rebuild;
            const std::vector<Vec3> now = h.points();
            HullOptions options;
            options.tolerance = h.tolerance();
            QuickHull3D qh;
            hs.rebuild.push_back(1e3 * time_ms([&] { qh.build(now, options); }));

#if defined(HULLSCOPE_HAVE_CGAL)
            test::CgalDynamicHull& c = *c_ptr;
            const int cv = pick(c.hull_vertices(), u_remove);
            cg.removal.push_back(1e3 * time_ms([&] { c.remove(cv); }));
            c.insert(readd);
            const int cw = pick(c.hull_vertices(), u_move);
            cg.move.push_back(1e3 * time_ms([&] { c.move(cw, to); }));
            const std::vector<Vec3> cnow = c.points();
            cg.rebuild.push_back(1e3 * time_ms([&] { test::CgalDynamicHull fresh(cnow); }));
#endif
        }
        hs.vertices = h.hull().vertices.size();
#if defined(HULLSCOPE_HAVE_CGAL)
        cg.vertices = static_cast<std::size_t>(c_ptr->hull_vertex_count());
#endif
        // CGAL's add inside depends on what is inside already: into a hollow sphere (the first after
        // each remake) the point is in every cell's circumsphere and the whole triangulation is redone.
        std::vector<double> first_inside;
        for (std::size_t i = 0; i < cg.inside.size(); i += 10) first_inside.push_back(cg.inside[i]);
        std::printf("%s: %zu vertices (hullscope)", row.name.c_str(), hs.vertices);
        if (kCgal) std::printf(", %zu (CGAL)", cg.vertices);
        std::printf("; hullscope's vertex removals and moves rebuilt: %d of %d", rebuilt, 2 * reps);
        if (kCgal) std::printf("; CGAL's first add inside after each remake: %s us", with_p99(first_inside).c_str());
        std::printf("\n");
        std::fflush(stdout);
        results.emplace_back(std::move(hs), std::move(cg));
    }

    std::printf("\nmicroseconds, median (99th percentile); hs: hullscope's EditableHull, CGAL: Delaunay_triangulation_3%s\n\n",
                kCgal ? "" : " (left out: not built with CGAL)");
    std::printf("| input | vertices | add outside hs | CGAL | add inside hs | CGAL | remove a vertex hs | CGAL | move hs | CGAL | rebuild hs | CGAL |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::size_t r = 0;
    for (const auto& [hs, cg] : results) {
        const auto cgal = [&](const std::vector<double>& v) { return kCgal ? with_p99(v) : std::string("-"); };
        std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", rows[r++].name.c_str(),
                    hs.vertices, with_p99(hs.outside).c_str(), cgal(cg.outside).c_str(), with_p99(hs.inside).c_str(),
                    cgal(cg.inside).c_str(), with_p99(hs.removal).c_str(), cgal(cg.removal).c_str(),
                    with_p99(hs.move).c_str(), cgal(cg.move).c_str(), us(median(hs.rebuild)).c_str(),
                    kCgal ? us(median(cg.rebuild)).c_str() : "-");
    }

    std::printf("\nedits a 16 ms frame holds: 16 ms / the median of one edit, hullscope / CGAL\n\n");
    std::printf("| input | add outside | add inside | remove a vertex | move | rebuild |\n");
    std::printf("|---|---|---|---|---|---|\n");
    r = 0;
    for (const auto& [hs, cg] : results) {
        const auto both = [&](const std::vector<double>& a, const std::vector<double>& b) {
            return per_frame(a) + " / " + (kCgal ? per_frame(b) : std::string("-"));
        };
        std::printf("| %s | %s | %s | %s | %s | %s |\n", rows[r++].name.c_str(), both(hs.outside, cg.outside).c_str(),
                    both(hs.inside, cg.inside).c_str(), both(hs.removal, cg.removal).c_str(),
                    both(hs.move, cg.move).c_str(), both(hs.rebuild, cg.rebuild).c_str());
    }
    return 0;
}
