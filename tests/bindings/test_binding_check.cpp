// The binding check on KB text (compiler/bindings/binding_check.hpp): each
// kind of mismatch, located, with did-you-mean; the map's artifacts.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <fstream>
#include <string>

#include "bindings/binding_check.hpp"
#include "bindings/vocabulary_loader.hpp"
#include "frontend/parse.hpp"

using namespace tino;

namespace {

struct Checked {
  bool ok = false;
  std::string diagnostics;
};

// Checks `kb` against the standard vocabulary and, when `with_map`, kb/office.map.
Checked check(const std::string& kb, bool with_map = true) {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  const ast::KnowledgeBase ast = parse_kb_text("test.kb", kb, sources, diagnostics);
  REQUIRE_MESSAGE(!diagnostics.has_errors(), diagnostics.render());
  const auto vocabulary = bindings::load_vocabulary({}, sources, diagnostics);
  REQUIRE(vocabulary);
  std::optional<bindings::LocatedMap> map;
  if (with_map) map = bindings::load_located_map(std::string(TINO_SOURCE_DIR) + "/kb/office.map", sources, diagnostics);
  Checked out;
  out.ok = bindings::check_bindings(ast, *vocabulary, map ? &*map : nullptr, sources, diagnostics);
  out.diagnostics = diagnostics.render();
  return out;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The 1-based line of kb/office.map that contains `text`.
int line_of(const std::string& text) {
  std::ifstream in(std::string(TINO_SOURCE_DIR) + "/kb/office.map");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (contains(line, text)) return n;
  return 0;
}

}  // namespace

TEST_CASE("bindings that fit the vocabulary and the map pass") {
  const Checked c = check(
      "moving FollowC1ToD4 = FollowCorridor(Corridor1, Door4);\n"
      "moving FollowC1ToC5 = FollowCorridor(Corridor1, Corridor5);\n"
      "moving EnterD4 = EnterDoor(Door4);\n"
      "moving GoHome = GoTo(Room12);\n"
      "moving Fetch = PickUp();\n"
      "sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4);\n"
      "sensing Light senses LightOn / LightOff = DetectLight(Room10);\n");
  CHECK_MESSAGE(c.ok, c.diagnostics);
  CHECK(c.diagnostics.empty());
}

TEST_CASE("an unknown behavior, with did-you-mean") {
  const Checked c = check("moving FollowC1ToD4 = FolowCorridor(Corridor1, Door4);\n");
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics, "error: unknown behavior `FolowCorridor`\n  --> test.kb:1:23\n"));
  CHECK(contains(c.diagnostics,
                 "1 | moving FollowC1ToD4 = FolowCorridor(Corridor1, Door4);\n"
                 "  |                       ^^^^^^^^^^^^^\n"));
  CHECK(contains(c.diagnostics, "help: did you mean `FollowCorridor`?"));
}

TEST_CASE("the wrong number of arguments") {
  const Checked c = check("moving EnterD4 = EnterDoor(Door4, Door8);\nmoving E = EnterDoor;\n");
  CHECK(contains(c.diagnostics, "error: `EnterDoor` takes 1 argument, but 2 are given\n  --> test.kb:1:18\n"));
  CHECK(contains(c.diagnostics, "error: `EnterDoor` takes 1 argument, but 0 are given\n  --> test.kb:2:12\n"));
  CHECK(contains(c.diagnostics,
                 "note: `EnterDoor(door: door)` is declared in runtime/behaviors/standard.vocabulary.json"));
}

TEST_CASE("a sensing action needs a behavior that senses, a moving action one that does not") {
  const Checked c = check(
      "sensing S senses OpenDoor4 / ClosedDoor4 = EnterDoor(Door4);\n"
      "moving M = SenseDoor(Door4);\n",
      false);
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics,
                 "error: sensing action `S` is bound to `EnterDoor`, which senses nothing\n  --> test.kb:1:44\n"));
  CHECK(contains(c.diagnostics, "note: the behaviors that sense are DetectLight, SenseDoor, SenseDoorStereo, SenseOpenDoor"));
  CHECK(contains(c.diagnostics, "error: moving action `M` is bound to `SenseDoor`, which is a sensing behavior\n"));
}

TEST_CASE("with a map: an artifact it does not have, or of a kind the parameter does not take") {
  const Checked c = check(
      "moving A = EnterDoor(Door9);\n"
      "moving B = EnterDoor(Room12);\n"
      "moving C = FollowCorridor(Corridor1, Room12);\n"
      "moving D = GoTo(Door4);\n");
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics, "error: `Door9` is not in the map "));
  CHECK(contains(c.diagnostics, "  --> test.kb:1:22\n"));
  CHECK(contains(c.diagnostics, "note: parameter `door` of `EnterDoor` takes a door"));
  CHECK(contains(c.diagnostics,
                 "error: `Room12` is a room in the map, but parameter `door` of `EnterDoor` takes a door\n"
                 "  --> test.kb:2:22\n"));
  // The note points at the map's line that defines Room12.
  CHECK(contains(c.diagnostics, "note: `Room12` is defined here\n"));
  CHECK(contains(c.diagnostics, fmt::format("office.map:{}:", line_of("ICON \"Room12\""))));
  CHECK(contains(c.diagnostics,
                 "error: `Room12` is a room in the map, but parameter `to` of `FollowCorridor` takes a door "
                 "or a corridor\n"));
  CHECK_FALSE(contains(c.diagnostics, "test.kb:4:"));  // GoTo takes a place or a door
}

TEST_CASE("did-you-mean among the map's objects of the right kind") {
  const Checked c = check("moving A = EnterDoor(Dor4);\n");
  CHECK(contains(c.diagnostics, "help: did you mean `Door4`?"));
}

TEST_CASE("without a map, artifacts are not looked up") {
  const Checked c = check("moving A = EnterDoor(Door9);\n", false);
  CHECK_MESSAGE(c.ok, c.diagnostics);
}

TEST_CASE("an action without a binding: checked as Name() when a behavior has its name, else a warning") {
  const Checked c =
      check("moving PickUp;\nmoving Wander;\nmoving EnterDoor;\nsensing PutDown senses A / NotA;\n", false);
  CHECK_FALSE(c.ok);
  CHECK_FALSE(contains(c.diagnostics, "test.kb:1:"));
  CHECK(
      contains(c.diagnostics, "warning: action `Wander` has no binding, and no vocabulary has a behavior `Wander`\n"));
  CHECK(contains(c.diagnostics,
                 "error: action `EnterDoor` has no binding, so it runs the behavior `EnterDoor` with no "
                 "arguments, but `EnterDoor` takes 1 argument\n"));
  CHECK(contains(c.diagnostics, "error: sensing action `PutDown` is bound to `PutDown`, which senses nothing\n"));
}

TEST_CASE("a mismatch inside a family says which member it is") {
  const Checked c = check("for D in 4, 9 {\n  moving EnterD$D = EnterDoor(Door$D);\n}\n");
  CHECK(contains(c.diagnostics, "error: `Door9` is not in the map "));
  CHECK(contains(c.diagnostics, "note: in this expansion of the family\n  --> test.kb:1:1\n"));
  CHECK(contains(c.diagnostics, "^^^ with D = 9"));
  CHECK_FALSE(contains(c.diagnostics, "`Door4` is not"));
}

TEST_CASE("a plain-word parameter is not looked up in the map") {
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  const ast::KnowledgeBase ast = parse_kb_text("test.kb", "moving K = Kick(Straight);\n", sources, diagnostics);
  const auto vocabulary =
      bindings::load_vocabulary({std::string(TINO_SOURCE_DIR) + "/kb/robocup.vocabulary.json"}, sources, diagnostics);
  REQUIRE(vocabulary);
  const auto map = bindings::load_located_map(std::string(TINO_SOURCE_DIR) + "/kb/office.map", sources, diagnostics);
  REQUIRE(map);
  CHECK(bindings::check_bindings(ast, *vocabulary, &*map, sources, diagnostics));
}
