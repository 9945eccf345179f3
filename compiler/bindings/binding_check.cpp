#include "bindings/binding_check.hpp"

#include <fmt/format.h>

#include "bindings/vocabulary_loader.hpp"

namespace tino::bindings {

namespace {

// What the map knows `name` as, if anything.
std::optional<ArtifactKind> kind_in_map(const map::Map& map, std::string_view name) {
  if (map.find_corridor(name)) return ArtifactKind::corridor;
  if (map.find_door(name)) return ArtifactKind::door;
  if (map.find_room(name)) return ArtifactKind::room;
  return std::nullopt;
}

std::string_view article_kind(ArtifactKind kind) {
  switch (kind) {
    case ArtifactKind::corridor:
      return "a corridor";
    case ArtifactKind::door:
      return "a door";
    case ArtifactKind::room:
      return "a room";
    default:
      return "something else";
  }
}

std::string arguments(std::size_t n) { return fmt::format("{} argument{}", n, n == 1 ? "" : "s"); }

class Checker {
 public:
  Checker(const Vocabulary& vocabulary, const LocatedMap* map, const SourceManager& sources,
          DiagnosticEngine& diagnostics)
      : vocabulary_(vocabulary), map_(map), sources_(sources), diagnostics_(diagnostics) {}

  void check(const ast::Identifier& action, bool sensing, const std::optional<ast::Binding>& binding) {
    if (!binding) {
      check_unbound(action, sensing);
      return;
    }
    const BehaviorSpec* behavior = vocabulary_.find(binding->behavior.text);
    if (!behavior) {
      unknown_behavior(binding->behavior);
      return;
    }
    check_senses(action, sensing, *behavior, binding->behavior.loc);
    if (binding->arguments.size() != behavior->parameters.size()) {
      diagnostics_
          .error(
              fmt::format("`{}` takes {}, but {} given", behavior->name, arguments(behavior->parameters.size()),
                          binding->arguments.size() == 1 ? "1 is" : fmt::format("{} are", binding->arguments.size())),
              binding->loc)
          .note(declared_in(*behavior));
      return;
    }
    if (!map_) return;
    for (std::size_t i = 0; i < behavior->parameters.size(); ++i)
      check_artifact(*behavior, behavior->parameters[i], binding->arguments[i]);
  }

 private:
  static std::string declared_in(const BehaviorSpec& behavior) {
    return fmt::format("`{}` is declared in {}", behavior.signature(), behavior.manifest);
  }

  void unknown_behavior(const ast::Identifier& name) {
    Diagnostic& d = diagnostics_.error(fmt::format("unknown behavior `{}`", name.text), name.loc);
    if (auto close = closest_name(name.text, vocabulary_.names()))
      d.help(fmt::format("did you mean `{}`?", *close));
    d.note(fmt::format("the behaviors are those of {}; a behavior of your own needs a manifest "
                                   "given with --vocabulary",
                                   fmt::join(vocabulary_.manifests(), ", ")));
  }

  void check_senses(const ast::Identifier& action, bool sensing, const BehaviorSpec& behavior, SourceLoc loc) {
    if (sensing == behavior.senses) return;
    if (!sensing) {
      diagnostics_
          .error(fmt::format("moving action `{}` is bound to `{}`, which is a sensing behavior", action.text,
                             behavior.name),
                 loc)
          .help(fmt::format("declare it `sensing {} senses S / NotS = {}(...)`, or bind it to a "
                                        "behavior that moves",
                                        action.text, behavior.name));
      return;
    }
    Diagnostic& d = diagnostics_.error(
        fmt::format("sensing action `{}` is bound to `{}`, which senses nothing", action.text, behavior.name), loc);
    const std::vector<std::string> sensing_behaviors = vocabulary_.sensing_names();
    if (auto close = closest_name(behavior.name, sensing_behaviors))
      d.help(fmt::format("did you mean `{}`?", *close));
    else if (!sensing_behaviors.empty())
      d.note(fmt::format("the behaviors that sense are {}", fmt::join(sensing_behaviors, ", ")));
  }

  void check_unbound(const ast::Identifier& action, bool sensing) {
    const BehaviorSpec* behavior = vocabulary_.find(action.text);
    if (!behavior) {
      diagnostics_
          .warning(fmt::format("action `{}` has no binding, and no vocabulary has a behavior `{}`", action.text,
                               action.text),
                   action.loc)
          .note(fmt::format("the generated code asks the runtime for the behavior `{}` with no "
                                        "artifacts; bind the action (`= Behavior(...)`) or declare `{}` in a "
                                        "manifest given with --vocabulary",
                                        action.text, action.text));
      return;
    }
    // The runtime will make `Name()`: check it as that binding.
    check_senses(action, sensing, *behavior, action.loc);
    if (!behavior->parameters.empty()) {
      diagnostics_
          .error(fmt::format("action `{}` has no binding, so it runs the behavior `{}` with no arguments, but `{}` "
                             "takes {}",
                             action.text, behavior->name, behavior->name, arguments(behavior->parameters.size())),
                 action.loc)
          .note(declared_in(*behavior));
    }
  }

  void check_artifact(const BehaviorSpec& behavior, const Parameter& parameter, const ast::Identifier& argument) {
    if (parameter.only_plain_words()) return;
    const auto found = kind_in_map(map_->map, argument.text);
    const std::string wanted =
        fmt::format("parameter `{}` of `{}` takes {}", parameter.name, behavior.name, describe_kinds(parameter.kinds));
    if (!found) {
      if (parameter.accepts(ArtifactKind::none)) return;  // a plain word is fine here
      Diagnostic& d =
          diagnostics_.error(fmt::format("`{}` is not in the map {}", argument.text, map_->path), argument.loc);
      if (auto close = closest_name(argument.text, map_names(parameter)))
        d.help(fmt::format("did you mean `{}`?", *close));
      d.note(wanted);
      return;
    }
    if (parameter.accepts(*found)) return;
    Diagnostic& d = diagnostics_.error(
        fmt::format("`{}` is {} in the map, but {}", argument.text, article_kind(*found), wanted), argument.loc);
    d.note(fmt::format("`{}` is defined here", argument.text), map_->object_loc(sources_, argument.text));
    if (auto close = closest_name(argument.text, map_names(parameter)))
      d.help(fmt::format("did you mean `{}`?", *close));
  }

  // The map's objects the parameter accepts, for did-you-mean.
  std::vector<std::string> map_names(const Parameter& parameter) const {
    std::vector<std::string> out;
    const map::Map& map = map_->map;
    if (parameter.accepts(ArtifactKind::corridor))
      for (const auto& c : map.corridors) out.push_back(c.name);
    if (parameter.accepts(ArtifactKind::door))
      for (const auto& d : map.doors) out.push_back(d.name);
    if (parameter.accepts(ArtifactKind::room))
      for (const auto& r : map.rooms) out.push_back(r.name);
    return out;
  }

  const Vocabulary& vocabulary_;
  const LocatedMap* map_;
  const SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
};

}  // namespace

bool check_bindings(const ast::KnowledgeBase& kb, const Vocabulary& vocabulary, const LocatedMap* map,
                    const SourceManager& sources, DiagnosticEngine& diagnostics) {
  const std::size_t errors_before = diagnostics.error_count();
  Checker checker(vocabulary, map, sources, diagnostics);
  for (const ast::Statement& statement : kb.statements) {
    if (const auto* moving = boost::get<ast::MovingAction>(&statement.get()))
      checker.check(moving->name, false, moving->binding);
    else if (const auto* sensing = boost::get<ast::SensingAction>(&statement.get()))
      checker.check(sensing->name, true, sensing->binding);
  }
  return diagnostics.error_count() == errors_before;
}

bool check_kb_bindings(const ast::KnowledgeBase& kb, const BindingInputs& inputs, SourceManager& sources,
                       DiagnosticEngine& diagnostics) {
  const auto vocabulary = load_vocabulary(inputs.vocabulary_paths, sources, diagnostics);
  std::optional<LocatedMap> map;
  if (!inputs.map_path.empty()) map = load_located_map(inputs.map_path, sources, diagnostics);
  if (!vocabulary || (!inputs.map_path.empty() && !map)) return false;
  return check_bindings(kb, *vocabulary, map ? &*map : nullptr, sources, diagnostics);
}

}  // namespace tino::bindings
