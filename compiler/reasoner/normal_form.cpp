#include "reasoner/normal_form.hpp"

#include <algorithm>

namespace tino::reasoner {

bool NormalForm::contains(ConceptId c) const { return std::binary_search(atoms.begin(), atoms.end(), c); }

std::optional<NfId> NormalForm::all(RoleId role) const {
  auto it = std::lower_bound(alls.begin(), alls.end(), role, [](const auto& entry, RoleId r) { return entry.first < r; });
  if (it == alls.end() || it->first != role) return std::nullopt;
  return it->second;
}

std::size_t NormalFormHash::operator()(const NormalForm& nf) const noexcept {
  // FNV-1a over the three sorted sequences, with a separator between them.
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ULL;
  };
  for (ConceptId c : nf.atoms) mix(c);
  mix(~0ULL);
  for (const auto& [role, filler] : nf.alls) mix((std::uint64_t{role} << 32) | filler);
  mix(~1ULL);
  for (const auto& [role, individual] : nf.fills) mix((std::uint64_t{role} << 32) | individual);
  return static_cast<std::size_t>(h);
}

NormalFormStore::NormalFormStore() { intern({}); }

NfId NormalFormStore::intern(NormalForm nf) {
  auto [it, inserted] = index_.try_emplace(std::move(nf), static_cast<NfId>(by_id_.size()));
  if (inserted) by_id_.push_back(&it->first);
  return it->second;
}

}  // namespace tino::reasoner
