// Option checks shared by the subcommands, as CLI11 validators: "" when the value is fine,
// else the sentence CLI11 prints after the option's name.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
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

struct Size {
    int w = 0, h = 0;
};

// "WxH" with each side from min_w (min_h) to 8192; nothing when the text is not that.
inline std::optional<Size> parse_size(const std::string& text, int min_w, int min_h) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    Size s;
    auto a = std::from_chars(text.data(), text.data() + x, s.w);
    auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), s.h);
    if (a.ec != std::errc() || a.ptr != text.data() + x || b.ec != std::errc() ||
        b.ptr != text.data() + text.size())
        return std::nullopt;
    if (s.w < min_w || s.h < min_h || s.w > 8192 || s.h > 8192) return std::nullopt;
    return s;
}

}  // namespace hullscope::cli
