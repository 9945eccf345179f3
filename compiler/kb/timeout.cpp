#include "kb/timeout.hpp"

#include <cmath>

#include <fmt/format.h>

namespace tino::kb {

namespace {

constexpr double longest_ms = 24.0 * 3600.0 * 1000.0;

// "30 s", "250 ms": a duration as the user reads it.
std::string spoken(std::chrono::milliseconds duration) {
  if (duration.count() % 1000 == 0) return fmt::format("{} s", duration.count() / 1000);
  return fmt::format("{} ms", duration.count());
}

}  // namespace

std::optional<std::chrono::milliseconds> binding_timeout(const ast::BindingTimeout& timeout,
                                                         DiagnosticEngine& diagnostics) {
  double scale = 0;
  if (timeout.unit.text == "s") scale = 1000;
  else if (timeout.unit.text == "ms") scale = 1;
  else {
    diagnostics.error(fmt::format("unknown unit `{}` for a timeout", timeout.unit.text), timeout.unit.loc)
        .help("write the timeout in seconds or milliseconds: `timeout 30 s`, `timeout 500 ms`");
    return std::nullopt;
  }
  const double ms = timeout.amount * scale;
  if (!(ms > 0)) {
    diagnostics.error("a timeout must be longer than zero", timeout.loc)
        .help("leave the timeout out for a behavior that may run as long as it needs");
    return std::nullopt;
  }
  if (ms > longest_ms) {
    diagnostics.error("a timeout must be at most 24 h", timeout.loc)
        .help("leave the timeout out for a behavior that may run as long as it needs");
    return std::nullopt;
  }
  const auto cycle = static_cast<double>(executor_cycle.count());
  const auto cycles = static_cast<long long>(std::ceil(ms / cycle - 1e-9));
  const std::chrono::milliseconds rounded{cycles * executor_cycle.count()};
  if (std::abs(static_cast<double>(rounded.count()) - ms) > 1e-6)
    diagnostics.warning(fmt::format("this timeout is rounded up to {}", spoken(rounded)), timeout.loc)
        .note(fmt::format("the executor tests timeouts once per cycle of {} ms", executor_cycle.count()));
  return rounded;
}

}  // namespace tino::kb
