// Syntax diagnostics: the exact message and line:column (columns count code
// points, so they are right after Unicode text), and recovery at the next
// `;` so that one run reports several errors.
#include "parse_helpers.hpp"

using namespace test;

namespace {
std::vector<std::string> errors_of(const std::string& text) { return parse(text)->messages(); }
}  // namespace

TEST_CASE("a missing semicolon is shown right after the statement's last token") {
  CHECK(errors_of("A ≤ B\nC ≤ D;") == std::vector<std::string>{"1:6: expected `;` after the statement"});
  CHECK(errors_of("individual Door4 Door;") == std::vector<std::string>{"1:17: expected `;` after the statement"});
}

TEST_CASE("a missing concept expression names the operator it should follow, as written") {
  CHECK(errors_of("A ≤ ;") == std::vector<std::string>{"1:5: expected a concept expression after `≤`"});
  CHECK(errors_of("A <= ;") == std::vector<std::string>{"1:6: expected a concept expression after `<=`"});
  CHECK(errors_of("Foo ↦ ;") == std::vector<std::string>{"1:7: expected a concept expression after `↦`"});
  CHECK(errors_of("Foo -> B ⊓ ;") == std::vector<std::string>{"1:12: expected a concept expression after `⊓`"});
  CHECK(errors_of("init ;") == std::vector<std::string>{"1:6: expected a concept expression after `init`"});
  CHECK(errors_of("goal G: ;") == std::vector<std::string>{"1:9: expected a goal after `:`"});
}

TEST_CASE("errors inside concept expressions") {
  CHECK(errors_of("∀R C ↦ D;") == std::vector<std::string>{"1:4: expected `.` after the role name"});
  CHECK(errors_of("A ↦ ∃ₖ ;") == std::vector<std::string>{"1:8: expected a role name after `∃ₖ`"});
  CHECK(errors_of("A ↦ ∃R.a;") == std::vector<std::string>{"1:8: expected `{` before the individual name"});
  CHECK(errors_of("A ↦ (B ⊓ C;") == std::vector<std::string>{"1:11: expected `)` closing the parenthesis"});
  CHECK(errors_of("notₖ ↦ A;") == std::vector<std::string>{"1:6: expected a sensed proposition after `notₖ`"});
}

TEST_CASE("statement-level errors") {
  CHECK(errors_of("A ⊓ B ≤ C;") ==
        std::vector<std::string>{
            "1:7: only a concept name can stand left of `≤`; a rule `↦` takes any concept expression"});
  CHECK(errors_of("⊤ ⊑ A;") ==
        std::vector<std::string>{
            "1:3: only a concept name can stand left of `⊑`; a rule `↦` takes any concept expression"});
  CHECK(errors_of("Foo;") == std::vector<std::string>{"1:4: expected `↦`, `≤` or `≐` after the concept expression"});
  CHECK(errors_of("123;") == std::vector<std::string>{"1:1: expected a statement, found `123`"});
  CHECK(errors_of("}") == std::vector<std::string>{"1:1: unexpected `}`: no family is open here"});
  CHECK(errors_of("concept A, ;") == std::vector<std::string>{"1:12: expected a concept name after `,`"});
  CHECK(errors_of("disjoint A;") ==
        std::vector<std::string>{"1:11: expected `,` and a second concept name (disjoint takes two or more)"});
  CHECK(errors_of("sensing S senses P Q;") ==
        std::vector<std::string>{"1:20: expected `/` between the sensed proposition and its negation"});
  CHECK(errors_of("sensing S P / Q;") ==
        std::vector<std::string>{"1:11: expected `senses` after the sensing action's name"});
  CHECK(errors_of("moving M cost x;") == std::vector<std::string>{"1:15: expected a number after `cost`"});
  CHECK(errors_of("sensing S senses P / N prior 1.5;") ==
        std::vector<std::string>{"1:30: expected a probability between 0 and 1 after `prior`"});
  CHECK(errors_of("moving M = F(a b);") == std::vector<std::string>{"1:16: expected `)` after the arguments"});
  CHECK(errors_of("persist A through ;") ==
        std::vector<std::string>{"1:19: expected `moving`, `all` or action names after `through`"});
  CHECK(errors_of("persist A B;") == std::vector<std::string>{"1:11: expected `through` after the persisting concepts"});
  CHECK(errors_of("sense S C;") == std::vector<std::string>{"1:9: expected `when` after the sensing action's name"});
  CHECK(errors_of("include office.kb;") ==
        std::vector<std::string>{"1:9: expected a file name in double quotes after `include`"});
  CHECK(errors_of("include \"office.kb\n;") == std::vector<std::string>{"1:19: expected `\"` closing the file name"});
  CHECK(errors_of("for X 1 { A ≤ B; }") == std::vector<std::string>{"1:7: expected `in` after the family's variables"});
  CHECK(errors_of("for X in 1 A ≤ B;") ==
        std::vector<std::string>{"1:12: expected `{` before the family's statements"});
  CHECK(errors_of("for X in 1 { A ≤ B;") == std::vector<std::string>{"1:20: expected `}` closing the family"});
  CHECK(errors_of("A ≤ Room$;") == std::vector<std::string>{"1:10: expected a family variable name after `$`"});
}

TEST_CASE("a misspelt statement keyword gets a hint") {
  auto p = parse("Concept A, B;\nsensng S senses P / N;");
  CHECK(p->messages() == std::vector<std::string>{
                             "1:9: expected `↦`, `≤` or `≐` after the concept expression",
                             "2:8: expected `↦`, `≤` or `≐` after the concept expression",
                         });
  const auto& d = p->diagnostics.diagnostics();
  REQUIRE(d.size() == 2);
  REQUIRE(d[0].notes.size() == 1);
  CHECK(shown(d[0].notes[0]) == "help: did you mean the keyword `concept`?");
  REQUIRE(d[1].notes.size() == 1);
  CHECK(shown(d[1].notes[0]) == "help: did you mean the keyword `sensing`?");
  CHECK(parse("Corridor1;")->diagnostics.diagnostics().at(0).notes.empty());
}

TEST_CASE("hints for a spaced sensing outcome, action parts out of order, a list ended by a comma") {
  auto p = parse("A ↦ ∃ₖ SenseOpenDoor4 +;\nsensing S senses P / N cost 1 prior 0.5 = B(x);\nA ≤ B cost 1;");
  CHECK(p->messages() == std::vector<std::string>{
                             "1:22: expected `;` after the statement",
                             "2:40: expected `;` after the statement",
                             "3:6: expected `;` after the statement",
                         });
  const auto& d = p->diagnostics.diagnostics();
  REQUIRE(d.size() == 3);
  REQUIRE(d[0].notes.size() == 1);
  CHECK(shown(d[0].notes[0]) ==
        "help: write a sensing outcome right after the action's name, without a space: `SenseOpenDoor4+`");
  REQUIRE(d[1].notes.size() == 1);
  CHECK(shown(d[1].notes[0]) ==
        "help: the optional parts of an action come in this order: `= Behavior(...)` (with its `timeout N s`), "
        "`cost N`, `prior P` (sensing only)");
  CHECK(d[2].notes.empty());
  CHECK(errors_of("persist A, through M;") == std::vector<std::string>{"1:12: expected a concept name after `,`"});
  CHECK(errors_of("for X, in 1 { A ≤ B; }") == std::vector<std::string>{"1:8: expected a variable name after `,`"});
}

TEST_CASE("reserved words are not names") {
  CHECK(errors_of("concept role;") ==
        std::vector<std::string>{"1:9: expected a concept name after `concept`, but `role` is a reserved word"});
  CHECK(errors_of("moving and;") ==
        std::vector<std::string>{"1:8: expected an action name after `moving`, but `and` is a reserved word"});
  CHECK(errors_of("A ≤ B ⊓ top ⊓ or;") ==
        std::vector<std::string>{"1:15: expected a concept expression after `⊓`, but `or` is a reserved word"});
}

TEST_CASE("columns count code points after Unicode text on the same line") {
  // `∀`, `≤` and `⊓` are three bytes each but one column.
  CHECK(errors_of("∀R.A ⊓ B ≤ C;") ==
        std::vector<std::string>{
            "1:10: only a concept name can stand left of `≤`; a rule `↦` takes any concept expression"});
  CHECK(errors_of("X ↦ ∀R.A ⊓ ∃ₖ S ⊓ ;") ==
        std::vector<std::string>{"1:19: expected a concept expression after `⊓`"});
}

TEST_CASE("stray bytes and invalid UTF-8 are unexpected characters, never a crash") {
  CHECK(errors_of("A ≤ é;") == std::vector<std::string>{"1:5: unexpected character `é` (U+00E9)"});
  CHECK(errors_of("A \xff B;") == std::vector<std::string>{"1:3: unexpected byte 0xff (the text is not valid UTF-8)"});
  CHECK(errors_of("A ≤ B\x01;") == std::vector<std::string>{"1:6: unexpected control character U+0001"});
  CHECK(errors_of("# hello\nA ≤ B;") == std::vector<std::string>{"1:1: unexpected character `#`"});
  CHECK(errors_of(std::string("A ≤ B;\0", 9)) == std::vector<std::string>{"1:7: unexpected control character U+0000"});
  // A truncated multi-byte sequence at the end of the text.
  CHECK(errors_of("A ≤ B; \xe2\x8a") == std::vector<std::string>{"1:8: unexpected byte 0xe2 (the text is not valid UTF-8)"});
  auto p = parse("A ≤ é;");
  REQUIRE(p->diagnostics.diagnostics().size() == 1);
  REQUIRE(p->diagnostics.diagnostics()[0].notes.size() == 1);
  CHECK(shown(p->diagnostics.diagnostics()[0].notes[0]) == "note: expected a concept expression after `≤`");
}

TEST_CASE("symbols of other notations get a hint at what to write instead") {
  auto p = parse("CloseToDoor4 ⪯ Corridor1;\nA → B;\ninclude “office.kb”;\nA\u00A0≤ B;");
  CHECK(p->messages() == std::vector<std::string>{
                             "1:14: unexpected character `⪯` (U+2AAF)",
                             "2:3: unexpected character `→` (U+2192)",
                             "3:9: unexpected character `“` (U+201C)",
                             "4:2: unexpected character `\u00A0` (U+00A0)",
                         });
  const auto& d = p->diagnostics.diagnostics();
  REQUIRE(d.size() == 4);
  REQUIRE(d[0].notes.size() == 2);
  CHECK(shown(d[0].notes[0]) == "help: write `≤`, `⊑` or `<=` for a specialization");
  CHECK(shown(d[1].notes[0]) == "help: write `↦` or `->` for a rule");
  CHECK(shown(d[2].notes[0]) == "help: write straight double quotes `\"` around a file name");
  CHECK(shown(d[3].notes[0]) == "help: write a plain space");
}

TEST_CASE("a UTF-8 byte order mark at the start of a file is skipped") {
  auto p = parse("\xEF\xBB\xBF" "A ≤ B;\nC ≤ ;");
  CHECK(p->messages() == std::vector<std::string>{"2:5: expected a concept expression after `≤`"});
  REQUIRE(p->kb.statements.size() == 1);
  CHECK(p->kb.statements[0].get().which() == 1);
}

TEST_CASE("an unterminated block comment is reported where it starts") {
  CHECK(errors_of("A ≤ B;\n/* no end\nC ≤ D;") ==
        std::vector<std::string>{"2:1: unterminated comment: `/*` without `*/`"});
}

TEST_CASE("recovery: one run reports every syntax error and keeps the good statements") {
  auto p = parse(
      "concept A, ;\n"          // 1
      "B ≤ C;\n"                // 2 fine
      "D ↦ ;\n"                 // 3
      "for X in 1, 2 {\n"       // 4
      "  E$X ≤ ;\n"             // 5 error inside a family
      "  F$X ≤ G;\n"            // 6 fine, expanded twice
      "}\n"
      "H ≤ I ⊓ ⊓ J;\n"          // 8
      "K ≤ L;\n");              // 9 fine
  CHECK(p->messages() == std::vector<std::string>{
                             "1:12: expected a concept name after `,`",
                             "3:5: expected a concept expression after `↦`",
                             "5:9: expected a concept expression after `≤`",
                             "8:9: expected a concept expression after `⊓`",
                         });
  CHECK(p->source() == "B <= C;\nF1 <= G;\nF2 <= G;\nK <= L;\n");
}

TEST_CASE("recovery skips a family whose header is broken, and parses on") {
  auto p = parse("for X in { A ≤ B; C ≤ D; }\nE ≤ F;");
  CHECK(p->messages() == std::vector<std::string>{"1:10: expected a value after `in`"});
  CHECK(p->source() == "E <= F;\n");
}

TEST_CASE("recovery treats the braces of ∃R.{a} and ${X} as part of the statement") {
  auto p = parse("A ≤ ⊓ ∃R.{a};\nB ≤ C;\nfor X in 1 { D ≤ ⊓ Room${X}; E$X ≤ F; }");
  CHECK(p->messages() == std::vector<std::string>{
                             "1:5: expected a concept expression after `≤`",
                             "3:18: expected a concept expression after `≤`",
                         });
  CHECK(p->source() == "B <= C;\nE1 <= F;\n");
}

TEST_CASE("deep nesting is an error, not a stack overflow") {
  std::string deep = "A ↦ " + std::string(5000, '(') + "B;\nC ≤ D;";
  auto p = parse(deep);
  REQUIRE(p->messages().size() == 1);
  CHECK(p->messages()[0] == "1:105: this nests too deeply (more than 100 levels)");
  CHECK(p->source() == "C <= D;\n");
  std::string families;
  for (int i = 0; i < 300; ++i) families += "for X in 1 {";
  families += "A ≤ B;" + std::string(300, '}') + "\nC ≤ D;";
  auto q = parse(families);
  REQUIRE(q->messages().size() == 1);
  CHECK(q->messages()[0].ends_with("this nests too deeply (more than 100 levels)"));
  CHECK(q->source() == "C <= D;\n");
}

TEST_CASE("concept expressions from the command line report errors against their origin") {
  tino::SourceManager sources;
  tino::DiagnosticEngine diagnostics(sources);
  CHECK_FALSE(tino::parse_concept_text("<command line>", "Corridor1 ⊓", sources, diagnostics).has_value());
  CHECK_FALSE(tino::parse_concept_text("<command line>", "A B", sources, diagnostics).has_value());
  CHECK_FALSE(tino::parse_concept_text("<command line>", "", sources, diagnostics).has_value());
  REQUIRE(diagnostics.diagnostics().size() == 3);
  CHECK(diagnostics.diagnostics()[0].message == "expected a concept expression after `⊓`");
  CHECK(diagnostics.position(*diagnostics.diagnostics()[0].loc) == "<command line>:1:12");
  CHECK(diagnostics.diagnostics()[1].message == "unexpected `B` after the concept expression");
  CHECK(diagnostics.position(*diagnostics.diagnostics()[1].loc) == "<command line>:1:3");
  CHECK(diagnostics.diagnostics()[2].message == "expected a concept expression");
}

TEST_CASE("a rendered syntax error shows the line and a caret under the offending token") {
  auto p = parse("concept A;\nCorridor1 ↦ ∃ₖ FollowC1ToC5 ⊓ role;\n", "kb/office.kb");
  CHECK(p->diagnostics.render() ==
        "error: expected a concept expression after `⊓`, but `role` is a reserved word\n"
        "  --> kb/office.kb:2:31\n"
        "  |\n"
        "2 | Corridor1 ↦ ∃ₖ FollowC1ToC5 ⊓ role;\n"
        "  |                               ^^^^\n");
}
