// The event list: every event of the run, filtered by type and a search, the current one kept
// in view; a click goes to its step.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "session.hpp"

namespace hullscope::ui {

class EventList {
public:
    void draw(Session& s);

private:
    EventFilter filter_;
    std::optional<EventFilter> applied_filter_;  // the filter filtered_ was made with
    std::size_t filtered_serial_ = 0;            // and the run
    std::vector<std::uint32_t> filtered_;
};

}  // namespace hullscope::ui
