#pragma once
// Plan monitoring and replanning on board (issue 10 §3, docs/replanning.md):
// the activity a robot program runs for one of its KB's tasks. It plans the
// task as tinoc did, runs the plan step by step, checks each outcome and the
// place it reaches against the KA state, revises what the robot knows on a
// mismatch and plans again from there; with no plan left it fails, and
// stop_reason() says why in the KB's words.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "activity/activity.hpp"
#include "knowledge/knowledge_state.hpp"
#include "map/map.hpp"

namespace tino::replan {

class OnBoardPlanner;
struct Exclusion;

class Replanner {
 public:
  // `knowledge_json`: what `tinoc --emit knowledge` wrote for the KB; `map`
  // must outlive the replanner. Throws std::invalid_argument on knowledge
  // that does not compile.
  Replanner(const std::string& knowledge_json, const map::Map& map);
  ~Replanner();
  Replanner(const Replanner&) = delete;
  Replanner& operator=(const Replanner&) = delete;

  // Does the KB have this task (`COND_PLAN_FOR_Room12`)?
  bool has_task(const std::string& activity) const;
  // The monitored run of a task; the replanner must outlive it.
  activity::Activity run(std::string activity);

  // Every cycle, after the localiser: the KA state follows the pose.
  void observe_pose(map::Point pose, std::uint64_t cycle);
  // The executor's `ended` hook: why a behavior failed, in its words.
  void behavior_ended(const std::string& why) { last_failure_ = why; }

  const knowledge::KnowledgeState& knowledge() const { return knowledge_; }
  // Why the run stopped without reaching its goal (empty otherwise).
  const std::string& stop_reason() const { return stop_reason_; }
  int replans() const { return replans_; }
  // Lines for the run's output (`  10.7 s  knows ...`, `replan ...`); stdout by default.
  std::function<void(const std::string&)> print;

 private:
  std::string time_prefix() const;

  std::unique_ptr<OnBoardPlanner> planner_;
  knowledge::KnowledgeState knowledge_;
  std::vector<Exclusion> excluded_;
  std::uint64_t cycle_ = 0;
  std::string last_failure_;
  std::string stop_reason_;
  int replans_ = 0;
};

}  // namespace tino::replan
