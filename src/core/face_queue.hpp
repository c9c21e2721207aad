// Which face the next iteration takes its extreme point from. Internal to the core.
//
// Faces with many outside points are served first, the farthest point first: early extreme
// points cut away the most interior points. The rest, last in first out: the face just made is
// next to the work just done, so the mesh stays hot in cache. Entries go stale when a face dies;
// they are skipped by checking the id, because slots are reused.
//
// A greedy build (a vertex limit) serves every face from the heap, the farthest point over the
// whole hull first. Its entries also go stale when a face's farthest point changes; every change
// pushes the face again, so an entry whose distance is no longer the face's is skipped.
#pragma once

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

#include "conflict_lists.hpp"
#include "hullscope/mesh.hpp"

namespace hullscope::detail {

class FaceQueue {
public:
    static constexpr std::size_t kBigList = 256;

    void set_greedy(bool greedy) { greedy_ = greedy; }

    // Face `slot` now has `points` outside points (its farthest_distance set).
    void push(int slot, const Face& f, std::size_t points) {
        if (greedy_ || points >= kBigList) {
            big_.emplace_back(f.farthest_distance, -f.id, slot);
            std::push_heap(big_.begin(), big_.end());
        } else {
            small_.emplace_back(slot, f.id);
        }
    }

    // The live face to serve next, or kNone when no face has an outside point left.
    int pick(const HalfEdgeMesh& mesh, const ConflictLists& lists) {
        auto has_points = [&](int slot, int id) {
            const Face& f = mesh.faces[slot];
            return f.id == id && f.state == FaceState::Live && f.conflict != kNone &&
                   !lists[f.conflict].empty();
        };
        while (!big_.empty()) {
            auto [distance, neg_id, slot] = big_.front();
            if (has_points(slot, -neg_id) && (!greedy_ || mesh.faces[slot].farthest_distance == distance))
                return slot;
            std::pop_heap(big_.begin(), big_.end());
            big_.pop_back();
        }
        while (!small_.empty()) {
            auto [slot, id] = small_.back();
            if (has_points(slot, id)) return slot;
            small_.pop_back();
        }
        return kNone;
    }

    void free_memory() {
        big_ = {};
        small_ = {};
    }

private:
    std::vector<std::tuple<double, int, int>> big_;  // (farthest distance, -id, slot), a heap
    std::vector<std::pair<int, int>> small_;         // (slot, id), a stack
    bool greedy_ = false;
};

}  // namespace hullscope::detail
