#include "drive/script.hpp"

#include <charconv>
#include <cstdlib>

#include <fmt/format.h>

namespace tino::drive {
namespace {

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::optional<double> number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<std::vector<Step>> parse_script(std::string_view text, ScriptError& error) {
  std::vector<Step> steps;
  std::size_t index = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    auto end = text.find_first_of(";\n", start);
    if (end == std::string_view::npos) end = text.size();
    auto statement = text.substr(start, end - start);
    if (const auto hash = statement.find('#'); hash != std::string_view::npos) statement = statement.substr(0, hash);
    start = end + 1;
    const auto w = words(statement);
    if (w.empty()) continue;
    ++index;
    const auto bad = [&](std::string message) {
      error = {index, std::move(message)};
      return std::nullopt;
    };
    const auto args = [&](std::size_t n) -> std::optional<std::vector<double>> {
      if (w.size() != n + 1) return std::nullopt;
      std::vector<double> v;
      for (std::size_t i = 1; i < w.size(); ++i) {
        const auto x = number(w[i]);
        if (!x) return std::nullopt;
        v.push_back(*x);
      }
      return v;
    };
    const auto& verb = w[0];
    if (verb == "stop" || verb == "seto") {
      if (w.size() != 1) return bad(fmt::format("`{}` takes no argument", verb));
      steps.push_back({verb == "stop" ? Step::Kind::stop : Step::Kind::seto});
    } else if (verb == "sonar") {
      if (w.size() != 2 || (w[1] != "on" && w[1] != "off")) return bad("`sonar` takes `on` or `off`");
      steps.push_back({Step::Kind::sonar, w[1] == "on" ? 1.0 : 0.0});
    } else if (verb == "vel" || verb == "rvel" || verb == "head" || verb == "wait") {
      const auto v = args(1);
      if (!v) return bad(fmt::format("`{}` takes one number", verb));
      const auto kind = verb == "vel" ? Step::Kind::vel : verb == "rvel" ? Step::Kind::rvel
                      : verb == "head" ? Step::Kind::head : Step::Kind::wait;
      if (kind == Step::Kind::wait && (*v)[0] < 0) return bad("`wait` needs a non-negative number of seconds");
      steps.push_back({kind, (*v)[0]});
    } else if (verb == "vel2") {
      const auto v = args(2);
      if (!v) return bad("`vel2` takes two numbers: left and right wheel mm/s");
      steps.push_back({Step::Kind::vel2, (*v)[0], (*v)[1]});
    } else {
      return bad(fmt::format("unknown command `{}` (known: vel, rvel, head, vel2, stop, wait, sonar, seto)", verb));
    }
  }
  return steps;
}

}  // namespace tino::drive
