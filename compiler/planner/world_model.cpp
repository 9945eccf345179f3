#include "planner/world_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace tino::planner {

namespace {
struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};
}  // namespace

WorldModel::WorldModel(reasoner::Reasoner& reasoner) : model_(reasoner.model()) {
  const kb::Model& model = reasoner.model();
  std::vector<std::optional<PropositionId>> by_concept(model.concepts.size());
  for (const kb::Action& action : model.actions) {
    if (action.kind != kb::ActionKind::sensing || by_concept[action.proposition]) continue;
    auto id = static_cast<PropositionId>(propositions_.size());
    by_concept[action.proposition] = id;
    by_concept[action.negation] = id;
    propositions_.push_back({action.proposition, action.negation, action.prior, 0, 0});
  }

  // Propositions that one rule or one disjointness mentions together are
  // decided together.
  UnionFind groups(propositions_.size());
  auto link_all = [&](const std::vector<kb::ConceptId>& concepts) {
    std::optional<PropositionId> first;
    for (kb::ConceptId c : concepts) {
      if (!by_concept[c]) continue;
      if (first) groups.unite(*first, *by_concept[c]);
      first = by_concept[c];
    }
  };
  for (const kb::Rule& rule : model.rules) {
    std::vector<kb::ConceptId> mentioned = rule.lhs.atoms;
    mentioned.insert(mentioned.end(), rule.rhs.atoms.begin(), rule.rhs.atoms.end());
    link_all(mentioned);
  }
  for (const auto& group : model.disjoint_groups) link_all(group);

  std::vector<std::optional<std::uint32_t>> component_of_root(propositions_.size());
  for (PropositionId p = 0; p < propositions_.size(); ++p) {
    std::uint32_t root = groups.find(p);
    if (!component_of_root[root]) {
      component_of_root[root] = static_cast<std::uint32_t>(components_.size());
      components_.emplace_back();
    }
    Component& component = components_[*component_of_root[root]];
    propositions_[p].component = *component_of_root[root];
    propositions_[p].index_in_component = static_cast<std::uint32_t>(component.members.size());
    component.members.push_back(p);
  }

  for (Component& component : components_) {
    const std::size_t k = component.members.size();
    if (k > max_component_size) {
      error_ = fmt::format("{} sensed propositions constrain each other (`{}`, ...): more than {} cannot be enumerated",
                           k, name(component.members.front()), max_component_size);
      continue;
    }
    for (std::uint32_t bits = 0; bits < (1U << k); ++bits) {
      double weight = 1.0;
      reasoner::NormalForm seed;
      for (std::size_t i = 0; i < k; ++i) {
        const Proposition& p = propositions_[component.members[i]];
        bool value = (bits >> i) & 1U;
        weight *= value ? p.prior : 1.0 - p.prior;
        seed.atoms.push_back(value ? p.concept_id : p.negation);
      }
      std::sort(seed.atoms.begin(), seed.atoms.end());
      // A single proposition has no constraint beyond S/not-S: skip the reasoner.
      if (k > 1 && reasoner.close_state(std::move(seed)).clash) continue;
      component.worlds.emplace_back(bits, weight);
    }
  }
}

std::optional<PropositionId> WorldModel::proposition_of(kb::ConceptId c) const {
  for (PropositionId p = 0; p < propositions_.size(); ++p) {
    if (propositions_[p].concept_id == c || propositions_[p].negation == c) return p;
  }
  return std::nullopt;
}

const std::string& WorldModel::name(PropositionId p) const { return model_.concept_name(propositions_[p].concept_id); }

double WorldModel::weight(const Component& component, const Observations& observed,
                          std::optional<std::pair<PropositionId, bool>> extra) const {
  std::uint32_t mask = 0, values = 0;
  bool contradictory = false;
  auto constrain = [&](PropositionId p, bool value) {
    const Proposition& prop = propositions_[p];
    if (&components_[prop.component] != &component) return;
    std::uint32_t bit = 1U << prop.index_in_component;
    if ((mask & bit) && ((values & bit) != 0) != value) contradictory = true;
    mask |= bit;
    if (value) values |= bit;
  };
  for (const auto& [p, value] : observed) constrain(p, value);
  if (extra) constrain(extra->first, extra->second);
  if (contradictory) return 0.0;
  double total = 0;
  for (const auto& [bits, w] : component.worlds) {
    if ((bits & mask) == values) total += w;
  }
  return total;
}

double WorldModel::probability_true(PropositionId p, const Observations& observed) const {
  for (const auto& [q, value] : observed) {
    if (q == p) return value ? 1.0 : 0.0;
  }
  const Component& component = components_[propositions_[p].component];
  if (component.members.size() == 1) return propositions_[p].prior;
  double all = weight(component, observed, std::nullopt);
  if (all <= 0) return 0.0;  // the observations themselves are impossible
  return weight(component, observed, std::pair{p, true}) / all;
}

double WorldModel::probability_of(const Observations& observed) const {
  double probability = 1.0;
  std::vector<bool> seen(components_.size(), false);
  for (const auto& [p, value] : observed) {
    std::uint32_t c = propositions_[p].component;
    if (seen[c]) continue;
    seen[c] = true;
    double all = weight(components_[c], {}, std::nullopt);
    probability *= all > 0 ? weight(components_[c], observed, std::nullopt) / all : 0.0;
  }
  return probability;
}

std::vector<std::pair<Observations, double>> WorldModel::consistent_worlds(const std::vector<PropositionId>& props) const {
  std::vector<std::pair<Observations, double>> worlds;
  const std::size_t k = props.size();
  for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << k); ++bits) {
    Observations world;
    for (std::size_t i = 0; i < k; ++i) world.emplace_back(props[i], ((bits >> (k - 1 - i)) & 1U) == 0);
    std::sort(world.begin(), world.end());
    double probability = probability_of(world);
    if (probability > 0) worlds.emplace_back(std::move(world), probability);
  }
  return worlds;
}

}  // namespace tino::planner
