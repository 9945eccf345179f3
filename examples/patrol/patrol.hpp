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

#include <string>

#include "activity/registry.hpp"
#include "activity/scripted_executor.hpp"

namespace tino::examples {

inline constexpr int forever = 0;

// `rounds` rounds of the four rooms, or forever (the thesis's `while (1)`).
activity::Activity PATROL(int rounds = forever);
activity::Activity LIGHTS_PATROL(int rounds = forever);

// The generated surveillance activities plus PATROL and LIGHTS_PATROL (each
// running `rounds` rounds), by name.
activity::Registry surveillance_registry(int rounds = forever);

// Why a run failed, in the user's words, from what the robot sensed last:
// "Door4 is not open, I cannot go on to Room12" or "a light in Room12 has been
// detected". Empty when the run did not fail.
std::string explain_failure(const activity::RunResult& run);

}  // namespace tino::examples
