// The 3-D view's drawing cost, headless (OSMesa; llvmpipe when there is no GPU): for a run of
// points uniform in a ball, at its middle step, the frame the viewer draws while the view moves
// and the full one it draws once it stops, each into a single-sampled 680x720 target as the
// viewer's under a software rasteriser. Each layer is timed alone (after a clear, finished with
// glFinish, the clear's own time taken off), then the whole picture with its caption and legend;
// and the time to build each frame from the replay's state.
// Times are the least and the median of --repeat rounds; the machine is shared, so the least is
// what the work costs and the median what a person meets.
//
//   bench_render              10^4 and 10^5 points
//   bench_render --quick      10^3 points, 3 rounds, so that ctest proves it still runs
//   bench_render --n N        one run of N points
//   bench_render --repeat R   rounds (default 15)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/gl_api.hpp"
#include "hullscope/offscreen_context.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/renderer.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/replay_scene.hpp"

namespace {

using namespace hullscope;
using Clock = std::chrono::steady_clock;
using Layer = DrawCall::Layer;

constexpr int kWidth = 680, kHeight = 720;  // the viewer's 3-D view in a 1400x860 window

struct Times {
    std::vector<double> ms;
    void add(double v) { ms.push_back(v); }
    double least() const { return ms.empty() ? 0 : *std::min_element(ms.begin(), ms.end()); }
    double median() const {
        if (ms.empty()) return 0;
        std::vector<double> v = ms;
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return v[v.size() / 2];
    }
};

struct Gl {
    std::unique_ptr<OffscreenContext> context;
    GlApi gl;
    std::optional<Renderer> renderer;
    std::optional<Overlay> overlay;
    std::optional<OffscreenTarget> target;
};

template <class F>
double timed(const GlApi& gl, F&& draw) {
    gl.Finish();
    const Clock::time_point t0 = Clock::now();
    draw();
    gl.Finish();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void bench_frame(Gl& g, const char* what, const Frame& frame, const Camera& camera, int repeat) {
    const std::vector<DrawCall> calls = draw_calls(frame.scene);
    const struct {
        const char* name;
        std::vector<Layer> layers;
    } parts[] = {{"points", {Layer::Points}},
                 {"edges", {Layer::Edges}},
                 {"faces (back and front)", {Layer::BackFaces, Layer::FrontFaces}},
                 {"iteration (on top)", {Layer::TopFaces, Layer::TopSegments, Layer::TopPoints}}};
    const std::size_t n_parts = std::size(parts);
    std::vector<Times> part_times(n_parts);
    Times clear, overlay, whole;
    g.target->bind();
    const DrawCall clear_call{Layer::Clear, 0, 0};
    for (int r = 0; r < repeat; ++r) {
        clear.add(timed(g.gl, [&] { g.renderer->draw(frame.scene, camera, kWidth, kHeight, std::span(&clear_call, 1)); }));
        for (std::size_t p = 0; p < n_parts; ++p) {
            std::vector<DrawCall> mine{clear_call};
            for (const DrawCall& c : calls)
                if (std::find(parts[p].layers.begin(), parts[p].layers.end(), c.layer) != parts[p].layers.end())
                    mine.push_back(c);
            part_times[p].add(timed(g.gl, [&] { g.renderer->draw(frame.scene, camera, kWidth, kHeight, mine); }));
        }
        overlay.add(timed(g.gl, [&] {
            g.renderer->draw(frame.scene, camera, kWidth, kHeight, std::span(&clear_call, 1));
            g.overlay->draw(frame.overlay, camera, kWidth, kHeight);
        }));
        whole.add(timed(g.gl, [&] {
            g.renderer->draw(frame.scene, camera, kWidth, kHeight);
            g.overlay->draw(frame.overlay, camera, kWidth, kHeight);
            g.target->resolve();
        }));
    }
    const double c = clear.least();
    std::printf("  %s: %zu points, %zu edges, %zu face triangles, %zu on top\n", what, frame.scene.points.size(),
                frame.scene.edges.size(), frame.scene.faces.size() / 3,
                frame.scene.top_faces.size() / 3 + frame.scene.top_segments.size() + frame.scene.top_points.size());
    std::printf("    %-24s %7.2f ms least %7.2f median\n", "clear", c, clear.median());
    for (std::size_t p = 0; p < n_parts; ++p)
        std::printf("    %-24s %7.2f ms least %7.2f median   (each after a clear, its time taken off)\n",
                    parts[p].name, std::max(0.0, part_times[p].least() - c), std::max(0.0, part_times[p].median() - c));
    std::printf("    %-24s %7.2f ms least %7.2f median\n", "caption and legend", std::max(0.0, overlay.least() - c),
                std::max(0.0, overlay.median() - c));
    std::printf("    %-24s %7.2f ms least %7.2f median\n", "whole picture", whole.least(), whole.median());
}

void run_case(Gl& g, std::size_t n, int repeat) {
    std::vector<Vec3> points = gen::uniform_ball(n, 1);
    EventLog log;
    QuickHull3D().build(points, {}, &log);
    Replay replay(std::move(points), std::move(log));
    replay.seek(replay.step_count() / 2);
    ReplayScene scenes(replay);
    const Camera camera = scenes.camera(kWidth, kHeight);
    std::printf("ball %zu, seed 1, step %zu of %zu, %dx%d single-sampled:\n", n, replay.step(), replay.step_count() - 1,
                kWidth, kHeight);
    FrameOptions moving;
    moving.point_budget = kMovingPointBudget;
    // Building a frame is the CPU's part of a step key's frame, before anything is drawn.
    Times build_moving, build_still;
    for (int r = 0; r < repeat; ++r) {
        Clock::time_point t0 = Clock::now();
        const Frame a = scenes.build(moving, scenes.space(camera));
        build_moving.add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        t0 = Clock::now();
        const Frame b = scenes.build(FrameOptions{}, scenes.space(camera));
        build_still.add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::printf("  frame build: moving %.2f ms least %.2f median, still %.2f ms least %.2f median\n",
                build_moving.least(), build_moving.median(), build_still.least(), build_still.median());
    bench_frame(g, "moving view", scenes.build(moving, scenes.space(camera)), camera, repeat);
    bench_frame(g, "still view", scenes.build(FrameOptions{}, scenes.space(camera)), camera, repeat);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::size_t> sizes{10000, 100000};
    int repeat = 15;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") sizes = {1000}, repeat = 3;
        else if (a == "--n" && i + 1 < argc) sizes = {std::strtoull(argv[++i], nullptr, 10)};
        else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: bench_render [--quick] [--n N] [--repeat R]\n");
            return 2;
        }
    }
    try {
        Gl g;
        std::string error;
        g.context = create_offscreen_context(&error);
        if (!g.context) throw RenderError(error);
        std::string missing;
        if (!load_gl_api(g.gl, g.context->proc_address(), &missing)) throw RenderError("GL functions missing: " + missing);
        g.renderer.emplace(g.gl);
        g.overlay.emplace(g.gl);
        g.target.emplace(g.gl, kWidth, kHeight, 0);
        std::printf("renderer: %s\n", gl_renderer_string(g.gl).c_str());
        for (std::size_t n : sizes) run_case(g, n, repeat);
        g.target.reset();
        g.overlay.reset();
        g.renderer.reset();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_render: %s\n", e.what());
        return 1;
    }
    return 0;
}
