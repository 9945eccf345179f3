#pragma once
// The PDDL subset that PRP's translator (QuMuLab/planner-for-relevant-policies,
// src/translate/) accepts as it is, checked on text: PRP is not installable
// here. Each rule names the translator code that would reject or rewrite the
// construct (docs/fond-pddl.md, "Planner dialect").

#include <string>
#include <vector>

namespace tino::test::pddl {

// What in the domain and problem lies outside the subset; empty when nothing.
std::vector<std::string> prp_subset_violations(const std::string& domain, const std::string& problem);

}  // namespace tino::test::pddl
