// Presentation mode and the text's size: in front of a class the window goes fullscreen, the
// panels give way to the view, the caption and the timeline, the text is drawn large enough to
// read from the back of the room (ImGui's font atlas and the caption's rebuilt at that size),
// the theme can be light for a projector, a line of speaker's notes says what each step does,
// and F1 shows a glossary of the terms. The scale applies outside presentation mode too
// (`view --ui-scale`, View > Text size).
#pragma once

#include <functional>
#include <utility>

#include <imgui.h>

#include "scene_view.hpp"
#include "session.hpp"
#include "timeline_panel.hpp"

struct GLFWwindow;

namespace hullscope::ui {

class Presentation {
public:
    // `present`: start in presentation mode; `ui_scale`: the text's scale (0: 1 in normal mode,
    // 2 in presentation mode), times the monitor's content scale.
    Presentation(bool present, double ui_scale);
    // Once the window and the view exist: the fonts, the theme, fullscreen when asked.
    void start(GLFWwindow* window, SceneView& view);
    // Before ImGui's frame: a changed scale or theme rebuilds the fonts and the style.
    void before_frame(Session& s, SceneView& view);
    bool take_atlas_rebuilt() { return std::exchange(atlas_rebuilt_, false); }

    bool active() const { return active_; }
    void set_active(bool on);
    float scale() const { return applied_scale_ / ratio_; }  // of the text now, in window points
    // P, + and -, L, F1; true when `key` was one of them.
    bool key(int key);
    // The layout while presenting: the view over the window, the timeline under it.
    // `split` shares the view's place with a compared run, before the timeline is drawn.
    void layout(Session& s, TimelinePanel& timeline, SceneView& view, const std::function<void()>& split);
    void menu();      // in the View menu
    void glossary();  // the F1 window, while open
    // What the window is cleared to: the colour the panels (drawn without a background) show.
    ImVec4 window_background() const { return background_; }

private:
    void apply_style();
    void apply_scale(SceneView& view, float scale);
    float pixel_ratio() const;
    void set_fullscreen(bool on);
    float wanted_scale() const;

    GLFWwindow* window_ = nullptr;
    bool active_ = false;
    bool light_[2] = {false, true};  // the light theme (a projector's): normal mode, presenting
    bool glossary_open_ = false;
    float normal_scale_ = 1, present_scale_ = 2;  // before the content scale
    float content_scale_ = 1;     // the monitor's (HiDPI)
    float applied_scale_ = 0;     // the fonts' scale built, in pixels; 0: none yet
    float ratio_ = 1;             // framebuffer pixels a window point when it was built
    bool applied_light_ = false;
    bool atlas_rebuilt_ = false;
    bool fullscreen_ = false;
    int windowed_[4] = {0, 0, 1400, 860};  // x, y, w, h to return to
    ImVec4 background_{0.06f, 0.07f, 0.09f, 1.0f};
};

}  // namespace hullscope::ui
