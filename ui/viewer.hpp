// The interactive viewer: a GLFW window with Dear ImGui panels around the 3-D (or 2-D) view of
// a replayed run. It drives the replay engine and the renderer and computes nothing itself.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "run_loader.hpp"
#include "timeline.hpp"

namespace hullscope::ui {

struct ViewerOptions {
    RunRequest run;                          // what to open first (the demo by default)
    std::string compare_path;                // a run to show beside it, compared step by step
    std::optional<std::size_t> step;         // where to stand (default: the first horizon)
    Breakpoints breaks;                      // set when the window opens
    std::string camera_json;                 // over the framing of the points
    int width = 1400, height = 860;          // the window
    bool play = false;                       // start playing
    double speed = 20;                       // steps a second
    Granularity granularity = Granularity::Events;  // how far a step on goes (keys, clicker, play)
    std::string stats_path;                  // write frame-time statistics (JSON) there on exit
    double quit_after = 0;                   // seconds; 0 runs until the window is closed
    int samples = -1;                        // of the still 3-D view; -1: 4, or 0 on a software rasteriser
    bool present = false;                    // start in presentation mode (fullscreen, large text, notes)
    double ui_scale = 0;                     // the text's scale, 1 to 3 (0: 1, or 2 presenting)
};

// How a session of the viewer ended.
enum class ViewerResult {
    Closed,     // the window was closed
    Failed,     // its OpenGL could not draw, or the --stats file could not be written
    NoRun,      // closed without a run shown, the one asked for having failed to open (its
                // reader's message went to standard error and stayed in the window)
    NoDisplay,  // no window could be opened (one sentence naming `hullscope render` said so)
};

// Opens the window and runs until it is closed, having said why on standard error when the
// result is not Closed.
ViewerResult run_viewer(const ViewerOptions& options);

}  // namespace hullscope::ui
