#include "edit_panel.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "hullscope/point_io.hpp"
#include "hullscope/text.hpp"

#include "glfw_loader.h"
#include "view_control.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

namespace {

constexpr Rgba kPlane{255, 210, 60, 255};
constexpr Rgba kPiece{90, 220, 255, 255};

Vec3 vec(glm::dvec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

EditPanel::EditPanel() = default;
EditPanel::~EditPanel() = default;

void EditPanel::start(Session& s) {
    if (!s.run || !s.run->replay) return;
    const Replay& r = *s.run->replay;
    if (r.state().dimension() != 3 || s.run->options.input_dimension == 2) {
        s.notify("edit mode edits 3-D hulls; this run is " + std::to_string(r.state().dimension()) + "-D", true);
        return;
    }
    // The run's own input (a trace's too) as the editor's points; its tolerance kept.
    HullOptions options = s.run->options;
    if (options.tolerance <= 0) options.tolerance = r.state().tolerance();
    const std::span<const Vec3> all = r.points();
    std::vector<Vec3> input(all.begin(), all.end());
    editor_ = std::make_unique<HullEditor>(input, options);
    std::unique_ptr<Replay> replay = editor_->replay();
    const std::size_t last = replay->step_count() - 1;
    s.install_edited(std::move(replay), last);
    s.face_ramp_steps = last;  // faces the edits make take the ramp's newest colour
    s.light_ahead = true;
    serial_ = s.serial;
    s.select(-1, -1);
    s.notify("edit mode: click to add a point, drag one to move it, Delete removes the selected one", false);
}

void EditPanel::stop(Session& s) {
    editor_.reset();
    s.face_ramp_steps = 0;
    s.light_ahead = false;
    pieces_.clear();
    chosen_ = -1;
    drag_id_ = -1;
    s.light_view = false;
    plane_from_.reset();
    marks_ = {};
    s.show_instead(nullptr);
    s.stand_in_lines.clear();
    s.frame_dirty = true;
}

void EditPanel::toggle(Session& s) {
    if (active()) stop(s);
    else start(s);
}

void EditPanel::menu(Session& s) {
    if (!ImGui::BeginMenu("Edit")) return;
    if (ImGui::MenuItem("Edit mode", "E", active(), s.run.has_value())) toggle(s);
    if (ImGui::MenuItem("Merge a point file...", nullptr, false, active())) s.ask_merge();
    if (ImGui::MenuItem("Save the edited points...", nullptr, false, active()))
        s.ask_save(Saving::Points, editor_->ids(), "the edited points");
    ImGui::EndMenu();
}

void EditPanel::poll(Session& s) {
    if (!active()) {
        s.merge_asked.reset();
        return;
    }
    if (!s.run || s.serial != serial_) {  // another run opened: its points are not these
        stop(s);
        return;
    }
    if (std::optional<std::string> path = std::exchange(s.merge_asked, std::nullopt)) {
        std::vector<Vec3> points;
        try {
            points = read_points(*path).points;
        } catch (const std::exception& e) {
            s.notify("could not merge " + *path + ": " + e.what(), true);
            return;
        }
        if (points.empty()) {
            s.notify("nothing to merge: " + *path + " has no points", true);
            return;
        }
        edit_began_ = Clock::now();
        const std::size_t before = editor_->event_count();
        editor_->merge(points);
        commit(s, before, -1);
        s.notify("merged " + std::to_string(points.size()) + " points of " + *path, false);
    }
}

// The edit made: the timeline made again with its steps, standing at the end.
void EditPanel::commit(Session& s, std::size_t events_before, int select) {
    const Clock::time_point began = edit_began_;
    pieces_.clear();
    chosen_ = -1;
    s.stand_in_lines.clear();
    s.show_instead(nullptr);
    if (editor_->event_count() == events_before) return;
    std::unique_ptr<Replay> replay = editor_->replay();
    const std::size_t last = replay->step_count() - 1;
    s.install_edited(std::move(replay), last);
    serial_ = s.serial;
    s.select(select, -1);
    s.last_motion = Clock::now();
    commit_ms_.push_back(ms_between(began, s.last_motion));
}

bool EditPanel::key(Session& s, int key, int mods) {
    if (!active() || !s.run) return false;
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    Replay& replay = *s.run->replay;
    if (!ctrl && (key == GLFW_KEY_DELETE || key == GLFW_KEY_BACKSPACE)) {
        const int id = s.selected_point;
        if (id < 0 || !editor_->hull().contains(id)) {
            s.notify(id < 0 ? "select a point to remove (click it)" : "point " + std::to_string(id) + " is removed already",
                     true);
            return true;
        }
        edit_began_ = Clock::now();
        const std::size_t before = editor_->event_count();
        editor_->remove(id);
        commit(s, before, -1);
        return true;
    }
    if (ctrl && (key == GLFW_KEY_Z || key == GLFW_KEY_Y)) {
        const bool back = key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT) == 0;
        const std::optional<std::size_t> to =
            back ? step_before_edit(replay, replay.step()) : step_after_edit(replay, replay.step());
        if (!to) return true;
        s.pause();
        s.seek(*to);
        // A point the step has not got (added later, or removed) is no longer selected.
        if (s.selected_point >= 0 && replay.state().point_status(s.selected_point) == PointStatus::Removed)
            s.select(-1, -1);
        s.last_motion = Clock::now();
        return true;
    }
    return false;
}

bool EditPanel::drag(Session& s, const Camera& camera, glm::vec2 px, glm::vec2 size, bool pressed, bool released,
                     std::span<const char> pickable) {
    if (!active() || !s.run) return false;
    if (pressed && tool_ == 1) {
        plane_from_ = px;
        return true;
    }
    if (pressed && tool_ == 0 && !s.stand_in) {
        const std::span<const Vec3> points = s.run->replay->points();
        const int p = pick_point(points, camera, px, size, 8.0f, pickable);
        if (p >= 0 && editor_->hull().contains(p)) {
            drag_id_ = p;
            drag_from_ = drag_at_ = points[static_cast<std::size_t>(p)];
            drag_normal_ = vec(camera.axes().out);
            press_px_ = px;
            moved_ = false;
            return true;
        }
        return false;
    }
    if (plane_from_) {
        const glm::dvec3 a = at_target_depth(camera, *plane_from_, size), b = at_target_depth(camera, px, size);
        const glm::dvec3 n = glm::cross(b - a, camera.axes().out);
        if (glm::length(n) > 0) {
            const glm::dvec3 u = glm::normalize(n);
            plane_normal_ = vec(u);
            plane_d_ = glm::dot(u, a);
            plane_set_ = true;
            // The plane seen edge on: its trace across the view, past both ends.
            marks_ = {};
            const glm::dvec3 along = b - a;
            marks_.lines.push_back({vec(a - along * 2.0), vec(b + along * 2.0), kPlane});
            marks_.legend.push_back({LegendEntry::Mark::Line, kPlane, "the cutting plane"});
            s.frame_dirty = true;
        }
        if (released) {
            plane_from_.reset();
            if (plane_set_) {
                pieces_ = editor_->split(plane_normal_, plane_d_);
                const bool both = !pieces_[0].points.empty() && !pieces_[1].points.empty();
                if (!both) s.notify("the plane misses the hull: drag it across", true);
                show_pieces(s);
            }
            plane_set_ = false;
        }
        return true;
    }
    if (drag_id_ < 0) return false;
    const Ray r = pick_ray(camera, px, size);
    Vec3 at;
    if (glm::distance(px, press_px_) >= 3 &&
        ray_plane(vec(r.origin()), vec(r.direction), drag_from_, drag_normal_, &at) && !(at == drag_at_)) {
        drag_at_ = at;
        moved_ = moved_frame_ = true;
        // Drawn live: the hull with the point there, built plainly (no narration, nothing kept).
        const Clock::time_point t0 = Clock::now();
        s.show_instead(editor_->moved_preview(drag_id_, at));
        s.stand_in_ramp_steps = 1;  // the hull being made: the newest colour, as an edit's new faces
        s.light_view = true;
        preview_ms_.push_back(ms_between(t0, Clock::now()));
        s.selected_point = drag_id_;
    }
    if (released) {
        const int id = std::exchange(drag_id_, -1);
        s.light_view = false;
        if (moved_) {
            edit_began_ = Clock::now();
            const std::size_t before = editor_->event_count();
            const int moved_to = editor_->move(id, drag_at_);
            commit(s, before, moved_to);
        } else {
            s.select(id, -1);  // a click on a point: selected (Delete removes it)
        }
    }
    return true;
}

bool EditPanel::click(Session& s, const Camera& camera, glm::vec2 px, glm::vec2 size) {
    if (!active() || !s.run) return false;
    if (s.stand_in) {  // the pieces drawn apart: a click on one chooses it
        if (pieces_.empty()) return true;
        const int f = pick_face(s.stand_in->state(), s.stand_in->points(), camera, px, size);
        if (f >= 0 && static_cast<std::size_t>(f) < face_piece_.size()) {
            chosen_ = face_piece_[static_cast<std::size_t>(f)];
            show_pieces(s);
        }
        return true;
    }
    if (tool_ != 0) return false;
    const Replay& replay = *s.run->replay;
    const Ray r = pick_ray(camera, px, size);
    const Vec3 o = vec(r.origin()), u = vec(r.direction);
    Vec3 p = vec(at_target_depth(camera, px, size));
    const int f = pick_face(replay.state(), replay.points(), camera, px, size);
    if (f >= 0 && s.scenes) {
        // Just outside the face, on the ray (so under the cursor): a twentieth of the points'
        // radius above its plane.
        const ReplayFace face = replay.state().face_by_id(f);
        Vec3 hit;
        if (face.id >= 0 && ray_plane(o, u, replay.points()[static_cast<std::size_t>(face.polygon[0])],
                                      face.plane.normal, &hit)) {
            const double along = std::fabs(dot(u, face.plane.normal));
            const double lift = 0.05 * s.scenes->bounds().radius;
            p = hit - u * std::min(lift / std::max(along, 0.1), 4 * lift);
        }
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return true;
    edit_began_ = Clock::now();
    const std::size_t before = editor_->event_count();
    const int id = editor_->add(p);
    commit(s, before, id);
    return true;
}

void EditPanel::show_pieces(Session& s) {
    marks_ = {};
    s.stand_in_lines.clear();
    if (pieces_.empty()) {
        s.show_instead(nullptr);
        return;
    }
    s.select(-1, -1);  // the pieces' ids are not the run's
    s.show_instead(pieces_replay(pieces_, spread_, editor_->hull().tolerance(), &face_piece_));
    if (chosen_ >= 0 && static_cast<std::size_t>(chosen_) < pieces_.size()) {
        const HullPiece& p = pieces_[static_cast<std::size_t>(chosen_)];
        s.stand_in_lines = {"piece " + std::to_string(chosen_) + " of " + std::to_string(pieces_.size()),
                            std::to_string(p.points.size()) + " points, " + std::to_string(p.vertices) + " hull vertices, " +
                                std::to_string(p.faces) + " faces",
                            "volume " + number_text(p.volume, 4) + ", area " + number_text(p.area, 4),
                            std::string("hull: ") + hull_status_name(p.status)};
        // Its centre ringed, where it is drawn (moved away from the middle).
        std::vector<Vec3> centres;
        for (const HullPiece& q : pieces_)
            if (!q.points.empty()) centres.push_back(q.centre);
        Vec3 middle{0, 0, 0};
        for (const Vec3& c : centres) middle = middle + c * (1.0 / static_cast<double>(centres.size()));
        marks_.points.push_back({p.centre + (p.centre - middle) * spread_, "piece " + std::to_string(chosen_), kPiece});
        marks_.legend.push_back({LegendEntry::Mark::Ring, kPiece, "the piece chosen"});
        s.open_inspector = true;
    }
    s.frame_dirty = true;
}

void EditPanel::window(Session& s, float view_x, float view_y, float view_w) {
    if (!active()) return;
    const float w = em(300);
    ImGui::SetNextWindowPos(ImVec2(view_x + view_w - w - em(8), view_y + em(8)));
    ImGui::SetNextWindowSize(ImVec2(w, 0));
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (!ImGui::Begin("Edit mode", nullptr,
                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    const EditableHull& h = editor_->hull();
    ImGui::Text("%d points, %zu vertices, %zu faces", h.point_count(), h.vertex_count(), h.face_count());
    ImGui::TextDisabled("%d edits (the last: %s)", editor_->edits(), edit_work_name(h.last_work()));
    ImGui::RadioButton("points", &tool_, 0);
    ImGui::SameLine();
    ImGui::RadioButton("plane", &tool_, 1);
    hint(tool_ == 0 ? "click: add a point; drag a point: move it; Delete: remove the selected one; "
                      "Ctrl+Z / Ctrl+Y: step back over an edit / on again"
                    : "drag across the hull: the plane through the line dragged, seen edge on, cuts it in two");
    if (ImGui::Button("merge a file...")) s.ask_merge();
    ImGui::SameLine();
    if (ImGui::Button("save the points...")) s.ask_save(Saving::Points, editor_->ids(), "the edited points");
    ImGui::SetNextItemWidth(em(80));
    ImGui::InputInt("pieces", &fracture_n_);
    fracture_n_ = std::clamp(fracture_n_, 1, 200);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(em(60));
    ImGui::InputInt("seed", &fracture_seed_, 0);
    fracture_seed_ = std::max(0, fracture_seed_);
    if (ImGui::Button("Voronoi fracture")) {
        pieces_ = editor_->fracture(fracture_n_, static_cast<std::uint64_t>(fracture_seed_));
        chosen_ = -1;
        show_pieces(s);
    }
    if (!pieces_.empty()) {
        ImGui::SameLine();
        if (ImGui::Button("back to the hull")) {
            pieces_.clear();
            chosen_ = -1;
            show_pieces(s);
        }
    }
    if (!pieces_.empty()) {
        if (ImGui::SliderFloat("apart", &spread_, 0.0f, 2.0f, "%.2f")) show_pieces(s);
        if (ImGui::BeginListBox("##pieces", ImVec2(-1, em(110)))) {
            for (std::size_t i = 0; i < pieces_.size(); ++i) {
                const HullPiece& p = pieces_[i];
                const std::string label = "piece " + std::to_string(i) + ": " + std::to_string(p.vertices) + " vertices, " +
                                          std::to_string(p.faces) + " faces";
                if (ImGui::Selectable(label.c_str(), chosen_ == static_cast<int>(i))) {
                    chosen_ = static_cast<int>(i);
                    show_pieces(s);
                }
            }
            ImGui::EndListBox();
        }
    }
    ImGui::End();
}

}  // namespace hullscope::ui
