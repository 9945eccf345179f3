#include "driver/dump_stage.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tino::driver {

std::optional<DumpStage> dump_stage_named(std::string_view name) {
  if (name == "ast") return DumpStage::ast;
  if (name == "model") return DumpStage::model;
  if (name == "tbox") return DumpStage::tbox;
  if (name == "normal-forms") return DumpStage::normal_forms;
  return std::nullopt;
}

namespace {

std::string position(const SourceManager& sources, const SourceLoc& loc) {
  if (loc.file >= sources.size()) return "<command line>";
  const SourceFile& file = sources.file(loc.file);
  const LineColumn lc = file.line_column(loc.begin);
  return fmt::format("{}:{}:{}", file.path(), lc.line, lc.column);
}

std::string_view origin_name(kb::RuleOrigin origin) {
  switch (origin) {
    case kb::RuleOrigin::user: return "rule";
    case kb::RuleOrigin::sense_shorthand: return "from `sense ... when`";
    case kb::RuleOrigin::disjunction: return "from `⊑ ... ⊔ ...`";
    case kb::RuleOrigin::sensing_effect: return "sensing effect";
  }
  return "rule";
}

std::string names(const kb::Model& model, const std::vector<kb::ConceptId>& concepts) {
  std::vector<std::string> out;
  for (kb::ConceptId c : concepts) out.push_back(model.concept_name(c));
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string normal_form_text(const reasoner::Reasoner& reasoner, const reasoner::NormalForm& nf) {
  const kb::Model& model = reasoner.model();
  std::vector<std::string> parts;
  for (kb::ConceptId c : nf.atoms) parts.push_back(model.concept_name(c));
  for (const auto& [role, filler] : nf.alls) parts.push_back(fmt::format("∀{}.nf{}", model.role_name(role), filler));
  for (const auto& [role, individual] : nf.fills) {
    parts.push_back(fmt::format("∃{}.{{{}}}", model.role_name(role), model.individuals.at(individual).name));
  }
  if (parts.empty()) return "⊤";
  return fmt::format("{}", fmt::join(parts, " ⊓ "));
}

}  // namespace

std::string dump_model(const kb::Model& model, const SourceManager& sources) {
  std::string out = fmt::format("concepts ({}):\n", model.concepts.size());
  for (kb::ConceptId c = 0; c < model.concepts.size(); ++c) {
    const kb::Concept& concept_info = model.concepts[c];
    std::string told = model.told[c].is_top() ? std::string() : fmt::format(" {} {}", concept_info.kind == kb::ConceptKind::defined ? "≐" : "≤",
                                                                            kb::to_string(model, model.told[c]));
    std::string extra;
    if (concept_info.complement) extra += fmt::format(", negation `{}`", model.concept_name(*concept_info.complement));
    if (concept_info.sensed_by) extra += fmt::format(", sensed by `{}`", model.actions[*concept_info.sensed_by].name);
    out += fmt::format("  {}{}  ({}{}) {}\n", concept_info.name, told,
                       concept_info.kind == kb::ConceptKind::defined ? "defined" : "primitive", extra, position(sources, concept_info.loc));
  }
  out += fmt::format("roles ({}):\n", model.roles.size());
  for (const kb::Role& role : model.roles) {
    out += fmt::format("  {}  ({})\n", role.name, role.action ? fmt::format("action `{}`", model.actions[*role.action].name) : "static");
  }
  out += fmt::format("actions ({}):\n", model.actions.size());
  for (const kb::Action& action : model.actions) {
    std::string kind = action.kind == kb::ActionKind::moving
                           ? std::string("moving")
                           : fmt::format("sensing {} / {}, prior {}", model.concept_name(action.proposition),
                                         model.concept_name(action.negation), action.prior);
    std::string binding;
    if (action.binding) binding = fmt::format(" = {}({})", action.binding->behavior, fmt::join(action.binding->artifacts, ", "));
    out += fmt::format("  {}  ({}, cost {}){} {}\n", action.name, kind, action.cost, binding, position(sources, action.loc));
  }
  out += fmt::format("disjoint ({}):\n", model.disjoint_groups.size());
  for (const auto& group : model.disjoint_groups) out += fmt::format("  {}\n", names(model, group));
  out += fmt::format("rules ({}, after the short forms):\n", model.rules.size());
  for (std::size_t i = 0; i < model.rules.size(); ++i) {
    const kb::Rule& rule = model.rules[i];
    out += fmt::format("  #{} {} ↦ {}  ({}) {}\n", i, kb::to_string(model, rule.lhs), kb::to_string(model, rule.rhs),
                       origin_name(rule.origin), position(sources, rule.loc));
  }
  out += fmt::format("persist ({}):\n", model.persistences.size());
  for (const kb::Persistence& p : model.persistences) {
    std::vector<std::string> through;
    if (p.all_actions) through.push_back("every action");
    if (p.all_moving) through.push_back("moving");
    for (kb::RoleId role : p.roles) through.push_back(model.role_name(role));
    out += fmt::format("  {} through {} {}\n", model.concept_name(p.concept_id), fmt::join(through, ", "), position(sources, p.loc));
  }
  if (!model.individuals.empty()) {
    out += fmt::format("individuals ({}):\n", model.individuals.size());
    for (const auto& [individual, description] : model.individual_descriptions) {
      out += fmt::format("  {}: {}\n", model.individuals[individual].name, kb::to_string(model, description));
    }
  }
  out += fmt::format("init: {}\n", model.init ? kb::to_string(model, *model.init) : std::string("(none)"));
  out += fmt::format("goals ({}):\n", model.goals.size());
  for (const kb::Goal& goal : model.goals) {
    out += fmt::format("  {}{}{} {}\n", goal.name.empty() ? "" : goal.name + ": ", kb::to_string(model, goal.alternatives),
                       goal.from ? " from " + kb::to_string(model, *goal.from) : std::string(), position(sources, goal.loc));
  }
  return out;
}

std::string dump_tbox(reasoner::Reasoner& reasoner) {
  const kb::Model& model = reasoner.model();
  const std::size_t n = model.concepts.size();
  std::vector<std::vector<kb::ConceptId>> children(n);
  std::vector<kb::ConceptId> roots;
  for (kb::ConceptId c = 0; c < n; ++c) {
    const std::vector<kb::ConceptId> parents = reasoner.parents(c);
    if (parents.empty()) roots.push_back(c);
    for (kb::ConceptId p : parents) children[p].push_back(c);
  }
  std::string out = "hierarchy (each concept under its direct parents; ≐ marks a defined concept):\n";
  // A concept with several parents is drawn under each of them.
  auto draw = [&](auto& self, kb::ConceptId c, int depth) -> void {
    out += fmt::format("{}{}{}\n", std::string(2 * static_cast<std::size_t>(depth + 1), ' '), model.concept_name(c),
                       model.concepts[c].kind == kb::ConceptKind::defined ? " ≐" : "");
    for (kb::ConceptId child : children[c]) self(self, child, depth + 1);
  };
  for (kb::ConceptId root : roots) draw(draw, root, 0);
  out += "definitions:\n";
  for (kb::ConceptId c = 0; c < n; ++c) {
    if (model.concepts[c].kind == kb::ConceptKind::defined) {
      out += fmt::format("  {} ≐ {}\n", model.concept_name(c), kb::to_string(model, model.told[c]));
    }
  }
  out += "disjoint:\n";
  for (const auto& group : model.disjoint_groups) out += fmt::format("  {}\n", names(model, group));
  return out;
}

std::string dump_normal_forms(reasoner::Reasoner& reasoner) {
  const kb::Model& model = reasoner.model();
  std::string out = "concepts (each closed under the TBox):\n";
  for (kb::ConceptId c = 0; c < model.concepts.size(); ++c) {
    kb::Expr named;
    named.atoms = {c};
    const reasoner::NfId id = reasoner.normalize(named);
    out += fmt::format("  {} = nf{}\n", model.concept_name(c), id);
  }
  out += fmt::format("normal forms ({} interned):\n", reasoner.store().size());
  for (reasoner::NfId id = 0; id < reasoner.store().size(); ++id) {
    out += fmt::format("  nf{} = {}\n", id, normal_form_text(reasoner, reasoner.store().get(id)));
  }
  return out;
}

}  // namespace tino::driver
