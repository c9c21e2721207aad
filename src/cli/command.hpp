// What every subcommand is: its constructor adds it and its options to the app; after parsing
// it says whether the command line chose it, and run() does the work and returns the exit code
// (exit_codes.hpp), having said on standard error what went wrong. Each command's options live
// in its own .cpp (an Options struct behind a pointer), so this header and theirs stay light.
#pragma once

namespace CLI {
class App;
}

namespace hullscope::cli {

class Command {
public:
    virtual ~Command() = default;
    Command(const Command&) = delete;
    Command& operator=(const Command&) = delete;

    bool parsed() const;  // the command line named this subcommand
    virtual int run() const = 0;

protected:
    Command() = default;
    CLI::App* sub_ = nullptr;  // set by the constructor: app.add_subcommand(...)
};

}  // namespace hullscope::cli
