#pragma once
// The KB names --from-map gives a building's objects and actions, and the
// family templates that spell the same names. When every label of a kind
// is its kind's word and a suffix (Corridor1, Door4, Room12), rows hold the
// suffixes and actions take the thesis's short forms (FollowC1ToD4,
// EnterD4); otherwise rows hold the labels themselves (FollowHallToLabDoor,
// EnterLabDoor). Either way the name a family expands to is the name the
// declarations use: both come from one Scheme.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frommap/building.hpp"

namespace tino::frommap {

class Scheme {
 public:
  // `word` is the kind's word ("Corridor"), `letter` its short form ("C").
  Scheme(std::string word, std::string letter, const std::vector<std::string>& labels);

  bool numbered() const { return numbered_; }
  // A family row's value for the object: its suffix, or its label.
  std::string value(const std::string& label) const;
  std::string full_name(const std::string& label) const { return label; }
  std::string short_name(const std::string& label) const;
  // The same inside a family whose variable `var` holds value(label).
  std::string full_template(std::string_view var) const;
  std::string short_template(std::string_view var) const;

 private:
  std::string word_, letter_;
  bool numbered_ = false;
};

struct Names {
  explicit Names(const Building& building);

  Scheme corridors, rooms, doors;

  std::string close_to(const std::string& door) const { return "CloseTo" + door; }
  std::string open(const std::string& door) const { return "Open" + door; }
  std::string closed(const std::string& door) const { return "Closed" + door; }
  std::string sense(const std::string& door) const { return "SenseOpen" + door; }
  std::string follow_to_corridor(const std::string& from, const std::string& to) const;
  std::string follow_to_door(const std::string& corridor, const std::string& door) const;
  std::string enter(const std::string& door) const { return "Enter" + doors.short_name(door); }
  std::string exit(const std::string& door) const { return "Exit" + doors.short_name(door); }
};

// Every name the KB declares, with the map object it comes from ("" for
// Corridor and Room): a duplicate is a map whose labels clash.
std::vector<std::pair<std::string, std::string>> declared_names(const Building& building, const Names& names);

// "${C}" written "$C" where no name character follows, as kb/office.kb does.
std::string tidy_references(std::string text);

}  // namespace tino::frommap
