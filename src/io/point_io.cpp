#include "hullscope/point_io.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

namespace hullscope {

namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& problem) {
    throw ReadError(source + ":" + std::to_string(line) + ": " + problem);
}

// A token as it can be shown in a message: shortened, with unprintable bytes escaped, so a
// binary file gives a readable sentence.
std::string quoted(std::string_view token) {
    constexpr std::size_t kMax = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
        unsigned char c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    if (token.size() > kMax) out += "...";
    return out + "'";
}

// A table, not a chain of compares: this test runs once per byte of input.
constexpr auto kSeparators = [] {
    std::array<bool, 256> t{};
    for (unsigned char c : {' ', '\t', ',', '\r', '\v', '\f'}) t[c] = true;
    return t;
}();

bool is_separator(char c) { return kSeparators[static_cast<unsigned char>(c)]; }

// Physical lines with '#' comments cut off; blank ones are skipped, numbers count them all.
class Lines {
public:
    explicit Lines(std::string_view text) : rest_(text) {}

    // The next line holding anything but separators; false at the end.
    bool next(std::string_view& line, int& number) {
        while (!rest_.empty()) {
            std::size_t end = rest_.find('\n');
            std::string_view raw = rest_.substr(0, end);
            rest_ = end == std::string_view::npos ? std::string_view{} : rest_.substr(end + 1);
            ++number_;
            if (std::size_t hash = raw.find('#'); hash != std::string_view::npos)
                raw = raw.substr(0, hash);
            if (std::any_of(raw.begin(), raw.end(), [](char c) { return !is_separator(c); })) {
                line = raw;
                number = number_;
                return true;
            }
        }
        return false;
    }

private:
    std::string_view rest_;
    int number_ = 0;
};

// Splits a line at separators, at most `max` tokens kept; returns the total count.
int split(std::string_view line, std::string_view* tokens, int max) {
    int n = 0;
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && is_separator(line[i])) ++i;
        if (i == line.size()) return n;
        std::size_t start = i;
        while (i < line.size() && !is_separator(line[i])) ++i;
        if (n < max) tokens[n] = line.substr(start, i - start);
        ++n;
    }
}

double parse_coordinate(std::string_view token, int index, const std::string& source, int line) {
    std::string_view digits = token;
    // from_chars refuses a leading '+', which people do write.
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+')
        digits.remove_prefix(1);
    double value = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (end != digits.data() + digits.size() || (ec != std::errc{} && ec != std::errc::result_out_of_range))
        fail(source, line, quoted(token) + " is not a number");
    if (ec == std::errc::result_out_of_range) {
        // Either overflow (an error) or underflow to a subnormal or zero (fine): strtod tells.
        std::string copy(digits);
        value = std::strtod(copy.c_str(), nullptr);
    }
    if (!std::isfinite(value))
        fail(source, line, "coordinate " + std::to_string(index + 1) + " is " + quoted(token) +
                               ": not finite");
    return value;
}

bool parse_integer(std::string_view token, long long& value) {
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc{} && end == token.data() + token.size();
}

bool is_number(std::string_view token) {
    double value = 0;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return end == token.data() + token.size() && ec != std::errc::invalid_argument;
}

std::string plural(long long n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Reads the coordinates of one line into c[0..2] and returns how many tokens it holds (those past
// the third are counted, not read). The common case, a clean number, takes one from_chars call;
// anything else goes the slow way, which throws the right message.
int read_line(std::string_view line, double* c, const std::string& source, int number) {
    const char* p = line.data();
    const char* end = p + line.size();
    int n = 0;
    while (true) {
        while (p != end && is_separator(*p)) ++p;
        if (p == end) return n;
        if (n < 3) {
            auto [stop, ec] = std::from_chars(p, end, c[n]);
            if (ec == std::errc{} && (stop == end || is_separator(*stop)) && std::isfinite(c[n])) {
                p = stop;
                ++n;
                continue;
            }
        }
        const char* start = p;
        while (p != end && !is_separator(*p)) ++p;
        if (n < 3) c[n] = parse_coordinate({start, static_cast<std::size_t>(p - start)}, n, source, number);
        ++n;
    }
}

// Every point must take at least "0 0\n": bounds what a header may make us reserve.
std::size_t reserve_bound(std::size_t bytes, int dim) { return bytes / (2 * static_cast<std::size_t>(dim)); }

PointSet parse_qhull(Lines& lines, std::string_view header, int header_line, std::size_t bytes,
                     const std::string& source) {
    PointSet set;
    set.source = source;
    std::string_view tokens[1];
    split(header, tokens, 1);
    long long dim = 0;
    parse_integer(tokens[0], dim);
    if (dim != 2 && dim != 3)
        fail(source, header_line, "dimension " + std::to_string(dim) +
                                      " is not supported (expected 2 or 3)");
    set.dimension = static_cast<int>(dim);

    std::string_view line;
    int count_line = 0;
    if (!lines.next(line, count_line))
        fail(source, header_line, "the point count is missing after the dimension");
    long long count = -1;
    if (split(line, tokens, 1) != 1 || !parse_integer(tokens[0], count) || count < 0)
        fail(source, count_line, "expected the point count after the dimension on line " +
                                     std::to_string(header_line) + ", found " + quoted(line));

    set.points.reserve(std::min(static_cast<std::size_t>(count), reserve_bound(bytes, set.dimension)));
    int number = 0;
    while (lines.next(line, number)) {
        if (static_cast<long long>(set.points.size()) == count) {
            // Count the rest too, so the message says how far off the header is.
            long long held = count + 1;
            int ignored = 0;
            while (lines.next(line, ignored)) ++held;
            fail(source, number, "header says " + plural(count, "point") + " but the file holds " +
                                     std::to_string(held));
        }
        double c[3] = {0, 0, 0};
        int n = read_line(line, c, source, number);
        if (n != set.dimension)
            fail(source, number, "expected " + plural(set.dimension, "coordinate") + ", found " +
                                     std::to_string(n));
        set.points.push_back({c[0], c[1], c[2]});
    }
    if (static_cast<long long>(set.points.size()) != count)
        fail(source, count_line, "header says " + plural(count, "point") + " but the file holds " +
                                     std::to_string(set.points.size()));
    return set;
}

PointSet parse_plain(Lines& lines, std::string_view first, int first_line, std::size_t bytes,
                     const std::string& source) {
    PointSet set;
    set.source = source;
    double c[3] = {0, 0, 0};
    int dim = read_line(first, c, source, first_line);
    if (dim != 2 && dim != 3)
        fail(source, first_line, "expected 2 or 3 coordinates, found " + std::to_string(dim));
    set.dimension = dim;
    // The first line's length is a fair guess at every line's.
    set.points.reserve(std::min<std::size_t>(bytes / (first.size() + 1) + 1, 1 << 24));
    set.points.push_back({c[0], c[1], c[2]});

    std::string_view line;
    int number = 0;
    while (lines.next(line, number)) {
        c[2] = 0;
        int n = read_line(line, c, source, number);
        if (n != dim)
            fail(source, number, "found " + plural(n, "coordinate") + " but line " +
                                     std::to_string(first_line) + " has " + std::to_string(dim));
        set.points.push_back({c[0], c[1], c[2]});
    }
    return set;
}

// The whole input in one buffer; `size_hint` (the file's size, when known) saves regrowing it.
std::string read_all(std::FILE* file, const std::string& source, std::size_t size_hint = 0) {
    std::string data;
    std::size_t used = 0;
    data.resize(std::max<std::size_t>(size_hint + 1, 1 << 16));
    while (true) {
        used += std::fread(data.data() + used, 1, data.size() - used, file);
        if (used < data.size()) break;
        data.resize(data.size() * 2);
    }
    if (std::ferror(file)) {
        int err = errno;
        throw ReadError(source + ": cannot read: " + std::strerror(err));
    }
    data.resize(used);
    return data;
}

}  // namespace

PointSet parse_points(std::string_view text, const std::string& source) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
    if (text.empty()) throw ReadError(source + ": the input is empty");

    Lines lines(text);
    std::string_view first;
    int first_line = 0;
    if (!lines.next(first, first_line))
        throw ReadError(source + ": no points, only comments and blank lines");

    // A qhull header is a lone integer (the dimension), or one followed by a comment as rbox
    // writes it ("3 rbox 1000 D3"); a plain point line is all numbers.
    std::string_view tokens[2];
    int n = split(first, tokens, 2);
    long long dim = 0;
    if (parse_integer(tokens[0], dim) && (n == 1 || !is_number(tokens[1])))
        return parse_qhull(lines, first, first_line, text.size(), source);
    return parse_plain(lines, first, first_line, text.size(), source);
}

PointSet read_points(const std::string& path) {
    if (path == "-") return parse_points(read_all(stdin, "<stdin>"), "<stdin>");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) {
        int err = errno;
        throw ReadError(path + ": cannot open: " + std::strerror(err));
    }
    std::error_code ec;
    std::uintmax_t size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    return parse_points(read_all(file.get(), path, ec ? 0 : static_cast<std::size_t>(size)), path);
}

}  // namespace hullscope
