// `hullscope check RUN`: whether a run's event stream makes sense as a hull, step by step
// (stream_check.hpp): any program's JSON-lines stream, a trace, or a point file's build.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class CheckCommand : public Command {
public:
    explicit CheckCommand(CLI::App& app);  // adds the `check` subcommand and its options to app
    ~CheckCommand() override;

    // After app.parse(): reads and judges the run, prints one JSON line; returns the exit code
    // (exit_codes.hpp: 1 when the stream contradicts itself, leaves the hull unsound or stops
    // before it is done), having said what and where on standard error.
    int run() const override;

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
