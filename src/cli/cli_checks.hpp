// Option checks shared by the subcommands, as CLI11 validators: "" when the value is fine,
// else the sentence CLI11 prints after the option's name.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace hullscope::cli {

// --eps: a finite number >= 0 (0 keeps the tolerance derived from the data).
inline std::string check_eps(const std::string& text) {
    double v = 0;
    try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) return "'" + text + "' is not a number";
    } catch (const std::exception&) {
        return "'" + text + "' is not a number";
    }
    if (!std::isfinite(v) || v < 0) return "must be a finite number >= 0, not '" + text + "'";
    return "";
}

}  // namespace hullscope::cli
