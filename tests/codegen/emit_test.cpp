#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <regex>
#include <set>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "codegen/emit.hpp"
#include "codegen/names.hpp"
#include "codegen/thesis_plans.hpp"
#include "golden_tiny.hpp"

using namespace tino;
using testing::enter;
using testing::failure;
using testing::follow;
using testing::sense_door;
using testing::success;

namespace {

plan::ConditionalPlan tiny_plan() {
  return testing::finish_plan("tiny", "Room12", "Corridor1", follow(1, 'D', 4, sense_door(4, enter(4, success()), failure())));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::path{TINO_BINARY_DIR} / "tests" / "codegen" / "scratch" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("the C++ activities of a small plan, byte for byte") {
  auto files = codegen::emit_cpp_activities({tiny_plan()});
  CHECK(files.header_name == "tiny_activities.hpp");
  CHECK(files.source_name == "tiny_activities.cpp");
  CHECK(files.header_text == golden::tiny_header);
  CHECK(files.source_text == golden::tiny_source);
  // What the golden text must say, independently of its layout.
  CHECK(files.header_text.find("from kb/tiny.kb") != std::string::npos);
  CHECK(count(files.source_text, "co_await start(actions::") == 2);
  CHECK(count(files.source_text, "co_await sense(actions::SenseOpenDoor4, \"OpenDoor4\")") == 1);
  CHECK(count(files.source_text, "co_await fail();") == 1);
  CHECK(files.source_text.find("{\"FollowCorridor\", {\"Corridor1\", \"Door4\"}}") != std::string::npos);
  CHECK(files.source_text.find("all.add(\"COND_PLAN_FOR_Room12\", COND_PLAN_FOR_Room12);") != std::string::npos);
  CHECK(count(files.source_text, "{") == count(files.source_text, "}"));
  // Never a date or a time.
  const std::regex timestamp{"[0-9]{4}-[0-9]{2}-[0-9]{2}|[0-9]{1,2}:[0-9]{2}"};
  CHECK_FALSE(std::regex_search(files.header_text, timestamp));
  CHECK_FALSE(std::regex_search(files.source_text, timestamp));
}

TEST_CASE("the other outputs of a small plan, byte for byte") {
  const auto plan = tiny_plan();
  CHECK(codegen::emit_colbert({plan}) == golden::tiny_colbert);
  CHECK(codegen::render_plan_listing(plan) == golden::tiny_listing);
  CHECK(codegen::emit_plan_dot(plan) == golden::tiny_dot);
}

TEST_CASE("every output is deterministic") {
  auto plans = testing::surveillance_plans();
  auto copy = plans;
  auto first = codegen::emit_cpp_activities(plans);
  auto second = codegen::emit_cpp_activities(copy);
  CHECK(first.header_text == second.header_text);
  CHECK(first.source_text == second.source_text);
  CHECK(codegen::emit_colbert(plans) == codegen::emit_colbert(copy));
  CHECK(codegen::emit_plan_json(plans) == codegen::emit_plan_json(copy));
  for (std::size_t i = 0; i < plans.size(); ++i) {
    CHECK(codegen::emit_plan_dot(plans[i]) == codegen::emit_plan_dot(copy[i]));
    CHECK(codegen::render_plan_listing(plans[i]) == codegen::render_plan_listing(copy[i]));
  }
}

TEST_CASE("several plans share one header, one source and one constant per action") {
  auto plans = testing::surveillance_plans();
  auto files = codegen::emit_cpp_activities(plans);
  CHECK(files.header_name == "surveillance_activities.hpp");
  for (const auto& plan : plans) {
    const std::string name = "COND_PLAN_FOR_" + plan.goal_name;
    CHECK(count(files.header_text, "tino::activity::Activity " + name + "();") == 1);
    CHECK(count(files.source_text, "Activity " + name + "() {") == 1);
  }
  CHECK(count(files.source_text, "const tino::activity::Action SenseOpenDoor4{") == 1);
  CHECK(count(files.source_text, "const tino::activity::Action DetectLight{") == 1);
  // One action, four propositions: the proposition goes with the sensing, not the constant.
  CHECK(count(files.source_text, "sense(actions::DetectLight, \"LightRoom1") == 4);
}

TEST_CASE("unbound actions, keywords and odd KB names still give valid code") {
  auto plan = testing::finish_plan("two-doors", "Pkg", "Room10",
                                   testing::unbound("PickUp", testing::unbound("delete", success())));
  auto files = codegen::emit_cpp_activities({plan});
  CHECK(files.header_name == "two_doors_activities.hpp");
  CHECK(files.header_text.find("namespace tino::generated::two_doors {") != std::string::npos);
  CHECK(files.source_text.find("const tino::activity::Action PickUp{\"PickUp\", {\"PickUp\", {}}, 1};") !=
        std::string::npos);
  CHECK(files.source_text.find("the KB binds no behavior") != std::string::npos);
  CHECK(files.source_text.find("const tino::activity::Action delete_action{\"delete\"") != std::string::npos);

  auto already = testing::finish_plan("office", "Corridor1", "Corridor1", success());
  CHECK(codegen::emit_cpp_activities({already}).source_text.find("  co_return;") != std::string::npos);
}

TEST_CASE("bad input is refused with a message naming the problem") {
  CHECK_THROWS_WITH_AS(codegen::emit_cpp_activities({}), doctest::Contains("no plans"), std::invalid_argument);
  auto a = tiny_plan();
  auto b = tiny_plan();
  CHECK_THROWS_WITH_AS(codegen::emit_cpp_activities({a, b}), doctest::Contains("COND_PLAN_FOR_Room12"),
                       std::invalid_argument);
  b.goal_name = "Room11";
  b.kb_name = "other";
  CHECK_THROWS_WITH_AS(codegen::emit_plan_json({a, b}), doctest::Contains("two KBs"), std::invalid_argument);
  auto broken = tiny_plan();
  broken.root.next[0].next.pop_back();  // a sensing action with one branch
  CHECK_THROWS_WITH_AS(codegen::emit_colbert({broken}), doctest::Contains("SenseOpenDoor4"), std::invalid_argument);
  auto rebound = tiny_plan();
  rebound.goal_name = "Other";
  rebound.root.binding.artifacts = {"Corridor9"};
  CHECK_THROWS_WITH_AS(codegen::emit_cpp_activities({tiny_plan(), rebound}), doctest::Contains("two bindings"),
                       std::invalid_argument);
}

TEST_CASE("the DOT output renders with Graphviz") {
  if (std::system("dot -V >/dev/null 2>&1") != 0) {
    MESSAGE("graphviz's dot is not installed: skipped");
    return;
  }
  auto dir = scratch_dir("dot");
  for (const auto& plan : {testing::room13_from_room12(), testing::pkg_room12()}) {
    const auto dot_file = dir / (plan.goal_name + ".dot");
    const auto svg_file = dir / (plan.goal_name + ".svg");
    std::ofstream{dot_file} << codegen::emit_plan_dot(plan);
    const auto command = fmt::format("dot -Tsvg '{}' -o '{}' 2>&1", dot_file.string(), svg_file.string());
    REQUIRE(std::system(command.c_str()) == 0);
    std::stringstream svg;
    svg << std::ifstream{svg_file}.rdbuf();
    CHECK(svg.str().find("<svg") != std::string::npos);
    CHECK(svg.str().find("SenseOpenDoor8") != std::string::npos);
  }
}

TEST_CASE("the JSON parses back with the plan's structure and world table") {
  const auto plans = std::vector{testing::room12_from_corridor1(), testing::light_room10_off()};
  const auto doc = nlohmann::json::parse(codegen::emit_plan_json(plans));
  CHECK(doc["format"] == "tino-plans");
  CHECK(doc["version"] == 1);
  CHECK(doc["kb"]["name"] == "office");
  REQUIRE(doc["plans"].size() == 2);
  const auto& room12 = doc["plans"][0];
  CHECK(room12["activity"] == "COND_PLAN_FOR_Room12");
  CHECK(room12["kind"] == "weak");
  CHECK(room12["success_probability"].get<double>() == doctest::Approx(0.75));
  CHECK(room12["expected_cost"].get<double>() == doctest::Approx(4.75));
  CHECK(room12["worst_case_cost"].get<double>() == doctest::Approx(7));
  const auto& steps = room12["steps"];
  REQUIRE(steps.size() == 2);
  CHECK(steps[0]["kind"] == "action");
  CHECK(steps[0]["action"] == "FollowC1ToD4");
  CHECK(steps[0]["artifacts"] == nlohmann::json::array({"Corridor1", "Door4"}));
  CHECK(steps[0]["state"] == 0);
  CHECK(steps[1]["kind"] == "sense");
  CHECK(steps[1]["proposition"] == "OpenDoor4");
  CHECK(steps[1]["negation"] == "ClosedDoor4");
  CHECK(steps[1]["state"] == 1);
  CHECK(steps[1]["if_true"].back()["kind"] == "success");
  const auto& closed = steps[1]["if_false"];
  REQUIRE(closed.size() == 4);
  CHECK(closed[3]["if_false"][0]["kind"] == "fail");
  // The world table: every row sums to the summary numbers.
  double success = 0, expected = 0;
  for (const auto& row : room12["worlds"]) {
    CHECK(row["world"].size() == 2);
    success += row["outcome"] == "success" ? row["probability"].get<double>() : 0;
    expected += row["probability"].get<double>() * row["cost"].get<double>();
  }
  CHECK(success == doctest::Approx(0.75));
  CHECK(expected == doctest::Approx(4.75));
  // Distinct state ids, one per step.
  std::set<int> states;
  std::function<void(const nlohmann::json&)> collect = [&](const nlohmann::json& branch) {
    for (const auto& node : branch) {
      CHECK(states.insert(node["state"].get<int>()).second);
      if (node["kind"] == "sense") {
        collect(node["if_true"]);
        collect(node["if_false"]);
      }
    }
  };
  collect(steps);
  CHECK(states.size() == 11);  // 8 actions and sensings, 2 SUCCESS leaves, 1 FAIL
}

TEST_CASE("long plans and deep branching emit in full") {
  // A chain of 5000 actions, then 200 nested sensing actions each giving up on one side.
  plan::Step tail = success();
  for (int depth = 200; depth > 0; --depth) tail = sense_door(depth, std::move(tail), failure());
  for (int i = 0; i < 5000; ++i) tail = follow(1, 'C', 5, std::move(tail));
  plan::ConditionalPlan plan;
  plan.kb_name = "long";
  plan.goal_name = "Far";
  plan.root = std::move(tail);

  const auto files = codegen::emit_cpp_activities({plan});
  CHECK(count(files.source_text, "co_await start(actions::FollowC1ToC5).or_fail();") == 5000);
  CHECK(count(files.source_text, "co_await sense(actions::") == 200);
  CHECK(count(files.source_text, "co_await fail();") == 200);
  CHECK(count(codegen::emit_colbert({plan}), "start FAIL;") == 200);
  const auto doc = nlohmann::json::parse(codegen::emit_plan_json({plan}));
  CHECK(doc["plans"][0]["steps"].size() == 5001);
  CHECK(count(codegen::emit_plan_dot(plan), " -> ") == 5000 + 2 * 200);
  CHECK(count(codegen::render_plan_listing(plan), "FAIL") == 200);
}

TEST_CASE("the generated C++ is laid out as clang-format lays it out") {
  if (std::system("clang-format --version >/dev/null 2>&1") != 0) {
    MESSAGE("clang-format is not installed: skipped");
    return;
  }
  auto plans = testing::surveillance_plans();
  for (auto& plan : plans) plan.kb_name = "office";
  for (auto plan : {testing::room12_from_corridor1(), testing::pkg_room12(), testing::light_room10_off()}) {
    plan.goal_name += "_again";
    plans.push_back(plan);
  }
  const auto files = codegen::emit_cpp_activities(plans);
  const auto dir = scratch_dir("format");
  for (const auto& [name, text] : {std::pair{files.header_name, files.header_text}, std::pair{files.source_name, files.source_text}}) {
    const auto file = dir / name;
    std::ofstream{file} << text;
    const auto formatted = dir / (name + ".formatted");
    const auto command = fmt::format(R"(clang-format --style="{{BasedOnStyle: Google, ColumnLimit: 120}}" '{}' > '{}')",
                                     file.string(), formatted.string());
    REQUIRE(std::system(command.c_str()) == 0);
    std::stringstream again;
    again << std::ifstream{formatted}.rdbuf();
    CHECK_MESSAGE(again.str() == text, name, " changes under clang-format");
  }
}

TEST_CASE("a binding's timeout reaches the action constant, the Colbert listing and the JSON") {
  using namespace std::chrono_literals;
  auto plan = tiny_plan();
  // The plan's EnterD4 step: follow -> sense -> (enter | fail).
  plan::Step& enter_step = plan.root.next[0].next[0];
  REQUIRE(enter_step.action == "EnterD4");
  enter_step.binding.timeout = 30s;
  const auto files = codegen::emit_cpp_activities({plan});
  CHECK(count(files.source_text,
              R"(const tino::activity::Action EnterD4{"EnterD4", {"EnterDoor", {"Door4"}}, 1, std::chrono::milliseconds{30000}};)") ==
        1);
  CHECK(count(files.source_text, "// EnterD4 = EnterDoor(Door4), cost 1, timeout 30000 ms") == 1);
  const auto colbert = codegen::emit_colbert({plan});
  CHECK(count(colbert, "start ENTERD4 timeout 300;") == 1);
  CHECK(count(codegen::normalise_colbert_listing(colbert), "timeout") == 0);
  const auto json = nlohmann::json::parse(codegen::emit_plan_json({plan}));
  const auto& sense = json["plans"][0]["steps"][1];
  CHECK(sense["if_true"][0]["timeout_ms"] == 30000);
  CHECK_FALSE(json["plans"][0]["steps"][0].contains("timeout_ms"));

  // The same action with and without a timeout is two bindings.
  auto other = tiny_plan();
  other.goal_name = "Other";
  CHECK_THROWS_AS(codegen::emit_cpp_activities({plan, other}), std::invalid_argument);
}
