// What "still fails" means to `hullscope reduce`: one predicate a kind (hull_predicates.hpp,
// qhull_predicate.hpp, command_predicate.hpp), asked about candidate point sets.
#pragma once

#include <span>
#include <string>

#include "hullscope/vec3.hpp"

namespace hullscope::reduce {

class Predicate {
public:
    virtual ~Predicate() = default;
    // True when the points still fail. May throw Interrupted (reduce.hpp).
    virtual bool fails(std::span<const Vec3> points) = 0;
    // What failing means, to finish "the input does not fail: ..." ("hull --check finds no
    // broken invariant").
    virtual std::string passing_means() const = 0;
    // What the last run found, one sentence ("iteration 3: outside: point 5 is ... above face
    // 9", "exit status 1").
    virtual std::string last_finding() const = 0;
};

}  // namespace hullscope::reduce
