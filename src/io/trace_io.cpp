// Trace files (format in trace_io.hpp): a writer that appends little-endian fields to a string,
// and a reader that checks every count against the bytes left before it allocates, and every
// index against what the trace has declared so far, so that no byte string can crash it.
#include "hullscope/trace_io.hpp"
#include "hullscope/output_file.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <memory>
#include <type_traits>

#include <sys/stat.h>

#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"

#ifndef HULLSCOPE_VERSION
#define HULLSCOPE_VERSION "unknown"
#endif

namespace hullscope {

namespace {


constexpr std::size_t kMaxVersionLength = 255;

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32), table-driven: trace_crc32. crc32_update
// carries it over bytes given in pieces: crc32(a + b) == crc32_update(crc32(a), b).
constexpr std::uint32_t kCrcPolynomial = 0xEDB88320u;

std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes) {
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

std::uint32_t crc32(std::string_view bytes) { return crc32_update(0, bytes); }

// The CRC of a followed by b, from crc32(a), crc32(b) and b's length, by arithmetic on the
// polynomials modulo the CRC's (in its reflected order, the top bit the constant term):
// crc(a b) = crc(a) x^(8 |b|) + crc(b), since the CRC is linear and the pre- and post-inversions
// cancel between the two. Lets the trace writer fix the event count at the end without reading
// the file again.
std::uint32_t multiply_mod(std::uint32_t a, std::uint32_t b) {
    std::uint32_t product = 0;
    for (std::uint32_t bit = 0x80000000u; bit != 0; bit >>= 1) {
        if (a & bit) product ^= b;
        b = b & 1 ? (b >> 1) ^ kCrcPolynomial : b >> 1;
    }
    return product;
}

std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t length_b) {
    std::uint32_t power = 0x80000000u;   // x^0
    std::uint32_t square = 0x00800000u;  // x^8: one byte
    for (std::uint64_t n = length_b; n != 0; n >>= 1) {
        if (n & 1) power = multiply_mod(power, square);
        square = multiply_mod(square, square);
    }
    return multiply_mod(power, crc_a) ^ crc_b;
}

// ---- writing --------------------------------------------------------------------------------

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
    // Each value as its difference from the one before (the first from 0): ids and indices in
    // one event are mostly near each other (new faces are consecutive, orphans ascending).
    void ints(std::span<const int> v) {
        u32(static_cast<std::uint32_t>(v.size()));
        std::int64_t prev = 0;
        for (int x : v) {
            varint(static_cast<std::int64_t>(x) - prev);
            prev = x;
        }
    }
    void doubles(std::span<const double> v) {
        u32(static_cast<std::uint32_t>(v.size()));
        for (double x : v) f64(x);
    }
};

void encode_event(Out& o, const Event& event) {
    o.u8(static_cast<std::uint8_t>(event.index()));
    std::visit(Overloaded{
        [&](const DimensionEvent& e) {
            o.i32(e.dimension);
            o.i32(e.input_dimension);
            o.u8(static_cast<std::uint8_t>(e.fallback));
            o.ints(e.points);
            o.f64(e.pair_distance);
            o.f64(e.line_distance);
            o.f64(e.plane_distance);
            o.f64(e.tolerance);
            o.i32(e.dropped_axis);
            o.f64(e.normal.x);
            o.f64(e.normal.y);
            o.f64(e.normal.z);
        },
        [&](const InitialSimplexEvent& e) {
            o.ints(e.points);
            o.f64(e.pair_distance);
            o.f64(e.line_distance);
            o.f64(e.plane_distance);
            o.ints(e.faces);
            o.ints(e.face_vertices);
            o.f64(e.tolerance);
        },
        [&](const ExtremePointEvent& e) {
            o.i32(e.iteration);
            o.i32(e.face);
            o.i32(e.point);
            o.f64(e.distance);
        },
        [&](const VisibleFacesEvent& e) {
            o.i32(e.iteration);
            o.ints(e.faces);
            o.doubles(e.distances);
        },
        [&](const HorizonEvent& e) {
            o.i32(e.iteration);
            o.u32(static_cast<std::uint32_t>(e.edges.size()));
            HorizonEdge prev{0, 0, 0, 0};
            for (const HorizonEdge& h : e.edges) {
                o.varint(static_cast<std::int64_t>(h.tail) - prev.tail);
                o.varint(static_cast<std::int64_t>(h.head) - prev.head);
                o.varint(static_cast<std::int64_t>(h.inside) - prev.inside);
                o.varint(static_cast<std::int64_t>(h.outside) - prev.outside);
                o.f64(h.outside_distance);
                prev = h;
            }
        },
        [&](const NewFacesEvent& e) {
            o.i32(e.iteration);
            o.i32(e.apex);
            o.ints(e.faces);
            o.ints(e.face_vertices);
            o.ints(e.deleted_faces);
            o.ints(e.removed_vertices);
        },
        [&](const MergeEvent& e) {
            o.i32(e.iteration);
            o.i32(e.face);
            o.i32(e.absorbed);
            o.u8(static_cast<std::uint8_t>(e.reason));
            o.f64(e.distance);
            o.f64(e.tolerance);
            o.ints(e.also_absorbed);
            o.ints(e.polygon);
            o.ints(e.removed_vertices);
        },
        [&](const InvertedFaceEvent& e) {
            o.i32(e.iteration);
            o.i32(e.face);
            o.f64(e.reference_distance);
            o.f64(e.area);
            o.i32(e.neighbor);
        },
        [&](const PointsReassignedEvent& e) {
            o.i32(e.iteration);
            o.ints(e.points);
            o.ints(e.faces);
        },
        [&](const PointsDiscardedEvent& e) {
            o.i32(e.iteration);
            o.ints(e.points);
        },
        [&](const PointsCoplanarEvent& e) {
            o.i32(e.iteration);
            o.ints(e.points);
            o.ints(e.faces);
        },
        [&](const DoneEvent& e) {
            o.i32(e.iterations);
            o.i32(e.vertices);
            o.i32(e.faces);
            o.i32(e.edges);
            o.i32(e.merges);
            o.i32(e.inverted_repairs);
            o.f64(e.tolerance);
        },
    }, event);
}

// ---- reading --------------------------------------------------------------------------------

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

// Checks the indices of each event against the points and the faces created so far.
class Checker {
public:
    Checker(In& in, std::size_t points) : in_(in), points_(points) {}

    void point(int p, std::size_t at, const char* what, bool allow_none = false) const {
        if (allow_none && p == -1) return;
        if (p < 0 || static_cast<std::size_t>(p) >= points_)
            in_.fail(at, in_.where + what + " " + std::to_string(p) + " is not a point index (the trace has " +
                             std::to_string(points_) + " points)");
    }
    void points(std::span<const int> ps, std::size_t at, const char* what, bool allow_none = false) const {
        for (int p : ps) point(p, at, what, allow_none);
    }
    void face(int f, std::size_t at, const char* what, bool allow_none = false) const {
        if (allow_none && f == -1) return;
        if (f < 0 || static_cast<std::uint64_t>(f) >= bound_)
            in_.fail(at, in_.where + what + " " + std::to_string(f) + " was never created (" +
                             std::to_string(bound_) + " face ids so far)");
    }
    void faces(std::span<const int> fs, std::size_t at, const char* what) const {
        for (int f : fs) face(f, at, what);
    }
    // New faces: ids below the number of faces created so far (this event's included).
    void create(std::span<const int> fs, std::size_t at, const char* what) {
        created_ += fs.size();
        for (int f : fs) {
            if (f < 0 || static_cast<std::uint64_t>(f) >= created_)
                in_.fail(at, in_.where + what + " " + std::to_string(f) + " is out of range (" +
                                 std::to_string(created_) + " faces created)");
            bound_ = std::max<std::uint64_t>(bound_, static_cast<std::uint64_t>(f) + 1);
        }
    }
    void stride(std::size_t faces, std::size_t vertices, std::size_t at) const {
        if (faces == 0 ? vertices == 0 : vertices == 2 * faces || vertices == 3 * faces) return;
        in_.fail(at, in_.where + "face_vertices has " + std::to_string(vertices) + " entries for " +
                         std::to_string(faces) + " faces (2 or 3 a face)");
    }
    void same(std::size_t a, std::size_t b, std::size_t at, const char* what) const {
        if (a != b)
            in_.fail(at, in_.where + what + ": " + std::to_string(a) + " against " + std::to_string(b));
    }
    void iteration(int it, std::size_t at) const {
        if (it < 0) in_.fail(at, in_.where + "iteration " + std::to_string(it) + " is negative");
    }

private:
    In& in_;
    std::size_t points_;
    std::uint64_t created_ = 0;
    std::uint64_t bound_ = 0;
};

// An event's arrays as they are read, kept from one event to the next for their capacity
// (the log copies them): allocating them afresh for each of a big trace's millions of events
// was a fifth of its decoding.
struct DecodeScratch {
    std::vector<int> a, b, c, d;
    std::vector<double> ds;
    std::vector<HorizonEdge> edges;
};

void decode_event(In& in, Checker& check, EventLog& log, std::uint32_t format_version, DecodeScratch& scratch) {
    const std::size_t start = in.pos();
    const std::uint8_t type = in.u8("event type");
    auto& [a, b, c, d, ds, edges] = scratch;
    switch (type) {
        case 0: {
            in.where += "(dimension): ";
            DimensionEvent e;
            e.dimension = in.i32("dimension");
            e.input_dimension = in.i32("input_dimension");
            const std::uint8_t fb = in.u8("fallback");
            if (e.dimension < 0 || e.dimension > 3 || (e.input_dimension != 2 && e.input_dimension != 3) || fb > 3)
                in.fail(start, in.where + "dimension " + std::to_string(e.dimension) + ", input_dimension " +
                                   std::to_string(e.input_dimension) + " or fallback " + std::to_string(fb) +
                                   " out of range");
            e.fallback = static_cast<Fallback>(fb);
            const std::size_t at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point", true);
            e.points = a;
            e.pair_distance = in.f64("pair_distance");
            e.line_distance = in.f64("line_distance");
            e.plane_distance = in.f64("plane_distance");
            e.tolerance = in.f64("tolerance");
            const std::size_t axis_at = in.pos();
            e.dropped_axis = in.i32("dropped_axis");
            if (e.dropped_axis < -1 || e.dropped_axis > 2)
                in.fail(axis_at, in.where + "dropped_axis " + std::to_string(e.dropped_axis) + " out of range");
            e.normal.x = in.f64("normal");
            e.normal.y = in.f64("normal");
            e.normal.z = in.f64("normal");
            log.on_event(e);
            return;
        }
        case 1: {
            in.where += "(initial_simplex): ";
            InitialSimplexEvent e;
            std::size_t at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point");
            e.points = a;
            e.pair_distance = in.f64("pair_distance");
            e.line_distance = in.f64("line_distance");
            e.plane_distance = in.f64("plane_distance");
            at = in.pos();
            in.ints(b, "faces");
            check.create(b, at, "face");
            e.faces = b;
            at = in.pos();
            in.ints(c, "face_vertices");
            check.stride(b.size(), c.size(), at);
            check.points(c, at, "face vertex");
            e.face_vertices = c;
            e.tolerance = in.f64("tolerance");
            log.on_event(e);
            return;
        }
        case 2: {
            in.where += "(extreme_point): ";
            ExtremePointEvent e;
            const std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.face = in.i32("face");
            e.point = in.i32("point");
            e.distance = in.f64("distance");
            check.iteration(e.iteration, at);
            check.face(e.face, at, "face");
            check.point(e.point, at, "point");
            log.on_event(e);
            return;
        }
        case 3: {
            in.where += "(visible_faces): ";
            VisibleFacesEvent e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            check.iteration(e.iteration, at);
            at = in.pos();
            in.ints(a, "faces");
            check.faces(a, at, "face");
            at = in.pos();
            in.doubles(ds, "distances");
            check.same(a.size(), ds.size(), at, "distances do not match the faces");
            e.faces = a;
            e.distances = ds;
            log.on_event(e);
            return;
        }
        case 4: {
            in.where += "(horizon): ";
            HorizonEvent e;
            const std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            check.iteration(e.iteration, at);
            // An edge takes at least 4 varint bytes, and 8 more for its distance in format 2.
            const std::size_t n = in.count(format_version >= 2 ? 12 : 4, "edges");
            edges.assign(n, HorizonEdge{});
            HorizonEdge prev{0, 0, 0, 0};
            for (HorizonEdge& h : edges) {
                const std::size_t eat = in.pos();
                h.tail = in.delta(prev.tail, "tail");
                h.head = in.delta(prev.head, "head");
                h.inside = in.delta(prev.inside, "inside");
                h.outside = in.delta(prev.outside, "outside");
                if (format_version >= 2) h.outside_distance = in.f64("outside distance");
                prev = h;
                check.point(h.tail, eat, "tail");
                check.point(h.head, eat, "head");
                check.face(h.inside, eat, "inside face");
                check.face(h.outside, eat, "outside face");
            }
            e.edges = edges;
            log.on_event(e);
            return;
        }
        case 5: {
            in.where += "(new_faces): ";
            NewFacesEvent e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.apex = in.i32("apex");
            check.iteration(e.iteration, at);
            check.point(e.apex, at, "apex");
            const std::size_t faces_at = in.pos();
            in.ints(a, "faces");
            at = in.pos();
            in.ints(b, "face_vertices");
            check.stride(a.size(), b.size(), at);
            check.points(b, at, "face vertex");
            at = in.pos();
            in.ints(c, "deleted_faces");
            check.faces(c, at, "deleted face");
            at = in.pos();
            in.ints(d, "removed_vertices");
            check.points(d, at, "removed vertex");
            check.create(a, faces_at, "face");
            e.faces = a;
            e.face_vertices = b;
            e.deleted_faces = c;
            e.removed_vertices = d;
            log.on_event(e);
            return;
        }
        case 6: {
            in.where += "(merge): ";
            MergeEvent e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.face = in.i32("face");
            e.absorbed = in.i32("absorbed");
            check.iteration(e.iteration, at);
            check.face(e.face, at, "face");
            check.face(e.absorbed, at, "absorbed face");
            const std::size_t reason_at = in.pos();
            const std::uint8_t reason = in.u8("reason");
            if (reason > 2) in.fail(reason_at, in.where + "reason " + std::to_string(reason) + " out of range");
            e.reason = static_cast<MergeReason>(reason);
            e.distance = in.f64("distance");
            e.tolerance = in.f64("tolerance");
            at = in.pos();
            in.ints(a, "also_absorbed");
            check.faces(a, at, "also absorbed face");
            at = in.pos();
            in.ints(b, "polygon");
            check.points(b, at, "polygon vertex");
            at = in.pos();
            in.ints(c, "removed_vertices");
            check.points(c, at, "removed vertex");
            e.also_absorbed = a;
            e.polygon = b;
            e.removed_vertices = c;
            log.on_event(e);
            return;
        }
        case 7: {
            in.where += "(inverted_face): ";
            InvertedFaceEvent e;
            const std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.face = in.i32("face");
            e.reference_distance = in.f64("reference_distance");
            e.area = in.f64("area");
            e.neighbor = in.i32("neighbor");
            check.iteration(e.iteration, at);
            check.face(e.face, at, "face");
            check.face(e.neighbor, at, "neighbor", true);
            log.on_event(e);
            return;
        }
        case 8:
        case 10: {
            in.where += type == 8 ? "(points_reassigned): " : "(points_coplanar): ";
            std::size_t at = in.pos();
            const int iteration = in.i32("iteration");
            check.iteration(iteration, at);
            at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point");
            at = in.pos();
            in.ints(b, "faces");
            check.same(a.size(), b.size(), at, "faces do not match the points");
            check.faces(b, at, "face");
            if (type == 8) {
                PointsReassignedEvent e;
                e.iteration = iteration;
                e.points = a;
                e.faces = b;
                log.on_event(e);
            } else {
                PointsCoplanarEvent e;
                e.iteration = iteration;
                e.points = a;
                e.faces = b;
                log.on_event(e);
            }
            return;
        }
        case 9: {
            in.where += "(points_discarded): ";
            PointsDiscardedEvent e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            check.iteration(e.iteration, at);
            at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point");
            e.points = a;
            log.on_event(e);
            return;
        }
        case 11: {
            in.where += "(done): ";
            DoneEvent e;
            e.iterations = in.i32("iterations");
            e.vertices = in.i32("vertices");
            e.faces = in.i32("faces");
            e.edges = in.i32("edges");
            e.merges = in.i32("merges");
            e.inverted_repairs = in.i32("inverted_repairs");
            e.tolerance = in.f64("tolerance");
            log.on_event(e);
            return;
        }
        default:
            in.fail(start, in.where + "unknown event type " + std::to_string(type));
    }
}

}  // namespace

namespace {

// A regular file's size (0 for anything else, or when it cannot be told).
std::size_t file_size(std::FILE* file) {
    struct stat st {};
    return fstat(fileno(file), &st) == 0 && S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0;
}

}  // namespace

std::string_view hullscope_version() { return HULLSCOPE_VERSION; }

bool is_trace(std::string_view bytes) { return bytes.substr(0, kTraceMagic.size()) == kTraceMagic; }

std::uint32_t trace_crc32(std::string_view bytes) { return crc32(bytes); }

bool file_is_trace(const std::string& path) {
    char head[kTraceMagic.size()] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(head, sizeof head);
    return is_trace(std::string_view(head, static_cast<std::size_t>(in.gcount())));
}

namespace {

// Everything before the event count: magic, version, options, the points (each point handed
// to `flush`-sized pieces through o, when given, so that a writer need not hold them all).
template <class Flush>
void encode_head(Out& o, std::span<const Vec3> points, int input_dimension, const HullOptions& options, Flush&& flush) {
    o.bytes.append(kTraceMagic);
    o.u32(kTraceFormatVersion);
    o.u32(static_cast<std::uint32_t>(input_dimension));
    o.f64(options.tolerance > 0 ? options.tolerance : 0);
    std::string_view version = hullscope_version().substr(0, kMaxVersionLength);
    o.u32(static_cast<std::uint32_t>(version.size()));
    o.bytes.append(version);
    o.u64(points.size());
    for (const Vec3& p : points) {
        o.f64(p.x);
        o.f64(p.y);
        o.f64(p.z);
        flush(o);
    }
}

}  // namespace

std::string encode_trace(std::span<const Vec3> points, int input_dimension, const HullOptions& options,
                         const EventLog& log) {
    Out o;
    o.bytes.reserve(64 + points.size() * 24);
    encode_head(o, points, input_dimension, options, [](Out&) {});
    o.u64(log.size());
    for (const Event& e : log.events()) encode_event(o, e);
    o.u32(crc32(o.bytes));
    return std::move(o.bytes);
}

struct TraceWriter::State {
    std::optional<OutputFile> output;  // whole or not at all: a writer not finished leaves nothing
    std::FILE* file = nullptr;         // output's stream
    std::string path;
    bool seekable = false;     // else the events are kept, and written after their count
    Out out;                   // bytes not yet written
    std::uint32_t head_crc = 0, events_crc = 0;
    std::uint64_t head_bytes = 0, events_bytes = 0, events = 0;
    bool in_events = false;
    std::string error;         // the first write error, thrown by finish()

    void fail(int errnum) {
        if (error.empty()) error = write_error_message(path, errnum);
    }
    // Writes the buffered bytes out (when `force`, or once they are a piece's worth).
    void flush(bool force) {
        static constexpr std::size_t kPiece = std::size_t(1) << 20;
        if (out.bytes.empty() || (!force && out.bytes.size() < kPiece)) return;
        if (in_events && !seekable && !force) return;  // kept until the count is known
        if (in_events) events_crc = crc32_update(events_crc, out.bytes), events_bytes += out.bytes.size();
        else head_crc = crc32_update(head_crc, out.bytes), head_bytes += out.bytes.size();
        if (error.empty() && std::fwrite(out.bytes.data(), 1, out.bytes.size(), file) != out.bytes.size())
            fail(errno);
        out.bytes.clear();
    }
};

TraceWriter::TraceWriter(const std::string& path, std::span<const Vec3> points, int input_dimension,
                         const HullOptions& options)
    : s_(std::make_unique<State>()) {
    s_->path = path;
    s_->output.emplace(path);  // WriteError: a folder, a missing folder, ... said now
    s_->file = s_->output->stream();
    s_->seekable = std::fseek(s_->file, 0, SEEK_CUR) == 0 && std::ftell(s_->file) == 0;
    encode_head(s_->out, points, input_dimension, options, [&](Out&) { s_->flush(false); });
    s_->flush(true);
    // The event count's place, written over at the end (a pipe gets it then, in order).
    static constexpr char kPlace[8] = {};
    if (s_->seekable && std::fwrite(kPlace, 1, 8, s_->file) != 8) s_->fail(errno);
    s_->in_events = true;
}

TraceWriter::~TraceWriter() = default;

void TraceWriter::on_event(const Event& event) {
    encode_event(s_->out, event);
    ++s_->events;
    s_->flush(false);
}

std::size_t TraceWriter::events() const { return static_cast<std::size_t>(s_->events); }

std::size_t TraceWriter::finish() {
    State& st = *s_;
    Out count;
    count.u64(st.events);
    if (st.seekable) {
        st.flush(true);
        if (st.error.empty() && (std::fseek(st.file, static_cast<long>(st.head_bytes), SEEK_SET) != 0 ||
                                 std::fwrite(count.bytes.data(), 1, 8, st.file) != 8 ||
                                 std::fseek(st.file, 0, SEEK_END) != 0))
            st.fail(errno);
    } else {
        if (st.error.empty() && std::fwrite(count.bytes.data(), 1, 8, st.file) != 8) st.fail(errno);
        st.flush(true);
    }
    const std::uint32_t head_and_count = crc32_combine(st.head_crc, crc32(count.bytes), 8);
    const std::uint32_t crc = crc32_combine(head_and_count, st.events_crc, st.events_bytes);
    Out tail;
    tail.u32(crc);
    if (st.error.empty() && std::fwrite(tail.bytes.data(), 1, 4, st.file) != 4) st.fail(errno);
    if (!st.error.empty()) throw WriteError(st.error);  // output's temporary goes with the writer
    st.file = nullptr;
    st.output->commit();
    return static_cast<std::size_t>(st.head_bytes + 8 + st.events_bytes + 4);
}

void write_trace(const std::string& path, std::span<const Vec3> points, int input_dimension,
                 const HullOptions& options, const EventLog& log) {
    write_trace(path, encode_trace(points, input_dimension, options, log));
}

void write_trace(const std::string& path, std::string_view bytes) {
    OutputFile file(path);
    file.write(bytes);
    file.commit();
}

Trace decode_trace(std::string_view bytes, const std::string& source) {
    In in(bytes, source);
    Trace t;
    if (!is_trace(bytes)) {
        if (bytes.size() < kTraceMagic.size() && bytes == kTraceMagic.substr(0, bytes.size()))
            in.fail(bytes.size(), "truncated: the trace ends inside its magic");
        in.fail(0, "not a hullscope trace (bad magic: expected \"HSTRACE\" and 0x1A)");
    }
    in.need(kTraceMagic.size(), "magic");
    for (std::size_t i = 0; i < kTraceMagic.size(); ++i) in.u8("magic");
    const std::uint32_t version = in.u32("format version");
    if (version < 1 || version > kTraceFormatVersion)
        in.fail(8, "unsupported trace format version " + std::to_string(version) + " (this hullscope reads versions 1 to " +
                       std::to_string(kTraceFormatVersion) + ")");
    const std::uint32_t dim = in.u32("input dimension");
    if (dim != 2 && dim != 3) in.fail(12, "input dimension " + std::to_string(dim) + " (expected 2 or 3)");
    t.input_dimension = static_cast<int>(dim);
    t.options.input_dimension = t.input_dimension;
    t.options.tolerance = in.f64("tolerance option");
    if (!std::isfinite(t.options.tolerance) || t.options.tolerance < 0)
        in.fail(16, "the tolerance option is not a finite number >= 0");
    const std::size_t length = in.count(1, "version string");
    if (length > kMaxVersionLength) in.fail(24, "version string of " + std::to_string(length) + " bytes (at most 255)");
    for (std::size_t i = 0; i < length; ++i) t.writer_version.push_back(static_cast<char>(in.u8("version string")));

    std::size_t at = in.pos();
    const std::uint64_t n = in.u64("point count");
    if (n > in.left() / 24)
        in.fail(at, "truncated: " + std::to_string(n) + " points need " + std::to_string(n) +
                        " x 24 bytes but " + std::to_string(in.left()) + " are left");
    t.points.resize(static_cast<std::size_t>(n));
    for (Vec3& p : t.points) {
        at = in.pos();
        p.x = in.f64("point");
        p.y = in.f64("point");
        p.z = in.f64("point");
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            in.fail(at, "point " + std::to_string(&p - t.points.data()) + " is not finite");
    }

    const std::size_t points_at = at;
    at = in.pos();
    const std::uint64_t m = in.u64("event count");
    if (m > in.left())  // every event takes at least one byte
        in.fail(at, "truncated: " + std::to_string(m) + " events but " + std::to_string(in.left()) +
                        " bytes are left");
    Checker check(in, t.points.size());
    DecodeScratch scratch;
    for (std::uint64_t i = 0; i < m; ++i) {
        in.where = "event " + std::to_string(i) + " ";
        decode_event(in, check, t.log, version, scratch);
    }
    in.where.clear();
    at = in.pos();
    const std::uint32_t expected = crc32(in.consumed());
    const std::uint32_t stored = in.u32("checksum");
    if (stored != expected) in.fail(at, "checksum mismatch: the trace is corrupted");
    if (in.left() != 0) in.fail(in.pos(), std::to_string(in.left()) + " trailing bytes after the checksum");
    // A build refuses points beyond the supported range and records no events; a trace of such
    // points that holds events was not written by one.
    double magnitude = 0;
    for (const Vec3& p : t.points) magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    if (m > 0 && (magnitude > kMaxCoordinateMagnitude || (magnitude > 0 && magnitude < kMinCoordinateMagnitude))) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "the largest coordinate magnitude is %.3g, outside the range %.0e to %.0e a build "
                      "accepts, yet the trace holds events",
                      magnitude, kMinCoordinateMagnitude, kMaxCoordinateMagnitude);
        in.fail(points_at, buf);
    }
    return t;
}

Trace read_trace(const std::string& path) {
    std::string data;
    if (path == "-") {
        data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
        return decode_trace(data, "<stdin>");
    }
    // In one read of the size the file has: copying it in through a stream iterator, regrowing
    // the string as it went, took 2 of the 16 s that loading a 396 MB trace took.
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw ReadError(path + ": cannot open: " + std::strerror(errno));
    std::size_t used = 0;
    data.resize(std::max<std::size_t>(file_size(file.get()) + 1, 1 << 16));
    while (true) {
        used += std::fread(data.data() + used, 1, data.size() - used, file.get());
        if (used < data.size()) break;
        data.resize(2 * data.size());
    }
    if (std::ferror(file.get())) throw ReadError(path + ": read error: " + std::strerror(errno));
    data.resize(used);
    return decode_trace(data, path);
}

RunInput parse_run_input(std::string_view bytes, const std::string& source) {
    if (is_trace(bytes)) return decode_trace(bytes, source);
    return parse_points(bytes, source);
}

RunInput read_run_input(const std::string& path) {
    if (path == "-") {
        const std::string data(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>{});
        return parse_run_input(data, "<stdin>");
    }
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec) &&
        !std::filesystem::is_directory(path, ec)) {
        // A pipe (or <(...)) can be read only once: its bytes, then whichever reader they need.
        std::ifstream file(path, std::ios::binary);
        if (!file) throw ReadError(path + ": cannot open: " + std::strerror(errno));
        const std::string data(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>{});
        if (file.bad()) throw ReadError(path + ": read error");
        if (is_trace(data)) return decode_trace(data, path);
        return parse_points(data, path, format_for_path(path));
    }
    // read_points also names a missing or unreadable file.
    if (file_is_trace(path)) return read_trace(path);
    return read_points(path);
}

}  // namespace hullscope
