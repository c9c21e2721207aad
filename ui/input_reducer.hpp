// "Reduce this input": the run's points shrunk in the background to a small set that still
// fails (src/reduce, the predicates `hullscope reduce` offers), with progress and a cancel, the
// smallest set handed back to be opened as a run.
#pragma once

#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hullscope/quickhull.hpp"
#include "hullscope/reduce/predicates.hpp"
#include "hullscope/reduce/reduce.hpp"
#include "hullscope/vec3.hpp"

namespace hullscope::ui {

struct ReduceRequest {
    reduce::PredicateChoice predicate;  // what "still fails" means
    std::vector<Vec3> points;           // the run's input
    int dimension = 3;                  // of the input: 2 or 3
    HullOptions options;                // as the run was made (the tolerance, the vertex limit)
};

struct ReduceOutcome {
    std::string error;           // the input does not fail (and why), or the predicate failed to start
    bool cancelled = false;      // cancel() or a new start(): `smallest` is the best so far
    reduce::Candidate smallest;  // still failing; ids into the request's points
    std::size_t input_points = 0;
    std::size_t runs = 0;        // of the predicate
    double seconds = 0;
    std::string finding;         // what the predicate found on the smallest set
};

class InputReducer {
public:
    ~InputReducer();  // cancels one under way
    void start(ReduceRequest request);  // cancels one under way
    void cancel();
    bool busy() const { return busy_; }
    // Where the reduction stands (the smallest failing set so far, the predicate's runs).
    reduce::Progress progress() const;
    std::optional<ReduceOutcome> take();  // a finished reduction, once

private:
    void stop();
    void work(ReduceRequest request);
    std::thread thread_;
    std::atomic<bool> busy_{false}, cancel_{false};
    mutable std::mutex mutex_;
    reduce::Progress progress_;
    std::optional<ReduceOutcome> done_;
};

}  // namespace hullscope::ui
