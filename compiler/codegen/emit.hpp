#pragma once
// The code generators: from the planner's conditional plans to C++ activities
// (against runtime/activity), to the thesis's Colbert listing syntax, to DOT
// and JSON for inspection, and to the indented listing tinoc prints.
//
// Every output is a pure function of the plans: the same plans give the same
// bytes (no timestamps, no addresses, no unordered containers). Bad input
// (plans of different KBs, two plans with one activity name, an action bound
// two ways, a malformed tree) throws std::invalid_argument with a message
// that names what is wrong.

#include <string>
#include <string_view>
#include <vector>

#include "plan/plan.hpp"

namespace tino::codegen {

struct GeneratedFiles {
  std::string header_name;  // "<kb>_activities.hpp"
  std::string header_text;
  std::string source_name;  // "<kb>_activities.cpp"
  std::string source_text;
};

// One header and one source for all the plans of one KB, in namespace
// tino::generated::<kb>: one `Activity COND_PLAN_FOR_<goal>()` per plan, the
// KB's actions as named constants bound to their behaviors, and
// `const tino::activity::Registry& activities()` listing them by name.
GeneratedFiles emit_cpp_activities(const std::vector<plan::ConditionalPlan>& plans);

// The thesis's listing syntax (`act COND_PLAN_FOR_Room12()`, `start FOLLOWC1TOD4;`,
// `if (SENSEOPENDOOR4_T) {`, `start FAIL;`), names in upper case, 2-space indent.
std::string emit_colbert(const std::vector<plan::ConditionalPlan>& plans);

// The plan tree as a Graphviz digraph.
std::string emit_plan_dot(const plan::ConditionalPlan& plan);

// Every plan's tree (with FOE state ids, costs and bindings), its summary and
// its world table; schema in docs/activities.md.
std::string emit_plan_json(const std::vector<plan::ConditionalPlan>& plans);

// The indented listing tinoc prints for a plan: its actions in KB names, a
// sensing action followed by its two branches, each branch ending in SUCCESS
// or FAIL.
std::string render_plan_listing(const plan::ConditionalPlan& plan);

// `--emit knowledge`: one source defining `const char* knowledge()` in
// tino::generated::<kb>, the JSON document (format "tino-knowledge") an
// on-robot program plans from (docs/replanning.md): the KB as canonical
// source (`kb_source`), the plan policy, and each plan's activity, goal and
// initial state.
struct GeneratedKnowledge {
  std::string source_name;  // "<kb>_knowledge.cpp"
  std::string source_text;
};
GeneratedKnowledge emit_knowledge(const std::string& kb_source, const std::vector<plan::ConditionalPlan>& plans,
                                  std::string_view policy);

}  // namespace tino::codegen
