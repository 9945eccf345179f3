#include "codegen/names.hpp"

#include <cctype>
#include <regex>
#include <set>
#include <sstream>

namespace tino::codegen {

namespace {

bool is_identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

bool is_colbert_constant(std::string_view token) {
  bool has_letter = false;
  for (char c : token) {
    if (std::islower(static_cast<unsigned char>(c))) return false;
    if (std::isupper(static_cast<unsigned char>(c))) has_letter = true;
  }
  return has_letter;
}

std::string strip_comments(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.substr(i, 2) == "/*") {
      auto end = text.find("*/", i + 2);
      if (end == std::string_view::npos) break;
      i = end + 1;
    } else if (text.substr(i, 2) == "//") {
      auto end = text.find('\n', i);
      if (end == std::string_view::npos) break;
      i = end - 1;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::string cpp_identifier(std::string_view name) {
  std::string id;
  for (char c : name) id += is_identifier_char(c) && static_cast<unsigned char>(c) < 0x80 ? c : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id.front()))) id.insert(id.begin(), '_');
  return id;
}

bool is_cpp_keyword(std::string_view word) {
  static const std::set<std::string, std::less<>> keywords{
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
      "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return keywords.contains(word);
}

std::string activity_name(const plan::ConditionalPlan& plan) { return "COND_PLAN_FOR_" + cpp_identifier(plan.goal_name); }

std::string colbert_name(std::string_view kb_action) {
  std::string name = cpp_identifier(kb_action);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

std::string thesis_abbreviation(std::string_view colbert) {
  static const std::regex corridor{"CORRIDOR([0-9]+)"};
  static const std::regex door{"DOOR([0-9]+)"};
  static const std::regex to_between_places{"([A-Z][0-9]+)TO([A-Z][0-9])"};
  static const std::regex sense_open{"SENSE(?:O?PEND|OPEN)([0-9]+)"};
  std::string name{colbert};
  name = std::regex_replace(name, corridor, "C$1");
  name = std::regex_replace(name, door, "D$1");
  // Applied twice so that chains (`C1TOC5TOD6`) lose every `TO`.
  name = std::regex_replace(name, to_between_places, "$1$2");
  name = std::regex_replace(name, to_between_places, "$1$2");
  name = std::regex_replace(name, sense_open, "SENSEOPEND$1");
  return name;
}

std::string normalise_colbert_listing(std::string_view listing) {
  static const std::regex ocr_off{"([0-9])0ff$"};
  // A KB's timeouts are not part of the plan: the thesis's listings have none.
  static const std::regex start_timeout{"^(\\s*start [A-Za-z0-9_]+) timeout [0-9]+;"};
  std::istringstream lines{strip_comments(listing)};
  std::string line;
  std::string out;
  while (std::getline(lines, line)) {
    line = std::regex_replace(line, start_timeout, "$1;");
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::string normal;
    for (std::size_t i = 0; i < line.size();) {
      if (!is_identifier_char(line[i])) {
        normal += line[i++];
        continue;
      }
      std::size_t end = i;
      while (end < line.size() && is_identifier_char(line[end])) ++end;
      std::string token = line.substr(i, end - i);
      token = is_colbert_constant(token) ? thesis_abbreviation(token) : std::regex_replace(token, ocr_off, "$1Off");
      normal += token;
      i = end;
    }
    out += normal;
    out += '\n';
  }
  return out;
}

}  // namespace tino::codegen
