#include "explain/report.hpp"

#include <fmt/format.h>

namespace tino::explain {

std::vector<std::string> path_state_names(const kb::Model& model, const Replay& replay, const std::string& last_name) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < replay.states().size(); ++i) {
    const TracedState& s = replay.states()[i];
    if (i + 1 == replay.states().size() && !last_name.empty()) {
      names.push_back(last_name);
    } else if (!s.via) {
      names.push_back("init");
    } else {
      names.push_back(fmt::format("the state after `{}`", model.role_name(*s.via)));
    }
  }
  return names;
}

void explain_clash(Diagnostic& d, const Replay& replay, const Renderer& renderer, const reasoner::Clash& clash) {
  const std::size_t last = replay.states().size() - 1;
  for (const Derivation& why : derive(replay, last, {clash.first, clash.second})) {
    // The initial state's own assertion is the diagnostic's snippet already.
    if (why.kind != Derivation::Kind::initial || renderer.location(why) != d.loc) {
      d.note(fmt::format("because {}", renderer.sentence(why)), renderer.location(why));
    }
    for (const Derivation& premise : why.premises) {
      // What was only kept is shown where it was derived, which has a location.
      const Derivation& shown = premise.kind == Derivation::Kind::kept ? premise.premises.front() : premise;
      if (shown.kind != Derivation::Kind::repeated) {
        d.note(fmt::format("where {}", renderer.sentence(shown)), renderer.location(shown));
      }
    }
  }
}

void explain_absence(Diagnostic& d, const Replay& replay, const Renderer& renderer, std::size_t state, ConceptId c,
                     std::size_t limit) {
  const kb::Model& model = replay.reasoner().model();
  const std::vector<Blocked> candidates = absence(replay, state, c);
  if (candidates.empty()) {
    d.note(fmt::format("nothing in the KB concludes `{}`: no assertion, rule, definition or effect", model.concept_name(c)));
    return;
  }
  for (std::size_t i = 0; i < candidates.size() && i < limit; ++i) {
    d.note(fmt::format("`{}` could come from {}", model.concept_name(c), renderer.sentence(candidates[i], state)),
           renderer.location(candidates[i]));
  }
  if (candidates.size() > limit) d.note(fmt::format("... and {} more ways to conclude `{}`", candidates.size() - limit, model.concept_name(c)));
}

}  // namespace tino::explain
