#include "explain/query.hpp"

#include <fmt/format.h>

#include <charconv>

#include "frontend/diagnostics.hpp"
#include "frontend/snippet.hpp"

namespace tino::explain {

namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::optional<std::uint32_t> state_number(const std::string& text) {
  if (text == "init") return 0;
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == 's') digits.remove_prefix(1);
  if (digits.empty()) return std::nullopt;
  std::uint32_t value = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

// `⁺`/`⁻` as the ASCII spelling the model's role names use.
std::string ascii_outcome(std::string name) {
  for (auto [from, to] : {std::pair<std::string_view, std::string_view>{"⁺", "+"}, {"⁻", "-"}}) {
    if (name.size() >= from.size() && name.compare(name.size() - from.size(), from.size(), from) == 0) {
      name.replace(name.size() - from.size(), from.size(), to);
    }
  }
  return name;
}

}  // namespace

std::optional<Query> parse_query(std::string_view text, QueryError& error) {
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos) {
    error = {fmt::format("`{}` names no state: expected STATE:CONCEPT or STATE:ACTION", escape_for_terminal(text)),
             "write `s14:OpenDoor8` (a state of the FOE) or `FollowC1ToD4,SenseOpenDoor4+:Room12` (the actions from init)"};
    return std::nullopt;
  }
  Query query;
  query.target = trim(text.substr(colon + 1));
  if (query.target.empty()) {
    error = {fmt::format("`{}` names nothing to explain after the `:`", escape_for_terminal(text)),
             "name a concept or an action: `s14:OpenDoor8`, `s3:EnterD4`"};
    return std::nullopt;
  }
  const std::string state = trim(text.substr(0, colon));
  if (auto number = state_number(state); number && state.find(',') == std::string::npos) {
    query.state_number = number;
    return query;
  }
  std::string_view rest = state;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    std::string step = trim(rest.substr(0, comma));
    if (step.empty()) {
      error = {fmt::format("`{}` has an empty step in its path", escape_for_terminal(text)),
               "separate the actions with single commas: `FollowC1ToD4,SenseOpenDoor4+`"};
      return std::nullopt;
    }
    query.path.push_back(std::move(step));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
    if (rest.empty()) {
      error = {fmt::format("`{}` ends its path with a comma", escape_for_terminal(text)), ""};
      return std::nullopt;
    }
  }
  return query;
}

std::optional<kb::RoleId> resolve_path_step(const kb::Model& model, const std::string& name, QueryError& error) {
  const std::string ascii = ascii_outcome(name);
  if (auto role = model.find_role(ascii); role && model.roles[*role].is_action()) return role;
  if (auto action = model.action_by_name.find(ascii); action != model.action_by_name.end()) {
    const kb::Action& a = model.actions[action->second];
    error = {fmt::format("`{}` is a sensing action: a path names its outcome", escape_for_terminal(name)),
             fmt::format("write `{}+` (it senses `{}`) or `{}-` (`{}`)", a.name, model.concept_name(a.proposition), a.name,
                         model.concept_name(a.negation))};
    return std::nullopt;
  }
  std::vector<std::string> candidates;
  for (const kb::Role& role : model.roles) {
    if (role.is_action()) candidates.push_back(role.name);
  }
  error = {fmt::format("unknown action `{}` in the path", escape_for_terminal(name)), ""};
  if (auto close = closest_name(ascii, candidates)) error.help = fmt::format("did you mean `{}`?", *close);
  return std::nullopt;
}

}  // namespace tino::explain
