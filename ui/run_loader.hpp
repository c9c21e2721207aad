// Runs built off the UI thread: a point file, a trace, standard input or a generator becomes a
// Replay while the window keeps drawing, with a progress bar; and the validator's check of a
// run, for the breakpoint on the first broken invariant.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "hullscope/catalogue.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/validate.hpp"

namespace hullscope::ui {

// What to open.
// The most points the viewer generates: its Run tab and `view --n` cap the count at it, and
// the loader refuses a generator request beyond it (a lattice's k^3, a cylinder's rings x
// points a ring).
inline constexpr int kMaxGeneratedPoints = 10'000'000;

struct RunRequest {
    enum class Source { Demo, File, Generator, Points } source = Source::Demo;
    std::string path;          // File: a point file or trace; "-" standard input (read once, kept)
    std::vector<Vec3> points;  // Points: held here (a reduced input), of `dimension`, named `label`
    int dimension = 3;
    std::string label;
    std::string kind = "cube";  // Generator: a name of gen::kinds()
    gen::Params params;
    double tolerance = 0;      // 0: derived from the data (a trace keeps its own unless rebuild)
    int max_vertices = 0;      // > 0: a greedy hull of at most this many vertices
    bool rebuild = false;      // File holding a trace: build its points again with these options
    std::size_t keep_step = 0; // the step to stand at when the run is ready (clamped)
    bool from_start = false;   // open at step 0 rather than the first horizon (a lecture)

    std::string name() const;  // "demo", the file's name, "gen sphere n=1000 seed=1"
};

struct LoadedRun {
    RunRequest request;
    std::string error;                // non-empty: the run could not be made, replay is null
    std::unique_ptr<Replay> replay;
    HullOptions options;              // as the run was made
    bool from_trace = false;
    std::string program = "hullscope";  // what made it: a stream's writer (its first word), else hullscope
    double seconds = 0;               // wall time to read, build and index
};

class RunLoader {
public:
    RunLoader() = default;
    ~RunLoader();  // waits for the build under way
    RunLoader(const RunLoader&) = delete;
    RunLoader& operator=(const RunLoader&) = delete;

    // Starts building; a request made while one builds waits for it, and replaces any other
    // waiting request (the latest wins).
    void start(RunRequest request);
    bool busy() const;
    float progress() const;      // 0..1 of the current stage; < 0 when it cannot be told
    std::string stage() const;   // "reading", "building", "indexing"
    std::optional<LoadedRun> take();  // a finished run (or its error), once

private:
    void work(RunRequest request);
    mutable std::mutex mutex_;
    std::thread thread_;
    std::optional<RunRequest> waiting_;
    std::optional<LoadedRun> done_;
    std::string stage_;
    std::atomic<float> progress_{-1};
    std::atomic<bool> busy_{false};
    std::optional<std::string> stdin_data_;  // standard input, read once
};

// The validator after every iteration of a re-run of the same input and options (the run is
// deterministic, so its iterations are the replay's): the first iteration found broken.
class RunChecker {
public:
    ~RunChecker();
    void start(std::vector<Vec3> points, HullOptions options);  // cancels one under way
    bool busy() const { return busy_; }
    float progress() const { return progress_; }
    // The last iteration checked and found whole so far (-1: none yet; 0: the simplex).
    int checked() const { return checked_; }
    // When finished: -1 all invariants held; else the first iteration broken (0: the simplex),
    // and what broke in `detail` ("outside: point 27 is ... above face 12 (limit ...)").
    std::optional<int> result(std::string* detail = nullptr) const;
    // The first issue found, with the face, point, distance and limit it names; nothing while
    // busy or when all held.
    std::optional<ValidationIssue> finding() const;

private:
    void stop();
    std::thread thread_;
    std::atomic<bool> busy_{false}, cancel_{false};
    std::atomic<float> progress_{0};
    std::atomic<int> checked_{-1};
    mutable std::mutex mutex_;
    std::optional<int> result_;
    std::string detail_;
    std::optional<ValidationIssue> finding_;
};

// A lecture demo's input (gen::lecture_input: "2d", "3d") as a run of its points, named by its
// title; none for another name.
std::optional<RunRequest> lecture_request(std::string_view name);

// The step at the end of iteration `iteration` (where a check after it would stand).
std::size_t step_after_iteration(const Replay& replay, int iteration);

}  // namespace hullscope::ui
