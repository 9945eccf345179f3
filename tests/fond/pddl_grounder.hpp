#pragma once
// Grounds the typed FOND PDDL tinoc emits (fond_pddl.hpp, typed where the
// KB's families allow it) into the 0-ary subset the interpreter reads, the
// way a planner's translator instantiates schemas: each action once per fact
// of the static predicate in its precondition (a predicate no effect
// changes), static atoms evaluated away. Written from the PDDL semantics,
// independently of the emitter.
//
// An atom `(k-OpenDoor_ CloseToDoor-8)` becomes `(k-OpenDoor8)`: each `_` of
// the predicate's name is replaced by the value of its argument (the object
// named `<type>-<value>`), so that a grounded typed export names the 0-ary
// export's fluents and the two can be compared atom by atom.

#include <string>

namespace tino::test::pddl {

struct GroundedText {
  std::string domain;
  std::string problem;
  std::size_t schemas = 0;    // actions with parameters in the input
  std::size_t instances = 0;  // the actions they grounded to
};

// Throws std::runtime_error on input outside tinoc's typed subset.
GroundedText ground_typed(const std::string& domain, const std::string& problem);

}  // namespace tino::test::pddl
