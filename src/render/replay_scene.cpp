#include "hullscope/replay_scene.hpp"

#include "hullscope/speaker_notes.hpp"

#include "hullscope/text.hpp"

#include <algorithm>
#include <limits>
#include <array>
#include <cmath>
#include <string>
#include <optional>
#include <variant>

namespace hullscope {

namespace {


// The palette. Point statuses are told apart by colour and size; highlights are saturated
// colours no face colour uses.
constexpr Rgba kUnprocessed{128, 134, 145, 255};
constexpr Rgba kCoplanar{186, 160, 255, 255};
constexpr Rgba kInterior{84, 89, 99, 255};
constexpr Rgba kVertex{245, 246, 250, 255};
constexpr Rgba kEdge{12, 14, 18, 200};
constexpr Rgba kVisible{235, 64, 78, 255};
constexpr Rgba kHorizon{255, 214, 10, 255};
constexpr Rgba kNew{56, 210, 255, 255};
constexpr Rgba kMerged{255, 92, 214, 255};
constexpr Rgba kRepaired{255, 140, 26, 255};
constexpr Rgba kExtreme{255, 77, 109, 255};
constexpr Rgba kOrphan{255, 150, 160, 255};
constexpr Rgba kLeftOutside{255, 128, 0, 255};  // a greedy hull's points beyond its vertex limit
constexpr Rgba kSelected{80, 255, 140, 255};
// The simplex search's three stages: the farthest pair, the point farthest from their line,
// the point farthest from their plane.
constexpr Rgba kSimplexPair{255, 196, 64, 255};
constexpr Rgba kSimplexLine{180, 232, 90, 255};
constexpr Rgba kSimplexPlane{150, 170, 255, 255};
constexpr Rgba kNeighbor{255, 206, 150, 255};  // the face an inverted face goes into

constexpr std::array<Rgba, 5> kRamp{{{58, 98, 178, 255},
                                     {42, 160, 170, 255},
                                     {96, 190, 92, 255},
                                     {236, 204, 64, 255},
                                     {242, 138, 48, 255}}};

Rgba ramp(float t) {
    t = std::clamp(t, 0.0f, 1.0f) * (kRamp.size() - 1);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), kRamp.size() - 2);
    const float f = t - static_cast<float>(i);
    auto mix = [&](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
    };
    return {mix(kRamp[i].r, kRamp[i + 1].r), mix(kRamp[i].g, kRamp[i + 1].g), mix(kRamp[i].b, kRamp[i + 1].b), 255};
}

Rgba scaled(Rgba c, float s, std::uint8_t alpha) {
    auto f = [&](std::uint8_t v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * s), 0L, 255L)); };
    return {f(c.r), f(c.g), f(c.b), alpha};
}

Rgba with_alpha(Rgba c, std::uint8_t alpha) { return {c.r, c.g, c.b, alpha}; }

// A face's colour: the step that made it on the ramp from the run's first step to its last, a
// little lighter or darker by id so that faces made in the same step (a cone) can be told
// apart. Never the current step: one more event must not recolour every face (the frames of
// two neighbouring steps differ only where the step changed something).
Rgba face_color(int id, std::uint32_t created, std::size_t last_step) {
    const float t = last_step > 1 ? static_cast<float>(created) / static_cast<float>(last_step) : 1.0f;
    std::uint32_t h = static_cast<std::uint32_t>(id) * 2654435761u;
    const float jitter = 0.86f + 0.22f * static_cast<float>((h >> 24) & 0xff) / 255.0f;
    return scaled(ramp(t), jitter, 255);
}


std::string title_of(const Replay::State& s, std::size_t steps) {
    std::string t = "step " + std::to_string(s.step()) + " / " + std::to_string(steps - 1);
    if (s.step() == 0) return t + "  ·  before the first event";
    t += "  ·  " + std::string(s.event_type());
    if (const MergeEvent* m = s.merge()) t += " (" + std::string(enum_name(m->reason)) + ")";
    return t;
}

}  // namespace

Rgba event_color(const Event& e) {
    return std::visit(Overloaded{
                          [](const ExtremePointEvent&) { return kExtreme; },
                          [](const VisibleFacesEvent&) { return kVisible; },
                          [](const HorizonEvent&) { return kHorizon; },
                          [](const FacesCreatedEvent&) { return kNew; },
                          [](const FacesDeletedEvent&) { return kVisible; },
                          [](const FacesChangedEvent&) { return kMerged; },
                          [](const MergeEvent&) { return kMerged; },
                          [](const InvertedFaceEvent&) { return kRepaired; },
                          [](const DoneEvent&) { return kSelected; },
                          [](const auto&) { return Rgba{170, 176, 186, 255}; },
                      },
                      e);
}

std::vector<Rgba> face_age_ramp() { return {kRamp.begin(), kRamp.end()}; }

ReplayScene::ReplayScene(const Replay& replay) : replay_(replay) {
    std::span<const Vec3> points = replay.points();
    if (points.empty()) return;
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    lo_ = {lo.x, lo.y, lo.z}, hi_ = {hi.x, hi.y, hi.z};
    bounds_.centre = lo_ * 0.5 + hi_ * 0.5;  // halves first: no overflow
    // The radius scaled by a power of two about 1 first: squares of coordinates near double's
    // ends would overflow or vanish.
    const glm::dvec3 half = hi_ * 0.5 - lo_ * 0.5;
    const double largest = std::max({half.x, half.y, half.z});
    const double s = largest > 0 ? std::ldexp(1.0, -std::ilogb(largest)) : 1.0;
    double r = 0;
    for (const Vec3& p : points) r = std::max(r, glm::length((glm::dvec3(p.x, p.y, p.z) - bounds_.centre) * s));
    bounds_.radius = r / s;
}

Camera ReplayScene::camera(int width, int height, bool compact) const {
    const Replay::State& s = replay_.state();
    const double w = width, h = height, aspect = w / h;
    // The legend's column (about 250 px) and the caption's rows (about 90 px) at the top left;
    // a compact frame has only its title strip. Frames too small for both keep the whole.
    Inset inset;
    if (compact)
        inset.top = static_cast<float>(std::min(0.3, 24.0 / h));
    else if (w >= 500 && h >= 300)
        inset.left = static_cast<float>(255.0 / w), inset.top = static_cast<float>(92.0 / h);
    Camera c;
    if (s.dimension() == 2) {
        const Vec3 n = s.normal();
        glm::dvec3 normal(n.x, n.y, n.z);
        if (glm::length(normal) == 0) normal = {0, 0, 1};
        c = frame_plane(lo_, hi_, normal, aspect, inset);
    } else {
        c = frame_sphere(bounds_, aspect, Camera{}, inset);
    }
    clamp_view(c, bounds_, view_limits(bounds_));  // one point (or all coincident) far from 1
    return c;
}

namespace {

// A polygon's unit normal (Newell's, CCW seen from outside), in double precision about its
// first corner and scaled by a power of two to about 1 first, so that it neither overflows
// nor vanishes at any scale of the input.
glm::vec3 polygon_normal(std::span<const Vec3> points, std::span<const int> polygon) {
    const Vec3 o = points[static_cast<std::size_t>(polygon[0])];
    double m = 0;
    for (int p : polygon) {
        const Vec3 d = points[static_cast<std::size_t>(p)] - o;
        m = std::max({m, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    }
    if (!(m > 0)) return glm::vec3(0.0f);
    const double s = std::ldexp(1.0, -std::ilogb(m));
    glm::dvec3 n(0.0);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec3 a = (points[static_cast<std::size_t>(polygon[i])] - o) * s;
        const Vec3 b = (points[static_cast<std::size_t>(polygon[(i + 1) % polygon.size()])] - o) * s;
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const double len = glm::length(n);
    return len > 0 ? glm::vec3(n / len) : glm::vec3(0.0f);
}

// A frame's float coordinates (FrameSpace): a point in double about the space's origin, scaled
// by its unit (a power of two, exactly), converted only then; faces and segments cut in double
// at the space's reach first, so that no vertex GL clips is beyond float's precision.
class Local {
public:
    Local(std::span<const Vec3> points, const FrameSpace& space)
        : points_(points), origin_{space.origin.x, space.origin.y, space.origin.z}, inv_unit_(1.0 / space.unit) {}

    bool valid(int p) const { return p >= 0 && static_cast<std::size_t>(p) < points_.size(); }
    // In units from the origin, in double.
    glm::dvec3 of(int p) const { return offset(points_[static_cast<std::size_t>(p)] - origin_); }
    glm::dvec3 offset(Vec3 from_origin) const { return glm::dvec3(from_origin.x, from_origin.y, from_origin.z) * inv_unit_; }
    glm::dvec3 at(Vec3 position) const { return offset(position - origin_); }
    // As float; a point far outside any view it may be drawn in is held where float can still
    // square it (GL leaves it out all the same).
    static glm::vec3 narrow(glm::dvec3 v) { return glm::vec3(glm::clamp(v, glm::dvec3(-1e18), glm::dvec3(1e18))); }
    glm::vec3 point(int p) const { return narrow(of(p)); }
    // The mean of the valid corners, taken of the corners less the origin: far from it, sums
    // of the coordinates themselves would lose what the mean is looked at for.
    std::optional<glm::dvec3> mean_of(std::span<const int> polygon) const {
        Vec3 c{};
        std::size_t k = 0;
        for (int p : polygon)
            if (valid(p)) c += points_[static_cast<std::size_t>(p)] - origin_, ++k;
        if (k == 0) return std::nullopt;
        return offset(c * (1.0 / static_cast<double>(k)));
    }

    // A convex polygon (corners in units) as a fan of triangles, cut at the reach (in place).
    static void fan(std::vector<FaceVertex>& out, std::vector<glm::dvec3>& corners, glm::vec3 normal, Rgba color) {
        if (!inside(corners)) corners = cut(std::move(corners));
        for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
            out.push_back({glm::vec3(corners[0]), normal, color});
            out.push_back({glm::vec3(corners[i]), normal, color});
            out.push_back({glm::vec3(corners[i + 1]), normal, color});
        }
    }
    // The part of a -> b within the reach; false when none is.
    static bool segment(glm::dvec3& a, glm::dvec3& b) {
        constexpr double r = FrameSpace::kReach;
        double t0 = 0, t1 = 1;
        const glm::dvec3 d = b - a;
        for (int k = 0; k < 3; ++k) {
            for (double side : {-1.0, 1.0}) {  // side * (a + t d) <= r
                const double p = side * d[k], q = r - side * a[k];
                if (p == 0) {
                    if (q < 0) return false;
                } else if (p > 0) {
                    t1 = std::min(t1, q / p);
                } else {
                    t0 = std::max(t0, q / p);
                }
            }
        }
        if (!(t0 <= t1)) return false;
        const glm::dvec3 a0 = a;
        a = a0 + t0 * d, b = a0 + t1 * d;
        return true;
    }

private:
    static bool inside(const std::vector<glm::dvec3>& corners) {
        for (const glm::dvec3& c : corners)
            if (std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)}) > FrameSpace::kReach) return false;
        return true;
    }
    // Sutherland-Hodgman against the six faces of the reach's cube.
    static std::vector<glm::dvec3> cut(std::vector<glm::dvec3> poly) {
        constexpr double r = FrameSpace::kReach;
        std::vector<glm::dvec3> next;
        for (int k = 0; k < 3; ++k) {
            for (double side : {-1.0, 1.0}) {
                next.clear();
                for (std::size_t i = 0; i < poly.size(); ++i) {
                    const glm::dvec3 a = poly[i], b = poly[(i + 1) % poly.size()];
                    const double da = r - side * a[k], db = r - side * b[k];  // >= 0 inside
                    if (da >= 0) next.push_back(a);
                    if ((da >= 0) != (db >= 0)) next.push_back(a + (b - a) * (da / (da - db)));
                }
                poly.swap(next);
            }
        }
        return poly;
    }

    std::span<const Vec3> points_;
    Vec3 origin_;
    double inv_unit_;
};

// The foot of the perpendicular from p to the line through a and b (a when they coincide).
glm::dvec3 foot_on_line(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 d = b - a;
    const double dd = glm::dot(d, d);
    return dd > 0 ? a + d * (glm::dot(p - a, d) / dd) : a;
}

// The unit normal of the plane through a, b and c; nothing when they are collinear.
std::optional<glm::dvec3> plane_normal(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len)) return std::nullopt;
    return n / len;
}

// A distance for a label: "2.83", or "2.83 (not above the tolerance T)" when it is not above it.
std::string extent_text(double distance, double tolerance) {
    std::string t = number_text(distance);
    if (tolerance > 0 && !(distance > tolerance)) t += " (not above the tolerance " + number_text(tolerance) + ")";
    return t;
}

}  // namespace

Frame ReplayScene::build(const FrameOptions& options) const {
    FrameSpace space;
    space.origin = bounds_.centre;
    space.unit = bounds_.radius > 0 ? std::ldexp(1.0, std::ilogb(bounds_.radius)) : 1.0;
    space.content = bounds_;
    return build(options, space);
}

Frame ReplayScene::build(const FrameOptions& options, const FrameSpace& space) const {
    const Replay::State& s = replay_.state();
    const std::span<const Vec3> points = replay_.points();
    const std::size_t n = points.size();
    const std::size_t run_last_step = replay_.step_count() - 1;
    const std::size_t last_step = options.ramp_last_step > 0 ? options.ramp_last_step : run_last_step;
    const bool flat = s.dimension() == 2;
    Frame frame;
    Scene& scene = frame.scene;
    OverlayContent& overlay = frame.overlay;
    scene.lit = !flat;
    scene.space = overlay.space = space;
    overlay.compact = options.compact;

    glm::vec3 normal(0, 0, 1);
    if (flat) {
        const Vec3 v = s.normal();
        if (length(v) > 0) normal = glm::normalize(glm::vec3(static_cast<float>(v.x), static_cast<float>(v.y),
                                                             static_cast<float>(v.z)));
    }
    const Local local(points, space);
    auto at = [&](int p) { return local.point(p); };
    auto valid = [&](int p) { return local.valid(p); };
    // A segment between two points (in units), cut at the frame's reach.
    auto segment = [&](std::vector<Segment>& out, glm::dvec3 a, glm::dvec3 b, float width, Rgba color) {
        if (Local::segment(a, b)) out.push_back({glm::vec3(a), glm::vec3(b), width, color});
    };

    // Faces: fans of their polygons, an edge a pair of points in 2-D.
    std::vector<ReplayFace> faces = s.faces();
    std::sort(faces.begin(), faces.end(), [](const ReplayFace& a, const ReplayFace& b) { return a.id < b.id; });
    std::vector<Rgba> color_of;  // by face id (alpha 0: not live), for the points assigned to faces
    auto remember = [&](int id, Rgba c) {
        if (id < 0) return;
        if (static_cast<std::size_t>(id) >= color_of.size())
            color_of.resize(static_cast<std::size_t>(id) + 1, Rgba{0, 0, 0, 0});
        color_of[static_cast<std::size_t>(id)] = c;
    };
    // The centre of the polygon in 2-D runs, for fans from it to every edge.
    glm::dvec3 centre(0.0);
    if (flat) {
        std::vector<int> corners;
        for (const ReplayFace& f : faces) corners.insert(corners.end(), f.polygon.begin(), f.polygon.end());
        centre = local.mean_of(corners).value_or(glm::dvec3(0.0));
    }
    const float scale = options.compact ? 0.6f : 1.0f;  // marks shrink on a contact sheet
    const float edge_px = n > 20000 ? 1.0f : 1.5f;
    std::vector<glm::dvec3> corners;
    auto fill = [&](std::vector<FaceVertex>& out, std::span<const int> polygon, Rgba color) {
        if (flat) {
            if (polygon.size() != 2 || !valid(polygon[0]) || !valid(polygon[1])) return;
            corners.assign({centre, local.of(polygon[0]), local.of(polygon[1])});
            Local::fan(out, corners, normal, color);
            return;
        }
        if (polygon.size() < 3) return;
        corners.clear();
        for (int p : polygon) {
            if (!valid(p)) return;
            corners.push_back(local.of(p));
        }
        Local::fan(out, corners, polygon_normal(points, polygon), color);
    };
    auto outline = [&](std::vector<Segment>& out, std::span<const int> polygon, Rgba color, float width) {
        const std::size_t k = polygon.size();
        if (k < 2) return;
        for (std::size_t i = 0; i < (k == 2 ? 1 : k); ++i) {
            int a = polygon[i], b = polygon[(i + 1) % k];
            if (valid(a) && valid(b)) segment(out, local.of(a), local.of(b), width, color);
        }
    };
    const float opacity = std::clamp(options.face_opacity, 0.0f, 1.0f);
    auto faded = [&](Rgba c, int alpha) {
        return with_alpha(c, static_cast<int>(std::lround(static_cast<float>(alpha) * opacity)));
    };
    for (const ReplayFace& f : faces) {
        const Rgba c = face_color(f.id, f.created_step, last_step);
        remember(f.id, c);
        if (flat) {
            // One neutral fill for the polygon; the age is in the edges' colours.
            if (options.faces) fill(scene.faces, f.polygon, faded({120, 132, 155, 255}, 55));
            if (options.edges) outline(scene.edges, f.polygon, c, 4.0f);
        } else {
            if (options.faces && opacity > 0) fill(scene.faces, f.polygon, faded(c, 150));
            if (!options.edges) continue;
            // Each edge is in two faces; draw it once.
            const std::size_t k = f.polygon.size();
            for (std::size_t i = 0; i < k; ++i) {
                int a = f.polygon[i], b = f.polygon[(i + 1) % k];
                if (a < b && valid(a) && valid(b)) segment(scene.edges, local.of(a), local.of(b), edge_px, kEdge);
            }
        }
    }

    // Points by status; those in a face's conflict list take its colour.
    std::vector<PointStatus> status(n);
    std::vector<int> face_of(n);
    s.fill_points(status, face_of);
    // An outside point whose face is deleted, until it is sorted again, is an orphan.
    auto face_live = [&](int f) {
        return f >= 0 && static_cast<std::size_t>(f) < color_of.size() && color_of[static_cast<std::size_t>(f)].a != 0;
    };
    const float base = std::max(2.0f, (n <= 2000 ? 5.0f : n <= 20000 ? 4.0f : n <= 200000 ? 3.0f : 2.0f) * scale);
    // Past a budget only every stride-th point of a status is drawn (the legend says so), which
    // keeps a frame of a large run affordable on a software rasteriser: interior points are done
    // with, so they get the smaller budget; vertices are always drawn.
    const std::size_t open_budget = std::max<std::size_t>(1, options.point_budget);
    const std::size_t interior_budget = std::max<std::size_t>(1, open_budget / 5);
    // Counted over all points, before toggles and thinning choose what is drawn: the legend
    // and the caption give the state, not the picture.
    std::array<std::size_t, kPointStatusCount> of_status{};
    std::size_t orphans = 0;
    for (std::size_t i = 0; i < n; ++i) {
        of_status[static_cast<std::size_t>(status[i])]++;
        orphans += status[i] == PointStatus::Assigned && !face_live(face_of[i]);
    }
    frame.vertex_count = of_status[static_cast<std::size_t>(PointStatus::Vertex)];
    frame.drawn_points.assign(n, 0);
    auto stride_for = [](std::size_t count, std::size_t budget) {
        return std::max<std::size_t>(1, (count + budget - 1) / budget);
    };
    std::array<std::size_t, kPointStatusCount> stride{};
    for (std::size_t i = 0; i < kPointStatusCount; ++i) stride[i] = stride_for(of_status[i], open_budget);
    stride[static_cast<std::size_t>(PointStatus::Interior)] =
        stride_for(of_status[static_cast<std::size_t>(PointStatus::Interior)], interior_budget);
    stride[static_cast<std::size_t>(PointStatus::Vertex)] = 1;
    std::array<std::size_t, kPointStatusCount> seen{};
    scene.points.reserve(n);
    // Lines from outside points to their faces' centres, for the conflict lists.
    std::vector<glm::dvec3> centre_of;
    if (options.conflict_lines) {
        centre_of.assign(color_of.size(), glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
        for (const ReplayFace& f : faces)
            if (const auto c = local.mean_of(f.polygon); c && f.id >= 0) centre_of[static_cast<std::size_t>(f.id)] = *c;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const PointStatus st = status[i];
        if (!options.point_status[static_cast<std::size_t>(st)]) continue;
        if (seen[static_cast<std::size_t>(st)]++ % stride[static_cast<std::size_t>(st)] != 0 &&
            static_cast<int>(i) != options.selected_point)
            continue;
        frame.drawn_points[i] = 1;
        PointSprite sp{at(static_cast<int>(i)), base, kUnprocessed};
        switch (st) {
        case PointStatus::Unprocessed: break;
        case PointStatus::Assigned: {
            const int f = face_of[i];
            sp.color = face_live(f) ? color_of[static_cast<std::size_t>(f)] : kOrphan;
            sp.size_px = base + 1;
            if (options.conflict_lines && f >= 0 && static_cast<std::size_t>(f) < centre_of.size() &&
                !std::isnan(centre_of[static_cast<std::size_t>(f)].x))
                segment(scene.edges, local.of(static_cast<int>(i)), centre_of[static_cast<std::size_t>(f)], 1.0f,
                        with_alpha(sp.color, 140));
            break;
        }
        case PointStatus::Coplanar: sp.color = kCoplanar; break;
        case PointStatus::Interior:
            sp.color = kInterior;
            sp.size_px = std::max(2.0f, base - 1);
            break;
        case PointStatus::Vertex:
            sp.color = kVertex;
            sp.size_px = base + 2;
            break;
        case PointStatus::Removed: continue;  // out of the input (point_status hides it anyway)
        case PointStatus::Outside:
            sp.color = kLeftOutside;
            sp.size_px = base + 1;
            break;
        }
        scene.points.push_back(sp);
    }

    // The iteration under way, over everything.
    std::vector<LegendEntry> marks;
    auto live_polygon = [&](int id, std::span<const int>& polygon) {
        if (!s.face_live(id)) return false;
        polygon = s.face_by_id(id).polygon;
        return true;
    };
    // A mark's label at a point (in units), on a dark plate.
    auto label_at = [&](glm::dvec3 where, std::string text, Rgba color) {
        overlay.labels.push_back({Local::narrow(where), std::move(text), color, true});
    };
    // A small dot where a perpendicular meets its line or plane.
    auto foot_mark = [&](glm::dvec3 where, Rgba color) {
        scene.top_points.push_back({Local::narrow(where), 7.0f * scale, color});
    };
    // The foot of the perpendicular from p (in units) to a live face's plane as its polygon
    // spans it (Newell's normal through the corners' mean; a 2-D run's edge: its line). Made
    // from the points, as the face is drawn, so that the picture moves and scales with them.
    auto foot_on_face = [&](glm::dvec3 p, std::span<const int> polygon) -> std::optional<glm::dvec3> {
        for (int v : polygon)
            if (!valid(v)) return std::nullopt;
        if (flat) {
            if (polygon.size() != 2) return std::nullopt;
            return foot_on_line(p, local.of(polygon[0]), local.of(polygon[1]));
        }
        const glm::dvec3 up(polygon_normal(points, polygon));
        const auto c = local.mean_of(polygon);
        if (!c || glm::length(up) == 0) return std::nullopt;
        return p - up * glm::dot(p - *c, up);
    };
    // A highlight's fill: 3-D faces only. A 2-D run's edge is shown as a thick segment (its
    // outline), never as a wedge to the polygon's centre, which is no part of it.
    auto highlight = [&](std::span<const int> polygon, Rgba color) {
        if (!flat) fill(scene.top_faces, polygon, color);
    };
    // The simplex search in its stages (the step of its event): the farthest pair joined, the
    // line through them and the perpendicular to it from the third point, the plane of the
    // three and the perpendicular to it from the fourth, as far as the search went; the points
    // numbered in the order it found them.
    auto draw_simplex = [&](const SimplexSearchEvent& e) {
        std::array<glm::dvec3, 4> p{};
        std::size_t k = 0;
        for (int id : e.points) {
            if (k == p.size() || !valid(id)) break;
            p[k++] = local.of(id);
        }
        if (k < 2) return;
        // A 2-D run's search stops at its triangle; a 3-D search that found the points flat
        // gave a fourth point only to measure that.
        const bool flat_search = flat && k == 4;
        if (flat_search) k = 3;
        const double reach = 0.5 * (space.unit > 0 ? bounds_.radius / space.unit : 1.0);  // in units
        const float w = 2.5f * scale;
        // Drawn from the last stage to the first, so that the pair lies over the triangle's side.
        if (k >= 4) {
            corners.assign({p[0], p[1], p[2]});
            if (const auto up = plane_normal(p[0], p[1], p[2])) {
                Local::fan(scene.top_faces, corners, glm::vec3(*up), with_alpha(kSimplexPlane, 50));
                const glm::dvec3 foot = p[3] - *up * glm::dot(p[3] - p[0], *up);
                segment(scene.top_segments, p[3], foot, w, kSimplexPlane);
                foot_mark(foot, kSimplexPlane);
            }
            for (std::size_t i = 0; i < 3; ++i)
                segment(scene.top_segments, p[i], p[(i + 1) % 3], 2.0f * scale, kSimplexPlane);
        }
        if (k >= 3) {
            const glm::dvec3 d = p[1] - p[0];
            const double len = glm::length(d);
            if (len > 0) {
                const glm::dvec3 u = d / len;
                segment(scene.top_segments, p[0] - u * reach, p[1] + u * reach, 1.5f * scale,
                        with_alpha(kSimplexLine, 200));
            }
            const glm::dvec3 foot = foot_on_line(p[2], p[0], p[1]);
            segment(scene.top_segments, p[2], foot, w, kSimplexLine);
            foot_mark(foot, kSimplexLine);
        }
        segment(scene.top_segments, p[0], p[1], 3.5f * scale, kSimplexPair);
        label_at((p[0] + p[1]) * 0.5, "pair " + extent_text(e.pair_distance, e.tolerance), kSimplexPair);
        marks.push_back({LegendEntry::Mark::Line, kSimplexPair,
                         "1, 2: the farthest pair (points " + std::to_string(e.points[0]) + ", " +
                             std::to_string(e.points[1]) + ")"});
        if (k >= 3)
            marks.push_back({LegendEntry::Mark::Line, kSimplexLine,
                             "3: farthest from their line (point " + std::to_string(e.points[2]) + ")"});
        if (k >= 4)
            marks.push_back({LegendEntry::Mark::Line, kSimplexPlane,
                             "4: farthest from the plane of 1, 2, 3 (point " + std::to_string(e.points[3]) + ")"});
        if (flat_search)
            marks.push_back({LegendEntry::Mark::Swatch, kSimplexPlane,
                             "no point off the plane of 1, 2, 3 by more than " + number_text(e.plane_distance) + ": 2-D"});
        // The points numbered; the third and fourth with their perpendiculars' lengths (the
        // points are extremes, far apart: their labels keep clear of each other).
        const std::array<Rgba, 4> stage_color{kSimplexPair, kSimplexPair, kSimplexLine, kSimplexPlane};
        const std::array<std::string, 4> said{"", "", ": " + extent_text(e.line_distance, e.tolerance) + " off the line",
                                              ": " + extent_text(e.plane_distance, e.tolerance) + " off the plane"};
        for (std::size_t i = 0; i < k; ++i) {
            scene.top_points.push_back({Local::narrow(p[i]), 15.0f * scale, stage_color[i]});
            label_at(p[i], std::to_string(i + 1) + said[i], stage_color[i]);
        }
    };
    auto draw_iteration = [&](std::span<const int>& polygon, float hl) {
        if (const Event* e = s.event())
            if (const auto* search = std::get_if<SimplexSearchEvent>(e)) draw_simplex(*search);
        if (!s.visible_faces().empty()) {
            bool any = false;
            for (int id : s.visible_faces()) {
                if (!live_polygon(id, polygon)) continue;
                any = true;
                highlight(polygon, with_alpha(kVisible, 120));
                outline(scene.top_segments, polygon, kVisible, hl);
            }
            if (any)
                marks.push_back({flat ? LegendEntry::Mark::Line : LegendEntry::Mark::Swatch, kVisible,
                                 flat ? "edges that see EP" : "faces that see EP"});
        }
        if (!s.new_faces().empty() && !s.horizon().empty()) {
            bool any = false;
            for (int id : s.new_faces()) {
                if (!live_polygon(id, polygon)) continue;
                any = true;
                highlight(polygon, with_alpha(kNew, 45));
                outline(scene.top_segments, polygon, with_alpha(kNew, 230), flat ? hl : 2.0f);
            }
            if (any) marks.push_back({LegendEntry::Mark::Line, kNew, flat ? "new edges" : "new faces (the cone)"});
        }
        // The horizon under the merged and repaired faces' outlines, which lie on it.
        if (options.horizon && !s.horizon().empty() && s.in_iteration()) {
            for (const HorizonEdge& e : s.horizon()) {
                if (!valid(e.tail) || !valid(e.head)) continue;
                if (e.tail == e.head) {  // 2-D: the horizon is its two end vertices
                    scene.top_points.push_back({at(e.tail), 16.0f * scale, kHorizon});
                } else {
                    glm::dvec3 a = local.of(e.tail), b = local.of(e.head);
                    if (!Local::segment(a, b)) continue;
                    scene.top_segments.push_back({glm::vec3(a), glm::vec3(b), 5.0f * scale, kHorizon});
                    overlay.arrows.push_back({glm::vec3(a), glm::vec3(b), kHorizon});
                }
            }
            marks.push_back({flat ? LegendEntry::Mark::Ring : LegendEntry::Mark::Line, kHorizon,
                             flat ? "horizon (end vertices)" : "horizon, CCW seen from EP"});
        }
        if (const InvertedFaceEvent* inv = s.inverted_face()) {
            if (live_polygon(inv->neighbor, polygon) && !s.merge()) {
                outline(scene.top_segments, polygon, kNeighbor, hl);
                marks.push_back({LegendEntry::Mark::Line, kNeighbor,
                                 std::string(flat ? "edge " : "face ") + std::to_string(inv->neighbor) +
                                     ", which it goes into"});
            }
            if (live_polygon(inv->face, polygon)) {
                highlight(polygon, with_alpha(kRepaired, 90));
                outline(scene.top_segments, polygon, kRepaired, hl + 1);
                marks.push_back({flat ? LegendEntry::Mark::Line : LegendEntry::Mark::Swatch, kRepaired,
                                 flat ? "inverted edge, repaired" : "inverted face, repaired"});
            }
            // At the test: the interior reference point, its perpendicular to the face's plane,
            // and which test caught the face (the reference not below the plane, or a height
            // over the longest edge not above the tolerance).
            if (s.event() && std::holds_alternative<InvertedFaceEvent>(*s.event()) && s.face_live(inv->face)) {
                const ReplayFace f = s.face_by_id(inv->face);
                const glm::dvec3 r = local.at(inv->reference);
                if (const auto foot = foot_on_face(r, f.polygon)) {
                    segment(scene.top_segments, r, *foot, 2.5f * scale, kRepaired);
                    foot_mark(*foot, kRepaired);
                }
                scene.top_points.push_back({Local::narrow(r), 13.0f * scale, kRepaired});
                std::string test = "reference point\n";
                if (inv->reference_distance >= 0) {
                    test += number_text(inv->reference_distance) + " above the plane\nof " + (flat ? "edge " : "face ") +
                            std::to_string(inv->face) + ": inverted";
                } else {
                    double longest = 0;
                    for (std::size_t i = 0; i < f.polygon.size(); ++i) {
                        const int a = f.polygon[i], b = f.polygon[(i + 1) % f.polygon.size()];
                        if (valid(a) && valid(b))
                            longest = std::max(longest, length(points[static_cast<std::size_t>(b)] -
                                                               points[static_cast<std::size_t>(a)]));
                    }
                    const double height = longest > 0 ? 2 * inv->area / longest : 0;
                    test += (flat ? "edge " : "face ") + std::to_string(inv->face) + ": area " + number_text(inv->area) +
                            ",\nheight " + number_text(height) + " not above\nthe tolerance " +
                            number_text(s.tolerance()) + ": flat";
                }
                label_at(r, test, kRepaired);
                marks.push_back({LegendEntry::Mark::Ring, kRepaired, "interior reference point"});
            }
        }
        if (const MergeEvent* m = s.merge()) {
            // At the test the faces to be merged, then the survivor as the mutations make it.
            bool any = false;
            auto mark = [&](int id) {
                if (!live_polygon(id, polygon)) return;
                any = true;
                highlight(polygon, with_alpha(kMerged, 80));
                outline(scene.top_segments, polygon, kMerged, hl + 1);
            };
            mark(m->face);
            mark(m->absorbed);
            for (int f : m->also_absorbed) mark(f);
            if (any)
                marks.push_back({flat ? LegendEntry::Mark::Line : LegendEntry::Mark::Swatch, kMerged,
                                 std::string(flat ? "merged edge (" : "merged face (") + std::string(enum_name(m->reason)) + ")"});
        }
        if (const ExtremePointEvent* ep = s.extreme_point(); ep && s.in_iteration() && valid(ep->point)) {
            // EP's perpendicular to the plane (a 2-D run: the line) of the face it was measured
            // from, while that face is live, and that face outlined until the visible ones are;
            // at the extreme point's own step, its distance in EP's label.
            std::string ep_label = "EP " + std::to_string(ep->point);
            if (live_polygon(ep->face, polygon)) {
                const glm::dvec3 p = local.of(ep->point);
                const std::optional<glm::dvec3> foot = foot_on_face(p, polygon);
                if (s.visible_faces().empty()) outline(scene.top_segments, polygon, with_alpha(kExtreme, 200), flat ? hl : 2.0f);
                if (foot) {
                    segment(scene.top_segments, p, *foot, 2.5f * scale, kExtreme);
                    foot_mark(*foot, kExtreme);
                    // The distance at the step that measured it; the later steps have numbers
                    // of their own (and the view's words stay those of the points' shape).
                    if (s.event() && std::holds_alternative<ExtremePointEvent>(*s.event()))
                        ep_label += ": " + number_text(ep->distance) + (flat ? " from edge " : " above face ") +
                                    std::to_string(ep->face);
                }
            }
            scene.top_points.push_back({at(ep->point), 17.0f * scale, kExtreme});
            overlay.labels.push_back({at(ep->point), ep_label, kExtreme, true});
            marks.push_back({LegendEntry::Mark::Ring, kExtreme, "extreme point (EP)"});
        }
    };
    std::span<const int> polygon;
    const float hl = (flat ? 6.0f : 3.0f) * scale;  // highlight outline width
    if (options.iteration) draw_iteration(polygon, hl);
    if (options.selected_face >= 0 && live_polygon(options.selected_face, polygon)) {
        outline(scene.top_segments, polygon, kSelected, hl + 1);
        marks.push_back({LegendEntry::Mark::Line, kSelected,
                         std::string(flat ? "selected edge " : "selected face ") + std::to_string(options.selected_face)});
    }
    if (valid(options.selected_point)) {
        scene.top_points.push_back({at(options.selected_point), 14.0f * scale, kSelected});
        overlay.labels.push_back({at(options.selected_point), std::to_string(options.selected_point), kSelected, true});
        marks.push_back({LegendEntry::Mark::Ring, kSelected, "selected point"});
    }

    // What the caller marked.
    for (const ExtraMarks::Line& l : options.extra.lines)
        segment(scene.top_segments, local.at(l.from), local.at(l.to), 2.5f * scale, l.color);
    for (const ExtraMarks::Point& p : options.extra.points) {
        const glm::vec3 u = Local::narrow(local.at(p.at));
        scene.top_points.push_back({u, 12.0f * scale, p.color});
        if (!p.label.empty()) overlay.labels.push_back({u, p.label, p.color, true});
    }
    marks.insert(marks.end(), options.extra.legend.begin(), options.extra.legend.end());

    // Optional labels.
    if (options.point_labels)
        for (std::size_t i = 0; i < n; ++i)
            overlay.labels.push_back({at(static_cast<int>(i)), std::to_string(i), {210, 214, 222, 255}, false});
    if (options.face_labels)
        for (const ReplayFace& f : faces)
            if (const auto c = local.mean_of(f.polygon))
                overlay.labels.push_back({Local::narrow(*c), "f" + std::to_string(f.id), {255, 236, 180, 255}, false});

    // Caption and legend.
    if (options.caption) overlay.title = title_of(s, replay_.step_count());
    if (!options.compact) {
        std::string line = "iteration " + std::to_string(s.iteration()) + "  ·  " +
                           plural(faces.size(), flat ? "edge" : "face", flat ? "edges" : "faces") + "  ·  " +
                           plural(of_status[static_cast<std::size_t>(PointStatus::Vertex)], "vertex", "vertices");
        overlay.caption.push_back(line);
        if (const Event* e = s.event()) overlay.caption.push_back(describe_event(*e, s.dimension()));
        std::string about = options.source.empty() ? std::string() : options.source + "  ·  ";
        about += plural(n, "point", "points") + "  ·  " + std::to_string(s.dimension()) + "-D run";
        if (s.tolerance() > 0) about += "  ·  tolerance " + number_text(s.tolerance());
        overlay.caption.push_back(about);
        if (!options.caption) overlay.caption.clear();
        if (const Event* e = s.event(); e && options.speaker_notes) overlay.notes = speaker_note(*e, s.dimension());

        struct Kind {
            PointStatus status;
            Rgba color;
            const char* name;
        };
        for (const Kind& k : {Kind{PointStatus::Vertex, kVertex, "vertex"},
                              Kind{PointStatus::Assigned, ramp(0.5f),
                                   flat ? "outside (its edge's colour)" : "outside (its face's colour)"},
                              Kind{PointStatus::Coplanar, kCoplanar, "coplanar"},
                              Kind{PointStatus::Unprocessed, kUnprocessed, "unprocessed"},
                              Kind{PointStatus::Interior, kInterior, "interior"}})
        {
            std::size_t count = of_status[static_cast<std::size_t>(k.status)];
            if (k.status == PointStatus::Assigned) count -= orphans;
            std::string label = std::string(k.name) + "  " + std::to_string(count);
            if (const std::size_t k_th = stride[static_cast<std::size_t>(k.status)]; k_th > 1)
                label += "  (1 in " + std::to_string(k_th) + " drawn)";
            overlay.legend.push_back({LegendEntry::Mark::Dot, k.color, label});
        }
        if (const std::size_t left = of_status[static_cast<std::size_t>(PointStatus::Outside)]; left > 0)
            overlay.legend.push_back({LegendEntry::Mark::Dot, kLeftOutside,
                                      "left outside (vertex limit)  " + std::to_string(left)});
        if (orphans > 0)
            overlay.legend.push_back({LegendEntry::Mark::Dot, kOrphan,
                                      std::string(flat ? "outside a deleted edge  " : "outside a deleted face  ") +
                                          std::to_string(orphans)});
        overlay.legend.insert(overlay.legend.end(), marks.begin(), marks.end());
        if (!faces.empty()) {
            overlay.ramp = face_age_ramp();
            overlay.ramp_title = flat ? "edge colour: the step that made it" : "face colour: the step that made it";
            overlay.ramp_low = "0";
            overlay.ramp_high = std::to_string(last_step) + (last_step < run_last_step ? "+" : "");
        }
    }
    if (options.pixel_scale != 1.0f) {
        const float k = options.pixel_scale;
        for (auto* sprites : {&scene.points, &scene.top_points})
            for (PointSprite& p : *sprites) p.size_px *= k;
        for (auto* lines : {&scene.edges, &scene.top_segments})
            for (Segment& e : *lines) e.width_px *= k;
    }
    return frame;
}

}  // namespace hullscope
