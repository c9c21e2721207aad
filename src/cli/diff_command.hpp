// `hullscope diff A [B]`: two runs compared event by event (run_diff.hpp), then their final
// hulls; or one run's final hull against Qhull's.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class DiffCommand : public Command {
public:
    explicit DiffCommand(CLI::App& app);  // adds the `diff` subcommand and its options to app
    ~DiffCommand() override;

    int run() const override;  // after app.parse(): the exit code (exit_codes.hpp)

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
