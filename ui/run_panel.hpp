// The Run tab: what to build (the demo, a file, a generator and its parameters), the
// tolerance and vertex limit, a re-run; the run's facts and its outside-distance curve; and
// "reduce this input", run in the background.
#pragma once

#include <string>

#include "input_reducer.hpp"
#include "session.hpp"

namespace hullscope::ui {

class RunPanel {
public:
    explicit RunPanel(RunRequest first) : settings_(std::move(first)) {}
    void draw(Session& s);
    // Takes what a run newly installed changes (the settings it was made with, its curve), and
    // a finished reduction, opened in place of the run.
    void poll(Session& s);
    bool busy() const { return reducer_.busy(); }

private:
    void rerun(Session& s);
    void reduce_section(Session& s);
    void outside_plot(const Session& s);

    RunRequest settings_;        // the tab's edits
    std::size_t seen_serial_ = 0;
    OutsideCurve outside_curve_;  // of the run shown
    InputReducer reducer_;
    reduce::PredicateChoice reduce_choice_;
    std::string reducing_name_;   // the run being reduced, for the result's name
    std::string reduce_summary_;  // what the last reduction found, shown while its run is
};

}  // namespace hullscope::ui
