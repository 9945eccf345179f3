#pragma once
// The activities an on-robot program knows, from one or more KBs. Each is
// known as `kb:NAME`; a plain NAME means the first KB (in the order they were
// added) that has it, as PATH does for programs, so that two KBs may both
// plan for Room12 and the first one's plan is the robot's own.

#include <optional>
#include <string>
#include <utility>
#include <string_view>
#include <variant>
#include <vector>

#include "activity/registry.hpp"

namespace tino::robot {

class RobotActivities {
 public:
  // `registry` must outlive this object (generated registries are static).
  // Throws std::invalid_argument when a KB is added twice or its name has a `:`.
  void add(std::string kb, const activity::Registry& registry);

  // Every activity as `kb:NAME`, in the order of the KBs, each KB's sorted.
  std::vector<std::string> qualified_names() const;
  // The activity `name` (plain or `kb:NAME`) means, not yet started; or why
  // there is none (a message for people, listing what is known).
  std::variant<activity::Activity, std::string> make(std::string_view name) const;
  // The KB whose activity `name` means, and the activity's own name, if any.
  std::optional<std::pair<std::string, std::string>> resolve(std::string_view name) const;

 private:
  struct Kb {
    std::string name;
    const activity::Registry* registry;
  };
  std::vector<Kb> kbs_;
};

}  // namespace tino::robot
