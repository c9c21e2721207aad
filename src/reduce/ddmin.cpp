#include "hullscope/reduce/ddmin.hpp"

#include <algorithm>
#include <numeric>

namespace hullscope::reduce {

namespace {

// Chunk i of `granularity` near-equal contiguous chunks of a set of `size` items: [begin, end).
std::size_t chunk_begin(std::size_t i, std::size_t granularity, std::size_t size) {
    return i * size / granularity;
}

}  // namespace

std::vector<std::size_t> ddmin(std::size_t n, const SubsetFails& fails,
                               const std::function<void(const DdminStep&)>& on_test) {
    std::vector<std::size_t> set(n);
    std::iota(set.begin(), set.end(), std::size_t{0});
    std::size_t granularity = 2;
    // After a chunk was removed: the chunks before it were tried away already, and each chunk
    // alone did not fail (a chunk one item larger seldom will), so the next pass starts its
    // complements where this one stopped and skips the chunks alone.
    std::size_t first_complement = 0;
    bool after_removal = false;
    std::vector<std::size_t> trial;
    while (set.size() >= 2) {
        granularity = std::min(granularity, set.size());
        const bool try_chunks = granularity > 2 && !after_removal;  // with two, each is the other's complement
        DdminStep step{set.size(), granularity, 0, try_chunks ? 2 * granularity : granularity};
        auto test = [&](std::span<const std::size_t> subset) {
            const bool failed = fails(subset);
            ++step.test;
            if (on_test) on_test(step);
            return failed;
        };
        bool reduced = false;
        for (std::size_t i = 0; i < granularity && try_chunks && !reduced; ++i) {
            const auto b = set.begin() + static_cast<std::ptrdiff_t>(chunk_begin(i, granularity, set.size()));
            const auto e = set.begin() + static_cast<std::ptrdiff_t>(chunk_begin(i + 1, granularity, set.size()));
            trial.assign(b, e);
            if (test(trial)) {
                set = trial;
                granularity = 2;
                first_complement = 0;
                after_removal = false;
                reduced = true;
            }
        }
        for (std::size_t k = 0; k < granularity && !reduced; ++k) {
            const std::size_t i = (first_complement + k) % granularity;
            const std::size_t b = chunk_begin(i, granularity, set.size());
            const std::size_t e = chunk_begin(i + 1, granularity, set.size());
            trial.assign(set.begin(), set.begin() + static_cast<std::ptrdiff_t>(b));
            trial.insert(trial.end(), set.begin() + static_cast<std::ptrdiff_t>(e), set.end());
            if (test(trial)) {
                set = trial;
                granularity = std::max<std::size_t>(granularity - 1, 2);
                first_complement = i;
                after_removal = true;
                reduced = true;
            }
        }
        if (reduced) continue;
        // A whole pass removed nothing; at one item a chunk, that proves 1-minimality.
        if (granularity >= set.size()) break;
        granularity = std::min(2 * granularity, set.size());
        first_complement = 0;
        after_removal = false;
    }
    return set;
}

}  // namespace hullscope::reduce
