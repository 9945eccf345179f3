#include "fond/world_facts.hpp"

#include <fmt/format.h>

#include <bit>
#include <map>

namespace tino::fond {
namespace {

// The planner's threshold for a decided proposition (planner.cpp).
constexpr double decided_epsilon = 1e-9;

struct Literal {
  planner::PropositionId proposition = 0;
  bool value = true;
};

// The literal `observed` decides for `q`, if any.
std::optional<bool> decided(const planner::WorldModel& worlds, planner::PropositionId q, const planner::Observations& observed) {
  double p_true = worlds.probability_true(q, observed);
  if (p_true >= 1 - decided_epsilon) return true;
  if (p_true <= decided_epsilon) return false;
  return std::nullopt;
}

ConceptId concept_of(const planner::WorldModel& worlds, Literal literal) {
  return literal.value ? worlds.concept_of(literal.proposition) : worlds.negation_of(literal.proposition);
}

// The minimal sets T of literals over `others` such that T and `observed`
// together decide `q` while T alone does not: the conditions under which
// recording `observed` makes q's literal a fact. By increasing size, so that
// a set containing a smaller one is skipped.
void implied_facts(const planner::WorldModel& worlds, Literal observed, planner::PropositionId q,
                   const std::vector<planner::PropositionId>& others, std::map<ConceptId, Dnf>& out) {
  const std::size_t r = others.size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found;  // (chosen, values) masks
  for (std::size_t size = 0; size <= r; ++size) {
    for (std::uint32_t chosen = 0; chosen < (1U << r); ++chosen) {
      if (static_cast<std::size_t>(std::popcount(chosen)) != size) continue;
      for (std::uint32_t values = 0; values < (1U << r); ++values) {
        if ((values & ~chosen) != 0) continue;
        bool contains_found = false;
        for (const auto& [c, v] : found) contains_found = contains_found || ((chosen & c) == c && (values & c) == v);
        if (contains_found) continue;
        planner::Observations before;
        for (std::size_t i = 0; i < r; ++i) {
          if (chosen & (1U << i)) before.emplace_back(others[i], ((values >> i) & 1U) != 0);
        }
        planner::Observations after = before;
        after.emplace_back(observed.proposition, observed.value);
        std::sort(before.begin(), before.end());
        std::sort(after.begin(), after.end());
        if (worlds.probability_of(after) <= 0) {  // T contradicts the observation: never recorded together
          found.emplace_back(chosen, values);
          continue;
        }
        if (decided(worlds, q, before)) {  // recorded already: the record is closed
          found.emplace_back(chosen, values);
          continue;
        }
        std::optional<bool> value = decided(worlds, q, after);
        if (!value) continue;
        found.emplace_back(chosen, values);
        Term term;
        for (const auto& [p, v] : before) term.push_back(concept_of(worlds, {p, v}));
        std::sort(term.begin(), term.end());
        add_term(out[concept_of(worlds, {q, *value})], std::move(term));
      }
    }
  }
}

}  // namespace

FactRecords compile_fact_records(const planner::WorldModel& worlds, const EffectCompiler& effects,
                                 std::size_t concept_count, const std::vector<std::pair<ConceptId, ConceptId>>& sensed) {
  if (worlds.error()) throw FondError(fmt::format("fond-pddl: {}", *worlds.error()));
  std::vector<std::size_t> component_size;
  for (planner::PropositionId p = 0; p < worlds.size(); ++p) {
    std::uint32_t c = worlds.component_of(p);
    if (component_size.size() <= c) component_size.resize(c + 1, 0);
    ++component_size[c];
  }

  // The propositions that need a record, by component.
  std::map<std::uint32_t, std::vector<planner::PropositionId>> members;
  FactRecords out;
  for (const auto& [proposition, negation] : sensed) {
    planner::PropositionId p = *worlds.proposition_of(proposition);
    const bool forgettable = !effects.globally_kept(proposition) || !effects.globally_kept(negation);
    const bool constrained = component_size[worlds.component_of(p)] > 1;
    const std::optional<bool> initially = decided(worlds, p, {});
    if (!forgettable && !constrained && !initially) continue;
    auto& group = members[worlds.component_of(p)];
    if (std::find(group.begin(), group.end(), p) != group.end()) continue;
    group.push_back(p);
    out.literals.push_back(proposition);
    out.literals.push_back(negation);
    if (initially) out.initial.push_back(concept_of(worlds, {p, *initially}));
  }
  std::sort(out.literals.begin(), out.literals.end());
  std::sort(out.initial.begin(), out.initial.end());

  out.implied_by.resize(concept_count);
  for (auto& [component, group] : members) {
    std::sort(group.begin(), group.end());
    if (group.size() == 1) continue;
    if (group.size() > max_constrained_propositions) {
      throw FondError(fmt::format("fond-pddl: {} sensed propositions constrain each other (`{}`, ...); the record of "
                                  "the world's facts enumerates at most {}",
                                  group.size(), worlds.name(group.front()), max_constrained_propositions));
    }
    for (planner::PropositionId p : group) {
      for (bool value : {true, false}) {
        std::map<ConceptId, Dnf> implied;
        for (planner::PropositionId q : group) {
          if (q == p) continue;
          std::vector<planner::PropositionId> others;
          for (planner::PropositionId o : group) {
            if (o != p && o != q) others.push_back(o);
          }
          implied_facts(worlds, {p, value}, q, others, implied);
        }
        auto& target = out.implied_by[concept_of(worlds, {p, value})];
        for (auto& [c, dnf] : implied) {
          std::sort(dnf.begin(), dnf.end());
          target.emplace_back(c, std::move(dnf));
        }
      }
    }
  }
  return out;
}

}  // namespace tino::fond
