// One event in a trace of format 3, made from the events' field tables (events.hpp): a u8 tag
// (EventInfo::tag) and then each field in table order:
//   int             zigzag LEB128 varint
//   double          f64
//   enumeration     u8
//   Vec3            3 f64
//   ids (int span)  uvarint count, then each value's difference from the one before (the first
//                   from 0) as a zigzag varint
//   doubles, Vec3s  uvarint count, then f64s
//   planes          uvarint count, then for each of its four doubles (normal x, y, z, offset) the
//                   uvarint of its bits XOR the bits of the plane predicted from the event's
//                   polygon (predicted_plane): 1 byte each when the prediction is exact, as it is
//                   for every triangle a QuickHull cone makes
//   horizon edges   uvarint count, then each edge's ints as differences from the edge before's,
//                   and its f64
//   text            uvarint length, then the bytes
// Internal to src/io.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hullscope/event_checks.hpp"
#include "hullscope/events.hpp"
#include "trace_bytes.hpp"

namespace hullscope::codec {

// The plane a polygon is expected to have: for a triangle exactly what the QuickHull builder
// computes (the cross product of the two edges meeting opposite the longest, normalised; the
// offset through the centroid), for a 2-D edge what the 2-D builder computes in the run's
// coordinate plane, for a larger polygon Newell's plane. Deterministic bit for bit (no fused
// operations but those it names), so that a reader predicts what the writer did.
Plane predicted_plane(std::span<const Vec3> points, std::span<const int> polygon, int dropped_axis);

// Encodes events one after another; keeps what prediction needs (the run's dropped axis).
class Encoder {
public:
    explicit Encoder(std::span<const Vec3> points) : points_(points) {}
    void event(trace_bytes::Out& out, const Event& event);

private:
    std::span<const Vec3> points_;
    int dropped_axis_ = -1;
};

// Decodes events one after another into `log`, each checked (StreamChecker) before it is kept;
// a malformed event throws ReadError naming the byte offset. Its arrays are kept from one event
// to the next for their capacity (the log copies them).
class Decoder {
public:
    explicit Decoder(std::span<const Vec3> points) : points_(points), checker_(points.size()) {}
    void event(trace_bytes::In& in, EventLog& log);

private:
    template <class T> std::vector<T>& scratch(std::size_t i);
    std::span<const Vec3> points_;
    StreamChecker checker_;
    int dropped_axis_ = -1;
    std::vector<std::vector<int>> ints_;
    std::vector<std::vector<double>> doubles_;
    std::vector<std::vector<Plane>> planes_;
    std::vector<std::vector<HorizonEdge>> edges_;
    std::vector<std::vector<Vec3>> vecs_;
    std::vector<char> text_;
};

}  // namespace hullscope::codec
