#pragma once
// A binding's `timeout N unit` made a duration: `s` or `ms`, positive, at most
// 24 h, rounded up to whole executor cycles (with a warning when it is not
// one already), since the executor tests timeouts once per cycle.

#include <chrono>
#include <optional>

#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "geometry/geometry.hpp"

namespace tino::kb {

// The runtime executor's cycle (thesis 3.2.4).
inline constexpr std::chrono::milliseconds executor_cycle = geometry::kCycle;

// The timeout in whole cycles, or nothing (after an error) when it is not a
// timeout the executor can honour.
std::optional<std::chrono::milliseconds> binding_timeout(const ast::BindingTimeout& timeout,
                                                         DiagnosticEngine& diagnostics);

}  // namespace tino::kb
