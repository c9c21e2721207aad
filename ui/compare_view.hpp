// Comparing (File > Compare with, view --compare): a second run drawn beside the first with
// the same camera, its step following the first's by the diff's alignment (run_diff.hpp), the
// first divergence marked in both and stopped at by play; its account in the Run tab.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "hullscope/run_diff.hpp"
#include "scene_view.hpp"
#include "session.hpp"

namespace hullscope::ui {

class CompareView {
public:
    void start(const std::string& path) { loader_.start(file_request(path)); }
    void stop(Session& s);
    bool active() const { return other_.has_value(); }
    bool busy() const { return loader_.busy(); }
    // Takes a finished load, diffs the runs again when either changed, and moves the other
    // run to the step aligned with the first's.
    void poll(Session& s);
    // What differs at the divergence in one run's view (b: the right-hand one): its points
    // ringed and labelled, its faces outlined; nothing at another step.
    ExtraMarks divergence_marks(const Session& s, bool b) const;
    // The right-hand view, beside `left` (which has taken its half of the viewport).
    void set_viewport(Viewport v) { viewport_ = v; }
    void draw(const Session& s, SceneView& left, bool moving, int h, int framebuffer_h);
    void section(Session& s);  // in the Run tab
    const std::string* name() const { return other_ ? &other_name_ : nullptr; }
    std::size_t step() const { return other_ ? other_->replay->step() : 0; }

private:
    void compute_diff(Session& s);
    RunLoader loader_;
    std::optional<LoadedRun> other_;
    std::string other_name_;
    std::unique_ptr<ReplayScene> scenes_;
    std::optional<RunDiff> diff_;
    std::size_t diffed_serial_ = 0;  // the first run's serial the diff was made with
    std::optional<OffscreenTarget> target_;
    Viewport viewport_;
    bool dirty_ = true;
};

}  // namespace hullscope::ui
