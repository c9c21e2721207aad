#include "session.hpp"

#include <algorithm>
#include <iostream>

#include "hullscope/text.hpp"

namespace hullscope::ui {

RunRequest file_request(const std::string& path) {
    RunRequest r;
    r.source = RunRequest::Source::File;
    r.path = path;
    return r;
}

void Session::open_path(const std::string& path) { loader.start(file_request(path)); }

void Session::said_unopened(const LoadedRun& loaded, const char* purpose) {
    notify("could not open " + loaded.request.name() + purpose + ": " + loaded.error, true);
    std::cerr << "hullscope view: " << message << '\n';
}

bool Session::poll_loader(std::optional<std::size_t> first_step) {
    std::optional<LoadedRun> loaded = loader.take();
    if (!loaded) return false;
    if (!loaded->error.empty()) {
        // The run shown stays as it was.
        said_unopened(*loaded, "");
        if (!run) first_error = message;
        return false;
    }
    install(std::move(*loaded), first_step);
    return true;
}

void Session::install(LoadedRun loaded, std::optional<std::size_t> first_step) {
    const bool same_source = run && run->request.source == loaded.request.source &&
                             run->request.path == loaded.request.path && run->request.kind == loaded.request.kind &&
                             run->request.label == loaded.request.label;
    const bool first = !run;
    show_instead(nullptr);
    stand_in_lines.clear();
    face_ramp_steps = 0;
    scenes.reset();
    run = std::move(loaded);
    first_error.clear();
    Replay& replay = *run->replay;
    if (!same_source) selected_point = selected_face = -1;
    notify("opened " + run->request.name() + ": " + std::to_string(replay.points().size()) + " points, " +
               std::to_string(replay.step_count() - 1) + " events in " + number_text(run->seconds) + " s",
           false);
    stop_reason.clear();

    // Where to stand: the step asked for, the step kept across a re-run, or the first horizon
    // (a lecture: the start).
    std::size_t step = run->request.from_start ? 0 : step_after_event(replay.log(), "horizon", 1).value_or(0);
    if (first && first_step) step = *first_step;
    else if (same_source) step = run->request.keep_step;
    adopt_replay(step);
    if (!same_source) refit_view = true;  // once the view's size is known
}

// What every new replay of the run needs: a new serial and scenes, the selection kept only if
// it still names a point, the step, and the checks and pictures made again.
void Session::adopt_replay(std::size_t step) {
    ++serial;
    scenes = std::make_unique<ReplayScene>(*run->replay);
    Replay& replay = *run->replay;
    if (selected_point >= 0 && static_cast<std::size_t>(selected_point) >= replay.points().size()) selected_point = -1;
    replay.seek(std::min(step, replay.step_count() - 1));
    breaks.invalid_step.reset();
    finding.reset();
    checker_applied = true;  // refresh_checker() starts a check of this run when one is wanted
    frame_dirty = view_dirty = true;
    scroll_to_current = true;
}

void Session::install_edited(std::unique_ptr<Replay> replay, std::size_t step) {
    if (!run || !replay) return;
    scenes.reset();  // it refers to the replay replaced
    run->replay = std::move(replay);
    adopt_replay(step);
    // The validator's check re-runs a plain build of the points and maps its iterations to the
    // replay's: an edited timeline has no such mapping, so it is not checked (said in the README).
    checked_run = serial;
}

void Session::show_instead(std::unique_ptr<Replay> replay) {
    stand_in_ramp_steps = 0;
    if (!replay && !stand_in) return;
    stand_in_scenes.reset();
    stand_in = std::move(replay);
    if (stand_in) stand_in_scenes = std::make_unique<ReplayScene>(*stand_in);
    frame_dirty = view_dirty = true;
}

void Session::refresh_checker() {
    if (!run) return;
    if (breaks.invalid && checked_run != serial) {
        const std::span<const Vec3> points = run->replay->points();
        checker.start(std::vector<Vec3>(points.begin(), points.end()), run->options);
        checker_applied = false;
        checked_run = serial;
    }
    if (checker_applied || checker.busy()) return;
    std::string detail;
    if (std::optional<int> broken = checker.result(&detail)) {
        if (*broken >= 0) {
            breaks.invalid_step = step_after_iteration(*run->replay, *broken);
            if (std::optional<ValidationIssue> issue = checker.finding())
                finding = Finding{std::move(*issue), *broken, *breaks.invalid_step};
            notify("the validator found a broken invariant after iteration " + std::to_string(*broken) + " (step " +
                       std::to_string(*breaks.invalid_step) + "): " + detail,
                   true);
        }
        checker_applied = true;
    }
}

void Session::seek(std::size_t step) {
    if (!run) return;
    Replay& replay = *run->replay;
    step = std::min(step, replay.step_count() - 1);
    if (step == replay.step()) return;
    if (step == replay.step() + 1) replay.forward();
    else if (step + 1 == replay.step()) replay.back();
    else replay.seek(step);
    frame_dirty = true;
    scroll_to_current = follow;
}

void Session::step_by(int delta) {
    if (!run) return;
    seek(step_by_granularity(*run->replay, run->replay->step(), granularity, delta < 0 ? -1 : +1));
}

void Session::start_play() {
    player.play();
    play_fresh = true;
    stop_reason.clear();
}

void Session::show_finding() {
    if (!finding) return;
    player.pause();
    seek(finding->step);
    select(finding->issue.point, finding->issue.face);
    open_inspector = true;
}

}  // namespace hullscope::ui
