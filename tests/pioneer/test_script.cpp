#include <doctest/doctest.h>

#include "drive/script.hpp"

using namespace tino::drive;

TEST_CASE("tino-drive motion scripts parse, with statement numbers in errors") {
  ScriptError error;
  const auto steps = parse_script("vel 200; wait 2 # forward\nrvel -30;wait 1.5; vel2 100 -100; sonar off; stop", error);
  REQUIRE(steps);
  REQUIRE(steps->size() == 7);
  CHECK((*steps)[0].kind == Step::Kind::vel);
  CHECK((*steps)[0].a == 200);
  CHECK((*steps)[2].a == -30);
  CHECK((*steps)[4].b == -100);
  CHECK((*steps)[5].a == 0);
  CHECK(parse_script("", error)->empty());
  CHECK_FALSE(parse_script("vel 100; fly 3", error));
  CHECK(error.statement == 2);
  CHECK(error.message.find("unknown command `fly`") != std::string::npos);
  CHECK_FALSE(parse_script("wait -1", error));
  CHECK_FALSE(parse_script("vel fast", error));
  CHECK_FALSE(parse_script("vel2 1", error));
}
