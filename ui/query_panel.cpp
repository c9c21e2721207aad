#include "query_panel.hpp"

#include <cmath>

#include <imgui.h>

#include "hullscope/text.hpp"
#include "view_control.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

void QueryPanel::tab(const Session& s) {
    const bool was_open = open_;
    open_ = ImGui::BeginTabItem("Query");
    if (open_) draw(s), ImGui::EndTabItem();
    if (was_open != open_) changed_ = true;
}

bool QueryPanel::drag(const Camera& camera, glm::vec2 px, glm::vec2 size, bool pressed_over_view) {
    if (pressed_over_view && open_ && input_.ray && ImGui::GetIO().KeyShift) ray_drag_from_ = px;
    if (!ray_drag_from_) return false;
    const glm::dvec3 a = at_target_depth(camera, *ray_drag_from_, size), b = at_target_depth(camera, px, size);
    if (b != a) {
        const glm::dvec3 d = glm::normalize(b - a);
        input_.origin = {a.x, a.y, a.z};
        input_.direction = {d.x, d.y, d.z};
        changed_ = true;
    }
    if (!ImGui::IsMouseDown(0)) ray_drag_from_.reset();
    return true;
}

void QueryPanel::draw(const Session& s) {
    section("ask the hull at this step");
    int ray = input_.ray ? 1 : 0;
    changed_ |= ImGui::RadioButton("a point", &ray, 0);
    ImGui::SameLine();
    changed_ |= ImGui::RadioButton("a ray", &ray, 1);
    input_.ray = ray == 1;
    auto vec = [&](const char* label, Vec3& v) {
        double xyz[3] = {v.x, v.y, v.z};
        ImGui::SetNextItemWidth(-em(60));
        if (ImGui::InputScalarN(label, ImGuiDataType_Double, xyz, 3, nullptr, nullptr, "%.6g")) {
            if (std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2])) v = {xyz[0], xyz[1], xyz[2]};
            changed_ = true;
        }
    };
    if (input_.ray) {
        vec("origin", input_.origin);
        vec("direction", input_.direction);
    } else {
        vec("point", input_.point);
    }
    hint(input_.ray ? "or click the view: the ray from the eye through the cursor; or Shift+drag: "
                            "a ray from where the drag starts towards the cursor, at the target's depth"
                          : "or click the view: the point under the cursor at the target's depth");
    section("the answer");
    for (const std::string& line : answer_.lines) text_wrapped(line);
    if (!answer_.asked || answer_.planes.empty()) return;
    section(input_.ray ? "where it crosses each plane (t), in order" : "each plane's signed distance, largest first");
    const double tolerance = s.run ? s.run->replay->state().tolerance() : 0;
    if (ImGui::BeginTable("planes", 3, ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg, ImVec2(0, em(220)))) {
        ImGui::TableSetupColumn("face");
        ImGui::TableSetupColumn(input_.ray ? "t" : "distance");
        ImGui::TableSetupColumn(input_.ray ? "" : "in tolerances");
        ImGui::TableSetupScrollFreeze(0, 1);
        ImGui::TableHeadersRow();
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(answer_.planes.size()));
        while (clipper.Step())
            for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
                const PlaneReading& r = answer_.planes[static_cast<std::size_t>(i)];
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::Text("%d", r.face);
                ImGui::TableNextColumn();
                ImGui::Text("%s", number_text(r.value, 6).c_str());
                ImGui::TableNextColumn();
                if (input_.ray) ImGui::TextDisabled("%s", r.going_in ? "going in" : "coming out");
                else if (tolerance > 0) ImGui::TextDisabled("%s", number_text(r.value / tolerance, 3).c_str());
            }
        ImGui::EndTable();
    }
}

// The answer for the question and the step now, and the marks the view draws while the tab is open.
void QueryPanel::refresh(Session& s, ExtraMarks& marks) {
    if (!s.run) return;
    const std::size_t step = s.run->replay->step();
    if (open_ && (changed_ || step != step_ || s.serial != serial_)) {
        const Sphere& b = s.scenes->bounds();
        const Vec3 centre{b.centre.x, b.centre.y, b.centre.z};
        const double reach = length(input_.origin - centre) + 2 * b.radius;
        answer_ = answer_query(s.run->replay->state(), input_, s.run->replay->state().tolerance(), reach);
        step_ = step, serial_ = s.serial;
        marks = answer_.marks;
        s.frame_dirty = true;
    } else if (!open_ && !marks.empty()) {
        marks = {};
        s.frame_dirty = true;
    }
    changed_ = false;
}


void QueryPanel::click(const Camera& camera, glm::vec2 px, glm::vec2 size) {
    if (input_.ray) {
        const Ray r = pick_ray(camera, px, size);
        input_.origin = {r.origin().x, r.origin().y, r.origin().z};
        input_.direction = {r.direction.x, r.direction.y, r.direction.z};
    } else {
        const glm::dvec3 p = at_target_depth(camera, px, size);
        input_.point = {p.x, p.y, p.z};
    }
    changed_ = true;
}
}  // namespace hullscope::ui
