// What "still fails" means to `hullscope reduce`: hullscope's own check and status, Qhull as an
// oracle, and a command of the user's run on a file (exit status, signals, the timeout, the
// process group, interrupts).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/types.h>
#include <unistd.h>

#include "hullscope/generators.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/point_writer.hpp"
#include "hullscope/reduce/command_predicate.hpp"
#include "hullscope/reduce/hull_predicates.hpp"
#include "hullscope/reduce/qhull_predicate.hpp"
#include "hullscope/reduce/reduce.hpp"
#include "hullscope/validate.hpp"

namespace hullscope::reduce {
namespace {

namespace fs = std::filesystem;

const std::string kNeedle = std::string(HULLSCOPE_TEST_DATA_DIR) + "/open/needle_duplicates_1e17.txt";

std::vector<Vec3> needle() { return read_points(kNeedle).points; }

// The open case stays open until the builder is fixed; then these tests have nothing to find.
#define SKIP_IF_NEEDLE_FIXED(points)                                                            \
    if (check_build(points, {}).ok())                                                          \
    GTEST_SKIP() << kNeedle << " passes --check now: the open case is fixed (move it out of open/)"

TEST(InvalidHull, FailsOnTheOpenNeedleCase) {
    const std::vector<Vec3> pts = needle();
    SKIP_IF_NEEDLE_FIXED(pts);
    InvalidHull any({}, "");
    EXPECT_TRUE(any.fails(pts));
    EXPECT_NE(any.last_finding().find("outside"), std::string::npos) << any.last_finding();
    InvalidHull outside({}, "outside");
    EXPECT_TRUE(outside.fails(pts));
    InvalidHull euler({}, "euler");
    EXPECT_FALSE(euler.fails(pts)) << "the first broken iteration breaks 'outside', not 'euler'";
    EXPECT_NE(euler.last_finding().find("outside"), std::string::npos);
    for (const ValidationIssue& issue : check_build(pts, {}).issues)
        EXPECT_NE(std::find(kInvariantNames.begin(), kInvariantNames.end(), issue.invariant), kInvariantNames.end())
            << issue.invariant;
}

TEST(InvalidHull, PassesOnSoundInputs) {
    InvalidHull any({}, "");
    EXPECT_FALSE(any.fails(gen::uniform_ball(2000, 4)));
    EXPECT_NE(any.last_finding().find("whole after iteration"), std::string::npos) << any.last_finding();
    EXPECT_FALSE(any.fails(gen::lattice(4)));
}

TEST(InvalidHull, InterruptedBetweenIterations) {
    int asked = 0;
    InvalidHull any({}, "", [&] { return ++asked > 3; });
    EXPECT_THROW(any.fails(gen::on_sphere(500, 2)), Interrupted);
    EXPECT_GT(asked, 3);
}

TEST(BuildStatusIs, FindsTheStatusAsked) {
    std::vector<Vec3> pts = gen::uniform_ball(50, 1);
    BuildStatusIs invalid({}, HullStatus::Invalid);
    EXPECT_FALSE(invalid.fails(pts));
    EXPECT_EQ(invalid.last_finding(), "status ok");
    pts[7].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(invalid.fails(pts));
    BuildStatusIs failed({}, HullStatus::Failed);
    EXPECT_FALSE(failed.fails(pts));
}

// The unit cube's corners (0..7) and outward planes, and points beside it.
struct CubeCase {
    std::vector<Vec3> points;
    std::vector<Plane> planes;
    std::vector<int> corners;
    CubeCase() {
        for (int i = 0; i < 8; ++i) {
            points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
            corners.push_back(i);
        }
        for (int axis = 0; axis < 3; ++axis) {
            Vec3 n;
            (axis == 0 ? n.x : axis == 1 ? n.y : n.z) = 1;
            planes.push_back({n, 1});
            planes.push_back({n * -1.0, 0});
        }
        points.push_back({0.5, 0.5, 1 + 1e-9});  // 8: on the top within the limit
        points.push_back({0.5, 0.5, 1.5});       // 9: well above it
        points.push_back({0.5, 0.5, 0.5});       // 10: the centre
        points.push_back({0, 0, 0});             // 11: corner 0 again
    }
};

TEST(VertexDifferences, ByPositionAndBeyondTheLimitOnly) {
    const CubeCase c;
    const double limit = 1e-6;
    std::vector<int> with = c.corners;
    with.push_back(8);
    EXPECT_TRUE(vertex_differences(c.points, c.corners, c.planes, with, c.planes, limit).empty())
        << "a vertex within the limit of the other hull is the same hull, merged differently";

    with.back() = 9;
    auto d = vertex_differences(c.points, c.corners, c.planes, with, c.planes, limit);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].point, 9u);
    EXPECT_FALSE(d[0].hullscope_only);
    EXPECT_DOUBLE_EQ(d[0].distance, 0.5);

    with.back() = 10;
    d = vertex_differences(c.points, with, c.planes, c.corners, c.planes, limit);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].point, 10u);
    EXPECT_TRUE(d[0].hullscope_only);
    EXPECT_DOUBLE_EQ(d[0].distance, -0.5) << "a vertex deep inside the other hull is not extreme";

    std::vector<int> copy = c.corners;
    copy[0] = 11;
    EXPECT_TRUE(vertex_differences(c.points, c.corners, c.planes, copy, c.planes, limit).empty())
        << "of duplicates either copy may be the vertex";
}

TEST(VerticesDifferFromQhull, AgreeOnSoundInputs) {
    VerticesDifferFromQhull differ({});
    EXPECT_FALSE(differ.fails(gen::uniform_ball(1000, 9)));
    EXPECT_NE(differ.last_finding().find("same vertices"), std::string::npos) << differ.last_finding();
    std::vector<Vec3> flat;  // coplanar: compared as 2-D hulls
    for (const Vec3& p : gen::uniform_ball(300, 2)) flat.push_back({p.x, p.y, 0.25});
    EXPECT_FALSE(differ.fails(flat));
    EXPECT_NE(differ.last_finding().find("2-D"), std::string::npos) << differ.last_finding();
    HullOptions two_d;
    two_d.input_dimension = 2;
    VerticesDifferFromQhull differ_2d(two_d);
    std::vector<Vec3> disc;
    for (const Vec3& p : gen::uniform_ball(300, 3)) disc.push_back({p.x, p.y, 0});
    EXPECT_FALSE(differ_2d.fails(disc)) << differ_2d.last_finding();
    EXPECT_FALSE(differ.fails(std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
    EXPECT_NE(differ.last_finding().find("segment"), std::string::npos) << differ.last_finding();
}

TEST(VerticesDifferFromQhull, FindsTheNeedlesPointOutside) {
    // What `reduce --invalid` made of the open needle case: hullscope leaves point 3 about 3,400
    // above a face (the limit is about 1,000); Qhull has it as a vertex.
    const std::vector<Vec3> pts = {{5e16, 6e16, 0},
                                   {1.43e17, 1.4e17, 0},
                                   {142989288169016992.0, 142989288169016992.0, 1e17},
                                   {142989288169017296.0, 142989288169017296.0, 4e16},
                                   {142989288169011808.0, 142989288169012000.0, 0},
                                   {-5e16, -5e16, 0}};
    SKIP_IF_NEEDLE_FIXED(pts);
    VerticesDifferFromQhull differ({});
    EXPECT_TRUE(differ.fails(pts));
    EXPECT_NE(differ.last_finding().find("point 3 is a vertex of Qhull's 3-D hull only"), std::string::npos)
        << differ.last_finding();
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

CommandOptions command(const std::string& cmd, double timeout_s = 30) {
    CommandOptions o;
    o.command = cmd;
    o.timeout_s = timeout_s;
    return o;
}

class Scratch : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("hullscope-test-predicates-" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

using CommandFailsTest = Scratch;

TEST_F(CommandFailsTest, ExitStatusDecides) {
    const std::vector<Vec3> pts = {{1, 2, 3}, {0.5, 0.25, 0}};
    CommandFails exits3(command("test -s {} && exit 3"));
    EXPECT_TRUE(exits3.fails(pts));
    EXPECT_EQ(exits3.last_run().exit_status, 3);
    EXPECT_EQ(exits3.last_finding(), "exit status 3");
    CommandFails passes(command("test -s {}"));
    EXPECT_FALSE(passes.fails(pts));
    EXPECT_EQ(passes.passing_means(), "'test -s {}' exits with status 0 on it");
}

TEST_F(CommandFailsTest, TheCandidateFileHoldsThePoints) {
    const std::vector<Vec3> pts = {{1, 2, 3}, {0.1, -0.25, 1e17}};
    for (PointWriteFormat f : {PointWriteFormat::Qhull, PointWriteFormat::Off, PointWriteFormat::Ply}) {
        CommandOptions o = command("cp {} '" + path("seen") + "'");
        o.format = f;
        CommandFails copy(o);
        EXPECT_FALSE(copy.fails(pts));
        EXPECT_EQ(read_file(path("seen")), encode_points(pts, 3, f));
        EXPECT_NE(copy.command_line().find(std::string("candidate.") + (f == PointWriteFormat::Qhull ? "txt" : point_write_format_name(f))),
                  std::string::npos) << copy.command_line();
    }
    CommandOptions o = command("cp {} '" + path("seen2d") + "'");
    o.dimension = 2;
    CommandFails copy(o);
    copy.fails(std::vector<Vec3>{{1, 2, 0}});
    EXPECT_EQ(read_file(path("seen2d")), "2\n1\n1 2\n");
}

TEST_F(CommandFailsTest, ACrashFails) {
    CommandFails crashes(command("kill -SEGV $$ # {}"));
    EXPECT_TRUE(crashes.fails(std::vector<Vec3>{{0, 0, 0}}));
    EXPECT_EQ(crashes.last_run().signal, SIGSEGV);
    EXPECT_NE(crashes.last_finding().find("signal 11"), std::string::npos) << crashes.last_finding();
}

TEST_F(CommandFailsTest, ACommandTheShellCannotFindIsNotRun) {
    CommandFails missing(command("hullscope-no-such-command-anywhere {}"));
    EXPECT_TRUE(missing.fails(std::vector<Vec3>{{0, 0, 0}}));
    EXPECT_TRUE(missing.last_run().not_run());
    EXPECT_NE(missing.output_tail().find("not found"), std::string::npos) << missing.output_tail();
}

// True once the process is gone (or a zombie nobody reaps, as in a container without init).
bool gone(pid_t pid) {
    if (kill(pid, 0) != 0) return true;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const std::size_t paren = text.rfind(')');
    return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] == 'Z';
}

bool gone_soon(pid_t pid) {
    for (int i = 0; i < 500 && !gone(pid); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return gone(pid);
}

TEST_F(CommandFailsTest, ATimeoutKillsTheWholeGroupAndPasses) {
    const std::string pidfile = path("pid");
    CommandFails hangs(command("sleep 30 & echo $! > '" + pidfile + "'; wait # {}", 0.3));
    EXPECT_FALSE(hangs.fails(std::vector<Vec3>{{0, 0, 0}}));
    EXPECT_TRUE(hangs.last_run().timed_out);
    EXPECT_EQ(hangs.timeouts(), 1u);
    const pid_t child = std::stoi(read_file(pidfile));
    EXPECT_TRUE(gone_soon(child)) << "the command's own child, sleep " << child << ", outlived the timeout";
}

TEST_F(CommandFailsTest, WhatTheCommandLeavesRunningIsKilled) {
    const std::string pidfile = path("pid");
    CommandFails leaves(command("sleep 30 & echo $! > '" + pidfile + "'; exit 1 # {}"));
    EXPECT_TRUE(leaves.fails(std::vector<Vec3>{{0, 0, 0}}));
    const pid_t child = std::stoi(read_file(pidfile));
    EXPECT_TRUE(gone_soon(child)) << "sleep " << child << " outlived the command";
}

TEST_F(CommandFailsTest, InterruptedWhileRunning) {
    const auto start = std::chrono::steady_clock::now();
    CommandOptions o = command("sleep 30 # {}");
    o.interrupted = [&] { return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(200); };
    CommandFails slow(o);
    EXPECT_THROW(slow.fails(std::vector<Vec3>{{0, 0, 0}}), Interrupted);
}

TEST_F(CommandFailsTest, ItsFolderGoesWithIt) {
    std::string folder;
    {
        CommandFails where(command("dirname {} > '" + path("folder") + "'"));
        where.fails(std::vector<Vec3>{{0, 0, 0}});
        folder = read_file(path("folder"));
        folder.erase(folder.find_last_not_of('\n') + 1);
        EXPECT_TRUE(fs::is_directory(folder)) << folder;
    }
    EXPECT_FALSE(fs::exists(folder)) << folder;
}

TEST(SubstitutePath, QuotedForTheShell) {
    EXPECT_EQ(substitute_path("hull {} --check {}", "/tmp/a b"), "hull '/tmp/a b' --check '/tmp/a b'");
    EXPECT_EQ(substitute_path("cat {}", "it's"), "cat 'it'\\''s'");
    EXPECT_EQ(substitute_path("echo {x}", "p"), "echo {x}");
}

}  // namespace
}  // namespace hullscope::reduce
