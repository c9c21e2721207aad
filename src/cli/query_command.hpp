// `hullscope query HULL --point x,y,z --ray ox,oy,oz,dx,dy,dz`: the point and ray tests of a
// kept hull (hull_queries.hpp), one JSON line an answer.
#pragma once

#include <memory>

#include "command.hpp"

namespace hullscope::cli {

class QueryCommand : public Command {
public:
    explicit QueryCommand(CLI::App& app);  // adds the `query` subcommand and its options to app
    ~QueryCommand() override;

    int run() const override;  // after app.parse(): the exit code (exit_codes.hpp)

private:
    struct Options;
    std::unique_ptr<Options> o_;
};

}  // namespace hullscope::cli
