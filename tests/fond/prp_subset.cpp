#include "prp_subset.hpp"

#include <set>
#include <string_view>

#include "pddl_interpreter.hpp"

namespace tino::test::pddl {
namespace {

bool is(const SExpr& e, std::string_view head) { return e.is_list() && !e.items.empty() && e.items[0].atom == head; }

bool atom_formula(const SExpr& e) {
  if (!e.is_list() || e.items.empty() || e.items[0].is_list()) return false;
  for (const SExpr& item : e.items) {
    if (item.is_list()) return false;
  }
  const std::string& head = e.items[0].atom;
  return head != "and" && head != "or" && head != "not" && head != "imply" && head != "exists" && head != "forall" &&
         head != "when" && head != "oneof" && head != "increase";
}

bool literal(const SExpr& e) { return atom_formula(e) || (is(e, "not") && e.items.size() == 2 && atom_formula(e.items[1])); }

class Checker {
 public:
  std::vector<std::string> problems;

  // normalize.py: build_DNF and split_disjunctions clone an action per
  // disjunct under one name; quantifiers become axioms or copies: only a
  // conjunction of literals passes untouched.
  void conjunction_of_literals(const SExpr& e, const std::string& where) {
    if (literal(e)) return;
    if (is(e, "and")) {
      for (std::size_t i = 1; i < e.items.size(); ++i) conjunction_of_literals(e.items[i], where);
      return;
    }
    problems.push_back(where + ": not a conjunction of literals (" + describe(e) + ")");
  }

  // effects.py (parse_effect): oneof splits the effect into _DETDUP_<i>
  // outcomes; a oneof nested in a outcome or under a when is not this subset.
  void effect(const SExpr& e, const std::string& where, bool in_outcome) {
    if (literal(e)) return;
    if (is(e, "and")) {
      for (std::size_t i = 1; i < e.items.size(); ++i) effect(e.items[i], where, in_outcome);
    } else if (is(e, "oneof")) {
      if (in_outcome) problems.push_back(where + ": oneof inside an outcome");
      for (std::size_t i = 1; i < e.items.size(); ++i) effect(e.items[i], where, true);
    } else if (is(e, "when")) {
      if (e.items.size() != 3) {
        problems.push_back(where + ": malformed when");
        return;
      }
      conjunction_of_literals(e.items[1], where + " (when condition)");
      if (!literal(e.items[2]) && !is(e.items[2], "and")) problems.push_back(where + ": when with a complex effect");
      if (is(e.items[2], "and")) {
        for (std::size_t i = 1; i < e.items[2].items.size(); ++i) {
          if (!literal(e.items[2].items[i])) problems.push_back(where + ": when with a complex effect");
        }
      }
    } else if (is(e, "increase")) {
      // FD's NumericConstant: "Fractional numbers are not supported".
      bool integral = e.items.size() == 3 && is(e.items[1], "total-cost") && !e.items[2].is_list() &&
                      !e.items[2].atom.empty() && e.items[2].atom.find_first_not_of("0123456789") == std::string::npos;
      if (!integral) problems.push_back(where + ": an increase that is not (increase (total-cost) <integer>)");
    } else {
      problems.push_back(where + ": effect " + describe(e));
    }
  }

  void parameters(const SExpr& list, const std::string& name, const std::set<std::string>& types) {
    for (std::size_t i = 0; i < list.items.size(); i += 3) {
      const bool typed = i + 2 < list.items.size() && list.items[i].atom.starts_with("?") && list.items[i + 1].atom == "-";
      if (!typed) {
        problems.push_back(name + ": a parameter without its type");
        return;
      }
      if (!types.count(list.items[i + 2].atom)) problems.push_back(name + ": undeclared type " + list.items[i + 2].atom);
    }
  }

  static std::string describe(const SExpr& e) {
    if (!e.is_list()) return e.atom;
    std::string out = "(";
    for (std::size_t i = 0; i < e.items.size(); ++i) {
      if (i > 0) out += ' ';
      out += describe(e.items[i]);
    }
    return out + ")";
  }
};

}  // namespace

std::vector<std::string> prp_subset_violations(const std::string& domain_text, const std::string& problem_text) {
  Checker check;
  std::vector<SExpr> domain = read(domain_text);
  std::vector<SExpr> problem = read(problem_text);
  if (domain.size() != 1 || problem.size() != 1) return {"not one (define ...) each"};

  static const std::set<std::string> accepted_requirements = {
      ":strips", ":typing", ":equality", ":non-deterministic", ":negative-preconditions", ":conditional-effects", ":action-costs"};
  std::set<std::string> names, types{"object"};
  for (const SExpr& section : domain[0].items) {
    if (!is(section, ":types")) continue;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      if (section.items[i].atom != "-") types.insert(section.items[i].atom);
    }
  }
  for (const SExpr& section : domain[0].items) {
    if (!section.is_list() || section.items.empty()) continue;
    const std::string& head = section.items[0].atom;
    if (head == ":requirements") {
      for (std::size_t i = 1; i < section.items.size(); ++i) {
        if (!accepted_requirements.count(section.items[i].atom)) check.problems.push_back("requirement " + section.items[i].atom);
      }
    } else if (head == ":derived" || head == ":axiom") {
      // Axioms: PRP's search refuses them ("Axioms are not permitted").
      check.problems.push_back("a derived predicate (" + head + ")");
    } else if (head == ":action") {
      const std::string name = section.items.size() > 1 ? section.items[1].atom : std::string();
      // translate.py: "Operator names (with parameters) must be unique",
      // after oneof outcomes are named <name>_DETDUP_<i> (actions.py).
      if (!names.insert(name).second) check.problems.push_back("two actions named " + name);
      if (name.find("_detdup_") != std::string::npos) check.problems.push_back(name + ": PRP's outcome suffix in a name");
      for (std::size_t i = 2; i + 1 < section.items.size(); i += 2) {
        const std::string& key = section.items[i].atom;
        if (key == ":precondition") check.conjunction_of_literals(section.items[i + 1], name + " precondition");
        if (key == ":effect") check.effect(section.items[i + 1], name + " effect", false);
        // translate.py instantiates typed schemas itself: parameters must be
        // typed (`?x - t`), each type declared.
        if (key == ":parameters") check.parameters(section.items[i + 1], name, types);
      }
    } else if (head != "domain" && head != ":predicates" && head != ":functions" && head != ":types" && head != ":constants") {
      check.problems.push_back("domain section " + head);
    }
  }
  for (const SExpr& section : problem[0].items) {
    if (!is(section, ":goal")) continue;
    // normalize.py substitute_complicated_goal: anything but a conjunction of
    // literals becomes an axiom; translate.py: "Negative goal not supported".
    const SExpr& goal = section.items.at(1);
    std::vector<const SExpr*> parts;
    if (is(goal, "and")) {
      for (std::size_t i = 1; i < goal.items.size(); ++i) parts.push_back(&goal.items[i]);
    } else {
      parts.push_back(&goal);
    }
    for (const SExpr* part : parts) {
      if (!atom_formula(*part)) check.problems.push_back("goal part " + Checker::describe(*part) + " is not an atom");
    }
  }
  return check.problems;
}

}  // namespace tino::test::pddl
