#pragma once
// What the FOND tests share: emitting a compiled KB's goal, and reading the
// emitter's names back (docs/fond-pddl.md, "Names").

#include <doctest/doctest.h>

#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "../compiler/compile_helpers.hpp"
#include "fond/fond_pddl.hpp"

namespace tino::test::fond {

inline std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

struct Emitted {
  tino::fond::FondPddl pddl;
  std::vector<reasoner::NfId> goals;
  reasoner::NormalForm init;
};

// The KB's last goal, from its own initial state if it has one, with every
// sensing action kept (the whole FOE) unless `skip_irrelevant_sensing`.
inline Emitted emit(Compiled& c, const std::string& name = "test", bool skip_irrelevant_sensing = false) {
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  REQUIRE(!model.goals.empty());
  const auto& goal = model.goals.back();
  REQUIRE((goal.from || model.init));
  Emitted e;
  e.init = reasoner.store().get(reasoner.normalize(goal.from ? *goal.from : *model.init));
  e.goals.push_back(reasoner.normalize(goal.alternatives.front()));
  e.pddl = tino::fond::emit_fond_pddl(reasoner, e.init, e.goals, name, {"test.kb", "", "", 20'000, skip_irrelevant_sensing});
  return e;
}

inline bool is_goal_action(const std::string& pddl_name) { return pddl_name.rfind("achieve-goal-", 0) == 0; }

// The FOE edge label ("enterd4", "senseopendoor4+") of a PDDL action's
// outcome (the interpreter's index; 0 is the + outcome of a draw).
// "senseopendoor4-when-room12-recall-closeddoor4" is SenseOpenDoor4's
// negative outcome: KB names have no '-', the emitter's suffixes start with one.
inline std::string edge_label(const kb::Model& model, const std::string& pddl_name, std::uint32_t outcome) {
  const std::string kb_name = pddl_name.substr(0, pddl_name.find('-'));
  const auto recall = pddl_name.find("-recall-");
  for (const kb::Action& action : model.actions) {
    if (lower(action.name) != kb_name) continue;
    if (action.kind != kb::ActionKind::sensing) return kb_name;
    if (recall != std::string::npos) {
      return kb_name + (pddl_name.substr(recall + 8) == lower(model.concept_name(action.proposition)) ? "+" : "-");
    }
    return kb_name + (outcome == 0 ? "+" : "-");
  }
  FAIL("a PDDL action that runs no KB action: " << pddl_name);
  return {};
}

}  // namespace tino::test::fond
