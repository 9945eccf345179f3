#pragma once
// The typed, parametrised shape of a FOND model (fond_model.hpp) where the
// KB's families allow it: a concept that is an instance of a family template
// (CloseToDoor8 of `CloseToDoor$D`) becomes an atom of one predicate,
// `(k-CloseToDoor door-8)`, and an action declared by a family expansion gets
// that expansion's variables as parameters (`EnterD8`: ?D = 8, ?R = 12). The
// writer (fond_pddl.cpp) then emits one action schema for the members of a
// family whose PDDL text is the same once their values are written as the
// parameters, so that FOND translators (PRP's, Fast Downward's) find the
// invariants a predicate over objects states and a 0-ary fluent hides.
//
// Types: the argument positions of the predicates and the parameters of the
// actions are unified wherever a parameter fills a position (union-find);
// each class is one type, whose objects are the values it takes.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fond/families.hpp"
#include "fond/fond_model.hpp"
#include "reasoner/reasoner.hpp"

namespace tino::fond {

struct TypedLayout {
  struct Predicate {
    std::string schema;              // the family template of its concepts, `$` for each argument
    std::vector<std::size_t> types;  // of each argument
  };
  struct Atom {
    std::size_t predicate = 0;
    std::vector<std::string> values;
  };
  struct Type {
    std::string name;                 // from the first predicate position (or action parameter) of its class
    std::vector<std::string> values;  // its objects' values, in order of first use
  };
  struct Parameters {
    std::string schema;               // the action name's template (`EnterD$`)
    FamilyBindings bindings;          // variable, value: the expansion's row
    std::vector<std::size_t> types;   // of each binding
  };

  std::vector<Predicate> predicates;
  std::vector<std::optional<Atom>> atom_of;   // by ConceptId: none for a 0-ary fluent
  std::vector<Type> types;
  // By index into FondModel::actions: the member's parameters; none for an
  // action outside families, or whose row binds one value to two variables
  // (its values could not be told apart from the text).
  std::vector<std::optional<Parameters>> parameters_of;
};

// How one action's text names its atoms: with constants only (the 0-ary
// export, init, the goal, an action outside families), or with the variables
// of a family row for the values it binds (a lifted member).
struct Scope {
  const TypedLayout::Parameters* parameters = nullptr;
  // The row's variable bound to `value`; empty when none is.
  std::string_view variable_of(std::string_view value) const;
};

// A template as a PDDL name: each argument `_` (`FollowC$ToC$` ->
// `FollowC_ToC_`), so that it never equals a concept's own name.
std::string schema_name(std::string_view schema);
// A KB name as an action name spells it in `scope`: a family instance whose
// arguments the scope binds is its schema name (`EnterD8` -> `EnterD_`), any
// other name itself.
std::string lifted_name(const FamilyInstances* families, const std::string& name, const Scope& scope);
// The same for comments: the template with the row's variables
// (`EnterD?D`); a role's trailing `+`/`-` kept.
std::string comment_name(const FamilyInstances* families, std::string name, const Scope& scope);

// Every concept the ground action's text mentions (guards, effects, records).
std::vector<ConceptId> concepts_of(const GroundAction& ground);

TypedLayout make_typed_layout(const kb::Model& model, const FondModel& fond, const FamilyInstances& families);

// Makes the deletes of a family's moving actions the same once spelled in
// each member's row: each member deletes what any member deletes, read in
// its own row (EnterD4 forgets Corridor1 and EnterD8 Corridor7; both now
// forget both). Sound because a moving action's successor knows only what it
// derives and what persists: deleting a concept that does not persist
// through the action is never wrong (a conditional add still applies after
// the delete), only longer. A family where some member would have to delete
// a concept that persists through it, or that is no fluent, is left alone.
// Returns how many actions changed.
std::size_t widen_family_deletes(FondModel& fond, const TypedLayout& layout, const kb::Model& model,
                                 const reasoner::Reasoner& reasoner);

}  // namespace tino::fond
