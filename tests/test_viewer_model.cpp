// The viewer's model (ui/), without a window: iteration jumps, breakpoints, play, the event
// filter, the inspector's reports, camera control, picking and the background loader. Each
// check compares with facts read independently from the replay's states.
#include <gtest/gtest.h>

#include <cstdlib>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hullscope/camera.hpp"
#include "hullscope/catalogue.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_properties.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/reduce/predicates.hpp"
#include "hullscope/polygon_mesh_io.hpp"
#include "hullscope/replay_scene.hpp"
#include "hullscope/text.hpp"
#include "hullscope/trace_io.hpp"

#include "hull_editor.hpp"
#include "inspect.hpp"
#include "run_loader.hpp"
#include "query_tool.hpp"
#include "input_reducer.hpp"
#include "run_export.hpp"
#include "text_layout.hpp"
#include "timeline.hpp"
#include "view_control.hpp"

namespace hullscope::ui {
namespace {

Replay replay_of(std::vector<Vec3> points, const HullOptions& options = {}) {
    EventLog log;
    QuickHull3D().build(points, options, &log);
    return Replay(std::move(points), std::move(log));
}

// Every point's status and face at the replay's current step.
struct Snapshot {
    std::vector<PointStatus> status;
    std::vector<int> face;
    std::set<int> live;
};
Snapshot snapshot(const Replay& r) {
    Snapshot s;
    s.status.resize(r.points().size());
    s.face.resize(r.points().size());
    r.state().fill_points(s.status, s.face);
    for (int id : r.state().live_face_ids()) s.live.insert(id);
    return s;
}

// Text wraps at spaces only: a number stays whole where ImGui would break it after its '.'.
TEST(TextLayout, WrapsAtSpacesNeverInsideANumber) {
    auto monospace = [](std::string_view s) { return 7.0f * static_cast<float>(s.size()); };
    auto lines_of = [&](std::string_view text, float width) {
        std::vector<std::string> out;
        for (const auto& [b, e] : wrap_at_spaces(text, width, monospace)) out.emplace_back(text.substr(b, e - b));
        return out;
    };
    using V = std::vector<std::string>;
    // 12 characters fit a line of 84 pixels.
    EXPECT_EQ(lines_of("distance 1.83e-15 above", 84), (V{"distance", "1.83e-15", "above"}));
    EXPECT_EQ(lines_of("ab cd ef gh", 84), (V{"ab cd ef gh"}));
    EXPECT_EQ(lines_of("ab cd ef gh ij", 84), (V{"ab cd ef gh", "ij"}));
    EXPECT_EQ(lines_of("a-very-long-word-indeed x", 84), (V{"a-very-long-word-indeed", "x"}));
    EXPECT_EQ(lines_of("one\ntwo  three", 84), (V{"one", "two  three"}));
    EXPECT_EQ(lines_of("", 84), (V{""}));
    // Every word comes out whole, on one line, in order.
    const std::string text = "tolerance 1.4432899320127035e-15, limit 6.26e-15; point 17. ok";
    std::string joined;
    for (const std::string& line : lines_of(text, 70)) joined += (joined.empty() ? "" : " ") + line;
    EXPECT_EQ(joined, text);
}

// Steps at a lecture's pace: decisions pass over every mutation and stage, both ways, and
// stop at the ends; events are one at a time; iterations are the iteration jumps.
TEST(Timeline, GranularityStepsOverBookkeeping) {
    Replay r = replay_of(gen::demo_points());
    const std::size_t last = r.step_count() - 1;
    const auto events = r.events();
    const auto is_decision = [&](std::size_t k) {
        return event_info(events[k - 1]).layer == Layer::Decision || std::holds_alternative<DoneEvent>(events[k - 1]);
    };
    std::size_t visited = 0;
    for (std::size_t k = 0; k < last; k = step_by_granularity(r, k, Granularity::Decisions, +1)) {
        const std::size_t next = step_by_granularity(r, k, Granularity::Decisions, +1);
        ASSERT_GT(next, k);
        ASSERT_TRUE(is_decision(next)) << next;
        for (std::size_t between = k + 1; between < next; ++between) ASSERT_FALSE(is_decision(between)) << between;
        EXPECT_EQ(step_by_granularity(r, next, Granularity::Decisions, -1), k == 0 || is_decision(k) ? k : 0);
        ++visited;
    }
    EXPECT_GT(visited, 10u);
    EXPECT_EQ(step_by_granularity(r, last, Granularity::Decisions, +1), last);
    EXPECT_EQ(step_by_granularity(r, 0, Granularity::Decisions, -1), 0u);
    EXPECT_EQ(step_by_granularity(r, 7, Granularity::Events, +1), 8u);
    EXPECT_EQ(step_by_granularity(r, 0, Granularity::Events, -1), 0u);
    EXPECT_EQ(step_by_granularity(r, last, Granularity::Events, +1), last);
    for (std::size_t k : {std::size_t(0), std::size_t(12), last})
        EXPECT_EQ(step_by_granularity(r, k, Granularity::Iterations, +1), next_iteration_step(r, k));
    EXPECT_EQ(granularity_named("decisions"), Granularity::Decisions);
    EXPECT_FALSE(granularity_named("decision").has_value());
}

TEST(Timeline, IterationJumpsLandOnIterationStarts) {
    Replay r = replay_of(gen::demo_points());
    const std::size_t last = r.step_count() - 1;
    auto starts = [&](std::size_t k) {
        if (k == last) return true;
        if (k == 0) return false;
        const auto* stage = std::get_if<StageEvent>(&r.events()[k - 1]);  // an iteration, the finish
        return (stage && stage->kind != StageKind::Setup) || std::holds_alternative<DoneEvent>(r.events()[k - 1]);
    };
    for (std::size_t k = 0; k <= last; ++k) {
        const std::size_t next = next_iteration_step(r, k);
        EXPECT_GT(next, std::min(k, last - 1)) << k;
        EXPECT_TRUE(starts(next)) << k;
        for (std::size_t j = k + 1; j < next; ++j) EXPECT_FALSE(starts(j) && j != last) << k << " skips " << j;
        const std::size_t prev = previous_iteration_step(r, k);
        EXPECT_LT(prev, std::max<std::size_t>(k, 1)) << k;
        EXPECT_TRUE(prev == 0 || starts(prev)) << k;
        for (std::size_t j = prev + 1; j < k; ++j) EXPECT_FALSE(starts(j) && j != last) << k << " skips back over " << j;
    }
}

// Whenever a point's status changes between two steps, a breakpoint on it stops at the later
// step; and it stops nowhere its status and face stay and it is not the extreme point.
TEST(Timeline, TheOutsideCurveHasAPointAnIterationAndItsVertexCount) {
    HullOptions greedy;
    greedy.max_vertices = 30;
    Replay r = replay_of(gen::uniform_ball(2000, 3), greedy);
    const OutsideCurve c = outside_curve(r);
    // The simplex's 4 vertices, one more an iteration (a ball has nothing to merge), 26 iterations.
    ASSERT_EQ(c.distance.size(), 26u);
    ASSERT_EQ(c.vertices.size(), c.distance.size());
    for (std::size_t i = 0; i < c.vertices.size(); ++i) EXPECT_EQ(c.vertices[i], static_cast<int>(4 + i));
    // Each step is that of an extreme point, with its distance.
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
        const auto* ep = std::get_if<ExtremePointEvent>(&r.events()[c.steps[i] - 1]);
        ASSERT_NE(ep, nullptr);
        EXPECT_EQ(c.distance[i], static_cast<float>(ep->distance));
    }
    EXPECT_EQ(c.begun_by(0), 0u);
    EXPECT_EQ(c.begun_by(c.steps[0] - 1), 0u);
    EXPECT_EQ(c.begun_by(c.steps[0]), 1u);
    EXPECT_EQ(c.begun_by(r.step_count() - 1), 26u);
    // The greedy order: the first extreme point is the farthest of all.
    EXPECT_EQ(*std::max_element(c.distance.begin(), c.distance.end()), c.distance.front());
}

// A scratch folder of the test's own, removed with it.
struct ScratchDir {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("hullscope-export-" + std::to_string(::getpid()));
    ScratchDir() { std::filesystem::create_directories(path); }
    ~ScratchDir() { std::filesystem::remove_all(path); }
    std::string operator/(const char* name) const { return (path / name).string(); }
};

// The points chosen: all; a face's conflict list as the replay's own statuses say; those near a
// face's plane by an independent distance, growing with k.
TEST(RunExport, ChosenPoints) {
    const auto points = gen::uniform_ball(2000, 6);
    Replay r = replay_of(points);
    EXPECT_EQ(chosen_points(r, PointChoice::All).size(), points.size());
    r.seek(r.step_count() / 3);
    // At a stage every assigned point's face is live (mid-iteration, the visible faces' points
    // wait for the cone).
    while (r.state().event_type() != "stage") r.forward();
    const Replay::State& s = r.state();
    ASSERT_GT(s.face_count(), 0u);
    std::size_t with_outside = 0;
    for (int f : s.live_face_ids()) {
        const std::vector<int> outside = chosen_points(r, PointChoice::Outside, f);
        for (int p : outside) {
            ASSERT_EQ(s.point(p).status, PointStatus::Assigned);
            ASSERT_EQ(s.point(p).face, f);
            EXPECT_GT(s.face_by_id(f).plane.distance(points[static_cast<std::size_t>(p)]), 0);
        }
        with_outside += !outside.empty();
    }
    EXPECT_GT(with_outside, 0u);
    std::size_t assigned = 0;
    for (std::size_t p = 0; p < points.size(); ++p) assigned += s.point(static_cast<int>(p)).status == PointStatus::Assigned;
    std::size_t listed = 0;
    for (int f : s.live_face_ids()) listed += chosen_points(r, PointChoice::Outside, f).size();
    EXPECT_EQ(listed, assigned) << "every assigned point is in exactly one face's outside set";
    EXPECT_TRUE(chosen_points(r, PointChoice::Outside, 1 << 20).empty());

    const int face = s.live_face_ids()[0];
    const Plane plane = s.face_by_id(face).plane;
    const double tol = s.tolerance();
    for (double k : {1.0, 1e12, 1e14}) {
        std::vector<int> expected;
        for (std::size_t p = 0; p < points.size(); ++p)
            if (std::fabs(dot(plane.normal, points[p]) - plane.offset) <= k * tol) expected.push_back(static_cast<int>(p));
        EXPECT_EQ(chosen_points(r, PointChoice::Near, face, k), expected) << "k = " << k;
    }
    EXPECT_GE(chosen_points(r, PointChoice::Near, face, 1).size(), 3u) << "its own vertices";
    EXPECT_GT(chosen_points(r, PointChoice::Near, face, 1e14).size(), chosen_points(r, PointChoice::Near, face, 1).size());
}

// The hull at a step, written as OFF and read back by the polygon reader, has every seed
// property; at the end it is the build's hull.
TEST(RunExport, TheHullAtAStepIsAHull) {
    const ScratchDir dir;
    const auto points = gen::uniform_cube(1500, 2);
    Replay r = replay_of(points);
    for (std::size_t step : {r.step_count() / 4, r.step_count() / 2, r.step_count() - 1}) {
        r.seek(step);
        // The state between a cone's deletion and its creation has a hole: stand at a stage.
        while (r.state().event_type() != "stage" && r.step() + 1 < r.step_count()) r.forward();
        const Hull hull = hull_at_step(r);
        ASSERT_EQ(hull.faces.size(), r.state().face_count());
        const PropertyReport report = check_hull_properties(hull);
        EXPECT_TRUE(report.ok()) << "step " << r.step() << ": " << report.findings.front().detail;
        save_hull(dir / "step.off", r);
        const PolygonMesh mesh = read_polygon_mesh(dir / "step.off");
        EXPECT_EQ(mesh.faces.size(), hull.faces.size());
        EXPECT_EQ(mesh.positions, hull.positions);
    }
    const Hull built = QuickHull3D().build(points);
    EXPECT_EQ(hull_at_step(r).vertices, built.vertices);
    r.seek(0);
    EXPECT_THROW(save_hull(dir / "none.off", r), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(dir / "none.off"));
}

// A 2-D run's polygon, chained from its edges, front and back.
TEST(RunExport, AFlatRunsHullIsItsPolygon) {
    HullOptions options;
    options.input_dimension = 2;
    Replay r = replay_of(gen::uniform_disc(300, 4), options);
    r.seek(r.step_count() - 1);
    const Hull hull = hull_at_step(r);
    ASSERT_EQ(hull.faces.size(), 2u);
    EXPECT_EQ(hull.faces[0].vertices.size(), r.state().face_count());
    EXPECT_EQ(hull.faces[0].vertices.size(), hull.vertices.size());
    EXPECT_EQ(hull.faces[0].plane.normal.z, -hull.faces[1].plane.normal.z);
}

// Points saved with their ids read back as the same points; the run saved as a trace replays
// into the same events.
TEST(RunExport, PointsAndTraceReadBack) {
    const ScratchDir dir;
    const auto points = gen::gaussian(800, 3);
    Replay r = replay_of(points);
    r.seek(r.step_count() / 2);
    const int face = r.state().live_face_ids()[0];
    std::vector<int> ids = chosen_points(r, PointChoice::Near, face, 1e13);
    ASSERT_GE(ids.size(), 3u);
    for (const char* name : {"near.txt", "near.off", "near.ply"}) {
        save_points(dir / name, r, ids, 3);
        const PointSet back = read_points(dir / name);
        ASSERT_EQ(back.points.size(), ids.size()) << name;
        for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(back.points[i], points[static_cast<std::size_t>(ids[i])]) << name;
    }
    std::ifstream text(dir / "near.txt");
    const std::string content((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
    EXPECT_NE(content.find("# id " + std::to_string(ids[1])), std::string::npos);

    HullOptions options;
    options.input_dimension = 3;
    save_trace(dir / "run.trace", r, options);
    Trace trace = read_trace(dir / "run.trace");
    EXPECT_EQ(trace.points, points);
    ASSERT_EQ(trace.log.size(), r.log().size());
    EXPECT_EQ(encode_trace(trace.points, 3, trace.options, trace.log), encode_trace(points, 3, options, r.log()));
    EXPECT_THROW(save_trace(dir / "missing/run.trace", r, options), WriteError);
}

// Waits for the reducer to finish (at most a minute: a broken one fails, it does not hang).
std::optional<ReduceOutcome> wait_for(InputReducer& reducer) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::optional<ReduceOutcome> out;
    while (!(out = reducer.take()) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return out;
}

// The fuzzer's open case reduced in the background: the same smallest set as reduce() gives in
// the foreground with the same predicate, what it still shows said, and a run that does not
// fail refused.
TEST(InputReducer, ReducesAsReduceDoes) {
    const PointSet input = read_points(std::string(HULLSCOPE_TEST_DATA) + "/open/needle_duplicates_1e17.txt");
    ReduceRequest request;
    request.points = input.points;
    InputReducer reducer;
    reducer.start(request);
    const std::optional<ReduceOutcome> out = wait_for(reducer);
    ASSERT_TRUE(out.has_value());
    ASSERT_TRUE(out->error.empty()) << out->error;
    EXPECT_FALSE(out->cancelled);
    EXPECT_FALSE(reducer.busy());
    EXPECT_EQ(out->input_points, input.points.size());
    EXPECT_NE(out->finding.find("outside"), std::string::npos) << out->finding;

    reduce::MadePredicate made = reduce::make_predicate({}, {}, 3);
    reduce::Candidate whole;
    whole.points = input.points;
    for (std::size_t i = 0; i < whole.points.size(); ++i) whole.ids.push_back(i);
    const reduce::ReduceResult direct =
        reduce::reduce(whole, [&](std::span<const Vec3> p) { return made.predicate->fails(p); });
    EXPECT_EQ(out->smallest.ids, direct.smallest.ids);
    EXPECT_EQ(out->smallest.points, direct.smallest.points);
    EXPECT_EQ(out->runs, direct.runs);
    EXPECT_LT(out->smallest.points.size(), input.points.size());
    // The progress shown last is where it ended: that set, after those runs.
    EXPECT_EQ(reducer.progress().points, out->smallest.points.size());
    EXPECT_EQ(reducer.progress().runs, out->runs);

    request.points = gen::uniform_ball(500, 3);
    reducer.start(request);
    const std::optional<ReduceOutcome> passing = wait_for(reducer);
    ASSERT_TRUE(passing.has_value());
    EXPECT_NE(passing->error.find("does not fail"), std::string::npos) << passing->error;
    EXPECT_TRUE(passing->smallest.points.empty());
}

// A slow predicate (a command that always fails, after a pause) cancelled: the smallest set
// found so far comes back, marked cancelled, soon.
TEST(InputReducer, CancelGivesTheSmallestSoFar) {
    ReduceRequest request;
    request.points = gen::uniform_cube(200, 1);
    request.predicate.kind = reduce::PredicateChoice::Kind::Test;
    request.predicate.command = "sleep 0.02; exit 1 # {}";
    InputReducer reducer;
    reducer.start(request);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (reducer.progress().runs < 3 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(reducer.busy());
    reducer.cancel();
    const std::optional<ReduceOutcome> out = wait_for(reducer);
    ASSERT_TRUE(out.has_value());
    EXPECT_TRUE(out->cancelled);
    EXPECT_TRUE(out->error.empty()) << out->error;
    EXPECT_FALSE(out->smallest.points.empty());
    EXPECT_LT(out->smallest.points.size(), request.points.size()) << "ddmin's first halves fail too";
    EXPECT_EQ(out->smallest.points.size(), out->smallest.ids.size());
}

TEST(QueryTool, AnswersFromTheHullAtTheCurrentStep) {
    Replay r = replay_of(gen::uniform_ball(2000, 4));
    r.seek(r.step_count() - 1);
    const Replay::State& s = r.state();
    QueryInput point;
    point.point = {0, 0, 0};
    const QueryAnswer inside = answer_query(s, point, s.tolerance(), 10);
    ASSERT_TRUE(inside.asked);
    EXPECT_EQ(inside.point.side, PointSide::Inside);
    EXPECT_TRUE(s.face_live(inside.point.face)) << "the face is named by its event id";
    ASSERT_EQ(inside.planes.size(), s.faces().size());
    EXPECT_EQ(inside.planes.front().face, inside.point.face);
    EXPECT_EQ(inside.planes.front().value, inside.point.distance);
    EXPECT_TRUE(std::is_sorted(inside.planes.begin(), inside.planes.end(),
                               [](const PlaneReading& a, const PlaneReading& b) { return a.value > b.value; }));
    ASSERT_EQ(inside.marks.points.size(), 1u);

    QueryInput ray;
    ray.ray = true;
    ray.origin = {-3, 0.1, 0.05};
    ray.direction = {1, 0, 0};
    const QueryAnswer through = answer_query(s, ray, s.tolerance(), 10);
    ASSERT_TRUE(through.ray.hit);
    EXPECT_TRUE(s.face_live(through.ray.enter_face));
    EXPECT_TRUE(s.face_live(through.ray.exit_face));
    EXPECT_LT(through.ray.enter, 3);
    EXPECT_GT(through.ray.exit, 3);
    EXPECT_EQ(through.marks.points.size(), 2u);  // where it enters and where it leaves
    ray.direction = {-1, 0, 0};
    EXPECT_FALSE(answer_query(s, ray, s.tolerance(), 10).ray.hit);

    // Before the simplex there is nothing to ask.
    r.seek(1);
    EXPECT_FALSE(answer_query(r.state(), point, 0, 10).asked);
}

TEST(Breakpoints, OnPointStopsWhereItsStatusChanges) {
    Replay r = replay_of(gen::uniform_ball(300, 5));
    const std::size_t last = r.step_count() - 1;
    std::vector<Snapshot> states;
    for (std::size_t k = 0; k <= last; ++k) r.seek(k), states.push_back(snapshot(r));
    for (int p : {0, 7, 42, 299}) {
        Breakpoints b;
        b.points = {p};
        const std::size_t i = static_cast<std::size_t>(p);
        for (std::size_t k = 1; k <= last; ++k) {
            const bool changed = states[k].status[i] != states[k - 1].status[i];
            if (changed) {
                EXPECT_FALSE(b.hit(r, k).empty()) << "point " << p << " changed at step " << k;
            }
            // Nowhere else: only where its status or face changes, or where it becomes EP.
            const auto* ep = std::get_if<ExtremePointEvent>(&r.events()[k - 1]);
            const bool named = changed || states[k].face[i] != states[k - 1].face[i] || (ep && ep->point == p);
            if (!named) {
                EXPECT_TRUE(b.hit(r, k).empty()) << "point " << p << " stopped at step " << k;
            }
        }
        // Walking next_hit visits exactly the steps hit() names.
        std::size_t from = 0, visited = 0;
        while (auto k = b.next_hit(r, from, last)) {
            EXPECT_FALSE(b.hit(r, *k).empty());
            for (std::size_t j = from + 1; j < *k; ++j) EXPECT_TRUE(b.hit(r, j).empty());
            from = *k, ++visited;
        }
        EXPECT_GT(visited, 0u) << "point " << p << " was never stopped at";
    }
}

TEST(Breakpoints, OnFaceStopsWhereItIsMadeAndDeleted) {
    Replay r = replay_of(gen::demo_points());
    const std::size_t last = r.step_count() - 1;
    std::vector<Snapshot> states;
    for (std::size_t k = 0; k <= last; ++k) r.seek(k), states.push_back(snapshot(r));
    std::set<int> ids;
    for (const Snapshot& s : states) ids.insert(s.live.begin(), s.live.end());
    ASSERT_GT(ids.size(), 10u);
    for (int f : ids) {
        Breakpoints b;
        b.faces = {f};
        for (std::size_t k = 1; k <= last; ++k) {
            if (states[k].live.count(f) != states[k - 1].live.count(f)) {
                EXPECT_FALSE(b.hit(r, k).empty()) << "face " << f << " came or went at step " << k;
            }
            // Never where the face exists neither before nor after the event.
            if (!states[k].live.count(f) && !states[k - 1].live.count(f)) {
                EXPECT_TRUE(b.hit(r, k).empty()) << "face " << f << " stopped at step " << k;
            }
        }
    }
}

TEST(Breakpoints, OnTypesIterationsAndTheValidator) {
    Replay r = replay_of(gen::demo_points());
    Breakpoints b;
    EXPECT_TRUE(b.empty());
    EXPECT_FALSE(b.next_hit(r, 0, r.step_count() - 1));
    b.types[Event(MergeEvent{}).index()] = true;
    std::size_t from = 0, merges = 0;
    while (auto k = b.next_hit(r, from, r.step_count() - 1)) {
        EXPECT_TRUE(std::holds_alternative<MergeEvent>(r.events()[*k - 1]));
        from = *k, ++merges;
    }
    std::size_t expected = 0;
    for (const Event& e : r.events()) expected += std::holds_alternative<MergeEvent>(e);
    EXPECT_EQ(merges, expected);
    EXPECT_GT(merges, 0u);

    Breakpoints it;
    it.iterations = {3};
    auto k = it.next_hit(r, 0, r.step_count() - 1);
    ASSERT_TRUE(k);
    const auto* stage = std::get_if<StageEvent>(&r.events()[*k - 1]);  // it stops where iteration 3 begins
    ASSERT_TRUE(stage);
    EXPECT_EQ(stage->kind, StageKind::Iteration);
    EXPECT_EQ(stage->number, 3);

    Breakpoints invalid;
    invalid.invalid = true;
    invalid.invalid_step = 5;
    EXPECT_EQ(invalid.next_hit(r, 0, r.step_count() - 1), std::optional<std::size_t>(5));
    EXPECT_FALSE(invalid.next_hit(r, 5, r.step_count() - 1));
}

TEST(Player, AdvancesWholeStepsAndCarriesTheRest) {
    Player p;
    p.set_speed(10);
    EXPECT_EQ(p.advance(1.0), 0u) << "paused";
    p.play();
    EXPECT_EQ(p.advance(0.25), 2u);  // 2.5 steps: 2, carry 0.5
    EXPECT_EQ(p.advance(0.05), 1u);  // 0.5 + 0.5
    EXPECT_EQ(p.advance(100.0), 5u) << "at most half a second's worth after a stall";
    p.set_speed(1e9);
    EXPECT_EQ(p.speed(), 10000.0);
    p.pause();
    EXPECT_EQ(p.advance(1.0), 0u);
}

TEST(EventFilter, TypesAndSearch) {
    Replay r = replay_of(gen::demo_points());
    EventFilter all;
    EXPECT_EQ(filter_events(r, all).size(), r.events().size());
    EventFilter merges;
    merges.types.fill(false);
    merges.types[Event(MergeEvent{}).index()] = true;
    for (std::uint32_t i : filter_events(r, merges)) EXPECT_TRUE(std::holds_alternative<MergeEvent>(r.events()[i]));
    EventFilter search;
    search.search = "HORIZON";  // case-insensitive, matches the type
    const auto found = filter_events(r, search);
    ASSERT_FALSE(found.empty());
    for (std::uint32_t i : found) EXPECT_TRUE(std::holds_alternative<HorizonEvent>(r.events()[i]));
    search.search = "absorbs";  // matches the description
    std::size_t n = 0;
    for (const Event& e : r.events()) n += std::holds_alternative<MergeEvent>(e);
    EXPECT_EQ(filter_events(r, search).size(), n);
    search.search = "no such text";
    EXPECT_TRUE(filter_events(r, search).empty());
}

TEST(Inspect, PointHistoryIsWhereItsStatusChanged) {
    Replay r = replay_of(gen::uniform_ball(400, 3));
    const std::size_t last = r.step_count() - 1;
    for (int p : {1, 50, 333}) {
        std::vector<std::size_t> changes;
        std::vector<int> assigned;
        Snapshot before = (r.seek(0), snapshot(r));
        for (std::size_t k = 1; k <= last; ++k) {
            r.seek(k);
            Snapshot now = snapshot(r);
            const auto i = static_cast<std::size_t>(p);
            if (now.status[i] != before.status[i] ||
                (now.face[i] != before.face[i] && now.status[i] == PointStatus::Assigned))
                changes.push_back(k);
            if (now.status[i] == PointStatus::Assigned && (before.status[i] != PointStatus::Assigned || now.face[i] != before.face[i]))
                assigned.push_back(now.face[i]);
            before = std::move(now);
        }
        const PointReport report = inspect_point(r, p);
        std::set<std::size_t> history;
        for (const HistoryEntry& e : report.history) history.insert(e.step);
        for (std::size_t k : changes) EXPECT_TRUE(history.count(k)) << "point " << p << " changed at step " << k;
        EXPECT_EQ(report.faces_assigned, assigned) << "point " << p;
    }
}

// A report kept across steps and brought up to date says what a fresh one says.
TEST(Inspect, UpdatedPointReportMatchesAFreshOne) {
    Replay r = replay_of(gen::uniform_ball(400, 3));
    for (int p : {1, 50, 333}) {
        r.seek(0);
        PointReport kept = inspect_point(r, p);
        for (std::size_t k = 1; k < r.step_count(); k += 3) {
            r.seek(k);
            update_point_report(r, kept);
            const PointReport fresh = inspect_point(r, p);
            ASSERT_EQ(kept.now.status, fresh.now.status) << "point " << p << " step " << k;
            EXPECT_EQ(kept.now.face, fresh.now.face);
            EXPECT_EQ(kept.has_face, fresh.has_face);
            EXPECT_EQ(kept.distance, fresh.distance);
            EXPECT_EQ(kept.history.size(), fresh.history.size());
        }
    }
}

// A deleted face's report shows its polygon as it was just before it went, whichever merges
// changed it (its own, and those elsewhere that dropped one of its vertices).
TEST(Inspect, ADeletedFaceShowsItsLastPolygon) {
    // clusters(500, 4, 1e-13, 8) has a face that loses a vertex to a merge of two others and
    // is deleted later (face 97).
    for (const std::vector<Vec3>& pts : {gen::demo_points(), gen::cube_surface(400, 3), gen::clusters(500, 4, 1e-13, 8)}) {
        Replay r = replay_of(pts);
        r.seek(r.step_count() - 1);
        int checked = 0;
        for (int f = 0; f < 400; ++f) {
            const FaceReport end = inspect_face(r, f);
            if (end.deleted_step == 0) continue;
            r.seek(end.deleted_step - 1);
            ASSERT_TRUE(r.state().face_live(f)) << "face " << f;
            const std::span<const int> at = r.state().face_by_id(f).polygon;
            const std::vector<int> last(at.begin(), at.end());  // before the seek moves the state
            r.seek(r.step_count() - 1);
            EXPECT_EQ(inspect_face(r, f).polygon, last) << "face " << f;
            ++checked;
        }
        EXPECT_GT(checked, 5);
    }
}

TEST(Inspect, UpdatedFaceReportMatchesAFreshOne) {
    Replay r = replay_of(gen::demo_points());  // merges: faces whose polygons change
    for (int f : {0, 2, 9, 30}) {
        r.seek(0);
        FaceReport kept = inspect_face(r, f);
        for (std::size_t k = 1; k < r.step_count(); ++k) {
            r.seek(k);
            update_face_report(r, kept);
            const FaceReport fresh = inspect_face(r, f);
            ASSERT_EQ(kept.live, fresh.live) << "face " << f << " step " << k;
            EXPECT_EQ(kept.polygon, fresh.polygon) << "face " << f << " step " << k;
            ASSERT_EQ(kept.live, r.state().face_live(f));
            if (kept.live) {  // and both are the replay's polygon now
                const std::span<const int> now = r.state().face_by_id(f).polygon;
                EXPECT_EQ(kept.polygon, std::vector<int>(now.begin(), now.end())) << "face " << f << " step " << k;
            }
            EXPECT_EQ(kept.area, fresh.area);
            EXPECT_EQ(kept.conflict, fresh.conflict);
            EXPECT_EQ(kept.coplanar, fresh.coplanar);
            EXPECT_EQ(kept.history.size(), fresh.history.size());
        }
    }
}

TEST(Inspect, AssignedPointsAreAboveTheirFaceAndFacesHaveOutwardPlanes) {
    Replay r = replay_of(gen::uniform_ball(500, 9));
    r.seek(r.step_count() / 2);
    const Replay::State& s = r.state();
    std::size_t checked = 0;
    for (std::size_t p = 0; p < s.point_count() && checked < 60; ++p) {
        if (s.point_status(static_cast<int>(p)) != PointStatus::Assigned) continue;
        const PointReport pr = inspect_point(r, static_cast<int>(p));
        if (!pr.has_face) continue;  // its face was just deleted
        EXPECT_GT(pr.distance, pr.tolerance) << "point " << p << " is in face " << pr.now.face << "'s conflict list";
        ++checked;
    }
    EXPECT_GT(checked, 5u);
    r.seek(r.step_count() - 1);  // the finished hull: every point on or below every face
    for (int id : r.state().live_face_ids()) {
        const FaceReport f = inspect_face(r, id);
        ASSERT_TRUE(f.live);
        EXPECT_GT(f.area, 0);
        EXPECT_NEAR(length(f.plane.normal), 1.0, 1e-12);
        for (const Vec3& q : r.points()) EXPECT_LE(f.plane.distance(q), 1e-9) << "face " << id;
        EXPECT_TRUE(f.conflict.empty());
        EXPECT_GT(f.created_step, 0u);
        EXPECT_EQ(f.deleted_step, 0u);
    }
}

TEST(Inspect, FaceLifetimeMatchesTheLiveSet) {
    Replay r = replay_of(gen::demo_points());
    r.seek(r.step_count() - 1);
    const FaceReport any = inspect_face(r, 2);  // a simplex face, deleted early
    ASSERT_GT(any.created_step, 0u);
    ASSERT_GT(any.deleted_step, any.created_step);
    r.seek(any.created_step - 1);
    EXPECT_FALSE(r.state().face_live(2));
    r.seek(any.created_step);
    EXPECT_TRUE(r.state().face_live(2));
    r.seek(any.deleted_step - 1);
    EXPECT_TRUE(r.state().face_live(2));
    const FaceReport live = inspect_face(r, 2);
    std::size_t assigned = 0;
    for (std::size_t p = 0; p < r.points().size(); ++p)
        assigned += r.state().point(static_cast<int>(p)).status == PointStatus::Assigned &&
                    r.state().point(static_cast<int>(p)).face == 2;
    EXPECT_EQ(live.conflict.size(), assigned);
    r.seek(any.deleted_step);
    EXPECT_FALSE(r.state().face_live(2));
}

// A face's report is its whole life, whatever the step: before it is made, the step that will
// make it and the polygon it will have; the merge that ends a face, before it happens.
TEST(Inspect, AFaceReportCoversItsWholeLife) {
    Replay r = replay_of(gen::demo_points());
    r.seek(r.step_count() - 1);
    const int late = r.state().live_face_ids().back();  // alive at the end, made late
    const FaceReport at_end = inspect_face(r, late);
    ASSERT_GT(at_end.created_step, 2u);
    r.seek(at_end.created_step - 1);
    const FaceReport early = inspect_face(r, late);
    EXPECT_FALSE(early.live);
    EXPECT_FALSE(early.made_by(r.step()));
    EXPECT_FALSE(early.deleted_by(r.step()));
    EXPECT_EQ(early.created_step, at_end.created_step);
    EXPECT_EQ(early.deleted_step, 0u);
    EXPECT_EQ(early.history.size(), at_end.history.size());
    r.seek(at_end.created_step);
    ASSERT_TRUE(r.state().face_live(late));
    const std::span<const int> made = r.state().face_by_id(late).polygon;
    EXPECT_EQ(early.polygon, std::vector<int>(made.begin(), made.end()));

    // Faces merged away, seen from the step before their merge and from the first step.
    int merged = 0;
    for (std::size_t k = 1; k < r.step_count(); ++k) {
        const auto* m = std::get_if<MergeEvent>(&r.events()[k - 1]);
        if (!m) continue;
        ++merged;
        for (std::size_t at : {k - 1, std::size_t{0}}) {
            r.seek(at);
            const FaceReport f = inspect_face(r, m->absorbed);
            EXPECT_EQ(f.deleted_step, k + 1) << "face " << m->absorbed;  // by the merge's faces_deleted
            EXPECT_EQ(f.absorbed_by, m->face) << "face " << m->absorbed;
            EXPECT_FALSE(f.deleted_by(at));
        }
    }
    EXPECT_GT(merged, 0);
    // An id the run never made.
    const FaceReport none = inspect_face(r, 1 << 20);
    EXPECT_EQ(none.created_step, 0u);
    EXPECT_TRUE(none.history.empty());
    EXPECT_TRUE(none.polygon.empty());
}

TEST(Inspect, PolygonArea) {
    const std::vector<Vec3> pts = {{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}};
    EXPECT_NEAR(polygon_area(pts, std::vector<int>{0, 1, 2, 3}), 4, 1e-15);
    EXPECT_NEAR(polygon_area(pts, std::vector<int>{3, 2, 1, 0}), 4, 1e-15);  // either winding
    EXPECT_NEAR(polygon_area(pts, std::vector<int>{0, 2}), std::sqrt(8.0), 1e-15);  // a 2-D edge: its length
    EXPECT_EQ(polygon_area(pts, std::vector<int>{0, 9, 2}), 0);  // not a point of the run
}

// The inspector's plane is the builder's, bit for bit: the one in the event that made the face.
// At full precision the inspector's numbers are the doubles themselves: the extreme point's
// distance in its history reads back to the event's bits.
TEST(Inspect, FullPrecisionGivesTheExactDistance) {
    Replay r = replay_of(gen::uniform_ball(300, 8));
    std::size_t compared = 0;
    for (const Event& e : r.events()) {
        const auto* ep = std::get_if<ExtremePointEvent>(&e);
        if (!ep || compared >= 5) continue;
        const PointReport short_report = inspect_point(r, ep->point);
        const PointReport full = inspect_point(r, ep->point, kFullPrecision);
        const std::string prefix = "the extreme point, ";
        auto distance_in = [&](const PointReport& report) -> std::string {
            for (const HistoryEntry& h : report.history)
                if (h.what.rfind(prefix, 0) == 0) return h.what.substr(prefix.size(), h.what.find(' ', prefix.size()) - prefix.size());
            return "";
        };
        const std::string exact = distance_in(full), rounded = distance_in(short_report);
        ASSERT_FALSE(exact.empty()) << "point " << ep->point;
        EXPECT_EQ(std::strtod(exact.c_str(), nullptr), ep->distance) << exact;
        EXPECT_LT(rounded.size(), exact.size()) << rounded << " against " << exact;  // 3 digits by default
        ++compared;
    }
    EXPECT_EQ(compared, 5u);
}

TEST(Inspect, FacePlaneIsTheBuildersOwn) {
    Replay r = replay_of(gen::uniform_ball(400, 3));
    std::map<int, Plane> made;
    for (const Event& e : r.events())
        if (const auto* c = std::get_if<FacesCreatedEvent>(&e))
            for (std::size_t i = 0; i < c->faces.size(); ++i) made[c->faces[i]] = c->planes[i];
    r.seek(r.step_count() / 3);
    std::size_t compared = 0;
    for (int id : r.state().live_face_ids()) {
        const FaceReport f = inspect_face(r, id);
        const ReplayFace now = r.state().face_by_id(id);
        if (now.polygon_step != now.created_step) continue;  // reshaped since: a later plane
        ASSERT_TRUE(made.count(id));
        EXPECT_EQ(f.plane.normal, made[id].normal) << "face " << id;
        EXPECT_EQ(f.plane.offset, made[id].offset) << "face " << id;
        ++compared;
    }
    EXPECT_GT(compared, 10u);
}

TEST(Inspect, DecisionLinesCarryTheNumbers) {
    Replay r = replay_of(gen::demo_points());
    for (std::size_t k = 0; k < r.step_count(); ++k) {
        r.seek(k);
        const std::vector<std::string> lines = decision_lines(r);
        ASSERT_FALSE(lines.empty()) << k;  // every branch gives a line; the numbers are what counts
        if (k > 0)
            if (const auto* ep = std::get_if<ExtremePointEvent>(&r.events()[k - 1])) {
                const std::string expected = distance_text(ep->distance, r.state().tolerance(), 3) + " > tolerance " + hullscope::number_text(r.state().tolerance());
                EXPECT_NE(lines[0].find(expected), std::string::npos) << lines[0];
            }
        if (const auto* m = k > 0 ? std::get_if<MergeEvent>(&r.events()[k - 1]) : nullptr) {
            char distance[32];
            std::snprintf(distance, sizeof distance, "%.3g", m->distance);
            EXPECT_NE(lines[0].find(distance), std::string::npos) << lines[0];
        }
        // Both sides of the visibility test: at the horizon each face that stays, with EP's
        // distance above it; at the visible faces, the same faces, where the walk stopped.
        auto has = [&](const std::string& text) {
            return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
        };
        const std::string le = " <= " + hullscope::number_text(r.state().tolerance());
        const auto* h = k > 0 ? std::get_if<HorizonEvent>(&r.events()[k - 1]) : nullptr;
        for (const HorizonEdge& e : h ? h->edges : std::span<const HorizonEdge>()) {
            EXPECT_TRUE(has("| " + std::to_string(e.outside) + ": " + distance_text(e.outside_distance, r.state().tolerance(), 3) + le))
                << "step " << k << " face " << e.outside;
            EXPECT_TRUE(e.outside_distance <= r.state().tolerance());
        }
        if (k > 0 && k < r.events().size() && std::holds_alternative<VisibleFacesEvent>(r.events()[k - 1])) {
            for (const HorizonEdge& e : std::get<HorizonEvent>(r.events()[k]).edges)
                EXPECT_TRUE(has("face " + std::to_string(e.outside) + ": " + distance_text(e.outside_distance, r.state().tolerance(), 3) + le))
                    << "step " << k << " face " << e.outside;
        }
    }
}

// Play behind the background check stops at the first broken step even when the check is slow:
// it enters an iteration only once the check has passed it.
TEST(Breakpoints, PlayWaitsForTheCheck) {
    Replay r = replay_of(gen::uniform_ball(300, 5));
    const EventLog::Events ev = r.events();
    std::size_t last_allowed = 0;
    int it = 0;  // the stage the next event belongs to
    for (std::size_t i = 0; i < ev.size(); ++i) {
        r.seek(i);  // the next event is ev[i]
        if (const auto* stage = std::get_if<StageEvent>(&ev[i])) it = stage->number;
        if (std::holds_alternative<DoneEvent>(ev[i]) ||
            (std::holds_alternative<StageEvent>(ev[i]) && std::get<StageEvent>(ev[i]).kind == StageKind::Finish)) {
            EXPECT_FALSE(checked_far_enough(r, it)) << "the finish waits for the whole check";
            continue;
        }
        EXPECT_TRUE(checked_far_enough(r, it)) << "event " << i;
        EXPECT_FALSE(checked_far_enough(r, it - 1)) << "event " << i;
        if (checked_far_enough(r, 3)) last_allowed = i + 1;
    }
    // Checked up to iteration 3, play goes no further than the step that ends it: the step
    // where a break in iteration 4 would be found.
    EXPECT_EQ(last_allowed, step_after_iteration(r, 3));
    r.seek(0);
    EXPECT_FALSE(checked_far_enough(r, -1)) << "nothing before the setup is checked";
}

TEST(ViewControl, OrbitPanZoom) {
    const Sphere scene{{0, 0, 0}, 1};
    const glm::vec2 viewport(800, 600);
    Camera c;
    orbit(c, {0, 1000});
    EXPECT_EQ(c.pitch, 89.0) << "pitch is clamped short of the pole";
    Camera d;
    const glm::dvec3 before = d.target, look = glm::normalize(d.target - d.eye());
    pan(d, {30, -12}, 600, scene);
    const glm::dvec3 moved = d.target - before;
    EXPECT_GT(glm::length(moved), 0);
    EXPECT_NEAR(glm::dot(moved, look), 0, 1e-12) << "a pan moves across the view, not along it";
    const double dist = d.distance;
    const glm::dvec3 at = d.target;
    zoom(d, 2, viewport * 0.5f, viewport, scene);  // at the centre: straight in
    EXPECT_LT(d.distance, dist);
    EXPECT_NEAR(glm::length(d.target - at), 0, 1e-12);
    zoom(d, -2, viewport * 0.5f, viewport, scene);
    EXPECT_NEAR(d.distance, dist, dist * 1e-12);
    apply_preset(d, Preset::Top);
    EXPECT_GT(d.eye().z, d.target.z + 0.99 * d.distance);
}

// The wheel zooms toward the cursor: the point under it at the target's depth stays under it.
TEST(ViewControl, ZoomKeepsThePointUnderTheCursor) {
    const Sphere scene{{0, 0, 0}, 1};
    const glm::vec2 viewport(800, 600), cursor(620, 150);
    for (bool ortho : {false, true}) {
        Camera c;
        c.orthographic = ortho;
        c.shift = {0.2, -0.1};
        const Ray before = pick_ray(c, cursor, viewport);
        // Where the cursor's ray crosses the plane through the target, across the view.
        const glm::dvec3 out = c.axes().out;
        const double t = glm::dot(c.target - before.origin(), out) / glm::dot(before.direction, out);
        const glm::dvec3 under = before.origin() + t * before.direction;
        for (float clicks : {3.0f, -5.0f, 40.0f}) {
            zoom(c, clicks, cursor, viewport, scene);
            const std::optional<ScreenPoint> s = screen_point(c, under, viewport);
            ASSERT_TRUE(s) << "ortho " << ortho;
            EXPECT_NEAR(s->px.x, cursor.x, 1e-6) << "ortho " << ortho << ", " << clicks << " clicks";
            EXPECT_NEAR(s->px.y, cursor.y, 1e-6) << "ortho " << ortho << ", " << clicks << " clicks";
        }
    }
}

// Zoom stops where the view is a few hundred ulps of the coordinates tall, and where the
// points are a dot; pan stops within the limits' reach of the points.
TEST(ViewControl, ZoomAndPanStopAtTheLimits) {
    const Sphere scene{{3e5, 0, -1}, 2};
    const ViewLimits limits = view_limits(scene);
    EXPECT_NEAR(limits.min_height, std::ldexp(3e5 + 2, -50), 1e-24);
    Camera c;
    c.target = scene.centre;
    const glm::vec2 viewport(800, 600);
    for (int i = 0; i < 100; ++i) zoom(c, 10, viewport * 0.5f, viewport, scene);
    EXPECT_DOUBLE_EQ(c.view_height(), limits.min_height);
    for (int i = 0; i < 100; ++i) zoom(c, -10, viewport * 0.5f, viewport, scene);
    EXPECT_DOUBLE_EQ(c.view_height(), limits.max_height);
    for (int i = 0; i < 100; ++i) pan(c, {1e4f, 0}, 600, scene);
    EXPECT_NEAR(glm::length(c.target - scene.centre), limits.max_offset, limits.max_offset * 1e-12);
}

TEST(ViewControl, CameraJsonRoundTrips) {
    Camera c;
    c.target = {0.25, -1.5 + 1e-15, 3};
    c.distance = 7.5e-9 / 3, c.yaw = 33.3, c.pitch = -12.5, c.fov = 40, c.orthographic = true, c.ortho_height = 3.25;
    c.shift = {0.1, -0.2};
    Camera d;
    ASSERT_EQ(apply_camera_json(camera_json(c), d), "");
    EXPECT_EQ(d.target, c.target) << "in full precision";
    EXPECT_EQ(d.distance, c.distance);
    EXPECT_EQ(d.yaw, c.yaw);
    EXPECT_EQ(d.pitch, c.pitch);
    EXPECT_EQ(d.fov, c.fov);
    EXPECT_EQ(d.orthographic, true);
    EXPECT_EQ(d.ortho_height, c.ortho_height);
    EXPECT_EQ(d.shift, c.shift);
    // Relative to a scene's centre, the target comes back to within an ulp of it.
    const Sphere scene{{1e15, -3, 7}, 1e3};
    c.target = scene.centre + glm::dvec3(0.125, 1e-3, 0);
    c.ortho_height = c.distance = 100;  // the coordinates' ulps are an eighth: no view much finer
    Camera e;
    ASSERT_EQ(apply_camera_json(camera_json(c, scene), e, &scene), "");
    EXPECT_EQ(e.target, c.target);
}

TEST(ViewControl, PickThePointUnderTheCursor) {
    const std::vector<Vec3> pts = {{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0.2}};
    Camera c;
    const glm::vec2 viewport(800, 600);
    // Where the renderer draws a point: its frame's view-projection, in the frame's coordinates.
    const FrameSpace space = frame_space(c, Sphere{{0, 0, 0}, 1});
    const glm::mat4 vp = view_transform(c, viewport.x / viewport.y, space).view_projection;
    auto drawn_at = [&](const Vec3& p) {
        const glm::vec4 clip = vp * glm::vec4(space.local({p.x, p.y, p.z}), 1);
        return glm::vec2((clip.x / clip.w + 1) * 0.5f * viewport.x, (1 - clip.y / clip.w) * 0.5f * viewport.y);
    };
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(pick_point(pts, c, drawn_at(pts[static_cast<std::size_t>(i)]) + glm::vec2(2, -2), viewport), i);
    EXPECT_EQ(pick_point(pts, c, {5, 5}, viewport), -1);
    // Hidden points cannot be picked; the nearest shown one within reach is.
    const glm::vec2 px = drawn_at(pts[1]);
    const std::vector<char> only_0_and_2 = {1, 0, 1};
    EXPECT_EQ(pick_point(pts, c, px, viewport, 8.0f, only_0_and_2), -1);
    EXPECT_EQ(pick_point(pts, c, px, viewport, 8.0f, std::vector<char>{0, 1, 0}), 1);
}

TEST(ViewControl, OrthographicPickPrefersTheFrontPoint) {
    // Two points on one line of sight: in an orthographic view the nearer one wins.
    Camera c;
    c.orthographic = true;
    c.yaw = 0, c.pitch = 0;  // looking from +x
    const std::vector<Vec3> pts = {{-0.5, 0, 0}, {0.5, 0, 0}};
    const glm::vec2 viewport(400, 300);
    EXPECT_EQ(pick_point(pts, c, viewport * 0.5f, viewport), 1);
    c.yaw = 180;  // from -x
    EXPECT_EQ(pick_point(pts, c, viewport * 0.5f, viewport), 0);
}

// Ten near-duplicates 2e-13 wide (1e-13 of the input's extent) on a cube's top face: focused
// on one and zoomed at it, the wheel goes on until they fill the view, each its own sprite,
// each picked where it is drawn.
TEST(ViewControl, FocusAndZoomSeparateNearDuplicates) {
    Replay r(open_run(HULLSCOPE_TEST_DATA "/../golden/inputs/face_cluster.txt"));
    r.seek(r.step_count() - 1);
    ReplayScene scene(r);
    const glm::vec2 viewport(900, 700);
    constexpr std::size_t kFirst = 158, kCount = 10;
    ASSERT_EQ(r.points().size(), kFirst + kCount);
    struct Sprite {
        std::size_t point;
        glm::vec2 px;
    };
    // The cluster's sprites where the renderer puts them: the frame built for the camera, its
    // positions through the view-projection the renderer uses.
    auto sprites = [&](const Camera& c, std::vector<char>& drawn) {
        const Frame f = scene.build({}, scene.space(c));
        const glm::mat4 vp = view_transform(c, viewport.x / viewport.y, f.scene.space).view_projection;
        std::vector<Sprite> out;
        std::size_t k = 0;
        for (std::size_t i = 0; i < f.drawn_points.size(); ++i) {
            if (!f.drawn_points[i]) continue;
            const glm::vec4 clip = vp * glm::vec4(f.scene.points[k++].position, 1);
            if (i >= kFirst)
                out.push_back({i, {(clip.x / clip.w + 1) * 0.5f * viewport.x, (1 - clip.y / clip.w) * 0.5f * viewport.y}});
        }
        drawn = f.drawn_points;
        return out;
    };
    // Sprites a sprite's width (6 px) or more from every other count apart.
    auto distinct = [](const std::vector<Sprite>& s) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            bool alone = true;
            for (std::size_t j = 0; j < i; ++j) alone &= glm::length(s[i].px - s[j].px) >= 6;
            n += alone;
        }
        return n;
    };
    std::vector<char> drawn;
    Camera c = scene.camera(900, 700);
    c.shift = {0, 0};  // no caption beside the view: the target at its centre
    std::vector<Sprite> fitted = sprites(c, drawn);
    ASSERT_EQ(fitted.size(), kCount) << "every point of the cluster is drawn";
    EXPECT_EQ(distinct(fitted), 1u) << "fitted to the cube, the cluster is one sprite";

    // The point nearest the cluster's middle, selected and focused on.
    auto world = [&](std::size_t i) { return glm::dvec3(r.points()[i].x, r.points()[i].y, r.points()[i].z); };
    glm::dvec3 mean(0.0);
    for (std::size_t i = kFirst; i < kFirst + kCount; ++i) mean += world(i) / static_cast<double>(kCount);
    std::size_t middle = kFirst;
    for (std::size_t i = kFirst; i < kFirst + kCount; ++i)
        if (glm::length(world(i) - mean) < glm::length(world(middle) - mean)) middle = i;
    focus(c, *selection_position(r.state(), r.points(), static_cast<int>(middle), -1), scene.bounds());
    EXPECT_EQ(c.target, world(middle));
    // The wheel turned with the cursor kept on the focused point, as a person keeps it there.
    const glm::dvec3 focused = c.target;
    int clicks = 0;
    for (; c.view_height() > 4e-13 && clicks < 1000; ++clicks)
        zoom(c, 1, glm::vec2(screen_point(c, focused, viewport)->px), viewport, scene.bounds());
    EXPECT_LE(c.view_height(), 4e-13) << "after " << clicks << " clicks";
    const std::vector<Sprite> zoomed = sprites(c, drawn);
    ASSERT_EQ(zoomed.size(), kCount);
    EXPECT_EQ(distinct(zoomed), kCount) << "zoomed in, every point of the cluster is a sprite of its own";
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const Sprite& s : zoomed) {
        EXPECT_TRUE(s.px.x >= 0 && s.px.y >= 0 && s.px.x < viewport.x && s.px.y < viewport.y) << s.point << " at " << s.px.x << ", " << s.px.y;
        lo = glm::min(lo, s.px), hi = glm::max(hi, s.px);
        EXPECT_EQ(pick_point(r.points(), c, s.px, viewport, 3.0f, drawn), static_cast<int>(s.point));
    }
    EXPECT_GT(std::max(hi.x - lo.x, hi.y - lo.y), viewport.y / 3) << "the cluster fills the view";
}

// The horizon toggle takes the horizon's segments, arrows and legend entry out of a frame, and
// nothing else of the iteration.
TEST(SceneFrame, HorizonToggleLeavesOutOnlyTheHorizon) {
    Replay r = replay_of(gen::uniform_ball(500, 3));
    ReplayScene scene(r);
    FrameOptions without;
    without.horizon = false;
    int horizons = 0;
    for (std::size_t k = 1; k < r.step_count(); ++k) {
        r.seek(k);
        if (!std::holds_alternative<HorizonEvent>(*r.state().event())) continue;
        ++horizons;
        const std::size_t edges = r.state().horizon().size();
        const Frame with = scene.build(), less = scene.build(without);
        EXPECT_EQ(with.scene.top_segments.size(), less.scene.top_segments.size() + edges) << "step " << k;
        EXPECT_EQ(with.overlay.arrows.size(), less.overlay.arrows.size() + edges) << "step " << k;
        EXPECT_EQ(with.scene.top_points.size(), less.scene.top_points.size()) << "step " << k;
        EXPECT_EQ(with.scene.top_faces.size(), less.scene.top_faces.size()) << "step " << k;
        auto has_horizon = [](const Frame& f) {
            for (const LegendEntry& e : f.overlay.legend)
                if (e.label.rfind("horizon", 0) == 0) return true;
            return false;
        };
        EXPECT_TRUE(has_horizon(with)) << "step " << k;
        EXPECT_FALSE(has_horizon(less)) << "step " << k;
    }
    EXPECT_GT(horizons, 10);
}

// The legend counts the state, whatever the picture leaves out; the frame says which points
// it drew, and picking uses that.
TEST(SceneFrame, LegendCountsAllPointsAndDrawnPointsFollowTheToggles) {
    Replay r = replay_of(gen::uniform_ball(3000, 2));
    ReplayScene scene(r);
    auto orphans_in = [](const Frame& f) -> long {
        for (const LegendEntry& e : f.overlay.legend)
            if (e.label.rfind("outside a deleted face  ", 0) == 0) return std::stol(e.label.substr(24));
        return 0;
    };
    FrameOptions thin;
    thin.point_budget = 20;  // 1 in k drawn of every status but the vertices
    FrameOptions no_outside;
    no_outside.point_status[static_cast<std::size_t>(PointStatus::Assigned)] = false;
    int steps_with_orphans = 0;
    for (std::size_t k = 0; k < r.step_count(); k += 7) {
        r.seek(k);
        const Snapshot s = snapshot(r);
        long expected = 0;
        std::size_t vertices = 0;
        for (std::size_t i = 0; i < s.status.size(); ++i) {
            expected += s.status[i] == PointStatus::Assigned && !s.live.count(s.face[i]);
            vertices += s.status[i] == PointStatus::Vertex;
        }
        steps_with_orphans += expected > 0;
        const Frame full = scene.build(), thinned = scene.build(thin), hidden = scene.build(no_outside);
        EXPECT_EQ(orphans_in(full), expected) << "step " << k;
        EXPECT_EQ(orphans_in(thinned), expected) << "step " << k;
        EXPECT_EQ(orphans_in(hidden), expected) << "step " << k;
        EXPECT_EQ(full.vertex_count, vertices) << "step " << k;
        ASSERT_EQ(hidden.drawn_points.size(), s.status.size());
        std::size_t drawn_full = 0, drawn_thin = 0;
        for (std::size_t i = 0; i < s.status.size(); ++i) {
            EXPECT_TRUE(full.drawn_points[i]) << "step " << k << " point " << i;
            if (s.status[i] == PointStatus::Assigned) {
                EXPECT_FALSE(hidden.drawn_points[i]);
            }
            if (s.status[i] == PointStatus::Vertex) {
                EXPECT_TRUE(thinned.drawn_points[i]);
            }
            drawn_full += full.drawn_points[i] != 0, drawn_thin += thinned.drawn_points[i] != 0;
        }
        if (s.status.size() - vertices > 200) {
            EXPECT_LT(drawn_thin, drawn_full) << "step " << k;
        }
    }
    EXPECT_GT(steps_with_orphans, 0) << "the run never has an orphan where it was looked at";
}

TEST(ViewControl, PickTheFrontFaceUnderTheCursor) {
    Replay r = replay_of(gen::demo_points());
    r.seek(r.step_count() - 1);  // the cube
    ReplayScene scene(r);
    const glm::vec2 viewport(900, 700);
    Camera c = scene.camera(900, 700);
    c.shift = {0, 0};
    std::set<int> picked;
    for (float yaw : {-60.0f, 30.0f, 120.0f}) {
        c.yaw = yaw;
        const int f = pick_face(r.state(), r.points(), c, viewport * 0.5f, viewport);
        ASSERT_GE(f, 0);
        picked.insert(f);
        // The picked face faces the eye, and the ray meets it nearer than any other face it meets.
        const FaceReport report = inspect_face(r, f);
        const glm::dvec3 n(report.plane.normal.x, report.plane.normal.y, report.plane.normal.z);
        const Ray ray = pick_ray(c, viewport * 0.5f, viewport);
        EXPECT_LT(glm::dot(n, ray.direction), 0) << "face " << f << " faces away from the eye";
    }
    EXPECT_GE(picked.size(), 2u) << "turning the cube shows other faces";
    EXPECT_EQ(pick_face(r.state(), r.points(), c, {2, 2}, viewport), -1) << "the corner shows no face";
}

// Waits for a loader's result.
LoadedRun wait_for(RunLoader& loader) {
    for (int i = 0; i < 3000; ++i) {
        if (std::optional<LoadedRun> r = loader.take(); r && !loader.busy()) return std::move(*r);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "the loader did not finish in 30 s";
    return {};
}

TEST(RunLoader, DemoGeneratorFileTraceAndErrors) {
    RunLoader loader;
    loader.start(RunRequest{});
    LoadedRun demo = wait_for(loader);
    ASSERT_TRUE(demo.replay) << demo.error;
    EXPECT_EQ(demo.replay->points().size(), gen::demo_points().size());

    RunRequest g;
    g.source = RunRequest::Source::Generator;
    g.kind = "sphere";
    g.params.n = 500;
    g.params.seed = 4;
    loader.start(g);
    LoadedRun sphere = wait_for(loader);
    ASSERT_TRUE(sphere.replay) << sphere.error;
    const std::span<const Vec3> got = sphere.replay->points();
    EXPECT_EQ(std::vector<Vec3>(got.begin(), got.end()), gen::on_sphere(500, 4));
    EXPECT_EQ(g.name(), "gen sphere n=500 seed=4");

    // The Run tab's parameters of the other kinds reach the generators, as `hullscope gen`'s do.
    RunRequest c = g;
    c.kind = "cylinder";
    c.params.rings = 3, c.params.per_ring = 7;
    loader.start(c);
    LoadedRun cyl = wait_for(loader);
    ASSERT_TRUE(cyl.replay) << cyl.error;
    EXPECT_EQ(cyl.replay->points().size(), 21u);
    EXPECT_EQ(c.name(), "gen cylinder rings=3 per_ring=7");
    c.params.rings = 5000, c.params.per_ring = 5000;  // 2.5 10^7 points: refused, not attempted
    loader.start(c);
    LoadedRun huge = wait_for(loader);
    EXPECT_FALSE(huge.replay);
    EXPECT_NE(huge.error.find("gen cylinder rings=5000 per_ring=5000: 25000000 points, more than the viewer's 10^7"),
              std::string::npos)
        << huge.error;
    RunRequest big = g;
    big.kind = "lattice";
    big.params.k = 216;  // 216^3 > 10^7: the same limit for every kind
    loader.start(big);
    LoadedRun big_lattice = wait_for(loader);
    EXPECT_FALSE(big_lattice.replay);
    EXPECT_NE(big_lattice.error.find("10077696 points, more than the viewer's 10^7"), std::string::npos)
        << big_lattice.error;
    RunRequest l = g;
    l.kind = "lattice";
    l.params.k = 4;
    loader.start(l);
    LoadedRun lat = wait_for(loader);
    ASSERT_TRUE(lat.replay) << lat.error;
    EXPECT_EQ(lat.replay->points().size(), 64u);
    RunRequest cl = g;
    cl.kind = "clusters";
    cl.params.centres = 5;
    cl.params.seed = 1ull << 40;  // above 2^31: the Run tab's seed is 64 bits, as gen's
    loader.start(cl);
    LoadedRun clu = wait_for(loader);
    ASSERT_TRUE(clu.replay) << clu.error;
    const std::span<const Vec3> cp = clu.replay->points();
    EXPECT_EQ(std::vector<Vec3>(cp.begin(), cp.end()), gen::clusters(500, 1ull << 40, 1e-13, 5));

    const std::string dir = ::testing::TempDir();
    {
        std::ofstream f(dir + "/bad_points.txt");
        f << "3\n4\n0 0 0\n1 0 0\nnan 0 1\n";
    }
    RunRequest bad;
    bad.source = RunRequest::Source::File;
    bad.path = dir + "/bad_points.txt";
    loader.start(bad);
    LoadedRun failed = wait_for(loader);
    EXPECT_FALSE(failed.replay);
    EXPECT_NE(failed.error.find("bad_points.txt"), std::string::npos) << failed.error;

    // A trace opens as recorded, with its tolerance; rebuilt with another, it is built again.
    std::vector<Vec3> pts = gen::uniform_cube(200, 2);
    HullOptions opt;
    opt.tolerance = 1e-3;
    EventLog log;
    QuickHull3D().build(pts, opt, &log);
    write_trace(dir + "/run.trace", pts, 3, opt, log);
    RunRequest t;
    t.source = RunRequest::Source::File;
    t.path = dir + "/run.trace";
    loader.start(t);
    LoadedRun traced = wait_for(loader);
    ASSERT_TRUE(traced.replay) << traced.error;
    EXPECT_TRUE(traced.from_trace);
    EXPECT_EQ(traced.replay->events().size(), log.events().size());
    EXPECT_EQ(traced.options.tolerance, 1e-3);
    t.rebuild = true;
    t.tolerance = 0;
    loader.start(t);
    LoadedRun rebuilt = wait_for(loader);
    ASSERT_TRUE(rebuilt.replay) << rebuilt.error;
    EXPECT_FALSE(rebuilt.from_trace);
    // Built again with the tolerance derived from the data, not the trace's 1e-3.
    EXPECT_GT(rebuilt.replay->state().tolerance(), 0);
    EXPECT_LT(rebuilt.replay->state().tolerance(), 1e-6);
}

// Each run reads a named pipe, so the test decides when it may go on: the loader's thread
// cannot finish a run before the test writes that run's pipe. No sleeps decide the order.
TEST(RunLoader, TheLatestRequestWins) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("hullscope-loader-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string first = (dir / "first.txt").string(), last = (dir / "last.txt").string();
    ASSERT_EQ(::mkfifo(first.c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo(last.c_str(), 0600), 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    // Opens the pipe for writing once a reader has it open (the loader's thread, inside that
    // run): false if none does before the deadline, so a broken loader fails, not hangs.
    auto open_when_read = [&](const std::string& fifo, int& fd) {
        while ((fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK)) < 0 && errno == ENXIO &&
               std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return fd >= 0;
    };
    auto write_points = [](int fd, std::size_t n, std::uint64_t seed) {
        std::string text;
        for (const Vec3& p : gen::uniform_ball(n, seed))
            text += std::to_string(p.x) + ' ' + std::to_string(p.y) + ' ' + std::to_string(p.z) + '\n';
        ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
        ::close(fd);
    };
    RunLoader loader;
    RunRequest request;
    request.source = RunRequest::Source::File;
    request.path = first;
    loader.start(request);  // its thread waits on the first pipe
    RunRequest dropped;
    dropped.source = RunRequest::Source::Generator;
    dropped.kind = "ball";
    dropped.params.n = 10;
    loader.start(dropped);  // waits behind the first
    request.path = last;
    loader.start(request);  // replaces the waiting one
    int fd = -1;
    ASSERT_TRUE(open_when_read(first, fd)) << "the loader never read the first pipe";
    write_points(fd, 30, 5);
    // The thread has finished the first run once it reads the last pipe; a run of the dropped
    // request would have been made in between and would now hold the finished slot.
    ASSERT_TRUE(open_when_read(last, fd)) << "the loader never read the last request's pipe";
    std::optional<LoadedRun> done = loader.take();
    ASSERT_TRUE(done && done->replay) << (done ? done->error : "no run");
    EXPECT_EQ(done->replay->points().size(), 30u) << "the waiting request was not replaced";
    write_points(fd, 20, 6);
    while (!(done = loader.take()) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_TRUE(done && done->replay) << (done ? done->error : "the last run never came");
    EXPECT_EQ(done->replay->points().size(), 20u);
    EXPECT_FALSE(loader.busy());
    EXPECT_FALSE(loader.take()) << "a run after the last request";
    std::filesystem::remove_all(dir);
}

// Lower-dimensional runs end in start(), with no mesh: the validator's check of the mesh would
// find V - E + F = 0 there, so such a run is checked as the polygon, segment or point it is.
TEST(RunChecker, ALowerDimensionalRunIsCheckedAsWhatItIs) {
    RunChecker checker;
    std::vector<Vec3> flat;
    for (const Vec3& p : gen::uniform_cube(300, 3)) flat.push_back({p.x, p.y, 0});
    for (int dimension : {2, 3}) {  // a 2-D file, and the same points as a coplanar 3-D one
        HullOptions options;
        options.input_dimension = dimension;
        checker.start(flat, options);
        for (int i = 0; i < 3000 && checker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::string detail;
        ASSERT_TRUE(checker.result(&detail));
        EXPECT_EQ(*checker.result(), -1) << "input dimension " << dimension << ": " << detail;
    }
}

// The open needle case (tests/data/open): the invalid breakpoint names what `hull --check`
// names, with the numbers the viewer shows and selects.
TEST(RunChecker, NamesTheInvariantPointFaceAndDistanceOfTheNeedle) {
    const std::string path = std::string(HULLSCOPE_TEST_DATA) + "/open/needle_duplicates_1e17.txt";
    const PointSet set = read_points(path);
    RunChecker checker;
    checker.start(set.points, {});
    for (int i = 0; i < 3000 && checker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::string detail;
    ASSERT_TRUE(checker.result(&detail));
    if (*checker.result() < 0) GTEST_SKIP() << "the open case passes now: move it out of tests/data/open";
    EXPECT_EQ(*checker.result(), 3);
    EXPECT_EQ(detail, "outside: point 27 is 2.86e+03 above face 12 (limit 1.14e+03)");
    const std::optional<ValidationIssue> f = checker.finding();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->invariant, "outside");
    EXPECT_EQ(f->point, 27);
    EXPECT_EQ(f->face, 12);
    EXPECT_EQ(f->distance, 2864.0);
    EXPECT_GT(f->distance, f->limit);
    EXPECT_NEAR(f->limit, 4 * 285.75, 1e-9);  // 4 tolerances
    // The step the viewer stops at holds face 12, so the selection outlines it.
    Replay r = replay_of(set.points, {});
    const std::size_t step = step_after_iteration(r, 3);
    r.seek(step);
    EXPECT_TRUE(r.state().face_live(12));
}

TEST(RunChecker, FindsTheFirstBrokenIterationOrNone) {
    RunChecker checker;
    checker.start(gen::demo_points(), {});
    for (int i = 0; i < 3000 && checker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(checker.result());
    EXPECT_EQ(*checker.result(), -1) << "the demo keeps every invariant";

    // A tolerance the user set below the rounding of the planes: 1e-16 on points in [-1, 1]³
    // (derived: 2.0e-15). The validator's limit is 4e-16, and at iteration 10 a merged face's
    // vertex is 4.4e-16 off its plane (what `hullscope hull --check --eps 1e-16` reports).
    const std::vector<Vec3> pts = gen::uniform_cube(300, 1);
    HullOptions tight;
    tight.tolerance = 1e-16;
    checker.start(pts, tight);
    for (int i = 0; i < 3000 && checker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::string detail;
    ASSERT_TRUE(checker.result(&detail));
    EXPECT_EQ(*checker.result(), 10) << detail;
    EXPECT_NE(detail.find("flat"), std::string::npos) << detail;
    // The viewer stops where the checker says: the step after iteration 10's last event.
    Replay r = replay_of(pts, tight);
    const std::size_t step = step_after_iteration(r, 10);
    ASSERT_LT(step, r.step_count());
    r.seek(step);
    EXPECT_EQ(r.state().iteration(), 10);
    ASSERT_LT(step, r.events().size());
    // The step is the last of iteration 10: the next event starts iteration 11 or ends the run.
    const Event& next = r.events()[step];
    const auto* stage = std::get_if<StageEvent>(&next);
    ASSERT_TRUE(stage);
    EXPECT_TRUE(stage->kind == StageKind::Finish || (stage->kind == StageKind::Iteration && stage->number == 11));
}

}  // namespace
// ---- edit mode's model (hull_editor.hpp) ----

// The vertex positions of the live faces at the replay's current step, sorted.
std::vector<std::array<double, 3>> live_vertices(const Replay& r) {
    std::set<int> ids;
    for (const ReplayFace& f : r.state().faces()) ids.insert(f.polygon.begin(), f.polygon.end());
    std::vector<std::array<double, 3>> out;
    for (int i : ids) {
        const Vec3 p = r.points()[static_cast<std::size_t>(i)];
        out.push_back({p.x, p.y, p.z});
    }
    std::sort(out.begin(), out.end());
    return out;
}
std::vector<std::array<double, 3>> built_vertices(std::span<const Vec3> points, double tolerance) {
    HullOptions o;
    o.tolerance = tolerance;
    const Hull h = QuickHull3D().build(points, o);
    std::vector<std::array<double, 3>> out;
    for (const Vec3& p : h.positions) out.push_back({p.x, p.y, p.z});
    std::sort(out.begin(), out.end());
    return out;
}

TEST(HullEditor, EveryEditIsAStretchAtTheEndAndSteppingBackShowsTheHullBefore) {
    const std::vector<Vec3> cube = gen::demo_points();
    HullEditor editor(cube, {});
    std::unique_ptr<Replay> r0 = editor.replay();
    const std::size_t end0 = r0->step_count() - 1;
    r0->seek(end0);
    const auto before = live_vertices(*r0);
    EXPECT_EQ(before, built_vertices(cube, editor.hull().tolerance()));

    // An add far outside: a new vertex, the timeline longer, its last step the new hull.
    const int id = editor.add({3, 0.1, 0.2});
    EXPECT_EQ(id, static_cast<int>(cube.size()));
    std::unique_ptr<Replay> r1 = editor.replay();
    ASSERT_GT(r1->step_count(), r0->step_count());
    r1->seek(r1->step_count() - 1);
    std::vector<Vec3> now = editor.hull().points();
    EXPECT_EQ(live_vertices(*r1), built_vertices(now, editor.hull().tolerance()));
    EXPECT_EQ(r1->state().point_status(id), PointStatus::Vertex);
    // Stepping back to where the first timeline ended: its hull, and the new point absent.
    ASSERT_EQ(step_before_edit(*r1, r1->step()), end0);
    r1->seek(end0);
    EXPECT_EQ(live_vertices(*r1), before);
    EXPECT_EQ(r1->state().point_status(id), PointStatus::Removed);
    EXPECT_EQ(chosen_points(*r1, PointChoice::All).size(), cube.size());  // the points of that step
    // And on again: the end of the add.
    EXPECT_EQ(step_after_edit(*r1, end0), r1->step_count() - 1);

    // A move and a removal, each its own stretch; Ctrl+Z's steps walk back over them in turn.
    const int moved = editor.move(id, {0.2, 3, 0.1});
    ASSERT_GE(moved, 0);
    EXPECT_FALSE(editor.hull().contains(id));
    const std::size_t end_move = editor.replay()->step_count() - 1;
    ASSERT_TRUE(editor.remove(moved));
    EXPECT_FALSE(editor.remove(moved));  // refused: removed already
    EXPECT_EQ(editor.edits(), 3);
    std::unique_ptr<Replay> r3 = editor.replay();
    r3->seek(r3->step_count() - 1);
    EXPECT_EQ(live_vertices(*r3), before);  // the cube again
    std::size_t k = r3->step();
    std::vector<std::size_t> ends;
    while (std::optional<std::size_t> b = step_before_edit(*r3, k)) ends.push_back(k = *b);
    ASSERT_EQ(ends.size(), 3u);
    EXPECT_EQ(ends[0], end_move);
    EXPECT_EQ(ends[2], end0);
    r3->seek(end_move);
    EXPECT_EQ(r3->state().point_status(moved), PointStatus::Vertex);
    EXPECT_EQ(r3->state().point_status(id), PointStatus::Removed);
}

TEST(HullEditor, AMovedPreviewIsTheHullOfThePointsWithThePointMoved) {
    const std::vector<Vec3> cube = gen::demo_points();
    HullEditor editor(cube, {});
    const int v = editor.hull().hull().vertices.front();
    const Vec3 to = cube[static_cast<std::size_t>(v)] * 1.5;
    const std::size_t events_before = editor.event_count();
    const std::vector<int> vertices_before = editor.hull().hull().vertices;
    std::unique_ptr<Replay> preview = editor.moved_preview(v, to);
    std::vector<Vec3> moved = cube;
    moved[static_cast<std::size_t>(v)] = to;
    EXPECT_EQ(live_vertices(*preview), built_vertices(moved, editor.hull().tolerance()));
    EXPECT_EQ(preview->state().point_status(v), PointStatus::Vertex);
    // Nothing kept of it: no events told, the edited hull as it was.
    EXPECT_EQ(editor.event_count(), events_before);
    EXPECT_EQ(editor.hull().hull().vertices, vertices_before);
}

TEST(HullEditor, SplitAndFracturePiecesFillTheHull) {
    const std::vector<Vec3> ball = gen::uniform_ball(400, 5);
    HullEditor editor(ball, {});
    const std::vector<HullPiece> halves = editor.split({1, 0, 0}, 0);
    ASSERT_EQ(halves.size(), 2u);
    ASSERT_FALSE(halves[0].points.empty());
    ASSERT_FALSE(halves[1].points.empty());
    EXPECT_LT(halves[0].centre.x, 0);
    EXPECT_GT(halves[1].centre.x, 0);
    const std::vector<HullPiece> whole_piece = editor.split({1, 0, 0}, 10);  // the plane misses
    ASSERT_EQ(whole_piece.size(), 2u);
    EXPECT_TRUE(whole_piece[1].points.empty());
    const double v = whole_piece[0].volume;
    EXPECT_GT(v, 0);
    EXPECT_NEAR(halves[0].volume + halves[1].volume, v, 1e-9 * v);
    const std::vector<HullPiece> cells = editor.fracture(6, 9);
    ASSERT_EQ(cells.size(), 6u);
    double sum = 0;
    std::size_t faces = 0;
    for (const HullPiece& c : cells) sum += c.volume, faces += c.faces;
    EXPECT_NEAR(sum, v, 1e-6 * v);
    const std::vector<HullPiece> again = editor.fracture(6, 9);  // the same seed, the same cells
    for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].volume, again[i].volume);
    // Drawn apart: every piece's faces, each piece moved away from the middle.
    std::vector<int> face_piece;
    std::unique_ptr<Replay> apart = pieces_replay(cells, 0.5, editor.hull().tolerance(), &face_piece);
    EXPECT_EQ(apart->state().face_count(), faces);
    EXPECT_EQ(face_piece.size(), faces);
    EXPECT_EQ(face_piece.back(), 5);
}

TEST(HullEditor, RayPlane) {
    Vec3 at;
    ASSERT_TRUE(ray_plane({0, 0, 5}, {0, 0, -1}, {0, 0, 1}, {0, 0, 1}, &at));
    EXPECT_EQ(at.z, 1);
    EXPECT_FALSE(ray_plane({0, 0, 5}, {1, 0, 0}, {0, 0, 1}, {0, 0, 1}, &at));   // along it
    EXPECT_FALSE(ray_plane({0, 0, 5}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, &at));   // behind
}

}  // namespace hullscope::ui
