#pragma once
// The cost of each generated move: the length in metres of the path its
// behavior drives, so that a plan's expected cost is the distance the robot
// is expected to drive (sensing drives nowhere and costs 0).
//
// The KB's states say which place the robot is in, not where in it, and a
// move's cost is one number, so a move's start is averaged over the points
// where the robot can be in its place when the move begins:
// - in a corridor: the ends of its centre line, its junctions and the
//   approach points of its doors (the gap's middle projected on the centre
//   line, where FollowCorridor stops), the move's own target left out;
//   a FollowCorridor path runs along the centre line;
// - in a room: the inside points of its doors (where EnterDoor stops,
//   door_depth_mm past the gap); rooms are rectangles, so paths in them are
//   straight.
// EnterDoor runs from the approach point straight to the gap's middle and
// door_depth_mm on; ExitDoor from the room's average start to the door's
// inside point, through the gap, to the approach point.

#include <string>

#include "frommap/building.hpp"

namespace tino::frommap {

double follow_cost_m(const Building& building, const map::Corridor& corridor, map::Point target);
double enter_cost_m(const DoorLink& door);
double exit_cost_m(const Building& building, const DoorLink& door);

}  // namespace tino::frommap
