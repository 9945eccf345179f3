// Families: expansion, substitution in every name, nesting, and their
// diagnostics (pointing at the template line, with the expansion note).
#include "parse_helpers.hpp"

using namespace test;

TEST_CASE("a one-variable family expands once per value, keeping the template's location") {
  auto p = parse_ok("concept Room;\nfor X in 10, 11, 12 { Room$X ≤ Room; }");
  CHECK(p->source() == "concept Room;\nRoom10 <= Room;\nRoom11 <= Room;\nRoom12 <= Room;\n");
  const auto& first = statement_as<ast::Specialization>(*p, 1);
  const auto& third = statement_as<ast::Specialization>(*p, 3);
  CHECK(p->text_of(first.loc) == "Room$X ≤ Room;");
  CHECK(first.loc.begin == third.loc.begin);
  REQUIRE(first.loc.expansion != 0);
  REQUIRE(third.loc.expansion != 0);
  CHECK(first.loc.expansion != third.loc.expansion);
  // Every node of the copy carries the expansion.
  CHECK(first.name.loc.expansion == first.loc.expansion);
  CHECK(first.parent.loc.expansion == first.loc.expansion);
  const tino::Expansion& e = p->sources.expansion(third.loc.expansion);
  CHECK(e.bindings == "X = 12");
  CHECK(p->diagnostics.position(e.family) == "test.kb:2:1");
}

TEST_CASE("several variables, ${X} inside a name, and every kind of name substituted") {
  auto p = parse_ok(
      "for D, R in (2, 10), (4, 12) {\n"
      "  CloseToDoor$D ⊓ OpenDoor$D ↦ ∃ₖ EnterD$D ⊓ ∀EnterD$D.Room${R}b;\n"
      "  moving EnterD$D = EnterDoor(Door$D, Room$R) cost 1;\n"
      "  sensing SenseOpenDoor$D senses OpenDoor$D / ClosedDoor$D = SenseDoor(Door$D);\n"
      "  individual Door$D : Door ⊓ ∃leadsTo.{Room$R};\n"
      "  persist OpenDoor$D through EnterD$D, SenseOpenDoor$D+;\n"
      "  goal Reach$R: Room$R from CloseToDoor$D;\n"
      "  sense SenseOpenDoor$D when CloseToDoor$D;\n"
      "}");
  CHECK(p->source() ==
        "CloseToDoor2 and OpenDoor2 -> exists_K EnterD2 and all EnterD2.Room10b;\n"
        "moving EnterD2 = EnterDoor(Door2, Room10) cost 1;\n"
        "sensing SenseOpenDoor2 senses OpenDoor2 / ClosedDoor2 = SenseDoor(Door2);\n"
        "individual Door2 : Door and exists leadsTo.{Room10};\n"
        "persist OpenDoor2 through EnterD2, SenseOpenDoor2+;\n"
        "goal Reach10: Room10 from CloseToDoor2;\n"
        "sense SenseOpenDoor2 when CloseToDoor2;\n"
        "CloseToDoor4 and OpenDoor4 -> exists_K EnterD4 and all EnterD4.Room12b;\n"
        "moving EnterD4 = EnterDoor(Door4, Room12) cost 1;\n"
        "sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4);\n"
        "individual Door4 : Door and exists leadsTo.{Room12};\n"
        "persist OpenDoor4 through EnterD4, SenseOpenDoor4+;\n"
        "goal Reach12: Room12 from CloseToDoor4;\n"
        "sense SenseOpenDoor4 when CloseToDoor4;\n");
  const auto& rule = statement_as<ast::Rule>(*p, 7);
  CHECK(p->sources.expansion(rule.loc.expansion).bindings == "D = 4, R = 12");
}

TEST_CASE("families nest, values may use outer variables, inner variables shadow outer ones") {
  auto p = parse_ok(
      "for X in 1, 2 { for Y in ${X}a, ${X}b { C$Y ≤ D$X; } }\n"
      "for X in 1 { for X in 7 { E$X ≤ F; } }");
  CHECK(p->source() == "C1a <= D1;\nC1b <= D1;\nC2a <= D2;\nC2b <= D2;\nE7 <= F;\n");
  const auto& c2b = statement_as<ast::Specialization>(*p, 3);
  CHECK(p->sources.expansion(c2b.loc.expansion).bindings == "X = 2, Y = 2b");
  CHECK(p->diagnostics.position(p->sources.expansion(c2b.loc.expansion).family) == "test.kb:1:17");
}

TEST_CASE("a row with the wrong number of values is an error at the row") {
  auto p = parse("for D, R in (2, 10), (3), (4, 12, 5) { C$D ≤ X$R; }");
  CHECK(p->messages() == std::vector<std::string>{
                             "1:23: this row has 1 value but the family has 2 variables (D, R)",
                             "1:28: this row has 3 values but the family has 2 variables (D, R)",
                         });
  CHECK(p->source() == "C2 <= X10;\n");
}

TEST_CASE("an unknown variable is an error at the name, once, with the expansion note") {
  auto p = parse("concept A;\nfor D in 1, 2 {\n  C$D ≤ X$Dd;\n}");
  CHECK(p->messages() == std::vector<std::string>{"3:9: unknown family variable `$Dd`"});
  CHECK(p->kb.statements.size() == 1);  // the statement is dropped
  CHECK(p->diagnostics.render() ==
        "error: unknown family variable `$Dd`\n"
        "  --> test.kb:3:9\n"
        "  |\n"
        "3 |   C$D ≤ X$Dd;\n"
        "  |         ^^^^\n"
        "  = help: did you mean `$D`?\n"
        "note: in this expansion of the family\n"
        "  --> test.kb:2:1\n"
        "  |\n"
        "2 | for D in 1, 2 {\n"
        "  | ^^^^^^^^^^^^^^^ with D = 1\n");
}

TEST_CASE("`$X` outside a family, or expanding to something that is not a name") {
  CHECK(parse("Room$X ≤ Room;")->messages() ==
        std::vector<std::string>{"1:1: `Room$X` refers to a family variable outside any family"});
  CHECK(parse("for X in 10 { $X ≤ Room; }")->messages() ==
        std::vector<std::string>{"1:15: `$X` expands to `10`, which is not a valid name"});
  CHECK(parse("for X in and2 { $X ≤ Room; }")->messages().empty());
}

TEST_CASE("family variables are plain names listed once, and no include inside a family") {
  CHECK(parse("for X, X in (1, 2) { A$X ≤ B; }")->messages() ==
        std::vector<std::string>{"1:8: the family variable `X` is listed twice"});
  CHECK(parse("for X in 1 { include \"a.kb\"; }")->messages() ==
        std::vector<std::string>{"1:14: `include` is not allowed inside a family"});
}

TEST_CASE("a family that expands to a name clash") {
  auto p = parse("concept Room;\nfor X in 1, 1 {\n  Room$X ≤ Room;\n}");
  CHECK(p->messages() == std::vector<std::string>{
                             "3:3: family expands to a name clash: `Room1` is declared by the expansions X = 1 "
                             "and X = 1"});
  CHECK(p->diagnostics.render() ==
        "error: family expands to a name clash: `Room1` is declared by the expansions X = 1 and X = 1\n"
        "  --> test.kb:3:3\n"
        "  |\n"
        "3 |   Room$X ≤ Room;\n"
        "  |   ^^^^^^\n"
        "note: in this expansion of the family\n"
        "  --> test.kb:2:1\n"
        "  |\n"
        "2 | for X in 1, 1 {\n"
        "  | ^^^^^^^^^^^^^^^ with X = 1\n");

  // A name that does not use every variable clashes between rows.
  CHECK(parse("for D, R in (2, 10), (3, 10) { moving Enter$R; }")->messages() ==
        std::vector<std::string>{"1:39: family expands to a name clash: `Enter10` is declared by the expansions "
                                 "D = 2, R = 10 and D = 3, R = 10"});
  // Sensed propositions and negations are declarations too.
  CHECK(parse("for X in 1, 2 { sensing S$X senses Open / Closed; }")->messages() ==
        std::vector<std::string>{
            "1:36: family expands to a name clash: `Open` is declared by the expansions X = 1 and X = 2",
            "1:43: family expands to a name clash: `Closed` is declared by the expansions X = 1 and X = 2"});
  // Rules declare nothing: the same rule twice is not a clash.
  CHECK(parse("for X in 1, 2 { A ↦ B; }")->messages().empty());
}
