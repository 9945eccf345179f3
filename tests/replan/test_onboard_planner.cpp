// The planner a robot program carries: the task's plan is tinoc's, what was
// observed is never sensed again, an action excluded where it failed is not
// planned from there, and the knowledge document survives any KB text.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "codegen/emit.hpp"
#include "replan/onboard_planner.hpp"

namespace tino::generated::office { const char* knowledge(); }

using namespace tino;

namespace {

std::vector<std::string> actions_of(const plan::Step& step) {
  std::vector<std::string> out;
  for (const plan::Step* s = &step; s->kind == plan::Step::Kind::action || s->kind == plan::Step::Kind::sense;
       s = &s->next.front()) {
    out.push_back(s->action);
  }
  return out;
}

}  // namespace

TEST_CASE("on-board planner: the office task as tinoc planned it, then replans from revised knowledge") {
  replan::OnBoardPlanner planner(tino::generated::office::knowledge());
  REQUIRE(planner.task("COND_PLAN_FOR_Room12"));
  const auto first = planner.plan_task(*planner.task("COND_PLAN_FOR_Room12"));
  REQUIRE(first.plan);
  CHECK(first.success == doctest::Approx(0.75));
  CHECK(first.expected_cost == doctest::Approx(4.75));

  // Door4 sensed open, then found closed: the robot knows ClosedDoor4 and
  // does not go back to sense it again, though the KB forgets ClosedDoor4
  // through moving actions.
  const std::vector<knowledge::Literal> closed4 = {{"OpenDoor4", "ClosedDoor4", false}};
  const auto replan = planner.plan("Room12", {"CloseToDoor4"}, closed4, {});
  REQUIRE(replan.plan);
  CHECK(replan.success == doctest::Approx(0.5));
  CHECK(actions_of(replan.plan->root) ==
        std::vector<std::string>{"FollowC1ToC5", "FollowC5ToC7", "FollowC7ToD8", "SenseOpenDoor8", "EnterD8"});

  // FollowC1ToC5 failed in Corridor1: with Door4 closed nothing is left.
  const auto none = planner.plan("Room12", {"Corridor1"}, closed4, {{"Corridor1", "FollowC1ToC5"}});
  CHECK_FALSE(none.plan);
  CHECK(none.from == "Corridor1 ⊓ ClosedDoor4");
  // Without the exclusion the same state has a plan.
  CHECK(planner.plan("Room12", {"Corridor1"}, closed4, {}).plan);

  CHECK(planner.precondition_literals("EnterD4") == std::vector<knowledge::Literal>{{"OpenDoor4", "ClosedDoor4", true}});
  CHECK(planner.precondition_literals("FollowC1ToC5").empty());
}

TEST_CASE("tinoc --emit knowledge: the KB text comes back whole from the raw string, whatever it holds") {
  plan::ConditionalPlan plan;
  plan.kb_name = "odd";
  plan.kb_path = "odd.kb";
  plan.goal_name = "A";
  plan.goal_text = "A";
  plan.init_text = "B";
  const std::string source = "// a comment with )tino\" in it\nconcept A, B;\ninit B;\n";
  const auto emitted = codegen::emit_knowledge(source, {plan}, "best");
  CHECK(emitted.source_name == "odd_knowledge.cpp");
  // JSON escapes the quote, so the literal's own delimiter cannot occur in it.
  const auto begin = emitted.source_text.find("R\"tino(") + 7;
  const auto end = emitted.source_text.rfind(")tino\"");
  REQUIRE(end != std::string::npos);
  const auto document = nlohmann::json::parse(emitted.source_text.substr(begin, end - begin));
  CHECK(document.at("source") == source);
  CHECK(document.at("tasks").at(0).at("activity") == "COND_PLAN_FOR_A");
}
