#include "frontend/ast_printer.hpp"

#include <fmt/format.h>

namespace tino::ast {
namespace {

std::string join(const std::vector<Identifier>& names) {
  std::string out;
  for (const Identifier& name : names) {
    if (!out.empty()) out += ", ";
    out += name.text;
  }
  return out;
}

// The shortest decimal that reads back as the same double; never the
// exponent form, which the language does not accept.
std::string number(double value) {
  std::string shortest = fmt::format("{}", value);
  if (shortest.find_first_of("eE") == std::string::npos) return shortest;
  std::string fixed = fmt::format("{:.17f}", value);
  while (fixed.size() > 1 && fixed.back() == '0') fixed.pop_back();
  if (fixed.back() == '.') fixed.pop_back();
  return fixed;
}

struct Printer {
  using result_type = std::string;
  int indent = 0;

  std::string operator()(const Top&) const { return "top"; }
  std::string operator()(const ConceptName& c) const { return std::string(c.name.text); }
  std::string operator()(const Fills& f) const {
    return fmt::format("exists {}.{{{}}}", to_source(f.role), f.individual.text);
  }
  std::string operator()(const NotKnown& n) const { return fmt::format("not_K {}", n.proposition.text); }
  std::string operator()(const Kappa& k) const { return "exists_K " + to_source(k.action); }
  std::string operator()(const x3::forward_ast<All>& a) const {
    const All& all = a.get();
    std::string filler = to_source(all.filler);
    if (all.filler.terms.size() != 1) filler = "(" + filler + ")";
    return fmt::format("all {}.{}", to_source(all.role), filler);
  }
  std::string operator()(const x3::forward_ast<Conjunction>& c) const { return "(" + to_source(c.get()) + ")"; }

  std::string operator()(const ConceptDecl& s) const { return "concept " + join(s.names) + ";"; }
  std::string operator()(const Specialization& s) const {
    return fmt::format("{} <= {};", s.name.text, to_source(s.parent));
  }
  std::string operator()(const Definition& s) const {
    return fmt::format("{} == {};", s.name.text, to_source(s.definition));
  }
  std::string operator()(const Disjoint& s) const { return "disjoint " + join(s.names) + ";"; }
  std::string operator()(const RoleDecl& s) const { return "role " + join(s.names) + ";"; }
  std::string operator()(const IndividualDecl& s) const {
    return fmt::format("individual {}{};", s.name.text, s.description ? " : " + to_source(*s.description) : "");
  }
  static std::string binding(const std::optional<Binding>& b) {
    if (!b) return "";
    const std::string timeout = b->timeout ? fmt::format(" timeout {} {}", number(b->timeout->amount), b->timeout->unit.text) : "";
    if (b->arguments.empty()) return fmt::format(" = {}{}", b->behavior.text, timeout);
    return fmt::format(" = {}({}){}", b->behavior.text, join(b->arguments), timeout);
  }
  static std::string cost(const std::optional<double>& c) { return c ? " cost " + number(*c) : ""; }
  std::string operator()(const MovingAction& s) const {
    return fmt::format("moving {}{}{};", s.name.text, binding(s.binding), cost(s.cost));
  }
  std::string operator()(const SensingAction& s) const {
    return fmt::format("sensing {} senses {} / {}{}{}{};", s.name.text, s.proposition.text, s.negation.text,
                       binding(s.binding), cost(s.cost), s.prior ? " prior " + number(*s.prior) : "");
  }
  std::string operator()(const Rule& s) const { return fmt::format("{} -> {};", to_source(s.lhs), to_source(s.rhs)); }
  std::string operator()(const SenseRule& s) const {
    return fmt::format("sense {} when {};", s.action.text, to_source(s.condition));
  }
  std::string operator()(const Persist& s) const {
    std::string scope;
    switch (s.scope) {
      case PersistScope::all_moving: scope = "moving"; break;
      case PersistScope::all_actions: scope = "all"; break;
      case PersistScope::listed:
        for (const RoleRef& r : s.actions) scope += (scope.empty() ? "" : ", ") + to_source(r);
        break;
    }
    return fmt::format("persist {} through {};", join(s.concepts), scope);
  }
  std::string operator()(const Disjunction& s) const {
    std::string alternatives;
    for (const ConceptName& c : s.alternatives) {
      if (!alternatives.empty()) alternatives += " or ";
      alternatives += c.name.text;
    }
    return fmt::format("{} <= {};", to_source(s.condition), alternatives);
  }
  std::string operator()(const Init& s) const { return "init " + to_source(s.description) + ";"; }
  std::string operator()(const Goal& s) const {
    std::vector<std::string> alternatives;
    for (const Conjunction& c : s.alternatives) alternatives.push_back(to_source(c));
    return "goal " + (s.name ? fmt::format("{}: ", s.name->text) : "") + fmt::format("{}", fmt::join(alternatives, " or ")) +
           (s.from ? " from " + to_source(*s.from) : "") + ";";
  }
  std::string operator()(const Include& s) const { return fmt::format("include \"{}\";", s.path); }
  std::string operator()(const x3::forward_ast<Family>& f) const {
    const Family& family = f.get();
    std::string rows;
    for (const auto& row : family.rows) {
      if (!rows.empty()) rows += ", ";
      rows += family.variables.size() == 1 && row.size() == 1 ? std::string(row.front().text) : "(" + join(row) + ")";
    }
    std::string out = fmt::format("for {} in {} {{\n", join(family.variables), rows);
    Printer inner{indent + 1};
    for (const Statement& s : family.body) out += std::string(2 * (indent + 1), ' ') + s.apply_visitor(inner) + "\n";
    return out + std::string(2 * indent, ' ') + "}";
  }
};

}  // namespace

std::string to_source(const RoleRef& role) {
  switch (role.polarity) {
    case Polarity::positive: return fmt::format("{}+", role.name.text);
    case Polarity::negative: return fmt::format("{}-", role.name.text);
    case Polarity::none: break;
  }
  return std::string(role.name.text);
}

std::string to_source(const Conjunction& conjunction) {
  std::string out;
  for (const Term& term : conjunction.terms) {
    if (!out.empty()) out += " and ";
    out += term.apply_visitor(Printer{});
  }
  return out;
}

std::string to_source(const Statement& statement) { return statement.apply_visitor(Printer{}); }

std::string to_source(const KnowledgeBase& kb) {
  std::string out;
  for (const Statement& s : kb.statements) out += to_source(s) + "\n";
  return out;
}

}  // namespace tino::ast
