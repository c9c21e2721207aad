// The 3-D view's mouse work, apart from the window: orbiting, panning and zooming the camera,
// preset views, and picking the point or face under the cursor. Pure math on a Camera.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"
#include "hullscope/replay.hpp"

namespace hullscope::ui {

// A drag of (dx, dy) pixels: yaw and pitch turn by 0.3 degrees a pixel (pitch kept in
// [-89, 89] so the view never flips).
void orbit(Camera& camera, glm::vec2 drag_px);
// Moves the target with the picture under the cursor, in a viewport `height_px` tall.
void pan(Camera& camera, glm::vec2 drag_px, float height_px);
// Wheel clicks: each one 12% nearer (positive) or farther; orthographic views scale alike.
void zoom(Camera& camera, float clicks);

enum class Preset { Front, Side, Top, Iso };
void apply_preset(Camera& camera, Preset preset);  // keeps target and distance

// Window pixel (x right, y down, relative to the viewport's top left) to a ray.
struct Ray {
    glm::vec3 origin, direction;  // direction unit
};
Ray pick_ray(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport);

// The point nearest the cursor on screen within `radius_px`, the nearest to the eye on a tie;
// -1 when none.
// `pickable`, when not empty, says which points may be picked (those drawn).
int pick_point(std::span<const glm::vec3> positions, const Camera& camera, glm::vec2 pixel, glm::vec2 viewport,
               float radius_px = 8.0f, std::span<const char> pickable = {});
// The live face whose polygon the ray meets first (of a 2-D run: the edge nearest the cursor
// within radius_px); -1 when none.
int pick_face(const Replay::State& state, std::span<const glm::vec3> positions, const Camera& camera,
              glm::vec2 pixel, glm::vec2 viewport, float radius_px = 8.0f);

}  // namespace hullscope::ui
