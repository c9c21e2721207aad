#include "event_codec.hpp"

#include <bit>
#include <string>
#include <type_traits>

#include "hullscope/event_fields.hpp"
#include "hullscope/planes.hpp"

namespace hullscope::codec {

using trace_bytes::In;
using trace_bytes::Out;

Plane predicted_plane(std::span<const Vec3> points, std::span<const int> polygon, int dropped_axis) {
    auto at = [&](std::size_t i) {
        const int v = polygon[i];
        return v >= 0 && static_cast<std::size_t>(v) < points.size() ? points[static_cast<std::size_t>(v)] : Vec3{};
    };
    if (polygon.size() == 2) return edge_plane(at(0), at(1), dropped_axis < 0 ? 2 : dropped_axis);
    if (polygon.size() == 3) return triangle_plane(at(0), at(1), at(2));
    if (polygon.size() < 2) return {};
    for (int v : polygon)
        if (v < 0 || static_cast<std::size_t>(v) >= points.size()) return {};
    Vec3 c{};
    const Vec3 n = polygon_area_vector(points, polygon, &c);
    const double len = length(n);
    const Vec3 normal = len > 0 ? n * (1.0 / len) : Vec3{};
    return {normal, dot(normal, c)};
}

namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

template <class T> constexpr bool has_polygons = requires(const T& e) { e.sizes; e.vertices; e.planes; };

}  // namespace

void Encoder::event(Out& o, const Event& event) {
    o.u8(static_cast<std::uint8_t>(event_info(event).tag));
    std::visit([&](const auto& e) {
        using T = std::remove_cvref_t<decltype(e)>;
        for_each_field(e, [&](std::string_view, const auto& value, Ref) {
            using V = std::remove_cvref_t<decltype(value)>;
            if constexpr (std::is_same_v<V, int>) {
                o.varint(value);
            } else if constexpr (std::is_same_v<V, double>) {
                o.f64(value);
            } else if constexpr (std::is_enum_v<V>) {
                o.u8(static_cast<std::uint8_t>(value));
            } else if constexpr (std::is_same_v<V, Vec3>) {
                o.f64(value.x), o.f64(value.y), o.f64(value.z);
            } else if constexpr (std::is_same_v<V, std::span<const int>>) {
                o.uvarint(value.size());
                std::int64_t prev = 0;
                for (int x : value) o.varint(static_cast<std::int64_t>(x) - prev), prev = x;
            } else if constexpr (std::is_same_v<V, std::span<const double>>) {
                o.uvarint(value.size());
                for (double x : value) o.f64(x);
            } else if constexpr (std::is_same_v<V, std::span<const Vec3>>) {
                o.uvarint(value.size());
                for (const Vec3& p : value) o.f64(p.x), o.f64(p.y), o.f64(p.z);
            } else if constexpr (std::is_same_v<V, std::span<const Plane>>) {
                o.uvarint(value.size());
                if constexpr (has_polygons<T>) {
                    for_each_polygon(e, [&](std::size_t i, std::span<const int> polygon) {
                        const Plane guess = predicted_plane(points_, polygon, dropped_axis_);
                        const Plane& p = value[i];
                        o.uvarint(bits(p.normal.x) ^ bits(guess.normal.x));
                        o.uvarint(bits(p.normal.y) ^ bits(guess.normal.y));
                        o.uvarint(bits(p.normal.z) ^ bits(guess.normal.z));
                        o.uvarint(bits(p.offset) ^ bits(guess.offset));
                    });
                }
            } else if constexpr (std::is_same_v<V, std::span<const HorizonEdge>>) {
                o.uvarint(value.size());
                HorizonEdge prev{0, 0, 0, 0, 0};
                for (const HorizonEdge& h : value) {
                    o.varint(static_cast<std::int64_t>(h.tail) - prev.tail);
                    o.varint(static_cast<std::int64_t>(h.head) - prev.head);
                    o.varint(static_cast<std::int64_t>(h.inside) - prev.inside);
                    o.varint(static_cast<std::int64_t>(h.outside) - prev.outside);
                    o.f64(h.outside_distance);
                    prev = h;
                }
            } else if constexpr (std::is_same_v<V, std::string_view>) {
                o.uvarint(value.size());
                o.bytes.append(value);
            } else {
                static_assert(sizeof(V) == 0, "a field type the codec does not know");
            }
        });
    }, event);
    if (const auto* d = std::get_if<DimensionEvent>(&event)) dropped_axis_ = d->dropped_axis;
}

template <class T> std::vector<T>& Decoder::scratch(std::size_t i) {
    auto& pool = [&]() -> std::vector<std::vector<T>>& {
        if constexpr (std::is_same_v<T, int>) return ints_;
        else if constexpr (std::is_same_v<T, double>) return doubles_;
        else if constexpr (std::is_same_v<T, Plane>) return planes_;
        else if constexpr (std::is_same_v<T, HorizonEdge>) return edges_;
        else return vecs_;
    }();
    if (pool.size() <= i) pool.resize(i + 1);
    return pool[i];
}

void Decoder::event(In& in, EventLog& log) {
    const std::size_t start = in.pos();
    const std::uint8_t tag = in.u8("event type");
    int index = -1;
    const auto infos = event_infos();
    for (std::size_t i = 0; i < infos.size(); ++i)
        if (static_cast<std::uint8_t>(infos[i].tag) == tag) index = static_cast<int>(i);
    if (index < 0) in.fail(start, in.where + "unknown event type " + std::to_string(tag));
    // Appended apart: GCC 12 warns falsely (-Wrestrict) on "(" + string.
    in.where += '(';
    in.where += infos[static_cast<std::size_t>(index)].name;
    in.where += "): ";
    std::size_t spans = 0;  // the scratch arrays in use, by type
    with_event_type(static_cast<std::size_t>(index), [&](auto e) {
        using T = decltype(e);
        for_each_field(e, [&](std::string_view name, auto& value, Ref) {
            using V = std::remove_cvref_t<decltype(value)>;
            const std::string what(name);
            if constexpr (std::is_same_v<V, int>) {
                value = in.delta(0, what.c_str());
            } else if constexpr (std::is_same_v<V, double>) {
                value = in.f64(what.c_str());
            } else if constexpr (std::is_enum_v<V>) {
                value = static_cast<V>(in.u8(what.c_str()));
            } else if constexpr (std::is_same_v<V, Vec3>) {
                value.x = in.f64(what.c_str()), value.y = in.f64(what.c_str()), value.z = in.f64(what.c_str());
            } else if constexpr (std::is_same_v<V, std::span<const int>>) {
                std::vector<int>& out = scratch<int>(spans++);
                out.resize(in.vcount(1, what.c_str()));
                int prev = 0;
                for (int& x : out) prev = x = in.delta(prev, what.c_str());
                value = out;
            } else if constexpr (std::is_same_v<V, std::span<const double>>) {
                std::vector<double>& out = scratch<double>(spans++);
                out.resize(in.vcount(8, what.c_str()));
                for (double& x : out) x = in.f64(what.c_str());
                value = out;
            } else if constexpr (std::is_same_v<V, std::span<const Vec3>>) {
                std::vector<Vec3>& out = scratch<Vec3>(spans++);
                out.resize(in.vcount(24, what.c_str()));
                for (Vec3& p : out) p.x = in.f64(what.c_str()), p.y = in.f64(what.c_str()), p.z = in.f64(what.c_str());
                value = out;
            } else if constexpr (std::is_same_v<V, std::span<const Plane>>) {
                std::vector<Plane>& out = scratch<Plane>(spans++);
                out.resize(in.vcount(4, what.c_str()));
                if constexpr (has_polygons<T>) {
                    if (out.size() != e.sizes.size())
                        in.fail(start, in.where + "planes: " + std::to_string(out.size()) + " for " +
                                           std::to_string(e.sizes.size()) + " polygons");
                    for_each_polygon(e, [&](std::size_t i, std::span<const int> polygon) {
                        const Plane guess = predicted_plane(points_, polygon, dropped_axis_);
                        auto read = [&](double predicted) {
                            return std::bit_cast<double>(in.uvarint(what.c_str()) ^ bits(predicted));
                        };
                        out[i].normal.x = read(guess.normal.x);
                        out[i].normal.y = read(guess.normal.y);
                        out[i].normal.z = read(guess.normal.z);
                        out[i].offset = read(guess.offset);
                    });
                }
                value = out;
            } else if constexpr (std::is_same_v<V, std::span<const HorizonEdge>>) {
                std::vector<HorizonEdge>& out = scratch<HorizonEdge>(spans++);
                out.resize(in.vcount(12, what.c_str()));
                HorizonEdge prev{0, 0, 0, 0, 0};
                for (HorizonEdge& h : out) {
                    h.tail = in.delta(prev.tail, "tail");
                    h.head = in.delta(prev.head, "head");
                    h.inside = in.delta(prev.inside, "inside");
                    h.outside = in.delta(prev.outside, "outside");
                    h.outside_distance = in.f64("outside_distance");
                    prev = h;
                }
                value = out;
            } else if constexpr (std::is_same_v<V, std::string_view>) {
                const std::size_t n = in.vcount(1, what.c_str());
                const std::string_view bytes = in.bytes(n, what.c_str());
                text_.assign(bytes.begin(), bytes.end());
                value = std::string_view(text_.data(), text_.size());
            }
        });
        const Event event = e;
        if (std::string problem = checker_.check(event); !problem.empty()) in.fail(start, in.where + problem);
        if (const auto* d = std::get_if<DimensionEvent>(&event)) dropped_axis_ = d->dropped_axis;
        log.on_event(event);
    });
}

}  // namespace hullscope::codec
