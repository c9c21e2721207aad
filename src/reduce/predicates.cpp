#include "hullscope/reduce/predicates.hpp"

#include <utility>

#include "hullscope/reduce/hull_predicates.hpp"
#include "hullscope/reduce/qhull_predicate.hpp"

namespace hullscope::reduce {

const char* predicate_kind_name(PredicateChoice::Kind kind) {
    switch (kind) {
        case PredicateChoice::Kind::Invalid: return "invalid";
        case PredicateChoice::Kind::Status: return "status";
        case PredicateChoice::Kind::Qhull: return "vertices-differ-from-qhull";
        case PredicateChoice::Kind::Test: return "test";
    }
    return "invalid";
}

MadePredicate make_predicate(const PredicateChoice& choice, const HullOptions& options, int dimension,
                             std::function<bool()> interrupted) {
    MadePredicate made;
    switch (choice.kind) {
        case PredicateChoice::Kind::Invalid:
            made.predicate = std::make_unique<InvalidHull>(options, choice.invariant, std::move(interrupted));
            break;
        case PredicateChoice::Kind::Status: made.predicate = std::make_unique<BuildStatusIs>(options, choice.status); break;
        case PredicateChoice::Kind::Qhull: made.predicate = std::make_unique<VerticesDifferFromQhull>(options); break;
        case PredicateChoice::Kind::Test: {
            auto command = std::make_unique<CommandFails>(
                CommandOptions{choice.command, choice.format, dimension, choice.timeout_s, std::move(interrupted)});
            made.command = command.get();
            made.predicate = std::move(command);
            break;
        }
    }
    return made;
}

}  // namespace hullscope::reduce
