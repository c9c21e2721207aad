// The replay engine against HullState (events applied from scratch), forward/back symmetry,
// the iteration context, and trace files: round trip, truncation, corruption.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <span>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "hullscope/event_json.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_state.hpp"
#include "hullscope/iterations.hpp"
#include "hullscope/speaker_notes.hpp"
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

// face_versions lists every polygon a face had, with the step that set it, as HullState's
// forward application of the events makes them, whatever the replay's current step.
TEST(Replay, FaceVersionsAreEveryPolygonAFaceHad) {
    std::size_t changed = 0;  // faces with more than one polygon: merges and removed vertices
    for (const Input& in : inputs()) {
        SCOPED_TRACE(in.name);
        Replay replay(in.points, record(in));
        replay.seek(replay.step_count() / 2);  // the versions do not depend on the step
        HullState reference(in.points.size());
        std::vector<std::vector<std::pair<std::size_t, std::vector<int>>>> seen;  // by face id
        for (std::size_t k = 1; k < replay.step_count(); ++k) {
            reference.apply(replay.events()[k - 1]);
            for (int f : reference.live_faces()) {
                if (static_cast<std::size_t>(f) >= seen.size()) seen.resize(static_cast<std::size_t>(f) + 1);
                auto& versions = seen[static_cast<std::size_t>(f)];
                if (versions.empty() || versions.back().second != reference.polygon(f))
                    versions.push_back({k, reference.polygon(f)});
            }
        }
        // (The collinear and coincident runs make no faces: nothing to list.)
        for (std::size_t f = 0; f < seen.size(); ++f) {
            const std::vector<ReplayFace> got = replay.face_versions(static_cast<int>(f));
            ASSERT_EQ(got.size(), seen[f].size()) << "face " << f;
            changed += got.size() > 1;
            for (std::size_t v = 0; v < got.size(); ++v) {
                EXPECT_EQ(got[v].polygon_step, seen[f][v].first) << "face " << f << " version " << v;
                EXPECT_EQ(std::vector<int>(got[v].polygon.begin(), got[v].polygon.end()), seen[f][v].second)
                    << "face " << f << " version " << v;
                EXPECT_EQ(got[v].created_step, seen[f][0].first) << "face " << f;
            }
        }
        EXPECT_TRUE(replay.face_versions(-1).empty());
        EXPECT_TRUE(replay.face_versions(static_cast<int>(seen.size()) + 1000).empty());
    }
    EXPECT_GT(changed, 10u);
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

// The iteration context as the header defines it, worked out here in one pass over the
// events (event indices, -1 for none): what the engine's scan back from the current event
// must find at every step, however the step was reached.
struct ExpectedContext {
    long stage = -1, ep = -1, visible = -1, horizon = -1, cone_deleted = -1, cone_made = -1, merge = -1,
         inverted = -1;
    int iteration = 0;
};

std::vector<ExpectedContext> expected_contexts(EventLog::Events events) {
    std::vector<ExpectedContext> out(1);  // step 0: nothing
    ExpectedContext c;
    for (std::size_t j = 0; j < events.size(); ++j) {
        const Event& e = events[j];
        const long at = static_cast<long>(j);
        if (const auto* stage = std::get_if<StageEvent>(&e)) {
            c = ExpectedContext{};  // a new step of the algorithm
            c.stage = at;
            c.iteration = stage->number;
        } else if (const auto* done = std::get_if<DoneEvent>(&e)) {
            c.iteration = done->iterations;
        }
        // A decision ends the merge (and, unless it is the repairing merge, the inverted face)
        // of the events before it.
        if (event_info(e).layer == Layer::Decision) {
            const auto* m = std::get_if<MergeEvent>(&e);
            c.merge = m ? at : -1;
            if (std::holds_alternative<InvertedFaceEvent>(e)) c.inverted = at;
            else if (!m || m->reason != MergeReason::Inverted) c.inverted = -1;
        }
        if (std::holds_alternative<ExtremePointEvent>(e)) c.ep = at;
        if (std::holds_alternative<VisibleFacesEvent>(e)) c.visible = at;
        if (std::holds_alternative<HorizonEvent>(e)) c.horizon = at;
        // The cone: the first faces deleted and the first made after the horizon.
        if (c.horizon >= 0 && c.cone_deleted < 0 && std::holds_alternative<FacesDeletedEvent>(e)) c.cone_deleted = at;
        if (c.horizon >= 0 && c.cone_made < 0 && std::holds_alternative<FacesCreatedEvent>(e)) c.cone_made = at;
        out.push_back(c);
    }
    return out;
}

template <class T, class F> auto part_of(EventLog::Events events, long at, F get) {
    using Span = decltype(get(std::declval<const T&>()));
    return at < 0 ? Span() : get(std::get<T>(events[static_cast<std::size_t>(at)]));
}

template <class T> const T* event_at(EventLog::Events events, long at) {
    return at < 0 ? nullptr : std::get_if<T>(&events[static_cast<std::size_t>(at)]);
}

template <class T> bool same_span(std::span<const T> a, std::span<const T> b) {
    return a.data() == b.data() && a.size() == b.size();
}

// The replay at step k (reached by whatever moves) against the expected context and the
// faces' ages as the current event implies them.
void expect_context_at(const Replay& replay, std::size_t k, const std::vector<ExpectedContext>& expected) {
    SCOPED_TRACE("step " + std::to_string(k));
    const auto& s = replay.state();
    const auto events = replay.events();
    ASSERT_EQ(s.step(), k);
    if (k == 0) {
        EXPECT_EQ(s.event(), nullptr);
        EXPECT_EQ(s.event_type(), "");
        EXPECT_FALSE(s.in_iteration());
        EXPECT_EQ(s.iteration(), 0);
        EXPECT_TRUE(s.changed_points().empty());
        EXPECT_EQ(s.face_count(), 0u);
        return;
    }
    const Event& e = events[k - 1];
    const ExpectedContext& c = expected[k];
    ASSERT_EQ(s.event(), &e);
    EXPECT_EQ(s.event_type(), event_type_name(e, s.dimension()));
    EXPECT_EQ(s.stage(), event_at<StageEvent>(events, c.stage));
    EXPECT_EQ(s.in_iteration(), c.ep >= 0);
    const auto* ep = event_at<ExtremePointEvent>(events, c.ep);
    EXPECT_EQ(s.extreme_point(), ep);
    EXPECT_TRUE(same_span(s.visible_faces(),
                          part_of<VisibleFacesEvent>(events, c.visible, [](const auto& v) { return v.faces; })));
    EXPECT_TRUE(same_span(s.visible_distances(),
                          part_of<VisibleFacesEvent>(events, c.visible, [](const auto& v) { return v.distances; })));
    EXPECT_TRUE(same_span(s.horizon(), part_of<HorizonEvent>(events, c.horizon, [](const auto& h) { return h.edges; })));
    EXPECT_TRUE(same_span(s.new_faces(),
                          part_of<FacesCreatedEvent>(events, c.cone_made, [](const auto& n) { return n.faces; })));
    EXPECT_TRUE(same_span(s.deleted_faces(),
                          part_of<FacesDeletedEvent>(events, c.cone_deleted, [](const auto& n) { return n.faces; })));
    EXPECT_EQ(s.merge(), event_at<MergeEvent>(events, c.merge));
    EXPECT_EQ(s.inverted_face(), event_at<InvertedFaceEvent>(events, c.inverted));
    EXPECT_EQ(s.iteration(), c.iteration);
    const auto* merge = std::get_if<MergeEvent>(&e);

    if (const auto* v = std::get_if<VisibleFacesEvent>(&e)) {
        for (int f : v->faces) EXPECT_TRUE(s.face_live(f));  // deleted after the horizon
    }
    if (const auto* made = std::get_if<FacesCreatedEvent>(&e)) {
        for (int f : made->faces) {
            ASSERT_TRUE(s.face_live(f));
            EXPECT_EQ(s.face_by_id(f).created_step, k);
            EXPECT_EQ(s.face_by_id(f).created_iteration, c.iteration);
        }
    }
    if (const auto* gone = std::get_if<FacesDeletedEvent>(&e)) {
        for (int f : gone->faces) EXPECT_FALSE(s.face_live(f));
    }
    if (const auto* changed = std::get_if<FacesChangedEvent>(&e)) {
        for (int f : changed->faces) {
            ASSERT_TRUE(s.face_live(f));
            EXPECT_EQ(s.face_by_id(f).polygon_step, k);
        }
    }
    if (merge != nullptr) {  // the decision: the faces are still as they were
        EXPECT_TRUE(s.face_live(merge->face));
        EXPECT_TRUE(s.face_live(merge->absorbed));
    }
    ASSERT_EQ(s.live_face_ids().size(), s.face_count());
    for (std::size_t i = 0; i < s.face_count(); ++i) {
        ReplayFace f = s.face(i);
        EXPECT_EQ(f.id, s.live_face_ids()[i]);
        EXPECT_TRUE(s.face_live(f.id));
        EXPECT_LE(f.created_step, f.polygon_step);
        EXPECT_LE(f.polygon_step, k);
        EXPECT_LE(f.created_iteration, s.iteration());
        EXPECT_GE(f.polygon.size(), s.dimension() == 2 ? 2u : 3u);
    }
}

// The iteration context names the right events, and faces carry their age: at every step
// forward, back, and after seeks.
TEST(Replay, IterationContext) {
    auto all = inputs();
    // Near-duplicate clusters: cone faces come out inverted and are repaired by merges.
    const Input clusters{"clusters", gen::clusters(100, 23, 3e-14, 16)};
    for (const Input& in : {all[1], all[0], all[3], all[5], all[9], clusters}) {  // merges, flat, 2-D
        SCOPED_TRACE(in.name);
        Replay replay(in.points, record(in));
        const auto expected = expected_contexts(replay.events());
        if (std::string(in.name) == "clusters") {
            int repairs = 0;
            for (const Event& e : replay.events()) {
                const auto* m = std::get_if<MergeEvent>(&e);
                repairs += m != nullptr && m->reason == MergeReason::Inverted;
            }
            EXPECT_GT(repairs, 0);
        }
        ASSERT_EQ(expected.size(), replay.step_count());
        expect_context_at(replay, 0, expected);
        for (std::size_t k = 1; replay.forward(); ++k) ASSERT_NO_FATAL_FAILURE(expect_context_at(replay, k, expected));
        for (std::size_t k = replay.step(); replay.back();) ASSERT_NO_FATAL_FAILURE(expect_context_at(replay, --k, expected));
        gen::Rng rng(3);
        for (int i = 0; i < 200; ++i) {
            const std::size_t k = rng.below(replay.step_count());
            replay.seek(k);
            ASSERT_NO_FATAL_FAILURE(expect_context_at(replay, k, expected));
        }
    }
}

// The lattice and points inside: merges; the finished hull is the lattice's cube, 8 vertices
// and 6 faces.
TEST(Replay, LatticeEndsAsACube) {
    Input in = inputs()[1];
    Replay replay(in.points, record(in));
    const auto& s = replay.state();
    EXPECT_EQ(s.dimension(), 3);
    int merges = 0;
    while (replay.forward()) merges += s.merge() != nullptr;
    EXPECT_GT(merges, 0);
    EXPECT_EQ(s.face_count(), 6u);
    std::vector<PointStatus> status(s.point_count());
    std::vector<int> face(s.point_count());
    s.fill_points(status, face);
    EXPECT_EQ(std::count(status.begin(), status.end(), PointStatus::Vertex), 8);
    EXPECT_EQ(std::count(status.begin(), status.end(), PointStatus::Assigned), 0);
    EXPECT_EQ(std::count(status.begin(), status.end(), PointStatus::Unprocessed), 0);
}

// Every point whose status or face differs between two neighbouring steps (all points read
// with fill_points on both) is listed by changed_points() of the later step, that is, of the
// event between them: after forward() the list of the step reached, after back() the list of
// the step left. The documented exception: coplanar points handed by a merge from an absorbed
// face to the survivor.
struct PointTable {
    std::vector<PointStatus> status;
    std::vector<int> face;
};

PointTable read_points(const Replay& r) {
    PointTable t{std::vector<PointStatus>(r.state().point_count()), std::vector<int>(r.state().point_count())};
    r.state().fill_points(t.status, t.face);
    return t;
}

// `earlier` and `later` are the tables at steps k - 1 and k, `listed` is changed_points() at
// step k, the event between them events()[k - 1]. Returns how many changed points were
// checked.
std::size_t expect_changes_listed(const PointTable& earlier, const PointTable& later, std::span<const int> listed,
                                  const Event& event, std::size_t k) {
    std::vector<char> in_list(earlier.status.size(), 0);
    for (int p : listed) {
        EXPECT_GE(p, 0) << "step " << k;
        EXPECT_LT(static_cast<std::size_t>(p), in_list.size()) << "step " << k;
        if (p >= 0 && static_cast<std::size_t>(p) < in_list.size()) in_list[static_cast<std::size_t>(p)] = 1;
    }
    // The one exception: faces deleted `into` a face hand it their coplanar points unlisted.
    const auto* gone = std::get_if<FacesDeletedEvent>(&event);
    auto absorbed = [&](int f) { return std::find(gone->faces.begin(), gone->faces.end(), f) != gone->faces.end(); };
    std::size_t changes = 0;
    for (std::size_t p = 0; p < in_list.size(); ++p) {
        if (earlier.status[p] == later.status[p] && earlier.face[p] == later.face[p]) continue;
        ++changes;
        if (in_list[p]) continue;
        const bool handed_over = gone != nullptr && gone->into >= 0 && earlier.status[p] == PointStatus::Coplanar &&
                                 later.status[p] == PointStatus::Coplanar && absorbed(earlier.face[p]) &&
                                 later.face[p] == gone->into;
        EXPECT_TRUE(handed_over) << "step " << k << " (" << event_type_name(event) << "): point " << p
                                 << " went from " << point_status_name(earlier.status[p]) << " " << earlier.face[p]
                                 << " to " << point_status_name(later.status[p]) << " " << later.face[p]
                                 << " but is not in changed_points()";
        if (!handed_over) return changes;  // one message a step is enough
    }
    return changes;
}

TEST(Replay, ChangedPointsListEveryChange) {
    const std::vector<Input> runs = {
        inputs()[1],                                        // the lattice and points inside: merges
        {"cube-surface", gen::cube_surface(1500, 5)},      // merges handing coplanar points on
        {"sphere", gen::on_sphere(1500, 4)},
        {"square (2-D input)", gen::uniform_square(400, 9), 2},
    };
    for (const Input& in : runs) {
        SCOPED_TRACE(in.name);
        Replay replay(in.points, record(in));
        const auto events = replay.events();
        EXPECT_TRUE(replay.state().changed_points().empty());
        PointTable here = read_points(replay);
        std::vector<std::vector<int>> lists(1);  // changed_points() at each step, going forward
        std::size_t changes = 0, handovers = 0;
        while (replay.forward()) {
            const std::size_t k = replay.step();
            PointTable next = read_points(replay);
            const auto listed = replay.state().changed_points();
            lists.emplace_back(listed.begin(), listed.end());
            changes += expect_changes_listed(here, next, listed, events[k - 1], k);
            // A merge's hand-over: its faces deleted into the survivor.
            if (const auto* gone = std::get_if<FacesDeletedEvent>(&events[k - 1]); gone && gone->into >= 0)
                for (std::size_t p = 0; p < next.face.size(); ++p)
                    handovers += here.status[p] == PointStatus::Coplanar && next.status[p] == PointStatus::Coplanar &&
                                 here.face[p] != next.face[p];
            here = std::move(next);
        }
        EXPECT_GT(changes, in.points.size());  // the check saw real changes
        if (std::string(in.name) == "cube-surface") {
            EXPECT_GT(handovers, 0u);  // and the exception was met
        }
        // Back: the step left lists what the step reached differs by.
        while (replay.step() > 0) {
            const std::size_t k = replay.step();
            const std::vector<int> listed(replay.state().changed_points().begin(),
                                          replay.state().changed_points().end());
            EXPECT_EQ(listed, lists[k]);  // the same list, however the step was reached
            ASSERT_TRUE(replay.back());
            PointTable prev = read_points(replay);
            expect_changes_listed(prev, here, listed, events[k - 1], k);
            here = std::move(prev);
        }
        // After seeks too: one step on from anywhere.
        gen::Rng rng(8);
        for (int i = 0; i < 100; ++i) {
            const std::size_t k = 1 + rng.below(replay.step_count() - 1);
            replay.seek(k - 1);
            PointTable before = read_points(replay);
            replay.forward();
            ASSERT_EQ(replay.step(), k);
            expect_changes_listed(before, read_points(replay), replay.state().changed_points(), events[k - 1], k);
        }
    }
}

// A run long enough for many keyframes: seeks that restore them (and walk from them forward or
// back) match HullState, and so do steps after a restore.
TEST(Replay, SeeksAcrossKeyframes) {
    const std::vector<Vec3> pts = gen::on_sphere(10000, 13);
    Replay replay(pts, record({"sphere", pts}));
    ASSERT_GE(replay.memory().keyframe_count, 20u);
    gen::Rng rng(17);
    std::vector<std::size_t> targets;
    for (int i = 0; i < 30; ++i) targets.push_back(rng.below(replay.step_count()));
    targets.push_back(replay.step_count() - 1);
    std::sort(targets.begin(), targets.end());
    HullState reference(pts.size());
    std::size_t applied = 0;
    for (std::size_t k : targets) {
        while (applied < k) reference.apply(replay.events()[applied++]);
        const Snapshot want = snapshot(reference, pts.size());
        for (std::size_t from : {std::size_t(0), replay.step_count() - 1, rng.below(replay.step_count())}) {
            replay.seek(from);
            replay.seek(k);
            ASSERT_EQ(replay.step(), k);
            ASSERT_TRUE(snapshot(replay) == want) << "step " << k << " from " << from;
        }
        // One step each way from a restored keyframe's neighbourhood.
        if (replay.forward()) {
            ASSERT_TRUE(replay.back());
            ASSERT_TRUE(snapshot(replay) == want) << "forward and back at " << k;
        }
    }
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

// A trace of points beyond the range a build accepts cannot hold a build's events (a build
// refuses them and records none): with events, such a trace is refused, checksum and all; any
// scale within the range reads, and so do such points without events.
TEST(Trace, PointsBeyondTheBuildRangeWithEventsAreRefused) {
    std::vector<Vec3> pts;
    for (Vec3 p : gen::lattice(3)) pts.push_back(p);  // coordinates 0, 1, 2
    EventLog log;
    QuickHull3D().build(pts, {}, &log);
    ASSERT_GT(log.size(), 0u);
    auto scaled = [&](double s) {
        std::vector<Vec3> q = pts;
        for (Vec3& p : q) p = p * s;
        return q;
    };
    for (double s : {1e20, 1e-60, 1e69}) {
        const Trace t = decode_trace(encode_trace(scaled(s), 3, {}, log), "in.trace");
        EXPECT_EQ(t.points, scaled(s)) << s;
    }
    for (double s : {1e71, 1e-71, 1e300}) {
        try {
            decode_trace(encode_trace(scaled(s), 3, {}, log), "out.trace");
            ADD_FAILURE() << "a trace of points scaled by " << s << " with events read";
        } catch (const ReadError& e) {
            EXPECT_NE(std::string(e.what()).find("outside the range"), std::string::npos) << e.what();
        }
        EXPECT_EQ(decode_trace(encode_trace(scaled(s), 3, {}, EventLog{}), "none.trace").points, scaled(s));
    }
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

// A trace of format 1 (written by hullscope before horizons kept their outside distances)
// still reads: the same events as a build today, the outside distances not recorded.
TEST(Trace, FormatOneStillReads) {
    std::ifstream f(std::string(HULLSCOPE_TEST_DATA_DIR) + "/cube40_format1.trace", std::ios::binary);
    ASSERT_TRUE(f) << "tests/data/cube40_format1.trace";
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes[8], 1);  // the format version's low byte
    Trace old = decode_trace(bytes, "cube40_format1.trace");
    EventLog now;
    QuickHull3D().build(old.points, old.options, &now);
    ASSERT_EQ(old.log.size(), now.size());
    int horizons = 0;
    for (std::size_t i = 0; i < now.size(); ++i) {
        nlohmann::json a = event_to_json(old.log.events()[i]), b = event_to_json(now.events()[i]);
        if (const auto* h = std::get_if<HorizonEvent>(&now.events()[i])) {
            ++horizons;
            const auto& oh = std::get<HorizonEvent>(old.log.events()[i]);
            ASSERT_EQ(oh.edges.size(), h->edges.size()) << "event " << i;
            for (std::size_t k = 0; k < h->edges.size(); ++k) {
                EXPECT_TRUE(std::isnan(oh.edges[k].outside_distance));
                EXPECT_TRUE(std::isfinite(h->edges[k].outside_distance));
            }
            for (auto* j : {&a, &b})
                for (auto& edge : j->at("edges")) edge.erase("outside_distance");
        }
        EXPECT_EQ(a.dump(), b.dump()) << "event " << i;
    }
    EXPECT_GT(horizons, 5);
    replay_all(std::move(old));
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
    put_u32(v, 8, 0);
    EXPECT_NE(message_of(v).find("byte 8: unsupported trace format version 0 (this hullscope reads versions 1 to 4)"),
              std::string::npos)
        << message_of(v);
    // A vertex limit no hull can meet.
    std::string limit = bytes;
    put_u32(limit, 24, 3);
    EXPECT_NE(message_of(limit).find("byte 24: vertex limit 3 (expected 0 for none, or 4 and more)"), std::string::npos)
        << message_of(limit);
    // A point count far beyond the file: refused before allocating.
    std::string big = bytes;
    const std::size_t count_at = 32 + hullscope_version().size();
    for (int i = 0; i < 8; ++i) big[count_at + i] = static_cast<char>(i == 7 ? 0x10 : 0);
    EXPECT_NE(message_of(big).find("byte " + std::to_string(count_at) + ": truncated"), std::string::npos)
        << message_of(big);
    std::string tail = bytes + "x";
    EXPECT_NE(message_of(tail).find("trailing"), std::string::npos) << message_of(tail);
    std::string flipped = bytes;
    flipped[count_at + 8 + 3] ^= 0x04;  // in the first point's x
    EXPECT_NE(message_of(flipped).find("checksum mismatch"), std::string::npos) << message_of(flipped);

    // A face id out of range: in the first points_moved that names faces (the points assigned
    // after the simplex), make the first face an id never created.
    Trace t = decode_trace(bytes, "t.trace");
    auto names_faces = [](const Event& e) {
        const auto* moved = std::get_if<PointsMovedEvent>(&e);
        return moved && !moved->faces.empty();
    };
    std::size_t assigned = 0;
    while (!names_faces(t.log.events()[assigned])) ++assigned;
    EventLog bad;
    for (std::size_t i = 0; i < t.log.size(); ++i) {
        if (i == assigned) {
            PointsMovedEvent e = std::get<PointsMovedEvent>(t.log.events()[i]);
            std::vector<int> faces(e.faces.begin(), e.faces.end());
            faces[0] = 1000;
            e.faces = faces;
            bad.on_event(e);
        } else {
            bad.on_event(t.log.events()[i]);
        }
    }
    const std::string m = message_of(encode_trace(t.points, 3, {}, bad));
    EXPECT_NE(m.find("(points_moved): faces: 1000 was never made"), std::string::npos) << m;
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

// The trace written as the run goes is byte for byte the one encoded from its EventLog, to a
// file (whose event count is written over at the end) and to a pipe (which gets it in order),
// for runs long enough to pass through the writer's buffer many times.
TEST(Trace, WriterAsTheRunGoesGivesTheEncodedBytes) {
    const std::string dir = ::testing::TempDir();
    for (const std::vector<Vec3>& pts : {gen::on_sphere(3000, 5), gen::lattice(6), gen::uniform_cube(5, 2)}) {
        EventLog log;
        QuickHull3D().build(pts, {}, &log);
        const std::string expected = encode_trace(pts, 3, {}, log);
        const std::string file = dir + "/writer.trace";
        {
            TraceWriter writer(file, pts, 3, {});
            QuickHull3D().build(pts, {}, &writer);
            EXPECT_EQ(writer.events(), log.size());
            EXPECT_EQ(writer.finish(), expected.size());
        }
        std::ifstream in(file, std::ios::binary);
        EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), expected);
        std::remove(file.c_str());

        const std::string fifo = dir + "/writer.fifo";
        std::remove(fifo.c_str());
        ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
        std::string piped;
        std::thread reader([&] {
            std::ifstream pipe(fifo, std::ios::binary);
            piped.assign(std::istreambuf_iterator<char>(pipe), {});
        });
        {
            TraceWriter writer(fifo, pts, 3, {});
            QuickHull3D().build(pts, {}, &writer);
            EXPECT_EQ(writer.finish(), expected.size());
        }
        reader.join();
        EXPECT_EQ(piped, expected);
        std::remove(fifo.c_str());
    }
    EXPECT_THROW(TraceWriter(dir + "/no/such/dir/x.trace", {}, 3, {}), std::runtime_error);
}

}  // namespace

TEST(Replay, StepAfterEvent) {
    std::vector<Vec3> points = gen::lattice(4);
    EventLog log;
    QuickHull3D().build(points, {}, &log);
    std::size_t merges = 0;
    for (const Event& e : log.events()) merges += std::holds_alternative<MergeEvent>(e);
    ASSERT_GT(merges, 1u);
    for (std::size_t nth = 1; nth <= merges; ++nth) {
        const std::optional<std::size_t> step = step_after_event(log, "merge", nth);
        ASSERT_TRUE(step) << nth;
        EXPECT_TRUE(std::holds_alternative<MergeEvent>(log.events()[*step - 1]));
        std::size_t before = 0;
        for (std::size_t i = 0; i + 1 < *step; ++i) before += std::holds_alternative<MergeEvent>(log.events()[i]);
        EXPECT_EQ(before, nth - 1) << "the step after the " << nth << "-th merge";
    }
    std::size_t count = 0;
    EXPECT_FALSE(step_after_event(log, "merge", merges + 1, &count));
    EXPECT_EQ(count, merges);
    EXPECT_FALSE(step_after_event(log, "merge", 0));
    EXPECT_FALSE(step_after_event(log, "no_such_type", 1, &count));
    EXPECT_EQ(count, 0u);
}

TEST(Iterations, AGreedyRunsSheetIsItsHullAtEachDoublingOfVertices) {
    HullOptions greedy;
    greedy.max_vertices = 70;
    const auto points = gen::uniform_ball(5000, 2);
    EventLog log;
    QuickHull3D().build(points, greedy, &log);
    const auto starts = iteration_starts(log, points.size());
    ASSERT_EQ(starts.size(), 66u);  // 4 vertices, then one an iteration
    for (std::size_t i = 0; i < starts.size(); ++i) {
        EXPECT_EQ(starts[i].vertices, static_cast<int>(4 + i));
        EXPECT_TRUE(std::holds_alternative<StageEvent>(log.events()[starts[i].step]));
        EXPECT_TRUE(std::holds_alternative<ExtremePointEvent>(log.events()[starts[i].extreme_step - 1]));
    }
    const std::vector<std::size_t> steps = doubling_vertex_steps(log, points.size());
    ASSERT_EQ(steps.size(), 5u);  // 8, 16, 32, 64 and the end
    HullState state(points.size());
    std::size_t k = 0;
    std::vector<int> seen;
    for (const Event& e : log.events()) {
        state.apply(e);
        ++k;
        if (std::find(steps.begin(), steps.end(), k) != steps.end())
            seen.push_back(static_cast<int>(state.vertices().size()));
    }
    EXPECT_EQ(seen, (std::vector<int>{8, 16, 32, 64, 70}));
}


// The notes say every event of every run in plain words, a 2-D run's in edges and lines, and
// each event type gets its own sentence (no catch-all for a type the notes forgot).
TEST(SpeakerNotes, EveryEventInPlainWords) {
    std::map<std::size_t, std::string> by_type;  // the note of each event type's first event, 3-D runs
    for (const Input& in : inputs()) {
        SCOPED_TRACE(in.name);
        Replay replay(in.points, record(in));
        replay.seek(replay.step_count() - 1);
        const int dimension = replay.state().dimension();
        for (std::size_t i = 0; i < replay.events().size(); ++i) {
            const Event& e = replay.events()[i];
            const std::string note = speaker_note(e, dimension);
            ASSERT_GT(note.size(), 20u) << "event " << i << " (" << event_infos()[e.index()].name << ")";
            EXPECT_TRUE(note.back() == '.') << note;
            if (dimension == 2) {
                EXPECT_EQ(note.find("face"), std::string::npos) << note;
                EXPECT_EQ(note.find("plane"), std::string::npos) << note;
            }
            if (dimension == 3 && !by_type.count(e.index())) by_type[e.index()] = note;
        }
    }
    // The types a 3-D build emits, each with a sentence of its own.
    std::set<std::string> distinct;
    for (const auto& [type, note] : by_type) distinct.insert(note);
    EXPECT_GE(by_type.size(), 9u);
    EXPECT_EQ(distinct.size(), by_type.size());
    EXPECT_NE(speaker_note(ExtremePointEvent{}, 3).find("farthest above its plane"), std::string::npos);
    EXPECT_NE(speaker_note(ExtremePointEvent{}, 2).find("farthest above its line"), std::string::npos);
}

TEST(SpeakerNotes, GlossaryNamesEachTermOnce) {
    std::set<std::string_view> terms;
    for (const GlossaryEntry& e : glossary()) {
        EXPECT_FALSE(e.meaning.empty()) << e.term;
        EXPECT_TRUE(terms.insert(e.term).second) << e.term;
    }
    for (std::string_view term : {"extreme point (EP)", "horizon", "cone", "tolerance", "inverted face"})
        EXPECT_TRUE(terms.count(term)) << term;
}
