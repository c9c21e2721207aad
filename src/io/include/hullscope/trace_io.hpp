// Trace files: a recorded run (the input, the options and the whole event stream) in one
// binary file, so that a run can be replayed, shown or attached to a bug report without
// building it again. `hullscope trace FILE --out run.trace` writes one.
//
// Format, version 2 (version 1, still read, lacks the horizon's outside_distance, read as NaN).
// All numbers little-endian; i32/u32 4 bytes, u64/f64 8 bytes (IEEE 754).
// An "array of T" is a u32 count followed by count values of T. An "array of ids" is a u32
// count followed by count varints, each the difference from the value before it (the first
// from 0): a varint is the difference zigzag-coded (0, -1, 1, -2, ... as 0, 1, 2, 3, ...) in
// LEB128 (7 bits a byte, low first, high bit set on all but the last byte; at most 5 bytes),
// and every value it gives must fit an i32. Ids in one event are mostly close together (new
// faces are consecutive, orphaned points ascending), so most take one or two bytes.
//
//   offset  field
//   0       magic, 8 bytes: "HSTRACE" then 0x1A
//   8       u32 format version (2; 1 is read too)
//   12      u32 input dimension: 2 or 3 (2-D inputs are stored with z = 0)
//   16      f64 tolerance option: 0 = derived from the data, else the --eps in force
//   24      u32 length L (at most 255), then L bytes: the hullscope version that wrote it
//   28+L    u64 point count n, then n points, each f64 x, y, z (finite)
//           u64 event count m, then m events, each a u8 type then its fields, in order:
//     0 dimension        i32 dimension (0..3), i32 input_dimension (2, 3), u8 fallback (0 none,
//                        1 polygon, 2 segment, 3 point), array of ids points (-1 allowed),
//                        f64 pair_distance, f64 line_distance, f64 plane_distance,
//                        f64 tolerance, i32 dropped_axis (-1..2), f64 normal x, y, z
//     1 initial_simplex  array of ids points, f64 pair_distance, f64 line_distance,
//                        f64 plane_distance, array of ids faces, array of ids face_vertices,
//                        f64 tolerance
//     2 extreme_point    i32 iteration, i32 face, i32 point, f64 distance
//     3 visible_faces    i32 iteration, array of ids faces, array of f64 distances
//     4 horizon          i32 iteration, u32 count, count edges, each 4 varints: tail, head,
//                        inside, outside, each the difference from the same field of the edge
//                        before (of 0, 0, 0, 0 for the first), then (version 2) its own f64
//                        outside_distance
//     5 new_faces        i32 iteration, i32 apex, array of ids faces, array of ids
//                        face_vertices, array of ids deleted_faces, array of ids
//                        removed_vertices
//     6 merge            i32 iteration, i32 face, i32 absorbed, u8 reason (0 coplanar,
//                        1 concave, 2 inverted), f64 distance, f64 tolerance, array of ids
//                        also_absorbed, array of ids polygon, array of ids removed_vertices
//     7 inverted_face    i32 iteration, i32 face, f64 reference_distance, f64 area,
//                        i32 neighbor (-1 allowed)
//     8 points_reassigned  i32 iteration, array of ids points, array of ids faces (as long)
//     9 points_discarded i32 iteration, array of ids points
//    10 points_coplanar  as points_reassigned
//    11 done             i32 iterations, i32 vertices, i32 faces, i32 edges, i32 merges,
//                        i32 inverted_repairs, f64 tolerance
//           u32 CRC-32 (IEEE, as zlib's crc32) of every byte before it; then the end of file.
//
// The event types and their fields are those of events.hpp, in the same order. Reading checks,
// and names the file, the byte offset and the problem in a ReadError: the magic, the version,
// every count against the bytes left before allocating anything, the enums and small fields
// (dimension, fallback, reason, dropped axis), every point index (< n; iteration >= 0), every
// face id (a face referenced must have been created by an earlier event; new face ids must be
// below the number of faces created so far, so ids stay dense), the face_vertices stride (2 or
// 3 a face), equal lengths of paired arrays, trailing bytes and the checksum. Any byte string
// gives a Trace or a ReadError, never a crash or an unbounded allocation.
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
inline constexpr std::uint32_t kTraceFormatVersion = 2;  // written; 1 and 2 are read

// The hullscope version compiled in ("0.1.0"), written into every trace.
std::string_view hullscope_version();

struct Trace {
    std::vector<Vec3> points;
    int input_dimension = 3;
    HullOptions options;         // tolerance as given (0 = derived)
    std::string writer_version;  // of the hullscope that wrote the trace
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

// What every command that takes a run reads: a point file or a trace, told apart by the trace's
// magic, from `path` or "-" (standard input, read once). Throws ReadError.
using RunInput = std::variant<PointSet, Trace>;
RunInput read_run_input(const std::string& path);
// The same for bytes already read; `source` names them in errors.
RunInput parse_run_input(std::string_view bytes, const std::string& source);

}  // namespace hullscope
