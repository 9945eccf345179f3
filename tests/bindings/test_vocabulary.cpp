// Vocabulary manifests: what parse_manifest accepts and refuses, and how
// manifests merge (compiler/bindings/vocabulary.hpp).

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "bindings/standard_vocabulary.hpp"
#include "bindings/vocabulary.hpp"

using namespace tino::bindings;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(std::string(TINO_SOURCE_DIR) + "/" + path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The error parse_manifest throws for `text`, "" when it accepts it.
std::string refusal(const std::string& text) {
  try {
    parse_manifest(text, "test.json");
  } catch (const VocabularyError& error) {
    return error.what();
  }
  return "";
}

std::string manifest_with(const std::string& behaviors) {
  return R"({"tino_vocabulary": 1, "name": "test", "behaviors": [)" + behaviors + "]}";
}

}  // namespace

TEST_CASE("the embedded standard vocabulary is the committed manifest") {
  CHECK(standard_vocabulary_json() == read("runtime/behaviors/standard.vocabulary.json"));
  const Manifest standard = parse_manifest(standard_vocabulary_json(), "standard");
  CHECK(standard.name == "standard");
  Vocabulary vocabulary;
  vocabulary.add(standard);
  const BehaviorSpec* follow = vocabulary.find("FollowCorridor");
  REQUIRE(follow);
  CHECK(follow->signature() == "FollowCorridor(corridor: corridor, to: door | corridor)");
  CHECK_FALSE(follow->senses);
  REQUIRE(vocabulary.find("SenseDoor"));
  CHECK(vocabulary.find("SenseDoor")->senses);
  // What the thesis KBs bind: surveillance and mail need these.
  for (const char* name : {"DetectLight", "PickUp", "PutDown", "EnterDoor", "ExitDoor", "GoTo"})
    CHECK(vocabulary.find(name));
}

TEST_CASE("a parameter accepts any of its kinds, and place is a corridor or a room") {
  Parameter place{"at", {ArtifactKind::place}};
  CHECK(place.accepts(ArtifactKind::corridor));
  CHECK(place.accepts(ArtifactKind::room));
  CHECK_FALSE(place.accepts(ArtifactKind::door));
  Parameter either{"to", {ArtifactKind::door, ArtifactKind::corridor}};
  CHECK(either.accepts(ArtifactKind::door));
  CHECK_FALSE(either.accepts(ArtifactKind::room));
  CHECK(Parameter{"w", {ArtifactKind::none}}.only_plain_words());
  CHECK(describe_kinds(either.kinds) == "a door or a corridor");
}

TEST_CASE("bad manifests are refused with the reason") {
  CHECK(refusal("{\"tino_vocabulary\": 1,").find("invalid JSON") == 0);
  CHECK(refusal("[]") == "a vocabulary manifest is a JSON object");
  CHECK(refusal(R"({"tino_vocabulary": 2, "name": "x", "behaviors": []})") ==
        "`tino_vocabulary` is 2, but tinoc reads version 1");
  CHECK(refusal(R"({"tino_vocabulary": 1, "behaviors": []})") == "the manifest has no `name`");
  CHECK(refusal(manifest_with(R"({"name": "Kick", "parameters": [], "senses": false, "colour": "red"})")) ==
        "unknown field `colour` in a behavior (its fields: name, parameters, senses, description)");
  CHECK(refusal(manifest_with(R"({"name": "Kick", "parameters": []})")) == "a behavior has no `senses`");
  CHECK(
      refusal(manifest_with(R"({"name": "Kick", "parameters": [{"name": "d", "kinds": ["dor"]}], "senses": false})")) ==
      "unknown kind `dor` for parameter `d` of behavior `Kick` (kinds: corridor, door, room, place, none)");
  CHECK(refusal(manifest_with(R"({"name": "Kick", "parameters": [{"name": "d", "kinds": []}], "senses": false})")) ==
        "`kinds` of parameter `d` of behavior `Kick` must be a non-empty array of kinds");
  CHECK(refusal(manifest_with(R"({"name": "Kick", "parameters": [{"name": "d", "kinds": ["none"]},
                                   {"name": "d", "kinds": ["door"]}], "senses": false})")) ==
        "behavior `Kick` has two parameters named `d`");
  CHECK(refusal(manifest_with(R"({"name": "Kick", "parameters": [], "senses": false},
                                 {"name": "Kick", "parameters": [], "senses": true})")) ==
        "behavior `Kick` is declared twice in this manifest");
  CHECK(refusal(manifest_with(R"({"name": "Go Left", "parameters": [], "senses": false})")) ==
        "behavior name `Go Left` is not a KB name (letters, digits and `_`, not starting with a digit)");
  CHECK(refusal(manifest_with(R"({"name": "Kick", "parameters": [], "senses": "yes"})")) ==
        "`senses` of behavior `Kick` must be true or false");
}

TEST_CASE("an error points into the manifest's text") {
  const std::string text =
      manifest_with(R"({"name": "Kick", "parameters": [{"name": "d", "kinds": ["dor"]}], "senses": false})");
  try {
    parse_manifest(text, "test.json");
    FAIL("accepted");
  } catch (const VocabularyError& error) {
    REQUIRE(error.offset());
    CHECK(text.substr(*error.offset(), 5) == "\"dor\"");
  }
  const std::string broken = "{\n  \"name\": }";
  try {
    parse_manifest(broken, "test.json");
    FAIL("accepted");
  } catch (const VocabularyError& error) {
    REQUIRE(error.offset());
    REQUIRE(*error.offset() < broken.size());
    CHECK(broken[*error.offset()] == '}');
  }
}

TEST_CASE("manifests merge: an identical redefinition is allowed, a different one is refused") {
  Vocabulary vocabulary;
  vocabulary.add(parse_manifest(standard_vocabulary_json(), "standard"));
  // The same behavior again, with its own description: the same signature.
  vocabulary.add(
      parse_manifest(manifest_with(R"({"name": "EnterDoor", "parameters": [{"name": "door", "kinds": ["door"]}],
                                                  "senses": false, "description": "through the door"})"),
                     "mine.json"));
  CHECK(vocabulary.find("EnterDoor")->manifest == "standard");
  try {
    vocabulary.add(
        parse_manifest(manifest_with(R"({"name": "EnterDoor", "parameters": [{"name": "door", "kinds": ["room"]}],
                                                    "senses": false})"),
                       "other.json"));
    FAIL("accepted");
  } catch (const VocabularyError& error) {
    CHECK(
        std::string(error.what()) ==
        "behavior `EnterDoor` is declared as `EnterDoor(door: room)` here but as `EnterDoor(door: door)` in standard");
    CHECK(error.behavior() == "EnterDoor");
  }
}
