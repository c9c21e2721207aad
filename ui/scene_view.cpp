#include "scene_view.hpp"

#include <algorithm>
#include <iostream>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "view_control.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

namespace {

// By PointStatus; removed points (5) are never drawn.
constexpr const char* kStatusNames[] = {"unprocessed", "outside (assigned)", "coplanar", "interior", "vertex", "",
                                        "left outside (vertex limit)"};

}  // namespace

SceneView::SceneView(const GlApi& gl, int samples, std::string camera_json)
    : gl_(gl), renderer_(gl), overlay_(gl), camera_json_(std::move(camera_json)) {
    still_samples_ = samples >= 0 ? samples : is_software_renderer(gl_renderer_string(gl_)) ? 0 : 4;
}

// A frame of `scenes` for this camera, on the view's background.
Frame SceneView::build_frame(const ReplayScene& scenes, const FrameOptions& o) const {
    Frame frame = scenes.build(o, scenes.space(camera_));
    if (background_) frame.scene.background = *background_;
    return frame;
}

void SceneView::toggle_orthographic(const Session& s) {
    camera_.orthographic = !camera_.orthographic;
    if (s.scenes) clamp_view(camera_, s.scenes->bounds(), view_limits(s.scenes->bounds()));
}

void SceneView::draw_other(const ReplayScene& scenes, const std::string& name, const ExtraMarks& marks, bool moving,
                           OffscreenTarget& target, int w, int h) {
    FrameOptions o = frame_options_;
    o.source = name;
    o.selected_point = o.selected_face = -1;
    o.extra = marks;
    if (moving) o.point_budget = kMovingPointBudget;
    const Frame frame = build_frame(scenes, o);
    target.bind();
    renderer_.draw(frame.scene, camera_, w, h);
    draw_overlay(frame, w, h);
    target.resolve();
}

void SceneView::fit(Session& s) {
    if (!s.drawn_scenes()) return;
    camera_ = s.drawn_scenes()->camera(std::max(16, static_cast<int>(viewport_.w)), std::max(16, static_cast<int>(viewport_.h)),
                              !show_overlay_);
    s.view_dirty = true;
}

bool SceneView::focus_selection(Session& s) {
    if (!s.run || !s.scenes) return false;
    const std::optional<glm::dvec3> at =
        selection_position(s.run->replay->state(), s.run->replay->points(), s.selected_point, s.selected_face);
    if (!at || *at == camera_.target) return false;
    focus(camera_, *at, s.scenes->bounds());
    s.view_dirty = true;
    s.last_motion = Clock::now();
    return true;
}

void SceneView::input(Session& s, QueryPanel& query, EditPanel& edit) {
    if (!s.run) return;
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const bool over = viewport_.contains(mouse) && !io.WantCaptureMouse;
    const glm::vec2 px(mouse.x - viewport_.x, mouse.y - viewport_.y), size(viewport_.w, viewport_.h);
    if (over && io.MouseWheel != 0 && s.scenes) {
        zoom(camera_, io.MouseWheel, px, size, s.scenes->bounds());
        s.view_dirty = true;
        s.last_motion = Clock::now();
    }
    for (int b = 0; b < 3; ++b)
        if (over && ImGui::IsMouseClicked(b)) dragging_ = true;
    if (over && ImGui::IsMouseClicked(0)) double_clicked_ = ImGui::IsMouseDoubleClicked(0);
    // The query tool's ray, dragged out on the view: from the press to the cursor, at the
    // target's depth; the camera stays.
    if (query.drag(camera_, px, size, over && ImGui::IsMouseClicked(0))) {
        if (!ImGui::IsMouseDown(0)) dragging_ = false;
        return;
    }
    // Edit mode: a point dragged, or the cutting plane; the camera stays.
    {
        const std::vector<char> none;
        const std::vector<char>& pickable = shown_frame_ ? shown_frame_->drawn_points : none;
        if (edit.drag(s, camera_, px, size, over && ImGui::IsMouseClicked(0), ImGui::IsMouseReleased(0), pickable)) {
            if (!ImGui::IsMouseDown(0)) dragging_ = false;
            return;
        }
    }
    if (dragging_) {
        const glm::vec2 d(io.MouseDelta.x, io.MouseDelta.y);
        if (d != glm::vec2(0)) {
            if (ImGui::IsMouseDown(0) && s.run->replay->state().dimension() == 3) orbit(camera_, d), s.view_dirty = true;
            else if ((ImGui::IsMouseDown(1) || ImGui::IsMouseDown(2) || ImGui::IsMouseDown(0)) && s.scenes)
                pan(camera_, d, viewport_.h, s.scenes->bounds()), s.view_dirty = true;
        }
        if (ImGui::IsMouseReleased(0)) {
            // A click, not a drag (the farthest the mouse went while down): pick.
            if (io.MouseDragMaxDistanceSqr[0] < 16 && s.scenes) {
                // Only the points the picture shows can be picked (not those hidden by a
                // toggle or left out past the point budget).
                const std::vector<char> none;
                const std::vector<char>& pickable = shown_frame_ ? shown_frame_->drawn_points : none;
                const std::span<const Vec3> points = s.run->replay->points();
                const int p = query.open() ? -1 : pick_point(points, camera_, px, size, 8.0f, pickable);
                if (query.open()) query.click(camera_, px, size);
                // A picture in place of the step: nothing of the run to pick (a piece is chosen).
                else if (s.stand_in) edit.click(s, camera_, px, size);
                else if (p < 0 && edit.click(s, camera_, px, size)) {}  // a point added
                else if (p >= 0) s.select(p, -1);
                else s.select(-1, pick_face(s.run->replay->state(), points, camera_, px, size));
                // The second click of a double click: look at what it picked.
                if (double_clicked_) focus_selection(s);
            }
        }
        if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) && !ImGui::IsMouseDown(2)) dragging_ = false;
    }
}


void SceneView::display_tab(Session& s) {
    bool changed = false;
    section("points by status");
    for (std::size_t i = 0; i < std::size(kStatusNames); ++i)
        if (i != static_cast<std::size_t>(PointStatus::Removed))
            changed |= ImGui::Checkbox(kStatusNames[i], &frame_options_.point_status[i]);
    section("the hull");
    changed |= ImGui::Checkbox("faces", &frame_options_.faces);
    ImGui::SameLine(em(120));
    changed |= ImGui::Checkbox("edges", &frame_options_.edges);
    changed |= ImGui::SliderFloat("face opacity", &frame_options_.face_opacity, 0.0f, 1.0f, "%.2f");
    changed |= ImGui::Checkbox("the iteration (EP, visible faces, cone, merges, repairs)", &frame_options_.iteration);
    ImGui::Indent();
    ImGui::BeginDisabled(!frame_options_.iteration);
    changed |= ImGui::Checkbox("its horizon", &frame_options_.horizon);
    ImGui::EndDisabled();
    ImGui::Unindent();
    changed |= ImGui::Checkbox("conflict lists (a line from each outside point to its face)",
                               &frame_options_.conflict_lines);
    section("labels");
    changed |= ImGui::Checkbox("point ids", &frame_options_.point_labels);
    ImGui::SameLine(8 * ImGui::GetFontSize());
    changed |= ImGui::Checkbox("face ids", &frame_options_.face_labels);
    if (s.run && frame_options_.point_labels && s.run->replay->points().size() > 2000)
        ImGui::TextDisabled("(%zu labels: slow and crowded)", s.run->replay->points().size());
    if (ImGui::Checkbox("caption and legend", &show_overlay_)) s.view_dirty = true;
    if (changed) s.frame_dirty = true;
}

void SceneView::camera_tab(Session& s) {
    bool changed = false;
    if (ImGui::Button("fit (F)")) fit(s);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("orthographic", &camera_.orthographic);
    section("preset views");
    const std::pair<const char*, Preset> presets[] = {
        {"front", Preset::Front}, {"side", Preset::Side}, {"top", Preset::Top}, {"iso", Preset::Iso}};
    for (const auto& [name, preset] : presets) {
        if (ImGui::Button(name, ImVec2(em(64), 0))) apply_preset(camera_, preset), changed = true;
        ImGui::SameLine();
    }
    ImGui::NewLine();
    section("orbit");
    auto slider = [](const char* name, double& v, double lo, double hi, const char* format) {
        return ImGui::SliderScalar(name, ImGuiDataType_Double, &v, &lo, &hi, format);
    };
    changed |= slider("yaw", camera_.yaw, -180, 180, "%.1f");
    changed |= slider("pitch", camera_.pitch, -89, 89, "%.1f");
    changed |= slider("fov", camera_.fov, 5, 120, "%.0f");
    section("as JSON (also for `hullscope render --camera`)");
    if (ImGui::Button("copy")) {
        camera_text_ = camera_json(camera_, s.scenes ? s.scenes->bounds() : Sphere{});
        ImGui::SetClipboardText(camera_text_.c_str());
    }
    ImGui::SameLine();
    bool apply = false;
    if (ImGui::Button("paste")) {
        if (const char* clip = ImGui::GetClipboardText()) camera_text_ = clip;
        apply = true;
    }
    ImGui::SameLine();
    apply |= ImGui::Button("apply");
    if (apply) {
        Camera c = camera_;
        const Sphere* scene = s.scenes ? &s.scenes->bounds() : nullptr;
        if (std::string e = apply_camera_json(camera_text_, c, scene); e.empty()) camera_ = c, changed = true;
        else s.notify(e, true);
    }
    ImGui::InputTextMultiline("##json", &camera_text_, ImVec2(-1, em(90)));
    if (changed && s.scenes) clamp_view(camera_, s.scenes->bounds(), view_limits(s.scenes->bounds()));  // a wide fov
    if (changed) s.view_dirty = true;
}

bool SceneView::draw(Session& s, const ExtraMarks& marks, int framebuffer_h) {
    redraw_ = Redraw::None;
    changed_ = false;
    if (!s.run || !s.drawn_scenes()) return false;
    if (seen_serial_ != s.serial) frame_options_.source = s.run->request.name(), seen_serial_ = s.serial;
    // ImGui's coordinates are window points; the targets are in framebuffer pixels.
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const int w = static_cast<int>(viewport_.w * scale.x), h = static_cast<int>(viewport_.h * scale.y);
    if (w < 16 || h < 16) {
        still_calls_.clear();  // nothing left pending, so that the loop may sleep
        return false;
    }
    if (s.refit_view) {
        fit(s);
        if (!camera_option_applied_ && !camera_json_.empty()) {
            Camera c = camera_;
            if (std::string e = apply_camera_json(camera_json_, c, &s.scenes->bounds()); e.empty()) {
                camera_ = c;
            } else {
                s.notify(e, true);
                std::cerr << "hullscope view: " << e << '\n';
            }
        }
        camera_option_applied_ = true;
        s.refit_view = false;
    }
    if (s.frame_dirty) {
        face_count_ = s.drawn_replay()->state().face_count();
        full_stale_ = moving_stale_ = true;
        s.frame_dirty = false;
        s.view_dirty = true;
    }
    const bool moving = dragging_ || s.player.playing() || ms_between(s.last_motion, Clock::now()) < 250;
    // Light: a point dragged in edit mode, its hull built and drawn again at every move. The
    // picture is drawn at half size (a quarter of llvmpipe's fragments), without the caption
    // and legend, and shown stretched; the full picture follows on release.
    const bool light = moving && s.light_view;
    const int tw = light ? std::max(16, w / 2) : w, th = light ? std::max(16, h / 2) : h;
    if (moving && light != moving_frame_light_) moving_stale_ = true;
    // A frame's float positions are about the target it was built for: a view moved or zoomed
    // far from it needs the frame built again.
    if (!frame_space_serves(frame_.scene.space, camera_)) full_stale_ = true;
    if (!frame_space_serves(moving_frame_.scene.space, camera_)) moving_stale_ = true;
    if (s.view_dirty && moving) refine_pending_ = true;
    if (!moving && refine_pending_) s.view_dirty = true, refine_pending_ = false;
    if (moving ? moving_stale_ : full_stale_) {
        const Clock::time_point t0 = Clock::now();
        FrameOptions o = frame_options_;
        o.selected_point = s.selected_point;
        o.selected_face = s.selected_face;
        o.ramp_last_step = s.stand_in ? s.stand_in_ramp_steps : s.face_ramp_steps;
        if (s.stand_in) o.caption = false;  // its steps are not the run's: the legend only
        if (moving) o.point_budget = kMovingPointBudget;
        if (moving) o.pixel_scale = light ? 0.5f : 1.0f, moving_frame_light_ = light;
        o.extra.points.insert(o.extra.points.end(), marks.points.begin(), marks.points.end());
        o.extra.lines.insert(o.extra.lines.end(), marks.lines.begin(), marks.lines.end());
        o.extra.legend.insert(o.extra.legend.end(), marks.legend.begin(), marks.legend.end());
        (moving ? moving_frame_ : frame_) = build_frame(*s.drawn_scenes(), o);
        vertex_count_ = (moving ? moving_frame_ : frame_).vertex_count;
        (moving ? moving_stale_ : full_stale_) = false;
        frame_build_ms_ = ms_between(t0, Clock::now());
        scene_ms_.push_back(frame_build_ms_);
        s.view_dirty = true;
    }
    changed_ = s.view_dirty;  // the camera moved or the step changed: a compared run follows
    const bool first_shown = shown_target_ && still_targets_[0] && shown_target_ == &*still_targets_[0];
    const int back = first_shown ? 1 : 0;
    std::optional<OffscreenTarget>& target = light ? light_target_ : moving ? moving_target_ : still_targets_[back];
    Frame& frame = moving ? moving_frame_ : still_frames_[back];
    if (!target || target->width() != tw || target->height() != th) {
        if (shown_target_ == (target ? &*target : nullptr)) shown_target_ = nullptr, shown_frame_ = nullptr;
        target.reset();
        target.emplace(gl_, tw, th, moving ? 0 : still_samples_);
        s.view_dirty = true;
    }
    if (moving) still_calls_.clear();  // a motion abandons a still picture half drawn
    // In one go: the moving picture, the very first one (nothing to show meanwhile), and one
    // of a new size (the old picture would be shown at the old size until the new is whole).
    const bool resized = shown_target_ && (shown_target_->width() != tw || shown_target_->height() != th);
    if ((s.view_dirty || !shown_target_ || resized) && (moving || !shown_target_ || resized)) {
        if (!moving) frame = frame_;
        const Clock::time_point t0 = Clock::now();
        target->bind();
        renderer_.draw(frame.scene, camera_, tw, th);
        if (!light) draw_overlay(frame, w, h);
        target->resolve();
        shown_target_ = &*target;
        shown_frame_ = &frame;
        redraw_ = moving ? Redraw::Moving : Redraw::Still;
        if (moving) refine_pending_ = true;  // the full picture follows once the motion stops
        view_draw_ms_ = ms_between(t0, Clock::now());
        s.view_dirty = false;
        still_calls_.clear();
    } else if (s.view_dirty) {
        frame = frame_;  // a copy, a few MB at most: the parts take several frames
        still_calls_ = draw_calls(frame.scene, kStillPart);
        still_next_ = 0;
        s.view_dirty = false;
    }
    if (!still_calls_.empty()) draw_still_parts(frame, *target, w, h);
    if (s.light_ahead && !light && shown_frame_ && (!light_target_ || light_target_->width() != std::max(16, w / 2) ||
                                                    light_target_->height() != std::max(16, h / 2))) {
        // Once, before the first drag: the light target made, and a picture drawn into it and
        // shown stretched (llvmpipe compiles what that takes at its first use: 40 to 50 ms),
        // then covered by the picture shown.
        light_target_.reset();
        light_target_.emplace(gl_, std::max(16, w / 2), std::max(16, h / 2), 0);
        light_target_->bind();
        renderer_.draw(shown_frame_->scene, camera_, light_target_->width(), light_target_->height());
        light_target_->resolve();
        light_target_->present(0, static_cast<int>(viewport_.x * scale.x),
                               framebuffer_h - static_cast<int>(viewport_.y * scale.y) - h, w, h);
    }
    const int px = static_cast<int>(viewport_.x * scale.x), py = framebuffer_h - static_cast<int>(viewport_.y * scale.y) - h;
    if (shown_target_->width() == w && shown_target_->height() == h) shown_target_->present(0, px, py);
    else shown_target_->present(0, px, py, w, h);  // the light picture, stretched
    return moving;
}

void SceneView::draw_overlay(const Frame& frame, int w, int h) {
    if (show_overlay_) return overlay_.draw(frame.overlay, camera_, w, h);
    OverlayContent labels_only;
    labels_only.compact = true;
    labels_only.labels = frame.overlay.labels;
    labels_only.arrows = frame.overlay.arrows;
    overlay_.draw(labels_only, camera_, w, h);
}

// The next parts of the still picture, as many as the budget allows (at least one). Each is
// finished before the clock is read: llvmpipe would otherwise do the work at the next copy.
void SceneView::draw_still_parts(const Frame& frame, OffscreenTarget& target, int w, int h) {
    const Clock::time_point t0 = Clock::now();
    target.bind();
    do {
        renderer_.draw(frame.scene, camera_, w, h, std::span(&still_calls_[still_next_++], 1));
        gl_.Finish();
    } while (still_next_ < still_calls_.size() && ms_between(t0, Clock::now()) < kStillBudgetMs);
    if (still_next_ == still_calls_.size()) {
        draw_overlay(frame, w, h);
        target.resolve();
        shown_target_ = &target;
        shown_frame_ = &frame;
        still_calls_.clear();
    }
    redraw_ = Redraw::Still;
    view_draw_ms_ = ms_between(t0, Clock::now());
}

// The current step as `hullscope render` draws it at w x h: this camera, these toggles, the
// caption and legend.
Image SceneView::picture(Session& s, int w, int h, bool as_shown) {
    FrameOptions o = frame_options_;
    o.speaker_notes = o.speaker_notes && as_shown;
    o.selected_point = s.selected_point, o.selected_face = s.selected_face;
    o.ramp_last_step = s.stand_in ? s.stand_in_ramp_steps : s.face_ramp_steps;
    if (s.stand_in) o.caption = false;
    const Frame frame = build_frame(*s.drawn_scenes(), o);
    OffscreenTarget target(gl_, w, h);
    target.bind();
    renderer_.draw(frame.scene, camera_, w, h);
    overlay_.draw(frame.overlay, camera_, w, h);
    s.view_dirty = true;  // the window's framebuffer is bound again at the next draw
    return target.read();
}

}  // namespace hullscope::ui
