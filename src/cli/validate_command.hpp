// `hullscope validate HULL`: the seed's properties of a convex hull checked on any hull
// (hull_properties.hpp): ours, a compact one, or a user's OFF or OBJ.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class ValidateCommand : public Command {
public:
    explicit ValidateCommand(CLI::App& app);  // adds the `validate` subcommand and its options to app
    ~ValidateCommand() override;

    int run() const override;  // after app.parse(): the exit code (exit_codes.hpp)

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
