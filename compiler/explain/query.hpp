#pragma once
// The argument of `tinoc --explain`: a state and what to explain in it.
//
//   s14:OpenDoor8                         state 14 of the run's FOE (`init` is state 0)
//   FollowC1ToD4,SenseOpenDoor4+:Room12   the state the path of actions from init reaches
//   :Corridor1                            the initial state (the empty path)
//   s3:EnterD4                            why an action is (or is not) executable there
//
// A sensing action in a path names its outcome: `SenseOpenDoor4+` (or `⁺`)
// for the proposition, `SenseOpenDoor4-` (`⁻`) for its negation.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kb/model.hpp"

namespace tino::explain {

struct Query {
  std::optional<std::uint32_t> state_number;  // `sN` or `init`
  std::vector<std::string> path;               // otherwise: the actions from init
  std::string target;                          // a concept or an action
};

struct QueryError {
  std::string message;
  std::string help;
};

// Splits the text at its last `:`; a state number is `init`, `sN` or `N`.
std::optional<Query> parse_query(std::string_view text, QueryError& error);

// A path element as a role: a moving action's name, or a sensing action's
// name with its outcome.
std::optional<kb::RoleId> resolve_path_step(const kb::Model& model, const std::string& name, QueryError& error);

}  // namespace tino::explain
