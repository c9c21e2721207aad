// `hullscope view`: the options of the interactive viewer, checked, handed to ui::run_viewer.
#include "view_command.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "hullscope/camera.hpp"
#include "hullscope/catalogue.hpp"
#include "hullscope/events.hpp"
#include "viewer.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kViewDetail = R"(Opens a window on the run of FILE (a point file, built now in the background, a
trace from `hullscope trace`, or - for standard input), or on the built-in demo
(a lattice whose coplanar faces merge into a cube) without one; --gen KIND
opens a generated point set instead (see `hullscope gen --list`).

Keys: Space play/pause (stops at breakpoints), Right/PageDown one step on,
Left/PageUp one step back (by --granularity: every event, the decisions only,
or whole iterations; G changes it; PageUp/PageDown also while typing, for a
clicker), Up/Down next/previous iteration, Home/End the first and last step,
F focus on the selection (again, or with none: fit), Ctrl+O open a file (files
also open when dropped on the window), Ctrl+S save the run as a trace, Ctrl+E
save the hull at this step, Ctrl+Q quit (asking, with a run shown; Esc never
quits), P presentation mode, + and - the text's size, L a light theme, F1 a
glossary. --compare FILE shows another run beside it, stepping together. Mouse:
left drag orbits, right or middle drag pans, the wheel zooms toward the
cursor, a click inspects the point or face under it, a double click focuses
on it.

--present opens in presentation mode: fullscreen, the view with its caption and
the timeline only, the text at 2x (--ui-scale K, 1 to 3), a light theme and a
line of speaker's notes saying what each step does. --lecture 2d and --lecture
3d open a built-in lecture in it, at step 0, stepping by decisions: 14 points
in the plane, or 32 points whose run shows the simplex in its stages, coplanar
merges and an inverted face repaired.

--break may be given many times: an event type (merge, inverted_face,
horizon, ...), point:N, face:N, iteration:N, or invalid (the first step at
which the validator finds a broken invariant). --camera takes the JSON of
`hullscope render --camera` (the Camera tab copies the view's); a view the
points do not allow is reported in the window once the run opens.

--samples N sets the multisampling of the still 3-D view (the picture while it
moves is single-sampled): 4 by default, 0 on a software rasteriser such as
llvmpipe, whose shaders already smooth the edges of points and lines.

--stats PATH writes frame times (all frames, frames that redrew the 3-D view,
and key press to new frame) as JSON when the window closes; --quit-after S
closes it after S seconds (for measurements and tests).

Without a display (or without GLFW, libglfw.so.3, which is opened only then)
it says so and exits with code 5: `hullscope render` draws any step to a PNG
with none.)";


int usage(const std::string& message) { return usage_error("view", message); }

}  // namespace

struct ViewCommand::Options {
    std::string input, gen, lecture, size = "1400x860", camera, stats, compare, granularity = "events";
    std::vector<std::string> breaks;
    std::size_t n = 1000;
    std::uint64_t seed = 1;
    long long step = -1;
    int samples = -1;
    BuildSettings build;
    double speed = 20, quit_after = 0, ui_scale = 0;
    bool play = false, present = false;
};

ViewCommand::ViewCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("view", "Open the interactive viewer on FILE, a trace, - or the demo");
    sub_->footer(std::string(kViewDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("FILE", o.input, "point file, trace file, or - for standard input (default: the demo)");
    sub_->add_option("--gen", o.gen, "open a generated point set of KIND instead")->option_text("KIND");
    sub_->add_option("--compare", o.compare, "show the run of FILE beside it, compared step by step (as `hullscope diff`)")
        ->option_text("FILE");
    add_whole_option(sub_, "--n", o.n, "--gen: number of points (default 1000)", 1,
                     static_cast<std::int64_t>(ui::kMaxGeneratedPoints))
        ->option_text("N");
    add_seed_option(sub_, "--seed", o.seed, "--gen: seed (default 1)")->option_text("S");
    add_build_options(sub_, o.build, "tolerance (0: derived from the data)");
    add_whole_option(sub_, "--step", o.step, "the step to open at (default: the first horizon)", 0,
                     std::numeric_limits<std::int64_t>::max())
        ->option_text("K");
    sub_->add_option("--break", o.breaks, "a breakpoint: TYPE, point:N, face:N, iteration:N or invalid")
        ->option_text("B");
    sub_->add_option("--camera", o.camera, "the camera, as JSON (see `hullscope render --help`)")->option_text("JSON");
    sub_->add_option("--size", o.size, "the window's size (default 1400x860)")->option_text("WxH");
    sub_->add_flag("--play", o.play, "start playing");
    sub_->add_option("--granularity", o.granularity,
                     "how far a step on goes (keys, a clicker, play): events (every one),\n"
                     "decisions (the algorithm's decisions only) or iterations (default events)")
        ->option_text("G");
    add_real_option(sub_, "--speed", o.speed, "play speed in steps a second (default 20)", 0.25, 10000)
        ->option_text("S");
    add_whole_option(sub_, "--samples", o.samples,
                     "multisampling of the still view: 0, 2, 4 or 8 (default 4, 0 on a software rasteriser)", 0, 8)
        ->option_text("N");
    sub_->add_option("--lecture", o.lecture,
                     "a built-in lecture: 2d (14 points in the plane) or 3d (32 points: the simplex,\n"
                     "cones, coplanar merges, a repaired inverted face), presenting, by decisions")
        ->option_text("2d|3d");
    sub_->add_flag("--present", o.present,
                   "presentation mode: fullscreen, the panels hidden but the caption and the timeline,\n"
                   "large text, a light theme and a line of speaker's notes (P toggles it)");
    add_real_option(sub_, "--ui-scale", o.ui_scale, "the text's size, 1 to 3 (default 1, 2 presenting; + and - change it)", 1, 3)
        ->option_text("K");
    sub_->add_option("--stats", o.stats, "write frame-time statistics as JSON on exit")->option_text("PATH");
    add_real_option(sub_, "--quit-after", o.quit_after, "close the window after S seconds", 0)->option_text("S");
}

ViewCommand::~ViewCommand() = default;

int ViewCommand::run() const {
    const Options& o = *o_;
    ui::ViewerOptions v;
    if (!o.lecture.empty()) {
        if (!o.input.empty() || !o.gen.empty()) return usage("give --lecture alone, without FILE or --gen");
        std::optional<ui::RunRequest> lecture = ui::lecture_request(o.lecture);
        if (!lecture) return usage("--lecture is 2d or 3d, not '" + o.lecture + "'");
        v.run = std::move(*lecture);
        v.present = true;
    } else if (!o.gen.empty()) {
        if (!o.input.empty()) return usage("give FILE or --gen, not both");
        if (!gen::find_kind(o.gen)) return usage("unknown --gen kind '" + o.gen + "' (hullscope gen --list names them)");
        v.run.source = ui::RunRequest::Source::Generator;
        v.run.kind = o.gen;
        v.run.params.n = o.n;
        v.run.params.seed = o.seed;
    } else if (!o.input.empty()) {
        if (o.input == "-" && isatty(STDIN_FILENO))
            return usage("standard input is a terminal: pipe the points in (rbox 500 D3 | hullscope view -)");
        v.run.source = ui::RunRequest::Source::File;
        v.run.path = o.input;
        v.run.rebuild = o.build.any();  // a trace keeps its options unless others are asked for
    }
    v.run.tolerance = o.build.eps;
    v.run.max_vertices = o.build.max_vertices;
    if (o.step >= 0) v.step = static_cast<std::size_t>(o.step);
    for (const std::string& b : o.breaks) {
        const std::size_t colon = b.find(':');
        std::int64_t id = 0;
        if (b == "invalid") {
            v.breaks.invalid = true;
        } else if (colon != std::string::npos) {
            const std::string what = b.substr(0, colon);
            if (std::string e = check_whole(b.substr(colon + 1), 0, std::numeric_limits<int>::max(), &id); !e.empty())
                return usage("--break " + b + ": N " + e);
            const int n = static_cast<int>(id);
            if (what == "point") v.breaks.points.push_back(n);
            else if (what == "face") v.breaks.faces.push_back(n);
            else if (what == "iteration") v.breaks.iterations.push_back(n);
            else return usage("--break " + b + ": expected point:N, face:N or iteration:N");
        } else {
            const int type = event_type_index(b);
            if (type < 0)
                return usage("--break " + b + ": not an event type (" + event_type_list() +
                             "), point:N, face:N, iteration:N or invalid");
            v.breaks.types[static_cast<std::size_t>(type)] = true;
        }
    }
    if (!o.camera.empty()) {
        Camera probe;
        if (std::string e = apply_camera_json(o.camera, probe); !e.empty()) return usage(e);
        v.camera_json = o.camera;
    }
    const std::optional<Size> size = parse_size(o.size, 640, 400);
    if (!size) return usage("--size must be WxH, at least 640x400 and at most 8192x8192, not '" + o.size + "'");
    v.width = size->w, v.height = size->h;
    v.compare_path = o.compare;
    const std::optional<ui::Granularity> granularity = ui::granularity_named(o.granularity);
    if (!granularity) return usage("--granularity must be events, decisions or iterations, not '" + o.granularity + "'");
    v.granularity = *granularity;
    if (!o.lecture.empty() && sub_->count("--granularity") == 0) v.granularity = ui::Granularity::Decisions;
    v.play = o.play;
    v.present = v.present || o.present;
    v.ui_scale = o.ui_scale;
    v.speed = o.speed;
    v.stats_path = o.stats;
    v.quit_after = o.quit_after;
    if (o.samples != -1 && o.samples != 0 && o.samples != 2 && o.samples != 4 && o.samples != 8)
        return usage("--samples must be 0, 2, 4 or 8, not " + std::to_string(o.samples));
    v.samples = o.samples;
    switch (ui::run_viewer(v)) {
    case ui::ViewerResult::Closed: return kDone;
    case ui::ViewerResult::Failed: return kFailed;
    case ui::ViewerResult::NoRun: return kBadInput;
    case ui::ViewerResult::NoDisplay: return kNoDisplay;
    }
    return kFailed;
}

}  // namespace hullscope::cli
