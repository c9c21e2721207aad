#include "timeline.hpp"

#include "inspect.hpp"

#include <algorithm>
#include <cctype>

namespace hullscope::ui {

namespace {

bool starts_iteration(const Event& e) {
    return std::holds_alternative<ExtremePointEvent>(e) || std::holds_alternative<DoneEvent>(e);
}

bool contains(std::span<const int> ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

std::size_t next_iteration_step(const Replay& replay, std::size_t step) {
    const EventLog::Events events = replay.events();
    for (std::size_t i = step; i < events.size(); ++i)  // event i leads to step i + 1 > step
        if (starts_iteration(events[i])) return i + 1;
    return replay.step_count() - 1;
}

std::size_t previous_iteration_step(const Replay& replay, std::size_t step) {
    const EventLog::Events events = replay.events();
    for (std::size_t k = std::min(step, events.size()); k-- > 1;)  // steps k < step
        if (starts_iteration(events[k - 1])) return k;
    return 0;
}

bool Breakpoints::empty() const {
    return std::none_of(types.begin(), types.end(), [](bool b) { return b; }) && points.empty() &&
           faces.empty() && iterations.empty() && !invalid;
}

std::string Breakpoints::hit(const Replay& replay, std::size_t step) const {
    if (step == 0 || step > replay.events().size()) return "";
    if (invalid && invalid_step && *invalid_step == step) return "the validator found a broken invariant";
    const Event& e = replay.events()[step - 1];
    if (types[e.index()]) return std::string(event_type_name(e));
    if (const auto* ep = std::get_if<ExtremePointEvent>(&e); ep && contains(iterations, ep->iteration))
        return "iteration " + std::to_string(ep->iteration);
    for (int p : points)
        if (std::string what = point_event_text(e, p); !what.empty()) return "point " + std::to_string(p) + ": " + what;
    for (int f : faces)
        if (std::string what = face_event_text(e, f); !what.empty()) return "face " + std::to_string(f) + ": " + what;
    return "";
}

std::optional<std::size_t> Breakpoints::next_hit(const Replay& replay, std::size_t from, std::size_t last) const {
    if (empty()) return std::nullopt;
    last = std::min(last, replay.step_count() - 1);
    for (std::size_t k = from + 1; k <= last; ++k)
        if (!hit(replay, k).empty()) return k;
    return std::nullopt;
}

void Player::set_speed(double steps_per_second) { speed_ = std::clamp(steps_per_second, 0.25, 10000.0); }

std::size_t Player::advance(double seconds) {
    if (!playing_) return 0;
    carry_ += std::max(0.0, seconds) * speed_;
    // A frame can be slow (a big step, a loaded machine): never more than half a second's worth.
    carry_ = std::min(carry_, std::max(1.0, speed_ * 0.5));
    const auto whole = static_cast<std::size_t>(carry_);
    carry_ -= static_cast<double>(whole);
    return whole;
}

std::vector<std::uint32_t> filter_events(const Replay& replay, const EventFilter& filter) {
    const std::string needle = lower(filter.search);
    std::vector<std::uint32_t> out;
    const EventLog::Events events = replay.events();
    for (std::size_t i = 0; i < events.size(); ++i) {
        const Event& e = events[i];
        if (!filter.types[e.index()]) continue;
        if (!needle.empty() && lower(event_type_name(e)).find(needle) == std::string::npos &&
            lower(describe_event(e)).find(needle) == std::string::npos)
            continue;
        out.push_back(static_cast<std::uint32_t>(i));
    }
    return out;
}

std::string event_label(const Event& event) {
    std::string s(event_type_name(event));
    if (const auto* m = std::get_if<MergeEvent>(&event)) s += " (" + std::string(merge_reason_name(m->reason)) + ")";
    return s;
}

bool checked_far_enough(const Event& next, int checked) {
    return !std::holds_alternative<DoneEvent>(next) && iteration_of(next) <= checked;
}

}  // namespace hullscope::ui
