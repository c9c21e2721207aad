// Predicates on hullscope's own build of the candidate: a broken invariant (what `hull
// --check` finds, through check_build) and a build status.
#pragma once

#include <functional>
#include <string>

#include "hullscope/quickhull.hpp"
#include "hullscope/reduce/predicate.hpp"

namespace hullscope::reduce {

// Fails when check_build (validate.hpp) finds a broken invariant; with `invariant` (one of
// kInvariantNames) only when the first broken iteration's findings include that one.
// `interrupted` is polled between iterations; when it says so, fails() throws Interrupted.
class InvalidHull : public Predicate {
public:
    InvalidHull(HullOptions options, std::string invariant, std::function<bool()> interrupted = {});
    bool fails(std::span<const Vec3> points) override;
    std::string passing_means() const override;
    std::string last_finding() const override { return finding_; }

private:
    HullOptions options_;
    std::string invariant_;  // empty: any
    std::function<bool()> interrupted_;
    std::string finding_;
};

// Fails when the build's status is `status` (not Ok).
class BuildStatusIs : public Predicate {
public:
    BuildStatusIs(HullOptions options, HullStatus status);
    bool fails(std::span<const Vec3> points) override;
    std::string passing_means() const override;
    std::string last_finding() const override { return finding_; }

private:
    HullOptions options_;
    HullStatus status_;
    QuickHull3D builder_;  // kept: its buffers keep their capacity from run to run
    std::string finding_;
};

}  // namespace hullscope::reduce
