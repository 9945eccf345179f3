#include "pioneer/rate_limited_log.hpp"

#include <cstdio>

namespace tino::pioneer {

LogSink stderr_log_sink(std::string prefix) {
  return [prefix = std::move(prefix)](std::string_view message) {
    fmt::print(stderr, "{}: {}\n", prefix, message);
  };
}

void RateLimitedLog::log(std::string_view key, std::string_view message) {
  if (!sink_) return;
  std::string line;
  {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(key);
    if (it == entries_.end()) it = entries_.emplace(std::string(key), Entry{}).first;
    const auto now = std::chrono::steady_clock::now();
    auto& e = it->second;
    if (e.last != std::chrono::steady_clock::time_point{} && now - e.last < interval_) {
      ++e.suppressed;
      return;
    }
    line = e.suppressed ? fmt::format("{} ({} similar message(s) suppressed)", message, e.suppressed) : std::string(message);
    e.last = now;
    e.suppressed = 0;
  }
  sink_(line);
}

}  // namespace tino::pioneer
