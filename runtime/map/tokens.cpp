#include "map/tokens.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tino::map {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_words(std::string_view s, std::string_view separators) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = s.find_first_not_of(separators, i);
    if (b == std::string_view::npos) break;
    auto e = s.find_first_of(separators, b);
    if (e == std::string_view::npos) e = s.size();
    out.emplace_back(s.substr(b, e - b));
    i = e;
  }
  return out;
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ' || s[i] == '\t') { ++i; continue; }
    if (s[i] == '"') {
      const auto e = s.find('"', i + 1);
      if (e == std::string_view::npos) throw std::invalid_argument("unterminated quoted string");
      out.push_back({std::string(s.substr(i + 1, e - i - 1)), true});
      i = e + 1;
      continue;
    }
    auto e = s.find_first_of(" \t", i);
    if (e == std::string_view::npos) e = s.size();
    out.push_back({std::string(s.substr(i, e - i)), false});
    i = e;
  }
  return out;
}

std::optional<double> parse_number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  // strtod needs a terminated string; a map's numbers are short.
  const std::string copy(s);
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace tino::map
