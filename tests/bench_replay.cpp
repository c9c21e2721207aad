// Replay speed and size: for a 10^6-point uniform cube and a 10^5-point sphere, the trace's
// bytes per input point, the events, the build time with the log, the engine's index memory,
// and the time to seek to random steps and to step forward and back by one: as measured on the
// first pass, and each move's least CPU time over three passes of the same moves.
//
//   bench_replay            the full sizes (README "Replay and traces")
//   bench_replay --quick    small sizes, so that ctest proves it still runs
//   bench_replay --seeks N  random seeks to time (default 2000)
//   bench_replay --more     also a 50^3 lattice and 10^5 points on the cube's faces (merges,
//                           coplanar points handed on)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/trace_io.hpp"

namespace {

using namespace hullscope;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// This thread's CPU time in ms: what an operation costs without the time the scheduler gave
// to other processes (the development machine is shared).
double cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Stats {
    double median = 0, p99 = 0, max = 0;  // milliseconds
};

Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.median = v[v.size() / 2];
    s.p99 = v[std::min(v.size() - 1, v.size() * 99 / 100)];
    s.max = v.back();
    return s;
}

// Times of one kind of move (a seek, a step forward, a step back) over several passes: every
// sample of the first pass, wall and CPU, and per slot the least CPU time of all passes.
struct MoveTimes {
    std::vector<double> wall, cpu, least;
    explicit MoveTimes(std::size_t slots) : least(slots, 1e300) {
        wall.reserve(slots);
        cpu.reserve(slots);
    }
    // Times move(), which says whether it moved; a move that did not is not counted.
    template <class Move> bool time(int pass, std::size_t slot, Move&& move) {
        const double c0 = cpu_ms();
        const Clock::time_point t0 = Clock::now();
        const bool moved = move();
        const double t = ms_since(t0), c = cpu_ms() - c0;
        if (!moved) return false;
        if (pass == 0) {
            wall.push_back(t);
            cpu.push_back(c);
        }
        least[slot] = std::min(least[slot], c);
        return true;
    }
};

// The process's peak resident memory so far, in MiB (Linux), or -1.
double peak_rss_mib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    return -1;
}

void run_case(const char* name, std::vector<Vec3> points, std::size_t seeks) {
    const std::size_t n = points.size();
    std::printf("== %s, %zu points\n", name, n);

    EventLog log;
    auto t0 = Clock::now();
    Hull hull = QuickHull3D().build(points, {}, &log);
    const double build_ms = ms_since(t0);
    std::printf("build with EventLog     %10.1f ms   (%s, %zu vertices, %zu faces, %d iterations)\n", build_ms,
                hull_status_name(hull.status), hull.vertices.size(), hull.faces.size(), hull.iterations);
    std::printf("events                  %10zu\n", log.size());

    t0 = Clock::now();
    const std::string bytes = encode_trace(points, 3, {}, log);
    const double encode_ms = ms_since(t0);
    t0 = Clock::now();
    Trace trace = decode_trace(bytes, "bench");
    const double decode_ms = ms_since(t0);
    std::printf("trace                   %10zu bytes = %.1f bytes/point (encode %.1f ms, decode and check %.1f ms)\n",
                bytes.size(), static_cast<double>(bytes.size()) / static_cast<double>(n), encode_ms, decode_ms);

    t0 = Clock::now();
    Replay replay(std::move(trace.points), std::move(trace.log));
    const double index_ms = ms_since(t0);
    const Replay::Memory mem = replay.memory();
    auto mib = [](std::size_t b) { return static_cast<double>(b) / (1024.0 * 1024.0); };
    std::printf("replay index build      %10.1f ms\n", index_ms);
    std::printf("replay memory           %10.1f MiB = %.1f bytes/point: point history %.1f, face records %.1f, "
                "polygons %.1f, keyframes %.1f (%zu), state %.1f\n",
                mib(mem.total()), static_cast<double>(mem.total()) / static_cast<double>(n), mib(mem.point_history),
                mib(mem.face_changes), mib(mem.polygons), mib(mem.keyframes), mem.keyframe_count, mib(mem.state));

    // The same moves, kPasses times: the first pass is reported as measured; each move's
    // least CPU time over the passes is what it costs once the scheduler's and the other
    // processes' interruptions (one of them lands on some move of a million on a shared
    // machine) are taken out.
    constexpr int kPasses = 3;
    const std::size_t steps = replay.step_count();
    gen::Rng rng(42);
    std::vector<std::size_t> targets(seeks);
    for (std::size_t& k : targets) k = rng.below(steps);
    MoveTimes seek_times(seeks);
    for (int pass = 0; pass < kPasses; ++pass) {
        replay.seek(0);
        for (std::size_t i = 0; i < seeks; ++i)
            seek_times.time(pass, i, [&] { replay.seek(targets[i]); return true; });
    }
    Stats s = stats(seek_times.wall), sc = stats(seek_times.cpu), sl = stats(seek_times.least);
    std::printf("seek to a random step   median %.4f ms, p99 %.4f ms, max %.4f ms (%zu seeks over %zu steps)\n", s.median,
                s.p99, s.max, seeks, steps);
    std::printf("  the same, CPU time    median %.4f ms, p99 %.4f ms, max %.4f ms\n", sc.median, sc.p99, sc.max);

    // Every step, forward from 0 to the end, then back; each move is filed under the step it
    // leaves.
    MoveTimes fwd(steps), bwd(steps);
    for (int pass = 0; pass < kPasses; ++pass) {
        replay.seek(0);
        while (fwd.time(pass, replay.step(), [&] { return replay.forward(); })) {}
        while (bwd.time(pass, replay.step(), [&] { return replay.back(); })) {}
    }
    fwd.least.pop_back();  // the last step is left by no forward(), step 0 by no back()
    bwd.least.erase(bwd.least.begin());
    Stats f = stats(fwd.wall), b = stats(bwd.wall), fc = stats(fwd.cpu), bc = stats(bwd.cpu);
    Stats fl = stats(fwd.least), bl = stats(bwd.least);
    std::printf("step forward (every)    median %.5f ms, p99 %.5f ms, max %.4f ms; CPU max %.4f ms\n", f.median, f.p99,
                f.max, fc.max);
    std::printf("step back (every)       median %.5f ms, p99 %.5f ms, max %.4f ms; CPU max %.4f ms\n", b.median, b.p99,
                b.max, bc.max);
    std::printf("least CPU of %d passes   seek median %.4f ms, p99 %.4f ms, max %.4f ms; step forward max %.4f ms, "
                "back max %.4f ms\n",
                kPasses, sl.median, sl.p99, sl.max, fl.max, bl.max);

    // What a viewer then reads: every point's status at a step, and the live faces.
    replay.seek(steps / 2);
    std::vector<PointStatus> status(n);
    std::vector<int> face(n);
    t0 = Clock::now();
    replay.state().fill_points(status, face);
    const double fill_ms = ms_since(t0);
    t0 = Clock::now();
    std::size_t corners = 0;
    for (const ReplayFace& rf : replay.state().faces()) corners += rf.polygon.size();
    const double faces_ms = ms_since(t0);
    std::printf("state at mid-run        all point statuses %.2f ms, %zu live faces (%zu corners) %.3f ms\n",
                fill_ms, replay.state().face_count(), corners, faces_ms);
    std::printf("peak RSS so far         %10.0f MiB\n\n", peak_rss_mib());
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false, more = false;
    std::size_t seeks = 2000;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) {
            quick = true;
        } else if (std::strcmp(argv[i], "--more") == 0) {
            more = true;
        } else if (std::strcmp(argv[i], "--seeks") == 0 && i + 1 < argc) {
            seeks = static_cast<std::size_t>(std::stoul(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: bench_replay [--quick] [--more] [--seeks N]\n");
            return 2;
        }
    }
    if (quick) seeks = std::min<std::size_t>(seeks, 200);
    run_case("uniform cube", gen::uniform_cube(quick ? 20000 : 1000000, 1), seeks);
    run_case("sphere", gen::on_sphere(quick ? 5000 : 100000, 2), seeks);
    if (more) {
        run_case("lattice", gen::lattice(quick ? 12 : 50), seeks);
        run_case("cube faces", gen::cube_surface(quick ? 5000 : 100000, 3), seeks);
    }
    return 0;
}
