// hullscope against Qhull, and against akuukka's quickhull and Jolt's ConvexHullBuilder where
// ../shared/peers is checked out, on the same in-memory inputs: time, peak memory, and the cost
// of recording events.
//
//   bench_hull                      every input, median of 5 runs
//   bench_hull --input cube-1e6     one input (a name from the table; "list" lists them)
//   bench_hull --repeat 9           runs per measurement
//   bench_hull --quick              small sizes, one run (ctest's bench_smoke: proves it runs)
//   bench_hull --jolt               Jolt on the spheres too (it takes about 35 s a run at 10^5)
//
// Times are wall-clock (steady_clock) medians in milliseconds. Each round times hullscope, then
// hullscope with an EventLog, then Qhull, akuukka and Jolt, and the ratios are the medians of
// each round's ratios: on a shared machine whose speed drifts by tens of percent over seconds,
// timing all runs of one program before the next made the ratios swing more than the code did.
// hullscope reuses one QuickHull3D per input, as a caller building many hulls would; the logged run gets a fresh EventLog each
// time, made before the clock starts and destroyed after it stops. Qhull's time covers
// qh_new_qhull, collecting the vertices and freeing its memory (see qhull_reference.hpp).
//
// Memory: each library then builds the input once in a process of its own (this program again,
// with --measure), which makes the points and builds them once; the table gives that process's
// peak resident memory in MB, beside that of one that only makes the points ("points"): the
// difference is what the library needed. The process reports its own peak (VmHWM, which exec
// starts afresh): the rusage of a child counts the forked copy of this process before its exec.
// Qhull and akuukka read the points where they are; Jolt needs them as floats in its own Vec3,
// 16 bytes a point, which its figure includes.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "bench_timing.hpp"
#include "hullscope/qhull_reference.hpp"
#if defined(HULLSCOPE_HAVE_PEERS)
#include "peer_hulls.hpp"
#endif

using namespace hullscope;

namespace {

struct Input {
    std::string name;
    std::function<std::vector<Vec3>(bool quick)> make;
    bool slow_for_jolt = false;  // every point a vertex: Jolt's builder takes tens of seconds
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
        {"sphere-1e5", [=](bool q) { return gen::on_sphere(size(q, 100'000), 1); }, true},
        {"sphere-1e6", [=](bool q) { return gen::on_sphere(size(q, 1'000'000), 1); }, true},
        {"gaussian-1e6", [=](bool q) { return gen::gaussian(size(q, 1'000'000), 1); }},
        {"lattice-50", [](bool q) { return gen::lattice(q ? 5 : 50); }},
        {"cube-faces-1e5", [=](bool q) { return gen::cube_surface(size(q, 100'000), 1); }},
    };
}

#if defined(HULLSCOPE_HAVE_PEERS)
constexpr bool kPeers = true;
#else
constexpr bool kPeers = false;
#endif

// The libraries measured. "points" builds nothing: the harness and the points alone.
const char* const kLibraries[] = {"points", "hullscope", "qhull", "akuukka", "jolt"};

using test::median;
using test::time_ms;

// This process's peak resident memory in KiB (VmHWM), 0 where /proc cannot tell.
long peak_kib() {
    std::FILE* status = std::fopen("/proc/self/status", "r");
    if (!status) return 0;
    char line[256];
    long kib = 0;
    while (std::fgets(line, sizeof line, status))
        if (std::strncmp(line, "VmHWM:", 6) == 0) kib = std::atol(line + 6);
    std::fclose(status);
    return kib;
}

// One build of `input` by `library`, in this process (the --measure child), which then prints
// its peak memory. Returns its exit status: 0 when the build succeeded.
int build_once(const Input& input, const std::string& library, bool quick) {
    const std::vector<Vec3> pts = input.make(quick);
    bool ok = false;
    if (library == "points") ok = !pts.empty();
    else if (library == "hullscope") ok = QuickHull3D().build(pts).status == HullStatus::Ok;
    else if (library == "qhull") ok = qhull_hull_in_place(pts).ok;
#if defined(HULLSCOPE_HAVE_PEERS)
    else if (library == "akuukka") ok = test::akuukka_hull(pts).ok;
    else if (library == "jolt") ok = test::jolt_hull(*test::jolt_points(pts)).ok;
#endif
    std::printf("%ld\n", peak_kib());
    return ok ? 0 : 1;
}

// Peak memory in MB of `library` building `input` once, in a child process of its own; nothing
// when the child failed.
std::optional<double> peak_mb(const char* self, const Input& input, const char* library, bool quick) {
    int out[2];
    if (pipe(out) != 0) return std::nullopt;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) return std::nullopt;
    if (pid == 0) {
        dup2(out[1], STDOUT_FILENO);
        close(out[0]);
        close(out[1]);
        std::vector<const char*> args = {self, "--measure", library, input.name.c_str()};
        if (quick) args.push_back("--quick");
        args.push_back(nullptr);
        execv("/proc/self/exe", const_cast<char* const*>(args.data()));
        _exit(127);
    }
    close(out[1]);
    std::string reply;
    char buf[64];
    for (ssize_t got; (got = read(out[0], buf, sizeof buf)) > 0;) reply.append(buf, static_cast<std::size_t>(got));
    close(out[0]);
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
    const long kib = std::atol(reply.c_str());
    if (kib <= 0) return std::nullopt;
    return static_cast<double>(kib) / 1024.0;
}

int usage(const char* argv0) {
    std::fprintf(stderr, "usage: %s [--quick] [--input NAME|list] [--repeat N] [--jolt]\n", argv0);
    return 2;
}

std::string cell(std::optional<double> v, const char* format = "%.2f") {
    if (!v) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, format, *v);
    return buf;
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false, jolt_everywhere = false;
    std::string only, measure;
    int repeat = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--quick") {
            quick = true;
        } else if (arg == "--jolt") {
            jolt_everywhere = true;
        } else if (arg == "--input" && i + 1 < argc) {
            only = argv[++i];
        } else if (arg == "--measure" && i + 2 < argc) {
            measure = argv[++i];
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
    const auto named = std::find_if(all.begin(), all.end(), [&](const Input& in) { return in.name == only; });
    if (!only.empty() && named == all.end()) {
        std::fprintf(stderr, "unknown input '%s' (--input list names them)\n", only.c_str());
        return 2;
    }
    if (!measure.empty()) return build_once(*named, measure, quick);

    std::printf("median of %d run%s, milliseconds; peak memory of one build in a process of its own, MB%s\n",
                repeat, repeat == 1 ? "" : "s", quick ? " (--quick: small sizes)" : "");
    if (!kPeers)
        std::printf("akuukka and Jolt: ../shared/peers was not found when this was built "
                    "(HULLSCOPE_PEERS_DIR): their columns are left out\n");
    std::printf("%-15s %8s | %9s %9s %9s %8s %8s | %6s %6s %6s | %6s %6s %6s %6s %6s | %7s %7s %7s %7s\n",
                "input", "n", "hullscope", "+EventLog", "qhull", "akuukka", "jolt", "hs/qh", "log/no",
                "hs/ak", "points", "hs", "qhull", "ak", "jolt", "V hs", "V qhull", "V ak", "V jolt");
    int status = 0;
    for (const Input& in : all) {
        if (!only.empty() && in.name != only) continue;
        const std::vector<Vec3> pts = in.make(quick);
        const bool with_jolt = kPeers && (jolt_everywhere || !in.slow_for_jolt);

        QuickHull3D qh;
        Hull hull;
        std::vector<double> plain, logged, qhull, akuukka, jolt, vs_qhull, vs_plain, vs_akuukka;
        std::size_t events = 0, akuukka_vertices = 0, jolt_vertices = 0;
        QhullTiming ref;
#if defined(HULLSCOPE_HAVE_PEERS)
        const auto jolt_input = with_jolt ? test::jolt_points(pts) : nullptr;
#endif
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
#if defined(HULLSCOPE_HAVE_PEERS)
            akuukka.push_back(time_ms([&] { akuukka_vertices = test::akuukka_hull(pts).vertices; }));
            vs_akuukka.push_back(plain.back() / akuukka.back());
            if (with_jolt) jolt.push_back(time_ms([&] { jolt_vertices = test::jolt_hull(*jolt_input).vertices; }));
#endif
        }

        std::optional<double> memory[std::size(kLibraries)];
        for (std::size_t l = 0; l < std::size(kLibraries); ++l) {
            const std::string library = kLibraries[l];
            if ((library == "akuukka" && !kPeers) || (library == "jolt" && !with_jolt)) continue;
            memory[l] = peak_mb(argv[0], in, kLibraries[l], quick);
            if (!memory[l]) {
                std::printf("  %s: the --measure process failed\n", kLibraries[l]);
                status = 1;
            }
        }

        auto ms = [](const std::vector<double>& v) { return v.empty() ? std::nullopt : std::optional<double>(median(v)); };
        auto count = [](bool shown, std::size_t v) { return shown ? cell(static_cast<double>(v), "%.0f") : std::string("-"); };
        const bool same = ref.result.ok && ref.result.vertices.size() == hull.vertices.size();
        std::printf("%-15s %8zu | %9.2f %9.2f %9.2f %8s %8s | %6.2f %6.2f %6s | %6s %6s %6s %6s %6s | %7zu %7zu %7s %7s%s\n",
                    in.name.c_str(), pts.size(), median(plain), median(logged), median(qhull),
                    cell(ms(akuukka)).c_str(), cell(ms(jolt)).c_str(), median(vs_qhull), median(vs_plain),
                    cell(ms(vs_akuukka)).c_str(), cell(memory[0], "%.1f").c_str(), cell(memory[1], "%.1f").c_str(),
                    cell(memory[2], "%.1f").c_str(), cell(memory[3], "%.1f").c_str(), cell(memory[4], "%.1f").c_str(),
                    hull.vertices.size(), ref.result.vertices.size(), count(kPeers, akuukka_vertices).c_str(),
                    count(with_jolt, jolt_vertices).c_str(), same ? "" : "  (hs, qhull differ)");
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
