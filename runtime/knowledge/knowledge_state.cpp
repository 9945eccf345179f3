#include "knowledge/knowledge_state.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace tino::knowledge {

KnowledgeState::KnowledgeState(const map::Map& map, std::vector<PlaceConcept> places, PlaceTolerance tolerance)
    : map_(map), table_(std::move(places)), tolerance_(tolerance) {}

void KnowledgeState::update_pose(map::Point pose) {
  pose_ = pose;
  have_pose_ = true;
  recompute();
}

void KnowledgeState::expect(std::vector<std::string> places) {
  expected_ = std::move(places);
  recompute();
}

void KnowledgeState::forget_expectation() { expect({}); }

void KnowledgeState::observe(const Literal& literal) {
  std::erase_if(observations_, [&](const Literal& known) { return known.proposition == literal.proposition; });
  observations_.push_back(literal);
  recompute();
}

std::optional<bool> KnowledgeState::observed(const std::string& proposition) const {
  for (const Literal& literal : observations_)
    if (literal.proposition == proposition) return literal.value;
  return std::nullopt;
}

bool KnowledgeState::at_expected_places() const {
  if (expected_.empty() || !have_pose_) return false;
  return std::all_of(expected_.begin(), expected_.end(), [&](const std::string& name) {
    const auto it = std::find_if(table_.begin(), table_.end(), [&](const PlaceConcept& p) { return p.name == name; });
    if (it == table_.end()) return true;  // not a place the map can check (Docked): taken on trust
    return distance_to(map_, *it, pose_, tolerance_) <= tolerance_.area_margin_mm;
  });
}

std::vector<std::string> KnowledgeState::places_at_pose() const { return places_at(map_, table_, pose_, tolerance_); }

std::string KnowledgeState::describe() const {
  // The most specific places: a corridor goes without saying when the robot
  // is close to one of its doors.
  auto place_named = [&](const std::string& name) {
    return std::find_if(table_.begin(), table_.end(), [&](const PlaceConcept& p) { return p.name == name; });
  };
  std::vector<std::string> names;
  for (const std::string& name : places_) {
    const auto place = place_named(name);
    const bool implied = place != table_.end() && place->kind == PlaceConcept::Kind::area &&
                         std::any_of(places_.begin(), places_.end(), [&](const std::string& other) {
                           const auto near = place_named(other);
                           return near != table_.end() && near->kind == PlaceConcept::Kind::near_door &&
                                  near->corridor == place->artifact;
                         });
    if (!implied) names.push_back(name);
  }
  for (const Literal& literal : observations_) names.push_back(literal.name());
  return names.empty() ? "⊤" : fmt::format("{}", fmt::join(names, " ⊓ "));
}

void KnowledgeState::recompute() {
  if (!have_pose_) return;
  places_ = at_expected_places() ? expected_ : places_at_pose();
  std::string description = describe();
  if (description == last_description_) return;
  last_description_ = std::move(description);
  if (on_change) on_change(last_description_);
}

}  // namespace tino::knowledge
