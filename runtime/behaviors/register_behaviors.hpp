#pragma once
// How a user's library adds behaviors to a robot without touching Tino
// (BehaviorTree.CPP's BT_REGISTER_NODES):
//
//   TINO_REGISTER_BEHAVIORS(lab, vocabulary) {
//     vocabulary.add({"Dock", {{"room", {tino::behaviors::ArtifactKind::room}}}, false, "..."}, make_dock);
//   }
//
// and, in CMake, `tino_add_vocabulary(<library> NAME lab)`: tino_add_robot
// then calls the registration of every LIBRARIES entry that has one, and the
// build writes the library's manifest (lab.vocabulary.json) from the same
// code, for tinoc to check bindings against.

#include "behaviors/vocabulary.hpp"

// The registration function of vocabulary `name`, at global scope so that
// generated code can name it from the vocabulary's name alone.
#define TINO_REGISTER_BEHAVIORS(name, vocabulary) \
  void tino_register_behaviors_##name(::tino::behaviors::Vocabulary& vocabulary)

namespace tino::behaviors {

using VocabularyRegistration = void (*)(Vocabulary&);

// The main() of a manifest writer: `<program> OUTPUT.json` registers one
// vocabulary and writes its manifest (exit 0), or says why not (exit 2).
int write_vocabulary_manifest(int argc, char** argv, std::string name, VocabularyRegistration registration);

}  // namespace tino::behaviors
