// What the viewer's timeline does, apart from drawing it: where the next iteration starts, which
// steps a breakpoint stops at, how far play moves in a frame, which events the list shows.
// Knows the replay and the events only; no GL, no ImGui, no window.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/replay.hpp"

namespace hullscope::ui {

// The step at which the iteration after (or before) `step`'s starts: the step just after a stage
// event (an iteration's, the finish's; or the done event, or the last step when none is left);
// and back, the start of the iteration under way, or of the previous one when `step` is already
// at a start.
std::size_t next_iteration_step(const Replay& replay, std::size_t step);
std::size_t previous_iteration_step(const Replay& replay, std::size_t step);

// How far a step on (a key, a clicker, a tick of play) goes: a lecture wants the algorithm's
// decisions, not its bookkeeping.
enum class Granularity {
    Events,      // every event
    Decisions,   // the decisions only: the simplex search, each extreme point, visible set,
                 // horizon, merge and inverted face, and the end (mutations are passed over)
    Iterations,  // the start of each iteration
};
inline constexpr const char* kGranularityNames[] = {"events", "decisions", "iterations"};
std::optional<Granularity> granularity_named(std::string_view name);
// The step `direction` (+1 or -1) units of `g` from `step`: the next (previous) step whose
// event is of the granularity; the last step (0) when none is left that way.
std::size_t step_by_granularity(const Replay& replay, std::size_t step, Granularity g, int direction);

// How far the farthest outside point lay above its face as each iteration began (its extreme
// point's distance), against the hull's vertices then: a greedy run's error curve, from which a
// vertex limit can be chosen by eye.
struct OutsideCurve {
    std::vector<float> distance;  // one an iteration, in order
    std::vector<int> vertices;    // the hull's vertices when it began
    std::vector<std::size_t> steps;  // the step its extreme point event leads to
    // Iterations begun by `step` (the extreme point events at or before it).
    std::size_t begun_by(std::size_t step) const;
};
OutsideCurve outside_curve(const Replay& replay);

struct Breakpoints {
    std::array<bool, kEventTypeCount> types{};  // by Event alternative (event_infos())
    // Points and faces: at every event of their history in the inspector (point_event_text,
    // face_event_text): a point in the simplex, EP, apex, reassigned, discarded, coplanar, no
    // longer a vertex; a face made, giving EP, seeing it, on the horizon, merging, inverted,
    // deleted.
    std::vector<int> points;
    std::vector<int> faces;
    std::vector<int> iterations;  // when the iteration starts (its stage event)
    bool invalid = false;         // at the first step the validator finds an invariant broken
    std::optional<std::size_t> invalid_step;  // that step, once a check of the run found one

    bool empty() const;
    // Why arriving at `step` stops play ("merge", "point 17: assigned to face 40", ...), or "" to go on.
    std::string hit(const Replay& replay, std::size_t step) const;
    // The first step after `from` (at most `last`) that hit() stops at, if any.
    std::optional<std::size_t> next_hit(const Replay& replay, std::size_t from, std::size_t last) const;
};

// While the background check for `invalid` runs, play stays behind it: whether it may apply the
// replay's next event, the check having found iterations 0..checked whole (-1: none yet). An
// event of a later iteration waits, and the finish waits for the whole check.
bool checked_far_enough(const Replay& replay, int checked);

// Play: a speed in steps a second, and the fraction of a step carried between frames.
class Player {
public:
    bool playing() const { return playing_; }
    void play() { playing_ = true, carry_ = 0; }
    void pause() { playing_ = false, carry_ = 0; }
    double speed() const { return speed_; }
    void set_speed(double steps_per_second);  // clamped to [0.25, 10000]
    // Whole steps to take for `seconds` of play; at most half a second's worth at once.
    std::size_t advance(double seconds);

private:
    bool playing_ = false;
    double speed_ = 20;
    double carry_ = 0;
};

// The events the list shows: those of the chosen types whose type or one-line description
// contains the search text (case-insensitive), as event indices.
struct EventFilter {
    std::array<bool, kEventTypeCount> types;  // shown types
    std::string search;
    EventFilter() { types.fill(true); }
    bool operator==(const EventFilter&) const = default;
};
std::vector<std::uint32_t> filter_events(const Replay& replay, const EventFilter& filter);

// "merge (coplanar)": the event's type in the words of a run of `dimension`, and its reason for
// merges.
std::string event_label(const Event& event, int dimension = 3);

}  // namespace hullscope::ui
