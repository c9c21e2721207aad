// The event stream as JSON: one object an event, each with a "type" field.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "hullscope/events.hpp"

namespace hullscope {

nlohmann::json event_to_json(const Event& event);

}  // namespace hullscope
