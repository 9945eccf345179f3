// emit_plan_dot: the plan tree as a Graphviz digraph (`dot -Tsvg`), one node
// per step, the two branches of a sensing action labelled with the sensed
// proposition and its negation.
#include <fmt/format.h>

#include "codegen/emit.hpp"
#include "codegen/names.hpp"
#include "codegen/plan_walk.hpp"
#include "plan/probability.hpp"

namespace tino::codegen {

namespace {

std::string dot_string(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    if (c == '\n') {
      quoted += "\\n";
      continue;
    }
    quoted += c;
  }
  return quoted + "\"";
}

class DotWriter {
 public:
  // Writes the branch starting at `first`; returns the id of its first node.
  int branch(const plan::Step& first) {
    int previous = -1;
    int first_id = -1;
    for (const plan::Step* step : branch_steps(first)) {
      const int id = next_id_++;
      if (first_id < 0) first_id = id;
      node(*step, id);
      if (previous >= 0) out_ += fmt::format("  n{} -> n{};\n", previous, id);
      previous = id;
      if (step->kind == plan::Step::Kind::sense) {
        const int yes = branch(step->next[0]);
        const int no = branch(step->next[1]);
        const std::string negation = step->negation.empty() ? "not " + step->proposition : step->negation;
        out_ += fmt::format("  n{} -> n{} [label={}];\n", id, yes, dot_string(step->proposition));
        out_ += fmt::format("  n{} -> n{} [label={}, style=dashed];\n", id, no, dot_string(negation));
      }
    }
    return first_id;
  }
  const std::string& text() const { return out_; }

 private:
  void node(const plan::Step& step, int id) {
    const std::string state = fmt::format("state {}", step.state);
    switch (step.kind) {
      case plan::Step::Kind::action:
      case plan::Step::Kind::sense: {
        std::string label = step.action;
        if (!step.binding.behavior.empty())
          label += fmt::format("\n{}({})", step.binding.behavior, fmt::join(step.binding.artifacts, ", "));
        label += fmt::format("\n{}, cost {}", state, step.cost);
        out_ += fmt::format("  n{} [shape={}, label={}];\n", id, step.kind == plan::Step::Kind::sense ? "diamond" : "box",
                            dot_string(label));
        break;
      }
      case plan::Step::Kind::success:
        out_ += fmt::format("  n{} [shape=doublecircle, color=darkgreen, label={}];\n", id,
                            dot_string("SUCCESS\n" + state));
        break;
      case plan::Step::Kind::fail:
        out_ += fmt::format("  n{} [shape=octagon, color=red, label={}];\n", id, dot_string("FAIL\n" + state));
        break;
    }
  }

  int next_id_ = 0;
  std::string out_;
};

}  // namespace

std::string emit_plan_dot(const plan::ConditionalPlan& plan) {
  check_plan(plan);
  DotWriter writer;
  writer.branch(plan.root);
  std::string out = fmt::format("digraph {} {{\n", dot_string(activity_name(plan)));
  out += fmt::format("  label={};\n  labelloc=t;\n", dot_string(fmt::format(
      "{}: goal {}{} ({}, success {})", activity_name(plan), one_line(plan.goal_text.empty() ? plan.goal_name : plan.goal_text),
      plan.init_text.empty() ? "" : " from " + one_line(plan.init_text), plan.strong ? "strong" : "weak",
      plan::probability_text(plan.success_probability))));
  out += "  node [fontname=\"Helvetica\", fontsize=10];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  out += writer.text();
  out += "}\n";
  return out;
}

}  // namespace tino::codegen
