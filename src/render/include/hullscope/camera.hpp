// An orbit camera around a target, z up; orthographic for 2-D runs. Everything here is in
// double precision and in the input's own coordinates: a frame's float coordinates are taken
// about the camera's target in units of its view (FrameSpace), so that a picture keeps every
// visible detail whatever the scale of the points or their distance from the origin.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace hullscope {

struct Sphere {
    glm::dvec3 centre{0.0};
    double radius = 0;
};

struct Camera {
    glm::dvec3 target{0.0};
    double distance = 5;       // from the target to the eye
    double yaw = -60;          // degrees about +z, 0 looks from +x
    double pitch = 25;         // degrees above the xy-plane; 90 looks straight down
    double fov = 35;           // vertical field of view (degrees), perspective only
    bool orthographic = false;
    double ortho_height = 2;   // world units shown top to bottom, orthographic only
    glm::dvec2 shift{0.0};     // lens shift in normalised device units (2 = the full width
                               // or height): moves the picture without turning the view

    // The eye's direction from the target (out), and the screen's right and up.
    struct Axes {
        glm::dvec3 out, right, up;
    };
    Axes axes() const;
    glm::dvec3 eye() const;
    double view_height() const;  // world units top to bottom at the target's depth
};

// How far a view of a scene (the points' bounding sphere) may zoom and pan: down to a view a
// few ulps of the largest coordinate tall, where doubles run out (points a double apart are
// then a hundred pixels apart), and out or away to where the points are a dot. Within these
// every frame's float coordinates stay finite.
struct ViewLimits {
    double min_height = 0, max_height = 0;  // of Camera::view_height()
    double max_offset = 0;                  // of the target from the scene's centre
};
ViewLimits view_limits(const Sphere& scene);
// Brings the view's height and target within `limits` of `scene`.
void clamp_view(Camera& camera, const Sphere& scene, const ViewLimits& limits);

// Where a frame's float coordinates are measured from: local = (p - origin) / unit; and the
// sphere (world coordinates) that holds everything the frame draws, which the depth range is
// fitted to.
struct FrameSpace {
    // Faces and segments are cut (in double) this many units from the origin, and the depth
    // range kept within it: float then holds every vertex GL clips to 2^-14 of a unit, a few
    // hundredths of a pixel, where a face's far corners 10^12 units away would lose the face.
    static constexpr double kReach = 1024;
    glm::dvec3 origin{0.0};
    double unit = 1;   // a power of two: dividing by it is exact
    Sphere content;
    glm::vec3 local(glm::dvec3 p) const { return glm::vec3((p - origin) / unit); }
};
// About the camera's target, in units of its view's height.
FrameSpace frame_space(const Camera& camera, const Sphere& content);
// Whether a frame built in `space` still draws `camera`'s view to a small fraction of a pixel
// (so the viewer builds frames again only when the view has moved far or zoomed much).
bool frame_space_serves(const FrameSpace& space, const Camera& camera);

// The camera as drawn into a frame of `space`: local coordinates to clip space, with the depth
// range fitted to what the frame holds.
struct ViewTransform {
    glm::mat4 view_projection{1.0f};
    glm::vec3 eye{0.0f};  // local
    // Clip-space depth that moves a vertex toward the eye by a fraction of its distance from
    // it (orthographic: of a third of the view's height), times that fraction: for edges and
    // points drawn over the faces they lie on.
    float depth_per_bias = 0;
};
ViewTransform view_transform(const Camera& camera, double aspect, const FrameSpace& space);

// A world point's place in a view of `aspect`: normalised device x, y (-1..1 across the view)
// and the distance in front of the eye along the view direction; nothing behind the eye.
struct Projected {
    glm::dvec2 ndc;
    double depth;
};
std::optional<Projected> project(const Camera& camera, double aspect, glm::dvec3 p);

// Shares of the viewport's width (left, right) and height (top, bottom) to keep clear, for a
// caption or a legend: the picture is framed in the rest.
struct Inset {
    float left = 0, top = 0, right = 0, bottom = 0;
};

// A camera that shows the whole sphere, with a margin, in a viewport of the given aspect less
// the inset; yaw, pitch and fov are kept from `orientation`.
Camera frame_sphere(const Sphere& sphere, double aspect, const Camera& orientation = {}, Inset inset = {});
// For 2-D runs: looks down the plane's normal, orthographically, at the box [lo, hi].
Camera frame_plane(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 normal, double aspect, Inset inset = {});

// Applies a JSON object's fields over `camera`: target [x,y,z] (relative to the centre of
// `scene`), distance, yaw, pitch, fov, orthographic, ortho_height, shift [x, y]. With a scene,
// also checks the view against its view_limits. Returns an empty string, or what was wrong,
// naming the field.
std::string apply_camera_json(const std::string& json, Camera& camera, const Sphere* scene = nullptr);
// Every field of `camera` as one JSON object that apply_camera_json reads back exactly (the
// target relative to the centre of `scene`).
std::string camera_json(const Camera& camera, const Sphere& scene = {});

}  // namespace hullscope
