#pragma once
// A probability as tinoc prints it: four significant digits, but never
// rounded to 1 or 0 when it is not exactly that (a weak plan that succeeds
// with 0.9999995 must not read "probability 1").

#include <fmt/format.h>

#include <string>

namespace tino::plan {

inline std::string probability_text(double p) {
  std::string text = fmt::format("{:.4g}", p);
  for (int digits = 5; digits <= 17 && ((p < 1 && text == "1") || (p > 0 && text == "0")); ++digits) {
    text = fmt::format("{:.{}g}", p, digits);
  }
  return text;
}

}  // namespace tino::plan
