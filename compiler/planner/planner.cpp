#include "planner/planner.hpp"

#include <algorithm>
#include <queue>

namespace tino::planner {

namespace {
constexpr double epsilon = 1e-9;

Observations with(const Observations& observed, PropositionId p, bool value) {
  Observations result = observed;
  result.emplace_back(p, value);
  std::sort(result.begin(), result.end());
  return result;
}
}  // namespace

bool better(const Value& a, const Value& b) {
  if (a.success > b.success + epsilon) return true;
  if (a.success < b.success - epsilon) return false;
  if (a.expected_cost < b.expected_cost - epsilon) return true;
  if (a.expected_cost > b.expected_cost + epsilon) return false;
  return a.worst_cost < b.worst_cost - epsilon;
}

std::size_t Planner::KeyHash::operator()(const Key& key) const noexcept {
  std::size_t h = key.state * 0x9E3779B97F4A7C15ULL;
  for (const auto& [p, value] : key.observed) h = (h ^ (p * 2 + value)) * 0x100000001B3ULL;
  return h;
}

Planner::Planner(foe::Foe& foe, std::vector<reasoner::NfId> goals, const WorldModel& worlds, PlannerOptions options)
    : foe_(foe), goals_(std::move(goals)), worlds_(worlds), excluded_(std::move(options.excluded)) {
  const kb::Model& model = foe.reasoner().model();
  proposition_of_concept_.resize(model.concepts.size());
  for (PropositionId p = 0; p < worlds.size(); ++p) {
    proposition_of_concept_[worlds.concept_of(p)] = p;
    proposition_of_concept_[worlds.negation_of(p)] = p;
  }
  relevant_proposition_.assign(worlds.size(), true);
  if (!options.skip_irrelevant_sensing) return;
  reasoner::Relevance relevance = foe.reasoner().relevance(goals_, foe.state(0).knowledge.description);
  relevance_not_analysed_ = relevance.not_analysed;
  // A proposition correlated with a relevant one (same component of the
  // world model) changes the odds of the relevant one: it is relevant too.
  std::vector<bool> relevant_component(worlds.size(), false);
  for (PropositionId p = 0; p < worlds.size(); ++p) {
    if (relevance(worlds.concept_of(p)) || relevance(worlds.negation_of(p))) relevant_component[worlds.component_of(p)] = true;
  }
  for (PropositionId p = 0; p < worlds.size(); ++p) relevant_proposition_[p] = relevant_component[worlds.component_of(p)];
  if (options.build_skipped_outcomes) return;
  std::vector<bool> skipped(model.actions.size(), false);
  for (kb::ActionId a = 0; a < model.actions.size(); ++a) {
    const kb::Action& action = model.actions[a];
    if (action.kind != kb::ActionKind::sensing) continue;
    auto p = proposition_of_concept_[action.proposition];
    skipped[a] = p && !relevant_proposition_[*p];
  }
  foe.skip_outcomes_of(std::move(skipped));
}

PlannerStats Planner::stats() const {
  auto irrelevant = static_cast<std::size_t>(std::count(relevant_proposition_.begin(), relevant_proposition_.end(), false));
  return {memo_.size(), foe_.size(), worlds_.size(), irrelevant};
}

std::optional<PlanTree> Planner::plan(foe::StateId start, Value& value) { return plan(start, value, {}); }

std::optional<PlanTree> Planner::plan(foe::StateId start, Value& value, const Observations& observed) {
  const Decision* root = solve(start, observed);
  if (!root || failed_) return std::nullopt;
  value = root->value;
  return build(start, observed);
}

const Planner::Decision* Planner::solve(foe::StateId start, const Observations& observed) {
  if (auto it = memo_.find(Key{start, observed}); it != memo_.end()) return &it->second;
  const kb::Model& model = foe_.reasoner().model();

  // Dijkstra over the deterministic part; ties keep the path found first,
  // and edges are tried in declaration order.
  struct Reached {
    double cost = 0;
    std::optional<foe::StateId> parent;
    foe::Edge via{};
    bool settled = false;
  };
  std::unordered_map<foe::StateId, Reached> reached;
  using Entry = std::tuple<double, std::uint64_t, foe::StateId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::uint64_t sequence = 0;
  reached[start] = Reached{0, std::nullopt, {}, false};
  queue.emplace(0.0, sequence++, start);

  Decision best;  // FAIL: stop here, at no cost
  auto path_to = [&](foe::StateId target) {
    std::vector<foe::Edge> path;
    for (foe::StateId at = target; reached[at].parent; at = *reached[at].parent) path.push_back(reached[at].via);
    std::reverse(path.begin(), path.end());
    return path;
  };

  while (!queue.empty()) {
    auto [cost, order, at] = queue.top();
    queue.pop();
    if (reached[at].settled) continue;
    reached[at].settled = true;
    // Once a certain plan is known, nothing reached at a higher cost is better.
    if (best.value.success >= 1 - epsilon && cost >= best.value.expected_cost - epsilon) break;
    if (!foe_.expand(at)) {
      failed_ = true;
      return nullptr;
    }
    const foe::State& state = foe_.state(at);
    if (std::any_of(goals_.begin(), goals_.end(), [&](reasoner::NfId g) { return foe_.reasoner().knows(state.knowledge, g); })) {
      Decision goal;
      goal.kind = Decision::Kind::goal;
      goal.value = {1, cost, cost};
      if (better(goal.value, best.value)) {
        goal.path = path_to(at);
        best = std::move(goal);
      }
      continue;  // a plan ends when the goal is known
    }
    std::vector<foe::Edge> edges = state.edges;  // expand() below may grow the FOE
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const foe::Edge& edge = edges[i];
      const kb::Role& role = model.roles[edge.role];
      const kb::Action& action = model.actions[*role.action];
      if (std::any_of(excluded_.begin(), excluded_.end(), [&](const auto& excluded) {
            return excluded.second == *role.action && foe_.reasoner().knows(state.knowledge, excluded.first);
          })) {
        if (role.polarity == kb::Polarity::positive) ++i;  // and its negative outcome
        continue;
      }
      std::optional<foe::Edge> deterministic;
      if (role.polarity == kb::Polarity::none) {
        deterministic = edge;
      } else if (role.polarity == kb::Polarity::positive) {
        // Both outcomes follow each other in role order.
        const foe::Edge& negative = edges.at(i + 1);
        PropositionId p = *proposition_of_concept_[action.proposition];
        if (!relevant_proposition_[p]) {
          ++i;  // neither outcome can matter for the goal
          continue;
        }
        double p_true = worlds_.probability_true(p, observed);
        if (p_true >= 1 - epsilon) {
          deterministic = edge;
        } else if (p_true <= epsilon) {
          deterministic = negative;
        } else {
          const Decision* yes = solve(edge.target, with(observed, p, true));
          const Decision* no = solve(negative.target, with(observed, p, false));
          if (!yes || !no) return nullptr;
          Decision sense;
          sense.kind = Decision::Kind::sense;
          sense.sensing = *role.action;
          sense.proposition = p;
          sense.positive = edge.target;
          sense.negative = negative.target;
          double c = cost + action.cost;
          sense.value = {p_true * yes->value.success + (1 - p_true) * no->value.success,
                         c + p_true * yes->value.expected_cost + (1 - p_true) * no->value.expected_cost,
                         c + std::max(yes->value.worst_cost, no->value.worst_cost)};
          if (better(sense.value, best.value)) {
            sense.path = path_to(at);
            best = std::move(sense);
          }
        }
        ++i;  // the negative outcome is handled with the positive one
      }
      if (deterministic) {
        double next = cost + action.cost;
        auto [it, inserted] = reached.try_emplace(deterministic->target, Reached{next, at, *deterministic, false});
        if (!inserted && !it->second.settled && next < it->second.cost - epsilon) {
          it->second = Reached{next, at, *deterministic, false};
        } else if (!inserted) {
          continue;
        }
        queue.emplace(next, sequence++, deterministic->target);
      }
    }
  }
  auto [it, inserted] = memo_.emplace(Key{start, observed}, std::move(best));
  return &it->second;
}

PlanTree Planner::build(foe::StateId state, const Observations& observed) {
  const Decision& decision = *solve(state, observed);
  const kb::Model& model = foe_.reasoner().model();
  PlanTree leaf;
  switch (decision.kind) {
    case Decision::Kind::fail: leaf.kind = PlanTree::Kind::fail; break;
    case Decision::Kind::goal: leaf.kind = PlanTree::Kind::success; break;
    case Decision::Kind::sense: {
      foe::StateId at = decision.path.empty() ? state : decision.path.back().target;
      leaf.kind = PlanTree::Kind::sense;
      leaf.action = decision.sensing;
      leaf.state = at;
      leaf.next.push_back(build(decision.positive, with(observed, decision.proposition, true)));
      leaf.next.push_back(build(decision.negative, with(observed, decision.proposition, false)));
      break;
    }
  }
  if (decision.kind != Decision::Kind::sense) {
    leaf.state = decision.path.empty() ? state : decision.path.back().target;
  }
  // Wrap the deterministic path around the leaf, from its end back to `state`.
  PlanTree tree = std::move(leaf);
  for (std::size_t i = decision.path.size(); i-- > 0;) {
    const foe::Edge& edge = decision.path[i];
    foe::StateId from = i == 0 ? state : decision.path[i - 1].target;
    const kb::Role& role = model.roles[edge.role];
    PlanTree step;
    step.action = *role.action;
    step.state = from;
    if (role.polarity == kb::Polarity::none) {
      step.kind = PlanTree::Kind::action;
      step.next.push_back(std::move(tree));
    } else {
      // A sensing whose outcome this branch already knows: the other
      // outcome cannot happen, shown as FAIL.
      step.kind = PlanTree::Kind::sense;
      PlanTree unreachable;
      unreachable.state = from;
      if (role.polarity == kb::Polarity::positive) {
        step.next.push_back(std::move(tree));
        step.next.push_back(std::move(unreachable));
      } else {
        step.next.push_back(std::move(unreachable));
        step.next.push_back(std::move(tree));
      }
    }
    tree = std::move(step);
  }
  return tree;
}

}  // namespace tino::planner
