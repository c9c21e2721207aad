#include "compare_view.hpp"

#include <algorithm>

#include <imgui.h>

#include "run_export.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

void CompareView::stop(Session& s) {
    other_.reset();
    scenes_.reset();
    target_.reset();
    diff_.reset();
    s.diff = nullptr;
    s.frame_dirty = true;
}

void CompareView::poll(Session& s) {
    if (std::optional<LoadedRun> loaded = loader_.take()) {
        if (!loaded->error.empty()) {
            s.said_unopened(*loaded, " to compare");
        } else {
            other_ = std::move(loaded);
            other_name_ = other_->request.name();
            scenes_ = std::make_unique<ReplayScene>(*other_->replay);
            dirty_ = true;
            diffed_serial_ = 0;
        }
    }
    if (!s.run || !other_) return;
    if (diffed_serial_ != s.serial) compute_diff(s);
    // The other run stands at the step aligned with the first's.
    Replay& b = *other_->replay;
    const std::size_t a = s.run->replay->step();
    const std::size_t want =
        std::min(a < diff_->b_step_at.size() ? diff_->b_step_at[a] : b.step_count() - 1, b.step_count() - 1);
    if (b.step() != want) b.seek(want), dirty_ = true;
}

// The diff of the two runs, B's points matched to A's by position; said in the status bar.
void CompareView::compute_diff(Session& s) {
    DiffOptions options;
    options.align = true;
    options.b_to_a = map_points_by_position(s.run->replay->points(), other_->replay->points());
    options.same_program = s.run->program == other_->program;
    diff_ = diff_runs({s.run->replay->points(), &s.run->replay->log()}, {other_->replay->points(), &other_->replay->log()},
                      options);
    diffed_serial_ = s.serial;
    s.diff = &*diff_;
    if (const auto& d = diff_->divergence)
        s.notify("compared with " + other_name_ + ": the runs part at step " + std::to_string(d->step_a) + " (" +
                     d->what + "): " + d->detail,
                 false);
    else
        s.notify("compared with " + other_name_ + ": the runs agree, " + std::to_string(diff_->compared) +
                     " events alike",
                 false);
    s.frame_dirty = true;
    dirty_ = true;
}

ExtraMarks CompareView::divergence_marks(const Session& s, bool b) const {
    ExtraMarks marks;
    if (!diff_ || !diff_->divergence || !s.run || !other_) return marks;
    const Divergence& d = *diff_->divergence;
    const Replay& r = b ? *other_->replay : *s.run->replay;
    if (r.step() != (b ? d.step_b : d.step_a)) return marks;
    const Rgba colour{255, 64, 220, 255};  // magenta: no status, face or decision has it
    const std::span<const Vec3> points = r.points();
    for (int p : b ? d.points_b : d.points_a)
        if (p >= 0 && static_cast<std::size_t>(p) < points.size())
            marks.points.push_back({points[static_cast<std::size_t>(p)], "differs", colour});
    for (int f : b ? d.faces_b : d.faces_a) {
        const std::optional<ReplayFace> face = face_at_step(r, f);
        const std::span<const int> polygon = face ? face->polygon : std::span<const int>();
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const auto u = static_cast<std::size_t>(polygon[i]), v = static_cast<std::size_t>(polygon[(i + 1) % polygon.size()]);
            if (u < points.size() && v < points.size()) marks.lines.push_back({points[u], points[v], colour});
        }
    }
    if (!marks.empty())
        marks.legend.push_back({LegendEntry::Mark::Line, colour, std::string("differs from ") + (b ? "the left" : "the right")});
    return marks;
}

void CompareView::draw(const Session& s, SceneView& left, bool moving, int h, int framebuffer_h) {
    if (!other_ || !scenes_) return;
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const int w = static_cast<int>(viewport_.w * scale.x);
    if (w < 16 || h < 16) return;
    if (!target_ || target_->width() != w || target_->height() != h) target_.emplace(left.gl(), w, h, 0), dirty_ = true;
    if (left.changed()) dirty_ = true;  // the camera moved or the step changed: B follows
    if (dirty_) {
        left.draw_other(*scenes_, other_name_, divergence_marks(s, true), moving, *target_, w, h);
        dirty_ = moving;  // drawn in full once the motion stops
    }
    target_->present(0, static_cast<int>(viewport_.x * scale.x), framebuffer_h - static_cast<int>(viewport_.y * scale.y) - h);
}

void CompareView::section(Session& s) {
    hullscope::ui::section("compared with");
    if (loader_.busy()) ImGui::TextDisabled("opening the run to compare with...");
    if (!other_ || !diff_) {
        ImGui::TextDisabled("no run: File > Compare with a run..., or view --compare FILE");
        return;
    }
    const RunDiff& d = *diff_;
    text_wrappedf("%s (right): %zu points, %zu events", other_name_.c_str(), other_->replay->points().size(),
                       d.events_b);
    if (d.divergence) {
        text_wrappedf("the runs part at step %zu (step %zu on the right), after %zu events alike: %s: %s",
                           d.divergence->step_a, d.divergence->step_b, d.compared, d.divergence->what.c_str(),
                           d.divergence->detail.c_str());
        if (ImGui::Button("go to where they part")) s.pause(), s.seek(d.divergence->step_a);
        ImGui::SameLine();
    } else {
        text_wrappedf("the runs agree: %zu events alike", d.compared);
    }
    if (ImGui::Button("stop comparing")) stop(s);
    const std::string hulls = d.same_hull() ? "the final hulls have the same " + std::to_string(d.vertices_a) + " vertices"
                                            : "the final hulls differ: " + std::to_string(d.only_in_a.size()) +
                                                  " vertices of this run only, " + std::to_string(d.only_in_b.size()) +
                                                  " of the other's only";
    text_wrapped(hulls);
}

}  // namespace hullscope::ui
