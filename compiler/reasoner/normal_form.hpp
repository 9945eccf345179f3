#pragma once
// Normal forms of concept descriptions, hash-consed.
//
// A normal form is what an individual (or a concept) is known to be: a set of
// named concepts closed under the TBox, ALL restrictions by role (the filler
// itself a normal form), and FILLS. Interning makes equal descriptions equal
// ids, so a state of the FOE is identified by one integer and "a state that
// knows exactly the same concepts as an existing state" is an id comparison.

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "kb/model.hpp"

namespace tino::reasoner {

using NfId = std::uint32_t;
using kb::ConceptId;
using kb::IndividualId;
using kb::RoleId;

struct NormalForm {
  std::vector<ConceptId> atoms;                         // sorted, unique
  std::vector<std::pair<RoleId, NfId>> alls;            // sorted by role, one per role
  std::vector<std::pair<RoleId, IndividualId>> fills;   // sorted, unique

  friend bool operator==(const NormalForm&, const NormalForm&) = default;
  bool contains(ConceptId c) const;
  std::optional<NfId> all(RoleId role) const;
};

struct NormalFormHash {
  std::size_t operator()(const NormalForm& nf) const noexcept;
};

class NormalFormStore {
 public:
  NormalFormStore();  // id 0 is ⊤ (the empty description)

  static constexpr NfId top = 0;

  NfId intern(NormalForm nf);
  const NormalForm& get(NfId id) const { return *by_id_[id]; }
  std::size_t size() const { return by_id_.size(); }

 private:
  std::unordered_map<NormalForm, NfId, NormalFormHash> index_;
  std::vector<const NormalForm*> by_id_;  // points into index_'s nodes, which never move
};

}  // namespace tino::reasoner
