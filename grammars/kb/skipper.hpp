#pragma once
// What the grammar skips between tokens: ASCII white space, `// ...` and
// `/* ... */`. Written by hand instead of with x3::space because X3's
// standard-encoding classifiers assert on bytes >= 0x80 (UTF-8 text) in a
// build without NDEBUG.

#include <boost/spirit/home/x3/core/parser.hpp>
#include <boost/spirit/home/x3/support/unused.hpp>

#include "grammars/kb/parse_state.hpp"

namespace tino::grammar {

namespace x3 = boost::spirit::x3;

struct skipper_parser : x3::parser<skipper_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;

  // Where to record an unterminated `/*` (the skipper itself cannot report).
  ParseState* state = nullptr;

  template <typename Iterator, typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const&, RContext&, Attribute&) const {
    Iterator const start = first;
    while (first != last) {
      char const c = *first;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
        ++first;
      } else if (c == '/' && first + 1 != last && first[1] == '/') {
        while (first != last && *first != '\n' && *first != '\r') ++first;
      } else if (c == '/' && first + 1 != last && first[1] == '*') {
        Iterator const comment = first;
        first += 2;
        while (first != last && !(*first == '*' && first + 1 != last && first[1] == '/')) ++first;
        if (first == last) {
          if (state != nullptr && state->unterminated_comment == nullptr) state->unterminated_comment = comment;
        } else {
          first += 2;
        }
      } else {
        break;
      }
    }
    return first != start;
  }
};

}  // namespace tino::grammar
