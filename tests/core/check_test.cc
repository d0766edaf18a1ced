// BIOFID_CHECK aborts with file:line, the condition and the message, in every build; a check
// that holds evaluates nothing else.
#include "core/check.h"

#include <csignal>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

#include "tests/run_in_child.h"

namespace biofid {
namespace {

using testing::ChildOutcome;
using testing::RunInChild;

TEST_CASE("a failed check aborts with the place, the condition and the message") {
  const ChildOutcome out = RunInChild([] {
    const int channel = -1;
    BIOFID_CHECK(channel >= 0) << "corridor '"
                               << "force"
                               << "' names no channel";
  });
  CHECK(out.signal == SIGABRT);
  CHECK_THAT(out.stderr_text,
             Catch::Contains("check_test.cc:") && Catch::Contains("check failed: channel >= 0") &&
                 Catch::Contains("corridor 'force' names no channel") &&
                 Catch::Contains("a bug in biofid"));
}

TEST_CASE("a check that holds neither aborts nor evaluates its message") {
  int evaluated = 0;
  auto count = [&] { return ++evaluated; };
  BIOFID_CHECK(1 + 1 == 2) << count();
  CHECK(evaluated == 0);
  // the macro is one expression: it nests in if/else as written
  bool other_branch = false;
  if (evaluated != 0)
    BIOFID_CHECK(false) << "not reached";
  else
    other_branch = true;
  CHECK(other_branch);
}

}  // namespace
}  // namespace biofid
