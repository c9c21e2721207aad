// `hullscope view [FILE|TRACE|-]`: the interactive viewer (ui/), and what `hullscope` with no
// arguments opens.
#pragma once

#include <memory>

namespace CLI {
class App;
}

namespace hullscope::cli {

class ViewCommand {
public:
    explicit ViewCommand(CLI::App& app);  // adds the `view` subcommand and its options to app
    ~ViewCommand();
    ViewCommand(const ViewCommand&) = delete;
    ViewCommand& operator=(const ViewCommand&) = delete;

    bool parsed() const;  // `view` was given on the command line
    // After app.parse() (or with none, for the demo): opens the window and runs until it is
    // closed; returns the exit code (0 closed, 1 failed, 2 bad usage, 5 no display).
    int run() const;

private:
    struct Options;
    CLI::App* sub_;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
