// Reading the events of trace formats 1 and 2, said again in the format-3 vocabulary. Internal
// to src/io.
#pragma once

#include <cstdint>
#include <span>

#include "hullscope/events.hpp"
#include "hullscope/vec3.hpp"
#include "trace_bytes.hpp"

namespace hullscope::legacy {

// Reads `count` events of `format_version` (1 or 2) from `in`, each checked as those formats
// were, and appends their format-3 equivalents to `log`. Throws ReadError.
void decode_events(trace_bytes::In& in, std::uint64_t count, std::uint32_t format_version,
                   std::span<const Vec3> points, EventLog& log);

}  // namespace hullscope::legacy
