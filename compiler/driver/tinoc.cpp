// tinoc: compiles a KB into its first-order extension and, for each goal, a
// conditional plan and the C++ activities that run it. See the README for
// usage and exit codes.
//
// run() is the pipeline (pipeline/parsed_kb.hpp):
//   source -> ParsedKb -> ElaboratedKb -> ReasonedKb -> Extension -> plans -> outputs
// each stage built once from the one before; --dump-after stops at a stage
// boundary, --from-foe enters at the Extension.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>

#include "bindings/binding_check.hpp"
#include "codegen/emit.hpp"
#include "driver/compilation.hpp"
#include "driver/depfile.hpp"
#include "driver/dump_stage.hpp"
#include "driver/exit_codes.hpp"
#include "driver/explain_stage.hpp"
#include "driver/output_files.hpp"
#include "driver/planning.hpp"
#include "foe/foe_output.hpp"
#include "fond/fond_pddl.hpp"
#include "frommap/from_map.hpp"
#include "frontend/ast_printer.hpp"
#include "pipeline/elaborated_kb.hpp"
#include "pipeline/extension.hpp"
#include "pipeline/parsed_kb.hpp"
#include "pipeline/reasoned_kb.hpp"
#include "pipeline/session.hpp"

namespace {

using namespace tino;
using pipeline::Session;

struct Options {
  std::vector<std::string> kb_paths;
  std::vector<std::string> goals;
  std::vector<std::string> tasks;
  std::string init;
  std::string dot_path;
  std::string json_path;
  std::string from_foe;
  std::string output_dir;
  std::string depfile_path;
  std::vector<std::string> emit;
  bool stats = false;
  bool check = false;
  bool strong = false;
  bool weak = false;
  bool validate = false;
  std::size_t max_states = foe::Foe::default_max_states;
  std::vector<std::string> vocabularies;
  std::string map_path;
  std::string from_map;
  std::vector<std::string> explain;
  std::string dump_after;

  bool emits(std::string_view kind) const { return std::find(emit.begin(), emit.end(), kind) != emit.end(); }
  // --dump-after=STAGE (or --emit ast) stops the run after that stage.
  bool dumps_after(driver::DumpStage stage) const {
    return driver::dump_stage_named(dump_after) == stage || (stage == driver::DumpStage::ast && emits("ast"));
  }
};

// Every run ends here: the diagnostics on standard error, and the exit code
// their kinds call for (driver/exit_codes.hpp).
int finish(Session& session) {
  std::cerr << session.diagnostics().render();
  return driver::exit_code_for(session.diagnostics());
}

void print_stats(const Session& session, const pipeline::Extension& extension) {
  const reasoner::ReasonerStats stats = extension.reasoner().stats();
  std::cout << fmt::format("concepts: {}\nroles: {}\nactions: {}\nrules (after expansion): {}\n"
                           "frame axioms kept implicit (persist): {}\n",
                           stats.concepts, extension.model().roles.size(), extension.model().actions.size(), stats.rules,
                           stats.implicit_frame_axioms);
  // The FOEs as built: the planner builds only what its search reaches.
  std::vector<const foe::Foe*> foes = extension.all();
  if (!foes.empty()) {
    std::size_t states = 0, edges = 0;
    bool complete = true;
    for (const foe::Foe* foe : foes) {
      states += foe->size(), edges += foe->edge_count();
      complete = complete && foe->complete();
    }
    std::cout << fmt::format("states: {}\nedges: {}\n", states, edges);
    if (foes.size() > 1) std::cout << fmt::format("FOEs: {} (one per initial state)\n", foes.size());
    if (!complete) std::cout << "FOE: partial, as far as planning built it (--dot or --json builds all of it)\n";
  }
  std::cout << fmt::format("normal forms: {}\n", extension.reasoner().stats().normal_forms);
  for (const pipeline::PhaseTime& t : session.times()) {
    std::cout << fmt::format("time {}: {:.3f} ms\n", t.phase, t.seconds * 1e3);
  }
}

// The initial state: --init, else the KB's `init`, else none. False after a
// diagnosed error (a bad --init, an inconsistent initial state).
bool initial_state(Session& session, const pipeline::ReasonedKb& reasoned, const Options& options,
                   std::optional<kb::Expr>& init) {
  init = reasoned.model().init;
  if (!options.init.empty()) {
    init = reasoned.elaborated().resolve_expression(session, "<command line>", options.init);
    if (!init) return false;
  }
  return !init || reasoned.check_initial_state(session, *init);
}

// The goals to plan for: --goal and --task from the command line, else the
// goals the KB files named on the command line declare.
std::optional<std::vector<driver::GoalRequest>> goal_requests(Session& session, const pipeline::ElaboratedKb& elaborated,
                                                              const Options& options) {
  std::vector<driver::GoalRequest> requests;
  const std::string origin = "<command line>";
  const kb::Model& model = elaborated.model();
  auto goal_text = [&](const std::vector<kb::Expr>& alternatives) { return kb::to_string(model, alternatives); };
  for (const std::string& text : options.goals) {
    auto goal = elaborated.resolve_goal(session, origin, text);
    if (!goal) return std::nullopt;
    requests.push_back({"", *goal, std::nullopt, goal_text(*goal), ""});
  }
  for (const std::string& task : options.tasks) {
    auto colon = task.find(':');
    auto from = elaborated.resolve_expression(session, origin, task.substr(0, colon));
    auto goal = elaborated.resolve_goal(session, origin, task.substr(colon + 1));
    if (!from || !goal) return std::nullopt;
    requests.push_back({"", *goal, *from, goal_text(*goal), kb::to_string(model, *from)});
  }
  if (!requests.empty()) return requests;
  for (const kb::Goal& goal : model.goals) {
    if (!elaborated.parsed().is_main_file(goal.loc.file)) continue;  // an included KB's goals are its own
    requests.push_back({goal.name, goal.alternatives, goal.from, goal.text, goal.from_text});
  }
  return requests;
}

std::string kb_name_of(const std::string& path) {
  if (path == "-") return "stdin";
  return std::filesystem::path(path).stem().string();
}

// The plans' outputs: the C++ activities and the plan JSON always, the
// others when --emit asks for them. False after a diagnosed error.
bool add_plan_outputs(const std::vector<driver::PlannedGoal>& planned, const Options& options, const std::string& dir,
                      Session& session, const pipeline::ReasonedKb& reasoned, driver::OutputFiles& outputs) {
  std::vector<plan::ConditionalPlan> plans;
  for (const driver::PlannedGoal& p : planned) plans.push_back(p.plan);
  const std::string kb_name = plans.front().kb_name;
  struct InDirectory {
    driver::OutputFiles& outputs;
    const std::string& dir;
    void add(const std::string& name, std::string text) { outputs.add((std::filesystem::path(dir) / name).string(), std::move(text)); }
  } files{outputs, dir};
  // The emitters throw std::invalid_argument on a malformed plan: a bug of
  // the planner, reported by main() as an internal error.
  codegen::GeneratedFiles code = codegen::emit_cpp_activities(plans);
  files.add(code.header_name, code.header_text);
  files.add(code.source_name, code.source_text);
  files.add(kb_name + "_plans.json", codegen::emit_plan_json(plans));
  for (const std::string& kind : options.emit) {
    if (kind == "colbert") {
      files.add(kb_name + ".colbert", codegen::emit_colbert(plans));
    } else if (kind == "plan-dot") {
      for (const plan::ConditionalPlan& p : plans) files.add(fmt::format("{}_{}.plan.dot", kb_name, p.goal_name), codegen::emit_plan_dot(p));
    } else if (kind == "knowledge") {
      const codegen::GeneratedKnowledge knowledge = codegen::emit_knowledge(
          ast::to_source(reasoned.elaborated().parsed().ast), plans, options.strong ? "strong" : options.weak ? "weak" : "best");
      files.add(knowledge.source_name, knowledge.source_text);
    } else if (kind == "json") {
      // always written
    } else if (kind == "fond-pddl") {
      // One domain and problem per goal: the domain depends on the initial
      // state. Typed where the KB's families allow it.
      const fond::FamilyInstances families(reasoned.elaborated().parsed().ast, session.sources());
      for (const driver::PlannedGoal& p : planned) {
        try {
          fond::FondOptions fond_options{p.plan.kb_path, p.plan.goal_text, p.plan.init_text};
          fond_options.families = &families;
          fond::FondPddl pddl = fond::emit_fond_pddl(reasoned.reasoner(), p.init, p.goals, p.plan.goal_name, fond_options);
          files.add(fmt::format("{}_{}.domain.pddl", kb_name, p.plan.goal_name), std::move(pddl.domain));
          files.add(fmt::format("{}_{}.problem.pddl", kb_name, p.plan.goal_name), std::move(pddl.problem));
        } catch (const fond::FondError& error) {
          session.diagnostics().error(fmt::format("--emit fond-pddl for `{}`: {}", p.plan.goal_text, error.what()), error.loc);
          return false;
        }
      }
    }
  }
  return true;
}

void print_validation(const plan::ConditionalPlan& plan) {
  std::cout << "validation (every consistent world of the propositions the plan senses):\n";
  for (const plan::WorldOutcome& row : plan.worlds) {
    std::string world;
    for (const auto& [name, value] : row.world) world += fmt::format("{}{}={}", world.empty() ? "" : " ", name, value ? "T" : "F");
    std::cout << fmt::format("  {:<40} p={:<8.4g} {:<7} cost {}\n", world.empty() ? "(no sensing)" : world, row.probability,
                             row.success ? "SUCCESS" : "FAIL", row.cost);
  }
}

// The stages after the reasoner: the FOEs, the plans, the FOE's own views and
// the explanations, and the run's files committed at the end, all or nothing.
int plan_and_write(Session& session, pipeline::Extension& extension, const std::optional<kb::Expr>& init,
                   const std::vector<driver::GoalRequest>& requests, const Options& options) {
  driver::OutputFiles outputs;
  const std::string kb_name = kb_name_of(options.kb_paths.front());
  if (!requests.empty()) {
    const driver::PlanPolicy policy = options.strong ? driver::PlanPolicy::strong
                                      : options.weak ? driver::PlanPolicy::weak
                                                     : driver::PlanPolicy::best;
    driver::PlanningStage stage(session, extension, kb_name, options.kb_paths.front());
    std::vector<driver::PlannedGoal> planned = stage.run(requests, init, policy);
    if (session.diagnostics().has_errors()) return finish(session);
    for (const driver::PlannedGoal& p : planned) {
      std::cout << codegen::render_plan_listing(p.plan) << driver::plan_summary(p);
      if (options.validate) print_validation(p.plan);
      std::cout << "\n";
    }
    const std::string dir = options.output_dir.empty() ? fmt::format("generated/{}", kb_name) : options.output_dir;
    if (!add_plan_outputs(planned, options, dir, session, extension.reasoned(), outputs)) return finish(session);
  }
  // The whole FOE is built only to be shown (or counted when there is no
  // goal): the FOE the planner started, completed, so its states keep their
  // numbers.
  if (!options.dot_path.empty() || !options.json_path.empty() || requests.empty()) {
    if (!extension.complete(session, *init)) return finish(session);
    extension.warn_unused_actions(session, *init);
    foe::Foe& foe = extension.from(session, *init);
    foe::OutputOptions output{options.kb_paths.front(), std::nullopt, {}};
    if (!requests.empty() && !requests.front().from) {
      output.goal = extension.reasoner().normalize(requests.front().goal.front());
      output.goal_text = requests.front().goal_text;
    }
    if (!options.dot_path.empty()) outputs.add(options.dot_path, foe::to_dot(foe, output));
    if (!options.json_path.empty()) outputs.add(options.json_path, foe::to_json(foe, output));
    if (requests.empty() && options.dot_path.empty() && options.json_path.empty() && !options.stats) {
      std::cout << fmt::format("FOE of {}: {} states, {} edges (no goal: give --goal, or --dot/--json to see it)\n",
                               options.kb_paths.front(), foe.size(), foe.edge_count());
    }
  }
  // After planning and the FOE outputs, so that the states have this run's numbers.
  if (!options.explain.empty()) {
    std::string explanations = driver::explain_queries(session, extension, options.explain, *init);
    if (session.diagnostics().has_errors()) return finish(session);
    std::cout << explanations;
  }
  if (!outputs.commit(session.diagnostics())) return finish(session);
  if (!options.depfile_path.empty())
    driver::write_depfile(options.depfile_path, outputs.written(), session.sources(), session.diagnostics());
  if (options.stats) print_stats(session, extension);
  return finish(session);
}

int run(const Options& options) {
  using driver::DumpStage;
  Session session;
  // source -> AST
  const std::optional<pipeline::ParsedKb> parsed = pipeline::parse(session, options.kb_paths);
  if (!parsed) return finish(session);
  if (options.dumps_after(DumpStage::ast)) {
    std::cout << ast::to_source(parsed->ast);
    return finish(session);
  }
  // AST -> model; elaborated even when a binding is wrong, so that one run
  // reports both kinds of error.
  const bool bound = bindings::check_kb_bindings(parsed->ast, {options.vocabularies, options.map_path},
                                                 session.sources(), session.diagnostics());
  const std::optional<pipeline::ElaboratedKb> elaborated = pipeline::elaborate(session, *parsed);
  if (elaborated && options.dumps_after(DumpStage::model)) {
    std::cout << driver::dump_model(elaborated->model(), session.sources());
    return finish(session);
  }
  if (!elaborated || !bound) return finish(session);
  // model -> reasoner
  const std::optional<pipeline::ReasonedKb> reasoned = pipeline::reason(session, *elaborated);
  if (!reasoned) return finish(session);
  if (options.dumps_after(DumpStage::tbox) || options.dumps_after(DumpStage::normal_forms)) {
    std::cout << (options.dumps_after(DumpStage::tbox) ? driver::dump_tbox(reasoned->reasoner())
                                                       : driver::dump_normal_forms(reasoned->reasoner()));
    return finish(session);
  }
  std::optional<kb::Expr> init;
  if (!initial_state(session, *reasoned, options, init)) return finish(session);
  // reasoner -> FOE: built on demand by the stages after it, or read from a
  // saved one (--from-foe enters the pipeline here).
  pipeline::Extension extension(*reasoned, options.max_states);
  if (!options.from_foe.empty()) {
    if (!init) {
      session.diagnostics()
          .error("--from-foe replays the FOE from the initial state, but the KB has no `init`")
          .help("write `init C;` in the KB, or pass --init C");
      return finish(session);
    }
    if (!extension.load(session, options.from_foe, *init)) return finish(session);
  }
  const auto requests = goal_requests(session, *elaborated, options);
  if (!requests) return finish(session);
  const bool wants_whole_foe = !options.dot_path.empty() || !options.json_path.empty() || requests->empty();
  if ((wants_whole_foe || !options.explain.empty()) && !init) {
    session.diagnostics()
        .error(!options.explain.empty() ? "--explain names states of the FOE from the initial state, but the KB has no `init`"
               : requests->empty()      ? "the KB has no initial state and no goal: there is nothing to build"
                                        : "--dot and --json show the FOE from the initial state, but the KB has no `init`")
        .help("write `init C;` in the KB, or pass --init C");
    return finish(session);
  }
  if (options.check) {
    // Nothing else builds the FOE: its states are numbered breadth first.
    if (!options.explain.empty()) std::cout << driver::explain_queries(session, extension, options.explain, *init);
    if (options.stats) print_stats(session, extension);
    return finish(session);
  }
  // FOE -> plans -> outputs
  return plan_and_write(session, extension, init, *requests, options);
}

// --from-map: the map's KB to -o FILE, or to standard output.
int run_from_map(const Options& options) {
  driver::Compilation compilation;
  auto kb = frommap::kb_from_map({options.from_map, options.init, options.goals}, compilation);
  if (!kb) return finish(compilation.session());
  driver::OutputFiles files;
  files.add(options.output_dir.empty() ? "-" : options.output_dir, std::move(*kb));
  files.commit(compilation.diagnostics());
  return finish(compilation.session());
}

// Every option of tinoc, in one place.
void add_options(CLI::App& app, Options& options) {
  app.set_version_flag("--version", "tinoc 0.1.0");
  auto* kb = app.add_option("kb", options.kb_paths, "KB files, read as one KB in order (- reads standard input)");
  app.add_option("--goal", options.goals, "plan for this goal, e.g. Room12, 'Corridor1 ⊓ LightRoom10Off' or 'Lab ⊔ Store' (repeatable)");
  app.add_option("--task", options.tasks, "plan for GOAL from the initial state FROM, written FROM:GOAL (repeatable)");
  app.add_option("--init", options.init, "initial state description (overrides the KB's init)");
  auto* strong = app.add_flag("--strong", options.strong, "fail unless every plan is strong");
  app.add_flag("--weak", options.weak, "accept weak plans without a warning")->excludes(strong);
  app.add_option("-o,--output", options.output_dir, "directory for the generated files (default generated/<kb name>/)");
  app.add_option("--depfile", options.depfile_path, "also write FILE: the generated files' dependencies on every KB file read (Make syntax)");
  app.add_option("--emit", options.emit, "further outputs: colbert, plan-dot, json, fond-pddl, knowledge; ast prints the parsed KB and stops")
      ->check(CLI::IsMember({"colbert", "plan-dot", "json", "fond-pddl", "knowledge", "ast"}))
      ->delimiter(',');
  app.add_flag("--validate", options.validate, "print each plan's outcome and cost in every consistent world");
  app.add_option("--dot", options.dot_path, "write the FOE as Graphviz DOT to FILE (- for standard output)");
  app.add_option("--json", options.json_path, "write the FOE as JSON to FILE (- for standard output)");
  app.add_option("--from-foe", options.from_foe,
                 "plan on the FOE saved in FILE (by --json) instead of building it; it must be of this KB and init");
  app.add_flag("--stats", options.stats, "print counts and the time of each phase");
  app.add_flag("--check", options.check, "parse and reason only");
  app.add_option("--max-states", options.max_states, "stop with an error when the FOE grows past N states")
      ->check(CLI::PositiveNumber);
  app.add_option("--vocabulary", options.vocabularies,
                 "check bindings against this behavior manifest too, besides the standard one (repeatable)");
  app.add_option("--map", options.map_path, "check that every artifact a binding names is in this map, of its kind");
  app.add_option("--explain", options.explain,
                 "explain why a state knows a concept, or can take an action: s14:OpenDoor8, "
                 "FollowC1ToD4,SenseOpenDoor4+:Room12 (the actions from init), s3:EnterD4 (repeatable)");
  app.add_option("--dump-after", options.dump_after, "print what a stage made and stop: ast, model, tbox or normal-forms")
      ->check(CLI::IsMember({"ast", "model", "tbox", "normal-forms"}));
  app.add_option("--from-map", options.from_map, "write the KB of this map's building (to -o FILE, or standard output)")
      ->excludes(kb);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tinoc: compiles a Tino knowledge base into its first-order extension, conditional plans and C++ activities"};
  Options options;
  add_options(app, options);
  try {
    app.parse(argc, argv);
    if (options.kb_paths.empty() && options.from_map.empty()) throw CLI::RequiredError("kb (or --from-map FILE.map)");
  } catch (const CLI::ParseError& error) {
    int code = app.exit(error);
    return code == 0 ? driver::exit_success : driver::exit_usage_error;
  }
  for (const std::string& task : options.tasks) {
    if (task.find(':') == std::string::npos) {
      std::cerr << fmt::format("error: --task needs FROM:GOAL, not `{}`\n", task);
      return driver::exit_usage_error;
    }
  }
  try {
    if (!options.from_map.empty()) return run_from_map(options);
    return run(options);
  } catch (const std::exception& error) {
    std::cerr << fmt::format("internal error: {}\n", error.what());
    return driver::exit_internal_error;
  }
}
