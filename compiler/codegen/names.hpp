#pragma once
// Names in generated code: C++ identifiers made from KB names, Colbert names,
// and the thesis's abbreviations of them (used to compare our listings with
// the published ones).

#include <string>
#include <string_view>

#include "plan/plan.hpp"

namespace tino::codegen {

// A valid C++ identifier for a KB name: characters other than letters, digits
// and `_` become `_`, a leading digit gets a `_` in front, an empty name is `_`.
std::string cpp_identifier(std::string_view name);

// Whether a word is reserved in C++20.
bool is_cpp_keyword(std::string_view word);

// `COND_PLAN_FOR_<goal>`, the goal name made an identifier.
std::string activity_name(const plan::ConditionalPlan& plan);

// Colbert's name of a KB action: the name in upper case (`FollowC1ToD4` ->
// `FOLLOWC1TOD4`).
std::string colbert_name(std::string_view kb_action);

// The thesis's abbreviation of a Colbert name (sections 8.1.4 to 8.3):
// `CORRIDOR<n>` -> `C<n>`, `DOOR<n>` -> `D<n>`, `TO` between two places
// dropped (`FOLLOWC1TOD4` -> `FOLLOWC1D4`), and the three spellings the thesis
// uses for one sensing action (`SENSEPEND4`, `SENSEOPEN4`, `SENSEOPEND4`) all
// made `SENSEOPEND<n>`. Also applies inside `<name>_T`.
std::string thesis_abbreviation(std::string_view colbert);

// A Colbert listing in a normal form for comparison: comments and blank lines
// dropped, trailing blanks removed, every upper-case name abbreviated as
// above, and the PDF extraction's `0ff` for `Off` after a digit repaired
// (`COND_PLAN_FOR_LightRoom100ff` -> `COND_PLAN_FOR_LightRoom10Off`).
// A `timeout N` on a start is dropped: it is a binding option, not the plan.
std::string normalise_colbert_listing(std::string_view listing);

}  // namespace tino::codegen
