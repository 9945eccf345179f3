// FOE benchmark (issue 2, section 7): builds the whole FOE of generated
// office buildings and prints time, states, edges and peak memory. Each
// measurement runs in a child process so that its peak RSS is its own.
//
// Mode (a), sensed knowledge forgotten: the FOE grows linearly; the table
// shows the time ratio against the state ratio for each tenfold step.
// Mode (b), door knowledge persistent: the FOE grows exponentially; the run
// stops at --max-states with the FOE's own diagnostic.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <vector>

#include "driver/compilation.hpp"
#include "generator/office_building.hpp"
#include "support/child_process.hpp"

namespace {

using namespace tino;

struct Measurement {
  int corridors = 0;
  double parse_seconds = 0, reason_seconds = 0, foe_seconds = 0;
  std::size_t states = 0, edges = 0;
  long peak_kib = 0;
  bool limit_reached = false;
};

// Runs in the child process (support/child_process.hpp).
std::optional<Measurement> measure(const bench::BuildingSpec& spec, std::size_t max_states) {
  driver::Compilation compilation;
  std::string kb = bench::office_building_kb(spec);
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  if (!compilation.parse_text("building.kb", kb)) return std::nullopt;
  auto t1 = clock::now();
  if (!compilation.elaborate() || !compilation.reason()) return std::nullopt;
  auto t2 = clock::now();
  bool built = compilation.make_foe(std::nullopt, true, max_states);
  auto t3 = clock::now();
  Measurement m;
  m.corridors = spec.corridors;
  m.parse_seconds = std::chrono::duration<double>(t1 - t0).count();
  m.reason_seconds = std::chrono::duration<double>(t2 - t1).count();
  m.foe_seconds = std::chrono::duration<double>(t3 - t2).count();
  m.states = compilation.foe().size();
  m.edges = compilation.foe().edge_count();
  m.limit_reached = !built;
  return m;
}

std::optional<Measurement> measure_in_child(const bench::BuildingSpec& spec, std::size_t max_states) {
  auto measured = bench::measure_in_child<Measurement>([&] { return measure(spec, max_states); });
  if (!measured) return std::nullopt;
  measured->result.peak_kib = measured->peak_kib;
  return measured->result;
}

void print_row(const Measurement& m, const Measurement* previous) {
  std::string ratio = "";
  if (previous && previous->foe_seconds > 0 && previous->states > 0) {
    ratio = fmt::format("time x{:.1f} / states x{:.1f}", m.foe_seconds / previous->foe_seconds,
                        static_cast<double>(m.states) / static_cast<double>(previous->states));
  }
  fmt::print("{:>6} {:>7} {:>9} {:>9} {:>10.3f} {:>10.3f} {:>10.3f} {:>9.1f}  {}{}\n", m.corridors, 3 * m.corridors + 1,
             m.states, m.edges, m.parse_seconds, m.reason_seconds, m.foe_seconds, m.peak_kib / 1024.0, ratio,
             m.limit_reached ? "  (stopped at --max-states)" : "");
}

void header() {
  fmt::print("{:>6} {:>7} {:>9} {:>9} {:>10} {:>10} {:>10} {:>9}\n", "N", "rooms", "states", "edges", "parse s",
             "reason s", "FOE s", "peak MiB");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"FOE benchmark on generated office buildings"};
  std::vector<int> forgotten_sizes{33, 333, 3333};
  int persistent_max = 12;
  std::size_t max_states = 200'000;
  app.add_option("--forgotten", forgotten_sizes, "corridor counts for mode (a)");
  app.add_option("--persistent-up-to", persistent_max, "largest corridor count for mode (b)");
  app.add_option("--max-states", max_states, "state limit for mode (b)");
  CLI11_PARSE(app, argc, argv);

  fmt::print("mode (a): sensed door states forgotten by moving actions\n");
  header();
  std::optional<Measurement> previous;
  for (int n : forgotten_sizes) {
    auto m = measure_in_child({n, bench::KnowledgeMode::forgotten, false}, 10'000'000);
    if (!m) {
      fmt::print("{:>6}  failed\n", n);
      continue;
    }
    print_row(*m, previous ? &*previous : nullptr);
    previous = m;
  }

  fmt::print("\nmode (b): door knowledge persists through every action (limit {} states)\n", max_states);
  header();
  previous.reset();
  for (int n = 1; n <= persistent_max; ++n) {
    auto m = measure_in_child({n, bench::KnowledgeMode::persistent, false}, max_states);
    if (!m) {
      fmt::print("{:>6}  failed\n", n);
      break;
    }
    print_row(*m, nullptr);
    if (m->limit_reached) break;
  }
  return 0;
}
