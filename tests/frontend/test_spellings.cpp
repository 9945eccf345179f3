// Every operator's ASCII and Unicode spellings give the same AST; the
// printer's canonical ASCII output parses back to the same AST.
#include "parse_helpers.hpp"

using namespace test;

namespace {

// Statements the same up to locations: compare their canonical printing.
std::string canonical(const std::string& text) {
  auto p = parse(text);
  INFO(text);
  INFO(p->diagnostics.render());
  REQUIRE_FALSE(p->diagnostics.has_errors());
  return p->source();
}

}  // namespace

TEST_CASE("each operator spelling gives the same statement") {
  const std::vector<std::vector<std::string>> same = {
      {"A <= C;", "A ≤ C;", "A ⊑ C;"},
      {"A == C;", "A ≐ C;"},
      {"X -> A and B;", "X ↦ A ⊓ B;", "X |-> A & B;"},
      {"X -> top;", "X -> THING;", "X -> ⊤;"},
      {"X -> all R.C;", "X -> forall R.C;", "X -> ∀R.C;", "X -> ∀ R . C;"},
      {"X -> exists R.{a};", "X -> ∃R.{a};", "X -> ∃ R . { a };"},
      {"X -> exists_K R;", "X -> E_K R;", "X -> ∃_K R;", "X -> ∃ₖ R;", "X -> kappa R;", "X -> ∃ₖR;"},
      {"not_K S -> X;", "notₖ S -> X;", "notknown S -> X;", "notₖS -> X;"},
      {"X -> exists_K S+ and all S-.C;", "X -> ∃ₖ S⁺ ⊓ ∀S⁻.C;"},
      {"top <= A or B or C;", "⊤ ⊑ A ⊔ B ⊔ C;", "THING <= A | B ⊔ C;", "top ≤ A or B ⊔ C;"},
  };
  for (const auto& group : same) {
    std::string expected = canonical(group.front());
    for (const std::string& text : group) {
      INFO(text);
      CHECK(canonical(text) == expected);
    }
  }
}

const char* const unicode_kb = R"(// The office, Unicode spelling
concept Corridor, Room, Door;
disjoint Corridor, Room;
role connects;
Corridor1 ≤ Corridor;
CloseToDoor4 ⊑ Corridor1;
LitCorridor ≐ Corridor ⊓ Lit;
individual Door4 : Door;
moving FollowC1ToC5 = FollowCorridor(Corridor1, Corridor5) cost 2;
sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4) cost 1 prior 0.5;
Corridor1 ↦ ∃ₖ FollowC1ToC5 ⊓ ∀FollowC1ToC5.Corridor5;
CloseToDoor4 ⊓ notₖ OpenDoor4 ↦ ∃ₖ SenseOpenDoor4⁺ ⊓ ∃ₖ SenseOpenDoor4⁻;
⊤ ↦ ∀SenseOpenDoor4⁺.OpenDoor4 ⊓ ∀SenseOpenDoor4⁻.ClosedDoor4 ⊓ ∃connects.{Door4};
sense SenseOpenDoor4 when CloseToDoor4;
persist OpenDoor4 through FollowC1ToC5;
⊤ ⊑ OpenDoor4 ⊔ OpenDoor8;
init Corridor1;
goal Office: Room12 from Corridor1;
for X in 10, 11 { Room$X ≤ Room; }
)";

const char* const ascii_kb = R"(/* The office, ASCII spelling */
concept Corridor, Room, Door;
disjoint Corridor, Room;
role connects;
Corridor1 <= Corridor;
CloseToDoor4 <= Corridor1;
LitCorridor == Corridor and Lit;
individual Door4 : Door;
moving FollowC1ToC5 = FollowCorridor(Corridor1, Corridor5) cost 2;
sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4) cost 1 prior 0.5;
Corridor1 -> exists_K FollowC1ToC5 & all FollowC1ToC5.Corridor5;
CloseToDoor4 and not_K OpenDoor4 -> kappa SenseOpenDoor4+ and E_K SenseOpenDoor4-;
top -> forall SenseOpenDoor4+.OpenDoor4 and all SenseOpenDoor4-.ClosedDoor4 and exists connects.{Door4};
sense SenseOpenDoor4 when CloseToDoor4;
persist OpenDoor4 through FollowC1ToC5;
top <= OpenDoor4 or OpenDoor8;
init Corridor1;
goal Office: Room12 from Corridor1;
for X in 10, 11 { Room$X <= Room; }
)";

TEST_CASE("a whole KB in ASCII and in Unicode spelling gives equal ASTs") {
  auto unicode = parse_ok(unicode_kb);
  auto ascii = parse_ok(ascii_kb);
  CHECK(unicode->kb.statements.size() == 19);
  CHECK(unicode->kb.statements.size() == ascii->kb.statements.size());
  CHECK(unicode->source() == ascii->source());
}

TEST_CASE("the printer's output parses back to the same AST") {
  auto original = parse_ok(unicode_kb);
  std::string printed = original->source();
  auto reparsed = parse_ok(printed);
  CHECK(reparsed->source() == printed);
}

TEST_CASE("numbers print as decimals that read back") {
  auto p = parse_ok("moving M cost 0.0000001;\nmoving N cost 120000000000000000000000;\nsensing S senses P / Q prior 0.25;");
  CHECK(p->source() ==
        "moving M cost 0.0000001;\nmoving N cost 120000000000000000000000;\nsensing S senses P / Q prior 0.25;\n");
}

TEST_CASE("a UTF-8 KB parses in every build, Debug with assertions included") {
  // X3's standard-encoding classifiers assert on bytes >= 0x80 without
  // NDEBUG; the grammar must not use them. This test runs in the Debug
  // (ASan) build of CI as well.
  auto p = parse_ok("// café, naïve: comments may hold any UTF-8 ⊓ ≤\nA ≤ B ⊓ ∀R.C; /* ünïcödé */");
  CHECK(p->kb.statements.size() == 1);
  auto q = parse("Größe ≤ A;\nB ≤ C;");  // names are ASCII: reported, not a crash
  REQUIRE(q->messages().size() == 1);
  CHECK(q->messages()[0] == "1:3: unexpected character `ö` (U+00F6)");
  CHECK(q->kb.statements.size() == 1);
}
