#pragma once
// The abstract syntax of the KB language, as the parser produces it: what the
// user wrote, nothing derived. Plain structs, so that the Spirit X3 grammar in
// grammars/kb can fill them directly (Fusion adaptation lives there, in
// ast_adapted.hpp). Every node carries its SourceLoc for diagnostics.
//
// After parse_kb() (frontend/parse.hpp) has expanded families and includes,
// a KnowledgeBase holds no Family and no Include statements.

#include <boost/spirit/home/x3/support/ast/variant.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/source.hpp"

namespace tino::ast {

namespace x3 = boost::spirit::x3;

struct Node {
  SourceLoc loc;
};

// A name as written: a view into the KB's text, or, once a family is
// expanded, into the name the SourceManager keeps for it (source.hpp), so
// that an AST is valid as long as its SourceManager. Inside a family body
// it may contain `$X` references to the family's variables, replaced when
// the family is expanded.
struct Identifier : Node {
  std::string_view text;
};

// A role in `∀R.C`, `∃R.{a}` or `∃ₖ R`: a static role or an action; a sensing
// action's two outcomes are written `SenseOpenDoor4+` / `SenseOpenDoor4⁺` and
// `SenseOpenDoor4-` / `SenseOpenDoor4⁻`.
enum class Polarity { none, positive, negative };
struct RoleRef : Node {
  Identifier name;
  Polarity polarity = Polarity::none;
};

// ---- concept expressions --------------------------------------------------

struct Top : Node {};                       // ⊤, top, THING
struct ConceptName : Node {                 // a named concept
  Identifier name;
};
struct Fills : Node {                       // ∃R.{a}  (FILLS R a)
  RoleRef role;
  Identifier individual;
};
struct NotKnown : Node {                    // notₖ S  (NOTKNOWN S); left sides only
  Identifier proposition;
};
struct Kappa : Node {                       // ∃ₖ R    (KAPPA R); right sides only
  RoleRef action;
};
struct All;                                 // ∀R.C    (ALL R C)
struct Conjunction;                         // ( C ⊓ D ⊓ ... )

struct Term : x3::variant<Top, ConceptName, Fills, NotKnown, Kappa, x3::forward_ast<All>,
                          x3::forward_ast<Conjunction>> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Conjunction : Node {                 // C ⊓ D ⊓ ...  (one term: just C)
  std::vector<Term> terms;
};

struct All : Node {
  RoleRef role;
  Conjunction filler;
};

// ---- statements -------------------------------------------------------------

struct ConceptDecl : Node {                 // concept A, B, C;   (primitives under ⊤)
  std::vector<Identifier> names;
};
struct Specialization : Node {              // A ≤ C;   A <= C;   A ⊑ C;
  Identifier name;
  Conjunction parent;
};
struct Definition : Node {                  // A ≐ C;   A == C;
  Identifier name;
  Conjunction definition;
};
struct Disjoint : Node {                    // disjoint A, B, C;
  std::vector<Identifier> names;
};
struct RoleDecl : Node {                    // role R, S;
  std::vector<Identifier> names;
};
struct IndividualDecl : Node {              // individual Door4 [: C];
  Identifier name;
  std::optional<Conjunction> description;
};

// A binding's `timeout 30 s`: the amount and its unit as written (the unit
// is checked by the elaboration, which knows `s` and `ms`).
struct BindingTimeout : Node {
  double amount = 0;
  Identifier unit;
};

// The runtime behavior that implements an action, with its artifacts:
// `= FollowCorridor(Corridor1, Corridor5)`, and its options: `timeout 30 s`.
struct Binding : Node {
  Identifier behavior;
  std::vector<Identifier> arguments;
  std::optional<BindingTimeout> timeout;
};

// moving FollowC1ToC5 [= FollowCorridor(Corridor1, Corridor5)] [cost 2];
struct MovingAction : Node {
  Identifier name;
  std::optional<Binding> binding;
  std::optional<double> cost;
};

// sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4
//         [= SenseDoor(Door4)] [cost 1] [prior 0.5];
// Declares S and not-S as disjoint primitive concepts unless declared already.
struct SensingAction : Node {
  Identifier name;
  Identifier proposition;   // S
  Identifier negation;      // the concept that stands for not-S
  std::optional<Binding> binding;
  std::optional<double> cost;
  std::optional<double> prior;  // P(S) before sensing, default 1/2
};

struct Rule : Node {                        // C ↦ D;   C -> D;
  Conjunction lhs;
  Conjunction rhs;
};

// sense SenseOpenDoor4 when CloseToDoor4;  the four axioms of 6.4.1:
//   C ⊓ notₖ S ↦ ∃ₖ R⁺,  C ⊓ notₖ S ↦ ∃ₖ R⁻,  ⊤ ↦ ∀R⁺.S,  ⊤ ↦ ∀R⁻.not-S
struct SenseRule : Node {
  Identifier action;
  Conjunction condition;
};

// persist C1, C2 through A1, A2;   frame axioms Ci ↦ ∀Aj.Ci
// persist C through moving;        ... for every moving action
// persist C through all;           ... for every action (sensing outcomes too,
//                                      which Γ_FR already implies)
enum class PersistScope { listed, all_moving, all_actions };
struct Persist : Node {
  std::vector<Identifier> concepts;
  PersistScope scope = PersistScope::listed;
  std::vector<RoleRef> actions;             // when scope == listed
};

// C ⊑ A ⊔ B ⊔ ...;  (C is usually ⊤) sugar for the rules C ⊓ not-A ↦ B and
// C ⊓ not-B ↦ A of 6.4.2's footnote; A, B must be sensed propositions (or
// their negations) so that "not-A" is a concept of the KB.
struct Disjunction : Node {
  Conjunction condition;
  std::vector<ConceptName> alternatives;
};

struct Init : Node {                        // init C;   the assertion C(init)
  Conjunction description;
};

// goal [Name:] G [from I];   a goal and, optionally, its own initial state;
// G may join conjunctions with `⊔` (reached when one is known)
struct Goal : Node {
  std::optional<Identifier> name;
  std::vector<Conjunction> alternatives;  // its disjunctive normal form
  std::optional<Conjunction> from;
};

struct Include : Node {                     // include "office.kb";
  std::string path;
};

struct Family;

struct Statement
    : x3::variant<ConceptDecl, Specialization, Definition, Disjoint, RoleDecl, IndividualDecl,
                  MovingAction, SensingAction, Rule, SenseRule, Persist, Disjunction, Init, Goal,
                  Include, x3::forward_ast<Family>> {
  using base_type::base_type;
  using base_type::operator=;
};

// for X in 10, 11, 12 { ... }
// for D, R in (2, 10), (3, 11) { ... }
// The body is written once and expanded for each row, `$X` in identifiers
// replaced by the row's value.
struct Family : Node {
  std::vector<Identifier> variables;
  std::vector<std::vector<Identifier>> rows;
  std::vector<Statement> body;
};

struct KnowledgeBase {
  std::vector<Statement> statements;
};

}  // namespace tino::ast
