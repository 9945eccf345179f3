#include "kb/checks.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tino::kb {
namespace {

void collect_atoms(const Expr& expr, std::vector<ConceptId>& out) {
  out.insert(out.end(), expr.atoms.begin(), expr.atoms.end());
  for (const All& all : expr.alls) collect_atoms(all.filler, out);
}

}  // namespace

bool check_tbox_acyclic(const Model& model, DiagnosticEngine& diagnostics) {
  const std::size_t n = model.concepts.size();
  std::vector<std::vector<ConceptId>> uses(n);
  for (ConceptId c = 0; c < n; ++c) collect_atoms(model.told[c], uses[c]);

  enum class Mark : std::uint8_t { unvisited, on_stack, done };
  std::vector<Mark> mark(n, Mark::unvisited);
  std::vector<ConceptId> stack;
  bool acyclic = true;

  // Iterative DFS; a back edge to a concept on the stack closes a cycle.
  struct Frame {
    ConceptId concept_id;
    std::size_t next = 0;
  };
  for (ConceptId root = 0; root < n; ++root) {
    if (mark[root] != Mark::unvisited) continue;
    std::vector<Frame> frames{{root}};
    mark[root] = Mark::on_stack;
    stack.push_back(root);
    while (!frames.empty()) {
      Frame& frame = frames.back();
      if (frame.next == uses[frame.concept_id].size()) {
        mark[frame.concept_id] = Mark::done;
        stack.pop_back();
        frames.pop_back();
        continue;
      }
      ConceptId next = uses[frame.concept_id][frame.next++];
      if (mark[next] == Mark::on_stack) {
        acyclic = false;
        auto start = std::find(stack.begin(), stack.end(), next);
        std::vector<std::string> names;
        for (auto it = start; it != stack.end(); ++it) names.push_back(fmt::format("`{}`", model.concept_name(*it)));
        names.push_back(fmt::format("`{}`", model.concept_name(next)));
        Diagnostic& d = diagnostics.error(fmt::format("cycle in the TBox: {}", fmt::join(names, " uses ")),
                                          model.concepts[next].loc);
        for (auto it = start; it != stack.end(); ++it) {
          d.note(fmt::format("`{}` is defined here", model.concept_name(*it)), model.concepts[*it].loc);
        }
      } else if (mark[next] == Mark::unvisited) {
        mark[next] = Mark::on_stack;
        stack.push_back(next);
        frames.push_back({next});
      }
    }
  }
  return acyclic;
}

void warn_about_unusable_parts(const Model& model, DiagnosticEngine& diagnostics) {
  // Actions: executable only if some rule concludes ∃ₖ of one of its roles.
  std::vector<bool> enabled(model.roles.size(), false);
  for (const Rule& rule : model.rules) {
    for (RoleId role : rule.rhs.kappas) enabled[role] = true;
  }
  for (const Action& action : model.actions) {
    bool executable = enabled[action.role] || (action.kind == ActionKind::sensing && enabled[action.negative_role]);
    if (!executable) {
      diagnostics.warning(fmt::format("action `{}` is never executable: no rule concludes `∃ₖ {}`", action.name,
                                      action.kind == ActionKind::sensing ? action.name + "⁺" : action.name),
                          action.loc);
    }
  }

  // Concepts: known if asserted, concluded by a rule or an effect, sensed, or
  // implied through the TBox (a parent of a knowable concept, a defined
  // concept whose definition's names are all knowable).
  const std::size_t n = model.concepts.size();
  std::vector<bool> knowable(n, false);
  std::vector<ConceptId> seeds;
  if (model.init) collect_atoms(*model.init, seeds);
  for (const Goal& goal : model.goals) {
    if (goal.from) collect_atoms(*goal.from, seeds);
  }
  for (const Rule& rule : model.rules) collect_atoms(rule.rhs, seeds);
  for (ConceptId c = 0; c < n; ++c) {
    if (model.concepts[c].sensed_by) seeds.push_back(c);
  }
  for (ConceptId c : seeds) knowable[c] = true;
  for (bool changed = true; changed;) {
    changed = false;
    for (ConceptId c = 0; c < n; ++c) {
      std::vector<ConceptId> told;
      collect_atoms(model.told[c], told);
      if (knowable[c]) {
        for (ConceptId parent : told) {
          if (!knowable[parent]) changed = knowable[parent] = true;
        }
      } else if (model.concepts[c].kind == ConceptKind::defined && !told.empty() &&
                 std::all_of(told.begin(), told.end(), [&](ConceptId t) { return knowable[t]; })) {
        changed = knowable[c] = true;
      }
    }
  }
  for (ConceptId c = 0; c < n; ++c) {
    if (!knowable[c]) {
      diagnostics.warning(fmt::format("concept `{}` can never be known: no assertion, rule or effect concludes it",
                                      model.concept_name(c)),
                          model.concepts[c].loc);
    }
  }
}

}  // namespace tino::kb
