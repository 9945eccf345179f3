#pragma once
// The behavior vocabulary tinoc checks a KB's bindings against: what
// behaviors the runtime (and a user's own libraries) offer, with their
// parameters' artifact kinds and whether they sense. It is read from
// manifests in the format of runtime/behaviors/standard.vocabulary.json,
// the contract between the runtime's registry and tinoc:
//
//   {"tino_vocabulary": 1, "name": "standard",
//    "behaviors": [{"name": "EnterDoor", "parameters": [{"name": "door", "kinds": ["door"]}],
//                   "senses": false, "description": "..."}]}
//
// Errors in a manifest are thrown as VocabularyError; the driver turns them
// into diagnostics located in the manifest's file.

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tino::bindings {

// What a parameter accepts. `place` is a corridor or a room; `none` is a
// plain word that is not looked up in the map (`Kick(Straight)`).
enum class ArtifactKind { corridor, door, room, place, none };

std::string_view kind_name(ArtifactKind kind);
std::optional<ArtifactKind> kind_from_name(std::string_view name);
// "a door", "a corridor or a room": for messages.
std::string describe_kinds(const std::vector<ArtifactKind>& kinds);

struct Parameter {
  std::string name;
  std::vector<ArtifactKind> kinds;  // never empty
  // Whether an artifact that is a `found` (corridor, door or room) fits.
  bool accepts(ArtifactKind found) const;
  bool only_plain_words() const;  // every kind is `none`: nothing to look up
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

struct BehaviorSpec {
  std::string name;
  std::vector<Parameter> parameters;
  bool senses = false;
  std::string description;
  std::string manifest;  // the file it was declared in, for messages
  // "EnterDoor(door: door)": the signature as messages show it.
  std::string signature() const;
  // Same parameters (names and kinds, in order) and the same `senses`: a
  // description may differ.
  bool same_signature(const BehaviorSpec& other) const;
};

struct Manifest {
  std::string name;
  std::string path;  // as shown in messages
  std::vector<BehaviorSpec> behaviors;
};

class VocabularyError : public std::runtime_error {
 public:
  // `offset`: the byte in the manifest's text the error is about, if known.
  VocabularyError(std::string message, std::optional<std::size_t> offset = std::nullopt)
      : std::runtime_error(message), offset_(offset) {}
  std::optional<std::size_t> offset() const { return offset_; }
  // The behavior a redefinition error is about (Vocabulary::add), so that
  // the caller, who has the manifest's text, can point at it.
  const std::string& behavior() const { return behavior_; }
  VocabularyError& about(std::string behavior) {
    behavior_ = std::move(behavior);
    return *this;
  }

 private:
  std::optional<std::size_t> offset_;
  std::string behavior_;
};

// Reads one manifest. Throws VocabularyError on invalid JSON, a wrong
// version, missing or unknown fields, an unknown kind, a name that is not a
// KB name, or a behavior or parameter declared twice.
Manifest parse_manifest(std::string_view text, std::string path);

// Every behavior of the manifests added to it, by name.
class Vocabulary {
 public:
  // Throws VocabularyError when a behavior is redefined with another
  // signature (an identical redefinition is allowed and ignored).
  void add(const Manifest& manifest);

  const BehaviorSpec* find(std::string_view name) const;
  std::vector<std::string> names() const;
  std::vector<std::string> sensing_names() const;
  const std::vector<std::string>& manifests() const { return manifests_; }

 private:
  std::map<std::string, BehaviorSpec, std::less<>> behaviors_;
  std::vector<std::string> manifests_;
};

}  // namespace tino::bindings
