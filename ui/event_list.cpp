#include "event_list.hpp"

#include <algorithm>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "widgets.hpp"

namespace hullscope::ui {

void EventList::draw(Session& s) {
    if (!s.run) return;
    const Replay& replay = *s.run->replay;
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##search", "search (type, ids, numbers)", &filter_.search);
    if (ImGui::TreeNode("types shown")) {
        for (std::size_t i = 0; i < kEventTypeCount; ++i) {
            bool on = filter_.types[i];
            if (ImGui::Checkbox(std::string(event_infos()[i].name).c_str(), &on)) filter_.types[i] = on;
        }
        if (ImGui::SmallButton("all")) filter_.types.fill(true);
        ImGui::SameLine();
        if (ImGui::SmallButton("decisions only")) {
            for (std::size_t i = 0; i < kEventTypeCount; ++i)
                filter_.types[i] = event_infos()[i].layer != Layer::Mutation;
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("stages only")) {
            filter_.types.fill(false);
            filter_.types[Event(StageEvent{}).index()] = true;
        }
        ImGui::TreePop();
    }
    if (!applied_filter_ || !(*applied_filter_ == filter_) || filtered_serial_ != s.serial) {
        filtered_ = filter_events(replay, filter_);
        applied_filter_ = filter_;
        filtered_serial_ = s.serial;
        s.scroll_to_current = true;
    }
    ImGui::Checkbox("keep the current event in view", &s.follow);
    ImGui::SameLine();
    ImGui::TextDisabled("%zu", filtered_.size());
    ImGui::BeginChild("list", ImVec2(0, 0), true);
    const float row = ImGui::GetTextLineHeightWithSpacing();
    const std::size_t current = replay.step();  // event current - 1 led here
    if (s.scroll_to_current && current > 0) {
        const auto it = std::lower_bound(filtered_.begin(), filtered_.end(), static_cast<std::uint32_t>(current - 1));
        const float y = static_cast<float>(it - filtered_.begin()) * row;
        const float top = ImGui::GetScrollY(), h = ImGui::GetWindowHeight();
        if (y < top || y > top + h - 2 * row) ImGui::SetScrollY(std::max(0.0f, y - h * 0.4f));
        s.scroll_to_current = false;
    }
    if (ImGui::BeginTable("events", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(filtered_.size()), row);
        while (clipper.Step()) {
            for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
                const std::uint32_t i = filtered_[static_cast<std::size_t>(r)];
                const Event& e = replay.events()[i];
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                const std::string step = std::to_string(i + 1) + "##e" + std::to_string(i);
                if (ImGui::Selectable(step.c_str(), i + 1 == current, ImGuiSelectableFlags_SpanAllColumns))
                    s.pause(), s.seek(i + 1);
                ImGui::TableNextColumn();
                ImGui::TextColored(type_color(e), "%s", std::string(event_type_name(e, replay.state().dimension())).c_str());
                ImGui::TableNextColumn();
                const std::string what = describe_event(e, replay.state().dimension());
                ImGui::TextUnformatted(what.c_str());
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", what.c_str());
            }
        }
        ImGui::EndTable();
    }
    ImGui::EndChild();
}

}  // namespace hullscope::ui
