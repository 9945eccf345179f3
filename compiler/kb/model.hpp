#pragma once
// The KB model: what elaboration (elaborate.hpp) makes of the AST once every
// name is resolved. Concepts, roles, actions and individuals are numbered in
// declaration order; expressions refer to them by id. Rules keep the location
// and the origin of the statement that produced them, so that diagnostics and
// explanations can point at what the user wrote.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "frontend/source.hpp"

namespace tino::kb {

using ConceptId = std::uint32_t;
using RoleId = std::uint32_t;
using ActionId = std::uint32_t;
using IndividualId = std::uint32_t;

// Maps names to ids; looked up with a view of a name (an AST's names are
// views into the KB text), without making a string for each look-up.
struct NameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view name) const { return std::hash<std::string_view>{}(name); }
};
template <typename Id>
using NameMap = std::unordered_map<std::string, Id, NameHash, std::equal_to<>>;

enum class ConceptKind {
  primitive,        // concept A; or A ≤ C
  defined,          // A ≐ C: necessary and sufficient
};

struct Concept {
  std::string name;
  ConceptKind kind = ConceptKind::primitive;
  SourceLoc loc;
  // For a sensed proposition S, its negation concept not-S, and back.
  std::optional<ConceptId> complement;
  std::optional<ActionId> sensed_by;   // the sensing action that senses it (S or not-S)
};

enum class Polarity : std::uint8_t { none, positive, negative };

// A role is either a static role or an action role. A moving action has one
// role; a sensing action R_S has two, R_S⁺ and R_S⁻ (semantics.md 1): these
// are the edge labels of the FOE.
struct Role {
  std::string name;                // "FollowC1ToC5", "SenseOpenDoor4+", "connects"
  std::optional<ActionId> action;  // none for a static role
  Polarity polarity = Polarity::none;
  SourceLoc loc;
  bool is_action() const { return action.has_value(); }
};

enum class ActionKind { moving, sensing };

struct Binding {
  std::string behavior;
  std::vector<std::string> artifacts;
  SourceLoc loc;
  std::optional<std::chrono::milliseconds> timeout{};  // `timeout 30 s`, whole executor cycles
};

struct Action {
  std::string name;
  ActionKind kind = ActionKind::moving;
  SourceLoc loc;
  std::optional<Binding> binding;
  double cost = 1.0;
  // sensing only
  ConceptId proposition = 0;       // S
  ConceptId negation = 0;          // not-S
  double prior = 0.5;              // P(S)
  RoleId role = 0;                 // moving: its role; sensing: the + role
  RoleId negative_role = 0;        // sensing: the - role
};

struct Individual {
  std::string name;
  SourceLoc loc;
};

// A concept expression with names resolved: a conjunction of terms.
struct All;
struct Expr {
  std::vector<ConceptId> atoms;                            // named concepts
  std::vector<All> alls;                                   // ∀R.C
  std::vector<std::pair<RoleId, IndividualId>> fills;      // ∃R.{a}
  std::vector<ConceptId> not_known;                        // notₖ S (rule left sides)
  std::vector<RoleId> kappas;                              // ∃ₖ R (rule right sides)
  SourceLoc loc;

  bool is_top() const { return atoms.empty() && alls.empty() && fills.empty() && not_known.empty() && kappas.empty(); }
};
struct All {
  RoleId role = 0;
  Expr filler;
};

// Where a rule came from: the user's own `C ↦ D`, or one of the short forms.
enum class RuleOrigin { user, sense_shorthand, disjunction, sensing_effect };

struct Rule {
  Expr lhs;
  Expr rhs;
  SourceLoc loc;
  RuleOrigin origin = RuleOrigin::user;
};

// `persist C through ...`: frame axioms C ↦ ∀R.C, kept implicit so that
// "every door state through every moving action" does not become millions of
// rules (the benchmark's maximum-knowledge mode).
struct Persistence {
  ConceptId concept_id = 0;
  bool all_moving = false;          // through every moving action
  bool all_actions = false;         // ... and every sensing outcome
  std::vector<RoleId> roles;        // or through these
  SourceLoc loc;
};

struct Goal {
  std::string name;                 // as written after `goal Name:`, or empty
  std::vector<Expr> alternatives;   // reached when one is known; one for a plain goal
  std::optional<Expr> from;         // its own initial state, if any
  std::string text;                 // the goal as written, for messages
  std::string from_text;
  SourceLoc loc;
};

struct Model {
  std::vector<Concept> concepts;
  std::vector<Role> roles;
  std::vector<Action> actions;
  std::vector<Individual> individuals;

  // Static part (TBox). told[c]: the right side of `c ≤ C` / `c ≐ C` statements
  // (several `≤` for one concept are conjoined).
  std::vector<Expr> told;
  std::vector<std::vector<ConceptId>> disjoint_groups;
  std::vector<std::pair<IndividualId, Expr>> individual_descriptions;

  std::vector<Rule> rules;
  std::vector<Persistence> persistences;
  std::optional<Expr> init;
  std::string init_text;
  std::vector<Goal> goals;

  NameMap<ConceptId> concept_by_name;
  NameMap<RoleId> role_by_name;
  NameMap<ActionId> action_by_name;
  NameMap<IndividualId> individual_by_name;

  std::optional<ConceptId> find_concept(std::string_view name) const;
  std::optional<RoleId> find_role(std::string_view name) const;
  const std::string& concept_name(ConceptId id) const { return concepts.at(id).name; }
  const std::string& role_name(RoleId id) const { return roles.at(id).name; }
};

// Prints an expression in the KB language's Unicode spelling ("Corridor1 ⊓ ∀R.C").
std::string to_string(const Model& model, const Expr& expr);
// A goal's alternatives joined by `⊔`, a conjunction among several in parentheses.
std::string to_string(const Model& model, const std::vector<Expr>& alternatives);

}  // namespace tino::kb
