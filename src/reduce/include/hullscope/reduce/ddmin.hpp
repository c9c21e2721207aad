// Delta debugging (Zeller and Hildebrandt, "Simplifying and Isolating Failure-Inducing Input",
// 2002): the ddmin algorithm over the items 0 .. n-1 of anything, knowing nothing of points.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace hullscope::reduce {

// Asked of a subset (ascending item numbers): does it still fail?
using SubsetFails = std::function<bool(std::span<const std::size_t> subset)>;

// Where ddmin stands, after each test: the size of the smallest failing subset so far, the
// granularity (how many chunks it is cut into) and the test's place among the pass's tests
// (each chunk alone and without it; without it only, when chunks alone are not tried).
struct DdminStep {
    std::size_t size = 0;
    std::size_t granularity = 0;
    std::size_t test = 0, tests = 0;
};

// A subset of 0 .. n-1 (ascending) that fails and is 1-minimal: it fails, and without any one
// of its items it does not (a single item is not tried without itself: the empty set is no
// input). `fails` must hold for all n items; it is never asked about the empty set.
//
// Cut the current set into `granularity` chunks (2 at first); if a chunk fails it becomes the
// set (granularity 2); else if the set without a chunk fails, that becomes the set (granularity
// one less, the next pass trying complements from that chunk on and no chunks alone); else
// double the granularity, up to the set's size, where a pass that removes nothing proves
// 1-minimality. Tests: O(n^2) in the worst case; when k items cause the failure together, of
// the order of k * log2(n) for the search and k to 2k for the pass that proves the result.
// The same subset may be asked about more than once (reduce() remembers the answers).
std::vector<std::size_t> ddmin(std::size_t n, const SubsetFails& fails,
                               const std::function<void(const DdminStep&)>& on_test = {});

}  // namespace hullscope::reduce
