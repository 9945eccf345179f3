#pragma once
// Runs one measurement in a child process, so that the peak resident set it
// reports is that measurement's own (a process's peak never goes down, so
// measurements in one process would each see the largest before them).

#include <functional>
#include <optional>
#include <type_traits>

namespace tino::bench {

// The peak resident set of this process so far, in KiB.
long peak_rss_kib();

template <typename Result>
struct ChildMeasurement {
  Result result;
  long peak_kib = 0;  // the child's peak resident set
};

namespace detail {
// Forks; the child calls `measure` on its copy of `result` (`size` bytes)
// and, if it returned true, sends those bytes to the parent's `result`.
// False if the child failed or sent too little.
bool run_in_child(void* result, std::size_t size, const std::function<bool(void*)>& measure, long& peak_kib);
}  // namespace detail

// The figures `measure` returns in a child process, and its peak memory;
// nothing if it returned nothing or the child failed. Result crosses the
// process boundary as bytes, so it must be trivially copyable.
template <typename Result>
std::optional<ChildMeasurement<Result>> measure_in_child(const std::function<std::optional<Result>()>& measure) {
  static_assert(std::is_trivially_copyable_v<Result>, "a measurement is sent from the child as bytes");
  ChildMeasurement<Result> measured{};
  bool ok = detail::run_in_child(
      &measured.result, sizeof(Result),
      [&](void* into) {
        std::optional<Result> result = measure();
        if (result) *static_cast<Result*>(into) = *result;
        return result.has_value();
      },
      measured.peak_kib);
  if (!ok) return std::nullopt;
  return measured;
}

}  // namespace tino::bench
