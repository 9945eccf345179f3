#pragma once
// Word and quoted-string splitting for the map format's header lines.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tino::map {

struct Token {
  std::string text;
  bool quoted = false;
};

std::string_view trim(std::string_view s);
std::vector<std::string> split_words(std::string_view s, std::string_view separators);
// Splits on blanks; "..." is one token. Throws std::invalid_argument on an unterminated quote.
std::vector<Token> tokenize(std::string_view s);
std::optional<double> parse_number(std::string_view s);

}  // namespace tino::map
