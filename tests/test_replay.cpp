// The replay engine against HullState (events applied from scratch), forward/back symmetry,
// the iteration context, and trace files: round trip, truncation, corruption.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hullscope/event_json.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/trace_io.hpp"

namespace {

using namespace hullscope;

struct Input {
    const char* name;
    std::vector<Vec3> points;
    int input_dimension = 3;
};

std::vector<Vec3> thin_slab(std::size_t n, double thickness, std::uint64_t seed) {
    gen::Rng rng(seed);
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < n; ++i) pts.push_back({rng.uniform11(), rng.uniform11(), thickness * rng.uniform11()});
    return pts;
}

std::vector<Input> inputs() {
    std::vector<Input> all;
    // A lattice: its faces are full of coplanar points, so merges with removed vertices and
    // coplanar hand-overs.
    all.push_back({"lattice", gen::lattice(6)});
    std::vector<Vec3> demo;
    for (Vec3 p : gen::lattice(5)) demo.push_back((p - Vec3{2, 2, 2}) * 0.5);
    for (Vec3 p : gen::uniform_cube(64, 7)) demo.push_back(p * 0.9);
    all.push_back({"lattice-and-inside", demo});
    all.push_back({"ball", gen::uniform_ball(1500, 3)});
    all.push_back({"sphere", gen::on_sphere(600, 4)});
    all.push_back({"cube-surface", gen::cube_surface(800, 5)});
    all.push_back({"thin-slab", thin_slab(600, 1e-9, 6)});
    all.push_back({"thinner-slab", thin_slab(600, 1e-14, 7)});
    all.push_back({"cylinder", gen::cylinder(6, 24)});
    all.push_back({"disc (coplanar)", gen::uniform_disc(300, 8)});
    all.push_back({"square (2-D input)", gen::uniform_square(300, 9), 2});
    all.push_back({"line (collinear)", gen::on_segment(50, 10)});
    all.push_back({"point (coincident)", std::vector<Vec3>(20, Vec3{1, 2, 3})});
    return all;
}

EventLog record(const Input& in) {
    EventLog log;
    HullOptions options;
    options.input_dimension = in.input_dimension;
    QuickHull3D().build(in.points, options, &log);
    return log;
}

// The state as comparable values: live faces by id with their polygons, each point's status.
struct Snapshot {
    std::map<int, std::vector<int>> faces;
    std::vector<std::pair<PointStatus, int>> points;
    bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Replay& r) {
    Snapshot s;
    for (const ReplayFace& f : r.state().faces()) s.faces[f.id].assign(f.polygon.begin(), f.polygon.end());
    for (std::size_t p = 0; p < r.state().point_count(); ++p) {
        ReplayPoint rp = r.state().point(static_cast<int>(p));
        s.points.emplace_back(rp.status, rp.face);
    }
    return s;
}

Snapshot snapshot(const HullState& h, std::size_t n) {
    Snapshot s;
    for (int f : h.live_faces()) s.faces[f] = h.polygon(f);
    for (std::size_t p = 0; p < n; ++p) {
        const int i = static_cast<int>(p);
        PointStatus st = h.status(i);
        // HullState keeps a stale face for vertices and interior points; the engine says -1
        // only where HullState does, so compare faces exactly.
        s.points.emplace_back(st, h.assigned_face(i));
    }
    return s;
}

// Every step, reached by a seek from a random other step, equals HullState after applying
// events [0, k) from the start.
TEST(Replay, EveryStepMatchesHullState) {
    for (const Input& in : inputs()) {
        SCOPED_TRACE(in.name);
        EventLog log = record(in);
        const std::size_t events = log.size();
        ASSERT_GT(events, 0u);
        Replay replay(in.points, std::move(log));
        ASSERT_EQ(replay.step_count(), events + 1);
        HullState reference(in.points.size());
        gen::Rng rng(11);
        for (std::size_t k = 0; k <= events; ++k) {
            if (k > 0) reference.apply(replay.events()[k - 1]);
            replay.seek(rng.below(replay.step_count()));
            replay.seek(k);
            ASSERT_EQ(replay.step(), k);
            ASSERT_TRUE(snapshot(replay) == snapshot(reference, in.points.size())) << "step " << k;
        }
        EXPECT_TRUE(reference.done());
    }
}

// Faces full of coplanar points, absorbed by one new face after another: long hand-over
// chains (the engine's aliases and their jump pointers) against HullState's point-by-point
// hand-over, at every step.
TEST(Replay, CoplanarHandOverChains) {
    // Points here change face by hand-over up to 29 times.
    std::vector<Vec3> pts = gen::cube_surface(8000, 21);
    EventLog log = record({"cube faces", pts});
    Replay replay(pts, std::move(log));
    HullState reference(pts.size());
    for (std::size_t k = 1; k < replay.step_count(); ++k) {
        reference.apply(replay.events()[k - 1]);
        replay.seek(k);
        for (std::size_t p = 0; p < pts.size(); ++p) {
            const int i = static_cast<int>(p);
            ASSERT_EQ(replay.state().point_status(i), reference.status(i)) << "point " << p << ", step " << k;
            ASSERT_EQ(replay.state().assigned_face(i), reference.assigned_face(i)) << "point " << p << ", step " << k;
        }
    }
}

// Stepping forward then back through every step gives the same states, and so does seeking.
TEST(Replay, ForwardThenBackIsIdentical) {
    for (const Input& in : inputs()) {
        SCOPED_TRACE(in.name);
        Replay replay(in.points, record(in));
        std::vector<Snapshot> forward{snapshot(replay)};
        while (replay.forward()) forward.push_back(snapshot(replay));
        EXPECT_FALSE(replay.forward());
        ASSERT_EQ(forward.size(), replay.step_count());
        for (std::size_t k = forward.size() - 1; k-- > 0;) {
            ASSERT_TRUE(replay.back());
            ASSERT_TRUE(snapshot(replay) == forward[k]) << "step " << k;
        }
        EXPECT_FALSE(replay.back());
        gen::Rng rng(5);
        for (int i = 0; i < 50; ++i) {
            std::size_t k = rng.below(replay.step_count());
            replay.seek(k);
            ASSERT_TRUE(snapshot(replay) == forward[k]) << "seek to " << k;
            if (replay.forward()) {
                ASSERT_TRUE(snapshot(replay) == forward[k + 1]) << "forward from " << k;
            }
        }
        replay.seek(replay.step_count() + 100);  // clamped
        EXPECT_EQ(replay.step(), replay.step_count() - 1);
    }
}

// The iteration context names the right events, and faces carry their age.
TEST(Replay, IterationContext) {
    Input in = inputs()[1];  // the lattice and points inside: merges
    Replay replay(in.points, record(in));
    const auto& s = replay.state();
    EXPECT_EQ(s.event(), nullptr);
    EXPECT_EQ(s.event_type(), "");
    EXPECT_FALSE(s.in_iteration());
    EXPECT_EQ(s.dimension(), 3);
    int merges = 0;
    while (replay.forward()) {
        const Event& e = *s.event();
        ASSERT_EQ(&e, &replay.events()[s.step() - 1]);
        EXPECT_EQ(s.event_type(), event_type_name(e));
        if (const auto* ep = std::get_if<ExtremePointEvent>(&e)) {
            ASSERT_EQ(s.extreme_point(), ep);
            EXPECT_EQ(s.iteration(), ep->iteration);
            EXPECT_TRUE(s.visible_faces().empty());
            EXPECT_TRUE(s.horizon().empty());
            EXPECT_EQ(s.point_status(ep->point), PointStatus::Vertex);
        }
        if (const auto* v = std::get_if<VisibleFacesEvent>(&e)) {
            EXPECT_EQ(s.visible_faces().data(), v->faces.data());
            EXPECT_EQ(s.visible_distances().size(), v->faces.size());
            ASSERT_NE(s.extreme_point(), nullptr);
            for (int f : v->faces) EXPECT_TRUE(s.face_live(f));  // deleted at new_faces
        }
        if (const auto* h = std::get_if<HorizonEvent>(&e)) {
            EXPECT_EQ(s.horizon().data(), h->edges.data());
        }
        if (const auto* nf = std::get_if<NewFacesEvent>(&e)) {
            EXPECT_EQ(s.new_faces().data(), nf->faces.data());
            EXPECT_FALSE(s.horizon().empty());
            for (int f : nf->faces) {
                ASSERT_TRUE(s.face_live(f));
                EXPECT_EQ(s.face_by_id(f).created_step, s.step());
                EXPECT_EQ(s.face_by_id(f).created_iteration, nf->iteration);
            }
            for (int f : nf->deleted_faces) EXPECT_FALSE(s.face_live(f));
        }
        if (const auto* m = std::get_if<MergeEvent>(&e)) {
            ++merges;
            ASSERT_EQ(s.merge(), m);
            EXPECT_EQ(s.face_by_id(m->face).polygon_step, s.step());
            EXPECT_FALSE(s.face_live(m->absorbed));
            if (m->reason == MergeReason::Inverted) {
                EXPECT_NE(s.inverted_face(), nullptr);
            }
        } else {
            EXPECT_EQ(s.merge(), nullptr);
        }
        if (const auto* inv = std::get_if<InvertedFaceEvent>(&e)) {
            EXPECT_EQ(s.inverted_face(), inv);
        }
        if (std::holds_alternative<DoneEvent>(e)) {
            EXPECT_FALSE(s.in_iteration());
        }
        for (std::size_t i = 0; i < s.face_count(); ++i) {
            ReplayFace f = s.face(i);
            EXPECT_EQ(f.id, s.live_face_ids()[i]);
            EXPECT_LE(f.created_step, f.polygon_step);
            EXPECT_LE(f.polygon_step, s.step());
            EXPECT_LE(f.created_iteration, s.iteration());
            EXPECT_GE(f.polygon.size(), 3u);
        }
        for (int p : s.changed_points()) EXPECT_LT(static_cast<std::size_t>(p), s.point_count());
    }
    EXPECT_GT(merges, 0);
    // The finished hull: the lattice's cube, 8 vertices and 6 faces.
    EXPECT_EQ(s.face_count(), 6u);
    std::vector<PointStatus> status(s.point_count());
    std::vector<int> face(s.point_count());
    s.fill_points(status, face);
    EXPECT_EQ(std::count(status.begin(), status.end(), PointStatus::Vertex), 8);
    EXPECT_EQ(std::count(status.begin(), status.end(), PointStatus::Assigned), 0);
    EXPECT_EQ(std::count(status.begin(), status.end(), PointStatus::Unprocessed), 0);
}

// 2-D runs: faces are edges; the fallbacks without faces: their vertices.
TEST(Replay, LowerDimensions) {
    auto all = inputs();
    for (const Input& in : all) {
        std::string name = in.name;
        if (name.find("2-D") == std::string::npos && name.find("coplanar") == std::string::npos &&
            name.find("collinear") == std::string::npos && name.find("coincident") == std::string::npos)
            continue;
        SCOPED_TRACE(name);
        Replay replay(in.points, record(in));
        replay.seek(replay.step_count() - 1);
        const auto& s = replay.state();
        std::vector<PointStatus> status(s.point_count());
        std::vector<int> face(s.point_count());
        s.fill_points(status, face);
        const auto vertices = std::count(status.begin(), status.end(), PointStatus::Vertex);
        if (name.find("collinear") != std::string::npos) {
            EXPECT_EQ(s.dimension(), 1);
            EXPECT_EQ(s.fallback(), Fallback::Segment);
            EXPECT_EQ(s.face_count(), 0u);
            EXPECT_EQ(vertices, 2);
        } else if (name.find("coincident") != std::string::npos) {
            EXPECT_EQ(s.dimension(), 0);
            EXPECT_EQ(s.fallback(), Fallback::Point);
            EXPECT_EQ(vertices, 1);
        } else {
            EXPECT_EQ(s.dimension(), 2);
            EXPECT_NE(s.normal(), Vec3{});
            EXPECT_GE(s.face_count(), 3u);
            EXPECT_EQ(static_cast<std::size_t>(vertices), s.face_count());  // a polygon: as many edges
            for (const ReplayFace& f : s.faces()) EXPECT_EQ(f.polygon.size(), 2u);
        }
    }
}

// ---- traces ---------------------------------------------------------------------------------

std::vector<std::string> json_lines(const EventLog& log) {
    std::vector<std::string> out;
    for (const Event& e : log.events()) out.push_back(event_to_json(e).dump());
    return out;
}

TEST(Trace, RoundTripKeepsEveryEvent) {
    for (const Input& in : inputs()) {
        SCOPED_TRACE(in.name);
        EventLog log = record(in);
        HullOptions options;
        options.tolerance = in.input_dimension == 2 ? 0 : 1e-12;
        const std::string bytes = encode_trace(in.points, in.input_dimension, options, log);
        EXPECT_TRUE(is_trace(bytes));
        Trace t = decode_trace(bytes, "mem.trace");
        EXPECT_EQ(t.points, in.points);
        EXPECT_EQ(t.input_dimension, in.input_dimension);
        EXPECT_EQ(t.options.tolerance, options.tolerance);
        EXPECT_EQ(t.writer_version, hullscope_version());
        EXPECT_EQ(json_lines(t.log), json_lines(log));
        EXPECT_EQ(encode_trace(t.points, t.input_dimension, t.options, t.log), bytes);  // stable
    }
}

std::string small_trace() {
    std::vector<Vec3> pts;
    for (Vec3 p : gen::lattice(3)) pts.push_back(p);  // merges, coplanar points
    pts.push_back({0.5, 0.5, 0.5});
    EventLog log;
    QuickHull3D().build(pts, {}, &log);
    return encode_trace(pts, 3, {}, log);
}

TEST(Trace, EveryTruncationIsAReadError) {
    const std::string bytes = small_trace();
    ASSERT_GT(bytes.size(), 200u);
    for (std::size_t len = 0; len < bytes.size(); ++len) {
        try {
            decode_trace(std::string_view(bytes).substr(0, len), "cut.trace");
            ADD_FAILURE() << "no error at length " << len;
        } catch (const ReadError& e) {
            const std::string what = e.what();
            ASSERT_EQ(what.rfind("cut.trace: byte ", 0), 0u) << what;
            if (len >= 8) {
                EXPECT_NE(what.find("truncated"), std::string::npos) << "length " << len << ": " << what;
            }
        }
    }
}

std::uint32_t crc32(std::string_view bytes) {  // as zlib's
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

void put_u32(std::string& s, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

// Recomputes the checksum, so that the checks behind it are what a corruption meets.
std::string resealed(std::string s) {
    put_u32(s, s.size() - 4, crc32(std::string_view(s).substr(0, s.size() - 4)));
    return s;
}

// Whatever decodes also replays: every step, without a crash.
void replay_all(Trace t) {
    Replay replay(std::move(t.points), std::move(t.log));
    while (replay.forward()) {
        (void)replay.state().faces();
        (void)replay.state().horizon();
    }
    replay.seek(replay.step_count() / 2);
    while (replay.back()) {
    }
}

TEST(Trace, FlippedBytesGiveAnErrorOrAValidTrace) {
    const std::string bytes = small_trace();
    int errors = 0, valid = 0;
    for (std::size_t at = 0; at < bytes.size(); ++at) {
        for (unsigned mask : {0x01u, 0xFFu}) {
            std::string bad = bytes;
            bad[at] = static_cast<char>(bad[at] ^ mask);
            if (at + 4 < bytes.size()) bad = resealed(bad);  // else the checksum itself is hit
            try {
                replay_all(decode_trace(bad, "flip.trace"));
                ++valid;
            } catch (const ReadError&) {
                ++errors;
            }
        }
    }
    EXPECT_GT(errors, 0);
    EXPECT_GT(valid, 0);  // resealed flips of distances and coordinates still read
    // Without resealing, the checksum catches any flip that the structure does not.
    for (std::size_t at = 0; at < bytes.size(); at += 7) {
        std::string bad = bytes;
        bad[at] = static_cast<char>(bad[at] ^ 0x10);
        EXPECT_THROW(decode_trace(bad, "flip.trace"), ReadError) << "byte " << at;
    }
}

std::string message_of(const std::string& bytes) {
    try {
        decode_trace(bytes, "t.trace");
    } catch (const ReadError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Trace, ErrorsNameTheProblem) {
    const std::string bytes = small_trace();
    EXPECT_NE(message_of("3 rbox 10 D3\n").find("t.trace: byte 0: not a hullscope trace"), std::string::npos);
    std::string v = bytes;
    put_u32(v, 8, 99);
    EXPECT_NE(message_of(v).find("byte 8: unsupported trace format version 99"), std::string::npos) << message_of(v);
    // A point count far beyond the file: refused before allocating.
    std::string big = bytes;
    const std::size_t count_at = 28 + hullscope_version().size();
    for (int i = 0; i < 8; ++i) big[count_at + i] = static_cast<char>(i == 7 ? 0x10 : 0);
    EXPECT_NE(message_of(big).find("byte " + std::to_string(count_at) + ": truncated"), std::string::npos)
        << message_of(big);
    std::string tail = bytes + "x";
    EXPECT_NE(message_of(tail).find("trailing"), std::string::npos) << message_of(tail);
    std::string flipped = bytes;
    flipped[count_at + 8 + 3] ^= 0x04;  // in the first point's x
    EXPECT_NE(message_of(flipped).find("checksum mismatch"), std::string::npos) << message_of(flipped);

    // A face id out of range: the first event after the simplex is points_reassigned; make
    // its first face an id never created.
    Trace t = decode_trace(bytes, "t.trace");
    std::size_t points_reassigned = 0;
    while (!std::holds_alternative<PointsReassignedEvent>(t.log.events()[points_reassigned])) ++points_reassigned;
    EventLog bad;
    for (std::size_t i = 0; i < t.log.size(); ++i) {
        if (i == points_reassigned) {
            PointsReassignedEvent e = std::get<PointsReassignedEvent>(t.log.events()[i]);
            std::vector<int> faces(e.faces.begin(), e.faces.end());
            faces[0] = 1000;
            e.faces = faces;
            bad.on_event(e);
        } else {
            bad.on_event(t.log.events()[i]);
        }
    }
    const std::string m = message_of(encode_trace(t.points, 3, {}, bad));
    EXPECT_NE(m.find("(points_reassigned): face 1000 was never created"), std::string::npos) << m;
}

TEST(Trace, OpenRunReadsPointFilesAndTraces) {
    const std::string dir = ::testing::TempDir();
    const std::string points = dir + "/replay_open.xyz", trace = dir + "/replay_open.bin";
    std::vector<Vec3> pts = gen::uniform_ball(200, 12);
    {
        std::ofstream out(points);
        for (Vec3 p : pts) {
            char line[128];
            std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
            out << line;
        }
    }
    hullscope::Run built = open_run(points);
    EXPECT_FALSE(built.from_trace);
    EXPECT_EQ(built.points, pts);
    write_trace(trace, built.points, built.input_dimension, built.options, built.log);
    hullscope::Run read = open_run(trace);  // no .trace extension: found by its magic
    EXPECT_TRUE(read.from_trace);
    EXPECT_EQ(read.points, pts);
    EXPECT_EQ(read.writer_version, hullscope_version());
    EXPECT_EQ(json_lines(read.log), json_lines(built.log));
    Replay replay(std::move(read));
    replay.seek(replay.step_count() - 1);
    EXPECT_GT(replay.state().face_count(), 4u);
    EXPECT_THROW(open_run(dir + "/no-such-file.trace"), ReadError);
    std::remove(points.c_str());
    std::remove(trace.c_str());
}

}  // namespace
