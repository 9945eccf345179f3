#include "kb/model.hpp"

#include <fmt/format.h>

namespace tino::kb {

std::optional<ConceptId> Model::find_concept(std::string_view name) const {
  auto it = concept_by_name.find(name);
  if (it == concept_by_name.end()) return std::nullopt;
  return it->second;
}

std::optional<RoleId> Model::find_role(std::string_view name) const {
  auto it = role_by_name.find(name);
  if (it == role_by_name.end()) return std::nullopt;
  return it->second;
}

std::string to_string(const Model& model, const Expr& expr) {
  std::vector<std::string> parts;
  for (ConceptId c : expr.atoms) parts.push_back(model.concept_name(c));
  for (ConceptId c : expr.not_known) parts.push_back(fmt::format("notₖ {}", model.concept_name(c)));
  for (const All& all : expr.alls) {
    std::string filler = to_string(model, all.filler);
    bool simple = all.filler.atoms.size() + all.filler.alls.size() + all.filler.fills.size() <= 1;
    parts.push_back(simple ? fmt::format("∀{}.{}", model.role_name(all.role), filler)
                           : fmt::format("∀{}.({})", model.role_name(all.role), filler));
  }
  for (const auto& [role, individual] : expr.fills) {
    parts.push_back(fmt::format("∃{}.{{{}}}", model.role_name(role), model.individuals.at(individual).name));
  }
  for (RoleId r : expr.kappas) parts.push_back(fmt::format("∃ₖ {}", model.role_name(r)));
  if (parts.empty()) return "⊤";
  return fmt::format("{}", fmt::join(parts, " ⊓ "));
}

std::string to_string(const Model& model, const std::vector<Expr>& alternatives) {
  std::vector<std::string> parts;
  for (const Expr& alternative : alternatives) {
    std::string text = to_string(model, alternative);
    bool conjunction = text.find(" ⊓ ") != std::string::npos;
    parts.push_back(alternatives.size() > 1 && conjunction ? "(" + text + ")" : text);
  }
  return fmt::format("{}", fmt::join(parts, " ⊔ "));
}

}  // namespace tino::kb
