#pragma once
// tinoc's exit codes, grouped by meaning (documented in the README; a test
// asserts them). Scripts depend on these.

namespace tino::driver {

enum ExitCode : int {
  exit_success = 0,         // everything asked for was produced
  exit_input_error = 1,     // a diagnosed error in the KB or the goal (including "no plan")
  exit_usage_error = 2,     // bad command line
  exit_internal_error = 70, // a bug in tinoc (an exception escaped); please report it
};

}  // namespace tino::driver
