#include "foe/foe.hpp"

#include <algorithm>
#include <deque>
#include <fmt/format.h>
#include <random>

namespace tino::foe {

Foe::Foe(reasoner::Reasoner& reasoner, reasoner::NormalForm init_seed, std::size_t max_states)
    : reasoner_(reasoner), max_states_(max_states) {
  reasoner::Knowledge init = reasoner_.close_state(std::move(init_seed));
  if (init.clash) problem_ = Problem{Problem::Kind::clash, {}, *init.clash, 0};
  by_description_.emplace(init.description, 0);
  states_.push_back(State{std::move(init), {}, false, 0, 0, 0});
}

Foe::Foe(reasoner::Reasoner& reasoner, std::vector<State> saved_states)
    : reasoner_(reasoner), max_states_(std::max(default_max_states, saved_states.size())), states_(std::move(saved_states)) {
  complete_ = true;
  for (StateId id = 0; id < states_.size(); ++id) {
    by_description_.emplace(states_[id].knowledge.description, id);
    edge_count_ += states_[id].edges.size();
    complete_ = complete_ && states_[id].expanded;
  }
}

std::string Foe::state_name(StateId id) { return id == 0 ? "init" : fmt::format("s{}", id); }

std::optional<StateId> Foe::intern_state(reasoner::NormalForm seed, StateId parent, RoleId via) {
  reasoner::Knowledge knowledge = reasoner_.close_state(std::move(seed));
  if (auto it = by_description_.find(knowledge.description); it != by_description_.end()) return it->second;
  if (knowledge.clash) {
    std::vector<RoleId> path = path_to(parent);
    path.push_back(via);
    problem_ = Problem{Problem::Kind::clash, std::move(path), *knowledge.clash, 0};
    return std::nullopt;
  }
  if (states_.size() >= max_states_) {
    problem_ = Problem{Problem::Kind::state_limit, {}, {}, max_states_};
    return std::nullopt;
  }
  auto id = static_cast<StateId>(states_.size());
  by_description_.emplace(knowledge.description, id);
  states_.push_back(State{std::move(knowledge), {}, false, parent, via, states_[parent].depth + 1});
  return id;
}

bool Foe::expand(StateId id) {
  if (problem_) return false;
  if (states_[id].expanded) return true;
  const kb::Model& model = reasoner_.model();
  std::vector<RoleId> roles;
  // Moving actions whose precondition fired; sensing actions whose
  // precondition fired (for either outcome) and whose proposition is not
  // known get both outcomes, as in Fig. 6.2.
  for (RoleId role : states_[id].knowledge.executable) {
    const kb::Role& r = model.roles[role];
    if (r.polarity == kb::Polarity::none) {
      roles.push_back(role);
      continue;
    }
    if (!skipped_sensing_.empty() && skipped_sensing_[*r.action]) continue;
    const kb::Action& action = model.actions[*r.action];
    const reasoner::NormalForm& known = reasoner_.store().get(states_[id].knowledge.description);
    if (known.contains(action.proposition) || known.contains(action.negation)) continue;
    roles.push_back(action.role);
    roles.push_back(action.negative_role);
  }
  std::sort(roles.begin(), roles.end());
  roles.erase(std::unique(roles.begin(), roles.end()), roles.end());

  std::vector<Edge> edges;
  edges.reserve(roles.size());
  for (RoleId role : roles) {
    reasoner::NormalForm seed = reasoner_.post(states_[id].knowledge, role);
    auto target = intern_state(std::move(seed), id, role);
    if (!target) return false;
    edges.push_back({role, *target});
  }
  edge_count_ += edges.size();
  states_[id].edges = std::move(edges);  // states_ may have grown: index again
  states_[id].expanded = true;
  return true;
}

bool Foe::build_all(ExpansionOrder order, std::uint64_t seed) {
  if (problem_) return false;
  if (complete_) return true;
  std::deque<StateId> active{0};
  std::vector<bool> queued(1, true);
  std::mt19937_64 random(seed);
  while (!active.empty()) {
    StateId id = 0;
    switch (order) {
      case ExpansionOrder::breadth_first:
        id = active.front();
        active.pop_front();
        break;
      case ExpansionOrder::depth_first:
        id = active.back();
        active.pop_back();
        break;
      case ExpansionOrder::random: {
        std::size_t pick = std::uniform_int_distribution<std::size_t>(0, active.size() - 1)(random);
        id = active[pick];
        active[pick] = active.back();
        active.pop_back();
        break;
      }
    }
    if (!expand(id)) return false;
    for (const Edge& edge : states_[id].edges) {
      if (edge.target >= queued.size()) queued.resize(states_.size(), false);
      if (!queued[edge.target]) {
        queued[edge.target] = true;
        active.push_back(edge.target);
      }
    }
  }
  complete_ = true;
  return true;
}

std::optional<StateId> Foe::find(reasoner::NfId description) const {
  if (auto it = by_description_.find(description); it != by_description_.end()) return it->second;
  return std::nullopt;
}

std::vector<RoleId> Foe::path_to(StateId id) const {
  std::vector<RoleId> path;
  while (id != 0) {
    path.push_back(states_[id].via);
    id = states_[id].parent;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace tino::foe
