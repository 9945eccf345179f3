#include "explain/render.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "frontend/snippet.hpp"

namespace tino::explain {

namespace {

constexpr std::size_t quote_columns = 100;

// Cuts text to `columns` code points, with "..." when it was longer.
std::string cut(std::string_view text, std::size_t columns) {
  std::size_t points = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80 && points++ == columns) {
      return std::string(text.substr(0, i)) + "...";
    }
  }
  return std::string(text);
}

}  // namespace

Renderer::Renderer(const kb::Model& model, const SourceManager& sources, std::vector<std::string> state_names,
                   std::optional<SourceLoc> init_loc)
    : model_(model), sources_(sources), state_names_(std::move(state_names)), init_loc_(init_loc) {}

std::string Renderer::position(const SourceLoc& loc) const {
  const SourceFile& file = sources_.file(loc.file);
  LineColumn lc = file.line_column(loc.begin);
  std::string out = fmt::format("{}:{}:{}", file.path(), lc.line, lc.column);
  if (loc.expansion != 0) out += fmt::format(", with {}", sources_.expansion(loc.expansion).bindings);
  return out;
}

std::string Renderer::quote(const SourceLoc& loc, const std::string& prefix) const {
  const SourceFile& file = sources_.file(loc.file);
  std::uint32_t line = file.line_column(loc.begin).line;
  std::string text = escape_for_terminal(file.line_text(line));
  std::size_t start = text.find_first_not_of(' ');
  text = start == std::string::npos ? std::string() : text.substr(start);
  return fmt::format("{}    {} | {}\n", prefix, line, cut(text, quote_columns));
}

std::string Renderer::names(const std::vector<ConceptId>& concepts) const {
  std::vector<std::string> out;
  for (ConceptId c : concepts) out.push_back(fmt::format("`{}`", model_.concept_name(c)));
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string Renderer::sentence(const Derivation& d) const {
  const std::string head = fmt::format("`{}` in {}", model_.concept_name(d.concept_id), state_name(d.state));
  auto with_rule = [&](std::string text) {
    if (d.rule) {
      const kb::Rule& rule = model_.rules[*d.rule];
      text += rule.origin == kb::RuleOrigin::user ? ", by the rule" : ", by the rule made from";
      if (!d.not_known.empty()) text += fmt::format(" (nothing was known of {})", names(d.not_known));
    }
    return text;
  };
  switch (d.kind) {
    case Derivation::Kind::initial:
      return head + ": the initial state asserts it";
    case Derivation::Kind::told:
      return fmt::format("{}: every `{}` is a `{}`", head, model_.concept_name(*d.source_concept),
                         model_.concept_name(d.concept_id));
    case Derivation::Kind::definition:
      return head + ": its definition holds";
    case Derivation::Kind::rule:
      return with_rule(head + ": concluded");
    case Derivation::Kind::effect: {
      std::string text = fmt::format("{}: effect of `{}` taken in {}", head, model_.role_name(*d.role), state_name(d.state - 1));
      if (d.source_concept) text += fmt::format(", every `{}` has it", model_.concept_name(*d.source_concept));
      return with_rule(text);
    }
    case Derivation::Kind::sensed:
      return fmt::format("{}: sensed, the outcome `{}` taken in {}", head, model_.role_name(*d.role), state_name(d.state - 1));
    case Derivation::Kind::kept: {
      std::vector<std::string> roles;
      for (RoleId r : d.kept_through) roles.push_back(model_.role_name(r));
      const bool sensed = std::any_of(d.kept_through.begin(), d.kept_through.end(),
                                      [&](RoleId r) { return model_.roles[r].polarity != kb::Polarity::none; });
      std::string text = fmt::format("{}: known since {}, kept through {}", head, state_name(d.since), fmt::join(roles, ", "));
      if (d.persistence && sensed) return text + " (by `persist`, and sensing keeps everything known)";
      return text + (d.persistence ? " (by `persist`)" : " (sensing keeps everything known)");
    }
    case Derivation::Kind::carried:
      return head + ": carried in by a nested ∀ of the state before";
    case Derivation::Kind::repeated:
      return head + ": explained above";
  }
  return head;
}

std::optional<SourceLoc> Renderer::location(const Derivation& d) const {
  switch (d.kind) {
    case Derivation::Kind::initial: return init_loc_;
    case Derivation::Kind::told: return model_.concepts[*d.source_concept].loc;
    case Derivation::Kind::definition: return model_.concepts[d.concept_id].loc;
    case Derivation::Kind::rule:
    case Derivation::Kind::sensed: return model_.rules[*d.rule].loc;
    case Derivation::Kind::effect:
      if (d.rule) return model_.rules[*d.rule].loc;
      if (d.source_concept) return model_.concepts[*d.source_concept].loc;
      return std::nullopt;
    case Derivation::Kind::kept:
      if (d.persistence) return model_.persistences[*d.persistence].loc;
      return std::nullopt;
    case Derivation::Kind::carried:
    case Derivation::Kind::repeated: return std::nullopt;
  }
  return std::nullopt;
}

void Renderer::draw(const Derivation& d, const std::string& prefix, bool root, bool last, std::string& out) const {
  const std::string branch = root ? "" : (last ? "└── " : "├── ");
  const std::string below = root ? "" : (last ? "    " : "│   ");
  const std::optional<SourceLoc> loc = location(d);
  out += prefix + branch + sentence(d) + (loc ? fmt::format(" ({})", position(*loc)) : std::string()) + "\n";
  const std::string child_prefix = prefix + below;
  if (loc) out += quote(*loc, child_prefix + (d.premises.empty() ? " " : "│"));
  for (std::size_t i = 0; i < d.premises.size(); ++i) {
    draw(d.premises[i], child_prefix, false, i + 1 == d.premises.size(), out);
  }
}

std::string Renderer::tree(const Derivation& derivation) const {
  std::string out;
  draw(derivation, "", true, true, out);
  return out;
}

std::string Renderer::sentence(const Blocked& b, std::size_t state) const {
  const std::string& s = state_name(state);
  std::string lacks;
  if (!b.missing.empty()) lacks = fmt::format("but {} does not know {}", s, names(b.missing));
  if (!b.known_not_known.empty()) {
    lacks += fmt::format("{}{} knows {}, which the rule tests with notₖ", lacks.empty() ? "but " : ", and ", s,
                         names(b.known_not_known));
  }
  if (lacks.empty()) lacks = fmt::format("but {} does not know its ∀ or ∃ part", s);
  switch (b.kind) {
    case Blocked::Kind::rule: return "the rule, " + lacks;
    case Blocked::Kind::definition: return fmt::format("the definition of `{}`, {}", model_.concept_name(*b.concept_id), lacks);
    case Blocked::Kind::told: return fmt::format("every `{}` is one, but {} does not know `{}`", model_.concept_name(*b.concept_id), s,
                                                 model_.concept_name(*b.concept_id));
    case Blocked::Kind::effect:
      if (model_.rules[*b.rule].origin == kb::RuleOrigin::sensing_effect) {
        return fmt::format("sensing: the outcome `{}` of `{}`", model_.role_name(*b.role),
                           model_.actions[*model_.roles[*b.role].action].name);
      }
      return b.missing.empty() ? fmt::format("an effect of `{}` (in any state where it runs)", model_.role_name(*b.role))
                               : fmt::format("an effect of `{}` from a state that knows {}", model_.role_name(*b.role), names(b.missing));
  }
  return lacks;
}

std::optional<SourceLoc> Renderer::location(const Blocked& b) const {
  if (b.rule) return model_.rules[*b.rule].loc;
  if (b.concept_id) return model_.concepts[*b.concept_id].loc;
  return std::nullopt;
}

std::string Renderer::executability(const Executability& e, std::size_t state) const {
  const kb::Role& role = model_.roles[e.role];
  const kb::Action& action = model_.actions[*role.action];
  const std::string& s = state_name(state);
  std::string out;
  if (e.rule) {
    const SourceLoc& loc = model_.rules[*e.rule].loc;
    std::string head = e.executable ? fmt::format("`{}` is executable in {}", action.name, s)
                                    : fmt::format("`{}` is not sensed in {}: its proposition is known already, although its precondition holds",
                                                  action.name, s);
    out += fmt::format("{}: the rule{} gives ∃ₖ {} ({})\n", head,
                       e.not_known.empty() ? std::string() : fmt::format(" (nothing was known of {})", names(e.not_known)),
                       model_.role_name(e.role), position(loc));
    out += quote(loc, e.premises.empty() ? " " : "│");
    for (std::size_t i = 0; i < e.premises.size(); ++i) draw(e.premises[i], "", false, i + 1 == e.premises.size(), out);
    return out;
  }
  if (e.blocked.empty()) return fmt::format("`{}` is not executable in {}: no rule concludes ∃ₖ {}\n", action.name, s, model_.role_name(e.role));
  out += fmt::format("`{}` is not executable in {}: no rule that concludes ∃ₖ {} fires\n", action.name, s, model_.role_name(e.role));
  for (std::size_t i = 0; i < e.blocked.size(); ++i) {
    const bool last = i + 1 == e.blocked.size();
    const auto loc = location(e.blocked[i]);
    out += fmt::format("{}{}{}\n", last ? "└── " : "├── ", sentence(e.blocked[i], state), loc ? fmt::format(" ({})", position(*loc)) : "");
    if (loc) out += quote(*loc, last ? "     " : "│    ");
  }
  return out;
}

std::string Renderer::absence(const std::vector<Blocked>& candidates, std::size_t state, ConceptId c) const {
  std::string out = fmt::format("{} does not know `{}`", state_name(state), model_.concept_name(c));
  if (candidates.empty()) return out + ": nothing in the KB concludes it (no assertion, rule, definition or effect)\n";
  out += "; what could conclude it:\n";
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const bool last = i + 1 == candidates.size();
    const auto loc = location(candidates[i]);
    out += fmt::format("{}{}{}\n", last ? "└── " : "├── ", sentence(candidates[i], state), loc ? fmt::format(" ({})", position(*loc)) : "");
    if (loc) out += quote(*loc, last ? "     " : "│    ");
  }
  return out;
}

}  // namespace tino::explain
