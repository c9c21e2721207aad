#include "hullscope/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/text.hpp"

namespace hullscope {

namespace {

double max_abs(glm::dvec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// The scene's size for the limits: its radius, or for one point (or all coincident) its
// distance from the origin.
double scene_size(const Sphere& scene) {
    if (scene.radius > 0) return scene.radius;
    const double m = max_abs(scene.centre);
    return m > 0 ? m : 1.0;
}

// The depth range is kept within this many view heights of the target (orthographic), or
// this many times the eye's distance from it (perspective): so that the 24-bit depth buffer
// resolves depths finer than the bias that lifts edges and points off their faces, however far
// the view is zoomed in.
constexpr double kOrthoDepthHeights = 1024, kPerspectiveDepthDistances = 64;

}  // namespace

Camera::Axes Camera::axes() const {
    const double y = glm::radians(yaw), p = glm::radians(pitch);
    Axes a;
    a.out = {std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p)};
    // Right from the yaw alone, so looking straight down (pitch 90) is still well defined.
    a.right = {-std::sin(y), std::cos(y), 0.0};
    a.up = glm::cross(a.out, a.right);
    return a;
}

glm::dvec3 Camera::eye() const { return target + distance * axes().out; }

double Camera::view_height() const {
    return orthographic ? ortho_height : 2 * distance * std::tan(glm::radians(fov) / 2);
}

ViewLimits view_limits(const Sphere& scene) {
    const double size = scene_size(scene);
    // The largest coordinate's magnitude: its ulp is the finest detail the input has.
    const double magnitude = std::max(max_abs(scene.centre) + scene.radius, size);
    // Inputs near the ends of double's range (beyond what a build accepts, drawn as points)
    // get views that keep the eye's distance and its reciprocal finite.
    constexpr double kLeast = 0x1p-1000, kMost = 0x1p1020;
    ViewLimits l;
    l.min_height = std::clamp(std::ldexp(magnitude, -50), kLeast, kMost);  // 4 to 8 ulps of it
    l.max_height = std::clamp(std::ldexp(size, 20), l.min_height, kMost);
    l.max_offset = std::min(std::ldexp(size, 10), kMost);
    return l;
}

void clamp_view(Camera& camera, const Sphere& scene, const ViewLimits& limits) {
    const double h = camera.view_height();
    if (h > 0 && std::isfinite(camera.distance) && std::isfinite(camera.ortho_height)) {
        const double f = std::clamp(h, limits.min_height, limits.max_height) / h;
        camera.distance *= f;
        camera.ortho_height *= f;
    } else {  // a framing that overflowed: as far out as the limits go
        camera.ortho_height = limits.max_height;
        camera.distance = limits.max_height / (2 * std::tan(glm::radians(camera.fov) / 2));
    }
    const glm::dvec3 off = camera.target - scene.centre;
    const double len = glm::length(off);
    if (len > limits.max_offset) camera.target = scene.centre + off * (limits.max_offset / len);
}

FrameSpace frame_space(const Camera& camera, const Sphere& content) {
    FrameSpace s;
    s.origin = camera.target;
    const double h = camera.view_height();
    s.unit = h > 0 && std::isfinite(h) ? std::ldexp(1.0, std::ilogb(h)) : 1.0;
    s.content = content;
    return s;
}

bool frame_space_serves(const FrameSpace& space, const Camera& camera) {
    // Float's 24 bits at 16 units from the origin, a view a quarter of a unit tall: a
    // thousandth of a pixel of a 4000-pixel view.
    const double unit = frame_space(camera, space.content).unit;
    return unit >= space.unit / 4 && unit <= space.unit * 4 &&
           glm::length(camera.target - space.origin) <= 16 * space.unit;
}

ViewTransform view_transform(const Camera& camera, double aspect, const FrameSpace& space) {
    const Camera::Axes a = camera.axes();
    const double u = space.unit;
    const double d = camera.distance / u;
    const glm::dvec3 eye = (camera.target - space.origin) / u + d * a.out;
    glm::dmat4 view(1.0);
    for (int i = 0; i < 3; ++i) view[i][0] = a.right[i], view[i][1] = a.up[i], view[i][2] = a.out[i];
    view[3][0] = -glm::dot(a.right, eye), view[3][1] = -glm::dot(a.up, eye), view[3][2] = -glm::dot(a.out, eye);

    // The depth range: what the frame holds, in front of the eye.
    const double centre_depth = glm::dot(eye - (space.content.centre - space.origin) / u, a.out);
    // At least a sliver of the view deep: a float projection of a range much thinner cancels away.
    const double r = std::max(space.content.radius, camera.view_height() / 64) / u;
    double near = centre_depth - r, far = centre_depth + r;
    // The frustum's widest part across, per unit of depth, lens shift included.
    const glm::dvec2 spread = (1.0 + glm::abs(camera.shift)) * glm::dvec2(aspect, 1.0);
    glm::dmat4 projection;
    ViewTransform t;
    if (camera.orthographic) {
        const double h = camera.ortho_height / u;
        // Depths from the eye that stay within the frame's reach.
        const double room = FrameSpace::kReach - glm::length(eye - d * a.out) - glm::length(spread) * h / 2;
        const double deep = std::min(kOrthoDepthHeights * h, room);
        near = std::max(near, d - deep), far = std::min(far, d + deep);
        if (!(far > near)) near = d - h, far = d + h;
        projection = glm::ortho(-h / 2 * aspect, h / 2 * aspect, -h / 2, h / 2, near, far);
        t.depth_per_bias = static_cast<float>(h / 3 * 2 / (far - near));
    } else {
        // The near plane at a twentieth of the distance, wherever the points are: with the eye
        // inside the hull, what passes by it would cover the view; and llvmpipe draws points a
        // third slower with it at the nearest point (bench_render).
        const double tan_half = std::tan(glm::radians(camera.fov) / 2);
        const double room = (FrameSpace::kReach - glm::length(eye)) /
                            std::sqrt(1 + tan_half * tan_half * glm::dot(spread, spread));
        near = d * 0.05, far = std::min({far, d * kPerspectiveDepthDistances, room});
        if (!(far > near)) near = d * 0.05, far = std::max(d * 0.1, std::min(d * kPerspectiveDepthDistances, room));
        projection = glm::perspective(glm::radians(camera.fov), aspect, near, far);
        t.depth_per_bias = static_cast<float>(2 * far * near / (far - near));
    }
    projection = glm::translate(glm::dmat4(1.0), glm::dvec3(camera.shift, 0.0)) * projection;
    t.view_projection = glm::mat4(projection * view);
    t.eye = glm::vec3(eye);
    return t;
}

std::optional<Projected> project(const Camera& camera, double aspect, glm::dvec3 p) {
    const Camera::Axes a = camera.axes();
    // From the target first: the difference of near points keeps its precision.
    const glm::dvec3 q = (p - camera.target) - camera.distance * a.out;
    const double depth = -glm::dot(q, a.out);
    const double half = camera.orthographic ? camera.ortho_height / 2
                                            : depth * std::tan(glm::radians(camera.fov) / 2);
    if (!camera.orthographic && !(depth > 0)) return std::nullopt;
    Projected out;
    out.ndc = {glm::dot(q, a.right) / (half * aspect) + camera.shift.x, glm::dot(q, a.up) / half + camera.shift.y};
    out.depth = depth;
    if (!std::isfinite(out.ndc.x) || !std::isfinite(out.ndc.y)) return std::nullopt;
    return out;
}

namespace {

// The lens shift that centres the picture in what the inset leaves, and that part's size.
glm::dvec2 inset_shift(Inset in) { return {in.left - in.right, in.bottom - in.top}; }
glm::dvec2 inset_fraction(Inset in) {
    return {std::max(0.1f, 1.0f - in.left - in.right), std::max(0.1f, 1.0f - in.top - in.bottom)};
}

}  // namespace

Camera frame_sphere(const Sphere& sphere, double aspect, const Camera& orientation, Inset inset) {
    Camera c = orientation;
    c.target = sphere.centre;
    c.shift = inset_shift(inset);
    const glm::dvec2 f = inset_fraction(inset);
    const double radius = sphere.radius > 0 ? sphere.radius : 1.0;  // one point, or all coincident
    // Fit the bounding sphere in the narrower of the two fields of view left by the inset.
    const double tan_v = std::tan(glm::radians(c.fov) / 2);
    const double half = std::atan(std::min(tan_v * f.y, tan_v * aspect * f.x));
    c.distance = radius / std::sin(half) * 1.1;
    c.ortho_height = 2.0 * radius * 1.1 / std::min(f.y, aspect * f.x);
    return c;
}

Camera frame_plane(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 normal, double aspect, Inset inset) {
    Camera c;
    c.shift = inset_shift(inset);
    const glm::dvec2 f = inset_fraction(inset);
    c.orthographic = true;
    const glm::dvec3 n = glm::length(normal) > 0 ? glm::normalize(normal) : glm::dvec3(0, 0, 1);
    c.pitch = glm::degrees(std::asin(std::clamp(n.z, -1.0, 1.0)));
    // Straight down on the xy-plane: yaw -90 puts +x to the right and +y up.
    c.yaw = std::abs(n.z) > 0.9999 ? -90.0 : glm::degrees(std::atan2(n.y, n.x));
    c.target = lo * 0.5 + hi * 0.5;
    // The box's extent along the screen axes.
    const glm::dvec3 half = hi * 0.5 - lo * 0.5;
    const Camera::Axes a = c.axes();
    double w = 0, h = 0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner((i & 1) ? half.x : -half.x, (i & 2) ? half.y : -half.y, (i & 4) ? half.z : -half.z);
        w = std::max(w, std::abs(glm::dot(corner, a.right)));
        h = std::max(h, std::abs(glm::dot(corner, a.up)));
    }
    double radius = glm::length(half);
    if (!(radius > 0)) radius = 1.0;
    if (!(w > 0)) w = radius;
    if (!(h > 0)) h = radius;
    c.ortho_height = std::max(2 * h / f.y, 2 * w / (aspect * f.x)) * 1.15;
    c.distance = radius * 4.0;
    return c;
}

namespace {

// The view against the scene's limits, naming the field that sets what is out of them. Both
// the perspective and the orthographic view are checked: a viewer may switch between them.
std::string check_against(const Camera& camera, const Sphere& scene) {
    const ViewLimits l = view_limits(scene);
    auto out_of = [&](const char* field, double value, double per_height) {
        return std::string("--camera: '") + field + "' must be from " + number_text(l.min_height * per_height) +
               " to " + number_text(l.max_height * per_height) + " for these points, not " + number_text(value);
    };
    Camera c = camera;
    c.orthographic = false;
    if (const double h = c.view_height(); !(h >= l.min_height && h <= l.max_height))
        return out_of("distance", camera.distance, 1 / (2 * std::tan(glm::radians(c.fov) / 2)));
    if (!(camera.ortho_height >= l.min_height && camera.ortho_height <= l.max_height))
        return out_of("ortho_height", camera.ortho_height, 1.0);
    if (const double off = glm::length(camera.target - scene.centre); !(off <= l.max_offset))
        return "--camera: 'target' must lie within " + number_text(l.max_offset) +
               " of the points' centre, not " + number_text(off);
    return "";
}

}  // namespace

std::string apply_camera_json(const std::string& text, Camera& camera, const Sphere* scene) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return "--camera must be a JSON object, not '" + text + "'";
    auto finite = [](const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); };
    const glm::dvec3 centre = scene ? scene->centre : glm::dvec3(0.0);
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const nlohmann::json& v = it.value();
        // A finite number within [lo, hi] (open ends where asked).
        auto number = [&](double& out, double lo, double hi, bool open_lo, bool open_hi, const char* range) {
            if (!finite(v)) return "--camera: '" + key + "' must be a finite number";
            const double x = v.get<double>();
            if ((open_lo ? !(x > lo) : !(x >= lo)) || (open_hi ? !(x < hi) : !(x <= hi)))
                return "--camera: '" + key + "' must be " + range;
            out = x;
            return std::string();
        };
        constexpr double kHuge = 1.79e308;
        std::string e;
        if (key == "target") {
            if (!v.is_array() || v.size() != 3 || !finite(v[0]) || !finite(v[1]) || !finite(v[2]))
                return "--camera: 'target' must be [x, y, z], finite numbers";
            camera.target = centre + glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
        } else if (key == "distance") {
            e = number(camera.distance, 0, kHuge, true, false, "positive");
        } else if (key == "yaw") {
            e = number(camera.yaw, -360, 360, false, false, "in [-360, 360]");
        } else if (key == "pitch") {
            e = number(camera.pitch, -90, 90, false, false, "in [-90, 90]");
        } else if (key == "fov") {
            e = number(camera.fov, 1, 170, true, true, "in (1, 170)");
        } else if (key == "ortho_height") {
            e = number(camera.ortho_height, 0, kHuge, true, false, "positive");
        } else if (key == "shift") {
            if (!v.is_array() || v.size() != 2 || !finite(v[0]) || !finite(v[1]) ||
                std::abs(v[0].get<double>()) > 2 || std::abs(v[1].get<double>()) > 2)
                return "--camera: 'shift' must be [x, y], each in [-2, 2]";
            camera.shift = {v[0].get<double>(), v[1].get<double>()};
        } else if (key == "orthographic") {
            if (!v.is_boolean()) return "--camera: 'orthographic' must be true or false";
            camera.orthographic = v.get<bool>();
        } else {
            return "--camera: unknown field '" + key +
                   "' (target, distance, yaw, pitch, fov, orthographic, ortho_height, shift)";
        }
        if (!e.empty()) return e;
    }
    return scene ? check_against(camera, *scene) : "";
}

std::string camera_json(const Camera& camera, const Sphere& scene) {
    // Doubles as written by the JSON library read back to the same bits.
    const glm::dvec3 t = camera.target - scene.centre;
    nlohmann::ordered_json j = {{"target", {t.x, t.y, t.z}},
                                {"distance", camera.distance},
                                {"yaw", camera.yaw},
                                {"pitch", camera.pitch},
                                {"fov", camera.fov},
                                {"orthographic", camera.orthographic},
                                {"ortho_height", camera.ortho_height},
                                {"shift", {camera.shift.x, camera.shift.y}}};
    return j.dump();
}

}  // namespace hullscope
