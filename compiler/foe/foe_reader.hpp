#pragma once
// Reads back the FOE JSON that `tinoc --json` writes (foe_output.hpp, schema
// in docs/reasoning.md), so that planning can be replayed from a saved FOE
// (`tinoc KB --from-foe FILE.json --goal C`) instead of rebuilding it.
//
// Names are resolved against the KB the reasoner was made from, and every
// state is checked against it: its known concepts must be what the KB's
// closure of them is, and its executable actions what that closure enables,
// so that an FOE saved from another KB (or edited by hand) is refused rather
// than planned on. The states keep their saved numbers: a plan made on the
// read FOE names the states of the file.

#include <memory>

#include "foe/foe.hpp"
#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"

namespace tino::foe {

// Reads the FOE in `file` (added to the SourceManager by the caller). On any
// error, reports it into `diagnostics` and returns null: malformed JSON at
// its line and column, a value of the wrong kind or a name the KB lacks with
// its JSON pointer (`/states/3/known/0`).
std::unique_ptr<Foe> read_foe_json(FileId file, const SourceManager& sources, DiagnosticEngine& diagnostics,
                                   reasoner::Reasoner& reasoner);

}  // namespace tino::foe
