// The one number syntax every reader and option accepts: decimal, an optional sign ('+' too),
// digits with an optional point and exponent ("12", "-0.5", "+1e-300", "6.02E23"), or the words
// inf and nan; no hexadecimal, no spaces, nothing after the number. Each caller then says which
// values it takes (finite, positive, whole, in a range) in a message of its own.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace hullscope {

// The value, nothing when `text` is not a number. A magnitude beyond the largest double is an
// infinity; one below the smallest is the nearest subnormal or zero.
std::optional<double> parse_real(std::string_view text);

// A whole number: digits ("1000") or a number whose value is whole ("1e6"), in
// [-2^63, 2^63); nothing otherwise.
std::optional<std::int64_t> parse_whole(std::string_view text);

// A whole number from 0 to 2^64 - 1, digits only (a seed keeps every bit).
std::optional<std::uint64_t> parse_unsigned(std::string_view text);

}  // namespace hullscope
