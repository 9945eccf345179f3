#pragma once
// Activities by name, so that a binary can run the one named on its command
// line (`tino-robot COND_PLAN_FOR_Room12`). Generated code fills one registry
// per KB; users may add their own activities (PATROL) to it or to another.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "activity/activity.hpp"

namespace tino::activity {

class Registry {
 public:
  using Factory = std::function<Activity()>;

  // Throws std::invalid_argument when the name is taken.
  void add(std::string name, Factory factory);
  // Every activity of `other`; throws std::invalid_argument on a name both have.
  void merge(const Registry& other);

  bool contains(std::string_view name) const;
  // A new, not yet started activity; nothing when the name is unknown.
  std::optional<Activity> make(std::string_view name) const;
  std::vector<std::string> names() const;  // sorted

 private:
  std::map<std::string, Factory, std::less<>> factories_;
};

}  // namespace tino::activity
