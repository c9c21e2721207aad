#include "timeline_panel.hpp"

#include <algorithm>

#include <imgui.h>

#include "glfw_loader.h"
#include "widgets.hpp"

namespace hullscope::ui {

void TimelinePanel::draw(Session& s) {
    if (!s.run) {
        if (s.loader.busy() || s.first_error.empty()) {
            ImGui::TextDisabled("building the first run...");
        } else {  // kept until a run opens: the status bar's notice fades
            ImGui::PushTextWrapPos(0);
            ImGui::TextColored(kErrorText, "%s", s.first_error.c_str());
            ImGui::PopTextWrapPos();
            ImGui::TextDisabled("Open another: File > Open (Ctrl+O), or drop a file on the window.");
        }
        return;
    }
    Replay& replay = *s.run->replay;
    const std::size_t last = replay.step_count() - 1;
    auto button = [](const char* label, const char* tip) {
        const bool b = ImGui::Button(label, ImVec2(em(label[0] == 'P' ? 56 : 34), 0));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
        ImGui::SameLine();
        return b;
    };
    if (button("|<", "the first step (Home)")) s.pause(), s.seek(0);
    if (button("<<", "the previous iteration (Down)")) s.pause(), s.seek(previous_iteration_step(replay, replay.step()));
    if (button("<", "one step back (Left)")) s.pause(), s.step_by(-1);
    if (button(s.player.playing() ? "Pause" : "Play", "play / pause (Space)")) {
        if (s.player.playing()) s.pause();
        else s.start_play();
    }
    if (button(">", "one step on (Right)")) s.pause(), s.step_by(+1);
    if (button(">>", "the next iteration (Up)")) s.pause(), s.seek(next_iteration_step(replay, replay.step()));
    if (button(">|", "the last step (End)")) s.pause(), s.seek(last);
    ImGui::SetNextItemWidth(em(96));
    int g = static_cast<int>(s.granularity);
    if (ImGui::Combo("##granularity", &g, kGranularityNames, 3)) s.granularity = static_cast<Granularity>(g);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("how far a step on goes (keys, clicker, play): every event, the decisions only, or "
                          "whole iterations (G)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(em(120));
    float speed = static_cast<float>(s.player.speed());
    if (ImGui::SliderFloat("steps/s", &speed, 0.25f, 2000.0f, "%.3g", ImGuiSliderFlags_Logarithmic))
        s.player.set_speed(speed);
    if (s.player.playing() && waiting_for_check_) {
        ImGui::SameLine();
        ImGui::TextDisabled("waiting for the validator (iteration %d checked)", s.checker.checked());
    }
    if (!s.stop_reason.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("stopped: %s", s.stop_reason.c_str());
    }
    int step = static_cast<int>(replay.step());
    ImGui::SetNextItemWidth(-1);
    const std::string label = "step %d / " + std::to_string(last);
    if (ImGui::SliderInt("##scrub", &step, 0, static_cast<int>(last), label.c_str(), ImGuiSliderFlags_AlwaysClamp))
        s.pause(), s.seek(static_cast<std::size_t>(step));
    const Replay::State& state = replay.state();
    ImGui::Text("iteration %d", state.iteration());
    ImGui::SameLine();
    if (const Event* e = state.event())
        text_wrappedf("%s: %s", event_label(*e, state.dimension()).c_str(), describe_event(*e, state.dimension()).c_str());
    else ImGui::TextDisabled("before the first event");
}

bool TimelinePanel::key(Session& s, int key) {
    const Replay& replay = *s.run->replay;
    switch (key) {
        case GLFW_KEY_SPACE:
            if (s.player.playing()) s.pause();
            else if (replay.step() + 1 < replay.step_count()) s.start_play();
            return true;
        case GLFW_KEY_RIGHT:
        case GLFW_KEY_PAGE_DOWN: s.pause(), s.step_by(+1); return true;
        case GLFW_KEY_LEFT:
        case GLFW_KEY_PAGE_UP: s.pause(), s.step_by(-1); return true;
        case GLFW_KEY_G:  // the next granularity: events, decisions, iterations
            s.granularity = static_cast<Granularity>((static_cast<int>(s.granularity) + 1) % 3);
            s.notify(std::string("stepping by ") + kGranularityNames[static_cast<int>(s.granularity)], false);
            return true;
        case GLFW_KEY_UP: s.pause(), s.seek(next_iteration_step(replay, replay.step())); return true;
        case GLFW_KEY_DOWN: s.pause(), s.seek(previous_iteration_step(replay, replay.step())); return true;
        case GLFW_KEY_HOME: s.pause(), s.seek(0); return true;
        case GLFW_KEY_END: s.pause(), s.seek(replay.step_count() - 1); return true;
        default: return false;
    }
}

void TimelinePanel::play_frame(Session& s, double seconds) {
    if (!s.run || !s.player.playing()) return;
    if (s.play_fresh) seconds = std::min(seconds, 1.0 / 60), s.play_fresh = false;
    Replay& replay = *s.run->replay;
    const Divergence* divergence = s.diff && s.diff->divergence ? &*s.diff->divergence : nullptr;
    for (std::size_t n = s.player.advance(seconds); n > 0; --n) {
        if (replay.step() + 1 >= replay.step_count()) {
            s.pause();
            s.stop_reason = "the end of the run";
            return;
        }
        // With a breakpoint on a broken invariant, play keeps behind the background check:
        // into an iteration only once it is checked (done: once the whole check is).
        if (s.breaks.invalid && !s.checker_applied && !checked_far_enough(replay, s.checker.checked())) {
            waiting_for_check_ = true;
            return;
        }
        waiting_for_check_ = false;
        // One unit of the granularity, but no farther than a breakpoint or the divergence on
        // the way.
        const std::size_t from = replay.step();
        std::size_t to = step_by_granularity(replay, from, s.granularity, +1);
        if (const auto hit = s.breaks.next_hit(replay, from, to)) to = std::min(to, *hit);
        if (divergence && divergence->step_a > from) to = std::min(to, divergence->step_a);
        s.seek(to);
        if (divergence && replay.step() == divergence->step_a) {
            s.pause();
            s.stop_reason = "the runs part here (" + divergence->what + ")";
            s.notify("stopped at step " + std::to_string(replay.step()) + ": " + divergence->detail, false);
            return;
        }
        if (std::string why = s.breaks.hit(replay, replay.step()); !why.empty()) {
            s.pause();
            s.stop_reason = "breakpoint: " + why;
            s.notify("stopped at step " + std::to_string(replay.step()) + ", " + s.stop_reason, false);
            if (s.finding && s.finding->step == replay.step()) s.show_finding();
            return;
        }
    }
}

}  // namespace hullscope::ui
