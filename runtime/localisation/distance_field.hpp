#pragma once
// How far each point of the building is from the nearest wall, sampled on a
// grid and capped: the likelihood field a relocalisation search scores its
// candidate poses on (relocaliser.hpp). Looking a distance up is one array
// read, where the beam model would intersect every wall near each beam: a
// search scores thousands of poses against a hundred echoes.

#include <vector>

#include "localisation/map_walls.hpp"

namespace tino::localisation {

class DistanceField {
 public:
  // Door gaps are left out, as in the localiser's matching: an open door is
  // no wall, and which doors are closed is not known here.
  DistanceField(const WallMap& walls, double cell_mm, double cap_mm);

  // The distance from `p` to the nearest wall, at most the cap (also outside the grid).
  double distance(map::Point p) const;
  double cap_mm() const { return cap_mm_; }

 private:
  map::Point origin_;
  double cell_mm_ = 50, cap_mm_ = 500;
  int columns_ = 0, rows_ = 0;
  std::vector<float> cells_;
};

}  // namespace tino::localisation
