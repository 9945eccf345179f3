#include "explain/replay.hpp"

#include <algorithm>

namespace tino::explain {

namespace {

bool contains(const std::vector<ConceptId>& atoms, ConceptId c) { return std::find(atoms.begin(), atoms.end(), c) != atoms.end(); }

// The atoms written in the filler of `role` in an expression (not those the
// TBox adds to them).
const std::vector<ConceptId>* written_filler(const kb::Expr& expr, RoleId role) {
  for (const kb::All& all : expr.alls) {
    if (all.role == role) return &all.filler.atoms;
  }
  return nullptr;
}

}  // namespace

const SeedOrigin* TracedState::seed_origin(ConceptId c) const {
  for (const auto& [atom, origin] : seed_origins) {
    if (atom == c) return &origin;
  }
  return nullptr;
}

bool TracedState::knows(const reasoner::Reasoner& reasoner, ConceptId c) const {
  return reasoner.store().get(knowledge.description).contains(c);
}

Replay::Replay(reasoner::Reasoner& reasoner, const kb::Expr& init) : reasoner_(reasoner) {
  reasoner::NormalForm seed = reasoner_.store().get(reasoner_.normalize(init));
  std::vector<std::pair<ConceptId, SeedOrigin>> origins;
  for (ConceptId c : seed.atoms) origins.emplace_back(c, SeedOrigin{});
  states_.push_back(close(std::move(seed), std::move(origins), init.atoms, std::nullopt));
}

TracedState Replay::close(reasoner::NormalForm seed, std::vector<std::pair<ConceptId, SeedOrigin>> origins,
                          std::vector<ConceptId> primary, std::optional<RoleId> via) {
  // Seeded with only what was written (the rule's filler, the init's
  // atoms, what was kept), the closure derives the TBox consequences itself
  // and says so; it must come to the same state as the whole seed.
  const reasoner::Knowledge whole = reasoner_.close_state(seed);
  reasoner::NormalForm written = seed;
  std::sort(primary.begin(), primary.end());
  primary.erase(std::unique(primary.begin(), primary.end()), primary.end());
  written.atoms = primary;
  TracedState state;
  state.via = via;
  state.knowledge = reasoner_.close_state_traced(written, state.trace);
  if (state.knowledge.description != whole.description) {
    state.trace = {};
    state.knowledge = reasoner_.close_state_traced(std::move(seed), state.trace);
    primary.clear();
  }
  for (auto& entry : origins) {
    if (primary.empty() || std::binary_search(primary.begin(), primary.end(), entry.first)) {
      state.seed_origins.push_back(std::move(entry));
    }
  }
  return state;
}

// Why the successor by `role` of `before` has `c` from the action's effect,
// and whether `c` is written in the effect (rather than implied by it).
std::pair<SeedOrigin, bool> Replay::origin_of_effect(const TracedState& before, RoleId role, ConceptId c) const {
  const kb::Model& model = reasoner_.model();
  std::optional<std::pair<SeedOrigin, bool>> implied;
  auto consider = [&](SeedOrigin origin, reasoner::NfId filler, const std::vector<ConceptId>* written) -> bool {
    if (written && contains(*written, c)) {
      implied = std::pair{origin, true};
      return true;
    }
    if (!implied && reasoner_.store().get(filler).contains(c)) implied = std::pair{origin, false};
    return false;
  };
  for (const reasoner::ClosureTrace::AllPart& part : before.trace.alls) {
    if (part.role != role) continue;
    SeedOrigin origin;
    const std::vector<ConceptId>* written = nullptr;
    switch (part.origin.kind) {
      case reasoner::Origin::Kind::rule:
        origin.kind = SeedOrigin::Kind::effect;
        written = written_filler(model.rules[part.origin.source].rhs, role);
        break;
      case reasoner::Origin::Kind::told:
        origin.kind = SeedOrigin::Kind::effect;
        written = written_filler(model.told[part.origin.source], role);
        break;
      case reasoner::Origin::Kind::definition:
      case reasoner::Origin::Kind::seed:
        origin.kind = SeedOrigin::Kind::carried;
        break;
    }
    origin.all_origin = part.origin;
    if (consider(origin, part.filler, written)) return *implied;
  }
  for (const reasoner::UnconditionalEffect& effect : reasoner_.unconditional_effects(role)) {
    SeedOrigin origin;
    origin.kind = SeedOrigin::Kind::effect;
    origin.unconditional_rule = effect.rule;
    if (consider(origin, effect.filler, written_filler(model.rules[effect.rule].rhs, role))) return *implied;
  }
  if (implied) return *implied;
  return {SeedOrigin{SeedOrigin::Kind::carried, {}, {}, {}}, true};
}

bool Replay::can_take(std::size_t index, RoleId role) const {
  const TracedState& state = states_[index];
  if (state.knowledge.clash) return false;
  const kb::Model& model = reasoner_.model();
  const kb::Role& r = model.roles[role];
  if (!r.action) return false;
  // A sensing outcome runs when its action's precondition fired for either outcome.
  const kb::Action& action = model.actions[*r.action];
  const auto& executable = state.knowledge.executable;
  auto fired = [&](RoleId x) { return std::binary_search(executable.begin(), executable.end(), x); };
  if (r.polarity == kb::Polarity::none) return fired(role);
  if (state.knows(reasoner_, action.proposition) || state.knows(reasoner_, action.negation)) return false;
  return fired(action.role) || fired(action.negative_role);
}

bool Replay::step(RoleId role) {
  if (!can_take(states_.size() - 1, role)) return false;
  const TracedState& before = last();
  const reasoner::NormalForm& known = reasoner_.store().get(before.knowledge.description);
  const bool sensing = reasoner_.model().roles[role].polarity != kb::Polarity::none;
  reasoner::NormalForm seed = reasoner_.post(before.knowledge, role);
  std::vector<std::pair<ConceptId, SeedOrigin>> origins;
  std::vector<ConceptId> primary;
  for (ConceptId c : seed.atoms) {
    SeedOrigin origin;
    bool written = true;
    if (known.contains(c) && (sensing || reasoner_.persists(c, role))) {
      origin.kind = sensing ? SeedOrigin::Kind::kept_by_sensing : SeedOrigin::Kind::persisted;
      if (!sensing) {
        const auto& persistences = reasoner_.model().persistences;
        for (std::uint32_t i = 0; i < persistences.size(); ++i) {
          const kb::Persistence& p = persistences[i];
          if (p.concept_id == c && (p.all_actions || p.all_moving ||
                                    std::find(p.roles.begin(), p.roles.end(), role) != p.roles.end())) {
            origin.persistence = i;
            break;
          }
        }
      }
    } else {
      std::tie(origin, written) = origin_of_effect(before, role, c);
    }
    if (written) primary.push_back(c);
    origins.emplace_back(c, origin);
  }
  TracedState next = close(std::move(seed), std::move(origins), std::move(primary), role);
  states_.push_back(std::move(next));
  return true;
}

std::size_t Replay::follow(const std::vector<RoleId>& path) {
  std::size_t taken = 0;
  for (RoleId role : path) {
    if (!step(role)) break;
    ++taken;
  }
  return taken;
}

}  // namespace tino::explain
