// Small ImGui pieces every panel of the window uses.
#pragma once

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <string_view>

#include <imgui.h>

#include "hullscope/events.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/replay_scene.hpp"
#include "text_layout.hpp"

namespace hullscope::ui {

// Text wrapped to the panel at spaces and line breaks only (text_layout.hpp).
inline void text_wrapped(std::string_view text) {
    const float width = std::max(1.0f, ImGui::GetContentRegionAvail().x);
    auto measure = [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; };
    for (const auto& [begin, end] : wrap_at_spaces(text, width, measure))
        ImGui::TextUnformatted(text.data() + begin, text.data() + end);
}

// text_wrapped() of a printf-style format.
inline void text_wrappedf(const char* format, ...) IM_FMTARGS(1);
inline void text_wrappedf(const char* format, ...) {
    va_list args, copy;
    va_start(args, format);
    va_copy(copy, args);
    const int n = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    std::string s(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
    if (n > 0) std::vsnprintf(s.data(), s.size() + 1, format, args);
    va_end(args);
    text_wrapped(s);
}

// `px` pixels at the base text size (15 px), in the text size now: the panels' fixed sizes
// follow the UI scale.
inline float em(float px) { return px * ImGui::GetFontSize() / 15.0f; }

// A line of help in the disabled colour, wrapped to the panel.
inline void hint(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    text_wrapped(text);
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
