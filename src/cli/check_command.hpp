// `hullscope check RUN`: whether a run's event stream makes sense as a hull, step by step
// (stream_check.hpp): any program's JSON-lines stream, a trace, or a point file's build.
#pragma once

#include <memory>

namespace CLI {
class App;
}

namespace hullscope::cli {

class CheckCommand {
public:
    explicit CheckCommand(CLI::App& app);  // adds the `check` subcommand and its options to app
    ~CheckCommand();
    CheckCommand(const CheckCommand&) = delete;
    CheckCommand& operator=(const CheckCommand&) = delete;

    bool parsed() const;
    // After app.parse(): reads and judges the run, prints one JSON line; returns the exit code
    // (exit_codes.hpp: 1 when the stream contradicts itself, leaves the hull unsound or stops
    // before it is done), having said what and where on standard error.
    int run() const;

private:
    struct Options;
    CLI::App* sub_;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
