#pragma once
// `tinoc --dump-after=STAGE`: what a stage of the pipeline made, as text, so
// that a user (or a test) can see what tinoc understood before it plans.
//
//   ast           the parsed KB, includes and families expanded (as
//                 `--emit ast` prints it)
//   model         the elaborated KB: concepts, roles, actions, disjointness,
//                 every rule after the short forms are expanded (with where
//                 it came from), persistence, init and goals
//   tbox          the classified hierarchy (direct parents), definitions,
//                 disjoint groups
//   normal-forms  every concept's normal form, and every normal form the
//                 reasoner interned (ALL fillers are normal forms of their own)

#include <optional>
#include <string>
#include <string_view>

#include "frontend/source.hpp"
#include "kb/model.hpp"
#include "reasoner/reasoner.hpp"

namespace tino::driver {

// The stage boundaries --dump-after can stop at, in pipeline order.
enum class DumpStage { ast, model, tbox, normal_forms };

// The stage `--dump-after=NAME` names; none for a name that is not one
// (CLI11 has refused it already).
std::optional<DumpStage> dump_stage_named(std::string_view name);

std::string dump_model(const kb::Model& model, const SourceManager& sources);
std::string dump_tbox(reasoner::Reasoner& reasoner);
std::string dump_normal_forms(reasoner::Reasoner& reasoner);

}  // namespace tino::driver
