// Edit mode (E, or Edit > Edit mode): the run's points held in a HullEditor (hull_editor.hpp),
// every edit a new stretch of steps at the end of the timeline. In the view: a click adds a
// point (just outside the face under the cursor, else on the plane through the view's target
// facing the camera), a drag of a point moves it (the hull drawn live while it moves, one move
// edit on release), Delete removes the selected point, Ctrl+Z and Ctrl+Y step back over an edit
// and on again. The plane tool cuts the hull by a plane dragged across the view; a Voronoi
// fracture makes N pieces; the pieces are drawn apart, and one chosen in the list (or clicked
// in the view) is ringed, its counts in the inspector.
// The tool window stands in the view's top right corner while the mode is on.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"
#include "hull_editor.hpp"
#include "session.hpp"

namespace hullscope::ui {

class EditPanel {
public:
    EditPanel();
    ~EditPanel();
    bool active() const { return editor_ != nullptr; }
    void toggle(Session& s);
    // The Edit menu's items.
    void menu(Session& s);
    // The tool window, over the view's top right corner (x, y, w of the view, window pixels).
    void window(Session& s, float view_x, float view_y, float view_w);
    // A file chosen to merge; a run replaced by another ends the mode.
    void poll(Session& s);
    // Keys in edit mode (Delete, Ctrl+Z, Ctrl+Y); true when taken.
    bool key(Session& s, int key, int mods);

    // The mouse over the view. drag(): a press on a point (or, with the plane tool, anywhere)
    // starts a drag the panel keeps until release; true while it does (the view neither
    // orbits nor picks). click(): a click that was not a drag; true when it was an edit's.
    bool drag(Session& s, const Camera& camera, glm::vec2 px, glm::vec2 size, bool pressed, bool released,
              std::span<const char> pickable);
    bool click(Session& s, const Camera& camera, glm::vec2 px, glm::vec2 size);
    bool dragging_point() const { return drag_id_ >= 0; }
    // True once after a frame in which the dragged point moved (its hull built and drawn
    // again); the time each such build took (the hull, its replay and scene), for --stats.
    bool take_moved() { return std::exchange(moved_frame_, false); }
    const std::vector<double>& preview_ms() const { return preview_ms_; }
    const std::vector<double>& commit_ms() const { return commit_ms_; }  // an edit and its replay, each
    // What the view draws over the step: the plane being dragged, the chosen piece's centre.
    const ExtraMarks& marks() const { return marks_; }

private:
    void commit(Session& s, std::size_t events_before, int select);
    void show_pieces(Session& s);
    void start(Session& s);
    void stop(Session& s);

    std::unique_ptr<HullEditor> editor_;
    std::size_t serial_ = 0;  // the session's serial of the run as this panel last installed it
    int tool_ = 0;            // 0 points, 1 plane
    // A point dragged: its id, where it was, the plane it moves in (through it, facing the eye).
    int drag_id_ = -1;
    Vec3 drag_from_{}, drag_normal_{}, drag_at_{};
    glm::vec2 press_px_{0};
    bool moved_ = false, moved_frame_ = false;
    std::vector<double> preview_ms_, commit_ms_;
    Clock::time_point edit_began_{};
    // The plane tool's drag, from press to cursor, at the target's depth.
    std::optional<glm::vec2> plane_from_;
    Vec3 plane_normal_{0, 0, 1};
    double plane_d_ = 0;
    bool plane_set_ = false;
    // Pieces of the last split or fracture.
    std::vector<HullPiece> pieces_;
    std::vector<int> face_piece_;
    int chosen_ = -1;
    float spread_ = 0.6f;
    int fracture_n_ = 8, fracture_seed_ = 1;
    ExtraMarks marks_;
};

}  // namespace hullscope::ui
