// `hullscope trace FILE --out run.trace`: build FILE's hull with every event recorded and
// write the run (input, options, events) as a trace file (src/io trace_io.hpp) for replay.
#pragma once

#include <memory>

namespace CLI {
class App;
}

namespace hullscope::cli {

class TraceCommand {
public:
    explicit TraceCommand(CLI::App& app);  // adds the `trace` subcommand and its options to app
    ~TraceCommand();
    TraceCommand(const TraceCommand&) = delete;
    TraceCommand& operator=(const TraceCommand&) = delete;

    bool parsed() const;  // `trace` was given on the command line
    // After app.parse(): reads FILE, builds, writes the trace, prints one JSON line; returns the
    // exit code (0 done, 1 the trace could not be written, 3 unreadable input, 4 no hull: the
    // trace is still written, so that a failed run can be replayed), having said why on
    // standard error.
    int run() const;

private:
    struct Options;
    CLI::App* sub_;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
