// What every part of the viewer window shares: the run shown, its step and play, the
// selection, the breakpoints and the validator's finding, the status message, and the requests
// a part makes of another (open a file, save something). The parts (timeline_panel,
// event_list, inspector_panel, run_panel, scene_view, ...) each own their own state and read
// and move this one through its methods, which mark what must be drawn again.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hullscope/replay_scene.hpp"
#include "hullscope/run_diff.hpp"
#include "hullscope/validate.hpp"

#include "file_dialog.hpp"
#include "run_loader.hpp"
#include "timeline.hpp"

namespace hullscope::ui {

using Clock = std::chrono::steady_clock;

inline double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// What the background check found broken, at the step it stands for.
struct Finding {
    ValidationIssue issue;
    int iteration = 0;
    std::size_t step = 0;
};

// What can be saved from the run (run_export.hpp; the pictures through the scene view).
enum class Saving { Trace, Points, Hull, Screenshot, Animation };
struct SaveRequest {
    Saving what = Saving::Trace;
    std::vector<int> points;  // Saving::Points: the ids
    std::string what_text;    // and what they are ("the points outside face 12")
};

// What the file dialog was opened for.
enum class DialogPurpose { Open, Compare, Merge };  // saving: the dialog's own save mode

class Session {
public:
    // ---- the run ----
    std::optional<LoadedRun> run;  // replay, points, options of the run shown
    std::unique_ptr<ReplayScene> scenes;
    std::size_t serial = 0;        // one more for every run installed: parts reset on a change
    RunLoader loader;
    RunChecker checker;
    bool checker_applied = true;
    std::size_t checked_run = 0;   // the serial of the run last checked
    std::string first_error;       // why the run asked for at start failed, while none is shown
    bool refit_view = false;       // a run of another input: the view fits it at the next draw

    // Installs a finished run (the replay standing at the step asked for, or the one kept
    // across a re-run of the same input); `first_step` is --step for the first run.
    void install(LoadedRun loaded, std::optional<std::size_t> first_step);
    // The run's replay made again with more steps (an edit's, edit_panel.hpp): the same run,
    // standing at `step`; the camera stays.
    void install_edited(std::unique_ptr<Replay> replay, std::size_t step);
    // The part of install() and install_edited() a new replay of the run needs.
    void adopt_replay(std::size_t step);
    // A picture drawn in place of the step while it is set (a dragged point's hull, the pieces
    // of a fracture): its replay, at the step it stands, and the scene made of it. The timeline
    // and the inspector keep to the run.
    std::unique_ptr<Replay> stand_in;
    std::unique_ptr<ReplayScene> stand_in_scenes;
    void show_instead(std::unique_ptr<Replay> replay);  // nullptr: the step again
    const ReplayScene* drawn_scenes() const { return stand_in_scenes ? stand_in_scenes.get() : scenes.get(); }
    const Replay* drawn_replay() const { return stand_in ? stand_in.get() : run ? run->replay.get() : nullptr; }
    std::vector<std::string> stand_in_lines;  // what the inspector says of it (a chosen piece)
    bool light_view = false;  // a point dragged: the view's moving picture drawn light (scene_view.cpp)
    bool light_ahead = false;  // edit mode: light pictures may come (the view readies their target)
    std::size_t face_ramp_steps = 0;  // > 0: FrameOptions::ramp_last_step for the run (edit mode)
    std::size_t stand_in_ramp_steps = 0;  // ... for the stand-in (1: its faces all the newest colour)
    // Takes a finished build from the loader: installs it, or says why it failed.
    bool poll_loader(std::optional<std::size_t> first_step);
    // Starts the validator's check when its breakpoint wants one, and applies its result.
    void refresh_checker();
    void open_path(const std::string& path);
    // A run that could not be made, said in the window and on standard error.
    void said_unopened(const LoadedRun& loaded, const char* purpose);

    // ---- the step and play ----
    Player player;
    bool play_fresh = false;  // the first frame's time excludes the idle wait
    Granularity granularity = Granularity::Events;
    Breakpoints breaks;
    std::optional<Finding> finding;
    std::string stop_reason;  // why play stopped, shown by the timeline
    const RunDiff* diff = nullptr;  // while comparing: play stops at its divergence
    Clock::time_point last_motion{};  // the last step taken by a key or the view moved

    void seek(std::size_t step);
    void step_by(int delta);  // one unit of the granularity on or back
    void start_play();
    void pause() { player.pause(); }
    void show_finding();  // to its step, its point and face selected, the inspector open

    // ---- the selection ----
    int selected_point = -1, selected_face = -1;
    void select(int point, int face) {
        selected_point = point, selected_face = face;
        frame_dirty = true;
    }

    // ---- what must be drawn again ----
    bool frame_dirty = true;   // the scene: the step, the toggles or the selection changed
    bool view_dirty = true;    // the picture: the scene or the camera changed
    bool scroll_to_current = true;  // the event list brings the current event into view
    bool follow = true;             // ... at every step
    bool open_inspector = false;    // select the Inspect tab at the next frame

    // ---- requests between parts ----
    FileDialog dialog;
    DialogPurpose dialog_purpose = DialogPurpose::Open;
    void ask_open() { dialog_purpose = DialogPurpose::Open, dialog.open(); }
    void ask_compare() { dialog_purpose = DialogPurpose::Compare, dialog.open(); }
    void ask_merge() { dialog_purpose = DialogPurpose::Merge, dialog.open(); }
    std::optional<std::string> merge_asked;  // a file chosen to merge, taken by the edit panel
    std::optional<SaveRequest> save_asked;  // taken by the saving part, which asks where
    void ask_save(Saving what, std::vector<int> points = {}, std::string what_text = {}) {
        if (run) save_asked = SaveRequest{what, std::move(points), std::move(what_text)};
    }
    bool quit_asked = false;  // Ctrl+Q with a run shown asks first

    // ---- the status message ----
    void notify(std::string text, bool error) {
        message = std::move(text), message_is_error = error, message_at = Clock::now();
    }
    bool message_shown() const {
        return !message.empty() && std::chrono::duration<double>(Clock::now() - message_at).count() < 30;
    }
    std::string message;  // the last error or notice, shown in the status bar
    bool message_is_error = false;
    Clock::time_point message_at{};
};

// A request to open `path` as a run.
RunRequest file_request(const std::string& path);

}  // namespace hullscope::ui
