// The points of an EditableHull in a uniform grid of cells over their bounding box, so that a
// vertex removal finds the points under the vertex's faces by looking in the cells of their
// bounding box rather than at every point. Internal to the core.
//
// The cells are one array sorted by cell (counted, then filled: two passes, no allocation per
// cell); points added later wait in a short list looked through by every query, and the cells
// are made again once that list is over an eighth of the points (and over 256). Removed points are not taken out:
// the caller skips them (the builder keeps which points are gone).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope::detail {

class PointGrid {
public:
    // Cells for every point of `points` (ids are their indices), about two points a cell.
    void reset(std::span<const Vec3> points) {
        Vec3 lo{0, 0, 0}, hi{0, 0, 0};
        bool first = true;
        for (const Vec3& p : points) {
            if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
            if (first) lo = hi = p, first = false;
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
        const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
        side_ = static_cast<int>(std::clamp(std::cbrt(static_cast<double>(points.size()) / 2), 1.0, 128.0));
        cell_ = extent > 0 ? extent / side_ : 1.0;
        origin_ = lo;
        const std::size_t cells = static_cast<std::size_t>(side_) * side_ * side_;
        start_.assign(cells + 1, 0);
        for (const Vec3& p : points) ++start_[cell_of(p) + 1];
        for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
        ids_.resize(points.size());
        std::vector<int> at(start_.begin(), start_.end() - 1);
        for (int i = 0; i < static_cast<int>(points.size()); ++i) ids_[static_cast<std::size_t>(at[cell_of(points[i])]++)] = i;
        later_.clear();
        count_ = points.size();
    }
    // Point `id` (points[id]) joined the set. Ids the cells were made with are in them already
    // (reset() takes every point, those of a batch not yet inserted too).
    void insert(int id, std::span<const Vec3> points) {
        if (static_cast<std::size_t>(id) < count_) return;
        later_.push_back(id);
        if (later_.size() > std::max<std::size_t>(256, count_ / 8)) reset(points);
    }
    // Every id whose cell meets the box [lo, hi] (some outside it), and every id added since the
    // cells were made that lies in the box.
    void find(Vec3 lo, Vec3 hi, std::span<const Vec3> points, std::vector<int>& out) const {
        const int x0 = index(lo.x, origin_.x), x1 = index(hi.x, origin_.x);
        const int y0 = index(lo.y, origin_.y), y1 = index(hi.y, origin_.y);
        const int z0 = index(lo.z, origin_.z), z1 = index(hi.z, origin_.z);
        for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) {
                const std::size_t row = (static_cast<std::size_t>(x) * side_ + y) * side_;
                out.insert(out.end(), ids_.begin() + start_[row + z0], ids_.begin() + start_[row + z1 + 1]);
            }
        for (int id : later_) {
            const Vec3 p = points[static_cast<std::size_t>(id)];
            if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z)
                out.push_back(id);
        }
    }
    bool empty() const { return start_.empty(); }

private:
    // Points beyond the box the cells were made for share its border cells.
    int index(double c, double origin) const {
        const double i = std::floor((c - origin) / cell_);
        if (!(i > 0)) return 0;  // NaN too: refused by the next build, kept anywhere till then
        return i >= side_ - 1 ? side_ - 1 : static_cast<int>(i);
    }
    std::size_t cell_of(Vec3 p) const {
        return (static_cast<std::size_t>(index(p.x, origin_.x)) * side_ + index(p.y, origin_.y)) * side_ +
               index(p.z, origin_.z);
    }

    std::vector<int> start_;  // per cell: where its ids begin in ids_ (one more at the end)
    std::vector<int> ids_;    // the ids, by cell
    std::vector<int> later_;  // added since
    Vec3 origin_{0, 0, 0};
    double cell_ = 1;
    int side_ = 1;
    std::size_t count_ = 0;
};

}  // namespace hullscope::detail
