#include "foe/foe_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace tino::foe {
namespace {

std::string dot_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

bool knows_goal(Foe& foe, StateId id, const OutputOptions& options) {
  return options.goal && foe.reasoner().knows(foe.state(id).knowledge, *options.goal);
}

}  // namespace

std::vector<std::string> most_specific_names(Foe& foe, StateId id) {
  reasoner::Reasoner& reasoner = foe.reasoner();
  const auto& atoms = reasoner.store().get(foe.state(id).knowledge.description).atoms;
  std::vector<std::string> names;
  for (kb::ConceptId c : reasoner.most_specific(atoms)) names.push_back(reasoner.model().concept_name(c));
  return names;
}

std::string to_dot(Foe& foe, const OutputOptions& options) {
  const kb::Model& model = foe.reasoner().model();
  std::string out = fmt::format("// FOE of {} ({} states, {} edges)\n", options.kb_path, foe.size(), foe.edge_count());
  if (options.goal) out += fmt::format("// goal: {}\n", options.goal_text);
  out += "digraph FOE {\n  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n"
         "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (StateId id = 0; id < foe.size(); ++id) {
    std::vector<std::string> names = most_specific_names(foe, id);
    std::string label = fmt::format("{}\\n{}", Foe::state_name(id), dot_escape(fmt::format("{}", fmt::join(names, "\n"))));
    // fmt::join put real newlines in; DOT wants \n escapes.
    std::string escaped;
    for (char c : label) escaped += c == '\n' ? std::string("\\n") : std::string(1, c);
    std::string attributes = fmt::format("label=\"{}\"", escaped);
    if (id == 0) attributes += ", peripheries=2";
    if (knows_goal(foe, id, options)) attributes += ", style=\"rounded,filled\", fillcolor=\"palegreen\"";
    if (!foe.state(id).expanded) attributes += ", color=\"gray\"";
    out += fmt::format("  {} [{}];\n", Foe::state_name(id), attributes);
  }
  for (StateId id = 0; id < foe.size(); ++id) {
    for (const Edge& edge : foe.state(id).edges) {
      out += fmt::format("  {} -> {} [label=\"{}\"];\n", Foe::state_name(id), Foe::state_name(edge.target),
                         dot_escape(model.role_name(edge.role)));
    }
  }
  out += "}\n";
  return out;
}

std::string to_json(Foe& foe, const OutputOptions& options) {
  const kb::Model& model = foe.reasoner().model();
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  nlohmann::ordered_json edges = nlohmann::ordered_json::array();
  for (StateId id = 0; id < foe.size(); ++id) {
    const State& state = foe.state(id);
    nlohmann::ordered_json known = nlohmann::ordered_json::array();
    for (kb::ConceptId c : foe.reasoner().store().get(state.knowledge.description).atoms) known.push_back(model.concept_name(c));
    nlohmann::ordered_json executable = nlohmann::ordered_json::array();
    for (kb::RoleId r : state.knowledge.executable) executable.push_back(model.role_name(r));
    nlohmann::ordered_json entry = {{"id", id},
                                    {"name", Foe::state_name(id)},
                                    {"most_specific", most_specific_names(foe, id)},
                                    {"known", std::move(known)},
                                    {"executable", std::move(executable)},
                                    {"expanded", state.expanded}};
    if (options.goal) entry["knows_goal"] = knows_goal(foe, id, options);
    states.push_back(std::move(entry));
    for (const Edge& edge : state.edges) {
      const kb::Role& role = model.roles[edge.role];
      nlohmann::ordered_json e = {{"from", id}, {"to", edge.target}, {"role", role.name},
                                  {"action", model.actions[*role.action].name}};
      e["outcome"] = role.polarity == kb::Polarity::positive   ? nlohmann::ordered_json("+")
                     : role.polarity == kb::Polarity::negative ? nlohmann::ordered_json("-")
                                                               : nlohmann::ordered_json(nullptr);
      edges.push_back(std::move(e));
    }
  }
  nlohmann::ordered_json doc = {{"format", "tino-foe"}, {"version", 1}, {"kb", options.kb_path}};
  if (options.goal) doc["goal"] = options.goal_text;
  doc["init"] = 0;
  doc["states"] = std::move(states);
  doc["edges"] = std::move(edges);
  return doc.dump(2) + "\n";
}

}  // namespace tino::foe
