#include "command.hpp"

#include <CLI/CLI.hpp>

namespace hullscope::cli {

bool Command::parsed() const { return sub_ && sub_->parsed(); }

}  // namespace hullscope::cli
