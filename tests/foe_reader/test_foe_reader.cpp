// The FOE JSON reader in process: what it reads back is the FOE that was
// written, the planner finds the same plan on it, and what is not an FOE of
// the KB is refused with a diagnostic that says where.

#include <doctest/doctest.h>

#include <fmt/format.h>

#include "driver/compilation.hpp"
#include "foe/foe_output.hpp"
#include "foe/foe_reader.hpp"
#include "planner/planner.hpp"
#include "planner/world_model.hpp"
#include "support/files.hpp"

namespace {

using namespace tino;

struct Compiled {
  driver::Compilation compilation;
  explicit Compiled(const std::string& kb_path) {
    std::string text = test::read_file(std::string(TINO_SOURCE_DIR) + "/" + kb_path);
    REQUIRE(compilation.parse_text(kb_path, std::move(text)));
    REQUIRE(compilation.elaborate());
    REQUIRE(compilation.reason());
  }
  reasoner::Reasoner& reasoner() { return compilation.reasoner(); }
  foe::Foe whole_foe() {
    foe::Foe foe(reasoner(), reasoner().store().get(reasoner().normalize(*compilation.model().init)));
    REQUIRE(foe.build_all());
    return foe;
  }
  // Reads `json` as the file `name`; null with the rendered diagnostics in `errors`.
  std::unique_ptr<foe::Foe> read(const std::string& json, std::string& errors, const std::string& name = "saved.json") {
    SourceManager& sources = compilation.sources();
    DiagnosticEngine diagnostics(sources);
    FileId file = sources.add(name, json);
    auto foe = foe::read_foe_json(file, sources, diagnostics, reasoner());
    errors = diagnostics.render();
    return foe;
  }
};

// The plan's steps with the states they start in.
std::string listing(const planner::PlanTree& step, const kb::Model& model) {
  switch (step.kind) {
    case planner::PlanTree::Kind::success: return fmt::format("SUCCESS@{}", step.state);
    case planner::PlanTree::Kind::fail: return fmt::format("FAIL@{}", step.state);
    case planner::PlanTree::Kind::action:
      return fmt::format("{}@{}; {}", model.actions[step.action].name, step.state, listing(step.next.front(), model));
    case planner::PlanTree::Kind::sense:
      return fmt::format("{}@{}? ({}) : ({})", model.actions[step.action].name, step.state, listing(step.next[0], model),
                         listing(step.next[1], model));
  }
  return "";
}

std::string plan_on(foe::Foe& foe, driver::Compilation& compilation, planner::Value& value) {
  planner::WorldModel worlds(compilation.reasoner());
  reasoner::NfId goal = compilation.reasoner().normalize(compilation.model().goals.front().alternatives.front());
  planner::Planner planner(foe, {goal}, worlds);
  auto plan = planner.plan(0, value);
  REQUIRE(plan);
  return listing(*plan, compilation.model());
}

}  // namespace

TEST_CASE("an FOE read back from its JSON has the written states, edges and numbers, and the same plan") {
  for (const char* kb : {"kb/office.kb", "kb/two-doors.kb", "kb/two-doors-one-open.kb", "kb/robocup.kb"}) {
    CAPTURE(kb);
    Compiled compiled(kb);
    foe::Foe written = compiled.whole_foe();
    std::string json = foe::to_json(written, {kb, std::nullopt, {}});
    std::string errors;
    auto read = compiled.read(json, errors);
    REQUIRE_MESSAGE(read, errors);
    CHECK(errors.empty());
    REQUIRE(read->size() == written.size());
    CHECK(read->edge_count() == written.edge_count());
    CHECK(read->complete());
    for (foe::StateId id = 0; id < written.size(); ++id) {
      CHECK(read->state(id).knowledge.description == written.state(id).knowledge.description);
      CHECK(read->state(id).knowledge.executable == written.state(id).knowledge.executable);
      REQUIRE(read->state(id).edges.size() == written.state(id).edges.size());
      for (std::size_t e = 0; e < written.state(id).edges.size(); ++e) {
        CHECK(read->state(id).edges[e].role == written.state(id).edges[e].role);
        CHECK(read->state(id).edges[e].target == written.state(id).edges[e].target);
      }
    }
    CHECK(foe::to_json(*read, {kb, std::nullopt, {}}) == json);  // read back, written again: the same file
    planner::Value from_kb, from_file;
    CHECK(plan_on(*read, compiled.compilation, from_file) == plan_on(written, compiled.compilation, from_kb));
    CHECK(from_file.success == from_kb.success);
    CHECK(from_file.expected_cost == from_kb.expected_cost);
    CHECK(from_file.worst_cost == from_kb.worst_cost);
  }
}

TEST_CASE("malformed FOE JSON is an error at its line and column, with a snippet") {
  Compiled compiled("kb/two-doors.kb");
  std::string errors;
  CHECK_FALSE(compiled.read("{\n  \"format\": \"tino-foe\",\n  \"version\": 1,,\n}\n", errors, "bad.json"));
  CHECK(errors.find("error: the FOE file is not valid JSON: syntax error") != std::string::npos);
  CHECK(errors.find("--> bad.json:3:16") != std::string::npos);
  CHECK(errors.find("3 |   \"version\": 1,,") != std::string::npos);
  CHECK_FALSE(compiled.read("", errors, "empty.json"));
  CHECK(errors.find("--> empty.json:1:1") != std::string::npos);
  CHECK_FALSE(compiled.read("{\"format\": \"tino-foe\", \"version\": 1, \"init\": 0, \"states\": [", errors, "cut.json"));
  CHECK(errors.find("--> cut.json:1:") != std::string::npos);
}

TEST_CASE("an FOE of another KB, or one edited by hand, is refused with the JSON pointer of what is wrong") {
  Compiled office("kb/office.kb");
  Compiled two_doors("kb/two-doors.kb");
  foe::Foe written = two_doors.whole_foe();
  const std::string json = foe::to_json(written, {"kb/two-doors.kb", std::nullopt, {}});
  std::string errors;
  // Two-doors' FOE read with the office KB: its states' closures differ.
  CHECK_FALSE(office.read(json, errors));
  CHECK(errors.find("error: in the FOE file `saved.json`, at `/states/") != std::string::npos);
  CHECK(errors.find("the FOE is not of this KB") != std::string::npos);

  auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = json;
    auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    std::string out;
    CHECK_FALSE(two_doors.read(text, out));
    return out;
  };
  CHECK(edited("\"tino-foe\"", "\"other\"").find("at `/format`: expected \"tino-foe\"") != std::string::npos);
  CHECK(edited("\"version\": 1", "\"version\": 2").find("at `/version`: only version 1 is known") != std::string::npos);
  CHECK(edited("\"id\": 1,", "\"id\": 7,").find("at `/states/1/id`: expected 1") != std::string::npos);
  CHECK(edited("\"known\": [\n        \"Corridor1\"", "\"known\": [\n        \"Nowhere\"")
            .find("at `/states/0/known/0`: unknown concept `Nowhere`") != std::string::npos);
  CHECK(edited("\"known\": [\n        \"Corridor1\"", "\"known\": [\n        \"Corridor5\"")
            .find("at `/states/0/executable`: the KB enables other actions") != std::string::npos);
  CHECK(edited("\"to\": 1,", "\"to\": 100000,").find("no state 100000") != std::string::npos);
  CHECK(edited("\"role\": \"FollowC1ToD4\"", "\"role\": \"EnterD8\"")
            .find("are not the actions executable in it") != std::string::npos);
  CHECK(edited("\"expanded\": true", "\"expanded\": 1").find("expected true or false") != std::string::npos);
  CHECK(edited("\"states\": [", "\"states\": 3, \"x\": [").find("at `/states`: expected an array") != std::string::npos);
}
