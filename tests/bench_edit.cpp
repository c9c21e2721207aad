// Edits of a hull (EditableHull) against a full rebuild: for hulls of 100, 1,000 and 10,000
// vertices (points on a sphere), the median and 99th percentile time of one add of an outside
// point, one add of an inside point, one vertex removal and one move, and of a fresh build of
// the same set. README "Editing a hull". --quick: a short pass for ctest.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "bench_timing.hpp"
#include "hullscope/editable_hull.hpp"
#include "hullscope/quickhull.hpp"

using namespace hullscope;

namespace {

Vec3 on_sphere(std::mt19937_64& rng, double r) {
    std::normal_distribution<double> g;
    for (;;) {
        const Vec3 v{g(rng), g(rng), g(rng)};
        const double l = length(v);
        if (l > 1e-9) return v * (r / l);
    }
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::printf("| points on the sphere | vertices | add outside us (p99) | add inside us (p99) | remove a vertex us (p99) | move us (p99) | rebuild us | what a removal costs |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (const int n : {100, 1000, 10000}) {
        if (quick && n > 1000) break;
        std::mt19937_64 rng(static_cast<std::uint64_t>(n));
        std::vector<Vec3> points;
        for (int i = 0; i < n; ++i) points.push_back(on_sphere(rng, 1));
        const int reps = quick ? 5 : n >= 10000 ? 21 : 101;
        const int cheap_reps = quick ? 20 : 1000;
        std::vector<double> outside, inside, removal, move, rebuild;
        // The hull is made again (untimed) every 10 outside adds, so that it keeps about n vertices.
        auto h_ptr = std::make_unique<EditableHull>(points);
        for (int i = 0; i < cheap_reps; ++i) {
            if (i % 10 == 0 && i > 0) h_ptr = std::make_unique<EditableHull>(points);
            EditableHull& h = *h_ptr;
            const Vec3 p = on_sphere(rng, 1 + 1e-3);
            outside.push_back(1e3 * test::time_ms([&] { h.add(p); }));
            const Vec3 q = on_sphere(rng, 0.5);
            inside.push_back(1e3 * test::time_ms([&] { h.add(q); }));
        }
        EditableHull& h = *h_ptr;
        for (int i = 0; i < reps; ++i) {
            const std::vector<int> vertices = h.hull().vertices;
            const int v = vertices[rng() % vertices.size()];
            removal.push_back(1e3 * test::time_ms([&] { h.remove(v); }));
            h.add(on_sphere(rng, 1));  // untimed: the hull keeps its size
            const std::vector<int> after = h.hull().vertices;
            const int w = after[rng() % after.size()];
            const Vec3 to = on_sphere(rng, 1);
            move.push_back(1e3 * test::time_ms([&] { h.move(w, to); }));
            const std::vector<Vec3> now = h.points();
            HullOptions options;
            options.tolerance = h.tolerance();
            QuickHull3D qh;
            rebuild.push_back(1e3 * test::time_ms([&] { qh.build(now, options); }));
        }
        std::printf("| %d | %zu | %.1f (%.1f) | %.1f (%.1f) | %.0f (%.0f) | %.0f (%.0f) | %.0f | %s |\n",
                    n, h.hull().vertices.size(), test::median(outside), percentile(outside, 0.99),
                    test::median(inside), percentile(inside, 0.99), test::median(removal),
                    percentile(removal, 0.99), test::median(move), percentile(move, 0.99), test::median(rebuild),
                    edit_work_name(h.last_work()));
    }
    return 0;
}
