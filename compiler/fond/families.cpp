#include "fond/families.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

#include "frontend/ast_walk.hpp"

namespace tino::fond {
namespace {

bool is_name_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }

// "D = 8, R = 12" (Expansion::bindings, as expand_families.cpp describes a
// row) back into its pairs. Values are identifiers: no ',' and no '='.
FamilyBindings parse_bindings(std::string_view text) {
  FamilyBindings out;
  while (!text.empty()) {
    const std::size_t comma = text.find(", ");
    const std::string_view part = text.substr(0, comma);
    const std::size_t equals = part.find(" = ");
    if (equals == std::string_view::npos) return {};
    out.emplace_back(std::string(part.substr(0, equals)), std::string(part.substr(equals + 3)));
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 2);
  }
  return out;
}

// The template's `$X` / `${X}` references, the way expand_families.cpp reads
// them (the innermost binding of X wins); none when a variable is unbound.
std::optional<NameInstance> instance_of(std::string_view pattern, const FamilyBindings& bindings) {
  NameInstance out;
  for (std::size_t i = 0; i < pattern.size();) {
    if (pattern[i] != '$') {
      out.schema += pattern[i++];
      continue;
    }
    std::size_t start = i + 1;
    const bool braced = start < pattern.size() && pattern[start] == '{';
    if (braced) ++start;
    std::size_t stop = start;
    while (stop < pattern.size() && is_name_char(pattern[stop])) ++stop;
    const std::string_view variable = pattern.substr(start, stop - start);
    i = braced ? stop + 1 : stop;
    auto found = std::find_if(bindings.rbegin(), bindings.rend(), [&](const auto& b) { return b.first == variable; });
    if (found == bindings.rend()) return std::nullopt;
    out.schema += '$';
    out.arguments.push_back(found->second);
  }
  return out;
}

std::string expand(const NameInstance& instance) {
  std::string out;
  std::size_t argument = 0;
  for (char ch : instance.schema) out += ch == '$' ? instance.arguments[argument++] : std::string(1, ch);
  return out;
}

}  // namespace

FamilyInstances::FamilyInstances(const ast::KnowledgeBase& kb, const SourceManager& sources) {
  struct Visitor {
    FamilyInstances& self;
    const SourceManager& sources;
    void node(ast::Node&) {}
    void name(ast::Identifier& identifier) { self.record(identifier, sources); }
    void value(ast::Identifier&) {}
  };
  // The walker visits mutable nodes; it reads a copy (only --emit fond-pddl
  // pays for it).
  ast::KnowledgeBase copy = kb;
  Visitor visitor{*this, sources};
  for (ast::Statement& statement : copy.statements) ast::walk(statement, visitor);
}

void FamilyInstances::record(const ast::Identifier& identifier, const SourceManager& sources) {
  const SourceLoc& loc = identifier.loc;
  if (loc.expansion == 0 || loc.file >= sources.size()) return;
  const std::string_view text = sources.file(loc.file).text();
  if (loc.end > text.size() || loc.begin >= loc.end) return;
  const std::string_view pattern = text.substr(loc.begin, loc.end - loc.begin);
  if (pattern.find('$') == std::string_view::npos) return;
  auto [entry, parsed] = bindings_.try_emplace(loc.expansion);
  if (parsed) entry->second = parse_bindings(sources.expansion(loc.expansion).bindings);
  std::optional<NameInstance> instance = instance_of(pattern, entry->second);
  // A location that is not the template of this very name (a polarity sign
  // inside the span, say) teaches nothing.
  if (!instance || expand(*instance) != identifier.text) return;
  if (ambiguous_.count(identifier.text) > 0) return;
  auto [known, inserted] = instances_.try_emplace(std::string(identifier.text), *instance);
  if (!inserted && !(known->second == *instance)) {
    instances_.erase(known);
    ambiguous_.emplace(identifier.text);
  }
}

const NameInstance* FamilyInstances::instance(std::string_view name) const {
  auto found = instances_.find(name);
  return found == instances_.end() ? nullptr : &found->second;
}

const FamilyBindings& FamilyInstances::bindings(const SourceLoc& loc) const {
  auto found = bindings_.find(loc.expansion);
  return found == bindings_.end() ? none_ : found->second;
}

}  // namespace tino::fond
