// Front-end benchmark (issue 12, section 6): parse, elaborate and reason
// (what `tinoc --check` runs) on the generated office buildings, with each
// phase's throughput in MB/s of KB text and the peak memory. Each building
// is measured in a child process so that its peak RSS is its own; the KB
// text is generated before the clock starts, and the RSS it costs is
// printed beside the peak.
//
// The target: the whole front end of the 8 MB KB of N = 3,333 in
// at most 0.1 s (80 MB/s) and 100 MB peak.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <optional>
#include <vector>

#include "driver/compilation.hpp"
#include "generator/office_building.hpp"
#include "support/child_process.hpp"

namespace {

using namespace tino;

// The machine is shared: phases are timed in CPU time of the process (user
// and system, page faults included), which other load does not inflate.
struct cpu_clock {
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<cpu_clock>;
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return time_point(std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec));
  }
};
using clock_type = cpu_clock;

struct Measurement {
  double megabytes = 0;
  double parse_seconds = 0, elaborate_seconds = 0, reason_seconds = 0;
  long kb_rss_kib = 0;  // RSS with the KB text generated, before the front end
  long parsed_kib = 0, elaborated_kib = 0;  // peak RSS after parsing, after elaboration
  long peak_kib = 0;
};

double seconds(clock_type::time_point from, clock_type::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Runs in the child process (support/child_process.hpp).
std::optional<Measurement> measure(const bench::BuildingSpec& spec) {
  Measurement m;
  std::string kb = bench::office_building_kb(spec);
  m.megabytes = static_cast<double>(kb.size()) / 1e6;
  m.kb_rss_kib = bench::peak_rss_kib();
  driver::Compilation compilation;
  auto t0 = clock_type::now();
  if (!compilation.parse_text("building.kb", std::move(kb))) return std::nullopt;
  auto t1 = clock_type::now();
  m.parsed_kib = bench::peak_rss_kib();
  if (!compilation.elaborate()) return std::nullopt;
  auto t2 = clock_type::now();
  m.elaborated_kib = bench::peak_rss_kib();
  if (!compilation.reason()) return std::nullopt;
  auto t3 = clock_type::now();
  m.parse_seconds = seconds(t0, t1);
  m.elaborate_seconds = seconds(t1, t2);
  m.reason_seconds = seconds(t2, t3);
  return m;
}

std::optional<Measurement> measure_in_child(const bench::BuildingSpec& spec) {
  auto measured = bench::measure_in_child<Measurement>([&] { return measure(spec); });
  if (!measured) return std::nullopt;
  measured->result.peak_kib = measured->peak_kib;
  return measured->result;
}

std::string throughput(double megabytes, double seconds) {
  return seconds > 0 ? fmt::format("{:.1f}", megabytes / seconds) : "-";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Front-end benchmark (parse, elaborate, reason) on generated office buildings"};
  std::vector<int> sizes{333, 3333};
  int repeats = 3;
  app.add_option("--corridors", sizes, "corridor counts (mode (a) buildings, as bench_planner's)");
  app.add_option("--repeats", repeats, "runs per building; the fastest is printed")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  fmt::print("issue 12's figures for N = 3333 (8.0 MB): parse 1.06 s, elaborate 0.50 s, reason 0.28 s, "
             "front end 1.84 s (4.3 MB/s), 229 MB peak; target <= 0.1 s (>= 80 MB/s), <= 100 MB\n");
  fmt::print("before names became views (main at 8bd6d94, this benchmark): parse 0.511 s, elaborate 0.529 s, "
             "reason 0.253 s, front end 1.294 s (6.2 MB/s), 230.6 MiB peak\n\n");
  fmt::print("{:>6} {:>6} {:>9} {:>8} {:>9} {:>8} {:>9} {:>8} {:>9} {:>8} {:>9} {:>9}\n", "N", "MB", "parse s", "MB/s",
             "elab. s", "MB/s", "reason s", "MB/s", "total s", "MB/s", "peak MiB", "KB MiB");
  fmt::print("{:>6} {:>6} {:>18} {:>18}\n", "", "", "(peak MiB after)", "(peak MiB after)");
  int failures = 0;
  for (int n : sizes) {
    std::optional<Measurement> best;
    for (int r = 0; r < repeats; ++r) {
      auto m = measure_in_child({n, bench::KnowledgeMode::forgotten, false});
      if (!m) {
        ++failures;
        break;
      }
      auto total = [](const Measurement& x) { return x.parse_seconds + x.elaborate_seconds + x.reason_seconds; };
      if (!best || total(*m) < total(*best)) best = m;
    }
    if (!best) {
      fmt::print("{:>6}  failed\n", n);
      continue;
    }
    const Measurement& m = *best;
    double total = m.parse_seconds + m.elaborate_seconds + m.reason_seconds;
    fmt::print("{:>6} {:>6.2f} {:>9.3f} {:>8} {:>9.3f} {:>8} {:>9.3f} {:>8} {:>9.3f} {:>8} {:>9.1f} {:>9.1f}\n", n,
               m.megabytes, m.parse_seconds, throughput(m.megabytes, m.parse_seconds), m.elaborate_seconds,
               throughput(m.megabytes, m.elaborate_seconds), m.reason_seconds,
               throughput(m.megabytes, m.reason_seconds), total, throughput(m.megabytes, total), m.peak_kib / 1024.0,
               m.kb_rss_kib / 1024.0);
    fmt::print("{:>6} {:>6} {:>18.1f} {:>18.1f}\n", "", "", m.parsed_kib / 1024.0, m.elaborated_kib / 1024.0);
  }
  return failures == 0 ? 0 : 1;
}
