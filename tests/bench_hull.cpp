// hullscope against Qhull on the same in-memory inputs, and the cost of recording events.
//
//   bench_hull                      every input, median of 5 runs
//   bench_hull --input cube-1e6     one input (a name from the table; "list" lists them)
//   bench_hull --repeat 9           runs per measurement
//   bench_hull --quick              small sizes, one run (ctest's bench_smoke: proves it runs)
//
// Times are wall-clock (steady_clock) medians in milliseconds. Each round times hullscope, then
// hullscope with an EventLog, then Qhull, and the ratios are the medians of each round's
// ratios: on a shared machine whose speed drifts by tens of percent over seconds, timing all
// runs of one program before the next made the ratios swing more than the code did.
// hullscope reuses one QuickHull3D per input, as a caller building many hulls would; the logged run gets a fresh EventLog each
// time, made before the clock starts and destroyed after it stops. Qhull's time covers
// qh_new_qhull, collecting the vertices and freeing its memory (see qhull_reference.hpp).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/qhull_reference.hpp"

using namespace hullscope;

namespace {

struct Input {
    std::string name;
    std::function<std::vector<Vec3>(bool quick)> make;
};

std::vector<Input> inputs() {
    // --quick: a hundredth of each size, at most 10^4, so the whole table takes a second.
    auto size = [](bool quick, std::size_t full) {
        return quick ? std::min<std::size_t>(full / 100, 10'000) : full;
    };
    return {
        {"cube-1e4", [=](bool q) { return gen::uniform_cube(size(q, 10'000), 1); }},
        {"cube-1e5", [=](bool q) { return gen::uniform_cube(size(q, 100'000), 1); }},
        {"cube-1e6", [=](bool q) { return gen::uniform_cube(size(q, 1'000'000), 1); }},
        {"ball-1e6", [=](bool q) { return gen::uniform_ball(size(q, 1'000'000), 1); }},
        {"sphere-1e5", [=](bool q) { return gen::on_sphere(size(q, 100'000), 1); }},
        {"gaussian-1e6", [=](bool q) { return gen::gaussian(size(q, 1'000'000), 1); }},
        {"lattice-50", [](bool q) { return gen::lattice(q ? 5 : 50); }},
        {"cube-faces-1e5", [=](bool q) { return gen::cube_surface(size(q, 100'000), 1); }},
    };
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size();
    return m % 2 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
}

template <class F> double time_ms(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

int usage(const char* argv0) {
    std::fprintf(stderr, "usage: %s [--quick] [--input NAME|list] [--repeat N]\n", argv0);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    std::string only;
    int repeat = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--quick") {
            quick = true;
        } else if (arg == "--input" && i + 1 < argc) {
            only = argv[++i];
        } else if (arg == "--repeat" && i + 1 < argc) {
            repeat = std::atoi(argv[++i]);
            if (repeat < 1) return usage(argv[0]);
        } else {
            return usage(argv[0]);
        }
    }
    if (quick) repeat = 1;

    const auto all = inputs();
    if (only == "list") {
        for (const Input& in : all) std::printf("%s\n", in.name.c_str());
        return 0;
    }
    if (!only.empty() && std::none_of(all.begin(), all.end(),
                                      [&](const Input& in) { return in.name == only; })) {
        std::fprintf(stderr, "unknown input '%s' (--input list names them)\n", only.c_str());
        return 2;
    }

    std::printf("median of %d run%s, milliseconds%s\n", repeat, repeat == 1 ? "" : "s",
                quick ? " (--quick: small sizes)" : "");
    std::printf("%-15s %9s %11s %11s %9s %8s %8s %9s %9s\n", "input", "n", "hullscope",
                "+EventLog", "qhull", "hs/qh", "log/no", "V hs", "V qhull");
    int status = 0;
    for (const Input& in : all) {
        if (!only.empty() && in.name != only) continue;
        const std::vector<Vec3> pts = in.make(quick);

        QuickHull3D qh;
        Hull hull;
        std::vector<double> plain, logged, qhull, vs_qhull, vs_plain;
        std::size_t events = 0;
        QhullTiming ref;
        for (int r = 0; r < repeat; ++r) {  // one of each a round (see the top of the file)
            plain.push_back(time_ms([&] { hull = qh.build(pts); }));
            {
                EventLog log;
                logged.push_back(time_ms([&] { qh.build(pts, {}, &log); }));
                events = log.size();
            }
            ref = time_qhull(pts, 1);
            qhull.push_back(ref.median_ms);
            vs_qhull.push_back(plain.back() / qhull.back());
            vs_plain.push_back(logged.back() / plain.back());
        }

        const double hs = median(plain), hl = median(logged), qt = median(qhull);
        const bool same = ref.result.ok && ref.result.vertices.size() == hull.vertices.size();
        std::printf("%-15s %9zu %11.2f %11.2f %9.2f %8.2f %8.2f %9zu %9zu%s\n", in.name.c_str(),
                    pts.size(), hs, hl, qt, median(vs_qhull), median(vs_plain),
                    hull.vertices.size(), ref.result.vertices.size(), same ? "" : "  (differ)");
        if (hull.status != HullStatus::Ok) {
            std::printf("  hullscope: %s: %s\n", hull_status_name(hull.status),
                        hull.message.c_str());
            status = 1;
        }
        if (!ref.result.ok) {
            std::printf("  qhull failed (exit %d): %s\n", ref.result.exit_code,
                        ref.result.message.c_str());
            status = 1;
        }
        if (quick && events == 0) {
            std::printf("  the EventLog recorded nothing\n");
            status = 1;
        }
        std::fflush(stdout);
    }
    return status;
}
