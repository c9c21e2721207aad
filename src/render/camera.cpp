#include "hullscope/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace hullscope {

namespace {

// The eye's direction from the target, and the screen's right and up.
struct Frame {
    glm::vec3 out, right, up;
};

Frame frame_of(float yaw_deg, float pitch_deg) {
    const float yaw = glm::radians(yaw_deg), pitch = glm::radians(pitch_deg);
    Frame f;
    f.out = {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
    // Right from the yaw alone, so looking straight down (pitch 90) is still well defined.
    f.right = {-std::sin(yaw), std::cos(yaw), 0.0f};
    f.up = glm::cross(f.out, f.right);
    return f;
}

}  // namespace

glm::vec3 Camera::eye() const { return target + distance * frame_of(yaw, pitch).out; }

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target, frame_of(yaw, pitch).up); }

glm::mat4 Camera::projection(float aspect) const {
    // A framed scene lies within about a third of the distance of the target.
    const float near_plane = distance * 0.05f, far_plane = distance * 4.0f;
    glm::mat4 p = orthographic
                      ? glm::ortho(-ortho_height / 2 * aspect, ortho_height / 2 * aspect, -ortho_height / 2,
                                   ortho_height / 2, distance * 1e-3f, far_plane)
                      : glm::perspective(glm::radians(fov), aspect, near_plane, far_plane);
    return glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0.0f)) * p;
}

namespace {

// The lens shift that centres the picture in what the inset leaves, and that part's size.
glm::vec2 inset_shift(Inset in) { return {in.left - in.right, in.bottom - in.top}; }
glm::vec2 inset_fraction(Inset in) {
    return {std::max(0.1f, 1.0f - in.left - in.right), std::max(0.1f, 1.0f - in.top - in.bottom)};
}

}  // namespace

Camera frame_sphere(glm::vec3 centre, float radius, float aspect, const Camera& orientation, Inset inset) {
    Camera c = orientation;
    c.target = centre;
    c.shift = inset_shift(inset);
    const glm::vec2 f = inset_fraction(inset);
    if (!(radius > 0)) radius = 1.0f;  // one point, or all coincident
    // Fit the bounding sphere in the narrower of the two fields of view left by the inset.
    const float tan_v = std::tan(glm::radians(c.fov) / 2);
    const float half = std::atan(std::min(tan_v * f.y, tan_v * aspect * f.x));
    c.distance = radius / std::sin(half) * 1.1f;
    c.ortho_height = 2.0f * radius * 1.1f / std::min(f.y, aspect * f.x);
    return c;
}

Camera frame_plane(glm::vec3 lo, glm::vec3 hi, glm::vec3 normal, float aspect, Inset inset) {
    Camera c;
    c.shift = inset_shift(inset);
    const glm::vec2 f = inset_fraction(inset);
    c.orthographic = true;
    glm::vec3 n = glm::length(normal) > 0 ? glm::normalize(normal) : glm::vec3(0, 0, 1);
    c.pitch = glm::degrees(std::asin(std::clamp(n.z, -1.0f, 1.0f)));
    // Straight down on the xy-plane: yaw -90 puts +x to the right and +y up.
    c.yaw = std::abs(n.z) > 0.9999f ? -90.0f : glm::degrees(std::atan2(n.y, n.x));
    c.target = (lo + hi) * 0.5f;
    // The box's extent along the screen axes.
    const glm::vec3 half = (hi - lo) * 0.5f;
    Camera probe = c;
    probe.distance = 1;
    const glm::mat4 v = probe.view();
    const glm::vec4 t = v * glm::vec4(c.target, 1.0f);
    float w = 0, h = 0;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner = c.target + glm::vec3((i & 1) ? half.x : -half.x, (i & 2) ? half.y : -half.y,
                                                (i & 4) ? half.z : -half.z);
        glm::vec4 p = v * glm::vec4(corner, 1.0f);
        w = std::max(w, std::abs(p.x - t.x));
        h = std::max(h, std::abs(p.y - t.y));
    }
    float radius = glm::length(hi - lo) * 0.5f;
    if (!(radius > 0)) radius = 1.0f;
    if (!(w > 0)) w = radius;
    if (!(h > 0)) h = radius;
    c.ortho_height = std::max(2 * h / f.y, 2 * w / (aspect * f.x)) * 1.15f;
    c.distance = radius * 4.0f + 1.0f;
    return c;
}

std::string apply_camera_json(const std::string& text, Camera& camera) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return "--camera must be a JSON object, not '" + text + "'";
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const nlohmann::json& v = it.value();
        auto number = [&](float& out) -> std::string {
            if (!v.is_number() || !std::isfinite(v.get<double>()))
                return "--camera: '" + key + "' must be a finite number";
            out = v.get<float>();
            return "";
        };
        std::string e;
        if (key == "target") {
            if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
                return "--camera: 'target' must be [x, y, z]";
            camera.target = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
        } else if (key == "distance") {
            e = number(camera.distance);
            if (e.empty() && !(camera.distance > 0)) e = "--camera: 'distance' must be positive";
        } else if (key == "yaw") {
            e = number(camera.yaw);
        } else if (key == "pitch") {
            e = number(camera.pitch);
            if (e.empty() && std::abs(camera.pitch) > 90) e = "--camera: 'pitch' must be in [-90, 90]";
        } else if (key == "fov") {
            e = number(camera.fov);
            if (e.empty() && !(camera.fov > 1 && camera.fov < 170)) e = "--camera: 'fov' must be in (1, 170)";
        } else if (key == "ortho_height") {
            e = number(camera.ortho_height);
            if (e.empty() && !(camera.ortho_height > 0)) e = "--camera: 'ortho_height' must be positive";
        } else if (key == "shift") {
            if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
                return "--camera: 'shift' must be [x, y]";
            camera.shift = {v[0].get<float>(), v[1].get<float>()};
        } else if (key == "orthographic") {
            if (!v.is_boolean()) return "--camera: 'orthographic' must be true or false";
            camera.orthographic = v.get<bool>();
        } else {
            return "--camera: unknown field '" + key +
                   "' (target, distance, yaw, pitch, fov, orthographic, ortho_height, shift)";
        }
        if (!e.empty()) return e;
    }
    return "";
}

std::string camera_json(const Camera& camera) {
    // Six significant digits: a float's worth, without the noise of widening it to double.
    auto r = [](float v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(v));
        return std::strtod(buf, nullptr);
    };
    nlohmann::ordered_json j = {{"target", {r(camera.target.x), r(camera.target.y), r(camera.target.z)}},
                                {"distance", r(camera.distance)},
                                {"yaw", r(camera.yaw)},
                                {"pitch", r(camera.pitch)},
                                {"fov", r(camera.fov)},
                                {"orthographic", camera.orthographic},
                                {"ortho_height", r(camera.ortho_height)},
                                {"shift", {r(camera.shift.x), r(camera.shift.y)}}};
    return j.dump();
}

}  // namespace hullscope
