// `hullscope view [FILE|TRACE|-]`: the interactive viewer (ui/), and what `hullscope` with no
// arguments opens.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class ViewCommand : public Command {
public:
    explicit ViewCommand(CLI::App& app);  // adds the `view` subcommand and its options to app
    ~ViewCommand() override;

    // After app.parse() (or with none, for the demo): opens the window and runs until it is
    // closed; returns the exit code (0 closed, 1 failed, 2 bad usage, 5 no display).
    int run() const override;

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
