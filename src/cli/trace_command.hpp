// `hullscope trace FILE --out run.trace`: build FILE's hull with every event recorded and
// write the run (input, options, events) as a trace file (src/io trace_io.hpp) for replay.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class TraceCommand : public Command {
public:
    explicit TraceCommand(CLI::App& app);  // adds the `trace` subcommand and its options to app
    ~TraceCommand() override;

    // After app.parse(): reads FILE, builds, writes the trace, prints one JSON line; returns the
    // exit code (0 done, 1 the trace could not be written, 3 unreadable input, 4 no hull: the
    // trace is still written, so that a failed run can be replayed), having said why on
    // standard error.
    int run() const override;

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
