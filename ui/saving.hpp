// Saving what the viewer shows (File, Ctrl+S, Ctrl+E, the inspector's and the Display tab's
// buttons): the dialog asks where, then the run as a trace, points, the hull at a step
// (run_export.hpp), a picture or an animation of a step range at the size chosen.
#pragma once

#include <string>
#include <utility>

#include "scene_view.hpp"
#include "session.hpp"

namespace hullscope::ui {

class Saver {
public:
    // Opens the save dialog for `request`, with a file name made from the run's.
    void ask(Session& s, const SceneView& view, SaveRequest request);
    // Writes what was asked to `path` (chosen in the dialog), said in the status bar.
    void save_to(Session& s, SceneView& view, const std::string& path);
    // The Display tab's export: the size, the screenshot, the animation's steps and rate.
    void export_section(Session& s);

private:
    std::pair<int, int> export_pixels(const SceneView& view) const;
    SaveRequest saving_;
    int export_size_ = 0;  // 0: render's 1280x720, 1: the view's size, 2: 1920x1080
    int animate_from_ = 0, animate_to_ = 0;
    double animate_fps_ = 4;
    bool as_shown_ = false;  // the text at the view's size (presentation's), with its notes
};

}  // namespace hullscope::ui
