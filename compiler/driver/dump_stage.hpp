#pragma once
// `tinoc --dump-after=STAGE`: what a stage of the pipeline made, as text, so
// that a user (or a test) can see what tinoc understood before it plans.
//
//   model         the elaborated KB: concepts, roles, actions, disjointness,
//                 every rule after the short forms are expanded (with where
//                 it came from), persistence, init and goals
//   tbox          the classified hierarchy (direct parents), definitions,
//                 disjoint groups
//   normal-forms  every concept's normal form, and every normal form the
//                 reasoner interned (ALL fillers are normal forms of their own)

#include <string>

#include "driver/compilation.hpp"

namespace tino::driver {

enum class DumpStage { model, tbox, normal_forms };

std::string dump_model(const kb::Model& model, const SourceManager& sources);
std::string dump_tbox(reasoner::Reasoner& reasoner);
std::string dump_normal_forms(reasoner::Reasoner& reasoner);

}  // namespace tino::driver
