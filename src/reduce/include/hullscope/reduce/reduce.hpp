// A failing point set shrunk to a small one that still fails: ddmin over the points, then each
// coordinate's decimal digits shortened, then exact duplicates dropped, in rounds until the
// digits and duplicates change nothing. What "fails" means is the caller's (a predicate, predicate.hpp); nothing
// here knows of hulls, files or processes.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope::reduce {

// Asked of candidate point sets: does this one still fail? Never asked about an empty set.
using PointsFail = std::function<bool(std::span<const Vec3> points)>;

// A predicate throws this to stop the reduction (an interrupt); reduce() then returns the
// smallest failing set found so far.
struct Interrupted {};

struct Candidate {
    std::vector<Vec3> points;
    std::vector<std::size_t> ids;  // each point's index in the original input
};

enum class Stage { Points, Digits, Duplicates };
const char* stage_name(Stage stage);  // "points", "digits", "duplicates"

// Where the reduction stands, after each run of the predicate.
struct Progress {
    Stage stage = Stage::Points;
    int round = 1;
    std::size_t points = 0;       // the smallest failing set so far
    std::size_t runs = 0;         // the predicate's runs so far
    std::size_t step = 0, steps = 0;  // the run's place in the stage's current pass
};

struct ReduceOptions {
    int dimension = 3;  // the coordinates that are shortened: x and y, and z when 3
    std::function<void(const Progress&)> on_progress;
};

struct ReduceResult {
    Candidate smallest;       // fails (as far as the predicate said), and is 1-minimal when whole
    std::size_t runs = 0;     // the predicate's runs
    std::size_t cached = 0;   // candidates asked about again, answered from the first answer
    int rounds = 0;
    std::size_t duplicates_dropped = 0;
    bool interrupted = false;  // a predicate threw Interrupted: `smallest` is the best so far
};

// Shrinks `input`, which must fail, to a set that still fails and is 1-minimal in two senses:
// without any one of its points it does not fail, and with any one coordinate written with
// one significant digit fewer it does not fail. Rounds of three stages, until the last two
// change nothing (the set ddmin leaves can lose no one point; only new coordinates can change
// that):
//  - points: ddmin (ddmin.hpp) over the points;
//  - digits: each coordinate in turn (point by point, x, y, z) rounded to k significant
//    digits (0: the value 0), k found by binary search between 0 and the length of its
//    shortest round-trip decimal (at most 17, so at most 5 runs) such that it fails with k
//    digits and not with k - 1;
//  - duplicates: points now equal to an earlier one, dropped all at once, else one by one.
// The predicate is asked about each distinct candidate once (answers are remembered by a
// 128-bit hash of the coordinates). The same input and predicate give the same result.
ReduceResult reduce(Candidate input, const PointsFail& fails, const ReduceOptions& options = {});

// The significant digits of v's shortest round-trip decimal (0.25: 2, 1e+17: 1, 0: 0).
int significant_digits(double v);
// v rounded to `digits` significant decimal digits (0: the value 0).
double round_to_digits(double v, int digits);

}  // namespace hullscope::reduce
