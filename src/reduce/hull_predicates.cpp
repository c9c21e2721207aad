#include "hullscope/reduce/hull_predicates.hpp"

#include <algorithm>
#include <utility>

#include "hullscope/reduce/reduce.hpp"
#include "hullscope/validate.hpp"

namespace hullscope::reduce {

InvalidHull::InvalidHull(HullOptions options, std::string invariant, std::function<bool()> interrupted)
    : options_(options), invariant_(std::move(invariant)), interrupted_(std::move(interrupted)) {}

bool InvalidHull::fails(std::span<const Vec3> points) {
    if (interrupted_ && interrupted_()) throw Interrupted{};
    std::function<bool(int)> on_step;
    if (interrupted_) on_step = [this](int) { return !interrupted_(); };
    const StepwiseCheck check = check_build(points, options_, on_step);
    if (check.cancelled) throw Interrupted{};
    if (check.ok()) {
        finding_ = check.checked < 0 ? "nothing to check" : "whole after iteration " + std::to_string(check.checked);
        return false;
    }
    const auto wanted = std::find_if(check.issues.begin(), check.issues.end(), [&](const ValidationIssue& i) {
        return invariant_.empty() || i.invariant == invariant_;
    });
    const ValidationIssue& shown = wanted != check.issues.end() ? *wanted : check.issues.front();
    finding_ = "iteration " + std::to_string(check.broken_iteration) + ": " + shown.invariant + ": " + shown.detail;
    return wanted != check.issues.end();
}

std::string InvalidHull::passing_means() const {
    return invariant_.empty() ? "hull --check finds no broken invariant"
                              : "hull --check finds no broken '" + invariant_ + "' invariant";
}

BuildStatusIs::BuildStatusIs(HullOptions options, HullStatus status) : options_(options), status_(status) {}

bool BuildStatusIs::fails(std::span<const Vec3> points) {
    const Hull hull = builder_.build(points, options_);
    finding_ = std::string("status ") + hull_status_name(hull.status) + (hull.message.empty() ? "" : ": " + hull.message);
    return hull.status == status_;
}

std::string BuildStatusIs::passing_means() const {
    return std::string("the build's status is not ") + hull_status_name(status_);
}

}  // namespace hullscope::reduce
