// `hullscope gen`: reproducible point sets written in the qhull/rbox format.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class GenCommand : public Command {
public:
    explicit GenCommand(CLI::App& app);  // adds the `gen` subcommand and its options to app
    ~GenCommand() override;

    // After app.parse(): checks the options, writes the points; returns the exit code (0 done,
    // 1 the output could not be written, 2 bad usage), having printed why on standard error.
    int run() const override;

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
