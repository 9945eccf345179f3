#include "frommap/names.hpp"

#include <algorithm>

#include "grammars/kb/syntax_errors.hpp"

namespace tino::frommap {

namespace {

bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

Scheme::Scheme(std::string word, std::string letter, const std::vector<std::string>& labels)
    : word_(std::move(word)), letter_(std::move(letter)) {
  // A family row value is name characters (docs/language.md, Families), not a reserved word.
  numbered_ = !labels.empty() && std::all_of(labels.begin(), labels.end(), [&](const std::string& label) {
    if (label.size() <= word_.size() || label.compare(0, word_.size(), word_) != 0) return false;
    const std::string_view rest = std::string_view(label).substr(word_.size());
    return std::all_of(rest.begin(), rest.end(), is_name_char) && !grammar::is_reserved_word(rest);
  });
}

std::string Scheme::value(const std::string& label) const { return numbered_ ? label.substr(word_.size()) : label; }

std::string Scheme::short_name(const std::string& label) const {
  return numbered_ ? letter_ + label.substr(word_.size()) : label;
}

std::string Scheme::full_template(std::string_view var) const {
  return (numbered_ ? word_ : std::string()) + "${" + std::string(var) + "}";
}

std::string Scheme::short_template(std::string_view var) const {
  return (numbered_ ? letter_ : std::string()) + "${" + std::string(var) + "}";
}

namespace {
std::vector<std::string> labels_of_corridors(const Building& b) {
  std::vector<std::string> out;
  for (const auto* c : b.corridors) out.push_back(c->name);
  return out;
}
std::vector<std::string> labels_of_rooms(const Building& b) {
  std::vector<std::string> out;
  for (const auto* r : b.rooms) out.push_back(r->name);
  return out;
}
std::vector<std::string> labels_of_doors(const Building& b) {
  std::vector<std::string> out;
  for (const auto& d : b.doors) out.push_back(d.door);
  return out;
}
}  // namespace

Names::Names(const Building& building)
    : corridors("Corridor", "C", labels_of_corridors(building)),
      rooms("Room", "R", labels_of_rooms(building)),
      doors("Door", "D", labels_of_doors(building)) {}

std::string Names::follow_to_corridor(const std::string& from, const std::string& to) const {
  return "Follow" + corridors.short_name(from) + "To" + corridors.short_name(to);
}

std::string Names::follow_to_door(const std::string& corridor, const std::string& door) const {
  return "Follow" + corridors.short_name(corridor) + "To" + doors.short_name(door);
}

std::vector<std::pair<std::string, std::string>> declared_names(const Building& building, const Names& names) {
  std::vector<std::pair<std::string, std::string>> out{{"Corridor", ""}, {"Room", ""}};
  for (const auto* c : building.corridors) out.emplace_back(c->name, c->name);
  for (const auto* r : building.rooms) out.emplace_back(r->name, r->name);
  for (const Junction& j : building.junctions) {
    out.emplace_back(names.follow_to_corridor(j.a, j.b), j.a);
    out.emplace_back(names.follow_to_corridor(j.b, j.a), j.b);
  }
  for (const DoorLink& d : building.doors) {
    for (std::string name : {names.close_to(d.door), names.open(d.door), names.closed(d.door), names.sense(d.door),
                             names.follow_to_door(d.corridor, d.door), names.enter(d.door), names.exit(d.door)})
      out.emplace_back(std::move(name), d.door);
  }
  return out;
}

std::string tidy_references(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "${") == 0) {
      const auto close = text.find('}', i);
      if (close != std::string::npos && !(close + 1 < text.size() && is_name_char(text[close + 1]))) {
        out += '$';
        out.append(text, i + 2, close - i - 2);
        i = close;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

}  // namespace tino::frommap
