// An orbit camera around a target, z up; orthographic for 2-D runs.
#pragma once

#include <string>

#include <glm/glm.hpp>

namespace hullscope {

struct Camera {
    glm::vec3 target{0.0f};
    float distance = 5.0f;     // from the target to the eye
    float yaw = -60.0f;        // degrees about +z, 0 looks from +x
    float pitch = 25.0f;       // degrees above the xy-plane; 90 looks straight down
    float fov = 35.0f;         // vertical field of view (degrees), perspective only
    bool orthographic = false;
    float ortho_height = 2.0f; // world units shown top to bottom, orthographic only
    glm::vec2 shift{0.0f};     // lens shift in normalised device units (2 = the full width
                               // or height): moves the picture without turning the view

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::mat4 view_projection(float aspect) const { return projection(aspect) * view(); }
};

// Shares of the viewport's width (left, right) and height (top, bottom) to keep clear, for a
// caption or a legend: the picture is framed in the rest.
struct Inset {
    float left = 0, top = 0, right = 0, bottom = 0;
};

// A camera that shows the whole sphere, with a margin, in a viewport of the given aspect less
// the inset; yaw, pitch and fov are kept from `orientation`.
Camera frame_sphere(glm::vec3 centre, float radius, float aspect, const Camera& orientation = {},
                    Inset inset = {});
// For 2-D runs: looks down the plane's normal, orthographically, at the box [lo, hi].
Camera frame_plane(glm::vec3 lo, glm::vec3 hi, glm::vec3 normal, float aspect, Inset inset = {});

// Applies a JSON object's fields over `camera`: target [x,y,z], distance, yaw, pitch, fov,
// orthographic, ortho_height, shift [x, y]. Returns an empty string, or what was wrong with the text.
std::string apply_camera_json(const std::string& json, Camera& camera);
// Every field of `camera` as one JSON object that apply_camera_json reads back (to 6 digits).
std::string camera_json(const Camera& camera);

}  // namespace hullscope
