#include "fond/typed_layout.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace tino::fond {
namespace {

// Union-find over the argument positions of predicates and the parameters
// of actions.
class Classes {
 public:
  std::size_t add() {
    parent_.push_back(parent_.size());
    return parent_.size() - 1;
  }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the earlier one names the class
  }

 private:
  std::vector<std::size_t> parent_;
};

std::string without_slots(const std::string& schema) {
  std::string out;
  for (std::size_t i = 0; i < schema.size(); ++i) {
    if (schema[i] != '$') {
      out += schema[i];
    } else if (i + 1 < schema.size()) {
      out += '_';  // an argument inside the name
    }
  }
  return out;
}

}  // namespace

std::string_view Scope::variable_of(std::string_view value) const {
  if (!parameters) return {};
  for (const auto& [variable, bound] : parameters->bindings) {
    if (bound == value) return variable;
  }
  return {};
}

std::string schema_name(std::string_view schema) {
  std::string out(schema);
  std::replace(out.begin(), out.end(), '$', '_');
  return out;
}

std::string lifted_name(const FamilyInstances* families, const std::string& name, const Scope& scope) {
  const NameInstance* instance = families && scope.parameters ? families->instance(name) : nullptr;
  if (!instance) return name;
  for (const std::string& value : instance->arguments) {
    if (scope.variable_of(value).empty()) return name;
  }
  return schema_name(instance->schema);
}

std::string comment_name(const FamilyInstances* families, std::string name, const Scope& scope) {
  std::string suffix;
  while (!name.empty() && (name.back() == '+' || name.back() == '-')) suffix.insert(suffix.begin(), name.back()), name.pop_back();
  const NameInstance* instance = families && scope.parameters ? families->instance(name) : nullptr;
  if (!instance) return name + suffix;
  std::string out;
  std::size_t argument = 0;
  for (char ch : instance->schema) {
    if (ch != '$') {
      out += ch;
      continue;
    }
    const std::string& value = instance->arguments[argument++];
    const std::string_view variable = scope.variable_of(value);
    out += variable.empty() ? value : "?" + std::string(variable);
  }
  return out + suffix;
}

std::vector<ConceptId> concepts_of(const GroundAction& ground) {
  std::set<ConceptId> out(ground.requires_unknown.begin(), ground.requires_unknown.end());
  auto add_dnf = [&](const Dnf& dnf) {
    for (const Term& term : dnf) out.insert(term.begin(), term.end());
  };
  for (const Guard& guard : ground.enabled_when) {
    out.insert(guard.known.begin(), guard.known.end());
    out.insert(guard.not_known.begin(), guard.not_known.end());
  }
  for (const Outcome& outcome : ground.outcomes) {
    out.insert(outcome.deletes.begin(), outcome.deletes.end());
    for (const auto& [c, dnf] : outcome.adds) out.insert(c), add_dnf(dnf);
    add_dnf(outcome.clash);
    for (const auto& [c, dnf] : outcome.records) out.insert(c), add_dnf(dnf);
  }
  out.insert(ground.recorded.begin(), ground.recorded.end());
  return {out.begin(), out.end()};
}

TypedLayout make_typed_layout(const kb::Model& model, const FondModel& fond, const FamilyInstances& families) {
  TypedLayout layout;
  Classes classes;
  std::vector<std::string> class_name;  // by class element
  auto element = [&](std::string name) {
    class_name.push_back(std::move(name));
    return classes.add();
  };

  // Predicates: one per template among the fluents and recorded literals.
  std::vector<std::vector<std::size_t>> slot_element;  // by predicate, by position
  std::map<std::string, std::size_t> predicate_of_schema;
  layout.atom_of.resize(model.concepts.size());
  std::vector<ConceptId> mentioned(fond.fluents.begin(), fond.fluents.end());
  mentioned.insert(mentioned.end(), fond.facts.literals.begin(), fond.facts.literals.end());
  std::sort(mentioned.begin(), mentioned.end());
  mentioned.erase(std::unique(mentioned.begin(), mentioned.end()), mentioned.end());
  for (ConceptId c : mentioned) {
    const NameInstance* instance = families.instance(model.concept_name(c));
    if (!instance) continue;
    auto [it, inserted] = predicate_of_schema.try_emplace(instance->schema, layout.predicates.size());
    if (inserted) {
      layout.predicates.push_back({instance->schema, {}});
      std::vector<std::size_t> slots;
      for (std::size_t j = 0; j < instance->arguments.size(); ++j) {
        const std::string name = without_slots(instance->schema);
        slots.push_back(element(instance->arguments.size() == 1 ? name : name + "-" + std::to_string(j + 1)));
      }
      slot_element.push_back(std::move(slots));
    }
    layout.atom_of[c] = TypedLayout::Atom{it->second, instance->arguments};
  }

  // Parameters: an action's expansion row, when its values tell its
  // variables apart; a parameter is unified with each position it fills.
  layout.parameters_of.resize(fond.actions.size());
  std::map<std::pair<std::string, std::string>, std::size_t> parameter_element;  // (schema, variable)
  std::vector<std::vector<std::size_t>> action_elements(fond.actions.size());
  for (std::size_t a = 0; a < fond.actions.size(); ++a) {
    const kb::Action& action = model.actions[fond.actions[a].action];
    const NameInstance* instance = families.instance(action.name);
    const FamilyBindings& bindings = families.bindings(action.loc);
    if (!instance || bindings.empty()) continue;
    std::set<std::string> values;
    for (const auto& [variable, value] : bindings) values.insert(value);
    if (values.size() != bindings.size()) continue;
    TypedLayout::Parameters parameters{instance->schema, bindings, {}};
    for (const auto& [variable, value] : bindings) {
      auto [it, inserted] = parameter_element.try_emplace({instance->schema, variable}, 0);
      if (inserted) it->second = element(without_slots(instance->schema) + "-" + variable);
      action_elements[a].push_back(it->second);
    }
    for (ConceptId c : concepts_of(fond.actions[a])) {
      const auto& atom = layout.atom_of[c];
      if (!atom) continue;
      for (std::size_t j = 0; j < atom->values.size(); ++j) {
        for (std::size_t b = 0; b < bindings.size(); ++b) {
          if (bindings[b].second == atom->values[j]) classes.unite(action_elements[a][b], slot_element[atom->predicate][j]);
        }
      }
    }
    layout.parameters_of[a] = std::move(parameters);
  }

  // One type per class, its objects the values of its positions.
  std::map<std::size_t, std::size_t> type_of_class;
  std::vector<std::set<std::string>> seen;
  auto type_of = [&](std::size_t e) {
    const std::size_t root = classes.find(e);
    auto [it, inserted] = type_of_class.try_emplace(root, layout.types.size());
    if (inserted) {
      layout.types.push_back({class_name[root], {}});
      seen.emplace_back();
    }
    return it->second;
  };
  auto add_value = [&](std::size_t type, const std::string& value) {
    if (seen[type].insert(value).second) layout.types[type].values.push_back(value);
  };
  for (std::size_t p = 0; p < layout.predicates.size(); ++p) {
    for (std::size_t e : slot_element[p]) layout.predicates[p].types.push_back(type_of(e));
  }
  for (ConceptId c : mentioned) {
    if (const auto& atom = layout.atom_of[c]) {
      for (std::size_t j = 0; j < atom->values.size(); ++j) add_value(layout.predicates[atom->predicate].types[j], atom->values[j]);
    }
  }
  for (std::size_t a = 0; a < fond.actions.size(); ++a) {
    auto& parameters = layout.parameters_of[a];
    if (!parameters) continue;
    for (std::size_t b = 0; b < parameters->bindings.size(); ++b) {
      parameters->types.push_back(type_of(action_elements[a][b]));
      add_value(parameters->types.back(), parameters->bindings[b].second);
    }
  }
  return layout;
}

namespace {

// A concept as a member's text would spell it, independent of PDDL names:
// `p3 ?D 7` (predicate 3, the row's variable D, the constant 7) or `c12`.
std::string lifted_key(ConceptId c, const TypedLayout& layout, const Scope& scope) {
  if (!layout.atom_of[c]) return "c" + std::to_string(c);
  const TypedLayout::Atom& atom = *layout.atom_of[c];
  std::string out = "p" + std::to_string(atom.predicate);
  for (const std::string& value : atom.values) {
    const std::string_view variable = scope.variable_of(value);
    out += variable.empty() ? " " + value : " ?" + std::string(variable);
  }
  return out;
}

}  // namespace

std::size_t widen_family_deletes(FondModel& fond, const TypedLayout& layout, const kb::Model& model,
                                 const reasoner::Reasoner& reasoner) {
  // Moving actions by family: the action name's template and the row's variables.
  std::map<std::string, std::vector<std::size_t>> families;
  for (std::size_t a = 0; a < fond.actions.size(); ++a) {
    const auto& row = layout.parameters_of[a];
    if (!row || model.actions[fond.actions[a].action].kind == kb::ActionKind::sensing) continue;
    std::string key = row->schema;
    for (const auto& [variable, value] : row->bindings) key += " " + variable;
    families[key].push_back(a);
  }
  std::size_t changed = 0;
  for (const auto& [key, members] : families) {
    if (members.size() < 2) continue;
    std::set<std::string> deleted;
    std::vector<std::map<std::string, ConceptId>> fluent_of(members.size());
    for (std::size_t m = 0; m < members.size(); ++m) {
      const Scope scope{&*layout.parameters_of[members[m]]};
      for (ConceptId c : fond.actions[members[m]].outcomes[0].deletes) deleted.insert(lifted_key(c, layout, scope));
      for (ConceptId c : fond.fluents) fluent_of[m].emplace(lifted_key(c, layout, scope), c);
    }
    std::vector<std::vector<ConceptId>> widened(members.size());
    bool sound = true;
    for (std::size_t m = 0; m < members.size() && sound; ++m) {
      const RoleId role = fond.actions[members[m]].outcomes[0].role;
      for (const std::string& atom : deleted) {
        auto found = fluent_of[m].find(atom);
        sound = found != fluent_of[m].end() && !reasoner.persists(found->second, role);
        if (!sound) break;
        widened[m].push_back(found->second);
      }
    }
    if (!sound) continue;
    for (std::size_t m = 0; m < members.size(); ++m) {
      std::sort(widened[m].begin(), widened[m].end());
      std::vector<ConceptId>& deletes = fond.actions[members[m]].outcomes[0].deletes;
      if (deletes != widened[m]) deletes = std::move(widened[m]), ++changed;
    }
  }
  return changed;
}

}  // namespace tino::fond
