#pragma once
// Which names of a KB are members of one family, for the typed FOND encoding
// (fond_pddl.hpp). The front end expands `for D, R in (4, 12), (8, 12) {...}`
// into unrelated statements (frontend/expand_families.hpp) but tags each copy
// with its expansion, and each copied identifier keeps the template's source
// location: so `CloseToDoor8` is recovered as the instance of the schema
// `CloseToDoor$` with the argument 8, and the action `EnterD8` as declared by
// the expansion D = 8, R = 12.

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/ast.hpp"
#include "frontend/source.hpp"

namespace tino::fond {

// A name as an instance of a template: `FollowC${A}ToC$B` with A = 1, B = 5
// is FollowC1ToC5, the schema "FollowC$ToC$" with the arguments 1, 5.
struct NameInstance {
  std::string schema;                  // the template, each `$X` / `${X}` written `$`
  std::vector<std::string> arguments;  // the value of each `$X`, in order
  friend bool operator==(const NameInstance&, const NameInstance&) = default;
};

// A family expansion's variables and this row's values, outer families first.
using FamilyBindings = std::vector<std::pair<std::string, std::string>>;

class FamilyInstances {
 public:
  FamilyInstances() = default;
  FamilyInstances(const ast::KnowledgeBase& kb, const SourceManager& sources);

  // The instance `name` is of; none for a name never written with `$X`, or
  // written from two templates that disagree (then it is not lifted).
  const NameInstance* instance(std::string_view name) const;
  // The bindings of the expansion that made the node at `loc`; empty for a
  // node outside every family.
  const FamilyBindings& bindings(const SourceLoc& loc) const;
  bool empty() const { return instances_.empty(); }

 private:
  void record(const ast::Identifier& identifier, const SourceManager& sources);

  std::map<std::string, NameInstance, std::less<>> instances_;
  std::set<std::string, std::less<>> ambiguous_;
  std::map<std::uint32_t, FamilyBindings> bindings_;  // by expansion index
  FamilyBindings none_;
};

}  // namespace tino::fond
