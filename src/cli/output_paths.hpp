// Names of the files a command writes many of: one per step, one per piece.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>

namespace hullscope::cli {

// "shot.png", 12 of 340: "shot-012.png" (zero-padded to the digits of `last`; 0: none).
inline std::string numbered(const std::string& out, std::size_t k, std::size_t last) {
    const std::string digits = std::to_string(last);
    std::string n = std::to_string(k);
    n.insert(0, digits.size() - std::min(digits.size(), n.size()), '0');
    const std::size_t dot = out.rfind('.');
    const std::size_t slash = out.rfind('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return out + "-" + n;
    return out.substr(0, dot) + "-" + n + out.substr(dot);
}

}  // namespace hullscope::cli
