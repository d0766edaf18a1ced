#include "core/units.h"

#include <catch2/catch.hpp>

namespace biofid {
namespace {

using Catch::Matchers::Contains;

// Conversions are exact definitions (NIST SP 811), so compare to a few ulps.
constexpr double kExact = 1e-12;

double Si(const char* text, Dimension d) {
  const Quantity q = ParseQuantity(text, d);
  INFO(text << ": " << q.error);
  REQUIRE(q.ok());
  return q.si;
}

TEST_CASE("quantities from the literature convert to SI") {
  CHECK(Si("23.4 kg", Dimension::Mass()) == Approx(23.4).epsilon(kExact));
  CHECK(Si("4.3 m/s", Dimension::Velocity()) == Approx(4.3).epsilon(kExact));
  CHECK(Si("16 mph", Dimension::Velocity()) == Approx(16 * 0.44704).epsilon(kExact));
  CHECK(Si("152 mm", Dimension::Length()) == Approx(0.152).epsilon(kExact));
  CHECK(Si("3 in", Dimension::Length()) == Approx(0.0762).epsilon(kExact));
  CHECK(Si("1000 lbf", Dimension::Force()) == Approx(4448.2216152605).epsilon(kExact));
  CHECK(Si("2 ms", Dimension::Time()) == Approx(0.002).epsilon(kExact));
  CHECK(Si("15 g", Dimension::Acceleration()) == Approx(15 * 9.80665).epsilon(kExact));
  CHECK(Si("40 kph", Dimension::Velocity()) == Approx(40 / 3.6).epsilon(kExact));
  CHECK(Si("5 %", Dimension::None()) == Approx(0.05).epsilon(kExact));
  CHECK(Si("0.5", Dimension::None()) == Approx(0.5).epsilon(kExact));
  CHECK(Si("90 deg", Dimension::Angle()) == Approx(1.5707963267948966).epsilon(kExact));
}

TEST_CASE("lb is a mass where a mass is expected and a force where a force is expected") {
  CHECK(Si("50 lb", Dimension::Mass()) == Approx(22.6796185).epsilon(kExact));
  CHECK(Si("50 lb", Dimension::Force()) == Approx(222.41108076).epsilon(1e-10));
  // US stiffness units: lb/in is a force per length.
  CHECK(Si("600 lb/in", Dimension::Stiffness()) ==
        Approx(600 * 4.4482216152605 / 0.0254).epsilon(kExact));
}

TEST_CASE("compound units multiply and divide with exponents") {
  CHECK(Si("1 N*s/m", Dimension::Damping()) == 1.0);
  CHECK(Si("2 kN/mm", Dimension::Stiffness()) == Approx(2e6).epsilon(kExact));
  CHECK(Si("9.81 m/s^2", Dimension::Acceleration()) == Approx(9.81).epsilon(kExact));
  CHECK(Si("3 N.m/rad", Dimension::RotationalStiffness()) == Approx(3).epsilon(kExact));
  CHECK(Si("0.539 MPa", Dimension::Stress()) == Approx(539000).epsilon(kExact));
  CHECK(Si("2 kg*m^2", Dimension::Inertia()) == Approx(2).epsilon(kExact));
}

TEST_CASE("unit errors say what is wrong and suggest a fix") {
  CHECK_THAT(ParseQuantity("23.4 kgs", Dimension::Mass()).error, Contains("unknown unit 'kgs'"));
  CHECK_THAT(ParseQuantity("23.4 kgs", Dimension::Mass()).error, Contains("did you mean 'kg'"));
  CHECK_THAT(ParseQuantity("4.3 m/s", Dimension::Mass()).error,
             Contains("is a velocity, expected a mass"));
  CHECK_THAT(ParseQuantity("23.4", Dimension::Mass()).error, Contains("missing unit"));
  CHECK_THAT(ParseQuantity("heavy", Dimension::Mass()).error, Contains("not a number"));
  CHECK_FALSE(ParseQuantity("nan kg", Dimension::Mass()).ok());
  CHECK_FALSE(ParseQuantity("inf kg", Dimension::Mass()).ok());
  CHECK_FALSE(ParseQuantity("1 m/s^x", Dimension::Velocity()).ok());
}

TEST_CASE("dimensions have names and SI units") {
  CHECK(Dimension::Force().SiUnit() == "N");
  CHECK(Dimension::Stiffness().Name() == "stiffness");
  CHECK((Dimension::Force() / Dimension::Length()) == Dimension::Stiffness());
  CHECK(Dimension::Of(1, 3, -1).SiUnit() == "kg*m^3/s");
  CHECK(Dimension::FromName("velocity") == Dimension::Velocity());
  CHECK_FALSE(Dimension::FromName("speed").has_value());
}

TEST_CASE("FormatIn shows an SI value in a display unit") {
  CHECK(FormatIn(0.0234, "mm") == "23.4 mm");
  CHECK(FormatIn(4300, "kN") == "4.3 kN");
}

}  // namespace
}  // namespace biofid
