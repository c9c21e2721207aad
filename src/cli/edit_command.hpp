// `hullscope edit POINTS --script edits.txt`: a hull edited in place (editable_hull.hpp) by a
// script of adds, removals, moves, merges and a final split or fracture.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class EditCommand : public Command {
public:
    explicit EditCommand(CLI::App& app);  // adds the `edit` subcommand and its options to app
    ~EditCommand() override;

    int run() const override;  // after app.parse(): the exit code (exit_codes.hpp)

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
