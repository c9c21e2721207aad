// Option values, read by the one number parser (hullscope/numbers.hpp) and checked, shared by
// the subcommands: each check gives "" when the value is fine, else the sentence that follows
// the option's name. CLI11's own conversion is not used for numbers: it reads hexadecimal and
// refuses subnormals, where the point readers do the opposite.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "hullscope/numbers.hpp"

namespace hullscope::cli {

// " >= 0", " from 0.25 to 10000", or nothing for the whole line (bounds at infinity).
inline std::string range_text(double lo, double hi) {
    auto text = [](double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.15g", v);
        return std::string(buf);
    };
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (lo == -inf && hi == inf) return "";
    if (hi == inf) return " >= " + text(lo);
    if (lo == -inf) return " <= " + text(hi);
    return " from " + text(lo) + " to " + text(hi);
}

// A finite number in [lo, hi] (either may be infinite: no bound).
inline std::string check_real(const std::string& text, double lo, double hi, double* out = nullptr) {
    const std::optional<double> v = parse_real(text);
    if (!v) return "'" + text + "' is not a number";
    if (!std::isfinite(*v) || *v < lo || *v > hi)
        return "must be a finite number" + range_text(lo, hi) + ", not '" + text + "'";
    if (out) *out = *v;
    return "";
}

// A whole number in [lo, hi] ("1e6" counts as whole).
inline std::string check_whole(const std::string& text, std::int64_t lo, std::int64_t hi,
                               std::int64_t* out = nullptr) {
    const std::optional<std::int64_t> v = parse_whole(text);
    if (!v || *v < lo || *v > hi)
        return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
               ", not '" + text + "'";
    if (out) *out = *v;
    return "";
}

// A seed: every 64-bit value.
inline std::string check_seed(const std::string& text, std::uint64_t* out = nullptr) {
    const std::optional<std::uint64_t> v = parse_unsigned(text);
    if (!v) return "must be a whole number from 0 to 18446744073709551615, not '" + text + "'";
    if (out) *out = *v;
    return "";
}

// --eps: a finite number >= 0 (0 keeps the tolerance derived from the data).
inline std::string check_eps(const std::string& text) {
    return check_real(text, 0, std::numeric_limits<double>::infinity());
}

// Numeric options stored straight into a variable, read and checked as above.
inline CLI::Option* add_real_option(CLI::App* app, const std::string& name, double& value, const std::string& help,
                                    double lo, double hi = std::numeric_limits<double>::infinity()) {
    return app->add_option_function<std::string>(name, [&value](const std::string& s) { value = *parse_real(s); }, help)
        ->check(CLI::Validator([lo, hi](const std::string& s) { return check_real(s, lo, hi); }, ""));
}

template <class Whole>
CLI::Option* add_whole_option(CLI::App* app, const std::string& name, Whole& value, const std::string& help,
                              std::int64_t lo, std::int64_t hi) {
    return app->add_option_function<std::string>(
                  name, [&value](const std::string& s) { value = static_cast<Whole>(*parse_whole(s)); }, help)
        ->check(CLI::Validator([lo, hi](const std::string& s) { return check_whole(s, lo, hi); }, ""));
}

inline CLI::Option* add_seed_option(CLI::App* app, const std::string& name, std::uint64_t& value, const std::string& help) {
    return app->add_option_function<std::string>(name, [&value](const std::string& s) { value = *parse_unsigned(s); }, help)
        ->check(CLI::Validator([](const std::string& s) { return check_seed(s); }, ""));
}

// --eps on every command that builds.
inline CLI::Option* add_eps_option(CLI::App* app, double& value, const std::string& help) {
    return add_real_option(app, "--eps", value, help, 0)->option_text("E");
}

struct Size {
    int w = 0, h = 0;
};

// "WxH" with each side from min_w (min_h) to 8192; nothing when the text is not that.
inline std::optional<Size> parse_size(const std::string& text, int min_w, int min_h) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    std::int64_t w = 0, h = 0;
    if (!check_whole(text.substr(0, x), min_w, 8192, &w).empty() ||
        !check_whole(text.substr(x + 1), min_h, 8192, &h).empty())
        return std::nullopt;
    return Size{static_cast<int>(w), static_cast<int>(h)};
}

}  // namespace hullscope::cli
