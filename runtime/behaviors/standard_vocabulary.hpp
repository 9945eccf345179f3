#pragma once
// The runtime's standard vocabulary: the behaviors of behaviors.hpp as the
// KBs bind them. standard.vocabulary.json is its manifest, committed so that
// tinoc can embed it; a test checks the two agree.

#include "behaviors/vocabulary.hpp"

namespace tino::behaviors {

// Registers every standard behavior into `vocabulary`: the one place where
// they are declared.
void register_standard_behaviors(Vocabulary& vocabulary);

// A vocabulary named "standard" with only those.
const Vocabulary& standard_vocabulary();

}  // namespace tino::behaviors
