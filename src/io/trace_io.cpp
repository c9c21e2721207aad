// Trace files (format in trace_io.hpp): a writer that appends little-endian fields to a string,
// and a reader that checks every count against the bytes left before it allocates, and every
// index against what the trace has declared so far, so that no byte string can crash it.
#include "hullscope/trace_io.hpp"

#include <algorithm>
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

#include <sys/stat.h>

#include "hullscope/event_json.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"

#include "event_codec.hpp"
#include "trace_bytes.hpp"
#include "trace_legacy.hpp"

#ifndef HULLSCOPE_VERSION
#define HULLSCOPE_VERSION "unknown"
#endif

namespace hullscope {

using trace_bytes::In;
using trace_bytes::Out;
using trace_bytes::crc32;
using trace_bytes::crc32_combine;
using trace_bytes::crc32_update;

namespace {

constexpr std::size_t kMaxVersionLength = 255;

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
    o.u32(static_cast<std::uint32_t>(std::max(options.max_vertices, 0)));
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
    codec::Encoder encoder(points);
    for (const Event& e : log.events()) encoder.event(o, e);
    o.u32(crc32(o.bytes));
    return std::move(o.bytes);
}

struct TraceWriter::State {
    std::optional<OutputFile> output;  // whole or not at all: a writer not finished leaves nothing
    std::FILE* file = nullptr;         // output's stream
    std::string path;
    bool seekable = false;     // else the events are kept, and written after their count
    Out out;                   // bytes not yet written
    std::optional<codec::Encoder> encoder;  // over the run's points, which outlive the writer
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
    s_->encoder.emplace(points);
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
    s_->encoder->event(s_->out, event);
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
    if (version >= 4) {
        const std::uint32_t limit = in.u32("vertex limit");
        if (limit != 0 && (limit < 4 || limit > static_cast<std::uint32_t>(INT32_MAX)))
            in.fail(24, "vertex limit " + std::to_string(limit) + " (expected 0 for none, or 4 and more)");
        t.options.max_vertices = static_cast<int>(limit);
    }
    const std::size_t length = in.count(1, "version string");
    if (length > kMaxVersionLength) in.fail(version >= 4 ? 28 : 24, "version string of " + std::to_string(length) + " bytes (at most 255)");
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
    if (version < 3) {
        legacy::decode_events(in, m, version, t.points, t.log);
    } else {
        codec::Decoder decoder(t.points);
        for (std::uint64_t i = 0; i < m; ++i) {
            in.where = "event " + std::to_string(i) + " ";
            decoder.event(in, t.log);
        }
        in.where.clear();
    }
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
    if (is_event_stream(bytes)) return parse_event_stream(bytes, source);
    return parse_points(bytes, source);
}

namespace {

// The folder a stream's points_file is relative to.
std::string folder_of(const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? "." : parent.string();
}

// Whether the file starts as a JSON-lines event stream (its first line tells).
bool file_is_event_stream(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return is_event_stream(head);
}

}  // namespace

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
        if (is_event_stream(data)) return parse_event_stream(data, path, folder_of(path));
        return parse_points(data, path, format_for_path(path));
    }
    // read_points also names a missing or unreadable file.
    if (file_is_trace(path)) return read_trace(path);
    if (file_is_event_stream(path)) {
        std::ifstream file(path, std::ios::binary);
        const std::string data(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>{});
        if (file.bad()) throw ReadError(path + ": read error");
        return parse_event_stream(data, path, folder_of(path));
    }
    return read_points(path);
}

}  // namespace hullscope
