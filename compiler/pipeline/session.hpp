#pragma once
// What every stage of tinoc's pipeline reports into: the source text of the
// files it read (locations point into it), one DiagnosticEngine, and the time
// spent in each phase. A Session outlives the stages of its run; it is not
// movable because the engine and the stages refer to its SourceManager.

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"

namespace tino::pipeline {

struct PhaseTime {
  std::string phase;
  double seconds = 0;
};

class Session {
 public:
  Session() = default;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  SourceManager& sources() { return sources_; }
  const SourceManager& sources() const { return sources_; }
  DiagnosticEngine& diagnostics() { return diagnostics_; }
  const DiagnosticEngine& diagnostics() const { return diagnostics_; }

  // Time spent per phase, accumulated, in the order phases first ran.
  const std::vector<PhaseTime>& times() const { return times_; }
  void record_time(std::string_view phase, std::chrono::steady_clock::duration elapsed);

 private:
  SourceManager sources_;
  DiagnosticEngine diagnostics_{sources_};
  std::vector<PhaseTime> times_;
};

// Scope timer that adds to a Session's phase times.
class PhaseTimer {
 public:
  PhaseTimer(Session& session, std::string phase)
      : session_(session), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { session_.record_time(phase_, std::chrono::steady_clock::now() - start_); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  Session& session_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tino::pipeline
