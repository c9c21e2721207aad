// The bytes of trace files: little-endian fields appended to a string (Out), read back with
// every count checked against the bytes left before anything is allocated (In), and the CRC-32
// a trace ends with. Internal to src/io.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hullscope/point_io.hpp"  // ReadError

namespace hullscope::trace_bytes {

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32), table-driven: trace_crc32. crc32_update
// carries it over bytes given in pieces: crc32(a + b) == crc32_update(crc32(a), b).
inline constexpr std::uint32_t kCrcPolynomial = 0xEDB88320u;

inline std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = c & 1 ? kCrcPolynomial ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    std::uint32_t c = crc ^ 0xFFFFFFFFu;
    for (unsigned char b : bytes) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

inline std::uint32_t crc32(std::string_view bytes) { return crc32_update(0, bytes); }

// The CRC of a followed by b, from crc32(a), crc32(b) and b's length, by arithmetic on the
// polynomials modulo the CRC's (in its reflected order, the top bit the constant term):
// crc(a b) = crc(a) x^(8 |b|) + crc(b), since the CRC is linear and the pre- and post-inversions
// cancel between the two. Lets the trace writer fix the event count at the end without reading
// the file again.
inline std::uint32_t multiply_mod(std::uint32_t a, std::uint32_t b) {
    std::uint32_t product = 0;
    for (std::uint32_t bit = 0x80000000u; bit != 0; bit >>= 1) {
        if (a & bit) product ^= b;
        b = b & 1 ? (b >> 1) ^ kCrcPolynomial : b >> 1;
    }
    return product;
}

inline std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t length_b) {
    std::uint32_t power = 0x80000000u;   // x^0
    std::uint32_t square = 0x00800000u;  // x^8: one byte
    for (std::uint64_t n = length_b; n != 0; n >>= 1) {
        if (n & 1) power = multiply_mod(power, square);
        square = multiply_mod(square, square);
    }
    return multiply_mod(power, crc_a) ^ crc_b;
}

class Out {
public:
    std::string bytes;

    void u8(std::uint8_t v) { bytes.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    }
    void i32(int v) { u32(static_cast<std::uint32_t>(v)); }
    void u64(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    // Zigzag LEB128: small magnitudes in few bytes (1 byte for -64..63).
    void varint(std::int64_t v) {
        std::uint64_t z = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
        while (z >= 0x80) {
            bytes.push_back(static_cast<char>((z & 0x7F) | 0x80));
            z >>= 7;
        }
        bytes.push_back(static_cast<char>(z));
    }
    // LEB128 without the zigzag, for counts and lengths.
    void uvarint(std::uint64_t z) {
        while (z >= 0x80) {
            bytes.push_back(static_cast<char>((z & 0x7F) | 0x80));
            z >>= 7;
        }
        bytes.push_back(static_cast<char>(z));
    }
};

class In {
public:
    In(std::string_view data, const std::string& source) : data_(data), source_(source) {}

    [[noreturn]] void fail(std::size_t at, const std::string& problem) const {
        throw ReadError(source_ + ": byte " + std::to_string(at) + ": " + problem);
    }
    // The current event, for messages ("event 17 (merge): ...").
    std::string where;

    std::size_t pos() const { return pos_; }
    std::size_t left() const { return data_.size() - pos_; }
    std::string_view consumed() const { return data_.substr(0, pos_); }

    // The checks stay in the loops, their messages out of them: reading a big trace is a
    // few calls a byte.
    void need(std::size_t bytes, const char* what) const {
        if (left() < bytes) [[unlikely]] truncated(bytes, what);
    }
    [[noreturn, gnu::noinline, gnu::cold]] void truncated(std::size_t bytes, const char* what) const {
        fail(pos_, "truncated: " + where + std::string(what) + " needs " + std::to_string(bytes) +
                       " bytes but " + std::to_string(left()) + " are left");
    }
    std::uint8_t u8(const char* what) {
        need(1, what);
        return static_cast<std::uint8_t>(data_[pos_++]);
    }
    std::uint32_t u32(const char* what) {
        need(4, what);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<std::uint8_t>(data_[pos_ + i])) << (8 * i);
        pos_ += 4;
        return v;
    }
    int i32(const char* what) { return static_cast<int>(u32(what)); }
    std::uint64_t u64(const char* what) {
        need(8, what);
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<std::uint8_t>(data_[pos_ + i])) << (8 * i);
        pos_ += 8;
        return v;
    }
    double f64(const char* what) { return std::bit_cast<double>(u64(what)); }

    // An array's count, checked against the bytes left before anything is allocated.
    std::size_t count(std::size_t element_bytes, const char* what) {
        const std::size_t at = pos_;
        const std::uint32_t n = u32(what);
        if (static_cast<std::uint64_t>(n) * element_bytes > left())
            fail(at, "truncated: " + where + std::string(what) + " has count " + std::to_string(n) + " (" +
                         std::to_string(static_cast<std::uint64_t>(n) * element_bytes) + " bytes) but " +
                         std::to_string(left()) + " bytes are left");
        return n;
    }
    // A zigzag LEB128 difference from `prev`, the result a 32-bit int.
    int delta(int prev, const char* what) {
        const std::size_t at = pos_;
        std::uint64_t z = 0;
        for (int shift = 0;; shift += 7) {
            const std::uint8_t b = u8(what);
            if (shift == 35 || (shift == 28 && (b & 0x60) != 0)) [[unlikely]]  // beyond 33 bits
                out_of_range(at, what, "a number longer than 5 bytes");
            z |= std::uint64_t(b & 0x7F) << shift;
            if (!(b & 0x80)) break;
        }
        const std::int64_t d = static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
        const std::int64_t v = prev + d;
        if (v < INT32_MIN || v > INT32_MAX) [[unlikely]]
            out_of_range(at, what, "value " + std::to_string(v) + " is out of the 32-bit range");
        return static_cast<int>(v);
    }
    [[noreturn, gnu::noinline, gnu::cold]] void out_of_range(std::size_t at, const char* what, const std::string& why) const {
        fail(at, where + std::string(what) + ": " + why);
    }
    // An unsigned LEB128 of at most 10 bytes (counts, lengths, the bits of a plane's XOR).
    std::uint64_t uvarint(const char* what) {
        const std::size_t at = pos_;
        std::uint64_t z = 0;
        for (int shift = 0;; shift += 7) {
            const std::uint8_t b = u8(what);
            if (shift == 63 && (b & 0x7E) != 0) [[unlikely]] out_of_range(at, what, "a number longer than 64 bits");
            z |= std::uint64_t(b & 0x7F) << shift;
            if (!(b & 0x80)) break;
            if (shift == 63) [[unlikely]] out_of_range(at, what, "a number longer than 10 bytes");
        }
        return z;
    }
    // A count of elements of at least `element_bytes` each, as a uvarint, checked against the
    // bytes left before anything is allocated.
    std::size_t vcount(std::size_t element_bytes, const char* what) {
        const std::size_t at = pos_;
        const std::uint64_t n = uvarint(what);
        if (n > left() / (element_bytes ? element_bytes : 1))
            fail(at, "truncated: " + where + std::string(what) + " has count " + std::to_string(n) + " but " +
                         std::to_string(left()) + " bytes are left");
        return static_cast<std::size_t>(n);
    }
    std::string_view bytes(std::size_t n, const char* what) {
        need(n, what);
        const std::string_view v = data_.substr(pos_, n);
        pos_ += n;
        return v;
    }
    void ints(std::vector<int>& out, const char* what) {
        const std::size_t n = count(1, what);  // each value takes at least one byte
        out.resize(n);
        int prev = 0;
        for (std::size_t i = 0; i < n; ++i) prev = out[i] = delta(prev, what);
    }
    void doubles(std::vector<double>& out, const char* what) {
        const std::size_t n = count(8, what);
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = f64(what);
    }

private:
    std::string_view data_;
    const std::string& source_;
    std::size_t pos_ = 0;
};

}  // namespace hullscope::trace_bytes
