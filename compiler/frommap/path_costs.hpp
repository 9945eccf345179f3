#pragma once
// The cost of each generated move: the length in metres of the path its
// behavior drives, so that a plan's expected cost is the distance the robot
// is expected to drive (sensing drives nowhere and costs 0).
//
// The KB's states say which place the robot is in, not where in it, and a
// move's cost is one number, so a move's start is averaged over the points
// where the robot can be in its place when the move begins. Paths along a
// corridor follow its centre line; rooms are rectangles, so paths in them
// are straight.
// - FollowCorridor to a junction: from the corridor's other junctions (the
//   robot is passing through); in a corridor with no other junction, from
//   its doors' approach points and the ends of its centre line.
// - FollowCorridor to a door: from the ends of the centre line, the
//   junctions and the other doors' approach points (the gap's middle
//   projected on the centre line, where FollowCorridor stops for a door).
// - EnterDoor: from the approach point straight to the gap's middle, then
//   door_depth_mm on into the room.
// - ExitDoor: from the inside points of the room's doors (where EnterDoor
//   stops), averaged, to the door's inside point, through the gap, to the
//   approach point.

#include <string>

#include "frommap/building.hpp"

namespace tino::frommap {

double junction_cost_m(const Building& building, const map::Corridor& corridor, const Junction& junction);
double door_approach_cost_m(const Building& building, const map::Corridor& corridor, const DoorLink& door);
double enter_cost_m(const DoorLink& door);
double exit_cost_m(const Building& building, const DoorLink& door);

}  // namespace tino::frommap
