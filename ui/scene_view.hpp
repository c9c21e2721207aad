// The 3-D (or 2-D) view in the middle of the window and its camera: the step drawn through
// the renderer into offscreen targets (light while it moves, in full and over several frames
// once it stops), orbit, pan, zoom and picking, and the Display and Camera tabs that set what
// is drawn and from where. It draws the session's state and computes nothing of the run.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "hullscope/camera.hpp"
#include "hullscope/gl_api.hpp"
#include "hullscope/image.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/renderer.hpp"
#include "hullscope/replay_scene.hpp"

#include "edit_panel.hpp"
#include "query_panel.hpp"
#include "session.hpp"

namespace hullscope::ui {

struct Viewport {
    float x = 0, y = 0, w = 1, h = 1;  // window pixels, y down
    bool contains(ImVec2 p) const { return p.x >= x && p.y >= y && p.x < x + w && p.y < y + h; }
};

class SceneView {
public:
    // `samples`: of the still picture, -1 for 4 (0 on a software rasteriser); `camera_json`
    // is applied over the first framing of the points.
    SceneView(const GlApi& gl, int samples, std::string camera_json);

    void set_viewport(Viewport v) { viewport_ = v; }
    const Viewport& viewport() const { return viewport_; }
    // Draws the step into its target and shows it in the window's framebuffer, of height
    // `framebuffer_h`; `marks` are drawn over it (a comparison's divergence). True while the
    // view moves (a drag, play, a step key a moment ago).
    bool draw(Session& s, const ExtraMarks& marks, int framebuffer_h);
    bool redrawn() const { return redraw_ != Redraw::None; }  // the last draw() drew something
    bool redrawn_moving() const { return redraw_ == Redraw::Moving; }
    bool changed() const { return changed_; }  // the scene or the camera changed in the last draw()
    // Mouse input over the view: orbit, pan, zoom, picking, the query tool's clicks, edit
    // mode's clicks and drags.
    void input(Session& s, QueryPanel& query, EditPanel& edit);
    void fit(Session& s);
    // Moves the view's target to the selected point or face (F, a double click), in double
    // precision, so that the wheel closes in on it; false when nothing is selected or the
    // target is there already (F then fits the view instead).
    bool focus_selection(Session& s);
    void display_tab(Session& s);
    void camera_tab(Session& s);
    void toggle_orthographic(const Session& s);
    // The view's background over the scene's own (none: the renderer's dark grey).
    void set_background(std::optional<Rgba> background) { background_ = background, full_stale_ = moving_stale_ = true; }
    bool busy() const { return refine_pending_ || !still_calls_.empty(); }

    // The current step as `hullscope render` draws it at w x h: this camera, these toggles, the
    // caption and legend; its text as render's, unless `as_shown` (at the view's text size, with
    // the speaker's notes when they are shown).
    Image picture(Session& s, int w, int h, bool as_shown);
    // The caption's text size (presentation mode's); export_text(false) puts render's size in
    // force for pictures until export_text(true) (each a rebuild of the caption's fonts).
    void set_text_scale(float scale) { text_scale_ = scale, overlay_.set_scale(scale); }
    void export_text(bool as_shown) { overlay_.set_scale(as_shown ? text_scale_ : 1.0f); }
    // A frame of another run with this view's camera and toggles into `target` (the
    // comparison's right-hand view).
    void draw_other(const ReplayScene& scenes, const std::string& name, const ExtraMarks& marks, bool moving,
                    OffscreenTarget& target, int w, int h);

    const Camera& camera() const { return camera_; }
    FrameOptions& frame_options() { return frame_options_; }
    bool& show_overlay() { return show_overlay_; }
    const GlApi& gl() const { return gl_; }
    Overlay& overlay() { return overlay_; }
    int still_samples() const { return still_samples_; }
    // For the status bar and --stats.
    double frame_build_ms() const { return frame_build_ms_; }
    double view_draw_ms() const { return view_draw_ms_; }
    std::size_t face_count() const { return face_count_; }
    std::size_t vertex_count() const { return vertex_count_; }
    const std::vector<double>& scene_build_ms() const { return scene_ms_; }

private:
    Frame build_frame(const ReplayScene& scenes, const FrameOptions& o) const;
    void draw_still_parts(const Frame& frame, OffscreenTarget& target, int w, int h);
    void draw_overlay(const Frame& frame, int w, int h);

    const GlApi& gl_;
    Renderer renderer_;
    Overlay overlay_;
    std::string camera_json_;
    bool camera_option_applied_ = false;
    Camera camera_;
    Viewport viewport_;
    bool dragging_ = false;
    bool double_clicked_ = false;  // the press of the left button now down was a double click's second

    // Frame and view caches: the scene is rebuilt when the step or the toggles change, the view
    // drawn again when the scene, the camera or the viewport changes.
    FrameOptions frame_options_;
    bool show_overlay_ = true;
    std::optional<Rgba> background_;
    std::string camera_text_;  // the Camera tab's JSON
    float text_scale_ = 1;
    std::size_t seen_serial_ = 0;
    // Two frames of the step: in full, and lighter (fewer points drawn) for a moving view. Each
    // is built when first needed after the step or the toggles change.
    Frame frame_, moving_frame_;
    bool full_stale_ = true, moving_stale_ = true, changed_ = false;
    // The targets: single-sampled while the view moves (a drag, play, a held key) and thinned
    // to a point budget; the still picture is drawn again in full once the motion stops,
    // multisampled (still_samples_) unless the rasteriser is software. llvmpipe pays 2.5 to 3
    // times as much for 4x multisampling, and the shaders already smooth the edges of points
    // and lines, so the picture changes little (face outlines, point rims).
    // The still picture has two targets: it is drawn into the one not on screen, and a heavy
    // picture is drawn over several frames (still_calls_, from still_next_ on), each within
    // kStillBudgetMs, and shown once it is whole. One go would take a frame of about 50 ms on
    // a 10^5-point run under llvmpipe; the panels and the copy take about 15 of the 33.
    // still_frames_[i] is the frame drawn into still_targets_[i]: frame_ may be rebuilt (a
    // toggle, a selection) while the old picture stays on screen, and picking must use the
    // frame of the picture shown.
    std::optional<OffscreenTarget> still_targets_[2], moving_target_, light_target_;
    bool moving_frame_light_ = false;  // moving_frame_ was built for the light target
    Frame still_frames_[2];
    std::vector<DrawCall> still_calls_;
    std::size_t still_next_ = 0;
    static constexpr double kStillBudgetMs = 8;
    static constexpr std::size_t kStillPart = 4096;  // primitives a call: about 1-2 ms each
    int still_samples_ = 4;
    OffscreenTarget* shown_target_ = nullptr;
    const Frame* shown_frame_ = nullptr;  // the frame drawn into shown_target_
    bool refine_pending_ = false;

    double frame_build_ms_ = 0, view_draw_ms_ = 0;
    std::size_t face_count_ = 0, vertex_count_ = 0;
    std::vector<double> scene_ms_;
    enum class Redraw { None, Moving, Still } redraw_ = Redraw::None;  // what the last draw() did
};

}  // namespace hullscope::ui
