// `hullscope gen`: reproducible point sets written in the qhull/rbox format.
#pragma once

#include <memory>

namespace CLI {
class App;
}

namespace hullscope::cli {

class GenCommand {
public:
    explicit GenCommand(CLI::App& app);  // adds the `gen` subcommand and its options to app
    ~GenCommand();
    GenCommand(const GenCommand&) = delete;
    GenCommand& operator=(const GenCommand&) = delete;

    bool parsed() const;  // `gen` was given on the command line
    // After app.parse(): checks the options, writes the points; returns the exit code (0 done,
    // 1 the output could not be written, 2 bad usage), having printed why on standard error.
    int run() const;

private:
    struct Options;
    CLI::App* sub_;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
