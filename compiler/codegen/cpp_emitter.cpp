// emit_cpp_activities: the plans of one KB as C++20 activities that read like
// the thesis's Colbert listings, one statement per plan step.
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "codegen/emit.hpp"
#include "codegen/names.hpp"
#include "codegen/plan_walk.hpp"
#include "plan/probability.hpp"

namespace tino::codegen {

namespace {

std::string cpp_string(std::string_view text) {
  std::string literal = "\"";
  for (char c : text) {
    switch (c) {
      case '"': literal += "\\\""; break;
      case '\\': literal += "\\\\"; break;
      case '\n': literal += "\\n"; break;
      case '\t': literal += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          literal += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
        else
          literal += c;
    }
  }
  return literal + "\"";
}

struct ActionConstant {
  std::string identifier;  // in namespace actions
  const plan::Step* first_use = nullptr;
};

// The KB's actions, in order of first use, each a constant with a unique
// identifier; one KB action must be bound one way.
class ActionTable {
 public:
  void collect(const plan::Step& first) {
    for (const plan::Step* step : branch_steps(first)) {
      if (step->kind == plan::Step::Kind::action || step->kind == plan::Step::Kind::sense) add(*step);
      if (step->kind == plan::Step::Kind::sense)
        for (const auto& branch : step->next) collect(branch);
    }
  }
  const std::string& identifier(const plan::Step& step) const { return by_name_.at(step.action).identifier; }
  const std::vector<std::string>& order() const { return order_; }
  const ActionConstant& constant(const std::string& action) const { return by_name_.at(action); }

 private:
  void add(const plan::Step& step) {
    auto found = by_name_.find(step.action);
    if (found != by_name_.end()) {
      const plan::Step& seen = *found->second.first_use;
      if (seen.binding != step.binding || seen.cost != step.cost)
        throw std::invalid_argument(fmt::format("action `{}` appears with two bindings or costs", step.action));
      return;
    }
    std::string base = cpp_identifier(step.action);
    if (is_cpp_keyword(base)) base += "_action";
    std::string id = base;
    for (int suffix = 2; used_.contains(id); ++suffix) id = fmt::format("{}_{}", base, suffix);
    used_.insert(id);
    by_name_.emplace(step.action, ActionConstant{id, &step});
    order_.push_back(step.action);
  }

  std::map<std::string, ActionConstant> by_name_;
  std::set<std::string> used_;
  std::vector<std::string> order_;
};

std::string kb_namespace(const std::string& kb_name) { return "tino::generated::" + cpp_identifier(kb_name); }

std::string plan_summary(const plan::ConditionalPlan& plan, const std::string& prefix) {
  std::string text = fmt::format("{}Goal: {}\n", prefix, one_line(plan.goal_text.empty() ? plan.goal_name : plan.goal_text));
  if (!plan.init_text.empty()) text += fmt::format("{}Initial state: {}\n", prefix, one_line(plan.init_text));
  text += fmt::format("{}{} plan: success probability {}, expected cost {:.4g}, worst-case cost {:.4g}\n", prefix,
                      plan.strong ? "Strong" : "Weak", plan::probability_text(plan.success_probability), plan.expected_cost,
                      plan.worst_case_cost);
  constexpr std::size_t shown = 8;
  std::size_t failing = 0;
  for (const auto& row : plan.worlds) {
    if (row.success) continue;
    if (failing++ < shown) text += fmt::format("{}  fails when {}\n", prefix, describe_world(row.world));
  }
  if (failing > shown) text += fmt::format("{}  ... and in {} more worlds\n", prefix, failing - shown);
  return text;
}

// The local holding a sensed value: the proposition's name, unless that would
// hide a name the body uses or is a keyword.
std::string sensed_variable(const std::string& proposition) {
  static const std::set<std::string, std::less<>> taken{"Activity", "actions", "fail", "sense", "start", "tino", "std"};
  std::string name = cpp_identifier(proposition);
  if (taken.contains(name) || is_cpp_keyword(name) || name.starts_with("_"))
    name = "sensed" + (name.starts_with("_") ? name : "_" + name);
  return name;
}

class BodyWriter {
 public:
  explicit BodyWriter(const ActionTable& actions) : actions_(actions) {}

  void branch(const plan::Step& first, int depth) {
    const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
    for (const plan::Step* step : branch_steps(first)) {
      switch (step->kind) {
        case plan::Step::Kind::action:
          out_ += fmt::format("{}co_await start(actions::{}).or_fail();\n", indent, actions_.identifier(*step));
          break;
        case plan::Step::Kind::sense: {
          // Not `if (co_await ...)`: g++ 12 miscompiles a co_await in a condition.
          const std::string value = sensed_variable(step->proposition);
          out_ += fmt::format("{}if (const bool {} = co_await sense(actions::{}, {}); {}) {{\n", indent, value,
                              actions_.identifier(*step), cpp_string(step->proposition), value);
          branch(step->next[0], depth + 1);
          out_ += fmt::format("{}}} else {{\n", indent);
          branch(step->next[1], depth + 1);
          out_ += fmt::format("{}}}\n", indent);
          break;
        }
        case plan::Step::Kind::success:
          if (depth == 1 && step == &first) out_ += fmt::format("{}co_return;  // the goal holds at the start\n", indent);
          break;
        case plan::Step::Kind::fail: out_ += fmt::format("{}co_await fail();\n", indent); break;
      }
    }
  }
  const std::string& text() const { return out_; }

 private:
  const ActionTable& actions_;
  std::string out_;
};

std::string action_constant(const plan::Step& step, const std::string& identifier) {
  std::vector<std::string> artifacts;
  for (const auto& artifact : step.binding.artifacts) artifacts.push_back(cpp_string(artifact));
  const bool bound = !step.binding.behavior.empty();
  const std::string behavior = bound ? step.binding.behavior : step.action;
  std::string comment = bound ? fmt::format("// {} = {}({}), cost {}", step.action, behavior,
                                            fmt::join(step.binding.artifacts, ", "), step.cost)
                              : fmt::format("// {}: the KB binds no behavior, the executor resolves the action's name; cost {}",
                                            step.action, step.cost);
  if (step.kind == plan::Step::Kind::sense) comment += fmt::format("; senses {}", step.proposition);
  std::string timeout;  // the KB's `timeout`: every start of the action has it
  if (step.binding.timeout) {
    comment += fmt::format(", timeout {} ms", step.binding.timeout->count());
    timeout = fmt::format(", std::chrono::milliseconds{{{}}}", step.binding.timeout->count());
  }
  const std::string braced_artifacts = artifacts.empty() ? "{}" : fmt::format("{{{}}}", fmt::join(artifacts, ", "));
  return fmt::format("{}\nconst tino::activity::Action {}{{{}, {{{}, {}}}, {}{}}};\n", comment, identifier,
                     cpp_string(step.action), cpp_string(behavior), braced_artifacts, step.cost, timeout);
}

}  // namespace

GeneratedFiles emit_cpp_activities(const std::vector<plan::ConditionalPlan>& plans) {
  const std::string kb = check_plans(plans);
  const std::string kb_path = one_line(plans.front().kb_path.empty() ? kb : plans.front().kb_path);
  const std::string ns = kb_namespace(kb);
  GeneratedFiles files;
  files.header_name = cpp_identifier(kb) + "_activities.hpp";
  files.source_name = cpp_identifier(kb) + "_activities.cpp";

  ActionTable actions;
  for (const auto& plan : plans) actions.collect(plan.root);

  // --- header
  std::string& h = files.header_text;
  h += fmt::format("// Generated by tinoc from {}: do not edit, regenerate.\n", kb_path);
  h += "//\n// One activity per goal:\n";
  for (const auto& plan : plans)
    h += fmt::format("//   {}  goal {}{}\n", activity_name(plan),
                     one_line(plan.goal_text.empty() ? plan.goal_name : plan.goal_text),
                     plan.init_text.empty() ? "" : " from " + one_line(plan.init_text));
  h += "#pragma once\n\n#include \"activity/activity.hpp\"\n#include \"activity/registry.hpp\"\n\n";
  h += fmt::format("namespace {} {{\n\n", ns);
  for (const auto& plan : plans) {
    h += plan_summary(plan, "// ");
    h += fmt::format("tino::activity::Activity {}();\n\n", activity_name(plan));
  }
  h += "// Every activity above, by name (for a command line that names one).\n";
  h += "const tino::activity::Registry& activities();\n\n";
  h += fmt::format("}}  // namespace {}\n", ns);

  // --- source
  std::string& s = files.source_text;
  s += fmt::format("// Generated by tinoc from {}: do not edit, regenerate.\n", kb_path);
  s += fmt::format("#include \"{}\"\n\n", files.header_name);
  s += fmt::format("namespace {} {{\n\n", ns);
  s += "using tino::activity::Activity;\nusing tino::activity::fail;\nusing tino::activity::sense;\n"
       "using tino::activity::start;\n\n";
  s += "// The KB's actions these plans use, each bound to the runtime behavior that implements it.\n";
  s += "namespace actions {\n\n";
  for (const auto& name : actions.order()) {
    const auto& constant = actions.constant(name);
    s += action_constant(*constant.first_use, constant.identifier);
  }
  s += "\n}  // namespace actions\n\n";
  for (const auto& plan : plans) {
    s += plan_summary(plan, "// ");
    s += fmt::format("Activity {}() {{\n", activity_name(plan));
    BodyWriter body{actions};
    body.branch(plan.root, 1);
    s += body.text();
    s += "}\n\n";
  }
  s += "const tino::activity::Registry& activities() {\n";
  s += "  static const tino::activity::Registry registry = [] {\n";
  s += "    tino::activity::Registry all;\n";
  for (const auto& plan : plans)
    s += fmt::format("    all.add({}, {});\n", cpp_string(activity_name(plan)), activity_name(plan));
  s += "    return all;\n  }();\n  return registry;\n}\n\n";
  s += fmt::format("}}  // namespace {}\n", ns);
  return files;
}

}  // namespace tino::codegen
