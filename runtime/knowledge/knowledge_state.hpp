#pragma once
// The KA state of the thesis's chapter 5: what the robot knows while it runs,
// in the KB's terms. Place concepts come from the localised pose and the map
// (place_concepts.hpp); sensed literals from sensing outcomes and from the
// revisions monitoring makes. It changes only when a concept changes, and
// says so (one line per change) through `on_change`.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "knowledge/place_concepts.hpp"
#include "map/map.hpp"

namespace tino::knowledge {

// A sensed proposition's value as the KB names it: `OpenDoor4` (true) or `ClosedDoor4` (false).
struct Literal {
  std::string proposition;  // S
  std::string negation;     // not-S
  bool value = true;
  const std::string& name() const { return value ? proposition : negation; }
  friend bool operator==(const Literal&, const Literal&) = default;
};

class KnowledgeState {
 public:
  // `map` must outlive the state.
  KnowledgeState(const map::Map& map, std::vector<PlaceConcept> places, PlaceTolerance tolerance = {});

  // The pose as localised this cycle. While the robot is where the plan
  // expects (`expect`), within the tolerance, the expected places are what it
  // knows; elsewhere the places that hold at the pose.
  void update_pose(map::Point pose);
  // The places the current plan step expects the robot to be in (empty: none).
  void expect(std::vector<std::string> places);
  // A sensing outcome or a revision: the literal is known, its opposite no longer.
  void observe(const Literal& literal);
  // The robot now knows the place it was put in, from scratch: the
  // expectation is dropped and the places that hold at the pose are taken.
  void forget_expectation();

  const std::vector<std::string>& places() const { return places_; }
  const std::vector<Literal>& observations() const { return observations_; }
  std::optional<bool> observed(const std::string& proposition) const;
  // Do the expected places all hold at the pose, within the tolerance?
  bool at_expected_places() const;
  // The places that hold at the pose, strictly.
  std::vector<std::string> places_at_pose() const;
  // "CloseToDoor4 ⊓ OpenDoor4": the places, then the literals in the order observed.
  std::string describe() const;

  std::function<void(const std::string& description)> on_change;

 private:
  void recompute();

  const map::Map& map_;
  std::vector<PlaceConcept> table_;
  PlaceTolerance tolerance_;
  map::Point pose_{};
  bool have_pose_ = false;
  std::vector<std::string> expected_;
  std::vector<std::string> places_;
  std::vector<Literal> observations_;
  std::string last_description_;
};

}  // namespace tino::knowledge
