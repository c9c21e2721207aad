#include "hullscope/numbers.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace hullscope {

namespace {

// from_chars refuses a leading '+', which people do write; a sign after it is still refused.
std::string_view without_plus(std::string_view text) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
    return text;
}

}  // namespace

std::optional<double> parse_real(std::string_view text) {
    const std::string_view digits = without_plus(text);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (end != digits.data() + digits.size() || digits.empty()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) {
        // Overflow or underflow: strtod rounds either way, to an infinity or a subnormal or zero.
        const std::string copy(digits);
        return std::strtod(copy.c_str(), nullptr);
    }
    if (ec != std::errc{}) return std::nullopt;
    return value;
}

std::optional<std::int64_t> parse_whole(std::string_view text) {
    const std::string_view digits = without_plus(text);
    std::int64_t whole = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), whole);
    if (ec == std::errc{} && end == digits.data() + digits.size() && !digits.empty()) return whole;
    const std::optional<double> real = parse_real(text);
    // 2^63 is exactly representable; everything below it that is whole converts exactly.
    if (!real || !std::isfinite(*real) || *real != std::floor(*real) || *real >= 0x1p63 || *real < -0x1p63)
        return std::nullopt;
    return static_cast<std::int64_t>(*real);
}

std::optional<std::uint64_t> parse_unsigned(std::string_view text) {
    const std::string_view digits = without_plus(text);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc{} || end != digits.data() + digits.size() || digits.empty()) return std::nullopt;
    return value;
}

}  // namespace hullscope
