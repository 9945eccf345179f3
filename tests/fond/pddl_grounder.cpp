#include "pddl_grounder.hpp"

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "pddl_interpreter.hpp"

namespace tino::test::pddl {
namespace {

bool is(const SExpr& e, const std::string& head) { return e.is_list() && !e.items.empty() && e.items[0].atom == head; }

std::string print(const SExpr& e) {
  if (!e.is_list()) return e.atom;
  std::string out = "(";
  for (std::size_t i = 0; i < e.items.size(); ++i) out += (i ? " " : "") + print(e.items[i]);
  return out + ")";
}

SExpr word(std::string text) { return SExpr{std::move(text), {}}; }

class Grounder {
 public:
  Grounder(const SExpr& domain, const SExpr& problem) : domain_(domain), problem_(problem) {
    for (const SExpr& section : domain.items) {
      if (is(section, ":constants")) read_typed_list(section, 1, [&](const std::string& object, const std::string& type) { type_of_[object] = type; });
      if (is(section, ":predicates")) {
        for (std::size_t i = 1; i < section.items.size(); ++i) predicates_.insert(section.items[i].items.at(0).atom);
      }
      if (is(section, ":action")) {
        for (std::size_t i = 2; i + 1 < section.items.size(); i += 2) {
          if (section.items[i].atom == ":effect") collect_changed(section.items[i + 1]);
        }
      }
    }
    for (const SExpr& section : problem.items) {
      if (!is(section, ":init")) continue;
      for (std::size_t i = 1; i < section.items.size(); ++i) {
        const SExpr& fact = section.items[i];
        if (fact.is_list() && !fact.items.empty() && is_static(fact.items[0].atom)) static_facts_.insert(print(fact));
      }
    }
  }

  GroundedText run() {
    GroundedText out;
    std::string actions;
    for (const SExpr& section : domain_.items) {
      if (!is(section, ":action")) continue;
      const SExpr& parameters = section.items.at(3);
      if (section.items.at(2).atom != ":parameters") throw std::runtime_error("an action without :parameters first");
      if (parameters.items.empty()) {
        actions += "  " + print(flatten(section)) + "\n";
        continue;
      }
      ++out.schemas;
      std::vector<std::string> variables;
      read_typed_list(parameters, 0, [&](const std::string& variable, const std::string&) { variables.push_back(variable); });
      for (const std::map<std::string, std::string>& binding : bindings(section, variables)) {
        SExpr ground = substitute(section, binding);
        std::string suffix;
        for (const std::string& v : variables) suffix += "." + binding.at(v);
        ground.items[1].atom += suffix;
        ground.items[3].items.clear();
        if (auto kept = drop_static(ground)) {
          actions += "  " + print(flatten(*kept)) + "\n";
          ++out.instances;
        }
      }
    }
    std::string init, goal;
    for (const SExpr& section : problem_.items) {
      if (is(section, ":init")) {
        for (std::size_t i = 1; i < section.items.size(); ++i) {
          const SExpr& fact = section.items[i];
          if (is(fact, "=") || (fact.is_list() && is_static(fact.items[0].atom))) {
            if (is(fact, "=")) init += " " + print(fact);
            continue;
          }
          init += " " + print(flatten(fact));
        }
      }
      if (is(section, ":goal")) goal = print(flatten(section.items.at(1)));
    }
    // Declared last: atoms first seen in the problem count too.
    std::string predicates;
    for (const std::string& atom : atoms_) predicates += " (" + atom + ")";
    out.domain = "(define (domain grounded) (:requirements :strips :non-deterministic :negative-preconditions "
                 ":conditional-effects :action-costs) (:predicates" + predicates + ") (:functions (total-cost) - number)\n" +
                 actions + ")\n";
    out.problem = "(define (problem grounded) (:domain grounded) (:init" + init + ") (:goal " + goal + ") (:metric minimize (total-cost)))\n";
    return out;
  }

 private:
  template <typename F>
  static void read_typed_list(const SExpr& list, std::size_t from, F&& each) {
    std::vector<std::string> pending;
    for (std::size_t i = from; i < list.items.size(); ++i) {
      if (list.items[i].atom == "-") {
        for (const std::string& name : pending) each(name, list.items.at(i + 1).atom);
        pending.clear();
        ++i;
      } else {
        pending.push_back(list.items[i].atom);
      }
    }
    if (!pending.empty()) throw std::runtime_error("an untyped name in a typed list");
  }

  void collect_changed(const SExpr& e) {
    if (!e.is_list() || e.items.empty()) return;
    const std::string& head = e.items[0].atom;
    if (head == "and" || head == "oneof") {
      for (std::size_t i = 1; i < e.items.size(); ++i) collect_changed(e.items[i]);
    } else if (head == "when") {
      collect_changed(e.items.at(2));
    } else if (head == "not") {
      collect_changed(e.items.at(1));
    } else if (head != "increase") {
      changed_.insert(head);
    }
  }

  bool is_static(const std::string& predicate) const { return predicates_.count(predicate) && !changed_.count(predicate); }

  // One binding per fact of the static atom over all the parameters (tinoc
  // writes one per schema).
  std::vector<std::map<std::string, std::string>> bindings(const SExpr& action, const std::vector<std::string>& variables) const {
    const SExpr& pre = action.items.at(5);
    const std::vector<SExpr> parts = is(pre, "and") ? std::vector<SExpr>(pre.items.begin() + 1, pre.items.end()) : std::vector<SExpr>{pre};
    for (const SExpr& part : parts) {
      if (!part.is_list() || !is_static(part.items[0].atom)) continue;
      std::set<std::string> covered;
      for (std::size_t i = 1; i < part.items.size(); ++i) covered.insert(part.items[i].atom);
      if (covered.size() != variables.size()) continue;
      std::vector<std::map<std::string, std::string>> out;
      for (const std::string& fact : static_facts_) {
        std::vector<SExpr> read_back = read(fact);
        const SExpr& f = read_back.at(0);
        if (f.items[0].atom != part.items[0].atom || f.items.size() != part.items.size()) continue;
        std::map<std::string, std::string> binding;
        for (std::size_t i = 1; i < part.items.size(); ++i) binding[part.items[i].atom] = f.items[i].atom;
        out.push_back(std::move(binding));
      }
      return out;
    }
    throw std::runtime_error("a schema without a static atom over its parameters: " + action.items[1].atom);
  }

  static SExpr substitute(const SExpr& e, const std::map<std::string, std::string>& binding) {
    if (!e.is_list()) {
      auto it = binding.find(e.atom);
      return it == binding.end() ? e : word(it->second);
    }
    SExpr out;
    for (const SExpr& item : e.items) out.items.push_back(substitute(item, binding));
    return out;
  }

  // Static atoms of the precondition checked against the init and left out;
  // none when one is false (no such instance).
  std::optional<SExpr> drop_static(SExpr action) const {
    SExpr& pre = action.items.at(5);
    std::vector<SExpr> parts = is(pre, "and") ? std::vector<SExpr>(pre.items.begin() + 1, pre.items.end()) : std::vector<SExpr>{pre};
    SExpr kept;
    kept.items.push_back(word("and"));
    for (const SExpr& part : parts) {
      if (part.is_list() && !part.items.empty() && is_static(part.items[0].atom)) {
        if (!static_facts_.count(print(part))) return std::nullopt;
        continue;
      }
      kept.items.push_back(part);
    }
    pre = kept.items.size() == 2 ? kept.items[1] : kept;
    return action;
  }

  // An atom with objects as the 0-ary atom it stands for.
  SExpr flatten(const SExpr& e) {
    if (!e.is_list() || e.items.empty()) return e;
    const std::string& head = e.items[0].atom;
    if (predicates_.count(head)) {
      std::string name = head;
      std::size_t slot = 0;
      for (std::size_t i = 1; i < e.items.size(); ++i) {
        const std::string& object = e.items[i].atom;
        auto type = type_of_.find(object);
        if (type == type_of_.end()) throw std::runtime_error("an unknown object " + object);
        const std::string value = object.substr(type->second.size() + 1);
        slot = name.find('_', slot);
        if (slot == std::string::npos) throw std::runtime_error("more arguments than slots in " + head);
        name.replace(slot, 1, value);
        slot += value.size();
      }
      atoms_.insert(name);
      return SExpr{"", {word(name)}};
    }
    if (head == "increase" || head == "=") return e;
    SExpr out;
    for (const SExpr& item : e.items) out.items.push_back(item.is_list() ? flatten(item) : item);
    return out;
  }

  const SExpr& domain_;
  const SExpr& problem_;
  std::map<std::string, std::string> type_of_;  // object -> type
  std::set<std::string> predicates_, changed_, static_facts_, atoms_;
};

}  // namespace

GroundedText ground_typed(const std::string& domain, const std::string& problem) {
  std::vector<SExpr> d = read(domain), p = read(problem);
  if (d.size() != 1 || p.size() != 1) throw std::runtime_error("not one (define ...) each");
  return Grounder(d[0], p[0]).run();
}

}  // namespace tino::test::pddl
