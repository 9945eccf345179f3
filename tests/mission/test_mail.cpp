// The mail delivery robot of the thesis's section 8.3 over the link: the
// plan for PkgRoom12 from Corridor1 ⊓ PkgRoom10 (kb/mail.kb) picks the
// map's Package1 up in Room10 and puts it down in Room12. Truth: where the
// simulator says the package lies at the end.
#include <doctest/doctest.h>

#include "mail_activities.hpp"
#include "mission.hpp"

using namespace tino;

namespace {

test::Mission mail(std::string name, bool door4) {
  return {.name = std::move(name),
          .activity = generated::mail::COND_PLAN_FOR_PkgRoom12,
          .world = {.doors = {{"Door2", true}, {"Door4", door4}, {"Door8", true}}},
          .truth = {.ends_in = "Room12",
                    .rooms_in_order = std::vector<std::string>{"Room10", "Room12"},
                    .packages = {{"Package1", "Room12"}}},
          .speed = 25};
}

}  // namespace

TEST_CASE("mission: mail, Door4 closed - Package1 from Room10 round by Door8 into Room12 (Fig. 8.4)") {
  test::check_mission(mail("mail-door8", false));
}
TEST_CASE("mission: mail, Door4 open - Package1 from Room10 through Door4 into Room12") {
  test::check_mission(mail("mail-door4", true));
}
