// tinoc: compiles a KB into its first-order extension (and, with a goal, a
// conditional plan). See the README for usage and exit codes.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "driver/compilation.hpp"
#include "driver/exit_codes.hpp"
#include "foe/foe_output.hpp"

namespace {

using namespace tino;
using driver::Compilation;

struct Options {
  std::vector<std::string> kb_paths;
  std::vector<std::string> goals;
  std::string init;
  std::string dot_path;
  std::string json_path;
  bool stats = false;
  bool check = false;
  std::size_t max_states = foe::Foe::default_max_states;
};

// Writes through a temporary file and renames it, so that a failed run
// never leaves a partial output file.
bool write_file(const std::string& path, const std::string& text, DiagnosticEngine& diagnostics) {
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return true;
  }
  std::filesystem::path target(path);
  std::filesystem::path temporary = target;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) {
      diagnostics.error(fmt::format("cannot write `{}`", path));
      return false;
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    diagnostics.error(fmt::format("cannot write `{}`: {}", path, error.message()));
    return false;
  }
  return true;
}

int finish(Compilation& compilation, int code) {
  std::cerr << compilation.diagnostics().render();
  return compilation.diagnostics().has_errors() && code == driver::exit_success ? driver::exit_input_error : code;
}

void print_stats(Compilation& compilation) {
  const reasoner::ReasonerStats stats = compilation.reasoner().stats();
  std::cout << fmt::format("concepts: {}\nroles: {}\nactions: {}\nrules (after expansion): {}\n"
                           "frame axioms kept implicit (persist): {}\n",
                           stats.concepts, compilation.model().roles.size(), compilation.model().actions.size(),
                           stats.rules, stats.implicit_frame_axioms);
  if (compilation.has_foe()) {
    std::cout << fmt::format("states: {}\nedges: {}\n", compilation.foe().size(), compilation.foe().edge_count());
  }
  std::cout << fmt::format("normal forms: {}\n", compilation.reasoner().stats().normal_forms);
  for (const driver::PhaseTime& t : compilation.times()) {
    std::cout << fmt::format("time {}: {:.3f} ms\n", t.phase, t.seconds * 1e3);
  }
}

int run(const Options& options) {
  Compilation compilation;
  if (!compilation.parse(options.kb_paths) || !compilation.elaborate() || !compilation.reason()) {
    return finish(compilation, driver::exit_input_error);
  }
  std::optional<kb::Expr> init;
  if (!options.init.empty()) {
    init = compilation.resolve_expression("<command line>", options.init);
    if (!init) return finish(compilation, driver::exit_input_error);
  }
  std::optional<kb::Expr> goal;
  if (!options.goals.empty()) {
    goal = compilation.resolve_expression("<command line>", options.goals.front());
    if (!goal) return finish(compilation, driver::exit_input_error);
  }
  if (options.check) {
    if (options.stats) print_stats(compilation);
    return finish(compilation, driver::exit_success);
  }
  if (!compilation.make_foe(init, /*build_whole=*/true, options.max_states)) {
    return finish(compilation, driver::exit_input_error);
  }
  compilation.warn_unused_actions();

  foe::OutputOptions output{options.kb_paths.front(), std::nullopt, {}};
  if (goal) {
    output.goal = compilation.reasoner().normalize(*goal);
    output.goal_text = kb::to_string(compilation.model(), *goal);
  }
  if (!options.dot_path.empty() &&
      !write_file(options.dot_path, foe::to_dot(compilation.foe(), output), compilation.diagnostics())) {
    return finish(compilation, driver::exit_input_error);
  }
  if (!options.json_path.empty() &&
      !write_file(options.json_path, foe::to_json(compilation.foe(), output), compilation.diagnostics())) {
    return finish(compilation, driver::exit_input_error);
  }
  if (options.stats) print_stats(compilation);
  return finish(compilation, driver::exit_success);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tinoc: compiles a Tino knowledge base into its first-order extension and conditional plans"};
  app.set_version_flag("--version", "tinoc 0.1.0");
  Options options;
  app.add_option("kb", options.kb_paths, "KB files, read as one KB in order (- reads standard input)")->required();
  app.add_option("--goal", options.goals, "goal concept, e.g. Room12 or 'Corridor1 ⊓ LightRoom10Off'");
  app.add_option("--init", options.init, "initial state description (overrides the KB's init)");
  app.add_option("--dot", options.dot_path, "write the FOE as Graphviz DOT to FILE (- for standard output)");
  app.add_option("--json", options.json_path, "write the FOE as JSON to FILE (- for standard output)");
  app.add_flag("--stats", options.stats, "print counts and the time of each phase");
  app.add_flag("--check", options.check, "parse and reason only");
  app.add_option("--max-states", options.max_states, "stop with an error when the FOE grows past N states")
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    int code = app.exit(error);
    return code == 0 ? driver::exit_success : driver::exit_usage_error;
  }
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::cerr << fmt::format("internal error: {}\n", error.what());
    return driver::exit_internal_error;
  }
}
