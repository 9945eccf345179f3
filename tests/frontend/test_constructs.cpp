// Every statement and concept-expression form parses to the expected AST
// (fields checked, not just success).
#include "frontend/ast_walk.hpp"
#include "parse_helpers.hpp"

using namespace test;

TEST_CASE("concept, disjoint and role declarations list their names") {
  auto p = parse_ok("concept Corridor, Room;\ndisjoint Corridor, Room, Lab;\nrole connects, near;");
  const auto& c = statement_as<ast::ConceptDecl>(*p, 0);
  REQUIRE(c.names.size() == 2);
  CHECK(c.names[0].text == "Corridor");
  CHECK(c.names[1].text == "Room");
  CHECK(p->text_of(c.loc) == "concept Corridor, Room;");
  CHECK(p->text_of(c.names[1].loc) == "Room");
  const auto& d = statement_as<ast::Disjoint>(*p, 1);
  REQUIRE(d.names.size() == 3);
  CHECK(d.names[2].text == "Lab");
  const auto& r = statement_as<ast::RoleDecl>(*p, 2);
  REQUIRE(r.names.size() == 2);
  CHECK(r.names[0].text == "connects");
  CHECK(r.names[1].text == "near");
}

TEST_CASE("specialization and definition: a name on the left, a conjunction on the right") {
  auto p = parse_ok("Corridor1 ≤ Corridor;\nCorridor1 ≐ Corridor ⊓ Lit;\nA <= B and C;\nA == B & C;\nA ⊑ B;");
  const auto& s = statement_as<ast::Specialization>(*p, 0);
  CHECK(s.name.text == "Corridor1");
  REQUIRE(s.parent.terms.size() == 1);
  CHECK(name_of(s.parent.terms[0]) == "Corridor");
  const auto& d = statement_as<ast::Definition>(*p, 1);
  CHECK(d.name.text == "Corridor1");
  REQUIRE(d.definition.terms.size() == 2);
  CHECK(name_of(d.definition.terms[1]) == "Lit");
  CHECK(p->text_of(d.definition.loc) == "Corridor ⊓ Lit");
  CHECK(statement_as<ast::Specialization>(*p, 2).parent.terms.size() == 2);
  CHECK(statement_as<ast::Definition>(*p, 3).definition.terms.size() == 2);
  CHECK(statement_as<ast::Specialization>(*p, 4).name.text == "A");
}

TEST_CASE("individual declarations with and without a description") {
  auto p = parse_ok("individual Door4 : Door ⊓ Wooden;\nindividual Door5;");
  const auto& a = statement_as<ast::IndividualDecl>(*p, 0);
  CHECK(a.name.text == "Door4");
  REQUIRE(a.description.has_value());
  CHECK(a.description->terms.size() == 2);
  const auto& b = statement_as<ast::IndividualDecl>(*p, 1);
  CHECK(b.name.text == "Door5");
  CHECK_FALSE(b.description.has_value());
}

TEST_CASE("moving actions: binding and cost are optional, in this order") {
  auto p = parse_ok(
      "moving FollowC1ToC5 = FollowCorridor(Corridor1, Corridor5) cost 2;\n"
      "moving M2;\nmoving M3 cost 0.5;\nmoving M4 = Turn(90);\nmoving M5 = Stop();\nmoving M6 = Stop;");
  const auto& m = statement_as<ast::MovingAction>(*p, 0);
  CHECK(m.name.text == "FollowC1ToC5");
  REQUIRE(m.binding.has_value());
  CHECK(m.binding->behavior.text == "FollowCorridor");
  REQUIRE(m.binding->arguments.size() == 2);
  CHECK(m.binding->arguments[0].text == "Corridor1");
  CHECK(m.binding->arguments[1].text == "Corridor5");
  CHECK(p->text_of(m.binding->loc) == "FollowCorridor(Corridor1, Corridor5)");
  REQUIRE(m.cost.has_value());
  CHECK(*m.cost == 2.0);
  const auto& m2 = statement_as<ast::MovingAction>(*p, 1);
  CHECK_FALSE(m2.binding.has_value());
  CHECK_FALSE(m2.cost.has_value());
  CHECK(*statement_as<ast::MovingAction>(*p, 2).cost == 0.5);
  CHECK(statement_as<ast::MovingAction>(*p, 3).binding->arguments[0].text == "90");
  CHECK(statement_as<ast::MovingAction>(*p, 4).binding->arguments.empty());
  CHECK(statement_as<ast::MovingAction>(*p, 5).binding->behavior.text == "Stop");
}

TEST_CASE("sensing actions name the proposition, its negation, and optional binding, cost, prior") {
  auto p = parse_ok(
      "sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4) cost 1 prior 0.7;\n"
      "sensing SenseLight senses Light / Dark;\nsensing S senses P / N prior 1;");
  const auto& s = statement_as<ast::SensingAction>(*p, 0);
  CHECK(s.name.text == "SenseOpenDoor4");
  CHECK(s.proposition.text == "OpenDoor4");
  CHECK(s.negation.text == "ClosedDoor4");
  REQUIRE(s.binding.has_value());
  CHECK(s.binding->behavior.text == "SenseDoor");
  CHECK(s.binding->arguments.at(0).text == "Door4");
  CHECK(*s.cost == 1.0);
  CHECK(*s.prior == doctest::Approx(0.7));
  const auto& l = statement_as<ast::SensingAction>(*p, 1);
  CHECK(l.proposition.text == "Light");
  CHECK(l.negation.text == "Dark");
  CHECK_FALSE(l.binding.has_value());
  CHECK_FALSE(l.cost.has_value());
  CHECK_FALSE(l.prior.has_value());
  CHECK(*statement_as<ast::SensingAction>(*p, 2).prior == 1.0);
}

TEST_CASE("rules: hooks, ALL and sensing outcomes") {
  auto p = parse_ok(
      "Corridor1 ↦ ∃ₖ FollowC1ToC5 ⊓ ∀FollowC1ToC5.Corridor5;\n"
      "CloseToDoor4 ⊓ notₖ OpenDoor4 ↦ ∃ₖ SenseOpenDoor4⁺ ⊓ ∀SenseOpenDoor4⁻.ClosedDoor4;");
  const auto& r = statement_as<ast::Rule>(*p, 0);
  REQUIRE(r.lhs.terms.size() == 1);
  CHECK(name_of(r.lhs.terms[0]) == "Corridor1");
  REQUIRE(r.rhs.terms.size() == 2);
  const auto* kappa = term_as<ast::Kappa>(r.rhs.terms[0]);
  REQUIRE(kappa != nullptr);
  CHECK(kappa->action.name.text == "FollowC1ToC5");
  CHECK(kappa->action.polarity == ast::Polarity::none);
  const ast::All& all = all_of(r.rhs.terms[1]);
  CHECK(all.role.name.text == "FollowC1ToC5");
  REQUIRE(all.filler.terms.size() == 1);
  CHECK(name_of(all.filler.terms[0]) == "Corridor5");
  CHECK(p->text_of(all.loc) == "∀FollowC1ToC5.Corridor5");

  const auto& s = statement_as<ast::Rule>(*p, 1);
  REQUIRE(s.lhs.terms.size() == 2);
  const auto* notknown = term_as<ast::NotKnown>(s.lhs.terms[1]);
  REQUIRE(notknown != nullptr);
  CHECK(notknown->proposition.text == "OpenDoor4");
  const auto* sense = term_as<ast::Kappa>(s.rhs.terms[0]);
  REQUIRE(sense != nullptr);
  CHECK(sense->action.name.text == "SenseOpenDoor4");
  CHECK(sense->action.polarity == ast::Polarity::positive);
  CHECK(p->text_of(sense->action.loc) == "SenseOpenDoor4⁺");
  CHECK(all_of(s.rhs.terms[1]).role.polarity == ast::Polarity::negative);
}

TEST_CASE("ALL binds tighter than conjunction, parentheses group, ALL nests") {
  auto p = parse_ok("A ↦ ∀R.B ⊓ C;\nA ↦ ∀R.(B ⊓ C);\nA ↦ ∀R.∀S.C;\nA ↦ (B ⊓ (C ⊓ D)) ⊓ E;");
  const auto& loose = statement_as<ast::Rule>(*p, 0);
  REQUIRE(loose.rhs.terms.size() == 2);
  CHECK(all_of(loose.rhs.terms[0]).filler.terms.size() == 1);
  CHECK(name_of(loose.rhs.terms[1]) == "C");
  const auto& grouped = statement_as<ast::Rule>(*p, 1);
  REQUIRE(grouped.rhs.terms.size() == 1);
  const ast::All& g = all_of(grouped.rhs.terms[0]);
  REQUIRE(g.filler.terms.size() == 2);
  CHECK(name_of(g.filler.terms[1]) == "C");
  const ast::All& outer = all_of(statement_as<ast::Rule>(*p, 2).rhs.terms[0]);
  CHECK(outer.role.name.text == "R");
  REQUIRE(outer.filler.terms.size() == 1);
  const ast::All& inner = all_of(outer.filler.terms[0]);
  CHECK(inner.role.name.text == "S");
  CHECK(name_of(inner.filler.terms[0]) == "C");
  // Parenthesized conjunctions are flattened into the enclosing one.
  const auto& flat = statement_as<ast::Rule>(*p, 3);
  REQUIRE(flat.rhs.terms.size() == 4);
  CHECK(name_of(flat.rhs.terms[0]) == "B");
  CHECK(name_of(flat.rhs.terms[3]) == "E");
}

TEST_CASE("FILLS and top") {
  auto p = parse_ok("⊤ ↦ ∃R.{a} ⊓ exists S+.{b};\ntop ↦ THING;");
  const auto& r = statement_as<ast::Rule>(*p, 0);
  CHECK(term_as<ast::Top>(r.lhs.terms[0]) != nullptr);
  const auto* f = term_as<ast::Fills>(r.rhs.terms[0]);
  REQUIRE(f != nullptr);
  CHECK(f->role.name.text == "R");
  CHECK(f->individual.text == "a");
  const auto* g = term_as<ast::Fills>(r.rhs.terms[1]);
  REQUIRE(g != nullptr);
  CHECK(g->role.polarity == ast::Polarity::positive);
  CHECK(g->individual.text == "b");
  const auto& t = statement_as<ast::Rule>(*p, 1);
  CHECK(term_as<ast::Top>(t.lhs.terms[0]) != nullptr);
  CHECK(term_as<ast::Top>(t.rhs.terms[0]) != nullptr);
}

TEST_CASE("sense rules and persistence declarations") {
  auto p = parse_ok(
      "sense SenseOpenDoor4 when CloseToDoor4 ⊓ Lit;\n"
      "persist OpenDoor2, OpenDoor4 through FollowC1ToC5, SenseOpenDoor4-;\n"
      "persist OpenDoor4 through moving;\npersist OpenDoor4 through all;");
  const auto& s = statement_as<ast::SenseRule>(*p, 0);
  CHECK(s.action.text == "SenseOpenDoor4");
  CHECK(s.condition.terms.size() == 2);
  const auto& listed = statement_as<ast::Persist>(*p, 1);
  REQUIRE(listed.concepts.size() == 2);
  CHECK(listed.concepts[1].text == "OpenDoor4");
  CHECK(listed.scope == ast::PersistScope::listed);
  REQUIRE(listed.actions.size() == 2);
  CHECK(listed.actions[0].name.text == "FollowC1ToC5");
  CHECK(listed.actions[1].polarity == ast::Polarity::negative);
  const auto& moving = statement_as<ast::Persist>(*p, 2);
  CHECK(moving.scope == ast::PersistScope::all_moving);
  CHECK(moving.actions.empty());
  CHECK(statement_as<ast::Persist>(*p, 3).scope == ast::PersistScope::all_actions);
}

TEST_CASE("disjunctions: any conjunction as condition, two or more alternatives") {
  auto p = parse_ok("⊤ ⊑ OpenDoor4 ⊔ OpenDoor8;\nCorridor1 ⊓ Lit <= A or B | C;");
  const auto& d = statement_as<ast::Disjunction>(*p, 0);
  REQUIRE(d.condition.terms.size() == 1);
  CHECK(term_as<ast::Top>(d.condition.terms[0]) != nullptr);
  REQUIRE(d.alternatives.size() == 2);
  CHECK(d.alternatives[0].name.text == "OpenDoor4");
  CHECK(d.alternatives[1].name.text == "OpenDoor8");
  const auto& e = statement_as<ast::Disjunction>(*p, 1);
  CHECK(e.condition.terms.size() == 2);
  REQUIRE(e.alternatives.size() == 3);
  CHECK(e.alternatives[2].name.text == "C");
}

TEST_CASE("init and goals with optional name and own initial state") {
  auto p = parse_ok("init Corridor1 ⊓ PkgRoom10;\ngoal Room12;\ngoal Room13 from Room12;\ngoal Patrol1: Room11 from Room10 ⊓ Lit;");
  CHECK(statement_as<ast::Init>(*p, 0).description.terms.size() == 2);
  const auto& g1 = statement_as<ast::Goal>(*p, 1);
  CHECK_FALSE(g1.name.has_value());
  REQUIRE(g1.alternatives.size() == 1);
  CHECK(name_of(g1.alternatives[0].terms[0]) == "Room12");
  CHECK_FALSE(g1.from.has_value());
  const auto& g2 = statement_as<ast::Goal>(*p, 2);
  CHECK_FALSE(g2.name.has_value());
  REQUIRE(g2.from.has_value());
  CHECK(name_of(g2.from->terms[0]) == "Room12");
  const auto& g3 = statement_as<ast::Goal>(*p, 3);
  REQUIRE(g3.name.has_value());
  CHECK(g3.name->text == "Patrol1");
  CHECK(name_of(g3.alternatives[0].terms[0]) == "Room11");
  CHECK(g3.from->terms.size() == 2);
}

TEST_CASE("a goal joins conjunctions with `⊔`, `or` or `|`, parsed to its disjunctive normal form") {
  auto p = parse_ok("goal Lab ⊔ (Store ⊓ OpenDoor5);\ngoal A or B | C from D;\ngoal A ⊓ (B ⊔ C);\ngoal (A ⊔ (B ⊔ C));");
  auto names = [](const ast::Goal& g) {
    std::vector<std::string> out;
    for (const ast::Conjunction& c : g.alternatives) {
      std::string alternative;
      for (const ast::Term& t : c.terms) {
        if (!alternative.empty()) alternative += '+';
        alternative += name_of(t);
      }
      out.push_back(alternative);
    }
    return out;
  };
  CHECK(names(statement_as<ast::Goal>(*p, 0)) == std::vector<std::string>{"Lab", "Store+OpenDoor5"});
  CHECK(names(statement_as<ast::Goal>(*p, 1)) == std::vector<std::string>{"A", "B", "C"});
  CHECK(names(statement_as<ast::Goal>(*p, 2)) == std::vector<std::string>{"A+B", "A+C"});
  CHECK(names(statement_as<ast::Goal>(*p, 3)) == std::vector<std::string>{"A", "B", "C"});
  // Each alternative is located at its own text.
  const auto& first = statement_as<ast::Goal>(*p, 0);
  CHECK(p->text_of(first.alternatives[1].loc) == "Store ⊓ OpenDoor5");
  CHECK(p->source().find("goal Lab or Store and OpenDoor5;") != std::string::npos);
}

TEST_CASE("a goal whose distributed form would be huge is refused, not expanded") {
  std::string goal = "goal ";
  for (int i = 0; i < 12; ++i) goal += fmt::format("{}(A{} ⊔ B{})", i ? " ⊓ " : "", i, i);
  auto p = parse(goal + ";");
  REQUIRE(p->messages().size() == 1);
  CHECK(p->messages()[0].find("more than 256 alternatives") != std::string::npos);
}

TEST_CASE("numbers: exponents are allowed, a number out of range is said to be") {
  auto p = parse_ok("sensing S senses P / N cost 2.5e1 prior 1e-3;");
  CHECK(statement_as<ast::SensingAction>(*p, 0).prior == doctest::Approx(0.001));
  CHECK(statement_as<ast::SensingAction>(*p, 0).cost == doctest::Approx(25));
  auto big = parse("moving M cost " + std::string(401, '9') + ";");
  REQUIRE(big->messages().size() == 1);
  CHECK(big->messages()[0] == "1:15: the number `99999999999999999999…` is out of range (401 digits): costs and priors "
                              "are ordinary decimals such as 2.5 or 1e-3");
}

TEST_CASE("comments are skipped anywhere between tokens") {
  auto p = parse_ok("// a line\nconcept /* inline */ A, // end\n B; /* several\nlines */ A ≤ B;");
  CHECK(statement_as<ast::ConceptDecl>(*p, 0).names.size() == 2);
  CHECK(statement_as<ast::Specialization>(*p, 1).name.text == "A");
}

TEST_CASE("keywords are words: a name may start with one") {
  auto p = parse_ok("concept conceptual, rolex, allowed, top1, forklift;\ninitial ≤ goalie;");
  CHECK(statement_as<ast::ConceptDecl>(*p, 0).names[4].text == "forklift");
  CHECK(statement_as<ast::Specialization>(*p, 1).name.text == "initial");
}

TEST_CASE("locations are byte ranges in the file") {
  std::string text = "A ⊓ B ↦ ∀R.C;";
  auto p = parse_ok(text);
  const auto& r = statement_as<ast::Rule>(*p, 0);
  CHECK(r.loc.begin == 0);
  CHECK(r.loc.end == text.size());
  CHECK(p->text_of(r.lhs.loc) == "A ⊓ B");
  CHECK(p->text_of(r.rhs.loc) == "∀R.C");
  CHECK(r.rhs.loc.begin == text.find("∀"));
  CHECK(r.loc.expansion == 0);
}

TEST_CASE("a concept expression from the command line") {
  tino::SourceManager sources;
  tino::DiagnosticEngine diagnostics(sources);
  auto c = tino::parse_concept_text("<command line>", "Corridor1 ⊓ LightRoom10Off", sources, diagnostics);
  REQUIRE(c.has_value());
  CHECK_FALSE(diagnostics.has_errors());
  REQUIRE(c->terms.size() == 2);
  CHECK(name_of(c->terms[1]) == "LightRoom10Off");
  auto ascii = tino::parse_concept_text("<command line>", "  Corridor1 and all R.(A & B)  ", sources, diagnostics);
  REQUIRE(ascii.has_value());
  CHECK(ast::to_source(*ascii) == "Corridor1 and all R.(A and B)");
}

namespace {
// Checks that every node of a statement has a non-empty range inside its file.
struct LocationChecker {
  const Parsed& parsed;
  std::size_t nodes = 0;
  void node(ast::Node& n) {
    ++nodes;
    INFO("node text: " << parsed.text_of(n.loc));
    CHECK(n.loc.end > n.loc.begin);
    CHECK(n.loc.end <= parsed.sources.file(n.loc.file).text().size());
  }
  void name(ast::Identifier& i) { CHECK(parsed.text_of(i.loc).find(i.text.substr(0, 1)) == 0); }
  void value(ast::Identifier&) {}
};
}  // namespace

TEST_CASE("every node of every statement has its location") {
  auto p = parse_ok(
      "concept A, B; disjoint A, B; role r; individual i : A ⊓ ∃r.{j};\n"
      "moving M = F(a, 1) cost 2; sensing S senses P / N = G(b) cost 1 prior 0.5;\n"
      "A ⊓ notₖ P ↦ ∃ₖ S⁺ ⊓ ∀S⁻.(N ⊓ ⊤) ⊓ ∀r.∀r.B; sense S when A; persist A through M, S+;\n"
      "⊤ ⊑ P ⊔ N; init A; goal G1: B from A; A ≤ B; B ≐ A ⊓ top;\n");
  LocationChecker checker{*p};
  for (ast::Statement& s : p->kb.statements) ast::walk(s, checker);
  CHECK(checker.nodes > 60);
}
