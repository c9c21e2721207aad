// hullscope's hull against Qhull's (libqhull_r, plain "qhull" as the tests run it, see
// qhull_reference.hpp), as an oracle: do their vertex sets differ beyond the tolerance?
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hullscope/quickhull.hpp"
#include "hullscope/reduce/predicate.hpp"

namespace hullscope::reduce {

// A point that is a vertex of one hull and not of the other (compared by position: of
// duplicates, each program may keep another copy) and lies farther than the limit from the
// other hull's boundary: outside it (a vertex the other missed) or inside it (one that is not
// extreme there). Within the limit the two hulls merely merged differently.
struct VertexDifference {
    std::size_t point = 0;       // index into the points compared
    bool hullscope_only = true;  // a vertex of hullscope's hull only; else of Qhull's only
    double distance = 0;         // above the other hull's planes: > 0 outside, < 0 inside
};

// `ours` and `theirs`: vertex indices into `points`; the planes: each hull's outward planes
// (distance = dot(normal, p) - offset). Ascending by point, hullscope's first.
std::vector<VertexDifference> vertex_differences(std::span<const Vec3> points, std::span<const int> ours,
                                                 std::span<const Plane> our_planes, std::span<const int> theirs,
                                                 std::span<const Plane> their_planes, double limit);

// hullscope's hull of the points against Qhull's, by the dimension hullscope found:
//  - 3: Qhull's 3-D hull; when Qhull finds none (flat for its own roundoff), they differ;
//  - 2 (a 2-D input, or coplanar points): Qhull's 2-D hull of the points projected as
//    hullscope projected them, against hullscope's polygon, edge lines for planes;
//  - 1 or 0 (collinear, coincident), or no hull at all: nothing compared.
// Vertices of one hull only within the limit (the validator's: 4 times hullscope's tolerance)
// of the other's planes are not differences: there the two merely merged differently.
struct QhullComparison {
    int dimension = 0;           // hullscope's hull's
    bool compared = false;       // a 3-D or 2-D hull was compared
    bool qhull_ok = true;        // Qhull built a hull (else its exit code and first line)
    int qhull_exit = 0;
    std::string qhull_message;
    std::size_t ours = 0, theirs = 0;  // vertices: hullscope's, Qhull's
    double limit = 0;
    std::vector<VertexDifference> differences;  // point: the input's index
    bool agree() const { return !compared || (qhull_ok && differences.empty()); }
};
QhullComparison compare_with_qhull(std::span<const Vec3> points, const Hull& hull);

// Fails when the hulls differ (compare_with_qhull), hullscope's built with the options (the
// tolerance derived from the candidate, or the --eps given). A lower-dimensional hull does not
// differ, and no hull at all is not a difference of vertices (--status finds that).
class VerticesDifferFromQhull : public Predicate {
public:
    explicit VerticesDifferFromQhull(HullOptions options);
    bool fails(std::span<const Vec3> points) override;
    std::string passing_means() const override;
    std::string last_finding() const override { return finding_; }

private:
    HullOptions options_;
    QuickHull3D builder_;
    std::string finding_;
};

}  // namespace hullscope::reduce
