// Planner benchmark (issue 3, section 5) on the generated office buildings
// of the FOE benchmark, goal: the goal room, from corridor 1.
//
// Mode (b), door knowledge persisting (the FOE is exponential in the doors):
// the planner builds only the part of the FOE its search reaches, and never
// branches on doors the goal cannot depend on. With "at least one goal door
// is open" a strong plan exists; without it the best plan tries both goal
// doors (success 3/4). Mode (a), sensed knowledge forgotten: the whole FOE is
// built first, then the plan. On small buildings the same search without the
// relevance analysis is run too, and the two must find plans of equal value:
// the printed ratio is the analysis's speed-up measured in this run.
// In mode (b) each instance is planned twice: with the FOE expansion of
// today, which builds both outcome states of every executable sensing, and
// with the expansion that skips the outcomes of the sensing the relevance
// analysis rules out (PlannerOptions::build_skipped_outcomes); the two must
// find the same plan (same actions and branches, same value).
// --write DIR writes each instance's KB and its FOND PDDL domain and problem
// (tinoc --emit fond-pddl), so that other planners can be run on them.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>

#include "driver/compilation.hpp"
#include "fond/fond_pddl.hpp"
#include "generator/office_building.hpp"
#include "planner/planner.hpp"
#include "planner/world_model.hpp"

namespace {

using namespace tino;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point start) {
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

struct Run {
  double reason_seconds = 0;  // parse + elaborate + reasoner set-up
  double plan_seconds = 0;    // (whole FOE +) search
  planner::Value value;
  planner::PlannerStats stats;
  std::string outline;  // the plan's actions and branches, without state numbers
  bool limit = false;
};

// `A; S? (B; SUCCESS) : (FAIL)`: what two plans on differently numbered FOEs
// have in common when they are the same plan.
std::string outline(const planner::PlanTree& step, const kb::Model& model) {
  switch (step.kind) {
    case planner::PlanTree::Kind::success: return "SUCCESS";
    case planner::PlanTree::Kind::fail: return "FAIL";
    case planner::PlanTree::Kind::action:
      return fmt::format("{}; {}", model.actions[step.action].name, outline(step.next.front(), model));
    case planner::PlanTree::Kind::sense:
      return fmt::format("{}? ({}) : ({})", model.actions[step.action].name, outline(step.next[0], model),
                         outline(step.next[1], model));
  }
  return "";
}

std::optional<Run> run(const bench::BuildingSpec& spec, bool whole_foe, bool relevance, std::size_t max_states,
                       bool build_skipped_outcomes = true) {
  driver::Compilation compilation;
  auto start = clock_type::now();
  if (!compilation.parse_text("building.kb", bench::office_building_kb(spec)) || !compilation.elaborate() ||
      !compilation.reason()) {
    return std::nullopt;
  }
  reasoner::Reasoner& reasoner = compilation.reasoner();
  const kb::Model& model = compilation.model();
  Run result;
  result.reason_seconds = seconds_since(start);
  start = clock_type::now();
  planner::WorldModel worlds(reasoner);
  foe::Foe foe(reasoner, reasoner.store().get(reasoner.normalize(*model.init)), max_states);
  if (whole_foe && !foe.build_all()) {
    result.limit = true;
    return result;
  }
  planner::Planner search(foe, {reasoner.normalize(model.goals.front().alternatives.front())}, worlds,
                          {relevance, build_skipped_outcomes});
  auto plan = search.plan(0, result.value);
  result.plan_seconds = seconds_since(start);
  if (plan) {
    result.outline = outline(*plan, model);
  } else {
    result.limit = true;
  }
  result.stats = search.stats();
  return result;
}

void print_header() {
  fmt::print("{:>6} {:>7} {:>8} {:>9} {:>9} {:>8} {:>10} {:>10}  {}\n", "N", "doors", "success", "exp.cost", "FOE st.",
             "beliefs", "reason s", "plan ms", "notes");
}

void print_row(const bench::BuildingSpec& spec, const Run& r, const std::string& notes) {
  fmt::print("{:>6} {:>7} {:>8.4f} {:>9.4f} {:>9} {:>8} {:>10.3f} {:>10.2f}  {}\n", spec.corridors,
             3 * spec.corridors + 2, r.value.success, r.value.expected_cost, r.stats.foe_states, r.stats.beliefs,
             r.reason_seconds, r.plan_seconds * 1e3, notes);
}

bool same_value(const planner::Value& a, const planner::Value& b) {
  return std::abs(a.success - b.success) < 1e-9 && std::abs(a.expected_cost - b.expected_cost) < 1e-9 &&
         std::abs(a.worst_cost - b.worst_cost) < 1e-9;
}

// Writes `text` to `path`, or says why it could not.
bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) fmt::print(stderr, "bench_planner: cannot write `{}`\n", path);
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Planner benchmark on generated office buildings"};
  std::vector<int> persistent_sizes{1, 2, 10, 50, 200, 1000};
  std::vector<int> forgotten_sizes{1, 2, 333, 3333};
  int exhaustive_up_to = 2;
  std::size_t max_states = 2'000'000;
  std::string write_dir;
  app.add_option("--persistent", persistent_sizes, "corridor counts for mode (b)");
  app.add_option("--forgotten", forgotten_sizes, "corridor counts for mode (a)");
  app.add_option("--exhaustive-up-to", exhaustive_up_to, "also run the search without the relevance analysis up to this N");
  app.add_option("--write", write_dir, "write each instance's KB and FOND PDDL to this directory")
      ->check(CLI::ExistingDirectory);
  CLI11_PARSE(app, argc, argv);

  int failures = 0;
  // The same search without the relevance analysis: the plan's value must not change.
  auto compare_exhaustive = [&](const bench::BuildingSpec& spec, bool whole_foe, const Run& pruned) -> std::string {
    auto exhaustive = run(spec, whole_foe, false, max_states);
    if (!exhaustive || exhaustive->limit) return "exhaustive search: stopped";
    bool same = same_value(exhaustive->value, pruned.value);
    if (!same) ++failures;
    return fmt::format("exhaustive search: {:.1f} ms, {} beliefs, x{:.0f} slower, {}", exhaustive->plan_seconds * 1e3,
                       exhaustive->stats.beliefs, exhaustive->plan_seconds / pruned.plan_seconds,
                       same ? "same plan value" : "DIFFERENT VALUE");
  };
  auto write_instance = [&](const bench::BuildingSpec& spec, const std::string& name) {
    if (write_dir.empty()) return;
    const std::string kb = bench::office_building_kb(spec);
    if (!write_file(fmt::format("{}/{}.kb", write_dir, name), kb)) {
      ++failures;
      return;
    }
    driver::Compilation compilation;
    if (!compilation.parse_text(name + ".kb", kb) || !compilation.elaborate() || !compilation.reason()) {
      ++failures;
      return;
    }
    reasoner::Reasoner& reasoner = compilation.reasoner();
    const kb::Model& model = compilation.model();
    try {
      // A bounded clash check: the buildings have no clash (tests/fond checks small ones whole).
      fond::FondPddl pddl = fond::emit_fond_pddl(reasoner, reasoner.store().get(reasoner.normalize(*model.init)),
                                                 {reasoner.normalize(model.goals.front().alternatives.front())}, name,
                                                 {name + ".kb", "GoalRoom", "Corridor1", 2'000});
      if (!write_file(fmt::format("{}/{}-domain.pddl", write_dir, name), pddl.domain) ||
          !write_file(fmt::format("{}/{}-problem.pddl", write_dir, name), pddl.problem)) {
        ++failures;
      }
    } catch (const fond::FondError& error) {
      fmt::print("{}: fond-pddl: {}\n", name, error.what());
      ++failures;
    }
  };

  for (bool constrained : {true, false}) {
    fmt::print("\nmode (b), door knowledge persistent, {}:\n",
               constrained ? "at least one goal door open (strong plan)" : "no constraint (weak plan, 3/4)");
    print_header();
    for (int n : persistent_sizes) {
      bench::BuildingSpec spec{n, bench::KnowledgeMode::persistent, constrained};
      write_instance(spec, fmt::format("building-b{}-{}", constrained ? "-one-open" : "", n));
      auto pruned = run(spec, false, true, max_states);
      if (!pruned || pruned->limit) {
        fmt::print("{:>6}  failed\n", n);
        ++failures;
        continue;
      }
      std::string notes = n <= exhaustive_up_to ? compare_exhaustive(spec, false, *pruned) + "; " : std::string();
      auto skipping = run(spec, false, true, max_states, /*build_skipped_outcomes=*/false);
      if (!skipping || skipping->limit) {
        notes += "expansion skipping irrelevant outcomes: failed";
        ++failures;
      } else {
        bool same = same_value(skipping->value, pruned->value) && skipping->outline == pruned->outline;
        if (!same) ++failures;
        notes += fmt::format("skipping irrelevant outcomes: {} FOE states ({:.0f} %), {:.2f} ms (x{:.2f}), {}",
                             skipping->stats.foe_states,
                             100.0 * static_cast<double>(skipping->stats.foe_states) /
                                 static_cast<double>(pruned->stats.foe_states),
                             skipping->plan_seconds * 1e3, pruned->plan_seconds / skipping->plan_seconds,
                             same ? "same plan" : "DIFFERENT PLAN");
      }
      print_row(spec, *pruned, notes);
    }
  }

  fmt::print("\nmode (a), sensed knowledge forgotten, whole FOE built, then the plan:\n");
  print_header();
  for (int n : forgotten_sizes) {
    bench::BuildingSpec spec{n, bench::KnowledgeMode::forgotten, false};
    write_instance(spec, fmt::format("building-a-{}", n));
    auto r = run(spec, true, true, max_states);
    if (!r || r->limit) {
      fmt::print("{:>6}  failed\n", n);
      ++failures;
      continue;
    }
    print_row(spec, *r, n <= exhaustive_up_to ? compare_exhaustive(spec, true, *r) : "");
  }
  return failures == 0 ? 0 : 1;
}
