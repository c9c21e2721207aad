#include "view_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hullscope::ui {

namespace {

double aspect_of(glm::vec2 viewport) { return static_cast<double>(viewport.x) / std::max(1.0f, viewport.y); }

// A window pixel in normalised device units, less the lens shift: where it is on the view.
glm::dvec2 view_ndc(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport) {
    const glm::dvec2 p(pixel), v(viewport);
    return glm::dvec2(p.x / v.x * 2 - 1, 1 - p.y / v.y * 2) - camera.shift;
}

glm::dvec3 world(const Vec3& p) { return {p.x, p.y, p.z}; }

double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * d));
}

}  // namespace

std::optional<ScreenPoint> screen_point(const Camera& camera, glm::dvec3 p, glm::vec2 viewport) {
    const std::optional<Projected> q = project(camera, aspect_of(viewport), p);
    if (!q) return std::nullopt;
    return ScreenPoint{{(q->ndc.x + 1) * 0.5 * viewport.x, (1 - q->ndc.y) * 0.5 * viewport.y}, q->depth};
}

void orbit(Camera& camera, glm::vec2 drag_px) {
    camera.yaw = std::fmod(camera.yaw - drag_px.x * 0.3, 360.0);
    camera.pitch = std::clamp(camera.pitch + drag_px.y * 0.3, -89.0, 89.0);
}

void pan(Camera& camera, glm::vec2 drag_px, float height_px, const Sphere& scene) {
    if (!(height_px > 0)) return;
    const double per_px = camera.view_height() / height_px;  // world units a pixel at the target
    const Camera::Axes a = camera.axes();
    camera.target += (-static_cast<double>(drag_px.x) * a.right + static_cast<double>(drag_px.y) * a.up) * per_px;
    clamp_view(camera, scene, view_limits(scene));
}

void zoom(Camera& camera, float clicks, glm::vec2 cursor_px, glm::vec2 viewport, const Sphere& scene) {
    const ViewLimits limits = view_limits(scene);
    const double h = camera.view_height();
    if (!(h > 0)) return;
    const double f = std::clamp(h * std::pow(0.88, clicks), limits.min_height, limits.max_height) / h;
    // The cursor's point on the plane through the target, across the view.
    const glm::dvec2 ndc = view_ndc(camera, cursor_px, viewport);
    const Camera::Axes a = camera.axes();
    const glm::dvec3 under = a.right * (ndc.x * h / 2 * aspect_of(viewport)) + a.up * (ndc.y * h / 2);
    camera.target += under * (1 - f);
    camera.distance *= f;
    camera.ortho_height *= f;
    clamp_view(camera, scene, limits);
}

void focus(Camera& camera, glm::dvec3 point, const Sphere& scene) {
    camera.target = point;
    clamp_view(camera, scene, view_limits(scene));
}

std::optional<glm::dvec3> selection_position(const Replay::State& state, std::span<const Vec3> points, int point,
                                             int face) {
    auto valid = [&](int p) { return p >= 0 && static_cast<std::size_t>(p) < points.size(); };
    if (valid(point)) return world(points[static_cast<std::size_t>(point)]);
    if (face < 0 || !state.face_live(face)) return std::nullopt;
    glm::dvec3 sum(0.0);
    int k = 0;
    for (int p : state.face_by_id(face).polygon)
        if (valid(p)) sum += world(points[static_cast<std::size_t>(p)]), ++k;
    if (k == 0) return std::nullopt;
    return sum / static_cast<double>(k);
}

void apply_preset(Camera& camera, Preset preset) {
    switch (preset) {
        case Preset::Front: camera.yaw = -90, camera.pitch = 0; break;  // from -y
        case Preset::Side: camera.yaw = 0, camera.pitch = 0; break;     // from +x
        case Preset::Top: camera.yaw = -90, camera.pitch = 89; break;   // from +z
        case Preset::Iso: camera.yaw = -45, camera.pitch = 35.264; break;
    }
}

Ray pick_ray(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport) {
    const glm::dvec2 ndc = view_ndc(camera, pixel, viewport);
    const Camera::Axes a = camera.axes();
    const double aspect = aspect_of(viewport);
    const glm::dvec3 to_eye = camera.distance * a.out;
    if (camera.orthographic) {
        const double half = camera.ortho_height / 2;
        return {camera.target, to_eye + a.right * (ndc.x * half * aspect) + a.up * (ndc.y * half), -a.out};
    }
    const double t = std::tan(glm::radians(camera.fov) / 2);
    return {camera.target, to_eye, glm::normalize(-a.out + a.right * (ndc.x * t * aspect) + a.up * (ndc.y * t))};
}

int pick_point(std::span<const Vec3> points, const Camera& camera, glm::vec2 pixel, glm::vec2 viewport,
               float radius_px, std::span<const char> pickable) {
    struct Hit {
        int index;
        double d, depth;
    };
    std::vector<Hit> hits;
    double nearest = radius_px;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!pickable.empty() && (i >= pickable.size() || !pickable[i])) continue;
        const std::optional<ScreenPoint> s = screen_point(camera, world(points[i]), viewport);
        if (!s) continue;
        const double d = glm::length(s->px - glm::dvec2(pixel));
        if (!(d <= radius_px)) continue;
        hits.push_back({static_cast<int>(i), d, s->depth});
        nearest = std::min(nearest, d);
    }
    // Of the points within a pixel of the nearest on screen, the one in front.
    int best = -1;
    double best_depth = std::numeric_limits<double>::infinity();
    for (const Hit& h : hits)
        if (h.d <= nearest + 1.0 && h.depth < best_depth) best = h.index, best_depth = h.depth;
    return best;
}

int pick_face(const Replay::State& state, std::span<const Vec3> points, const Camera& camera, glm::vec2 pixel,
              glm::vec2 viewport, float radius_px) {
    auto at = [&](int v) -> std::optional<glm::dvec3> {
        if (v < 0 || static_cast<std::size_t>(v) >= points.size()) return std::nullopt;
        return world(points[static_cast<std::size_t>(v)]);
    };
    int best = -1;
    if (state.dimension() == 2) {  // edges: nearest on screen
        double best_d = radius_px;
        for (std::size_t i = 0; i < state.face_count(); ++i) {
            const ReplayFace f = state.face(i);
            if (f.polygon.size() != 2) continue;
            const std::optional<glm::dvec3> a = at(f.polygon[0]), b = at(f.polygon[1]);
            if (!a || !b) continue;
            const std::optional<ScreenPoint> sa = screen_point(camera, *a, viewport),
                                             sb = screen_point(camera, *b, viewport);
            if (!sa || !sb) continue;
            if (const double d = segment_distance(glm::dvec2(pixel), sa->px, sb->px); d < best_d) best = f.id, best_d = d;
        }
        return best;
    }
    const Ray ray = pick_ray(camera, pixel, viewport);
    double best_t = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < state.face_count(); ++i) {
        const ReplayFace f = state.face(i);
        if (f.polygon.size() < 3) continue;
        const std::optional<glm::dvec3> p0 = at(f.polygon[0]);
        if (!p0) continue;
        const glm::dvec3 s = (ray.base - *p0) + ray.from_base;
        for (std::size_t k = 1; k + 1 < f.polygon.size(); ++k) {  // the fan, as drawn
            const std::optional<glm::dvec3> p1 = at(f.polygon[k]), p2 = at(f.polygon[k + 1]);
            if (!p1 || !p2) continue;
            // Möller-Trumbore, both sides (a face is picked from behind through a translucent one).
            const glm::dvec3 e1 = *p1 - *p0, e2 = *p2 - *p0;
            const glm::dvec3 h = glm::cross(ray.direction, e2);
            const double det = glm::dot(e1, h);
            if (!(std::abs(det) > 0)) continue;
            const double u = glm::dot(s, h) / det;
            if (!(u >= 0 && u <= 1)) continue;
            const glm::dvec3 q = glm::cross(s, e1);
            const double v = glm::dot(ray.direction, q) / det;
            if (!(v >= 0 && u + v <= 1)) continue;
            const double t = glm::dot(e2, q) / det;
            if (t > 0 && t < best_t) best_t = t, best = f.id;
        }
    }
    return best;
}

glm::dvec3 at_target_depth(const Camera& camera, glm::vec2 pixel, glm::vec2 viewport) {
    const Ray r = pick_ray(camera, pixel, viewport);
    return r.base + (r.from_base + r.direction * glm::dot(-r.from_base, r.direction));
}

}  // namespace hullscope::ui
