#include "inspector_panel.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "hullscope/text.hpp"
#include "run_export.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

void InspectorPanel::draw(Session& s) {
    if (!s.run) return;
    const Replay& replay = *s.run->replay;
    const Replay::State& st = replay.state();
    if (!s.stand_in_lines.empty()) {  // edit mode's chosen piece, drawn in place of the step
        section("the piece chosen (edit mode)");
        for (const std::string& line : s.stand_in_lines) text_wrapped(line);
        ImGui::Separator();
    }
    if (s.finding && s.finding->step == st.step()) {
        // The broken invariant, in the validator's own numbers (its face's plane as the builder
        // had it), the point and face selected in the view.
        const ValidationIssue& f = s.finding->issue;
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
        text_wrappedf("broken after iteration %d: %s", s.finding->iteration, f.invariant.c_str());
        ImGui::PopStyleColor();
        text_wrapped(f.detail);
        if (!std::isnan(f.distance) && st.tolerance() > 0)
            text_wrappedf("%.17g = %.3g tolerances, where %.3g tolerances (%.17g) are allowed", f.distance,
                               f.distance / st.tolerance(), f.limit / st.tolerance(), f.limit);
        ImGui::Separator();
    }
    // Numbers at 3 significant digits to read, or at 17, which give every double back exactly.
    if (ImGui::Checkbox("full precision (17 digits)", &full_precision_)) report_step_ = static_cast<std::size_t>(-1),
                                                                         point_report_.reset(), face_report_.reset();
    const int digits = full_precision_ ? kFullPrecision : 3;
    auto copy_button = [](const char* id, const std::string& text) {
        ImGui::SameLine();
        if (ImGui::SmallButton(id)) ImGui::SetClipboardText(text.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("copy, at full precision");
    };
    if (ImGui::CollapsingHeader("The current event", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (const Event* e = st.event()) {
            text_wrappedf("step %zu: %s", st.step(), event_label(*e, st.dimension()).c_str());
            std::string all;
            for (const std::string& line : decision_lines(replay, kFullPrecision)) all += line + "\n";
            copy_button("copy##event", all);
        }
        for (const std::string& line : decision_lines(replay, digits)) text_wrapped(line);
    }
    ImGui::Separator();
    ImGui::SetNextItemWidth(em(110));
    ImGui::InputInt("point", &pick_point_input_, 1, 10);
    ImGui::SameLine();
    if (ImGui::Button("inspect##p") && pick_point_input_ >= 0 &&
        static_cast<std::size_t>(pick_point_input_) < replay.points().size())
        s.select(pick_point_input_, -1);
    ImGui::SetNextItemWidth(em(110));
    ImGui::InputInt("face", &pick_face_input_, 1, 10);
    ImGui::SameLine();
    if (ImGui::Button("inspect##f") && pick_face_input_ >= 0)
        s.select(-1, pick_face_input_);
    ImGui::TextDisabled("or click a point or a face in the view, or pick one here:");
    // The lists, clipped to the rows in view, so that a run of 10^6 points costs what it shows.
    auto pick_list = [&](const char* label, std::size_t count, auto&& row) {
        if (!ImGui::TreeNode(label)) return;
        ImGui::BeginChild(label, ImVec2(0, std::min(em(200), em(20) * static_cast<float>(count) + em(8))), true);
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(count));
        while (clipper.Step())
            for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) row(static_cast<std::size_t>(i));
        ImGui::EndChild();
        ImGui::TreePop();
    };
    const std::span<const int> live = st.live_face_ids();
    pick_list(("live faces (" + std::to_string(live.size()) + ")###live faces").c_str(), live.size(), [&](std::size_t i) {
        const int id = live[i];
        const ReplayFace f = st.face_by_id(id);
        const std::string text = "face " + std::to_string(id) + ": " + std::to_string(f.polygon.size()) +
                                 " vertices, made at step " + std::to_string(f.created_step);
        if (ImGui::Selectable(text.c_str(), id == s.selected_face)) s.select(-1, id);
    });
    pick_list(("points (" + std::to_string(st.point_count()) + ")###points").c_str(), st.point_count(), [&](std::size_t i) {
        const ReplayPoint p = st.point(static_cast<int>(i));
        std::string text = "point " + std::to_string(i) + ": " + std::string(point_status_name(p.status));
        if (p.face >= 0) text += " (face " + std::to_string(p.face) + ")";
        if (ImGui::Selectable(text.c_str(), static_cast<int>(i) == s.selected_point)) s.select(static_cast<int>(i), -1);
    });
    if (report_serial_ != s.serial) {  // a new run: its reports are made again
        point_report_.reset(), face_report_.reset();
        report_serial_ = s.serial, report_step_ = static_cast<std::size_t>(-1);
    }
    if (report_step_ != st.step() || report_point_ != s.selected_point || report_face_ != s.selected_face) {
        // A point's or a face's history is the whole run's: kept while it stays selected (a
        // load resets the reports), and only its state now is brought up to the step.
        if (s.selected_point < 0) point_report_.reset();
        else if (point_report_ && point_report_->point == s.selected_point) update_point_report(replay, *point_report_);
        else point_report_ = inspect_point(replay, s.selected_point, digits);
        if (s.selected_face < 0) face_report_.reset();
        else if (face_report_ && face_report_->face == s.selected_face) update_face_report(replay, *face_report_);
        else face_report_ = inspect_face(replay, s.selected_face, digits);
        report_step_ = st.step(), report_point_ = s.selected_point, report_face_ = s.selected_face;
    }
    auto history = [&](const std::vector<HistoryEntry>& h) {
        // As tall as its rows: the panel scrolls, so a long life is read whole, not in a slot.
        if (!ImGui::BeginTable("history", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
        ImGui::TableSetupColumn("step", ImGuiTableColumnFlags_WidthFixed, em(52));
        ImGui::TableSetupColumn("it.", ImGuiTableColumnFlags_WidthFixed, em(34));
        ImGui::TableSetupColumn("what");
        ImGui::TableHeadersRow();
        for (const HistoryEntry& e : h) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            const std::string label = std::to_string(e.step) + "##h" + std::to_string(e.step);
            if (ImGui::Selectable(label.c_str(), e.step == st.step(), ImGuiSelectableFlags_SpanAllColumns))
                s.pause(), s.seek(e.step);
            ImGui::TableNextColumn();
            ImGui::Text("%d", e.iteration);
            ImGui::TableNextColumn();
            if (e.step > st.step()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
            text_wrapped(e.what);
            if (e.step > st.step()) ImGui::PopStyleColor();
        }
        ImGui::EndTable();
    };
    if (point_report_ && point_report_->point >= 0) {
        const PointReport& r = *point_report_;
        ImGui::Separator();
        ImGui::Text("point %d", r.point);
        const std::string at = number_text(r.position.x, digits) + ", " + number_text(r.position.y, digits) + ", " +
                               number_text(r.position.z, digits);
        text_wrappedf("(%s)", at.c_str());
        copy_button("copy##point", number_text(r.position.x, kFullPrecision) + " " + number_text(r.position.y, kFullPrecision) +
                                       " " + number_text(r.position.z, kFullPrecision));
        ImGui::Text("now: %s", std::string(point_status_name(r.now.status)).c_str());
        if (r.now.face >= 0) {
            ImGui::SameLine();
            ImGui::Text("of face %d", r.now.face);
        }
        if (r.has_face)
            text_wrappedf("%s above its face's plane (the builder's; tolerance %s)",
                               distance_text(r.distance, r.tolerance, digits).c_str(), number_text(r.tolerance, digits).c_str());
        std::string faces;
        for (int f : r.faces_assigned) faces += (faces.empty() ? "" : ", ") + std::to_string(f);
        text_wrappedf("assigned to: %s", faces.empty() ? "no face" : faces.c_str());
        history(r.history);
    }
    if (face_report_) {
        const FaceReport& r = *face_report_;
        ImGui::Separator();
        const std::size_t now = st.step();
        ImGui::Text("face %d  (%s)", r.face,
                    r.live                 ? "live"
                    : r.created_step == 0  ? "not in this run"
                    : !r.made_by(now)      ? "not made yet; as it will be made:"
                                           : "deleted; as it was last:");
        if (!r.polygon.empty()) {
            std::string v;
            for (int p : r.polygon) {
                if (!v.empty()) v += ' ';
                v += std::to_string(p);
            }
            text_wrappedf("vertices: %s", v.c_str());
            const Plane& p = r.plane;
            const std::string plane = "n = (" + number_text(p.normal.x, digits) + ", " + number_text(p.normal.y, digits) +
                                      ", " + number_text(p.normal.z, digits) + "), offset " + number_text(p.offset, digits);
            text_wrappedf("plane (the builder's): %s", plane.c_str());
            copy_button("copy##plane", number_text(p.normal.x, kFullPrecision) + " " + number_text(p.normal.y, kFullPrecision) +
                                           " " + number_text(p.normal.z, kFullPrecision) + " " +
                                           number_text(p.offset, kFullPrecision));
            ImGui::Text("%s %s", st.dimension() == 2 ? "length" : "area", number_text(r.area, digits).c_str());
        }
        // The whole life, ahead of the current step too (greyed there), for jumping to it.
        auto when = [&](const char* what, std::size_t step) {
            if (step == 0) return;
            if (step > now) ImGui::TextDisabled("%s at step %zu (ahead)", what, step);
            else ImGui::Text("%s at step %zu", what, step);
        };
        when("made", r.created_step);
        const std::string ended = r.absorbed_by >= 0 ? "merged into face " + std::to_string(r.absorbed_by) : "deleted";
        when(ended.c_str(), r.deleted_step);
        if (r.live && ImGui::SmallButton("save its outside points..."))
            s.ask_save(Saving::Points, chosen_points(replay, PointChoice::Outside, r.face),
                     "the points outside face " + std::to_string(r.face));
        if (!r.polygon.empty()) {
            if (ImGui::SmallButton("save the points within k tolerances of its plane..."))
                s.ask_save(Saving::Points, chosen_points(replay, PointChoice::Near, r.face, near_tolerances_),
                         "the points within " + number_text(near_tolerances_, 3) + " tolerances of face " +
                             std::to_string(r.face) + "'s plane");
            ImGui::SameLine();
            ImGui::SetNextItemWidth(em(70));
            ImGui::InputDouble("k##near", &near_tolerances_, 0, 0, "%g");
            if (!(near_tolerances_ >= 0) || !std::isfinite(near_tolerances_)) near_tolerances_ = 1;
        }
        if (r.live) {
            ImGui::Text("conflict list: %zu points, %zu coplanar", r.conflict.size(), r.coplanar);
            if (!r.conflict.empty() && ImGui::TreeNode("conflict points")) {
                for (std::size_t i = 0; i < r.conflict.size() && i < 500; ++i) {
                    const std::string label = std::to_string(r.conflict[i]);
                    if (ImGui::SmallButton(label.c_str())) s.select(r.conflict[i], -1);
                    if ((i + 1) % 8) ImGui::SameLine();
                }
                ImGui::NewLine();
                ImGui::TreePop();
            }
        }
        history(r.history);
    }
}
void BreakpointsPanel::draw(Session& s) {
    text_wrapped("Play (Space) runs to the next step that any of these stops at.");
    section("on every event of a type");
    for (std::size_t i = 0; i < kEventTypeCount; ++i) {
        bool on = s.breaks.types[i];
        if (ImGui::Checkbox(std::string(event_infos()[i].name).c_str(), &on)) s.breaks.types[i] = on;
        if (i % 2 == 0) ImGui::SameLine(em(180));
    }
    auto id_list = [&](const char* what, std::vector<int>& ids, int& input, const char* tip) {
        section(what);
        ImGui::TextDisabled("%s", tip);
        ImGui::SetNextItemWidth(em(120));
        ImGui::InputInt((std::string("##") + what).c_str(), &input);
        ImGui::SameLine();
        if (ImGui::Button((std::string("add##") + what).c_str()) && input >= 0 &&
            std::find(ids.begin(), ids.end(), input) == ids.end())
            ids.push_back(input);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const std::string label = std::to_string(ids[i]) + " x##" + what + std::to_string(i);
            if (ImGui::SmallButton(label.c_str())) {
                ids.erase(ids.begin() + static_cast<long>(i));
                break;
            }
            ImGui::SameLine();
        }
        ImGui::NewLine();
    };
    id_list("on a point", s.breaks.points, add_point_, "at every event of its history: EP, reassigned, interior, coplanar, ...");
    id_list("on a face", s.breaks.faces, add_face_, "at every event of its history: made, gives or sees EP, on the horizon, merged, ...");
    id_list("on an iteration", s.breaks.iterations, add_iteration_, "when it starts (its extreme point)");
    section("on the validator");
    if (ImGui::Checkbox("the first step with a broken invariant", &s.breaks.invalid) && s.breaks.invalid) s.checked_run = 0;
    if (s.breaks.invalid) {
        if (s.checker.busy()) ImGui::ProgressBar(s.checker.progress(), ImVec2(-1, 0), "checking every iteration...");
        else if (s.finding) {
            text_wrappedf("broken at step %zu (after iteration %d): %s: %s", s.finding->step, s.finding->iteration,
                               s.finding->issue.invariant.c_str(), s.finding->issue.detail.c_str());
            if (ImGui::Button("show it", ImVec2(-1, 0))) s.show_finding();
        } else if (s.breaks.invalid_step) ImGui::Text("broken at step %zu", *s.breaks.invalid_step);
        else if (s.checker_applied) ImGui::TextDisabled("every invariant held at every iteration");
    }
    if (!s.breaks.empty() && s.run) {
        ImGui::Separator();
        if (ImGui::Button("next breakpoint")) {
            if (auto k = s.breaks.next_hit(*s.run->replay, s.run->replay->step(), s.run->replay->step_count() - 1)) s.seek(*k);
            else s.notify("no breakpoint after this step", false);
        }
    }
}
}  // namespace hullscope::ui
