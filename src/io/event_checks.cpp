#include "hullscope/event_checks.hpp"

#include <cmath>
#include <numeric>
#include <type_traits>

#include "hullscope/event_fields.hpp"

namespace hullscope {

namespace {

std::string count_mismatch(std::string_view a, std::size_t na, std::string_view b, std::size_t nb) {
    return std::string(a) + " has " + std::to_string(na) + " entries for " + std::to_string(nb) + " " + std::string(b);
}

// A face's polygons: their sizes add up to the vertices, one plane and size a face.
template <class T> std::string polygon_shape(const T& e) {
    if (e.sizes.size() != e.faces.size()) return count_mismatch("sizes", e.sizes.size(), "faces", e.faces.size());
    if (e.planes.size() != e.faces.size()) return count_mismatch("planes", e.planes.size(), "faces", e.faces.size());
    std::uint64_t total = 0;
    for (int s : e.sizes) {
        if (s < 2) return "sizes: a polygon of " + std::to_string(s) + " vertices (at least 2)";
        total += static_cast<std::uint64_t>(s);
    }
    if (total != e.vertices.size())
        return "vertices: " + std::to_string(e.vertices.size()) + " entries where the sizes add up to " +
               std::to_string(total);
    for (const Plane& p : e.planes)
        if (!std::isfinite(p.normal.x) || !std::isfinite(p.normal.y) || !std::isfinite(p.normal.z) ||
            !std::isfinite(p.offset))
            return "planes: a plane that is not finite";
    return "";
}

// What each type asks beyond its references.
std::string shape(const Event& event) {
    return std::visit(
        Overloaded{
            [](const DimensionEvent& e) -> std::string {
                if (e.dimension < 0 || e.dimension > 3) return "dimension " + std::to_string(e.dimension) + " (0 to 3)";
                if (e.input_dimension != 2 && e.input_dimension != 3)
                    return "input_dimension " + std::to_string(e.input_dimension) + " (2 or 3)";
                if (e.dropped_axis < -1 || e.dropped_axis > 2)
                    return "dropped_axis " + std::to_string(e.dropped_axis) + " (-1 to 2)";
                if (!std::isfinite(e.tolerance) || e.tolerance < 0) return "tolerance: not a finite number >= 0";
                return "";
            },
            [](const FacesCreatedEvent& e) { return polygon_shape(e); },
            [](const FacesChangedEvent& e) { return polygon_shape(e); },
            [](const PointsMovedEvent& e) -> std::string {
                const bool with_face = status_names_face(e.status);
                if (with_face && e.faces.size() != e.points.size())
                    return count_mismatch("faces", e.faces.size(), "points", e.points.size());
                if (!with_face && !e.faces.empty())
                    return "faces: a point moved to " + std::string(enum_name(e.status)) + " names no face";
                return "";
            },
            [](const PointsAddedEvent& e) -> std::string {
                if (e.positions.size() != e.points.size())
                    return count_mismatch("positions", e.positions.size(), "points", e.points.size());
                for (const Vec3& p : e.positions)
                    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                        return "positions: a coordinate that is not finite";
                return "";
            },
            [](const VisibleFacesEvent& e) -> std::string {
                if (e.distances.size() != e.faces.size())
                    return count_mismatch("distances", e.distances.size(), "faces", e.faces.size());
                return "";
            },
            [](const auto&) { return std::string(); },
        },
        event);
}

template <class E> bool enum_in_range(E value) { return static_cast<std::size_t>(value) < enum_names<E>().size(); }

}  // namespace

std::string StreamChecker::check_ref(std::string_view field, Ref ref, long long value, std::uint64_t made_now) const {
    auto name = [&] { return std::string(field) + ": "; };
    switch (ref) {
        case Ref::None: return "";
        case Ref::PointOrNone:
            if (value == -1) return "";
            [[fallthrough]];
        case Ref::Point:
            if (value < 0 || static_cast<std::uint64_t>(value) >= points_)
                return name() + std::to_string(value) + " is not a point index (the stream has " +
                       std::to_string(points_) + " points)";
            return "";
        case Ref::FaceOrNone:
            if (value == -1) return "";
            [[fallthrough]];
        case Ref::Face:
            if (value < 0 || static_cast<std::uint64_t>(value) >= made_)
                return name() + std::to_string(value) + " was never made (" + std::to_string(made_) + " face ids so far)";
            return "";
        case Ref::NewFace:
            if (value < 0 || static_cast<std::uint64_t>(value) >= made_now)
                return name() + "new face " + std::to_string(value) + " is out of order (ids are 0, 1, 2, ... as faces " +
                       "are made; " + std::to_string(made_now) + " made with this event)";
            return "";
    }
    return "";
}

std::string StreamChecker::check(const Event& event) {
    // Faces this event makes come first: a new face may be named by the event's other fields.
    std::uint64_t made_now = made_;
    if (const auto* c = std::get_if<FacesCreatedEvent>(&event)) made_now += c->faces.size();
    std::string problem;
    std::visit([&](const auto& e) {
        for_each_field(e, [&](std::string_view name, const auto& value, Ref ref) {
            if (!problem.empty()) return;
            using V = std::remove_cvref_t<decltype(value)>;
            if constexpr (std::is_same_v<V, int>) {
                problem = check_ref(name, ref, value, made_now);
            } else if constexpr (std::is_enum_v<V>) {
                if (!enum_in_range(value)) problem = std::string(name) + ": " + std::to_string(static_cast<int>(value)) +
                                                     " is out of range";
            } else if constexpr (std::is_same_v<V, std::span<const int>>) {
                for (int v : value)
                    if (problem = check_ref(name, ref, v, made_now); !problem.empty()) return;
            } else if constexpr (std::is_same_v<V, std::span<const HorizonEdge>>) {
                for (const HorizonEdge& h : value)
                    for_each_field(h, [&](std::string_view sub, const auto& x, Ref r) {
                        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(x)>, int>)
                            if (problem.empty()) problem = check_ref(std::string(name) + "." + std::string(sub), r, x, made_now);
                    });
            }
        });
    }, event);
    if (problem.empty()) problem = shape(event);
    if (!problem.empty()) return problem;
    if (const auto* c = std::get_if<FacesCreatedEvent>(&event))  // exactly the next ids: one face an id
        for (std::size_t i = 0; i < c->faces.size(); ++i)
            if (static_cast<std::uint64_t>(c->faces[i]) != made_ + i)
                return "faces: new face " + std::to_string(c->faces[i]) + " is out of order (ids are 0, 1, 2, ... as " +
                       "faces are made: the next is " + std::to_string(made_ + i) + ")";
    if (const auto* a = std::get_if<PointsAddedEvent>(&event)) {
        for (std::size_t i = 0; i < a->points.size(); ++i)
            if (a->points[i] < 0 || static_cast<std::size_t>(a->points[i]) != points_ + i)
                return "points: added point " + std::to_string(a->points[i]) + " is not the next free index " +
                       std::to_string(points_ + i);
        points_ += a->points.size();
    }
    made_ = made_now;
    return "";
}

}  // namespace hullscope
