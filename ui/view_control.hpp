// The 3-D view's mouse work, apart from the window: orbiting, panning, zooming and focusing the
// camera, preset views, and picking the point or face under the cursor. Pure math on a Camera,
// in double precision and the input's coordinates.
#pragma once

#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"
#include "hullscope/replay.hpp"

namespace hullscope::ui {

// A drag of (dx, dy) pixels: yaw and pitch turn by 0.3 degrees a pixel (pitch kept in
// [-89, 89] so the view never flips).
void orbit(Camera& camera, glm::vec2 drag_px);
// Moves the target with the picture under the cursor, in a viewport `height_px` tall, no
// farther than view_limits(scene) allow.
void pan(Camera& camera, glm::vec2 drag_px, float height_px, const Sphere& scene);
// Wheel clicks with the cursor at `cursor_px` of the viewport: each one 12% nearer (positive)
// or farther, orthographic views alike, the point under the cursor at the target's depth
// staying under it; zoom stops at view_limits(scene).
void zoom(Camera& camera, float clicks, glm::vec2 cursor_px, glm::vec2 viewport, const Sphere& scene);
// Moves the target to `point`, keeping the view's direction and size, so that zooming closes
// in on it.
void focus(Camera& camera, glm::dvec3 point, const Sphere& scene);
// Where focus goes for a selection: the point, or the centroid of a live face's corners.
std::optional<glm::dvec3> selection_position(const Replay::State& state, std::span<const Vec3> points, int point,
                                             int face);

enum class Preset { Front, Side, Top, Iso };
void apply_preset(Camera& camera, Preset preset);  // keeps target and distance

// Window pixel (x right, y down, relative to the viewport's top left) to a ray. Its origin is
// held as the camera's target and the way from there, so that zoomed to a few ulps of the
// coordinates it still lies where the eye is.
struct Ray {
    glm::dvec3 base, from_base, direction;  // direction unit
    glm::dvec3 origin() const { return base + from_base; }
};
Ray pick_ray(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport);
// The point under the cursor at the depth of the camera's target: of the ray through the
// pixel, the point nearest the target (r.base), taken from the target's side (on the plane
// through the target facing the camera, for a perspective view near enough).
glm::dvec3 at_target_depth(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport);

// The point nearest the cursor on screen within `radius_px`, the nearest to the eye on a tie;
// -1 when none.
// `pickable`, when not empty, says which points may be picked (those drawn).
int pick_point(std::span<const Vec3> points, const Camera& camera, glm::vec2 pixel, glm::vec2 viewport,
               float radius_px = 8.0f, std::span<const char> pickable = {});
// The live face whose polygon the ray meets first (of a 2-D run: the edge nearest the cursor
// within radius_px); -1 when none.
int pick_face(const Replay::State& state, std::span<const Vec3> points, const Camera& camera, glm::vec2 pixel,
              glm::vec2 viewport, float radius_px = 8.0f);

// A world point's window pixel in the viewport, and its depth (the distance in front of the
// eye); nothing behind a perspective eye.
struct ScreenPoint {
    glm::dvec2 px;
    double depth;
};
std::optional<ScreenPoint> screen_point(const Camera& camera, glm::dvec3 p, glm::vec2 viewport);

}  // namespace hullscope::ui
