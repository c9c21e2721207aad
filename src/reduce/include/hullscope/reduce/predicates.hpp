// The predicates `hullscope reduce` and the viewer's "Reduce this input" offer, made from a
// plain description of one: the one place that knows which class each kind is.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "hullscope/point_writer.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/reduce/command_predicate.hpp"
#include "hullscope/reduce/predicate.hpp"

namespace hullscope::reduce {

struct PredicateChoice {
    enum class Kind { Invalid, Status, Qhull, Test };
    Kind kind = Kind::Invalid;
    std::string invariant;                              // Invalid: one of kInvariantNames; "" any
    HullStatus status = HullStatus::Failed;             // Status: failed or invalid
    std::string command;                                // Test: run by /bin/sh, {} the file's path
    PointWriteFormat format = PointWriteFormat::Qhull;  // Test: the candidate file's format
    double timeout_s = 30;                              // Test: a run past it is killed, and passes
};

// "invalid", "status", "vertices-differ-from-qhull", "test": as --help and the summary say them.
const char* predicate_kind_name(PredicateChoice::Kind kind);

struct MadePredicate {
    std::unique_ptr<Predicate> predicate;
    CommandFails* command = nullptr;  // Test: the same object, for its runs' details
};

// The predicate on builds with `options` (Invalid, Status, Qhull) or on candidate files of
// `dimension` (Test). `interrupted`, polled between iterations of the check and while a command
// runs, makes them throw Interrupted. Throws std::runtime_error when a command's folder cannot
// be made.
MadePredicate make_predicate(const PredicateChoice& choice, const HullOptions& options, int dimension,
                             std::function<bool()> interrupted = {});

}  // namespace hullscope::reduce
