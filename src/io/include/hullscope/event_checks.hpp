// The checks every reader of an event stream makes as it reads (the trace decoder, the JSON-lines
// reader), made from the events' field tables, so that no input can crash what applies it:
// indices in range (points; faces made so far; new faces numbered 0, 1, 2, ... as they are made),
// array lengths that agree, enumerations and small fields in range. Whether the stream makes
// sense as a hull (a face deleted twice, a horizon that is not a loop, a hull gone concave) is
// for `hullscope check` (stream_check.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hullscope/events.hpp"

namespace hullscope {

class StreamChecker {
public:
    explicit StreamChecker(std::size_t points) : points_(points) {}

    // "" when `event` may be applied after those checked before it, and then takes it into
    // account (faces it makes, points it adds); else the problem, starting with the field's
    // name ("faces: 12 was never made (10 face ids so far)").
    std::string check(const Event& event);

    std::size_t points() const { return points_; }
    std::uint64_t faces_made() const { return made_; }

private:
    std::string check_ref(std::string_view field, Ref ref, long long value, std::uint64_t made_now) const;
    std::size_t points_;
    std::uint64_t made_ = 0;  // face ids so far: 0 .. made_ - 1
};

}  // namespace hullscope
