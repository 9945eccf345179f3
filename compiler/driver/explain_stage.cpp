#include "driver/explain_stage.hpp"

#include <fmt/format.h>

#include "explain/derivation.hpp"
#include "explain/query.hpp"
#include "explain/render.hpp"
#include "explain/report.hpp"
#include "frontend/snippet.hpp"

namespace tino::driver {

namespace {

constexpr std::string_view origin = "--explain";

class QueryRun {
 public:
  QueryRun(pipeline::Session& session, pipeline::Extension& extension, const kb::Expr& init)
      : session_(session), extension_(extension), model_(extension.model()), init_(init), foe_(extension.from(session, init)) {}

  std::string answer(const std::string& text) {
    explain::QueryError error;
    auto query = explain::parse_query(text, error);
    if (!query) return fail(error);
    auto path = path_of(*query);
    if (!path) return {};
    explain::Replay replay(extension_.reasoner(), init_);
    const std::size_t taken = replay.follow(*path);
    std::vector<std::string> names = foe_names(replay, *path);
    const explain::Renderer renderer(model_, session_.sources(), names, init_.loc);
    if (taken < path->size()) return cannot_take(text, replay, renderer, (*path)[taken]);

    std::string out = fmt::format("--explain {}: {}", text, names.back());
    if (path->empty()) {
      out += " (the initial state)\n";
    } else {
      std::vector<std::string> roles;
      for (kb::RoleId role : *path) roles.push_back(model_.role_name(role));
      out += fmt::format(", path from init: {}\n", fmt::join(roles, ", "));
    }
    const std::size_t last = replay.states().size() - 1;
    if (auto concept_id = model_.find_concept(query->target)) {
      if (replay.last().knows(extension_.reasoner(), *concept_id)) {
        return out + renderer.tree(explain::derive(replay, last, *concept_id));
      }
      return out + renderer.absence(explain::absence(replay, last, *concept_id), last, *concept_id);
    }
    if (auto action = action_named(query->target)) {
      return out + renderer.executability(explain::executability(replay, last, *action), last);
    }
    std::vector<std::string> candidates;
    for (const kb::Concept& c : model_.concepts) candidates.push_back(c.name);
    for (const kb::Action& a : model_.actions) candidates.push_back(a.name);
    error = {fmt::format("`{}` is neither a concept nor an action of the KB", escape_for_terminal(query->target)), ""};
    if (auto close = closest_name(query->target, candidates)) error.help = fmt::format("did you mean `{}`?", *close);
    return fail(error);
  }

 private:
  std::string fail(const explain::QueryError& error) {
    Diagnostic& d = session_.diagnostics().error(fmt::format("{}: {}", origin, error.message));
    if (!error.help.empty()) d.help(error.help);
    return {};
  }

  std::optional<kb::ActionId> action_named(const std::string& name) const {
    if (auto it = model_.action_by_name.find(name); it != model_.action_by_name.end()) return it->second;
    if (auto role = model_.find_role(name); role && model_.roles[*role].action) return model_.roles[*role].action;
    return std::nullopt;
  }

  std::optional<std::vector<kb::RoleId>> path_of(const explain::Query& query) {
    if (query.state_number) {
      const foe::StateId id = *query.state_number;
      if (id >= foe_.size() && !foe_.problem()) foe_.build_all();
      if (id >= foe_.size() && foe_.problem()) {
        pipeline::report_foe_problem(foe_, init_, session_.sources(), session_.diagnostics());
        return std::nullopt;
      }
      if (id >= foe_.size()) {
        fail({fmt::format("state s{} is not in the FOE: it has {} states (init to s{})", id, foe_.size(), foe_.size() - 1),
              "the state numbers are those of this run's plan listing, FOE DOT and JSON"});
        return std::nullopt;
      }
      return foe_.path_to(id);
    }
    std::vector<kb::RoleId> path;
    for (const std::string& step : query.path) {
      explain::QueryError error;
      auto role = explain::resolve_path_step(model_, step, error);
      if (!role) {
        fail(error);
        return std::nullopt;
      }
      path.push_back(*role);
    }
    return path;
  }

  // The run's FOE names of the states on the path, expanding the states on
  // it as the planner would; past a state the FOE cannot reach (a clash),
  // the replay's own names.
  std::vector<std::string> foe_names(const explain::Replay& replay, const std::vector<kb::RoleId>& path) {
    std::vector<std::string> names = explain::path_state_names(model_, replay, "");
    std::optional<foe::StateId> at = 0;
    for (std::size_t i = 0; i < replay.states().size(); ++i) {
      if (i > 0) at = at ? successor(*at, path[i - 1]) : std::nullopt;
      if (!at) {
        if (replay.states()[i].knowledge.clash) names[i] = "the inconsistent state";
        continue;
      }
      names[i] = foe::Foe::state_name(*at);
      if (foe_.state(*at).knowledge.description != replay.states()[i].knowledge.description) {
        session_.diagnostics()
            .error(fmt::format("internal: the replayed state {} differs from the FOE's", names[i]))
            .with_category(ErrorCategory::internal);
      }
    }
    if (foe_.problem() && !reported_) {
      reported_ = true;
      pipeline::report_foe_problem(foe_, init_, session_.sources(), session_.diagnostics());
    }
    return names;
  }

  // The FOE's successor of `from` by `role`, expanding `from` if need be.
  std::optional<foe::StateId> successor(foe::StateId from, kb::RoleId role) {
    if (!foe_.expand(from)) return std::nullopt;
    for (const foe::Edge& edge : foe_.state(from).edges) {
      if (edge.role == role) return edge.target;
    }
    return std::nullopt;
  }

  std::string cannot_take(const std::string& text, const explain::Replay& replay, const explain::Renderer& renderer,
                          kb::RoleId role) {
    const std::size_t last = replay.states().size() - 1;
    const kb::ActionId action = *model_.roles[role].action;
    const explain::Executability why = explain::executability(replay, last, action);
    Diagnostic& d = session_.diagnostics().error(
        fmt::format("{} {}: `{}` cannot be taken in {}", origin, escape_for_terminal(text), model_.role_name(role),
                    renderer.state_name(last)));
    if (why.already_known) {
      d.note(fmt::format("`{}` is known there already, so it is not sensed again",
                         model_.concept_name(model_.actions[action].proposition)));
    } else if (why.blocked.empty()) {
      d.note(fmt::format("no rule concludes ∃ₖ {}", model_.role_name(role)));
    }
    for (const explain::Blocked& blocked : why.blocked) d.note(renderer.sentence(blocked, last), renderer.location(blocked));
    return {};
  }

  pipeline::Session& session_;
  pipeline::Extension& extension_;
  const kb::Model& model_;
  const kb::Expr& init_;
  foe::Foe& foe_;
  bool reported_ = false;
};

}  // namespace

std::string explain_queries(pipeline::Session& session, pipeline::Extension& extension,
                            const std::vector<std::string>& queries, const kb::Expr& init) {
  pipeline::PhaseTimer timer(session, "explain");
  QueryRun run(session, extension, init);
  std::string out;
  for (const std::string& query : queries) {
    std::string answer = run.answer(query);
    if (answer.empty()) continue;
    if (!out.empty()) out += "\n";
    out += answer;
  }
  return out;
}

}  // namespace tino::driver
