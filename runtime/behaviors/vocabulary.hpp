#pragma once
// The behavior vocabulary: every behavior a KB may bind an action to, declared
// with its parameters (the artifact kinds each accepts), whether it senses,
// what it does, and a factory that makes it run (BehaviorTree.CPP's factory
// with its providedPorts(), style.md). The runtime registers its standard
// vocabulary (standard_vocabulary.hpp); a user's library registers more with
// TINO_REGISTER_BEHAVIORS (register_behaviors.hpp) without touching the
// project. A request is checked against the declaration and the map before
// its factory runs, so that every refusal says why; the same declarations are
// written as the manifest tinoc checks a KB's bindings against
// (standard.vocabulary.json is the standard vocabulary's).

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "activity/executor.hpp"
#include "behaviors/behaviors.hpp"
#include "behaviors/gripper.hpp"
#include "behaviors/stereo_head.hpp"
#include "executor/behavior_catalogue.hpp"

namespace tino::behaviors {

// What a parameter names in the map; `place` is a corridor or a room, `none`
// a plain word the map is not asked about (`Kick(Straight)`).
enum class ArtifactKind { corridor, door, room, place, none };

std::string_view to_string(ArtifactKind kind);
std::optional<ArtifactKind> artifact_kind_named(std::string_view name);

struct Parameter {
  std::string name;
  std::vector<ArtifactKind> kinds;  // an artifact of any of them is accepted

  friend bool operator==(const Parameter&, const Parameter&) = default;
};

struct BehaviorDeclaration {
  std::string name;
  std::vector<Parameter> parameters{};
  bool senses = false;
  std::string description{};

  friend bool operator==(const BehaviorDeclaration&, const BehaviorDeclaration&) = default;
};

// One artifact of a request after the check: its name and the kind the map
// gave it (the first of the parameter's kinds it matched).
struct Argument {
  std::string name;
  ArtifactKind kind = ArtifactKind::none;
};

// What a factory makes a behavior over: one robot's LPS (with its map),
// blender and gripper channel, and the tuning shared by the standard behaviors.
struct BehaviorContext {
  const Lps& lps;
  FuzzyBlender& blender;
  GripperChannel& gripper;
  const BehaviorTuning& tuning;
  const StereoHead* stereo = nullptr;  // the robot's stereo head, if it has one

  const map::Map& map() const { return lps.map(); }
};

// Called with arguments that match the declaration; may still throw
// std::invalid_argument for what only the behavior can tell (a door that does
// not join the corridor named with it).
using BehaviorFactory =
    std::function<std::unique_ptr<executor::RunningBehavior>(const BehaviorContext&, const std::vector<Argument>&)>;

class Vocabulary {
 public:
  // `name` is the manifest's ("standard", or a user library's).
  explicit Vocabulary(std::string name);

  // Throws std::invalid_argument for a name already registered, a parameter
  // without kinds, or a name that is not an identifier.
  void add(BehaviorDeclaration declaration, BehaviorFactory factory);
  // Every behavior of `other`; throws std::invalid_argument on a name both have.
  void merge(const Vocabulary& other);

  const std::string& name() const { return name_; }
  const BehaviorDeclaration* find(std::string_view behavior) const;
  std::vector<std::string> names() const;  // sorted
  std::vector<BehaviorDeclaration> declarations() const;  // sorted by name

  // The request's artifacts checked against its declaration and the map:
  // throws std::invalid_argument for an unknown name, a wrong number of
  // artifacts, an artifact the map lacks or has with another kind, or
  // sensing asked of a behavior that does not sense.
  std::vector<Argument> check(const activity::BehaviorRequest& request, const map::Map& map) const;
  // check(), then the factory.
  std::unique_ptr<executor::RunningBehavior> make(const activity::BehaviorRequest& request,
                                                  const BehaviorContext& context) const;

  // The manifest in the format of standard.vocabulary.json (tino_vocabulary 1).
  std::string manifest() const;

 private:
  struct Entry {
    BehaviorDeclaration declaration;
    BehaviorFactory factory;
    std::string registered_by;  // the vocabulary it came from, for messages
  };
  std::string name_;
  std::map<std::string, Entry, std::less<>> entries_;
};

// The executor's catalogue over a vocabulary, bound to one robot's LPS and
// blender. The vocabulary and both of those must outlive it.
class VocabularyCatalogue final : public executor::BehaviorCatalogue {
 public:
  VocabularyCatalogue(const Vocabulary& vocabulary, const Lps& lps, FuzzyBlender& blender, BehaviorTuning tuning = {});
  VocabularyCatalogue(const VocabularyCatalogue&) = delete;  // context_ refers to tuning_
  VocabularyCatalogue& operator=(const VocabularyCatalogue&) = delete;

  std::unique_ptr<executor::RunningBehavior> make(const activity::BehaviorRequest& request) override;
  // The GRIPPER commands the behaviors asked for, for the caller to send.
  GripperChannel& gripper() { return gripper_; }
  // The stereo head the stereo behaviors read (null: none); it must outlive the catalogue.
  void attach_stereo(const StereoHead* head) { context_.stereo = head; }

 private:
  const Vocabulary& vocabulary_;
  BehaviorTuning tuning_;
  GripperChannel gripper_;
  BehaviorContext context_;
};

}  // namespace tino::behaviors
