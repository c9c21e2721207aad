// Trace files: a recorded run (the input, the options and the whole event stream) in one
// binary file, so that a run can be replayed, shown or attached to a bug report without
// building it again. `hullscope trace FILE --out run.trace` writes one.
//
// Format, version 4 (versions 1 and 2 are still read, their events converted to the present
// vocabulary: see trace_legacy.cpp; version 3 is version 4 without the vertex limit). All numbers little-endian; u32 4 bytes, u64/f64 8 bytes
// (IEEE 754).
//
//   offset  field
//   0       magic, 8 bytes: "HSTRACE" then 0x1A
//   8       u32 format version (4)
//   12      u32 input dimension: 2 or 3 (2-D inputs are stored with z = 0)
//   16      f64 tolerance option: 0 = derived from the data, else the --eps in force
//   24      u32 vertex limit: 0 = none, else the --max-vertices of a greedy build (at least 4)
//   28      u32 length L (at most 255), then L bytes: the hullscope version that wrote it
//   32+L    u64 point count n, then n points, each f64 x, y, z (finite)
//           u64 event count m, then m events, each as event_codec.hpp writes it: a u8 tag
//           (events.hpp's EventTag) and its fields in the order of its field table
//           u32 CRC-32 (IEEE, as zlib's crc32) of every byte before it; then the end of file.
//
// Reading checks, and names the file, the byte offset and the problem in a ReadError: the
// magic, the version, every count against the bytes left before allocating anything, each
// event as StreamChecker checks a stream (event_checks.hpp: every point index in range, every
// face referenced made by an earlier event, new face ids 0, 1, 2, ... in the order faces are
// made, paired arrays of equal length, enumerations in range), trailing bytes and the checksum.
// Any byte string gives a Trace or a ReadError, never a crash or an unbounded allocation.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hullscope/events.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"  // HullOptions
#include "hullscope/vec3.hpp"

namespace hullscope {

inline constexpr std::string_view kTraceMagic{"HSTRACE\x1a", 8};
inline constexpr std::uint32_t kTraceFormatVersion = 4;  // written; 1 to 4 are read

// The hullscope version compiled in ("0.1.0"), written into every trace.
std::string_view hullscope_version();

struct Trace {
    std::vector<Vec3> points;
    int input_dimension = 3;
    HullOptions options;         // tolerance as given (0 = derived), vertex limit (0 = none)
    std::string writer_version;  // of the hullscope (or, for a stream, the program) that wrote it
    bool from_stream = false;    // read from a JSON-lines event stream, not a binary trace
    EventLog log;                // the events, spans owned by the log
};

// True when `bytes` starts with the trace magic (so a file can be told from a point file by its
// first 8 bytes).
bool is_trace(std::string_view bytes);
// The checksum a trace ends with, of the bytes before it: CRC-32 (IEEE, as zlib's crc32).
std::uint32_t trace_crc32(std::string_view bytes);
// Whether the file at `path` starts with the trace magic (false when it cannot be read: the
// point reader then names the problem).
bool file_is_trace(const std::string& path);

// The bytes of a trace of a run: its input, dimension, options and events.
std::string encode_trace(std::span<const Vec3> points, int input_dimension, const HullOptions& options,
                         const EventLog& log);

// Writes encode_trace(...) to `path`, whole or not at all (OutputFile); throws WriteError
// naming the file and the reason when it cannot be written.
void write_trace(const std::string& path, std::span<const Vec3> points, int input_dimension,
                 const HullOptions& options, const EventLog& log);
// Writes bytes already encoded (encode_trace), the same way.
void write_trace(const std::string& path, std::string_view bytes);

// A trace written as the run goes: a listener that encodes each event into the file when it is
// told, so that neither the events nor the trace's bytes are ever all held (a pipe is the
// exception: there the events are kept until the end, since their count comes first).
//
//   TraceWriter writer(path, points, dimension, options);  // the header and the points
//   QuickHull3D().build(points, options, &writer);
//   std::size_t bytes = writer.finish();                    // the count and the checksum
class TraceWriter final : public HullListener {
public:
    // Opens `path` (an OutputFile: a writer destroyed before finish() leaves no file) and
    // writes all that comes before the events; throws WriteError when it cannot.
    TraceWriter(const std::string& path, std::span<const Vec3> points, int input_dimension,
                const HullOptions& options);
    ~TraceWriter() override;
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    void on_event(const Event& event) override;  // a write error is kept for finish()
    std::size_t events() const;                  // told so far
    // Writes the event count and the checksum and puts the file in place; returns the trace's
    // size in bytes. Throws WriteError naming the file and the system's reason when any of it
    // could not be written.
    std::size_t finish();

private:
    struct State;
    std::unique_ptr<State> s_;
};

// Parses a trace; `source` names it in errors. Throws ReadError.
Trace decode_trace(std::string_view bytes, const std::string& source);

// Reads the file ("-" for standard input) and decodes it. Throws ReadError.
Trace read_trace(const std::string& path);

// What every command that takes a run reads: a point file, a trace or a JSON-lines event stream
// (event_json.hpp, read into a Trace), told apart by their first bytes, from `path` or "-"
// (standard input, read once). Throws ReadError.
using RunInput = std::variant<PointSet, Trace>;
RunInput read_run_input(const std::string& path);
// The same for bytes already read; `source` names them in errors.
RunInput parse_run_input(std::string_view bytes, const std::string& source);

}  // namespace hullscope
