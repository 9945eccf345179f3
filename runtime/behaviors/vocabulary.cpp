#include "behaviors/vocabulary.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace tino::behaviors {

namespace {

constexpr std::string_view kind_names[] = {"corridor", "door", "room", "place", "none"};

bool is_identifier(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// "a door or a corridor"
std::string kinds_phrase(const std::vector<ArtifactKind>& kinds) {
  std::vector<std::string> words;
  for (ArtifactKind kind : kinds) words.push_back(kind == ArtifactKind::none ? "a word" : fmt::format("a {}", to_string(kind)));
  return fmt::format("{}", fmt::join(words, " or "));
}

// "door or corridor", for "the map has no door or corridor named ..."
std::string kinds_noun(const std::vector<ArtifactKind>& kinds) {
  std::vector<std::string> words;
  for (ArtifactKind kind : kinds) words.emplace_back(kind == ArtifactKind::place ? "room or corridor" : to_string(kind));
  return fmt::format("{}", fmt::join(words, " or "));
}

// What the map has under a name: the artifact kinds it answers to, in the
// order a declaration lists them.
std::vector<ArtifactKind> kinds_in_map(const map::Map& map, std::string_view name) {
  std::vector<ArtifactKind> kinds;
  if (map.find_corridor(name)) kinds.insert(kinds.end(), {ArtifactKind::corridor, ArtifactKind::place});
  if (map.find_room(name)) kinds.insert(kinds.end(), {ArtifactKind::room, ArtifactKind::place});
  if (map.find_door(name)) kinds.push_back(ArtifactKind::door);
  return kinds;
}

// "FollowCorridor(corridor: a corridor, to: a door or a corridor)"
std::string signature(const BehaviorDeclaration& declaration) {
  std::vector<std::string> parts;
  for (const Parameter& p : declaration.parameters) parts.push_back(fmt::format("{}: {}", p.name, kinds_phrase(p.kinds)));
  return fmt::format("{}({})", declaration.name, fmt::join(parts, ", "));
}

}  // namespace

std::string_view to_string(ArtifactKind kind) { return kind_names[static_cast<int>(kind)]; }

std::optional<ArtifactKind> artifact_kind_named(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kind_names); ++i)
    if (kind_names[i] == name) return static_cast<ArtifactKind>(i);
  return std::nullopt;
}

Vocabulary::Vocabulary(std::string name) : name_(std::move(name)) {}

void Vocabulary::add(BehaviorDeclaration declaration, BehaviorFactory factory) {
  const std::string name = declaration.name;
  if (!is_identifier(name)) throw std::invalid_argument(fmt::format("`{}` is not a behavior name (letters, digits, _)", name));
  if (!factory) throw std::invalid_argument(fmt::format("behavior `{}` has no factory", name));
  for (const Parameter& p : declaration.parameters)
    if (p.kinds.empty()) throw std::invalid_argument(fmt::format("parameter `{}` of `{}` accepts no kind of artifact", p.name, name));
  if (const auto found = entries_.find(name); found != entries_.end())
    throw std::invalid_argument(fmt::format("behavior `{}` is registered twice (by the {} vocabulary and by the {} vocabulary)",
                                            name, found->second.registered_by, name_));
  entries_.emplace(name, Entry{std::move(declaration), std::move(factory), name_});
}

void Vocabulary::merge(const Vocabulary& other) {
  for (const auto& [name, entry] : other.entries_)
    if (const auto found = entries_.find(name); found != entries_.end())
      throw std::invalid_argument(fmt::format("behavior `{}` is registered twice (by the {} vocabulary and by the {} vocabulary)",
                                              name, found->second.registered_by, entry.registered_by));
  for (const auto& [name, entry] : other.entries_) entries_.emplace(name, entry);
}

const BehaviorDeclaration* Vocabulary::find(std::string_view behavior) const {
  const auto found = entries_.find(behavior);
  return found == entries_.end() ? nullptr : &found->second.declaration;
}

std::vector<std::string> Vocabulary::names() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : entries_) names.push_back(name);
  return names;
}

std::vector<BehaviorDeclaration> Vocabulary::declarations() const {
  std::vector<BehaviorDeclaration> declarations;
  for (const auto& [name, entry] : entries_) declarations.push_back(entry.declaration);
  return declarations;
}

std::vector<Argument> Vocabulary::check(const activity::BehaviorRequest& request, const map::Map& map) const {
  const activity::Behavior& behavior = request.behavior;
  const BehaviorDeclaration* declaration = find(behavior.name);
  if (!declaration)
    throw std::invalid_argument(
        fmt::format("no behavior named `{}` in the vocabulary (known: {})", behavior.name, fmt::join(names(), ", ")));
  const auto& parameters = declaration->parameters;
  if (behavior.artifacts.size() != parameters.size())
    throw std::invalid_argument(fmt::format("{} takes {} artifact{}, not {}", signature(*declaration), parameters.size(),
                                            parameters.size() == 1 ? "" : "s", describe(behavior)));
  if (request.proposition && !declaration->senses)
    throw std::invalid_argument(fmt::format("{} senses nothing (asked for `{}`)", describe(behavior), *request.proposition));

  std::vector<Argument> arguments;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const Parameter& parameter = parameters[i];
    const std::string& artifact = behavior.artifacts[i];
    const auto& accepted = parameter.kinds;
    if (std::find(accepted.begin(), accepted.end(), ArtifactKind::none) != accepted.end()) {
      arguments.push_back({artifact, ArtifactKind::none});
      continue;
    }
    const std::vector<ArtifactKind> found = kinds_in_map(map, artifact);
    const auto match = std::find_first_of(accepted.begin(), accepted.end(), found.begin(), found.end());
    if (match != accepted.end()) {
      arguments.push_back({artifact, *match});
      continue;
    }
    if (found.empty())
      throw std::invalid_argument(
          fmt::format("{}: the map has no {} named `{}`", describe(behavior), kinds_noun(accepted), artifact));
    throw std::invalid_argument(fmt::format("{}: `{}` is a {} in the map, but `{}` takes {}", describe(behavior), artifact,
                                            to_string(found.front()), parameter.name, kinds_phrase(accepted)));
  }
  return arguments;
}

std::unique_ptr<executor::RunningBehavior> Vocabulary::make(const activity::BehaviorRequest& request,
                                                            const BehaviorContext& context) const {
  const std::vector<Argument> arguments = check(request, context.map());
  auto running = entries_.find(request.behavior.name)->second.factory(context, arguments);
  if (!running) throw std::logic_error(fmt::format("the factory of `{}` made nothing", request.behavior.name));
  return running;
}

std::string Vocabulary::manifest() const {
  nlohmann::ordered_json behaviors = nlohmann::ordered_json::array();
  for (const auto& [name, entry] : entries_) {
    const BehaviorDeclaration& d = entry.declaration;
    nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
    for (const Parameter& p : d.parameters) {
      nlohmann::ordered_json kinds = nlohmann::ordered_json::array();
      for (ArtifactKind kind : p.kinds) kinds.push_back(std::string(to_string(kind)));
      parameters.push_back({{"name", p.name}, {"kinds", kinds}});
    }
    behaviors.push_back({{"name", d.name}, {"parameters", parameters}, {"senses", d.senses}, {"description", d.description}});
  }
  const nlohmann::ordered_json manifest = {{"tino_vocabulary", 1}, {"name", name_}, {"behaviors", behaviors}};
  return manifest.dump(2) + "\n";
}

VocabularyCatalogue::VocabularyCatalogue(const Vocabulary& vocabulary, const Lps& lps, FuzzyBlender& blender,
                                         BehaviorTuning tuning)
    : vocabulary_(vocabulary), tuning_(tuning), context_{lps, blender, gripper_, tuning_} {}

std::unique_ptr<executor::RunningBehavior> VocabularyCatalogue::make(const activity::BehaviorRequest& request) {
  return vocabulary_.make(request, context_);
}

}  // namespace tino::behaviors
