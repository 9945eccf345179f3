#include "bindings/vocabulary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>
#include <set>

namespace tino::bindings {

namespace {

using nlohmann::json;

constexpr std::array kind_names{
    std::pair{ArtifactKind::corridor, std::string_view("corridor")},
    std::pair{ArtifactKind::door, std::string_view("door")}, std::pair{ArtifactKind::room, std::string_view("room")},
    std::pair{ArtifactKind::place, std::string_view("place")}, std::pair{ArtifactKind::none, std::string_view("none")}};

bool is_kb_name(std::string_view text) {
  const auto start = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (text.empty() || !start(text.front())) return false;
  return std::all_of(text.begin(), text.end(), [&](char c) { return start(c) || (c >= '0' && c <= '9'); });
}

// Reads one manifest's JSON value, with the text kept so that an error can
// point at the string it is about (nlohmann's DOM keeps no positions).
class ManifestReader {
 public:
  ManifestReader(std::string_view text, std::string path) : text_(text) { manifest_.path = std::move(path); }

  Manifest read() {
    json root;
    try {
      root = json::parse(text_);
    } catch (const json::parse_error& error) {
      // nlohmann's message starts with its own "[json.exception.parse_error.101] parse error at line 1, column 2: ".
      std::string what = error.what();
      const auto colon = what.find(": ", what.find("parse error"));
      throw VocabularyError(fmt::format("invalid JSON: {}", colon == std::string::npos ? what : what.substr(colon + 2)),
                            error.byte > 0 ? error.byte - 1 : 0);
    }
    if (!root.is_object()) fail("a vocabulary manifest is a JSON object");
    expect_keys(root, "the manifest", {"tino_vocabulary", "name", "behaviors"}, {});
    const json& version = root.at("tino_vocabulary");
    if (!version.is_number_integer() || version.get<long long>() != 1)
      fail(fmt::format("`tino_vocabulary` is {}, but tinoc reads version 1", version.dump()));
    manifest_.name = string_field(root, "name", "the manifest");
    const json& behaviors = root.at("behaviors");
    if (!behaviors.is_array()) fail("`behaviors` must be an array");
    std::set<std::string> seen;
    for (const json& entry : behaviors) {
      BehaviorSpec behavior = read_behavior(entry);
      if (!seen.insert(behavior.name).second)
        fail(fmt::format("behavior `{}` is declared twice in this manifest", behavior.name),
             second_occurrence(behavior.name));
      manifest_.behaviors.push_back(std::move(behavior));
    }
    return std::move(manifest_);
  }

 private:
  [[noreturn]] void fail(std::string message, std::optional<std::size_t> offset = std::nullopt) const {
    throw VocabularyError(std::move(message), offset ? offset : last_located_);
  }

  // The first occurrence of `"value"` at or after the last located string:
  // good enough to put a caret under a name in a manifest.
  std::optional<std::size_t> locate(std::string_view value) {
    const std::string quoted = json(std::string(value)).dump();
    auto at = text_.find(quoted, last_located_.value_or(0));
    if (at == std::string_view::npos) at = text_.find(quoted);
    if (at == std::string_view::npos) return last_located_;
    last_located_ = at;
    return at;
  }
  std::optional<std::size_t> second_occurrence(std::string_view name) const {
    const std::string quoted = json(std::string(name)).dump();
    const auto first = text_.find(quoted);
    if (first == std::string_view::npos) return last_located_;
    const auto second = text_.find(quoted, first + 1);
    return second == std::string_view::npos ? first : second;
  }

  void expect_keys(const json& object, std::string_view what, std::initializer_list<std::string_view> required,
                   std::initializer_list<std::string_view> optional) {
    for (const auto& [key, value] : object.items()) {
      const bool known = std::find(required.begin(), required.end(), key) != required.end() ||
                         std::find(optional.begin(), optional.end(), key) != optional.end();
      if (!known) {
        std::vector<std::string_view> all(required);
        all.insert(all.end(), optional.begin(), optional.end());
        fail(fmt::format("unknown field `{}` in {} (its fields: {})", key, what, fmt::join(all, ", ")), locate(key));
      }
    }
    for (std::string_view key : required)
      if (!object.contains(key)) fail(fmt::format("{} has no `{}`", what, key));
  }

  std::string string_field(const json& object, std::string_view key, std::string_view what) {
    const json& value = object.at(std::string(key));
    if (!value.is_string()) fail(fmt::format("`{}` of {} must be a string", key, what));
    return value.get<std::string>();
  }

  std::string name_field(const json& object, std::string_view what) {
    std::string name = string_field(object, "name", what);
    const auto at = locate(name);
    if (!is_kb_name(name))
      fail(fmt::format("{} `{}` is not a KB name (letters, digits and `_`, not starting with a digit)", what, name),
           at);
    return name;
  }

  BehaviorSpec read_behavior(const json& entry) {
    if (!entry.is_object()) fail("each entry of `behaviors` must be an object");
    if (entry.contains("name") && entry.at("name").is_string()) locate(entry.at("name").get<std::string>());
    expect_keys(entry, "a behavior", {"name", "parameters", "senses"}, {"description"});
    BehaviorSpec behavior;
    behavior.manifest = manifest_.path;
    behavior.name = name_field(entry, "behavior name");
    const std::string what = fmt::format("behavior `{}`", behavior.name);
    const json& senses = entry.at("senses");
    if (!senses.is_boolean()) fail(fmt::format("`senses` of {} must be true or false", what));
    behavior.senses = senses.get<bool>();
    if (entry.contains("description")) behavior.description = string_field(entry, "description", what);
    const json& parameters = entry.at("parameters");
    if (!parameters.is_array()) fail(fmt::format("`parameters` of {} must be an array", what));
    for (const json& p : parameters) {
      Parameter parameter = read_parameter(p, what);
      for (const Parameter& earlier : behavior.parameters)
        if (earlier.name == parameter.name) fail(fmt::format("{} has two parameters named `{}`", what, parameter.name));
      behavior.parameters.push_back(std::move(parameter));
    }
    return behavior;
  }

  Parameter read_parameter(const json& entry, const std::string& behavior) {
    if (!entry.is_object()) fail(fmt::format("each parameter of {} must be an object", behavior));
    const std::string what = fmt::format("a parameter of {}", behavior);
    expect_keys(entry, what, {"name", "kinds"}, {});
    Parameter parameter;
    parameter.name = name_field(entry, "parameter name");
    const json& kinds = entry.at("kinds");
    if (!kinds.is_array() || kinds.empty())
      fail(fmt::format("`kinds` of parameter `{}` of {} must be a non-empty array of kinds", parameter.name, behavior));
    for (const json& k : kinds) {
      if (!k.is_string())
        fail(fmt::format("the kinds of parameter `{}` of {} must be strings", parameter.name, behavior));
      const std::string name = k.get<std::string>();
      const auto kind = kind_from_name(name);
      if (!kind) {
        std::vector<std::string_view> known;
        for (const auto& [_, n] : kind_names) known.push_back(n);
        fail(fmt::format("unknown kind `{}` for parameter `{}` of {} (kinds: {})", name, parameter.name, behavior,
                         fmt::join(known, ", ")),
             locate(name));
      }
      if (std::find(parameter.kinds.begin(), parameter.kinds.end(), *kind) == parameter.kinds.end())
        parameter.kinds.push_back(*kind);
    }
    return parameter;
  }

  std::string_view text_;
  Manifest manifest_;
  std::optional<std::size_t> last_located_;
};

}  // namespace

std::string_view kind_name(ArtifactKind kind) {
  for (const auto& [k, name] : kind_names)
    if (k == kind) return name;
  return "none";
}

std::optional<ArtifactKind> kind_from_name(std::string_view name) {
  for (const auto& [kind, n] : kind_names)
    if (n == name) return kind;
  return std::nullopt;
}

std::string describe_kinds(const std::vector<ArtifactKind>& kinds) {
  std::vector<std::string> words;
  for (ArtifactKind kind : kinds) {
    switch (kind) {
      case ArtifactKind::corridor:
        words.emplace_back("a corridor");
        break;
      case ArtifactKind::door:
        words.emplace_back("a door");
        break;
      case ArtifactKind::room:
        words.emplace_back("a room");
        break;
      case ArtifactKind::place:
        words.emplace_back("a place (a corridor or a room)");
        break;
      case ArtifactKind::none:
        words.emplace_back("a plain word");
        break;
    }
  }
  if (words.size() <= 1) return words.empty() ? std::string() : words.front();
  const std::string last = words.back();
  words.pop_back();
  return fmt::format("{} or {}", fmt::join(words, ", "), last);
}

bool Parameter::accepts(ArtifactKind found) const {
  return std::any_of(kinds.begin(), kinds.end(), [&](ArtifactKind kind) {
    return kind == found ||
           (kind == ArtifactKind::place && (found == ArtifactKind::corridor || found == ArtifactKind::room));
  });
}

bool Parameter::only_plain_words() const {
  return std::all_of(kinds.begin(), kinds.end(), [](ArtifactKind kind) { return kind == ArtifactKind::none; });
}

std::string BehaviorSpec::signature() const {
  std::vector<std::string> parts;
  for (const Parameter& p : parameters) {
    std::vector<std::string_view> kinds;
    for (ArtifactKind kind : p.kinds) kinds.push_back(kind_name(kind));
    parts.push_back(fmt::format("{}: {}", p.name, fmt::join(kinds, " | ")));
  }
  return fmt::format("{}({}){}", name, fmt::join(parts, ", "), senses ? ", senses" : "");
}

bool BehaviorSpec::same_signature(const BehaviorSpec& other) const {
  return name == other.name && parameters == other.parameters && senses == other.senses;
}

Manifest parse_manifest(std::string_view text, std::string path) {
  return ManifestReader(text, std::move(path)).read();
}

void Vocabulary::add(const Manifest& manifest) {
  for (const BehaviorSpec& behavior : manifest.behaviors) {
    const auto [it, fresh] = behaviors_.emplace(behavior.name, behavior);
    if (!fresh && !it->second.same_signature(behavior))
      throw VocabularyError(fmt::format("behavior `{}` is declared as `{}` here but as `{}` in {}", behavior.name,
                                        behavior.signature(), it->second.signature(), it->second.manifest))
          .about(behavior.name);
  }
  manifests_.push_back(manifest.path);
}

const BehaviorSpec* Vocabulary::find(std::string_view name) const {
  const auto it = behaviors_.find(name);
  return it == behaviors_.end() ? nullptr : &it->second;
}

std::vector<std::string> Vocabulary::names() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : behaviors_) out.push_back(name);
  return out;
}

std::vector<std::string> Vocabulary::sensing_names() const {
  std::vector<std::string> out;
  for (const auto& [name, behavior] : behaviors_)
    if (behavior.senses) out.push_back(name);
  return out;
}

}  // namespace tino::bindings
