#include "foe/foe_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <deque>
#include <nlohmann/json.hpp>

namespace tino::foe {
namespace {

using json = nlohmann::json;

// A value that does not fit the schema, at its JSON pointer. Thrown inside
// the reader only; read_foe_json turns it into one diagnostic.
struct SchemaError {
  std::string pointer;
  std::string message;
};

std::string pointer_of(std::string_view parent, std::string_view key) { return fmt::format("{}/{}", parent, key); }
std::string pointer_of(std::string_view parent, std::size_t index) { return fmt::format("{}/{}", parent, index); }

const json& member(const json& object, std::string_view parent, const char* key) {
  auto it = object.find(key);
  if (it == object.end()) throw SchemaError{std::string(parent), fmt::format("missing member `{}`", key)};
  return *it;
}

const json& array_member(const json& object, std::string_view parent, const char* key) {
  const json& value = member(object, parent, key);
  if (!value.is_array()) throw SchemaError{pointer_of(parent, key), "expected an array"};
  return value;
}

std::uint64_t unsigned_member(const json& object, std::string_view parent, const char* key) {
  const json& value = member(object, parent, key);
  if (!value.is_number_unsigned()) throw SchemaError{pointer_of(parent, key), "expected a non-negative integer"};
  return value.get<std::uint64_t>();
}

const std::string& string_at(const json& value, const std::string& pointer) {
  if (!value.is_string()) throw SchemaError{pointer, "expected a string"};
  return value.get_ref<const std::string&>();
}

class Reader {
 public:
  explicit Reader(reasoner::Reasoner& reasoner) : reasoner_(reasoner), model_(reasoner.model()) {}

  std::vector<State> read(const json& doc) {
    if (!doc.is_object()) throw SchemaError{"", "expected an object (the FOE JSON that `tinoc --json` writes)"};
    if (!member(doc, "", "format").is_string() || doc["format"] != "tino-foe") {
      throw SchemaError{"/format", "expected \"tino-foe\""};
    }
    if (unsigned_member(doc, "", "version") != 1) throw SchemaError{"/version", "only version 1 is known"};
    if (unsigned_member(doc, "", "init") != 0) throw SchemaError{"/init", "the initial state must be state 0"};
    const json& states = array_member(doc, "", "states");
    if (states.empty()) throw SchemaError{"/states", "an FOE has at least its initial state"};
    std::vector<State> out;
    out.reserve(states.size());
    for (std::size_t i = 0; i < states.size(); ++i) out.push_back(read_state(states[i], pointer_of("/states", i), i));
    read_edges(array_member(doc, "", "edges"), out);
    number_first_paths(out);
    return out;
  }

 private:
  State read_state(const json& entry, const std::string& at, std::size_t index) {
    if (!entry.is_object()) throw SchemaError{at, "expected a state object"};
    if (unsigned_member(entry, at, "id") != index) {
      throw SchemaError{pointer_of(at, "id"), fmt::format("expected {}: states are listed in order of their ids", index)};
    }
    reasoner::NormalForm seed;
    const json& known = array_member(entry, at, "known");
    for (std::size_t k = 0; k < known.size(); ++k) {
      std::string where = pointer_of(pointer_of(at, "known"), k);
      const std::string& name = string_at(known[k], where);
      auto concept_id = model_.find_concept(name);
      if (!concept_id) throw SchemaError{where, fmt::format("unknown concept `{}`: the FOE is not of this KB", name)};
      seed.atoms.push_back(*concept_id);
    }
    std::sort(seed.atoms.begin(), seed.atoms.end());
    seed.atoms.erase(std::unique(seed.atoms.begin(), seed.atoms.end()), seed.atoms.end());
    std::vector<kb::RoleId> executable;
    const json& roles = array_member(entry, at, "executable");
    for (std::size_t k = 0; k < roles.size(); ++k) {
      executable.push_back(action_role(roles[k], pointer_of(pointer_of(at, "executable"), k)));
    }
    std::sort(executable.begin(), executable.end());
    const json& expanded = member(entry, at, "expanded");
    if (!expanded.is_boolean()) throw SchemaError{pointer_of(at, "expanded"), "expected true or false"};

    // The KB decides what a state knows: the saved concepts must be closed
    // under it, and enable the saved actions.
    std::vector<kb::ConceptId> saved_atoms = seed.atoms;
    reasoner::Knowledge knowledge = reasoner_.close_state(std::move(seed));
    if (knowledge.clash) throw SchemaError{pointer_of(at, "known"), "these concepts are inconsistent under the KB"};
    const std::vector<kb::ConceptId>& closed = reasoner_.store().get(knowledge.description).atoms;
    if (closed != saved_atoms) {
      auto missing = std::find_if(closed.begin(), closed.end(), [&](kb::ConceptId c) {
        return !std::binary_search(saved_atoms.begin(), saved_atoms.end(), c);
      });
      throw SchemaError{pointer_of(at, "known"),
                        missing != closed.end()
                            ? fmt::format("the KB concludes `{}` here, which the saved state does not know: the FOE is not of this KB",
                                          model_.concept_name(*missing))
                            : "the saved state knows more than the KB concludes: the FOE is not of this KB"};
    }
    if (knowledge.executable != executable) {
      throw SchemaError{pointer_of(at, "executable"), "the KB enables other actions in this state: the FOE is not of this KB"};
    }
    State state;
    state.knowledge = std::move(knowledge);
    state.expanded = expanded.get<bool>();
    return state;
  }

  kb::RoleId action_role(const json& value, const std::string& where) {
    const std::string& name = string_at(value, where);
    auto role = model_.role_by_name.find(name);
    if (role == model_.role_by_name.end() || !model_.roles[role->second].is_action()) {
      throw SchemaError{where, fmt::format("unknown action `{}`: the FOE is not of this KB", name)};
    }
    return role->second;
  }

  void read_edges(const json& edges, std::vector<State>& states) {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const std::string at = pointer_of("/edges", i);
      const json& edge = edges[i];
      if (!edge.is_object()) throw SchemaError{at, "expected an edge object"};
      std::uint64_t from = unsigned_member(edge, at, "from");
      std::uint64_t to = unsigned_member(edge, at, "to");
      for (auto [end, key] : {std::pair{from, "from"}, std::pair{to, "to"}}) {
        if (end >= states.size()) {
          throw SchemaError{pointer_of(at, key), fmt::format("no state {} (the FOE has {})", end, states.size())};
        }
      }
      if (!states[from].expanded) throw SchemaError{at, fmt::format("state {} has edges but is not expanded", from)};
      kb::RoleId role = action_role(member(edge, at, "role"), pointer_of(at, "role"));
      states[from].edges.push_back({role, static_cast<StateId>(to)});
    }
    // An expanded state's edges are in role order, one per role, and they
    // are the roles Foe::expand makes: every executable moving action, both
    // outcomes of every executable sensing of a proposition not known yet.
    for (StateId id = 0; id < states.size(); ++id) {
      auto& out = states[id].edges;
      std::sort(out.begin(), out.end(), [](const Edge& a, const Edge& b) { return a.role < b.role; });
      auto twice = std::adjacent_find(out.begin(), out.end(), [](const Edge& a, const Edge& b) { return a.role == b.role; });
      if (twice != out.end()) {
        throw SchemaError{"/edges", fmt::format("state {} has two `{}` edges", id, model_.role_name(twice->role))};
      }
      if (!states[id].expanded) continue;
      std::vector<kb::RoleId> saved;
      for (const Edge& edge : out) saved.push_back(edge.role);
      if (saved != expansion_roles(states[id].knowledge)) {
        throw SchemaError{"/edges", fmt::format("the edges of state {} are not the actions executable in it", id)};
      }
    }
  }

  std::vector<kb::RoleId> expansion_roles(const reasoner::Knowledge& knowledge) const {
    const reasoner::NormalForm& known = reasoner_.store().get(knowledge.description);
    std::vector<kb::RoleId> roles;
    for (kb::RoleId role : knowledge.executable) {
      const kb::Role& r = model_.roles[role];
      if (r.polarity == kb::Polarity::none) {
        roles.push_back(role);
        continue;
      }
      const kb::Action& action = model_.actions[*r.action];
      if (known.contains(action.proposition) || known.contains(action.negation)) continue;
      roles.push_back(action.role);
      roles.push_back(action.negative_role);
    }
    std::sort(roles.begin(), roles.end());
    roles.erase(std::unique(roles.begin(), roles.end()), roles.end());
    return roles;
  }

  // parent, via and depth: the first path from init, breadth first, as
  // path_to() and clash reports expect.
  static void number_first_paths(std::vector<State>& states) {
    std::vector<bool> seen(states.size(), false);
    std::deque<StateId> queue{0};
    seen[0] = true;
    while (!queue.empty()) {
      StateId id = queue.front();
      queue.pop_front();
      for (const Edge& edge : states[id].edges) {
        if (seen[edge.target]) continue;
        seen[edge.target] = true;
        states[edge.target].parent = id;
        states[edge.target].via = edge.role;
        states[edge.target].depth = states[id].depth + 1;
        queue.push_back(edge.target);
      }
    }
  }

  reasoner::Reasoner& reasoner_;
  const kb::Model& model_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse
// error at line 3, column 5: " prefix (the diagnostic's location says it).
std::string parse_error_text(const json::parse_error& error) {
  std::string_view what = error.what();
  auto colon = what.find(": ");
  return std::string(colon == std::string_view::npos ? what : what.substr(colon + 2));
}

// nlohmann points at the last byte it read: the end of the token that made
// parsing fail. The span covers that token (a string, a number or a literal).
SourceLoc error_span(FileId file, std::string_view text, std::size_t byte) {
  std::size_t last = std::min(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t first = last;
  if (last < text.size() && text[last] == '"') {
    while (first > 0 && !(text[first - 1] == '"' && (first < 2 || text[first - 2] != '\\'))) --first;
    if (first > 0) --first;  // the opening quote
  } else {
    auto in_token = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'; };
    while (last < text.size() && in_token(text[last]) && first > 0 && in_token(text[first - 1])) --first;
  }
  auto end = std::min(last + 1, text.size());
  return SourceLoc{file, static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(end), 0};
}

}  // namespace

std::unique_ptr<Foe> read_foe_json(FileId file, const SourceManager& sources, DiagnosticEngine& diagnostics,
                                   reasoner::Reasoner& reasoner) {
  const SourceFile& source = sources.file(file);
  std::string_view text = source.text();
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& error) {
    diagnostics.error(fmt::format("the FOE file is not valid JSON: {}", parse_error_text(error)),
                      error_span(file, text, error.byte));
    return nullptr;
  }
  try {
    return std::make_unique<Foe>(reasoner, Reader(reasoner).read(doc));
  } catch (const SchemaError& error) {
    diagnostics.error(fmt::format("in the FOE file `{}`, at `{}`: {}", source.path(),
                                  error.pointer.empty() ? "/" : error.pointer, error.message));
    return nullptr;
  }
}

}  // namespace tino::foe
