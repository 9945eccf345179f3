#pragma once
// The world's facts stay fixed (semantics.md section 3).
//
// What the robot *knows* may be forgotten by a moving action, but the world
// does not change while a plan runs: sensing a proposition a second time
// returns the first value. A FOND planner's fairness treats each sensing as a
// new draw, so the export keeps a never-deleted record of the world's facts
// learnt so far, one fluent (fact-C) per literal C (S or not-S), and a sensing
// action whose proposition is already decided by the record is deterministic.
//
// The record is what tinoc's planner keeps as a branch's observations
// (planner/planner.hpp), closed under the consistent worlds of the planner's
// world model (planner/world_model.hpp): after observing ClosedDoor4 where no
// world has both doors closed, OpenDoor8 is a fact too. Deciding "decided"
// exactly as the planner does is what makes a FOND policy mean what a tinoc
// plan means.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "fond/effects.hpp"
#include "fond/horn_model.hpp"
#include "planner/world_model.hpp"

namespace tino::fond {

struct FactRecords {
  // Literals with a (fact-C) fluent, sorted: both literals of each proposition
  // that needs a record. A proposition needs none when its knowledge is never
  // forgotten and no other proposition constrains it: knowing it is the record.
  std::vector<ConceptId> literals;
  // Facts before anything is observed (a prior of 0 or 1, a constraint that
  // leaves one value): the record's initial content, sorted.
  std::vector<ConceptId> initial;
  // Per literal L (indexed by concept, empty for concepts without a record):
  // the other literals that recording L makes facts, each under a DNF over the
  // literals recorded before (the record stays closed).
  std::vector<std::vector<std::pair<ConceptId, Dnf>>> implied_by;

  bool recorded(ConceptId c) const { return std::binary_search(literals.begin(), literals.end(), c); }
};

// `sensed` are the (proposition, negation) pairs of the sensing actions the
// export keeps. Throws FondError when a group of propositions that constrain
// each other is too large to enumerate (max_constrained_propositions).
inline constexpr std::size_t max_constrained_propositions = 8;
FactRecords compile_fact_records(const planner::WorldModel& worlds, const EffectCompiler& effects,
                                 std::size_t concept_count, const std::vector<std::pair<ConceptId, ConceptId>>& sensed);

}  // namespace tino::fond
