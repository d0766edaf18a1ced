#include "core/diagnostics.h"

#include <catch2/catch.hpp>

namespace biofid {
namespace {

TEST_CASE("a diagnostic names place, key, value, rule and fix") {
  const Diagnostic d{.file = "k.yaml",
                     .line = 14,
                     .column = 7,
                     .key = "setup.impactor.mass",
                     .value = "-23.4 kg",
                     .rule = "must be > 0",
                     .fix = "masses are positive"};
  CHECK(d.Format() ==
        "k.yaml:14:7: setup.impactor.mass = \"-23.4 kg\": must be > 0 (masses are positive)");
}

TEST_CASE("every diagnostic is kept and thrown together") {
  Diagnostics diag;
  diag.Add({.file = "a", .line = 1, .rule = "one"});
  diag.Add({.file = "a", .line = 2, .rule = "two"});
  try {
    diag.ThrowIfAny();
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.diagnostics().size() == 2);
    CHECK(std::string(e.what()) == "a:1: one\na:2: two");
  }
}

TEST_CASE("did you mean finds near misses only") {
  CHECK(DidYouMean("impacter", {"impactor", "speed"}) == "impactor");
  CHECK(DidYouMean("colour", {"impactor", "speed"}).empty());
}

}  // namespace
}  // namespace biofid
