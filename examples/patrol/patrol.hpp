#pragma once
// The surveillance activities of the thesis's section 8.2, written by hand as
// a user writes them, on top of the plans tinoc generates for the
// surveillance KB (surveillance_activities.hpp, tinoc's from kb/surveillance.kb):
//
//   act PATROL()                          act LIGHTS_PATROL()
//   {                                     {
//     while (1) {                           while (1) {
//       start COND_PLAN_FOR_Room11;           start COND_PLAN_FOR_LightRoom10Off;
//       start COND_PLAN_FOR_Room12;           start COND_PLAN_FOR_LightRoom11Off;
//       start COND_PLAN_FOR_Room13;           start COND_PLAN_FOR_LightRoom12Off;
//       start COND_PLAN_FOR_Room10;           start COND_PLAN_FOR_LightRoom13Off;
//     }                                     }
//   }                                     }
//
// A plan that fails (a closed door, a light left on) ends the patrol in
// failure, for the main activity to report (explain_failure).
//
// The thesis's main activity (8.2: "started by a main activity that is also
// responsible of activating reactive behaviors and monitoring plan
// failures"), in Colbert:
//
//   act SURVEILLANCE(patrol)
//   {
//     start AvoidObstacles noblock;
//     start patrol noblock;
//     while (1) {
//       waitfor (!running(patrol) || signal);
//       if (signal == pause) suspend patrol;    if (signal == resume) resume patrol;
//       if (signal == stop) { interrupt patrol; succeed; }
//       if (failed(patrol)) fail;  if (succeeded(patrol)) succeed;
//     }
//   }

#include <chrono>
#include <string>
#include <vector>

#include "activity/registry.hpp"
#include "activity/scripted_executor.hpp"

namespace tino::examples {

inline constexpr int forever = 0;

// `rounds` rounds of the four rooms, or forever (the thesis's `while (1)`).
activity::Activity PATROL(int rounds = forever);
activity::Activity LIGHTS_PATROL(int rounds = forever);

// What SURVEILLANCE answers to, sent to it by name (`main` in the registry).
inline constexpr std::string_view pause_signal = "pause";    // suspends the patrol
inline constexpr std::string_view resume_signal = "resume";  // resumes it
inline constexpr std::string_view stop_signal = "stop";      // interrupts it; the surveillance succeeds

// Runs `patrol` (named "patrol") alongside AvoidObstacles and obeys the
// signals above; fails when the patrol fails, succeeds when it ends its
// rounds or is stopped. Name it to send it signals:
// `SURVEILLANCE(PATROL()).named("main")`.
activity::Activity SURVEILLANCE(activity::Activity patrol);

// A signal an operator sends at a given time of the run.
struct TimedSignal {
  std::chrono::milliseconds at;
  std::string to;
  std::string signal;
};

// Runs `main` alongside and sends it the signals at their times, then
// waits for it to end; succeeds or fails as `main` does.
activity::Activity OPERATOR(activity::Activity main, std::vector<TimedSignal> signals);

// The generated surveillance activities plus PATROL and LIGHTS_PATROL (each
// running `rounds` rounds) and SURVEILLANCE and LIGHTS_SURVEILLANCE (the main
// activity over each, named `main`), by name.
activity::Registry surveillance_registry(int rounds = forever);

// Why a run failed, in the user's words, from what the robot sensed last:
// "Door4 is not open, I cannot go on to Room12" or "a light in Room12 has been
// detected". Empty when the run did not fail.
std::string explain_failure(const activity::RunResult& run);

}  // namespace tino::examples
