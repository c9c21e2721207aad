// `hullscope render`: one frame, a frame a step, or a contact sheet of a run, as PNG files, drawn
// off-screen (OSMesa) so that it runs with no display, in CI and over ssh.
#include "render_command.hpp"

#include <algorithm>
#include <span>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <time.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/gif_animation.hpp"
#include "hullscope/headless.hpp"
#include "hullscope/image.hpp"
#include "hullscope/iterations.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/renderer.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/replay_scene.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "output_paths.hpp"

namespace hullscope::cli {

namespace {


constexpr const char* kRenderDetail = R"(Draws the run of FILE (a point file, built now, or a trace from `hullscope
trace`) at one step to a PNG: the faces coloured by the step that made them,
points by status (outside points in their face's colour), the extreme point,
the faces that see it, the horizon with its direction, the new faces, the
face merged or repaired, a caption naming the step and its event, a legend.
2-D runs are drawn flat, seen down their plane's normal.

Steps: a run of N events has N + 1 steps; step 0 is before the first event,
step k the state after events 1..k. Without --step, --event or --steps the
final step is drawn. --event TYPE:N is the step just after the N-th event of
TYPE (1 is the first), e.g. horizon:1, merge:3, inverted_face:1, done:1.

--steps A:B writes one PNG a step, OUT with the step number before its
extension (shot.png: shot-0012.png, ...). --sheet draws a contact sheet: up to
--tiles frames (default 16) spread evenly over the run (or over A:B), in one
image of --size; of a greedy run (--max-vertices, or a trace or stream that
records one) and without --steps, the hull at 8, 16, 32, ... vertices and the
last, to choose K by eye. --animate OUT.gif writes the steps of --steps A:B as
one looping animated GIF instead, --fps frames a second (default 4), each
frame the renderer's own reduced to 256 colours.

--camera is a JSON object over the default framing of the points' bounding
box, any of: {"yaw": -60, "pitch": 25, "distance": 4, "target": [0,0,0],
"fov": 35, "orthographic": false, "ortho_height": 2, "shift": [0, 0]}
(target is relative to the box's centre, in full double precision; shift
moves the picture, in half-widths, each in [-2, 2]; yaw in [-360, 360]). The
view may be from 2^-50 (9e-16) of the largest coordinate's magnitude to 2^20
times the points' radius tall, its target within 1024 radii of the centre;
the viewer's Camera tab copies its view as this JSON. The same arguments give
the same pixels on the same GL renderer.
Prints one JSON line a file written; a frame's line (not a sheet's) also has the
words it shows: "caption" (the title and the caption's lines), "legend" and
"labels".)";

bool parse_count(const std::string& text, std::size_t& out) {
    std::int64_t v = 0;
    if (!check_whole(text, 0, std::numeric_limits<std::int64_t>::max(), &v).empty()) return false;
    out = static_cast<std::size_t>(v);
    return true;
}

std::string base_name(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

int usage(const std::string& message) { return usage_error("render", message); }

// --threshold: "0.2%", or a fraction ("0.002"), from 0 to 100%.
std::string check_threshold(const std::string& text, double* share = nullptr) {
    const bool percent = !text.empty() && text.back() == '%';
    double v = 0;
    const std::string e = check_real(percent ? text.substr(0, text.size() - 1) : text, 0, percent ? 100 : 1, &v);
    if (!e.empty()) return "must be a share of the pixels, as 0.2% or 0.002 (0 to 100%), not '" + text + "'";
    if (share) *share = percent ? v / 100 : v;
    return "";
}

std::string percent_text(double share) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g%%", share * 100);
    return buf;
}

// --compare: the picture against the golden one by the rule of the project's own golden tests
// (compare_images). Adds "compare" to the JSON line; false when they differ, said on stderr.
bool matches_golden(const Image& image, const std::string& golden_path, const std::string& threshold,
                    const std::string& diff, nlohmann::ordered_json& line) {
    Image golden;
    std::string error;
    if (!read_png(golden_path, golden, &error)) throw ReadError(error);
    ImageMatchRule rule;
    check_threshold(threshold, &rule.max_share);
    const ImageDifference d = compare_images(golden, image, rule);
    line["compare"] = {{"golden", golden_path}, {"matches", d.matches(rule)}, {"differing_pixels", d.pixels},
                       {"share", d.share}, {"threshold", rule.max_share}, {"worst", d.worst}};
    if (!diff.empty() && d.same_size) {
        if (!write_png(diff, d.picture, &error)) throw WriteError(error);
        line["compare"]["diff"] = diff;
    }
    if (d.matches(rule)) return true;
    if (!d.same_size)
        std::cerr << "hullscope render: the picture is " << image.width << "x" << image.height << ", the golden "
                  << golden_path << " " << golden.width << "x" << golden.height << '\n';
    else
        std::cerr << "hullscope render: " << d.pixels << " pixels (" << percent_text(d.share) << ", allowed "
                  << percent_text(rule.max_share) << ") differ from " << golden_path << " by more than "
                  << rule.channel_tolerance << " of 255" << (diff.empty() ? "" : "; differences in " + diff)
                  << '\n';
    return false;
}

}  // namespace

struct RenderCommand::Options {
    std::string input, step, event, steps, size = "1280x720", camera, out = "shot.png";
    std::string compare, threshold = "0.2%", diff, caption_name, animate;
    double fps = 4;
    bool final_step = false, sheet = false, point_labels = false, face_labels = false, no_caption = false, notes = false;
    double text_scale = 1;
    std::size_t tiles = 16;
    BuildSettings build;
};

RenderCommand::RenderCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("render", "Draw a step of FILE's run to a PNG, with no display");
    sub_->footer(std::string(kRenderDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("FILE", o.input, "point file, trace file, or - for standard input")->required();
    auto* step = sub_->add_option("--step", o.step, "the step to draw, 0 .. N")->option_text("K");
    auto* event = sub_->add_option("--event", o.event, "the step after the N-th event of TYPE")
                      ->option_text("TYPE:N");
    auto* fin = sub_->add_flag("--final", o.final_step, "the last step (the default)");
    auto* steps = sub_->add_option("--steps", o.steps, "every step from A to B (one PNG each)")
                      ->option_text("A:B");
    step->excludes(event)->excludes(fin)->excludes(steps);
    event->excludes(fin)->excludes(steps);
    fin->excludes(steps);
    sub_->add_flag("--sheet", o.sheet, "one contact sheet of many steps (see --tiles)");
    sub_->add_option("--animate", o.animate, "the steps of --steps A:B as one animated GIF")->option_text("GIF");
    add_real_option(sub_, "--fps", o.fps, "--animate: frames a second (default 4)", 0.5, 50)->option_text("F");
    add_whole_option(sub_, "--tiles", o.tiles, "frames on a contact sheet (default 16)", 1, 256)->option_text("N");
    sub_->add_option("--size", o.size, "image size in pixels (default 1280x720)")->option_text("WxH");
    sub_->add_option("--camera", o.camera, "JSON over the default camera (see below)")->option_text("JSON");
    sub_->add_option("--out", o.out, "the PNG to write (default shot.png)")->option_text("PNG");
    sub_->add_flag("--point-labels", o.point_labels, "label every point with its index");
    sub_->add_flag("--face-labels", o.face_labels, "label every face with its id");
    add_build_options(sub_, o.build, "tolerance for a point file (0: derived from the data)");
    sub_->add_flag("--no-caption", o.no_caption, "no caption panel (the legend stays)");
    sub_->add_option("--caption-name", o.caption_name, "the input's name in the caption (default: the file's)")
        ->option_text("NAME");
    sub_->add_flag("--notes", o.notes, "under the caption, the step in plain words (as presentation mode)");
    add_real_option(sub_, "--text-scale", o.text_scale, "the caption's, legend's and labels' size, 1 to 4 (default 1)", 1, 4)
        ->option_text("K");
    sub_->add_option("--compare", o.compare, "compare the picture with GOLDEN: exit 1 when it differs")
        ->option_text("GOLDEN.png");
    sub_->add_option("--threshold", o.threshold, "--compare: the share of pixels allowed to differ (default 0.2%)")
        ->check(CLI::Validator([](const std::string& s) { return check_threshold(s); }, ""))
        ->option_text("P");
    sub_->add_option("--diff", o.diff, "--compare: write the differing pixels, red, to PNG")->option_text("PNG");
}

RenderCommand::~RenderCommand() = default;

int RenderCommand::run() const {
    const Options& o = *o_;
    const std::optional<Size> size = parse_size(o.size, 16, 16);
    if (!size) return usage("--size must be WxH, each from 16 to 8192, not '" + o.size + "'");
    if (o.sheet && !o.step.empty()) return usage("--sheet takes --steps A:B or the whole run, not --step");
    if (o.sheet && !o.event.empty()) return usage("--sheet takes --steps A:B or the whole run, not --event");
    if (!o.compare.empty() && !o.sheet && !o.steps.empty())
        return usage("--compare takes one picture: --step, --event, --final or --sheet, not --steps");
    if (!o.animate.empty() && (o.steps.empty() || o.sheet || !o.compare.empty()))
        return usage("--animate takes --steps A:B (and no --sheet or --compare)");
    if (o.animate.empty() && sub_->count("--fps") > 0) return usage("--fps goes with --animate GIF");
    if (o.compare.empty() && (!o.diff.empty() || sub_->count("--threshold") > 0))
        return usage("--diff and --threshold go with --compare GOLDEN.png");
    if (!o.event.empty()) {
        const std::string type = o.event.substr(0, o.event.rfind(':'));
        if (event_type_index(type) < 0)
            return usage("--event " + o.event + ": '" + type + "' is not an event type (" + event_type_list() + ")");
    }

    HullOptions options;
    o.build.apply(options);
    Run run = open_run(o.input, options);  // ReadError: exit 3, in main
    const bool greedy = run.options.max_vertices > 0;
    Replay replay(std::move(run));
    const std::size_t last = replay.step_count() - 1;

    // Which steps.
    std::vector<std::size_t> chosen;
    if (!o.step.empty()) {
        std::size_t k = 0;
        if (!parse_count(o.step, k)) return usage("--step must be a whole number, not '" + o.step + "'");
        if (k > last) return usage("--step " + o.step + " is past the last step, " + std::to_string(last));
        chosen.push_back(k);
    } else if (!o.event.empty()) {
        const std::size_t colon = o.event.rfind(':');
        std::size_t nth = 1;
        const std::string type = o.event.substr(0, colon);
        if (colon != std::string::npos && (!parse_count(o.event.substr(colon + 1), nth) || nth == 0))
            return usage("--event must be TYPE:N with N from 1, not '" + o.event + "'");
        std::size_t seen = 0;
        const std::optional<std::size_t> step = step_after_event(replay.log(), type, nth, &seen);
        if (!step)
            return usage("--event " + o.event + ": the run has " + std::to_string(seen) + " " + type +
                         " event" + (seen == 1 ? "" : "s"));
        chosen.push_back(*step);
    } else if (!o.steps.empty()) {
        const std::size_t colon = o.steps.find(':');
        std::size_t a = 0, b = 0;
        if (colon == std::string::npos || !parse_count(o.steps.substr(0, colon), a) ||
            !parse_count(o.steps.substr(colon + 1), b) || a > b)
            return usage("--steps must be A:B with A <= B, not '" + o.steps + "'");
        if (b > last) return usage("--steps " + o.steps + " goes past the last step, " + std::to_string(last));
        for (std::size_t k = a; k <= b; ++k) chosen.push_back(k);
    } else if (o.sheet && greedy) {
        chosen = doubling_vertex_steps(replay.log(), replay.points().size());
    } else if (o.sheet) {
        for (std::size_t k = 0; k <= last; ++k) chosen.push_back(k);
    } else {
        chosen.push_back(last);
    }
    if (o.sheet && chosen.size() > o.tiles) {
        // Evenly spread, first and last included.
        std::vector<std::size_t> spread;
        for (std::size_t i = 0; i < o.tiles; ++i)
            spread.push_back(chosen[o.tiles == 1 ? chosen.size() - 1 : i * (chosen.size() - 1) / (o.tiles - 1)]);
        chosen = spread;
    }

    std::optional<HeadlessRenderer> renderer;
    try {
        renderer.emplace();
        renderer->set_text_scale(static_cast<float>(o.text_scale));
    } catch (const RenderError& e) {
        std::cerr << "hullscope render: " << e.what() << '\n';
        return kFailed;
    }
    ReplayScene scenes(replay);
    FrameOptions frame_options;
    frame_options.point_labels = o.point_labels;
    frame_options.face_labels = o.face_labels;
    frame_options.source = o.caption_name.empty() ? base_name(o.input) : o.caption_name;
    frame_options.caption = !o.no_caption;
    frame_options.speaker_notes = o.notes;

    // The camera for a frame of w x h.
    auto camera_for = [&](int w, int h, Camera& camera) -> std::string {
        camera = scenes.camera(w, h, o.sheet);
        return o.camera.empty() ? std::string() : apply_camera_json(o.camera, camera, &scenes.bounds());
    };
    // The JSON line of a picture written; false when --compare found it different.
    auto report = [&](const std::string& path, const Image& image, std::size_t step, double ms, double cpu_ms,
                      const OverlayContent* overlay = nullptr) {
        nlohmann::ordered_json line = {{"out", path}, {"width", image.width}, {"height", image.height},
                                       {"step", step}, {"steps", last + 1}};
        if (step > 0) line["event"] = event_type_name(replay.events()[step - 1]);
        if (overlay) {  // the words in the picture, for scripts and tests to read
            nlohmann::ordered_json caption = nlohmann::ordered_json::array(), legend = nlohmann::ordered_json::array(),
                                   labels = nlohmann::ordered_json::array();
            if (!overlay->title.empty()) caption.push_back(overlay->title);
            for (const std::string& l : overlay->caption) caption.push_back(l);
            for (const LegendEntry& e : overlay->legend) legend.push_back(e.label);
            for (const Label& l : overlay->labels) labels.push_back(l.text);
            line["caption"] = caption;
            line["legend"] = legend;
            line["labels"] = labels;
        }
        line["render_ms"] = std::round(ms * 100) / 100;
        line["cpu_ms"] = std::round(cpu_ms * 100) / 100;
        line["renderer"] = renderer->gl_renderer();
        const bool same = o.compare.empty() || matches_golden(image, o.compare, o.threshold, o.diff, line);
        std::cout << line.dump() << std::endl;
        return same;
    };
    auto write = [&](const std::string& path, const Image& image) {
        std::string error;
        if (write_png(path, image, &error)) return true;
        std::cerr << "hullscope render: " << error << '\n';
        return false;
    };
    using Clock = std::chrono::steady_clock;
    auto ms_since = [](Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    // CPU time of the whole process, llvmpipe's threads included: what a frame costs whatever
    // else the machine is doing (render_ms is the wall time).
    auto cpu_now = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
    };

    if (o.sheet) {
        // A grid about as wide as the sheet's aspect asks for, tiles of the sheet's aspect.
        const int n = static_cast<int>(chosen.size());
        int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
        const int rows = (n + cols - 1) / cols;
        const int tw = size->w / cols, th = size->h / rows;
        if (tw < 16 || th < 16) return usage("--size is too small for " + std::to_string(n) + " tiles");
        Camera camera;
        if (std::string e = camera_for(tw, th, camera); !e.empty()) return usage(e);
        Image sheet(size->w, size->h);
        for (std::size_t i = 0; i < sheet.rgba.size(); i += 4)
            sheet.rgba[i] = 10, sheet.rgba[i + 1] = 11, sheet.rgba[i + 2] = 14, sheet.rgba[i + 3] = 255;
        FrameOptions tile_options = frame_options;
        tile_options.compact = true;
        const auto t0 = Clock::now();
        const double c0 = cpu_now();
        for (int i = 0; i < n; ++i) {
            replay.seek(chosen[static_cast<std::size_t>(i)]);
            Frame frame = scenes.build(tile_options, scenes.space(camera));
            Image tile = renderer->render(frame.scene, frame.overlay, camera, tw - 2, th - 2);
            sheet.blit(tile, (i % cols) * tw + 1, (i / cols) * th + 1);
        }
        const double ms = ms_since(t0), cpu = cpu_now() - c0;
        if (!write(o.out, sheet)) return kFailed;
        return report(o.out, sheet, chosen.back(), ms, cpu) ? kDone : kFailed;
    }

    Camera camera;
    if (std::string e = camera_for(size->w, size->h, camera); !e.empty()) return usage(e);
    if (!o.animate.empty()) {
        // Frame by frame into the file, none kept; the file appears only when whole.
        GifAnimation animation(o.animate, size->w, size->h, o.fps);  // WriteError: exit 1, in main
        const auto t0 = Clock::now();
        const double c0 = cpu_now();
        double encode_ms = 0;
        for (std::size_t k : chosen) {
            replay.seek(k);
            Frame frame = scenes.build(frame_options, scenes.space(camera));
            const Image image = renderer->render(frame.scene, frame.overlay, camera, size->w, size->h);
            const auto e0 = Clock::now();
            animation.add(image);
            encode_ms += ms_since(e0);
        }
        const std::size_t bytes = animation.finish();
        const double ms = ms_since(t0), cpu = cpu_now() - c0;
        nlohmann::ordered_json line = {{"out", o.animate},        {"frames", chosen.size()}, {"first_step", chosen.front()},
                                       {"last_step", chosen.back()}, {"fps", o.fps},       {"width", size->w},
                                       {"height", size->h},       {"bytes", bytes},
                                       {"ms", std::round(ms * 100) / 100},
                                       {"encode_ms", std::round(encode_ms * 100) / 100},
                                       {"cpu_ms", std::round(cpu * 100) / 100}};
        std::cout << line.dump() << std::endl;
        return kDone;
    }
    const bool many = !o.steps.empty();
    for (std::size_t k : chosen) {
        replay.seek(k);
        const auto t0 = Clock::now();
        const double c0 = cpu_now();
        Frame frame = scenes.build(frame_options, scenes.space(camera));
        Image image = renderer->render(frame.scene, frame.overlay, camera, size->w, size->h);
        const double ms = ms_since(t0), cpu = cpu_now() - c0;
        const std::string path = many ? numbered(o.out, k, last) : o.out;
        if (!write(path, image)) return kFailed;
        if (!report(path, image, k, ms, cpu, &frame.overlay)) return kFailed;
    }
    return kDone;
}

}  // namespace hullscope::cli
