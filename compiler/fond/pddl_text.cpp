#include "fond/pddl_text.hpp"

#include <fmt/format.h>

#include <cctype>
#include <utility>

namespace tino::fond {
namespace {

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

std::string PddlNames::make(std::string_view prefix, std::string_view name) {
  std::string base(prefix);
  for (char ch : name) base += std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' ? ch : '_';
  if (base.empty() || !std::isalpha(static_cast<unsigned char>(base.front()))) base = "a-" + base;
  std::string candidate = base;
  for (int suffix = 2; !used_.insert(lower(candidate)).second; ++suffix) candidate = fmt::format("{}-{}", base, suffix);
  return candidate;
}

std::string ascii(std::string_view text) {
  static const std::pair<std::string_view, std::string_view> spellings[] = {
      {"⊓", "and"}, {"⊔", "or"}, {"∀", "all "}, {"∃ₖ", "exists_K "}, {"∃", "exists "}, {"notₖ", "not_K "},
      {"⊤", "top"}, {"↦", "->"}, {"≤", "<="}, {"⊑", "<="}, {"≐", "=="}, {"⁺", "+"}, {"⁻", "-"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [symbol, spelling] : spellings) {
      if (text.substr(i, symbol.size()) == symbol) {
        out += spelling;
        i += symbol.size();
        replaced = true;
        break;
      }
    }
    if (replaced) continue;
    unsigned char ch = static_cast<unsigned char>(text[i++]);
    out += ch == '\n' ? ' ' : ch < 0x80 ? static_cast<char>(ch) : '?';
  }
  return out;
}

std::string conjoin(const std::vector<std::string>& parts) {
  if (parts.size() == 1) return parts.front();
  return fmt::format("(and{}{})", parts.empty() ? "" : " ", fmt::join(parts, " "));
}

}  // namespace tino::fond
