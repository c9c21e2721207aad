// The Query tab: while it is open a click in the view asks about the point or the ray under
// the cursor (Shift+drag: a ray dragged out), and the answer is drawn; recomputed when the
// step or the question changes. The model is query_tool.hpp.
#pragma once

#include <cstddef>
#include <optional>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"
#include "query_tool.hpp"
#include "session.hpp"

namespace hullscope::ui {

class QueryPanel {
public:
    // The tab in the side panel's tab bar, drawn when selected.
    void tab(const Session& s);
    // The answer for the question and the step now, and the marks the view draws while the
    // tab is open (cleared when it closes).
    void refresh(Session& s, ExtraMarks& marks);
    bool open() const { return open_; }
    void close() {
        if (open_) open_ = false, changed_ = true;
    }
    // A click in the view: the question becomes the point (or ray) under it.
    void click(const Camera& camera, glm::vec2 px, glm::vec2 size);
    // Shift+drag in ray mode draws the ray out from the press to the cursor; true while it
    // does, the view's own dragging left alone.
    bool drag(const Camera& camera, glm::vec2 px, glm::vec2 size, bool pressed_over_view);

private:
    void draw(const Session& s);
    bool open_ = false;
    QueryInput input_;
    QueryAnswer answer_;
    std::size_t step_ = static_cast<std::size_t>(-1);
    std::size_t serial_ = static_cast<std::size_t>(-1);
    bool changed_ = true;
    std::optional<glm::vec2> ray_drag_from_;  // where the Shift+drag began
};

}  // namespace hullscope::ui
