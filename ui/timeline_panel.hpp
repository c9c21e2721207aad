// The timeline under the view: the step buttons, play and its speed, the granularity, the
// scrubber and the current event; the keys that step; and play itself, a frame at a time.
#pragma once

#include <imgui.h>

#include "session.hpp"

namespace hullscope::ui {

class TimelinePanel {
public:
    void draw(Session& s);
    // The stepping keys (arrows, PageUp/PageDown, Space, G, Home/End); true when `key` was one.
    bool key(Session& s, int key);
    // Play's steps for `seconds` of it, stopping at breakpoints, the divergence of a
    // comparison and the end; held behind the validator's check when its breakpoint is on.
    void play_frame(Session& s, double seconds);
    // Its height under the view at the text size now: three lines of buttons, scrubber, event.
    static float height() { return 92.0f * ImGui::GetFontSize() / 15.0f; }

private:
    bool waiting_for_check_ = false;  // play held at the background check's last iteration
};

}  // namespace hullscope::ui
