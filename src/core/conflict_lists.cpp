#include "conflict_lists.hpp"

#include <utility>

namespace hullscope::detail {

void ConflictLists::orphan(Face& f) {
    if (f.conflict != kNone) orphaned_.push_back(f.conflict);
    if (f.coplanar != kNone) orphaned_.push_back(f.coplanar);
    f.conflict = kNone;
    f.coplanar = kNone;
    f.farthest = kNone;
    f.farthest_distance = 0;
}

// The absorbed face's outside points are orphans (they may be above other new faces), while its
// coplanar points stay coplanar: a merge moves the plane by less than a tolerance, and sorting
// them all again at every merge would make inputs with many points on flat sides quadratic. (As
// in Qhull, they are sorted again only when their face is deleted or refitted, and tried against
// new faces beside it at a small sine: see recheck_coplanar_beside_cone.)
void ConflictLists::absorb(Face& keep, Face& gone) {
    int from = gone.coplanar;
    gone.coplanar = kNone;
    orphan(gone);
    if (from == kNone) return;
    if (keep.coplanar == kNone) { keep.coplanar = from; return; }
    if (lists_[from].size() > lists_[keep.coplanar].size()) std::swap(from, keep.coplanar);
    lists_[keep.coplanar].append(lists_[from]);
    release(from);
}

std::size_t ConflictLists::orphaned_points() const {
    std::size_t total = 0;
    for (int l : orphaned_) total += lists_[l].size();
    return total;
}

void ConflictLists::release_orphaned() {
    for (int l : orphaned_) release(l);
    orphaned_.clear();
}

void ConflictLists::restart() {
    for (PointList& l : lists_) l.clear();
    free_ = {};
    for (int l = static_cast<int>(lists_.size()) - 1; l >= 0; --l) free_.push_back(l);
    orphaned_ = {};
}

void ConflictLists::free_memory() {
    lists_ = std::vector<PointList>();
    free_ = {};
    orphaned_ = {};
}

}  // namespace hullscope::detail
