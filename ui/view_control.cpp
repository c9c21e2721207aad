#include "view_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hullscope::ui {

namespace {

// Window pixel of a point, and its depth (NDC z, which orders points in orthographic views too);
// false behind the eye.
bool project(const glm::mat4& vp, glm::vec3 p, glm::vec2 viewport, glm::vec2& px, float& depth) {
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    if (!(c.w > 1e-12f)) return false;
    px = {(c.x / c.w + 1.0f) * 0.5f * viewport.x, (1.0f - c.y / c.w) * 0.5f * viewport.y};
    depth = c.z / c.w;
    return true;
}

float segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 d = b - a;
    const float len2 = glm::dot(d, d);
    const float t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * d));
}

}  // namespace

void orbit(Camera& camera, glm::vec2 drag_px) {
    camera.yaw = std::fmod(camera.yaw - drag_px.x * 0.3f, 360.0f);
    camera.pitch = std::clamp(camera.pitch + drag_px.y * 0.3f, -89.0f, 89.0f);
}

void pan(Camera& camera, glm::vec2 drag_px, float height_px) {
    if (!(height_px > 0)) return;
    // World units a pixel at the target's depth.
    const float world_height = camera.orthographic
                                   ? camera.ortho_height
                                   : 2.0f * camera.distance * std::tan(glm::radians(camera.fov) / 2);
    const float per_px = world_height / height_px;
    const glm::mat4 v = camera.view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
    camera.target += (-drag_px.x * right + drag_px.y * up) * per_px;
}

void zoom(Camera& camera, float clicks) {
    const float f = std::pow(0.88f, clicks);
    camera.distance = std::clamp(camera.distance * f, 1e-6f, 1e9f);
    camera.ortho_height = std::clamp(camera.ortho_height * f, 1e-6f, 1e9f);
}

void apply_preset(Camera& camera, Preset preset) {
    switch (preset) {
        case Preset::Front: camera.yaw = -90.0f, camera.pitch = 0.0f; break;  // from -y
        case Preset::Side: camera.yaw = 0.0f, camera.pitch = 0.0f; break;     // from +x
        case Preset::Top: camera.yaw = -90.0f, camera.pitch = 89.0f; break;   // from +z
        case Preset::Iso: camera.yaw = -45.0f, camera.pitch = 35.264f; break;
    }
}

Ray pick_ray(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport) {
    const glm::mat4 inv = glm::inverse(camera.view_projection(viewport.x / std::max(1.0f, viewport.y)));
    const glm::vec2 ndc{pixel.x / viewport.x * 2.0f - 1.0f, 1.0f - pixel.y / viewport.y * 2.0f};
    glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
    a /= a.w, b /= b.w;
    return {glm::vec3(a), glm::normalize(glm::vec3(b - a))};
}

int pick_point(std::span<const glm::vec3> positions, const Camera& camera, glm::vec2 pixel, glm::vec2 viewport,
               float radius_px, std::span<const char> pickable) {
    const glm::mat4 vp = camera.view_projection(viewport.x / std::max(1.0f, viewport.y));
    struct Hit {
        int index;
        float d, depth;
    };
    std::vector<Hit> hits;
    float nearest = radius_px;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!pickable.empty() && (i >= pickable.size() || !pickable[i])) continue;
        glm::vec2 px;
        float depth = 0;
        if (!project(vp, positions[i], viewport, px, depth)) continue;
        const float d = glm::length(px - pixel);
        if (d > radius_px) continue;
        hits.push_back({static_cast<int>(i), d, depth});
        nearest = std::min(nearest, d);
    }
    // Of the points within a pixel of the nearest on screen, the one in front.
    int best = -1;
    float best_depth = std::numeric_limits<float>::infinity();
    for (const Hit& h : hits)
        if (h.d <= nearest + 1.0f && h.depth < best_depth) best = h.index, best_depth = h.depth;
    return best;
}

int pick_face(const Replay::State& state, std::span<const glm::vec3> positions, const Camera& camera,
              glm::vec2 pixel, glm::vec2 viewport, float radius_px) {
    auto at = [&](int v) -> const glm::vec3* {
        return v >= 0 && static_cast<std::size_t>(v) < positions.size() ? &positions[static_cast<std::size_t>(v)]
                                                                          : nullptr;
    };
    int best = -1;
    if (state.dimension() == 2) {  // edges: nearest on screen
        const glm::mat4 vp = camera.view_projection(viewport.x / std::max(1.0f, viewport.y));
        float best_d = radius_px;
        for (std::size_t i = 0; i < state.face_count(); ++i) {
            const ReplayFace f = state.face(i);
            if (f.polygon.size() != 2 || !at(f.polygon[0]) || !at(f.polygon[1])) continue;
            glm::vec2 a, b;
            float da = 0, db = 0;
            if (!project(vp, *at(f.polygon[0]), viewport, a, da) || !project(vp, *at(f.polygon[1]), viewport, b, db))
                continue;
            if (const float d = segment_distance(pixel, a, b); d < best_d) best = f.id, best_d = d;
        }
        return best;
    }
    const Ray ray = pick_ray(camera, pixel, viewport);
    float best_t = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < state.face_count(); ++i) {
        const ReplayFace f = state.face(i);
        if (f.polygon.size() < 3) continue;
        const glm::vec3* p0 = at(f.polygon[0]);
        if (!p0) continue;
        for (std::size_t k = 1; k + 1 < f.polygon.size(); ++k) {  // the fan, as drawn
            const glm::vec3 *p1 = at(f.polygon[k]), *p2 = at(f.polygon[k + 1]);
            if (!p1 || !p2) continue;
            // Möller-Trumbore, both sides (a face is picked from behind through a translucent one).
            const glm::vec3 e1 = *p1 - *p0, e2 = *p2 - *p0;
            const glm::vec3 h = glm::cross(ray.direction, e2);
            const float det = glm::dot(e1, h);
            if (std::abs(det) < 1e-20f) continue;
            const glm::vec3 s = ray.origin - *p0;
            const float u = glm::dot(s, h) / det;
            if (u < 0 || u > 1) continue;
            const glm::vec3 q = glm::cross(s, e1);
            const float v = glm::dot(ray.direction, q) / det;
            if (v < 0 || u + v > 1) continue;
            const float t = glm::dot(e2, q) / det;
            if (t > 0 && t < best_t) best_t = t, best = f.id;
        }
    }
    return best;
}

}  // namespace hullscope::ui
