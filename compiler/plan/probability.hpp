#pragma once
// A probability as tinoc prints it: four significant digits, but never
// rounded to 1 or 0 when it is not exactly that (a weak plan that succeeds
// with 0.9999995 must not read "probability 1").

#include <fmt/format.h>

#include <string>

namespace tino::plan {

inline std::string probability_text(double p) {
  auto rounds_away = [&](const std::string& text) { return (p < 1 && text == "1") || (p > 0 && text == "0"); };
  std::string text = fmt::format("{:.4g}", p);
  if (!rounds_away(text)) return text;
  // The first precision that tells p from 1 (or 0), and one digit more so
  // that the last digit shown is not itself a rounding down.
  int digits = 5;
  while (digits < 16 && rounds_away(fmt::format("{:.{}g}", p, digits))) ++digits;
  return fmt::format("{:.{}g}", p, digits + 1);
}

}  // namespace tino::plan
