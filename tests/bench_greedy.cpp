// Greedy hulls of K vertices (HullOptions::max_vertices) against hullscope's full build and
// against Jolt's ConvexHullBuilder with its own vertex limit, on the same points: time and the
// error each leaves (the largest distance of an input point outside its hull).
//
//   bench_greedy               10^6 points uniform in a ball, K = 16, 32, 64, 256; median of 5
//   bench_greedy --repeat 9    rounds
//   bench_greedy --quick       10^4 points, one round (ctest's bench_greedy_smoke: proves it runs)
//
// Each round times, for every K, hullscope's greedy build, hullscope's full build and Jolt's
// Initialize(K) one after the other; a ratio is the median of the rounds' ratios (see
// bench_hull.cpp for why). hullscope's time includes measuring its error (Hull::max_error, part
// of every greedy build); Jolt's does not (its DetermineMaxError runs after the clock stops, once).
// Jolt works in float on points converted once, outside the timing. Without ../shared/peers the
// Jolt columns say so.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "bench_timing.hpp"
#if defined(HULLSCOPE_HAVE_PEERS)
#include "peer_hulls.hpp"
#endif

using namespace hullscope;

namespace {

using test::median;
using test::time_ms;

struct Row {
    int k = 0;
    std::vector<double> greedy_ms, full_ms, jolt_ms, greedy_over_full, greedy_over_jolt;
    Hull greedy;
    std::size_t jolt_vertices = 0;
    double jolt_error = -1;
};

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    int repeat = 5;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) quick = true, repeat = 1;
        else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: bench_greedy [--quick] [--repeat N]\n");
            return 2;
        }
    }
    const std::size_t n = quick ? 10'000 : 1'000'000;
    const std::vector<Vec3> points = gen::uniform_ball(n, 1);
    std::printf("greedy hulls of %zu points uniform in the unit ball, median of %d rounds\n", n, repeat);
#if defined(HULLSCOPE_HAVE_PEERS)
    const auto jolt = test::jolt_points(points);
#else
    std::printf("(no ../shared/peers: the Jolt columns are left out)\n");
#endif

    std::vector<Row> rows;
    for (int k : {16, 32, 64, 256}) {
        rows.emplace_back();
        rows.back().k = k;
    }
    QuickHull3D qh;
    Hull full;
    for (int round = 0; round < repeat; ++round) {
        for (Row& r : rows) {
            HullOptions greedy;
            greedy.max_vertices = r.k;
            const double g = time_ms([&] { r.greedy = qh.build(points, greedy); });
            const double f = time_ms([&] { full = qh.build(points); });
            r.greedy_ms.push_back(g);
            r.full_ms.push_back(f);
            r.greedy_over_full.push_back(g / f);
#if defined(HULLSCOPE_HAVE_PEERS)
            std::unique_ptr<test::JoltGreedyHull> j;
            const double jm = time_ms([&] { j = std::make_unique<test::JoltGreedyHull>(*jolt, r.k); });
            r.jolt_ms.push_back(jm);
            r.greedy_over_jolt.push_back(g / jm);
            r.jolt_vertices = j->result.vertices;
            if (round == 0) r.jolt_error = j->max_error();
#endif
        }
    }

    std::printf("\n%5s | %9s %8s %11s %9s | %9s %10s | %9s %8s %11s %11s\n", "K", "hs ms", "vertices", "error",
                "outside", "full ms", "greedy/full", "jolt ms", "vertices", "error", "hs/jolt");
    for (const Row& r : rows) {
        std::printf("%5d | %9.2f %8zu %11.4g %9d | %9.2f %10.3f |", r.k, median(r.greedy_ms), r.greedy.vertices.size(),
                    r.greedy.max_error, r.greedy.outside_points, median(r.full_ms), median(r.greedy_over_full));
        if (r.jolt_ms.empty())
            std::printf(" %9s %8s %11s %11s\n", "-", "-", "-", "-");
        else
            std::printf(" %9.2f %8zu %11.4g %11.3f\n", median(r.jolt_ms), r.jolt_vertices, r.jolt_error,
                        median(r.greedy_over_jolt));
    }
    std::printf("\nfull hull: %zu vertices\n", full.vertices.size());
    for (const Row& r : rows)
        if (r.greedy.status != HullStatus::Ok) {
            std::printf("K = %d: the greedy build failed: %s\n", r.k, r.greedy.message.c_str());
            return 1;
        }
    return 0;
}
