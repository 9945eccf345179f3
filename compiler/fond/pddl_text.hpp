#pragma once
// Spelling helpers of the FOND PDDL writer (fond_pddl.cpp): PDDL names,
// ASCII comments, conjunctions.

#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace tino::fond {

// PDDL names: letters, digits, '-' and '_', starting with a letter, compared
// without case. KB names are identifiers already; anything else is mapped,
// and names equal but for case get a suffix.
class PddlNames {
 public:
  std::string make(std::string_view prefix, std::string_view name);

 private:
  std::set<std::string> used_;
};

// Comments stay ASCII (some planners' parsers read bytes in the C locale):
// the KB language's ASCII spellings replace its symbols.
std::string ascii(std::string_view text);

// `(and a b)`, or the one part alone.
std::string conjoin(const std::vector<std::string>& parts);

}  // namespace tino::fond
