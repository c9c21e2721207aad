#include "hullscope/point_io.hpp"
#include "hullscope/numbers.hpp"

#include "byte_input.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <utility>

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

// The input's lines, read a piece at a time (byte_input.hpp): a line handed out stays valid
// until the next one is asked for, and only then are its bytes dropped.
class Lines {
public:
    explicit Lines(io::ByteInput& in, int lines_before = 0) : in_(in), number_(lines_before) {}

    // The next line holding anything but separators, with its '#' comment cut off; blank lines
    // are skipped, numbers count them all. False at the end.
    bool next(std::string_view& line, int& number) {
        std::string_view raw;
        while (next_raw(raw)) {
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

    // The next physical line as it is, without its '\n'; false at the end.
    bool next_raw(std::string_view& line) {
        in_.drop(held_);
        held_ = 0;
        for (std::size_t scanned = 0;;) {
            const std::string_view buffered = in_.buffered();
            const std::size_t end = buffered.find('\n', scanned);
            if (end != std::string_view::npos) {
                line = buffered.substr(0, end);
                held_ = end + 1;
                break;
            }
            scanned = buffered.size();
            if (!in_.want(scanned + 1)) {  // the last line, without a '\n' (want may move it)
                if (scanned == 0) return false;
                line = in_.buffered();
                held_ = line.size();
                break;
            }
        }
        ++number_;
        return true;
    }

    int number() const { return number_; }  // of the last line handed out
    // Drops the last line handed out: the input goes on after it.
    void release() {
        in_.drop(held_);
        held_ = 0;
    }

private:
    io::ByteInput& in_;
    std::size_t held_ = 0;  // bytes of the line handed out, not yet dropped
    int number_;
};

[[noreturn, gnu::cold]] void empty_field(const std::string& source, int line, bool at_end) {
    fail(source, line, at_end ? "an empty field (the line ends with a comma)"
                              : "an empty field (a comma with no number before it)");
}

// Skips the separators before a line's next token. A comma must follow a token: one at the
// start of the line, after another comma or at the end leaves a field empty ("0,,0,,0"), which
// would shift every column after it, so it is an error rather than a separator like the rest.
[[gnu::always_inline]] inline const char* skip_to_token(const char* p, const char* end, bool after_token,
                                                         const std::string& source, int line) {
    int commas = 0;
    for (; p != end && is_separator(*p); ++p) commas += *p == ',';
    if (commas != 0 && (commas > 1 || !after_token || p == end)) [[unlikely]]
        empty_field(source, line, commas == 1 && after_token);
    return p;
}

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

// A number as every reader and option accepts it (numbers.hpp); the caller judges its value.
double parse_number(std::string_view token, const std::string& source, int line) {
    const std::optional<double> value = parse_real(token);
    if (!value) fail(source, line, quoted(token) + " is not a number");
    return *value;
}

double parse_coordinate(std::string_view token, int index, const std::string& source, int line) {
    double value = parse_number(token, source, line);
    if (!std::isfinite(value))
        fail(source, line, "coordinate " + std::to_string(index + 1) + " is " + quoted(token) +
                               ": not finite");
    return value;
}

bool parse_integer(std::string_view token, long long& value) {
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc{} && end == token.data() + token.size();
}

bool is_number(std::string_view token) { return parse_real(token).has_value(); }

std::string plural(long long n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Reads the coordinates of one line into c[0..2] and returns how many tokens it holds. Tokens
// 4..`numbers` must be numbers too (a normal's nx ny nz: checked, then dropped); those past that
// are counted, not read. The common case, a clean number, takes one from_chars call; anything
// else goes the slow way, which throws the right message.
int read_line(std::string_view line, double* c, const std::string& source, int number, int numbers = 3) {
    const char* p = line.data();
    const char* end = p + line.size();
    int n = 0;
    while (true) {
        p = skip_to_token(p, end, n > 0, source, number);
        if (p == end) return n;
        if (n < 3) {
            auto [stop, ec] = std::from_chars(p, end, c[n]);
            if (ec == std::errc{} && (stop == end || is_separator(*stop)) && std::isfinite(c[n])) {
                p = stop;
                ++n;
                continue;
            }
        } else if (n < numbers) {
            double ignored = 0;
            auto [stop, ec] = std::from_chars(p, end, ignored);
            if (ec == std::errc{} && (stop == end || is_separator(*stop)) && std::isfinite(ignored)) {
                p = stop;
                ++n;
                continue;
            }
        }
        const char* start = p;
        while (p != end && !is_separator(*p)) ++p;
        std::string_view token{start, static_cast<std::size_t>(p - start)};
        if (n < 3)
            c[n] = parse_coordinate(token, n, source, number);
        else if (n < numbers && !std::isfinite(parse_number(token, source, number)))
            fail(source, number, "normal component " + std::to_string(n - 2) + " is " + quoted(token) + ": not finite");
        ++n;
    }
}

// Every point must take at least "0 0\n": bounds what a header may make us reserve.
// `bytes` is the input's size where it is known beforehand, else 0: nothing is reserved from a
// header's counts then, and the points grow as they come.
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
    // Six numbers a line are a point and its normal (CGAL's .xyz and .pwn): the point is kept.
    int columns = read_line(first, c, source, first_line, 6);
    if (columns != 2 && columns != 3 && columns != 6)
        fail(source, first_line, "expected 2 or 3 coordinates, or 6 numbers (x y z and a normal), found " +
                                     std::to_string(columns));
    set.dimension = columns == 2 ? 2 : 3;
    // The first line's length is a fair guess at every line's.
    set.points.reserve(std::min<std::size_t>(bytes / (first.size() + 1) + 1, 1 << 24));
    set.points.push_back({c[0], c[1], c[2]});

    std::string_view line;
    int number = 0;
    if (columns == 6) {
        while (lines.next(line, number)) {
            int n = read_line(line, c, source, number, 6);
            if (n != 6)
                fail(source, number, "found " + plural(n, "number") + " but line " + std::to_string(first_line) +
                                         " has 6 (x y z and a normal)");
            set.points.push_back({c[0], c[1], c[2]});
        }
        return set;
    }
    while (lines.next(line, number)) {
        c[2] = 0;
        int n = read_line(line, c, source, number);
        if (n != columns)
            fail(source, number, "found " + plural(n, "coordinate") + " but line " +
                                     std::to_string(first_line) + " has " + std::to_string(columns));
        set.points.push_back({c[0], c[1], c[2]});
    }
    return set;
}

[[noreturn]] void fail_at_byte(const std::string& source, std::size_t byte, const std::string& problem) {
    throw ReadError(source + ": byte " + std::to_string(byte) + ": " + problem);
}

// "1 vertex", "8 vertices": element names as the formats spell them.
std::string count_of(long long n, std::string_view name) {
    std::string word(name);
    if (n != 1) word = name == "vertex" ? "vertices" : word + "s";
    return std::to_string(n) + " " + word;
}

// The first token of a line, or "" when it has none.
std::string_view first_token(std::string_view line) {
    std::string_view tokens[1];
    return split(line, tokens, 1) ? tokens[0] : std::string_view{};
}

// ---- OFF --------------------------------------------------------------------------------------

// Geomview's OFF keyword: [ST][C][N][4][n]OFF (texture coordinates, colour, normal, 4-D,
// n-D). False when `token` is none; `dims` is set when the n prefix asks for a dimension line,
// `unsupported` names a variant that is recognised but refused.
bool off_keyword(std::string_view token, bool& dims, std::string& unsupported) {
    if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return false;
    std::string_view prefix = token.substr(0, token.size() - 3);
    if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    bool colour = false, normal = false;
    while (!prefix.empty() && (prefix[0] == 'C' || prefix[0] == 'N')) {
        bool& seen = prefix[0] == 'C' ? colour : normal;
        if (seen) return false;
        seen = true;
        prefix.remove_prefix(1);
    }
    dims = false;
    if (!prefix.empty() && prefix[0] == '4') {
        unsupported = quoted(token) + " (4-D vertices) is not supported";
        prefix.remove_prefix(1);
    }
    if (prefix == "n") {
        dims = true;
        prefix.remove_prefix(1);
    }
    return prefix.empty();
}

// Integers of an OFF header, read across lines as the format allows ("OFF 8 6 0" or "OFF" /
// "8 6 0"); `line` is where the last one came from.
class HeaderInts {
public:
    HeaderInts(Lines& lines, std::string_view rest, int line, const std::string& source)
        : lines_(lines), rest_(rest), line_(line), source_(source) {}

    long long next(const std::string& what) {
        while (!skip_separators())
            if (!lines_.next(rest_, line_)) fail(source_, line_, what + " is missing");
        return take(what);
    }

    // The next integer if this line has one more token, else -1.
    long long optional(const std::string& what) { return skip_separators() ? take(what) : -1; }

    void expect_end() {
        if (skip_separators())
            fail(source_, line_, "unexpected " + quoted(first_token(rest_)) + " after the counts");
    }

    int line() const { return line_; }

private:
    bool skip_separators() {
        while (!rest_.empty() && is_separator(rest_[0])) rest_.remove_prefix(1);
        return !rest_.empty();
    }

    long long take(const std::string& what) {
        std::size_t end = 0;
        while (end < rest_.size() && !is_separator(rest_[end])) ++end;
        std::string_view token = rest_.substr(0, end);
        rest_.remove_prefix(end);
        long long value = -1;
        if (!parse_integer(token, value) || value < 0)
            fail(source_, line_, "expected " + what + ", found " + quoted(token));
        return value;
    }

    Lines& lines_;
    std::string_view rest_;
    int line_;
    const std::string& source_;
};

// Header counts added without overflow: a sum past 2^63 - 1 stays there, and is written as
// "more than 9223372036854775806" (no file holds that many lines).
long long add_counts(long long a, long long b) {
    long long sum = 0;
    return __builtin_add_overflow(a, b, &sum) ? std::numeric_limits<long long>::max() : sum;
}

std::string lines_text(long long n) {
    if (n == std::numeric_limits<long long>::max()) return "more than " + std::to_string(n - 1) + " lines";
    return std::to_string(n) + " lines";
}

// Counts the lines `lines` still holds.
long long count_rest(Lines& lines) {
    long long held = 0;
    std::string_view line;
    int ignored = 0;
    while (lines.next(line, ignored)) ++held;
    return held;
}

PointSet parse_off(Lines& lines, std::string_view first, int first_line, std::size_t bytes,
                   const std::string& source) {
    std::string_view tokens[2];
    int n = split(first, tokens, 2);
    bool dims = false;
    std::string unsupported;
    if (!off_keyword(tokens[0], dims, unsupported))
        fail(source, first_line, "expected the OFF header ('OFF', 'COFF', 'NOFF', ...), found " +
                                     quoted(tokens[0]));
    if (!unsupported.empty()) fail(source, first_line, unsupported);
    if (n > 1 && tokens[1] == "BINARY")
        fail(source, first_line, "binary OFF ('" + std::string(tokens[0]) + " BINARY') is not supported");

    std::string_view after = first.substr(static_cast<std::size_t>(tokens[0].data() + tokens[0].size() - first.data()));
    HeaderInts header(lines, after, first_line, source);
    if (dims) {
        long long dim = header.next("the dimension after " + quoted(tokens[0]));
        if (dim != 3)
            fail(source, header.line(), "dimension " + std::to_string(dim) + " is not supported (expected 3)");
    }
    long long nv = header.next("the vertex count");
    int count_line = header.line();
    long long nf = header.next("the face count");
    header.optional("the edge count");  // often 0, sometimes left out; never used
    header.expect_end();

    PointSet set;
    set.source = source;
    set.points.reserve(std::min(static_cast<std::size_t>(nv), bytes / 6));  // "0 0 0\n" at least
    std::string_view line;
    int number = 0;
    for (long long i = 0; i < nv; ++i) {
        if (!lines.next(line, number))
            fail(source, count_line, "header says " + count_of(nv, "vertex") + " but the body holds " +
                                         std::to_string(i));
        double c[3] = {0, 0, 0};
        int k = read_line(line, c, source, number);
        if (k < 3) fail(source, number, "expected 3 coordinates, found " + std::to_string(k));
        set.points.push_back({c[0], c[1], c[2]});
    }
    // Faces are not read, but counted: a vertex count too large would read them as vertices.
    long long rest = count_rest(lines);
    if (nf == 0 && rest > 0)
        fail(source, count_line, "header says " + count_of(nv, "vertex") + " and no faces but the body holds " +
                                     lines_text(add_counts(nv, rest)));
    if (rest < nf)
        fail(source, count_line, "header says " + count_of(nv, "vertex") + " and " + count_of(nf, "face") +
                                     " (" + lines_text(add_counts(nv, nf)) + ") but the body holds " +
                                     std::to_string(add_counts(nv, rest)));
    return set;
}

// ---- OBJ --------------------------------------------------------------------------------------

// Statements that may open an OBJ file.
bool obj_statement(std::string_view token) {
    for (std::string_view s : {"v", "vt", "vn", "vp", "f", "l", "p", "o", "g", "s", "mtllib", "usemtl"})
        if (token == s) return true;
    return false;
}

PointSet parse_obj(Lines& lines, std::string_view first, int first_line, const std::string& source) {
    PointSet set;
    set.source = source;
    std::string_view line = first;
    int number = first_line;
    do {
        std::size_t i = 0;
        while (i < line.size() && is_separator(line[i])) ++i;
        if (i + 1 < line.size() && line[i] == 'v' && (line[i + 1] == ' ' || line[i + 1] == '\t')) {
            double c[3] = {0, 0, 0};
            int k = read_line(line.substr(i + 2), c, source, number);
            if (k < 3) fail(source, number, "a 'v' line needs 3 coordinates, found " + std::to_string(k));
            set.points.push_back({c[0], c[1], c[2]});  // a 4th (w) or colours are ignored
        }
    } while (lines.next(line, number));
    if (set.points.empty()) throw ReadError(source + ": no vertices (no 'v x y z' lines)");
    return set;
}

// ---- PLY --------------------------------------------------------------------------------------

enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

bool ply_type(std::string_view name, PlyType& type) {
    static constexpr std::pair<std::string_view, PlyType> kNames[] = {
        {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::Uint8},
        {"uint8", PlyType::Uint8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
        {"ushort", PlyType::Uint16}, {"uint16", PlyType::Uint16},   {"int", PlyType::Int32},
        {"int32", PlyType::Int32},   {"uint", PlyType::Uint32},     {"uint32", PlyType::Uint32},
        {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
        {"float64", PlyType::Float64}};
    for (auto [n, t] : kNames)
        if (n == name) {
            type = t;
            return true;
        }
    return false;
}

std::size_t ply_size(PlyType t) {
    switch (t) {
        case PlyType::Int8: case PlyType::Uint8: return 1;
        case PlyType::Int16: case PlyType::Uint16: return 2;
        case PlyType::Int32: case PlyType::Uint32: case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 0;
}

struct PlyProperty {
    std::string name;
    std::string type_name;
    PlyType type = PlyType::Float32;  // of the items, for a list
    bool list = false;
    PlyType count_type = PlyType::Uint8;
    int line = 0;
};

struct PlyElement {
    std::string name;
    long long count = 0;
    int line = 0;
    std::vector<PlyProperty> properties;
};

// Little-endian loads, byte by byte: correct on any host, one instruction on x86.
std::uint64_t load_le(const unsigned char* p, std::size_t size) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) v |= std::uint64_t{p[i]} << (8 * i);
    return v;
}

double load_float(const unsigned char* p, PlyType t) {
    if (t == PlyType::Float32) return std::bit_cast<float>(static_cast<std::uint32_t>(load_le(p, 4)));
    return std::bit_cast<double>(load_le(p, 8));
}

// A list count: any integer type; false when negative.
bool load_count(const unsigned char* p, PlyType t, std::uint64_t& count) {
    std::uint64_t raw = load_le(p, ply_size(t));
    std::int64_t value = 0;
    switch (t) {
        case PlyType::Int8: value = static_cast<std::int8_t>(raw); break;
        case PlyType::Int16: value = static_cast<std::int16_t>(raw); break;
        case PlyType::Int32: value = static_cast<std::int32_t>(raw); break;
        default: value = static_cast<std::int64_t>(raw); break;
    }
    count = static_cast<std::uint64_t>(value);
    return value >= 0;
}

class PlyReader {
public:
    PlyReader(io::ByteInput& in, const std::string& source) : in_(in), lines_(in), source_(source) {}

    PointSet read() {
        read_header();
        std::size_t v = vertex_element();
        PointSet set;
        set.source = source_;
        if (binary_)
            read_binary(v, set);
        else
            read_ascii(v, set);
        return set;
    }

private:
    // The next header line without its line end; false at the end of the data.
    bool header_line(std::string_view& line) {
        if (!lines_.next_raw(line)) return false;
        ++line_;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        return true;
    }

    void read_header() {
        std::string_view line;
        if (!header_line(line) || first_token(line) != "ply" || split(line, tokens_, 1) != 1)
            fail(source_, 1, "expected 'ply' on the first line, found " + quoted(line));
        bool format = false;
        while (true) {
            if (!header_line(line)) fail(source_, line_, "the header ends without an 'end_header' line");
            int n = split(line, tokens_, kTokens);
            if (n == 0) continue;
            std::string_view key = tokens_[0];
            if (key == "comment" || key == "obj_info") continue;
            if (key == "end_header") break;
            if (key == "format") {
                if (n != 3) fail(source_, line_, "expected 'format ascii 1.0', found " + quoted(line));
                if (tokens_[2] != "1.0")
                    fail(source_, line_, "PLY version " + quoted(tokens_[2]) + " is not supported (only 1.0)");
                if (tokens_[1] == "ascii") {
                    binary_ = false;
                } else if (tokens_[1] == "binary_little_endian") {
                    binary_ = true;
                } else if (tokens_[1] == "binary_big_endian") {
                    fail(source_, line_, "format binary_big_endian is not supported (only ascii and binary_little_endian)");
                } else {
                    fail(source_, line_, "unknown PLY format " + quoted(tokens_[1]));
                }
                format = true;
            } else if (key == "element") {
                PlyElement e;
                if (n != 3 || !parse_integer(tokens_[2], e.count) || e.count < 0)
                    fail(source_, line_, "expected 'element NAME COUNT', found " + quoted(line));
                e.name = tokens_[1];
                e.line = line_;
                elements_.push_back(std::move(e));
            } else if (key == "property") {
                if (elements_.empty()) fail(source_, line_, "a property before any element");
                PlyProperty p;
                p.line = line_;
                if (n >= 2 && tokens_[1] == "list") {
                    if (n != 5) fail(source_, line_, "expected 'property list COUNT_TYPE TYPE NAME', found " + quoted(line));
                    if (!ply_type(tokens_[2], p.count_type)) fail(source_, line_, "unknown property type " + quoted(tokens_[2]));
                    if (p.count_type == PlyType::Float32 || p.count_type == PlyType::Float64)
                        fail(source_, line_, "a list count of type " + quoted(tokens_[2]) + " (must be an integer type)");
                    p.list = true;
                    p.type_name = tokens_[3];
                    p.name = tokens_[4];
                } else {
                    if (n != 3) fail(source_, line_, "expected 'property TYPE NAME', found " + quoted(line));
                    p.type_name = tokens_[1];
                    p.name = tokens_[2];
                }
                if (!ply_type(p.type_name, p.type)) fail(source_, line_, "unknown property type " + quoted(std::string_view(p.type_name)));
                elements_.back().properties.push_back(std::move(p));
            } else {
                fail(source_, line_, "unknown PLY header line " + quoted(line));
            }
        }
        if (!format) fail(source_, line_, "the header has no 'format' line");
    }

    // Checks the vertex element and finds its x, y, z; returns its index.
    std::size_t vertex_element() {
        auto it = std::find_if(elements_.begin(), elements_.end(), [](const PlyElement& e) { return e.name == "vertex"; });
        if (it == elements_.end()) fail(source_, line_, "the header declares no 'vertex' element");
        const PlyElement& v = *it;
        const char* names[3] = {"x", "y", "z"};
        int found[3] = {-1, -1, -1};
        std::size_t offset = 0;
        for (std::size_t i = 0; i < v.properties.size(); ++i) {
            const PlyProperty& p = v.properties[i];
            if (p.list)
                fail(source_, p.line, "list property " + quoted(std::string_view(p.name)) + " in the vertex element is not supported");
            for (int k = 0; k < 3; ++k)
                if (p.name == names[k] && found[k] < 0) {
                    if (p.type != PlyType::Float32 && p.type != PlyType::Float64)
                        fail(source_, p.line, "vertex property " + quoted(std::string_view(p.name)) + " is " + quoted(std::string_view(p.type_name)) +
                                                  ": only float or double coordinates are supported");
                    found[k] = static_cast<int>(i);
                    xyz_offset_[k] = offset;
                    xyz_type_[k] = p.type;
                }
            offset += ply_size(p.type);
        }
        for (int k = 0; k < 3; ++k) {
            if (found[k] < 0)
                fail(source_, v.line, std::string("the vertex element has no '") + names[k] + "' property");
            xyz_column_[k] = found[k];
        }
        stride_ = offset;
        return static_cast<std::size_t>(it - elements_.begin());
    }

    // ---- binary

    // The input's whole size: known beforehand, or found where it ended.
    std::size_t total_size() const { return in_.size() ? *in_.size() : in_.offset() + in_.buffered().size(); }

    // Steps over element e's data, or says where it runs out.
    void skip_binary(const PlyElement& e) {
        bool lists = std::any_of(e.properties.begin(), e.properties.end(), [](const PlyProperty& p) { return p.list; });
        if (!lists) {
            std::size_t stride = 0;
            for (const PlyProperty& p : e.properties) stride += ply_size(p.type);
            const std::size_t start = in_.offset();
            if (in_.size()) check_fits(e, stride, start, *in_.size());
            const bool countable = stride == 0 || static_cast<std::uint64_t>(e.count) <= SIZE_MAX / stride;
            if (!countable || !in_.skip(static_cast<std::size_t>(e.count) * stride)) {
                in_.skip(SIZE_MAX);  // to the end, which the message names
                check_fits(e, stride, start, total_size());
            }
            return;
        }
        for (long long i = 0; i < e.count; ++i) {
            for (const PlyProperty& p : e.properties) {
                std::size_t need = ply_size(p.list ? p.count_type : p.type);
                if (!in_.want(need)) short_inside(e, i);
                if (p.list) {
                    std::uint64_t count = 0;
                    if (!load_count(reinterpret_cast<const unsigned char*>(in_.buffered().data()), p.count_type, count))
                        fail_at_byte(source_, in_.offset(), "a negative list count in " + e.name + " " + std::to_string(i + 1));
                    in_.drop(need);
                    std::size_t item = ply_size(p.type);
                    const std::size_t left = in_.size() ? *in_.size() - in_.offset() : SIZE_MAX;
                    if (count > left / item) short_inside(e, i);
                    need = static_cast<std::size_t>(count) * item;
                }
                if (!in_.skip(need)) short_inside(e, i);
            }
        }
    }

    [[noreturn]] void short_inside(const PlyElement& e, long long i) {
        const std::size_t size = total_size();
        fail_at_byte(source_, size, "binary body ends at byte " + std::to_string(size) + ", inside " +
                                        e.name + " " + std::to_string(i + 1) + " of " + std::to_string(e.count));
    }

    // Element e of fixed size `stride`, from byte `start`, fits in an input of `size` bytes, or
    // the error says by how much not.
    void check_fits(const PlyElement& e, std::size_t stride, std::size_t start, std::size_t size) {
        std::size_t left = size - start;
        if (stride == 0 || static_cast<std::uint64_t>(e.count) <= left / stride) return;
        std::string by = static_cast<std::uint64_t>(e.count) <= SIZE_MAX / stride
                             ? std::to_string(static_cast<std::size_t>(e.count) * stride - left) + " bytes"
                             : "far";
        fail_at_byte(source_, size, "binary body ends at byte " + std::to_string(size) + ", " + by +
                                        " short of " + count_of(e.count, e.name));
    }

    void read_binary(std::size_t v, PointSet& set) {
        lines_.release();  // the binary body starts after the header's last line
        for (std::size_t i = 0; i < v; ++i) skip_binary(elements_[i]);
        const PlyElement& e = elements_[v];
        const std::size_t start = in_.offset();
        // Before any allocation: a header cannot make us reserve more than the input holds.
        if (in_.size()) {
            check_fits(e, stride_, start, *in_.size());
            set.points.reserve(static_cast<std::size_t>(e.count));
        }
        for (long long i = 0; i < e.count; ++i) {
            if (!in_.want(stride_)) check_fits(e, stride_, start, total_size());
            const auto* record = reinterpret_cast<const unsigned char*>(in_.buffered().data());
            double c[3];
            for (int k = 0; k < 3; ++k) {
                c[k] = load_float(record + xyz_offset_[k], xyz_type_[k]);
                if (!std::isfinite(c[k]))
                    fail_at_byte(source_, in_.offset() + xyz_offset_[k],
                                 "vertex " + std::to_string(i + 1) + " coordinate " + std::to_string(k + 1) + " is " +
                                     (std::isnan(c[k]) ? "nan" : c[k] > 0 ? "inf" : "-inf") + ": not finite");
            }
            set.points.push_back({c[0], c[1], c[2]});
            in_.drop(stride_);
        }
        for (std::size_t i = v + 1; i < elements_.size(); ++i) skip_binary(elements_[i]);
    }

    // ---- ascii: one element instance a line

    void read_ascii(std::size_t v, PointSet& set) {
        Lines& lines = lines_;  // numbered on from the header's lines
        std::string_view line;
        int number = 0;
        for (std::size_t i = 0; i < v; ++i) {
            const PlyElement& e = elements_[i];
            for (long long k = 0; k < e.count; ++k)
                if (!lines.next(line, number))
                    fail(source_, e.line, "header says " + count_of(e.count, e.name) + " but the body holds " + std::to_string(k));
        }
        const PlyElement& e = elements_[v];
        std::vector<signed char> coordinate(e.properties.size(), -1);  // column -> 0, 1, 2 or none
        for (int k = 0; k < 3; ++k) coordinate[static_cast<std::size_t>(xyz_column_[k])] = static_cast<signed char>(k);
        int columns = static_cast<int>(e.properties.size());
        set.points.reserve(std::min(static_cast<std::size_t>(e.count), in_.size().value_or(0) / (2 * e.properties.size())));
        for (long long i = 0; i < e.count; ++i) {
            if (!lines.next(line, number))
                fail(source_, e.line, "header says " + count_of(e.count, e.name) + " but the body holds " + std::to_string(i));
            double c[3] = {0, 0, 0};
            int n = read_columns(line, coordinate.data(), columns, c, number);
            if (n != columns)
                fail(source_, number, "expected " + plural(columns, "value") + " (the vertex properties), found " +
                                          std::to_string(n));
            set.points.push_back({c[0], c[1], c[2]});
        }
        // Later elements are not read, but counted: a vertex count too large would take their lines.
        long long want = 0;
        std::string what;
        for (std::size_t i = v + 1; i < elements_.size(); ++i) {
            want = add_counts(want, elements_[i].count);
            what += (what.empty() ? "" : " and ") + count_of(elements_[i].count, elements_[i].name);
        }
        long long rest = count_rest(lines);
        if (want == 0 && rest > 0)
            fail(source_, e.line, "header says " + count_of(e.count, e.name) + " but the body holds " +
                                      lines_text(add_counts(e.count, rest)));
        if (rest < want)
            fail(source_, e.line, "header says " + count_of(e.count, e.name) + " then " + what + " (" +
                                      lines_text(add_counts(e.count, want)) + ") but the body holds " +
                                      std::to_string(add_counts(e.count, rest)));
    }

    // Reads the columns `coordinate` marks into c; returns the number of columns on the line.
    int read_columns(std::string_view line, const signed char* coordinate, int columns, double* c, int number) {
        const char* p = line.data();
        const char* end = p + line.size();
        int n = 0;
        while (true) {
            p = skip_to_token(p, end, n > 0, source_, number);
            if (p == end) return n;
            int k = n < columns ? coordinate[n] : -1;
            const char* start = p;
            if (k >= 0) {
                auto [stop, ec] = std::from_chars(p, end, c[k]);
                if (ec == std::errc{} && (stop == end || is_separator(*stop)) && std::isfinite(c[k])) {
                    p = stop;
                    ++n;
                    continue;
                }
            }
            while (p != end && !is_separator(*p)) ++p;
            if (k >= 0) c[k] = parse_coordinate({start, static_cast<std::size_t>(p - start)}, k, source_, number);
            ++n;
        }
    }

    static constexpr int kTokens = 6;
    io::ByteInput& in_;
    Lines lines_;
    const std::string& source_;
    int line_ = 0;         // header lines read
    bool binary_ = false;
    std::string_view tokens_[kTokens];
    std::vector<PlyElement> elements_;
    std::size_t stride_ = 0;  // bytes a binary vertex takes
    std::size_t xyz_offset_[3] = {0, 0, 0};
    PlyType xyz_type_[3] = {PlyType::Float32, PlyType::Float32, PlyType::Float32};
    int xyz_column_[3] = {0, 1, 2};
};

// Whether the first line is "ply" (trailing separators allowed) with more after it, read only
// as far as it takes to tell.
bool starts_ply(io::ByteInput& in) {
    constexpr std::string_view kPly = "ply";
    for (std::size_t n = 64;; n *= 2) {
        const bool more = in.want(n);
        const std::string_view buffered = in.buffered();
        const std::size_t end = buffered.find('\n');
        std::string_view line = buffered.substr(0, end);
        const std::size_t head = std::min(line.size(), kPly.size());
        if (line.substr(0, head) != kPly.substr(0, head) ||
            !std::all_of(line.begin() + static_cast<std::ptrdiff_t>(head), line.end(), is_separator))
            return false;
        if (end == std::string_view::npos && more) continue;  // "ply", then only separators so far
        while (!line.empty() && is_separator(line.back())) line.remove_suffix(1);
        return line == kPly && line.size() < buffered.size();
    }
}

PointSet parse(io::ByteInput& in, const std::string& source, PointFormat format) {
    if (in.at_end()) throw ReadError(source + ": the input is empty");
    if (format == PointFormat::Ply || (format == PointFormat::Detect && starts_ply(in)))
        return PlyReader(in, source).read();  // binary: offsets count from the first byte

    const std::size_t bytes = in.size().value_or(0);
    if (in.want(3) && in.buffered().substr(0, 3) == "\xEF\xBB\xBF") in.drop(3);  // a UTF-8 byte-order mark
    if (in.at_end()) throw ReadError(source + ": the input is empty");

    Lines lines(in);
    std::string_view first;
    int first_line = 0;
    if (!lines.next(first, first_line))
        throw ReadError(source + ": no points, only comments and blank lines");

    if (format == PointFormat::Detect) {
        std::string_view token = first_token(first);
        bool dims = false;
        std::string unsupported;
        format = off_keyword(token, dims, unsupported) ? PointFormat::Off
                 : obj_statement(token)                ? PointFormat::Obj
                                                       : PointFormat::Text;
    }
    if (format == PointFormat::Off) return parse_off(lines, first, first_line, bytes, source);
    if (format == PointFormat::Obj) return parse_obj(lines, first, first_line, source);

    // A qhull header is a lone integer (the dimension), or one followed by a comment as rbox
    // writes it ("3 rbox 1000 D3"); a plain point line is all numbers.
    std::string_view tokens[2];
    int n = split(first, tokens, 2);
    long long dim = 0;
    if (parse_integer(tokens[0], dim) && (n == 1 || !is_number(tokens[1])))
        return parse_qhull(lines, first, first_line, bytes, source);
    return parse_plain(lines, first, first_line, bytes, source);
}

}  // namespace

PointFormat format_for_path(const std::string& path) {
    if (path == "-") return PointFormat::Detect;
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".off") return PointFormat::Off;
    if (ext == ".obj") return PointFormat::Obj;
    if (ext == ".ply") return PointFormat::Ply;
    return PointFormat::Detect;
}

PointSet parse_points(std::string_view text, const std::string& source, PointFormat format) {
    io::ByteInput in(text);
    return parse(in, source, format);
}

PointSet read_points(const std::string& path) {
    // Standard input is read as bytes, like a file: POSIX has no text mode, so binary PLY works.
    if (path == "-") {
        io::ByteInput in(stdin, "<stdin>");
        return parse(in, "<stdin>", PointFormat::Detect);
    }
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) {
        int err = errno;
        throw ReadError(path + ": cannot open: " + std::strerror(err));
    }
    io::ByteInput in(file.get(), path);
    return parse(in, path, format_for_path(path));
}

}  // namespace hullscope
