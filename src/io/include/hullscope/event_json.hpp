// The event stream as JSON lines: what `hullscope events` writes and what `view`, `render`,
// `trace` and `check` read from any program (README "Event stream"; the JSON Schema in
// src/io/event_stream.schema.json).
//
//   line 1   the header: {"hullscope_stream": 3, "input_dimension": 3, "tolerance": 0,
//            "points": [[x, y, z], ...]}, or "points_file": "pts.txt" (read as `hull` reads it,
//            relative to the stream's folder) in place of "points"; "writer" may name the program
//   then     one event a line: {"type": "faces_created", "faces": [0, 1], ...}, its fields those
//            of events.hpp by name; a field left out takes the struct's default
//
// Numbers are JSON numbers, or strings holding a C99 hexadecimal float ("0x1.8p+1") for a
// double written exactly; null is NaN. Planes are [nx, ny, nz, offset], points [x, y, z],
// enumerations their names, horizon edges objects. Blank lines and lines starting with '#' are
// skipped.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "hullscope/events.hpp"
#include "hullscope/trace_io.hpp"

namespace hullscope {

inline constexpr int kStreamFormatVersion = 3;

// {"type": ..., fields...}, the type named in the words of a run of `dimension` (edges in 2-D).
nlohmann::json event_to_json(const Event& event, int dimension = 3);

// The header line, with the points inline.
nlohmann::json stream_header_json(std::span<const Vec3> points, int input_dimension, const HullOptions& options);

// Whether `bytes` start like a JSON-lines stream (its first line an object with
// "hullscope_stream"), as is_trace tells a trace.
bool is_event_stream(std::string_view bytes);

// Reads a stream: its points (inline, or from points_file under `folder`) and its events, each
// checked as a trace's are (StreamChecker). Throws ReadError "SOURCE:LINE: problem".
Trace parse_event_stream(std::string_view text, const std::string& source, const std::string& folder = ".");

}  // namespace hullscope
