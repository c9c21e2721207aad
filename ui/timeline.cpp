#include "timeline.hpp"

#include "inspect.hpp"

#include "hullscope/iterations.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace hullscope::ui {

namespace {

// A stage of the algorithm begins (an iteration, the finish) or the run ends.
bool starts_iteration(const Event& e) {
    if (const auto* s = std::get_if<StageEvent>(&e)) return s->kind != StageKind::Setup;
    return std::holds_alternative<DoneEvent>(e);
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

std::optional<Granularity> granularity_named(std::string_view name) {
    for (std::size_t i = 0; i < std::size(kGranularityNames); ++i)
        if (name == kGranularityNames[i]) return static_cast<Granularity>(i);
    return std::nullopt;
}

std::size_t step_by_granularity(const Replay& replay, std::size_t step, Granularity g, int direction) {
    if (g == Granularity::Iterations)
        return direction > 0 ? next_iteration_step(replay, step) : previous_iteration_step(replay, step);
    const std::size_t last = replay.step_count() - 1;
    if (g == Granularity::Events) return direction > 0 ? std::min(step + 1, last) : step - (step > 0);
    const EventLog::Events events = replay.events();
    const auto decision = [&](std::size_t k) {  // step k >= 1, led to by event k - 1
        const Event& e = events[k - 1];
        return event_info(e).layer == Layer::Decision || std::holds_alternative<DoneEvent>(e);
    };
    if (direction > 0) {
        for (std::size_t k = step + 1; k <= last; ++k)
            if (decision(k)) return k;
        return last;
    }
    for (std::size_t k = std::min(step, last + 1); k-- > 1;)
        if (decision(k)) return k;
    return 0;
}

OutsideCurve outside_curve(const Replay& replay) {
    OutsideCurve curve;
    for (const IterationStart& it : iteration_starts(replay.log(), replay.points().size())) {
        curve.distance.push_back(static_cast<float>(it.distance));
        curve.vertices.push_back(it.vertices);
        curve.steps.push_back(it.extreme_step);
    }
    return curve;
}

std::size_t OutsideCurve::begun_by(std::size_t step) const {
    return static_cast<std::size_t>(std::upper_bound(steps.begin(), steps.end(), step) - steps.begin());
}

bool Breakpoints::empty() const {
    return std::none_of(types.begin(), types.end(), [](bool b) { return b; }) && points.empty() &&
           faces.empty() && iterations.empty() && !invalid;
}

std::string Breakpoints::hit(const Replay& replay, std::size_t step) const {
    if (step == 0 || step > replay.events().size()) return "";
    if (invalid && invalid_step && *invalid_step == step) return "the validator found a broken invariant";
    const Event& e = replay.events()[step - 1];
    const int dimension = replay.state().dimension();
    if (types[e.index()]) return std::string(event_type_name(e, dimension));
    if (const auto* st = std::get_if<StageEvent>(&e);
        st && st->kind == StageKind::Iteration && contains(iterations, st->number))
        return "iteration " + std::to_string(st->number);
    const double tolerance = replay.state().tolerance();
    for (int p : points)
        if (std::string what = point_event_text(e, p, tolerance, nullptr, 3, dimension); !what.empty()) return "point " + std::to_string(p) + ": " + what;
    for (int f : faces)
        if (std::string what = face_event_text(e, f, tolerance, dimension); !what.empty())
            return (dimension == 2 ? "edge " : "face ") + std::to_string(f) + ": " + what;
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
    const int dimension = replay.state().dimension();
    for (std::size_t i = 0; i < events.size(); ++i) {
        const Event& e = events[i];
        if (!filter.types[e.index()]) continue;
        if (!needle.empty() && lower(event_type_name(e, dimension)).find(needle) == std::string::npos &&
            lower(describe_event(e, dimension)).find(needle) == std::string::npos)
            continue;
        out.push_back(static_cast<std::uint32_t>(i));
    }
    return out;
}

std::string event_label(const Event& event, int dimension) {
    std::string s(event_type_name(event, dimension));
    if (const auto* m = std::get_if<MergeEvent>(&event)) s += " (" + std::string(enum_name(m->reason)) + ")";
    if (const auto* st = std::get_if<StageEvent>(&event)) s += " (" + stage_name(*st) + ")";
    return s;
}

bool checked_far_enough(const Replay& replay, int checked) {
    const std::size_t next = replay.step();  // the event that leads to the next step
    if (next >= replay.events().size()) return true;
    const Event& e = replay.events()[next];
    if (std::holds_alternative<DoneEvent>(e)) return false;
    if (const auto* st = std::get_if<StageEvent>(&e)) return st->kind != StageKind::Finish && st->number <= checked;
    return replay.state().iteration() <= checked;
}

}  // namespace hullscope::ui
