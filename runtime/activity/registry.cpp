#include "activity/registry.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace tino::activity {

void Registry::add(std::string name, Factory factory) {
  if (!factory) throw std::invalid_argument(fmt::format("activity `{}` has no factory", name));
  if (factories_.contains(name))
    throw std::invalid_argument(fmt::format("activity `{}` is registered twice", name));
  factories_.emplace(std::move(name), std::move(factory));
}

void Registry::merge(const Registry& other) {
  for (const auto& entry : other.factories_)
    if (factories_.contains(entry.first))
      throw std::invalid_argument(fmt::format("activity `{}` is registered twice", entry.first));
  for (const auto& [name, factory] : other.factories_) factories_.emplace(name, factory);
}

bool Registry::contains(std::string_view name) const { return factories_.find(name) != factories_.end(); }

std::optional<Activity> Registry::make(std::string_view name) const {
  auto found = factories_.find(name);
  if (found == factories_.end()) return std::nullopt;
  return found->second();
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> names;
  names.reserve(factories_.size());
  for (const auto& entry : factories_) names.push_back(entry.first);
  return names;
}

}  // namespace tino::activity
