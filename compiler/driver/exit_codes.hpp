#pragma once
// tinoc's exit codes, grouped by meaning like Fast Downward's (docs/tinoc.md
// has the table; tests/compiler/test_exit_codes.cpp asserts each). Scripts
// depend on these: a new meaning gets a new code, a code never changes.

#include "frontend/diagnostics.hpp"

namespace tino::driver {

enum ExitCode : int {
  exit_success = 0,          // everything asked for was produced (warnings allowed)
  exit_input_error = 1,      // the KB, a goal or an initial state is wrong or unreadable
  exit_usage_error = 2,      // bad command line
  exit_no_plan = 3,          // no plan reaches a goal, or no strong one under --strong
  exit_resource_limit = 4,   // a limit was reached: the FOE grew past --max-states
  exit_output_error = 5,     // an output file could not be written
  exit_internal_error = 70,  // a bug in tinoc (an exception escaped, a plan failed validation)
};

// The code of a run that reported these diagnostics. When errors of several
// kinds were reported, the first kind in this order decides: internal, input,
// resource, output, no plan (a wrong KB explains a missing plan, not the
// other way round).
inline ExitCode exit_code_for(const DiagnosticEngine& diagnostics) {
  if (!diagnostics.has_errors()) return exit_success;
  if (diagnostics.has_error_of(ErrorCategory::internal)) return exit_internal_error;
  if (diagnostics.has_error_of(ErrorCategory::input)) return exit_input_error;
  if (diagnostics.has_error_of(ErrorCategory::resource)) return exit_resource_limit;
  if (diagnostics.has_error_of(ErrorCategory::output)) return exit_output_error;
  return exit_no_plan;
}

}  // namespace tino::driver
