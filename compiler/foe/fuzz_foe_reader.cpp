// libFuzzer target: arbitrary bytes as a saved FOE (`tinoc --from-foe`),
// read against a two-door KB made once, then planned on when it is accepted,
// with the diagnostics rendered (snippets of the JSON included).
#include <cstddef>
#include <cstdint>
#include <string>

#include "driver/compilation.hpp"
#include "foe/foe_reader.hpp"
#include "planner/planner.hpp"
#include "planner/world_model.hpp"

namespace {

// kb/two-doors.kb, the thesis's Fig. 6.3, in the ASCII spelling.
constexpr const char* two_doors = R"(
concept Corridor1, Corridor5, Corridor7, Room12;
CloseToDoor4 <= Corridor1;
CloseToDoor8 <= Corridor7;
moving FollowC1ToD4; moving FollowC1ToC5; moving FollowC5ToC7; moving FollowC7ToD8;
moving EnterD4; moving EnterD8; moving ExitD4; moving ExitD8;
sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4;
sensing SenseOpenDoor8 senses OpenDoor8 / ClosedDoor8;
Corridor1 -> exists_K FollowC1ToD4 and all FollowC1ToD4.CloseToDoor4;
Corridor1 -> exists_K FollowC1ToC5 and all FollowC1ToC5.Corridor5;
Corridor5 -> exists_K FollowC5ToC7 and all FollowC5ToC7.Corridor7;
Corridor7 -> exists_K FollowC7ToD8 and all FollowC7ToD8.CloseToDoor8;
CloseToDoor4 and OpenDoor4 -> exists_K EnterD4 and all EnterD4.Room12;
CloseToDoor8 and OpenDoor8 -> exists_K EnterD8 and all EnterD8.Room12;
Room12 and OpenDoor4 -> exists_K ExitD4 and all ExitD4.CloseToDoor4;
Room12 and OpenDoor8 -> exists_K ExitD8 and all ExitD8.CloseToDoor8;
sense SenseOpenDoor4 when CloseToDoor4;
sense SenseOpenDoor8 when CloseToDoor8;
persist OpenDoor4, OpenDoor8 through moving;
init Corridor1;
goal Room12;
)";

// Compiled once: every input is read against the same KB.
tino::driver::Compilation& compiled_kb() {
  static tino::driver::Compilation compilation;
  static const bool compiled =
      compilation.parse_text("two-doors.kb", two_doors) && compilation.elaborate() && compilation.reason();
  if (!compiled) __builtin_trap();
  return compilation;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tino::driver::Compilation& kb = compiled_kb();
  tino::SourceManager sources;
  tino::DiagnosticEngine diagnostics(sources);
  tino::FileId file = sources.add("fuzz.json", std::string(reinterpret_cast<const char*>(data), size));
  std::unique_ptr<tino::foe::Foe> foe = tino::foe::read_foe_json(file, sources, diagnostics, kb.reasoner());
  (void)diagnostics.render();
  if (foe) {
    // An accepted FOE is one the planner can run on without crashing.
    tino::planner::WorldModel worlds(kb.reasoner());
    tino::reasoner::NfId goal = kb.reasoner().normalize(kb.model().goals.front().alternatives.front());
    tino::planner::Planner planner(*foe, {goal}, worlds);
    tino::planner::Value value;
    (void)planner.plan(0, value);
  }
  return 0;
}
