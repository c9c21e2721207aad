// The Inspect tab: the current event's decision in numbers, and the point or face selected
// (by a click in the view, an id, or a list) with its whole history, its plane and distances;
// buttons that save its points.
#pragma once

#include <cstddef>
#include <optional>

#include "inspect.hpp"
#include "session.hpp"

namespace hullscope::ui {

class InspectorPanel {
public:
    void draw(Session& s);

private:
    int pick_point_input_ = 0, pick_face_input_ = 0;
    bool full_precision_ = false;  // numbers at 17 significant digits
    double near_tolerances_ = 1;   // "the points within k tolerances of its plane"
    // The reports shown, made for this step, selection and run; a point's or a face's history
    // is the whole run's, so only its state now is brought up to a new step.
    std::optional<PointReport> point_report_;
    std::optional<FaceReport> face_report_;
    std::size_t report_step_ = static_cast<std::size_t>(-1), report_serial_ = 0;
    int report_point_ = -1, report_face_ = -1;
};

// The Breakpoints tab: the types, points, faces and iterations play stops at, and the
// validator's first broken invariant.
class BreakpointsPanel {
public:
    void draw(Session& s);

private:
    int add_point_ = 0, add_face_ = 0, add_iteration_ = 1;
};

}  // namespace hullscope::ui
