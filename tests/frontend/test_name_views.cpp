// An AST's names are views (ast::Identifier::text): into a KB file's text,
// or into the names the SourceManager keeps for family expansion. They must
// stay valid, and point where they should, for as long as the SourceManager,
// however many files and names are added after them.
#include "parse_helpers.hpp"

using namespace test;

namespace {

// True if `view` lies inside `text`'s bytes.
bool views_into(std::string_view view, std::string_view text) {
  return view.data() >= text.data() && view.data() + view.size() <= text.data() + text.size();
}

}  // namespace

TEST_CASE("a name is a view into the KB text, not a copy") {
  auto p = parse_ok("concept Corridor1, CloseToDoor4AtTheEndOfTheCorridor;");
  const auto& decl = statement_as<ast::ConceptDecl>(*p, 0);
  REQUIRE(decl.names.size() == 2);
  std::string_view text = p->sources.file(0).text();
  CHECK(decl.names[1].text == "CloseToDoor4AtTheEndOfTheCorridor");
  CHECK(views_into(decl.names[0].text, text));
  CHECK(views_into(decl.names[1].text, text));
  CHECK(decl.names[1].text.data() == text.data() + decl.names[1].loc.begin);
}

TEST_CASE("names in a short file stay valid when many files are added after it") {
  // A text of a few bytes is kept inside its std::string; were the files in
  // a vector, adding files would move it and leave the AST's views dangling
  // (the sanitizer build reads them).
  auto p = parse_ok("concept A;");
  for (int i = 0; i < 200; ++i) p->sources.add(fmt::format("more{}.kb", i), "concept B;");
  const auto& decl = statement_as<ast::ConceptDecl>(*p, 0);
  REQUIRE(decl.names.size() == 1);
  CHECK(decl.names[0].text == "A");
  CHECK(views_into(decl.names[0].text, p->sources.file(0).text()));
  CHECK(p->source() == "concept A;\n");
}

TEST_CASE("names made by expanding a family are kept by the SourceManager") {
  auto p = parse_ok("concept Room;\nfor X in 1, 22 { Room$X ≤ Room; }");
  const auto& first = statement_as<ast::Specialization>(*p, 1);
  const auto& second = statement_as<ast::Specialization>(*p, 2);
  CHECK(first.name.text == "Room1");
  CHECK(second.name.text == "Room22");
  // Not in the text, which says `Room$X`; the unsubstituted `Room` is.
  CHECK_FALSE(views_into(first.name.text, p->sources.file(0).text()));
  REQUIRE(first.parent.terms.size() == 1);
  CHECK(views_into(name_view(first.parent.terms[0]), p->sources.file(0).text()));
  for (int i = 0; i < 200; ++i) p->sources.keep_name(fmt::format("Other{}", i));
  CHECK(first.name.text == "Room1");
  CHECK(second.name.text == "Room22");
}
