// Numbers and counts as the captions, the event list and the inspector write them.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace hullscope {

// printf's %.<digits>g: "2e-15", "1.15", "0.333".
inline std::string number_text(double v, int digits = 3) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

// "1 face", "3 faces".
inline std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace hullscope
