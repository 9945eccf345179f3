// The check over one generated/<kb>/ folder: every activity of the generated
// C++, run by the scripted executor in every world of the JSON's table, ends
// as that row says, costs what it says, and starts the same behaviors in the
// same order as a walk of the JSON's plan tree in that world. Built once per
// folder with TINO_GENERATED_HEADER, TINO_GENERATED_NAMESPACE and
// TINO_GENERATED_JSON defined, and TINO_GENERATED_NAME (the folder) to name
// the test cases.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "activity/scripted_executor.hpp"
#include TINO_GENERATED_HEADER

namespace generated = TINO_GENERATED_NAMESPACE;
using nlohmann::json;
using tino::activity::Outcome;

namespace {

json load_plans() {
  std::ifstream in{TINO_GENERATED_JSON};
  REQUIRE_MESSAGE(in.good(), "cannot read " TINO_GENERATED_JSON);
  return json::parse(in);
}

struct Walk {
  bool success = false;
  double cost = 0;
  std::vector<std::string> started;     // KB action names
  std::vector<std::string> behaviors;   // "Behavior(artifacts)"
};

// Reads the tree as data, independently of the generated code.
Walk walk(const json& steps, const std::map<std::string, bool>& world) {
  Walk result;
  const json* branch = &steps;
  for (std::size_t i = 0;; ++i) {
    REQUIRE_MESSAGE(i < branch->size(), "a branch of the JSON tree ends without a leaf");
    const json& node = (*branch)[i];
    const std::string kind = node.at("kind");
    if (kind == "success" || kind == "fail") {
      result.success = kind == "success";
      return result;
    }
    result.cost += node.at("cost").get<double>();
    result.started.push_back(node.at("action"));
    const std::string behavior = node.at("behavior");
    result.behaviors.push_back(fmt::format("{}({})", behavior.empty() ? node.at("action").get<std::string>() : behavior,
                                           fmt::join(node.at("artifacts").get<std::vector<std::string>>(), ", ")));
    if (kind == "sense") {
      const std::string proposition = node.at("proposition");
      REQUIRE_MESSAGE(world.contains(proposition), "the world table does not give ", proposition);
      branch = &node.at(world.at(proposition) ? "if_true" : "if_false");
      i = static_cast<std::size_t>(-1);
    }
  }
}

std::string describe(const std::map<std::string, bool>& world) {
  std::vector<std::string> parts;
  for (const auto& [proposition, value] : world) parts.push_back(fmt::format("{}={}", proposition, value));
  return fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace

TEST_CASE(TINO_GENERATED_NAME ": the registry lists exactly the JSON's activities") {
  const json doc = load_plans();
  std::vector<std::string> in_json;
  for (const auto& plan : doc.at("plans")) in_json.push_back(plan.at("activity"));
  std::sort(in_json.begin(), in_json.end());
  CHECK(generated::activities().names() == in_json);
}

TEST_CASE(TINO_GENERATED_NAME ": the summary of each plan agrees with its world table") {
  const json doc = load_plans();  // (not `for (... : load_plans().at(...))`: that dangles)
  for (const auto& plan : doc.at("plans")) {
    INFO(plan.at("activity").get<std::string>());
    const auto& worlds = plan.at("worlds");
    REQUIRE_FALSE(worlds.empty());
    double total = 0, success = 0, expected = 0, worst = 0;
    for (const auto& row : worlds) {
      const double p = row.at("probability");
      total += p;
      success += row.at("outcome") == "success" ? p : 0;
      expected += p * row.at("cost").get<double>();
      worst = std::max(worst, row.at("cost").get<double>());
    }
    CHECK(total == doctest::Approx(1));
    CHECK(plan.at("success_probability").get<double>() == doctest::Approx(success));
    CHECK(plan.at("expected_cost").get<double>() == doctest::Approx(expected));
    CHECK(plan.at("worst_case_cost").get<double>() == doctest::Approx(worst));
    CHECK((plan.at("kind") == "strong") == (success == doctest::Approx(1)));
  }
}

TEST_CASE(TINO_GENERATED_NAME ": every activity in every world: generated code, JSON tree and world table agree") {
  std::size_t runs = 0;
  const json doc = load_plans();
  for (const auto& plan : doc.at("plans")) {
    const std::string activity = plan.at("activity");
    for (const auto& row : plan.at("worlds")) {
      const auto world = row.at("world").get<std::map<std::string, bool>>();
      INFO(activity, " in ", describe(world));
      const bool success = row.at("outcome") == "success";
      const double cost = row.at("cost");

      tino::activity::ScriptedExecutor executor{{.world = world}};
      auto made = generated::activities().make(activity);
      REQUIRE(made.has_value());
      const auto run = executor.run(std::move(*made));
      CHECK(run.outcome == (success ? Outcome::succeeded : Outcome::failed));
      CHECK(run.cost == doctest::Approx(cost));

      const Walk tree = walk(plan.at("steps"), world);
      CHECK(tree.success == success);
      CHECK(tree.cost == doctest::Approx(cost));
      CHECK(run.started() == tree.started);
      std::vector<std::string> behaviors;
      for (const auto& entry : run.trace) behaviors.push_back(tino::activity::describe(entry.behavior));
      CHECK(behaviors == tree.behaviors);
      ++runs;
    }
  }
  CHECK(runs > 0);
}
