#include "robot/robot_activities.hpp"

#include <algorithm>
#include <ranges>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::robot {

void RobotActivities::add(std::string kb, const activity::Registry& registry) {
  if (kb.empty() || kb.find(':') != std::string::npos)
    throw std::invalid_argument(fmt::format("`{}` cannot name a KB's activities (empty, or with a `:`)", kb));
  if (std::any_of(kbs_.begin(), kbs_.end(), [&](const Kb& k) { return k.name == kb; }))
    throw std::invalid_argument(fmt::format("the activities of KB `{}` are added twice", kb));
  kbs_.push_back({std::move(kb), &registry});
}

std::vector<std::string> RobotActivities::qualified_names() const {
  std::vector<std::string> names;
  for (const Kb& kb : kbs_)
    for (const std::string& name : kb.registry->names()) names.push_back(kb.name + ":" + name);
  return names;
}

std::variant<activity::Activity, std::string> RobotActivities::make(std::string_view name) const {
  const auto colon = name.find(':');
  const std::string_view kb_name = colon == std::string_view::npos ? std::string_view{} : name.substr(0, colon);
  const std::string_view activity = colon == std::string_view::npos ? name : name.substr(colon + 1);
  for (const Kb& kb : kbs_) {
    if (!kb_name.empty() && kb.name != kb_name) continue;
    if (auto made = kb.registry->make(activity)) return std::move(*made);
  }
  if (!kb_name.empty() && std::none_of(kbs_.begin(), kbs_.end(), [&](const Kb& k) { return k.name == kb_name; }))
    return fmt::format("no KB named `{}` (known: {})", kb_name,
                       fmt::join(kbs_ | std::views::transform(&Kb::name), ", "));
  return fmt::format("no activity named `{}` (known: {})", name, fmt::join(qualified_names(), ", "));
}

std::optional<std::pair<std::string, std::string>> RobotActivities::resolve(std::string_view name) const {
  const auto colon = name.find(':');
  const std::string_view kb_name = colon == std::string_view::npos ? std::string_view{} : name.substr(0, colon);
  const std::string activity(colon == std::string_view::npos ? name : name.substr(colon + 1));
  for (const Kb& kb : kbs_) {
    if (!kb_name.empty() && kb.name != kb_name) continue;
    const auto names = kb.registry->names();
    if (std::find(names.begin(), names.end(), activity) != names.end()) return std::pair{kb.name, activity};
  }
  return std::nullopt;
}

}  // namespace tino::robot
