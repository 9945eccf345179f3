// Includes: relative paths, missing files, self-inclusion chains, and
// diamonds read once.
#include <filesystem>
#include <fstream>

#include "parse_helpers.hpp"

using namespace test;
namespace fs = std::filesystem;

namespace {

// A fresh folder under the build tree for one test's files.
fs::path scratch_folder(const std::string& name) {
  fs::path dir = fs::path(TINO_BINARY_DIR) / "test-frontend-includes" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::unique_ptr<Parsed> parse_file(const fs::path& path) {
  auto parsed = std::make_unique<Parsed>();
  parsed->kb = tino::parse_kb_file(path.string(), parsed->sources, parsed->diagnostics);
  return parsed;
}

}  // namespace

TEST_CASE("an included file's statements stand at the place of its include") {
  fs::path dir = scratch_folder("order");
  write(dir / "office.kb", "concept Corridor;\ninclude \"rooms/rooms.kb\";\n");
  write(dir / "rooms" / "rooms.kb", "for X in 1, 2 { Room$X ≤ Room; }\n");
  write(dir / "mail.kb", "concept Mail;\ninclude \"office.kb\";\ninit Corridor;\n");
  auto p = parse_file(dir / "mail.kb");
  INFO(p->diagnostics.render());
  CHECK_FALSE(p->diagnostics.has_errors());
  CHECK(p->source() == "concept Mail;\nconcept Corridor;\nRoom1 <= Room;\nRoom2 <= Room;\ninit Corridor;\n");
  const auto& room2 = statement_as<ast::Specialization>(*p, 3);
  CHECK(p->diagnostics.position(room2.loc) == (dir / "rooms" / "rooms.kb").string() + ":1:17");
}

TEST_CASE("a missing included file is an error at the include, with the reason") {
  fs::path dir = scratch_folder("missing");
  write(dir / "a.kb", "concept A;\ninclude \"nothere.kb\";\nconcept B;\n");
  auto p = parse_file(dir / "a.kb");
  CHECK(p->messages() ==
        std::vector<std::string>{"2:1: cannot open included file `nothere.kb`: No such file or directory"});
  CHECK(p->source() == "concept A;\nconcept B;\n");
  write(dir / "b.kb", "include \"sub\";\n");
  fs::create_directories(dir / "sub");
  CHECK(parse_file(dir / "b.kb")->messages() ==
        std::vector<std::string>{"1:1: cannot open included file `sub`: it is a directory"});
}

TEST_CASE("a missing top-level file is an error without a location") {
  auto p = parse_file(fs::path(TINO_BINARY_DIR) / "no-such-file.kb");
  REQUIRE(p->diagnostics.diagnostics().size() == 1);
  CHECK_FALSE(p->diagnostics.diagnostics()[0].loc.has_value());
  CHECK(p->diagnostics.diagnostics()[0].message.ends_with("no-such-file.kb`: No such file or directory"));
}

TEST_CASE("a file that includes itself, directly or through a chain") {
  fs::path dir = scratch_folder("cycle");
  write(dir / "self.kb", "concept A;\ninclude \"self.kb\";\n");
  auto direct = parse_file(dir / "self.kb");
  std::string self = (dir / "self.kb").string();
  CHECK(direct->messages() == std::vector<std::string>{"2:1: `" + self + "` includes itself"});

  write(dir / "a.kb", "include \"b.kb\";\nconcept A;\n");
  write(dir / "b.kb", "concept B;\ninclude \"c.kb\";\n");
  write(dir / "c.kb", "include \"./a.kb\";\nconcept C;\n");
  auto chain = parse_file(dir / "a.kb");
  std::string a = (dir / "a.kb").string(), b = (dir / "b.kb").string(), c = (dir / "c.kb").string();
  REQUIRE(chain->diagnostics.diagnostics().size() == 1);
  const tino::Diagnostic& d = chain->diagnostics.diagnostics()[0];
  CHECK(d.message == "`" + a + "` includes itself");
  CHECK(chain->diagnostics.position(*d.loc) == c + ":1:1");
  // The chain, each include with its line.
  REQUIRE(d.notes.size() == 2);
  CHECK(d.notes[0].message == "`" + a + "` includes `" + b + "`");
  CHECK(chain->diagnostics.position(*d.notes[0].loc) == a + ":1:1");
  CHECK(d.notes[1].message == "`" + b + "` includes `" + c + "`");
  CHECK(chain->diagnostics.position(*d.notes[1].loc) == b + ":2:1");
  std::string shown = chain->diagnostics.render();
  CHECK(shown.find("= note: included from " + b + ":2\n") != std::string::npos);
  CHECK(shown.find("= note: included from " + a + ":1\n") != std::string::npos);
  CHECK(chain->source() == "concept B;\nconcept C;\nconcept A;\n");
}

TEST_CASE("a file included twice on different paths is read once, silently") {
  fs::path dir = scratch_folder("diamond");
  write(dir / "base.kb", "concept Base;\n");
  write(dir / "left" / "left.kb", "include \"../base.kb\";\nconcept Left;\n");
  write(dir / "right.kb", "include \"./left/../base.kb\";\nconcept Right;\n");
  write(dir / "top.kb", "include \"left/left.kb\";\ninclude \"right.kb\";\ninclude \"base.kb\";\n");
  auto p = parse_file(dir / "top.kb");
  CHECK(p->messages().empty());
  CHECK(p->source() == "concept Base;\nconcept Left;\nconcept Right;\n");
}

TEST_CASE("text in memory resolves includes relative to its display path") {
  fs::path dir = scratch_folder("memory");
  write(dir / "inc.kb", "concept Included;\n");
  auto p = parse("include \"inc.kb\";\nconcept Own;", (dir / "virtual.kb").string());
  CHECK(p->messages().empty());
  CHECK(p->source() == "concept Included;\nconcept Own;\n");
  tino::SourceManager sources;
  tino::DiagnosticEngine diagnostics(sources);
  auto off = tino::parse_kb_text((dir / "virtual.kb").string(), "include \"inc.kb\";", sources, diagnostics,
                                 {.follow_includes = false});
  CHECK(off.statements.empty());
  REQUIRE(diagnostics.diagnostics().size() == 1);
  CHECK(diagnostics.diagnostics()[0].message == "`include \"inc.kb\"` is not followed here (includes are disabled)");
}
