#include "hullscope/reduce/reduce.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "hullscope/reduce/ddmin.hpp"

namespace hullscope::reduce {

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

struct Key {
    std::uint64_t a, b;
    bool operator==(const Key&) const = default;
};
struct KeyHash {
    std::size_t operator()(const Key& k) const { return static_cast<std::size_t>(k.a); }
};

// Two independent 64-bit hashes of the coordinates' bits, in order.
Key key_of(std::span<const Vec3> points) {
    std::uint64_t a = 0x243f6a8885a308d3ull ^ points.size(), b = 0x13198a2e03707344ull + points.size();
    for (const Vec3& p : points)
        for (double c : {p.x, p.y, p.z}) {
            const std::uint64_t w = std::bit_cast<std::uint64_t>(c);
            a = mix(a ^ w);
            b = mix(b + (w ^ 0xa4093822299f31d0ull));
        }
    return {a, b};
}

double& coordinate(Vec3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

// Asks the predicate, once per distinct candidate, and reports progress after each run.
class Runner {
public:
    Runner(const PointsFail& fails, const ReduceOptions& options, ReduceResult& result)
        : fails_(fails), options_(options), result_(result) {}

    void remember(std::span<const Vec3> points, bool failed) { answers_[key_of(points)] = failed; }

    bool fails(std::span<const Vec3> points, Stage stage, std::size_t step, std::size_t steps) {
        const Key key = key_of(points);
        if (const auto it = answers_.find(key); it != answers_.end()) {
            ++result_.cached;
            return it->second;
        }
        const bool failed = fails_(points);
        answers_.emplace(key, failed);
        ++result_.runs;
        if (options_.on_progress) {
            Progress p;
            p.stage = stage;
            p.round = result_.rounds;
            p.points = failed ? std::min(points.size(), result_.smallest.points.size())
                              : result_.smallest.points.size();
            p.runs = result_.runs;
            p.step = step;
            p.steps = steps;
            options_.on_progress(p);
        }
        return failed;
    }

private:
    const PointsFail& fails_;
    const ReduceOptions& options_;
    ReduceResult& result_;
    std::unordered_map<Key, bool, KeyHash> answers_;
};

Candidate subset_of(const Candidate& c, std::span<const std::size_t> items) {
    Candidate out;
    out.points.reserve(items.size());
    out.ids.reserve(items.size());
    for (std::size_t i : items) {
        out.points.push_back(c.points[i]);
        out.ids.push_back(c.ids[i]);
    }
    return out;
}

// ddmin over the points; the smallest failing subset so far is kept in `best` as it is found.
void reduce_points(Candidate& best, Runner& run) {
    const Candidate start = best;
    std::size_t step = 0, steps = 0;
    std::vector<Vec3> trial;
    ddmin(
        start.points.size(),
        [&](std::span<const std::size_t> subset) {
            trial.clear();
            for (std::size_t i : subset) trial.push_back(start.points[i]);
            const bool failed = run.fails(trial, Stage::Points, step, steps);
            if (failed && subset.size() < best.points.size()) best = subset_of(start, subset);
            return failed;
        },
        [&](const DdminStep& s) {
            step = s.test;
            steps = s.tests;
        });
}

// Each coordinate rounded to as few significant digits as still fail (binary search).
bool shorten_digits(Candidate& best, Runner& run, int dimension) {
    bool changed = false;
    const std::size_t steps = best.points.size() * static_cast<std::size_t>(dimension);
    for (std::size_t i = 0; i < best.points.size(); ++i) {
        for (int axis = 0; axis < dimension; ++axis) {
            double& c = coordinate(best.points[i], axis);
            const double original = c;
            const int length = significant_digits(original);
            int failing = length, passing = -1;  // fails with `failing` digits; -1: none tried
            double kept = original;
            while (failing - passing > 1) {
                const int digits = (failing + passing) / 2;
                c = round_to_digits(original, digits);
                if (run.fails(best.points, Stage::Digits, i * static_cast<std::size_t>(dimension) + axis, steps)) {
                    failing = digits;
                    kept = c;
                } else {
                    passing = digits;
                    c = kept;
                }
            }
            c = kept;
            changed |= kept != original;
        }
    }
    return changed;
}

// Points equal to an earlier one: all dropped at once if the rest still fails, else one by one.
bool drop_duplicates(Candidate& best, Runner& run, std::size_t& dropped) {
    std::vector<std::size_t> order(best.points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto less = [&](std::size_t i, std::size_t j) {
        const Vec3 a = best.points[i], b = best.points[j];
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    std::stable_sort(order.begin(), order.end(), less);
    std::vector<char> duplicate(best.points.size(), 0);
    for (std::size_t k = 1; k < order.size(); ++k)
        if (best.points[order[k]] == best.points[order[k - 1]]) duplicate[order[k]] = 1;
    const std::size_t count = static_cast<std::size_t>(std::count(duplicate.begin(), duplicate.end(), 1));
    if (count == 0) return false;

    auto without = [&](auto&& dropped_item) {
        std::vector<std::size_t> keep;
        for (std::size_t i = 0; i < best.points.size(); ++i)
            if (!dropped_item(i)) keep.push_back(i);
        return subset_of(best, keep);
    };
    const Candidate all_dropped = without([&](std::size_t i) { return duplicate[i] != 0; });
    if (run.fails(all_dropped.points, Stage::Duplicates, 0, count + 1)) {
        best = all_dropped;
        dropped += count;
        return true;
    }
    bool changed = false;
    std::size_t step = 1;
    // From the last, so that the indices of the duplicates still to try stay where they are.
    for (std::size_t i = best.points.size(); i-- > 0;) {
        if (!duplicate[i]) continue;
        const Candidate trial = without([&](std::size_t j) { return j == i; });
        if (run.fails(trial.points, Stage::Duplicates, step++, count + 1)) {
            best = trial;
            ++dropped;
            changed = true;
        }
    }
    return changed;
}

}  // namespace

const char* stage_name(Stage stage) {
    switch (stage) {
        case Stage::Points: return "points";
        case Stage::Digits: return "digits";
        case Stage::Duplicates: return "duplicates";
    }
    return "points";
}

int significant_digits(double v) {
    if (v == 0) return 0;
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    int digits = 0;
    for (const char* p = buf; p != r.ptr && *p != 'e'; ++p) digits += *p >= '0' && *p <= '9';
    return digits;
}

double round_to_digits(double v, int digits) {
    if (digits <= 0) return 0.0;
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, digits - 1);
    double out = 0;
    std::from_chars(buf, r.ptr, out, std::chars_format::scientific);
    return out;
}

ReduceResult reduce(Candidate input, const PointsFail& fails, const ReduceOptions& options) {
    ReduceResult result;
    if (input.ids.size() != input.points.size()) {
        input.ids.resize(input.points.size());
        std::iota(input.ids.begin(), input.ids.end(), std::size_t{0});
    }
    result.smallest = std::move(input);
    Runner run(fails, options, result);
    run.remember(result.smallest.points, true);
    const int dimension = std::clamp(options.dimension, 1, 3);
    try {
        for (int round = 1;; ++round) {
            result.rounds = round;
            reduce_points(result.smallest, run);
            // ddmin leaves a set no one point can leave; only new coordinates can change that
            // (a duplicate that can go is one such change).
            bool changed = shorten_digits(result.smallest, run, dimension);
            changed |= drop_duplicates(result.smallest, run, result.duplicates_dropped);
            if (!changed) break;
        }
    } catch (const Interrupted&) {
        result.interrupted = true;
    }
    return result;
}

}  // namespace hullscope::reduce
