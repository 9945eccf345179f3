// The FOE of the thesis's KBs (Fig. 6.2), counted by hand below, and its
// invariance under the order in which states are expanded.

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "compile_helpers.hpp"
#include "foe/foe_output.hpp"

using tino::test::compile_file;
using tino::test::contains;
using tino::test::follow;
using tino::test::known;

namespace {

// The FOE as a set of (known concepts, action, known concepts) triples: equal
// FOEs up to renaming of states give equal sets.
std::set<std::string> canonical_edges(tino::test::Compiled& c) {
  auto describe = [&](tino::foe::StateId id) {
    std::string text;
    for (const auto& name : known(c, id)) text += name + ",";
    return text;
  };
  std::set<std::string> edges;
  for (tino::foe::StateId id = 0; id < c->foe().size(); ++id) {
    for (const auto& edge : c->foe().state(id).edges) {
      edges.insert(describe(id) + " -" + c->model().role_name(edge.role) + "-> " + describe(edge.target));
    }
  }
  return edges;
}

}  // namespace

// two-doors.kb, worked out by hand. Positions: C1 (Corridor1), C5, C7, CTD4
// (CloseToDoor4 ≤ Corridor1), CTD8 (≤ Corridor7), R12. Knowing OpenDoorX
// persists through moving actions, ClosedDoorX does not. Reachable states
// (what each knows besides the parents of its position):
//   C1 {}                 -> CTD4 {}, C5 {}
//   CTD4 {}               -> CTD4 {} (FollowC1ToD4 again), C5 {}, CTD4 {O4}, CTD4 {C4}
//   CTD4 {O4}             -> CTD4 {O4}, C5 {O4}, R12 {O4}
//   CTD4 {C4}             -> CTD4 {}, C5 {}
//   C5 {}, C5 {O4}, C5 {O4,O8}            -> C7 with the same doors
//   C7 {}, C7 {O4}, C7 {O4,O8}            -> CTD8 with the same doors
//   CTD8 {}               -> itself, CTD8 {O8}, CTD8 {C8}
//   CTD8 {O4}             -> itself, CTD8 {O4,O8}, CTD8 {O4,C8}
//   CTD8 {C8} -> CTD8 {};  CTD8 {O4,C8} -> CTD8 {O4}
//   CTD8 {O8} -> itself, R12 {O8};  CTD8 {O4,O8} -> itself, R12 {O4,O8}
//   R12 {O4} -> CTD4 {O4};  R12 {O8} -> CTD8 {O8};  R12 {O4,O8} -> CTD4 {O4,O8}, CTD8 {O4,O8}
//   CTD4 {O4,O8} -> itself, C5 {O4,O8}, R12 {O4,O8}
// That is 20 states: C1 1, CTD4 4 ({}, {O4}, {C4}, {O4,O8}), C5 3, C7 3,
// CTD8 6 ({}, {O8}, {C8}, {O4}, {O4,O8}, {O4,C8}), R12 3; and 36 edges
// (2 + 4 + 3 + 2 + 3 + 3 + 3 + 3·2 (wait: see the list) ... counted per state:
// C1 2, CTD4{} 4, CTD4{O4} 3, CTD4{C4} 2, CTD4{O4,O8} 3, C5 3×1, C7 3×1,
// CTD8{} 3, CTD8{O4} 3, CTD8{C8} 1, CTD8{O4,C8} 1, CTD8{O8} 2, CTD8{O4,O8} 2,
// R12{O4} 1, R12{O8} 1, R12{O4,O8} 2  = 2+4+3+2+3+3+3+3+3+1+1+2+2+1+1+2 = 36.
TEST_CASE("the FOE of two-doors.kb has the 20 states and 36 edges counted by hand") {
  auto c = compile_file("kb/two-doors.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, 1000));
  CHECK(c->foe().size() == 20);
  CHECK(c->foe().edge_count() == 36);
  CHECK(known(c, 0) == std::set<std::string>{"Corridor1"});
  CHECK(known(c, follow(c, {"FollowC1ToD4"})) == std::set<std::string>{"CloseToDoor4", "Corridor1"});
  CHECK(known(c, follow(c, {"FollowC1ToD4", "SenseOpenDoor4-"})) ==
        std::set<std::string>{"CloseToDoor4", "ClosedDoor4", "Corridor1"});
  // The closed door is forgotten by moving on, the open one is not.
  CHECK(follow(c, {"FollowC1ToD4", "SenseOpenDoor4-", "FollowC1ToD4"}) == follow(c, {"FollowC1ToD4"}));
  CHECK(known(c, follow(c, {"FollowC1ToD4", "SenseOpenDoor4+", "FollowC1ToC5"})) ==
        std::set<std::string>{"Corridor5", "OpenDoor4"});
  CHECK(known(c, follow(c, {"FollowC1ToD4", "SenseOpenDoor4+", "EnterD4"})) == std::set<std::string>{"OpenDoor4", "Room12"});
  // Ramification through the TBox (6.4.2): ExitD4 gives only CloseToDoor4,
  // and FollowC1ToC5 (precondition Corridor1) is executable after it.
  auto exited = follow(c, {"FollowC1ToD4", "SenseOpenDoor4+", "EnterD4", "ExitD4"});
  CHECK(exited == follow(c, {"FollowC1ToD4", "SenseOpenDoor4+"}));
  CHECK(known(c, follow(c, {"FollowC1ToD4", "SenseOpenDoor4+", "EnterD4", "ExitD4", "FollowC1ToC5"})).count("Corridor5"));
}

TEST_CASE("with the disjunction, sensing one door closed makes the other known open") {
  auto c = compile_file("kb/two-doors-one-open.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, 1000));
  CHECK(known(c, follow(c, {"FollowC1ToD4", "SenseOpenDoor4-"})) ==
        std::set<std::string>{"CloseToDoor4", "ClosedDoor4", "Corridor1", "OpenDoor8"});
  // ... and at Door8 it is not sensed again: it is known.
  auto at_door8 = follow(c, {"FollowC1ToD4", "SenseOpenDoor4-", "FollowC1ToC5", "FollowC5ToC7", "FollowC7ToD8"});
  CHECK(known(c, at_door8).count("OpenDoor8"));
  for (const auto& edge : c->foe().state(at_door8).edges) CHECK(c->model().role_name(edge.role).rfind("Sense", 0) != 0);
}

// office.kb: 12 positions; OpenDoorX (X in 2, 3, 4, 6, 8) persists, ClosedDoorX
// is known only right after sensing it. Every set O of doors known open is
// reachable at every corridor-side position (C1, C5, C7, CTD2, CTD3, CTD4,
// CTD6, CTD8): 8 × 32 = 256 states. Right after sensing door X closed from
// its corridor: 5 doors × 16 sets of the other doors = 80. Inside a room the
// door it was entered by is known open: R10, R11, R13 16 sets each, R12 24
// (the 32 sets with 4 or 8). In R12 one door can be sensed closed while the
// other is known open: R12 {C8, 4 ∈ O, 8 ∉ O} and R12 {C4, 8 ∈ O, 4 ∉ O},
// 8 each. Total 256 + 80 + 72 + 16 = 424.
TEST_CASE("the FOE of office.kb has the 424 states counted by hand") {
  auto c = compile_file("kb/office.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, 100000));
  CHECK(c->foe().size() == 424);
  MESSAGE("office.kb FOE: " << c->foe().size() << " states, " << c->foe().edge_count() << " edges");
  CHECK(known(c, follow(c, {"FollowC1ToD4", "SenseOpenDoor4+", "EnterD4", "SenseOpenDoor8-"})) ==
        std::set<std::string>{"ClosedDoor8", "OpenDoor4", "Room", "Room12"});
}

TEST_CASE("the FOE does not depend on the order in which states are expanded") {
  for (const char* kb : {"kb/two-doors.kb", "kb/two-doors-one-open.kb", "kb/office.kb", "kb/mail.kb"}) {
    auto breadth = compile_file(kb);
    REQUIRE(breadth.ok);
    REQUIRE(breadth->make_foe(std::nullopt, true, 100000));
    std::set<std::string> expected = canonical_edges(breadth);
    for (std::uint64_t seed : {1, 2, 3}) {
      auto other = compile_file(kb);
      REQUIRE(other.ok);
      REQUIRE(other->make_foe(std::nullopt, false, 100000));
      auto order = seed == 1 ? tino::foe::ExpansionOrder::depth_first : tino::foe::ExpansionOrder::random;
      REQUIRE(other->foe().build_all(order, seed));
      CHECK_MESSAGE(other->foe().size() == breadth->foe().size(), kb);
      CHECK_MESSAGE(canonical_edges(other) == expected, kb);
    }
  }
}

namespace {
int run(const std::string& command) { return std::system((command + " 2>&1").c_str()); }
}  // namespace

// dot lays out a few hundred states in tens of seconds, so the small FOEs are
// rendered to SVG and every FOE's DOT is parsed by gvpr (Graphviz's own
// parser), which must find all its states and edges.
TEST_CASE("every thesis KB reasons without a clash and its FOE renders with Graphviz") {
  for (const char* kb : {"kb/office.kb", "kb/two-doors.kb", "kb/two-doors-one-open.kb", "kb/surveillance.kb", "kb/mail.kb",
                         "kb/robocup.kb"}) {
    auto c = compile_file(kb);
    REQUIRE_MESSAGE(c.ok, kb << "\n" << c.diagnostics);
    CHECK_MESSAGE(!contains(c.diagnostics, "warning"), kb << "\n" << c.diagnostics);
    REQUIRE_MESSAGE(c->make_foe(std::nullopt, true, 200000), kb);
    tino::foe::OutputOptions options{kb, c->reasoner().normalize(c->model().goals.front().alternatives.front()), "goal"};
    auto dir = std::filesystem::temp_directory_path() / "tino-foe-test";
    std::filesystem::create_directories(dir);
    std::string path = (dir / (std::filesystem::path(kb).stem().string() + ".dot")).string();
    std::ofstream(path) << tino::foe::to_dot(c->foe(), options);
    std::string counts = path + ".counts";
    REQUIRE(run("gvpr 'BEG_G{ printf(\"%d %d\\n\", nNodes($G), nEdges($G)) }' " + path + " > " + counts) == 0);
    std::size_t nodes = 0, edges = 0;
    std::ifstream(counts) >> nodes >> edges;
    CHECK_MESSAGE(nodes == c->foe().size(), kb);
    CHECK_MESSAGE(edges == c->foe().edge_count(), kb);
    if (c->foe().size() <= 60) {
      CHECK_MESSAGE(run("dot -Tsvg " + path + " -o " + path + ".svg") == 0, kb);
      CHECK(std::filesystem::file_size(path + ".svg") > 1000);
    }
    // The JSON has one entry per state and per edge.
    auto json = nlohmann::json::parse(tino::foe::to_json(c->foe(), options));
    CHECK(json["format"] == "tino-foe");
    CHECK(json["states"].size() == c->foe().size());
    CHECK(json["edges"].size() == c->foe().edge_count());
    CHECK(json["states"][0]["name"] == "init");
  }
}

TEST_CASE("DOT labels states with their most specific concepts and marks init and the goal") {
  auto c = compile_file("kb/two-doors.kb");
  REQUIRE(c.ok);
  REQUIRE(c->make_foe(std::nullopt, true, 1000));
  tino::foe::OutputOptions options{"kb/two-doors.kb", c->reasoner().normalize(c->model().goals.front().alternatives.front()), "Room12"};
  std::string dot = tino::foe::to_dot(c->foe(), options);
  CHECK(contains(dot, "init [label=\"init\\nCorridor1\", peripheries=2];"));
  // CloseToDoor4 is shown, Corridor1 (its parent) is not.
  CHECK(contains(dot, "[label=\"s1\\nCloseToDoor4\"];"));
  CHECK(contains(dot, "label=\"SenseOpenDoor4+\""));
  CHECK(contains(dot, "fillcolor=\"palegreen\""));
}
