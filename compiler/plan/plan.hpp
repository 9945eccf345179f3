#pragma once
// A conditional plan as the planner hands it to the code generators: a finite
// tree of actions in which a sensing action splits into the branch taken when
// the sensed proposition is true and the one taken when it is false, ending in
// SUCCESS or FAIL (semantics.md section 3). It carries the KB's names and the
// runtime bindings, so that the generators need nothing else from the KB.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tino::plan {

// The runtime behavior an action is bound to in the KB, with its artifacts:
// `moving FollowC1ToC5 = FollowCorridor(Corridor1, Corridor5);`
struct Binding {
  std::string behavior;                // "FollowCorridor"; empty when the KB binds none
  std::vector<std::string> artifacts;  // {"Corridor1", "Corridor5"}
  std::optional<std::chrono::milliseconds> timeout{};  // `timeout 30 s`, whole 100 ms cycles

  friend bool operator==(const Binding&, const Binding&) = default;
};

struct Step {
  enum class Kind { action, sense, success, fail };

  Kind kind = Kind::fail;
  std::string action;        // KB name of the action, for action and sense steps
  Binding binding;           // for action and sense steps
  std::string proposition;   // sense steps: the sensed proposition S ("OpenDoor4")
  std::string negation;      // sense steps: the concept standing for not-S ("ClosedDoor4")
  double cost = 0;           // the action's cost (1 unless the KB says otherwise)
  std::uint32_t state = 0;   // FOE state in which this step starts (0 = init)
  // action: exactly one; sense: {branch when S, branch when not-S}; leaves: none.
  std::vector<Step> next;
};

// A world assigns a truth value to each sensed proposition (semantics.md 3).
using World = std::map<std::string, bool>;

struct WorldOutcome {
  World world;               // only the propositions the plan senses
  bool success = false;
  double cost = 0;           // sum of the costs of the actions executed in it
  double probability = 0;    // its probability, conditioned on consistency
};

struct ConditionalPlan {
  std::string kb_name;       // "office" (file stem of the main KB)
  std::string kb_path;       // as given to tinoc, for the generated comment
  std::string goal_name;     // activity suffix: COND_PLAN_FOR_<goal_name>
  std::string goal_text;     // the goal concept as written ("Corridor1 ⊓ LightRoom10Off")
  std::string init_text;     // the initial state description as written
  Step root;

  bool strong = false;       // success in every consistent world
  double success_probability = 0;
  double expected_cost = 0;
  double worst_case_cost = 0;
  // The validation table: one row per consistent assignment of the sensed
  // propositions the plan depends on, in a deterministic order.
  std::vector<WorldOutcome> worlds;
};

}  // namespace tino::plan
