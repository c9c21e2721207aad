// `hullscope render FILE|TRACE`: frames of a run drawn to PNG files with no display.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class RenderCommand : public Command {
public:
    explicit RenderCommand(CLI::App& app);  // adds the `render` subcommand and its options to app
    ~RenderCommand() override;

    // After app.parse(): opens the run, renders, writes the PNGs, prints one JSON line a file;
    // returns the exit code (exit_codes.hpp; 1 also when --compare finds the picture differs
    // from its golden), having said why on standard error.
    int run() const override;

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
