// The two-doors KB of the thesis's section 6.4.2 (Fig. 6.3), written in the
// KB language as closely to the printed axioms as the language allows.
#include "parse_helpers.hpp"

using namespace test;

namespace {

const char* const two_doors_kb = R"(// Section 6.4.2: Room12 can be entered through Door4 (from Corridor1) and
// through Door8 (from Corridor7). The robot starts in the upper corridor.
concept Corridor1, Corridor5, Corridor7, Room12;

// Static axioms.
CloseToDoor4 ≤ Corridor1;
CloseToDoor8 ≤ Corridor7;

// Actions.
moving FollowC1ToD4 = FollowCorridor(Corridor1, Door4);
moving FollowC1ToC5 = FollowCorridor(Corridor1, Corridor5);
moving FollowC5ToC7 = FollowCorridor(Corridor5, Corridor7);
moving FollowC7ToD8 = FollowCorridor(Corridor7, Door8);
moving EnterD4 = CrossDoor(Door4);
moving EnterD8 = CrossDoor(Door8);
moving ExitD4 = CrossDoor(Door4);
moving ExitD8 = CrossDoor(Door8);
sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4);
sensing SenseOpenDoor8 senses OpenDoor8 / ClosedDoor8 = SenseDoor(Door8);

// Precondition and effect axioms of the moving actions.
Corridor1 ↦ ∃ₖ FollowC1ToD4 ⊓ ∀FollowC1ToD4.CloseToDoor4;
Corridor1 ↦ ∃ₖ FollowC1ToC5 ⊓ ∀FollowC1ToC5.Corridor5;
Corridor5 ↦ ∃ₖ FollowC5ToC7 ⊓ ∀FollowC5ToC7.Corridor7;
Corridor7 ↦ ∃ₖ FollowC7ToD8 ⊓ ∀FollowC7ToD8.CloseToDoor8;
CloseToDoor4 ⊓ OpenDoor4 ↦ ∃ₖ EnterD4 ⊓ ∀EnterD4.Room12;
CloseToDoor8 ⊓ OpenDoor8 ↦ ∃ₖ EnterD8 ⊓ ∀EnterD8.Room12;
Room12 ⊓ OpenDoor4 ↦ ∃ₖ ExitD4 ⊓ ∀ExitD4.CloseToDoor4;
Room12 ⊓ OpenDoor8 ↦ ∃ₖ ExitD8 ⊓ ∀ExitD8.CloseToDoor8;

// Precondition and effect axioms of the sensing actions.
CloseToDoor4 ⊓ (notₖ OpenDoor4) ↦ ∃ₖ SenseOpenDoor4⁺;
CloseToDoor4 ⊓ (notₖ OpenDoor4) ↦ ∃ₖ SenseOpenDoor4⁻;
CloseToDoor8 ⊓ (notₖ OpenDoor8) ↦ ∃ₖ SenseOpenDoor8⁺;
CloseToDoor8 ⊓ (notₖ OpenDoor8) ↦ ∃ₖ SenseOpenDoor8⁻;
⊤ ↦ ∀SenseOpenDoor4⁺.OpenDoor4;
⊤ ↦ ∀SenseOpenDoor4⁻.ClosedDoor4;
⊤ ↦ ∀SenseOpenDoor8⁺.OpenDoor8;
⊤ ↦ ∀SenseOpenDoor8⁻.ClosedDoor8;

// Frame axioms: the ones the thesis prints, and the ones it elides ("...").
OpenDoor4 ↦ ∀FollowC1ToD4.OpenDoor4;
OpenDoor4 ↦ ∀FollowC1ToC5.OpenDoor4;
OpenDoor8 ↦ ∀FollowC1ToD4.OpenDoor8;
persist OpenDoor4, ClosedDoor4 through FollowC5ToC7, FollowC7ToD8, EnterD8, ExitD8;
persist OpenDoor8, ClosedDoor8 through FollowC1ToC5, FollowC5ToC7, EnterD4, ExitD4;
CloseToDoor4 ↦ ∀SenseOpenDoor4⁺.CloseToDoor4;
persist CloseToDoor4 through SenseOpenDoor4⁻;
persist CloseToDoor8 through SenseOpenDoor8⁺, SenseOpenDoor8⁻;

init Corridor1;
goal Room12;
)";

std::size_t count_of(const ast::KnowledgeBase& kb, std::size_t variant_index) {
  std::size_t n = 0;
  for (const ast::Statement& s : kb.statements) n += s.get().which() == static_cast<int>(variant_index);
  return n;
}

}  // namespace

TEST_CASE("the two-doors KB of section 6.4.2 parses with every axiom") {
  auto p = parse_ok(two_doors_kb);
  // 1 concept declaration + 2 specializations + 8 moving + 2 sensing
  // + 8 moving rules + 8 sensing rules + 4 frame rules + 4 persist + init + goal.
  CHECK(p->kb.statements.size() == 39);
  CHECK(count_of(p->kb, 1) == 2);   // Specialization
  CHECK(count_of(p->kb, 6) == 8);   // MovingAction
  CHECK(count_of(p->kb, 7) == 2);   // SensingAction
  CHECK(count_of(p->kb, 8) == 20);  // Rule
  CHECK(count_of(p->kb, 10) == 4);  // Persist
  (void)statement_as<ast::Rule>(*p, 21);
  CHECK(ast::to_source(p->kb.statements[21]) == "CloseToDoor4 and not_K OpenDoor4 -> exists_K SenseOpenDoor4+;");
}

TEST_CASE("the one-door-open variant adds the disjunction of the footnote") {
  std::string kb = std::string(two_doors_kb) + "⊤ ⊑ OpenDoor4 ⊔ OpenDoor8;\n";
  auto p = parse_ok(kb);
  CHECK(p->kb.statements.size() == 40);
  const auto& d = statement_as<ast::Disjunction>(*p, 39);
  CHECK(d.alternatives.size() == 2);
}
