// Walking an event's field table (events.hpp): what every generic consumer of the stream is
// made from (the binary codec, the JSON writer and reader, the checks on reading, EventLog).
#pragma once

#include <span>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "hullscope/events.hpp"

namespace hullscope {

// Calls fn(name, member, ref) for each field of `e` in table order; `member` is a reference
// to the field in `e` (const when `e` is).
template <class T, class Fn> void for_each_field(T& e, Fn&& fn) {
    using Plain = std::remove_const_t<T>;
    std::apply([&](const auto&... f) { (fn(f.name, e.*(f.member), f.ref), ...); }, Plain::fields());
}

// Calls fn(T{}) with a value-initialised event of the type at alternative `index` of Event;
// false when there is none.
template <class Fn> bool with_event_type(std::size_t index, Fn&& fn) {
    bool found = false;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        ((I == index ? (fn(std::variant_alternative_t<I, Event>{}), found = true) : false), ...);
    }(std::make_index_sequence<kEventTypeCount>{});
    return found;
}

// Calls fn(i, polygon) for each face i of an event with polygons (sizes and vertices), every i:
// a polygon that would run past the vertices is given empty (readers check the shapes; the
// trace codec must still visit every face, a consumer skips an empty one).
template <class E, class Fn> void for_each_polygon(const E& e, Fn&& fn) {
    std::size_t offset = 0;
    for (std::size_t i = 0; i < e.sizes.size(); ++i) {
        const auto size = static_cast<std::size_t>(e.sizes[i] > 0 ? e.sizes[i] : 0);
        const std::size_t n = offset + size <= e.vertices.size() ? size : 0;
        fn(i, e.vertices.subspan(offset, n));
        offset += n;
    }
}

template <class T> struct is_span : std::false_type {};
template <class T> struct is_span<std::span<const T>> : std::true_type {
    using element = T;
};
template <class T> inline constexpr bool is_span_v = is_span<T>::value;

}  // namespace hullscope
