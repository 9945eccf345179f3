// The syntax of `tinoc --explain STATE:TARGET` (explain/query.hpp).

#include <doctest/doctest.h>

#include "explain/query.hpp"

using tino::explain::parse_query;
using tino::explain::QueryError;

TEST_CASE("a state number is init, sN or N, anything else is a path of actions") {
  QueryError error;
  auto numbered = parse_query("s14:OpenDoor8", error);
  REQUIRE(numbered);
  CHECK(numbered->state_number == 14u);
  CHECK(numbered->target == "OpenDoor8");
  CHECK(parse_query("init:Corridor1", error)->state_number == 0u);
  CHECK(parse_query("7:EnterD4", error)->state_number == 7u);

  auto path = parse_query(" FollowC1ToD4 , SenseOpenDoor4+ : Room12 ", error);
  REQUIRE(path);
  CHECK_FALSE(path->state_number);
  CHECK(path->path == std::vector<std::string>{"FollowC1ToD4", "SenseOpenDoor4+"});
  CHECK(path->target == "Room12");

  auto empty_path = parse_query(":Corridor1", error);
  REQUIRE(empty_path);
  CHECK_FALSE(empty_path->state_number);
  CHECK(empty_path->path.empty());
  // A path that happens to look like a number is still a number only without commas.
  CHECK(parse_query("s1x:Room12", error)->path == std::vector<std::string>{"s1x"});
}

TEST_CASE("a malformed query says what is wrong") {
  QueryError error;
  CHECK_FALSE(parse_query("Room12", error));
  CHECK(error.message.find("names no state") != std::string::npos);
  CHECK_FALSE(parse_query("s3:", error));
  CHECK(error.message.find("nothing to explain") != std::string::npos);
  CHECK_FALSE(parse_query("A,,B:Room12", error));
  CHECK(error.message.find("empty step") != std::string::npos);
  CHECK_FALSE(parse_query("A,:Room12", error));
  // Terminal control bytes are never echoed.
  CHECK_FALSE(parse_query("\x1b[31m", error));
  CHECK(error.message.find('\x1b') == std::string::npos);
}
