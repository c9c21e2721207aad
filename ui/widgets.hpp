// Small ImGui pieces every panel of the window uses.
#pragma once

#include <imgui.h>

#include "hullscope/events.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/replay_scene.hpp"

namespace hullscope::ui {

// A line of help in the disabled colour, wrapped to the panel.
inline void hint(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

// A heading over a group of widgets (ImGui 1.86 has no SeparatorText).
inline void section(const char* text) {
    ImGui::Spacing();
    ImGui::TextDisabled("%s", text);
    ImGui::Separator();
}

// The event list's colour for a type: the renderer's colour for the marks it makes.
inline ImVec4 type_color(const Event& e) {
    const Rgba c = event_color(e);
    return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
}

// The fixed panels around the view: placed by the layout, cleared under by the window.
inline constexpr ImGuiWindowFlags kFixedPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                                ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;

// Errors' text colour.
inline const ImVec4 kErrorText(1.0f, 0.42f, 0.42f, 1.0f);

}  // namespace hullscope::ui
