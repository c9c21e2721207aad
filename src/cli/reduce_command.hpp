// `hullscope reduce IN --out MIN`: a failing point set shrunk to a small one that still fails
// (src/reduce), by one of four predicates: a broken invariant of hullscope's build, a build
// status, a difference from Qhull's hull, or a command of the user's.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class ReduceCommand : public Command {
public:
    explicit ReduceCommand(CLI::App& app);  // adds the `reduce` subcommand and its options to app
    ~ReduceCommand() override;

    // After app.parse(): reads IN, checks that it fails, reduces it, writes MIN, prints one
    // JSON line; returns the exit code (0 done, 1 MIN not written or interrupted, 2 bad usage
    // or an input that does not fail, 3 unreadable input), having said why on standard error.
    int run() const override;

    struct Options;  // the option values, in reduce_command.cpp

private:
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
