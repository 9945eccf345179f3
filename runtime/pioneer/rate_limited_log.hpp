#pragma once
// Logging that never floods: one line per key per interval, with a count of
// what was suppressed in between. A noisy serial line must not turn the log
// into the bottleneck.

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace tino::pioneer {

using LogSink = std::function<void(std::string_view)>;

LogSink stderr_log_sink(std::string prefix);

class RateLimitedLog {
 public:
  RateLimitedLog(LogSink sink, std::chrono::milliseconds interval) : sink_(std::move(sink)), interval_(interval) {}
  void log(std::string_view key, std::string_view message);
  void always(std::string_view message) { if (sink_) sink_(message); }

 private:
  struct Entry {
    std::chrono::steady_clock::time_point last{};
    unsigned suppressed = 0;
  };
  LogSink sink_;
  std::chrono::milliseconds interval_;
  std::map<std::string, Entry, std::less<>> entries_;
  std::mutex mutex_;
};

}  // namespace tino::pioneer
