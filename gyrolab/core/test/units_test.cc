// Tests of the typed-quantity layer: the handbook's conversion table (Kearfott 1967, p. 66,
// "Useful Conversion Factors"), the conventions that cause factor-of-60 and g errors, and
// compile-time checks that wrong-dimension code does not compile.
//
// Tolerances for handbook figures come from the digits the handbook prints: half a unit in
// the last printed place where the handbook rounded, one unit where it truncated (it truncates
// 57.29, 3.437 and 980). Exact conversions are checked to a few ulp: each constant is at most
// three or four correctly rounded double operations from its exact value, so its relative
// error is below 4ε and a ratio of two is below 8ε.
#include "gyrolab/core/units.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include <gtest/gtest.h>

namespace gyrolab::units {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Relative tolerance for ratios of exactly defined constants (see the file comment).
constexpr double kExactRel = 8 * kEps;

// |actual - expected| <= rel·|expected|.
::testing::AssertionResult NearRel(double actual, double expected, double rel) {
  if (std::fabs(actual - expected) <= rel * std::fabs(expected)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "actual " << actual << " expected " << expected << " relative error "
         << std::fabs(actual - expected) / std::fabs(expected) << " > " << rel;
}

// ---------------------------------------------------------------------------------------------
// Detectors for expressions that must not compile.
template <class A, class B>
concept Addable = requires(A a, B b) {
  a + b;
};
template <class A, class B>
concept Subtractable = requires(A a, B b) {
  a - b;
};
template <class A, class B>
concept AddAssignable = requires(A a, B b) {
  a += b;
};
template <class A, class B>
concept EqualityComparable = requires(A a, B b) {
  a == b;
};
template <class A, class B>
concept LessComparable = requires(A a, B b) {
  a < b;
};
template <class A, class B>
concept ThreeWayComparable = requires(A a, B b) {
  a <=> b;
};
template <class Q, class U>
concept ExpressibleIn = requires(Q q, U unit) {
  q.in(unit);
};
template <class Q>
concept HasValue = requires(Q q) {
  q.value();
};
template <class Q>
concept HasSqrt = requires(Q q) {
  Sqrt(q);
};

// Same dimension: everything compiles.
static_assert(Addable<AngularRate, AngularRate>);
static_assert(Subtractable<Length, Length>);
static_assert(AddAssignable<Torque, Torque>);
static_assert(EqualityComparable<Time, Time>);
static_assert(LessComparable<Time, Time>);
static_assert(ThreeWayComparable<Time, Time>);
static_assert(ExpressibleIn<AngularRate, AngularRate>);
static_assert(HasValue<Dimensionless>);
static_assert(HasSqrt<Time>);

// Mixed dimensions: nothing compiles.
static_assert(!Addable<AngularRate, Length>);  // deg_per_h + m
static_assert(!Addable<Length, AngularRate>);
static_assert(!Addable<Length, double>);  // no silent SI assumption for a bare number
static_assert(!Addable<Angle, double>);   // not even for dimensionless
static_assert(!Subtractable<Time, Length>);
static_assert(!Subtractable<Acceleration, Velocity>);
static_assert(!AddAssignable<Torque, Force>);
static_assert(!AddAssignable<Length, double>);
static_assert(!EqualityComparable<Time, Length>);
static_assert(!EqualityComparable<Length, double>);
static_assert(!LessComparable<AngularRate, Acceleration>);
static_assert(!LessComparable<Dimensionless, double>);
static_assert(!ThreeWayComparable<Torque, MomentOfInertia>);
static_assert(!ExpressibleIn<AngularRate, Length>);           // (x * deg_per_h).in(m)
static_assert(!ExpressibleIn<AngleRandomWalk, AngularRate>);  // °/√h is not °/h
static_assert(!ExpressibleIn<Torque, Force>);                 // dyne·cm is not dyne
static_assert(!ExpressibleIn<Acceleration, RatePerAcceleration>);
static_assert(!ExpressibleIn<Length, double>);
// .value() only for dimensionless quantities.
static_assert(!HasValue<Length>);
static_assert(!HasValue<AngularRate>);
// Sqrt only where the result's exponents are whole multiples of 1/2.
static_assert(!HasSqrt<AngleRandomWalk>);
static_assert(!HasSqrt<Quantity<0, 0, 1, 0, 0>>);
// No implicit conversions between quantities and doubles, either way.
static_assert(!std::is_convertible_v<Dimensionless, double>);
static_assert(!std::is_convertible_v<double, Dimensionless>);
static_assert(!std::is_convertible_v<double, Length>);
static_assert(!std::is_convertible_v<Length, double>);
static_assert(!std::is_convertible_v<Time, Length>);

// Products and quotients combine dimensions into the named aliases.
static_assert(std::is_same_v<decltype(Length{} / Time{}), Velocity>);
static_assert(std::is_same_v<decltype(Velocity{} / Time{}), Acceleration>);
static_assert(std::is_same_v<decltype(Mass{} * Acceleration{}), Force>);
static_assert(std::is_same_v<decltype(Force{} * Length{}), Torque>);
static_assert(std::is_same_v<decltype(Mass{} * Length{} * Length{}), MomentOfInertia>);
static_assert(std::is_same_v<decltype(MomentOfInertia{} * AngularRate{}), AngularMomentum>);
static_assert(std::is_same_v<decltype(Torque{} * Time{}), RotationalDamping>);
static_assert(std::is_same_v<decltype(Torque{} / Angle{}), RotationalStiffness>);
static_assert(std::is_same_v<decltype(Torque{} / AngularMomentum{}), AngularRate>);
static_assert(std::is_same_v<decltype(AngularRate{} / Acceleration{}), RatePerAcceleration>);
static_assert(
    std::is_same_v<decltype(RatePerAcceleration{} / Acceleration{}), RatePerAccelerationSquared>);
static_assert(std::is_same_v<decltype(Torque{} / Current{}), TorquePerCurrent>);
static_assert(std::is_same_v<decltype(Force{} * Velocity{} / Current{}), Voltage>);  // W/A
static_assert(std::is_same_v<decltype(Length{} / Length{}), Dimensionless>);
static_assert(std::is_same_v<decltype(1.0 / Time{}), Frequency>);
static_assert(std::is_same_v<decltype(Sqrt(Time{})), Quantity<0, 0, 1, 0, 0>>);
static_assert(std::is_same_v<decltype(Angle{} / Sqrt(Time{})), AngleRandomWalk>);
static_assert(std::is_same_v<decltype(AngularRate{} / Sqrt(Frequency{})), AngleRandomWalk>);
static_assert(std::is_same_v<decltype(AngularRate{} / Sqrt(Time{})), RateRandomWalk>);
static_assert(std::is_same_v<decltype(Velocity{} / Sqrt(Time{})), VelocityRandomWalk>);
static_assert(
    std::is_same_v<decltype(Acceleration{} / Sqrt(Frequency{})), AccelerationNoiseDensity>);
static_assert(
    std::is_same_v<decltype(Sqrt(AngleRandomWalk{} * AngleRandomWalk{})), AngleRandomWalk>);

// Everything is usable in constant expressions (exact cases only, so == is safe).
static_assert((2.0 * km).in(m) == 2000.0);
static_assert((3.0 * hour).in(s) == 10800.0);
static_assert((-(2.0 * m)).si() == -2.0);
static_assert(2.0 * m < 3.0 * m && 3.0 * m >= 3.0 * m && 2.0 * m != 3.0 * m);
static_assert(Abs(-5.0 * V) == 5.0 * V);
static_assert(((4.0 * s) * (2.0 * s)).si() == 8.0);
static_assert((6.0 * m / (3.0 * s)).in(m_per_s) == 2.0);
static_assert(Sqrt(16.0 * (m * m)) == 4.0 * m);
static_assert(Sqrt(hour) == sqrt_h);  // √3600 s = 60 √s exactly
static_assert((m / m).value() == 1.0);
static_assert(g0.si() == 9.80665);
static_assert([] {
  Length x = 1.0 * m;
  x += 2.0 * m;
  x -= 0.5 * m;
  x *= 4.0;
  x /= 2.0;
  return x.si();
}() == 5.0);

// ---------------------------------------------------------------------------------------------
// The handbook's table, p. 66: angles and angular rates.

TEST(Units, OneRadianIs57Point29Degrees) {
  // Exact: 180/π = 57.295779513... °.
  EXPECT_TRUE(NearRel(rad.in(deg), 180.0 / std::numbers::pi, kExactRel));
  // The handbook truncates to 57.29 (rounded would be 57.30): one unit in the last place.
  EXPECT_NEAR(rad.in(deg), 57.29, 0.01);
}

TEST(Units, OneDegreeIs0Point01745Radians) {
  EXPECT_TRUE(NearRel(deg.in(rad), 0.017453292519943295, kExactRel));  // π/180
  // Printed 0.01745, rounded: half a unit in the fifth decimal.
  EXPECT_NEAR(deg.in(rad), 0.01745, 0.000005);
}

TEST(Units, OneMilliradianIs3Point437Arcminutes) {
  EXPECT_TRUE(NearRel(mrad.in(arcmin), 3.437746770784939, kExactRel));  // 0.18·60/π
  // Printed 3.437, truncated (rounded would be 3.438): one unit in the third decimal.
  EXPECT_NEAR(mrad.in(arcmin), 3.437, 0.001);
}

TEST(Units, OneArcminuteIs0Point2909Milliradians) {
  EXPECT_TRUE(NearRel(arcmin.in(mrad), 0.29088820866572157, kExactRel));  // π/10.8
  // Printed 0.2909, rounded: half a unit in the fourth decimal.
  EXPECT_NEAR(arcmin.in(mrad), 0.2909, 0.00005);
}

TEST(Units, OneDegreePerHourIs4Point848MicroradiansPerSecond) {
  EXPECT_TRUE(NearRel(deg_per_h.in(rad_per_s), 4.84813681109536e-06, kExactRel));  // π/648000
  // Printed 4.848e-6, rounded: half a unit in the fourth significant figure.
  EXPECT_NEAR(deg_per_h.in(rad_per_s), 4.848e-6, 0.0005e-6);
  EXPECT_NEAR(deg_per_h.in(urad / s), 4.848, 0.0005);
}

TEST(Units, OneMilliradianPerSecondIs206Point265DegreesPerHourNotTheHandbooks206Point22) {
  // Exact: 1e-3 · 3600 · 180/π = 648/π = 206.26480624... °/h.
  EXPECT_TRUE(NearRel(mrad_per_s.in(deg_per_h), 648.0 / std::numbers::pi, kExactRel));
  // The handbook prints 206.22, which is wrong in its fourth digit (206.26 would be right):
  // its error, 0.045 °/h, is 4.5 units of its last printed place. We check it only to five
  // such units (0.05 °/h, 2.4e-4 relative) and pin that it is outside its printed precision,
  // so nobody "fixes" the constant to match it.
  EXPECT_NEAR(mrad_per_s.in(deg_per_h), 206.22, 0.05);
  EXPECT_GT(std::fabs(mrad_per_s.in(deg_per_h)-206.22), 0.01);
}

TEST(Units, OneMeruIs0Point015DegreesPerHour) {
  // Exact by definition: 1e-3 · 7.292115e-5 rad/s = 0.01504107 °/h.
  EXPECT_TRUE(NearRel(meru.in(deg_per_h), 7.292115e-8 * 648000.0 / std::numbers::pi, kExactRel));
  EXPECT_TRUE(NearRel(meru.in(rad_per_s), 7.292115e-8, kExactRel));
  // The handbook (p. 29) prints 0.015, two significant figures: half a unit is 0.0005 °/h.
  EXPECT_NEAR(meru.in(deg_per_h), 0.015, 0.0005);
}

// The handbook's table, p. 66: low-level torques.

TEST(Units, OneThousandMilligramMillimetresAre98DyneCentimetres) {
  // Exact: 1000 · 1e-6 kg · 9.80665 m/s² · 1e-3 m = 98.0665 dyne·cm.
  EXPECT_TRUE(NearRel((1000.0 * mg_mm).in(dyne_cm), 98.0665, kExactRel));
  // Printed 98, rounded to whole dyne·cm: half a unit is 0.5.
  EXPECT_NEAR((1000.0 * mg_mm).in(dyne_cm), 98.0, 0.5);
}

TEST(Units, NineHundredEightyDyneCentimetresAreOneGramCentimetre) {
  // Exact: 1 gram-force·cm = 1e-3 kg · 9.80665 m/s² · 1e-2 m = 980.665 dyne·cm.
  EXPECT_TRUE(NearRel(gram_cm.in(dyne_cm), 980.665, kExactRel));
  // The handbook truncates 980.665 to 980 (rounded would be 981): one unit, 1 dyne·cm.
  EXPECT_NEAR(gram_cm.in(dyne_cm), 980.0, 1.0);
  // Read the other way round, 980 dyne·cm is 1 gram·cm to one unit of the truncated "980".
  EXPECT_NEAR((980.0 * dyne_cm).in(gram_cm), 1.0, 1.0 / 980.0);
}

TEST(Units, ZeroPoint014InchOuncesAreOneGramCentimetre) {
  // Exact: 9.80665e-5 N·m / 0.00706155181 N·m = 0.0138874 in·oz.
  EXPECT_TRUE(NearRel(gram_cm.in(in_oz), 0.013887386594322997, kExactRel));
  // Printed .014, rounded to the third decimal: half a unit is 0.0005.
  EXPECT_NEAR(gram_cm.in(in_oz), 0.014, 0.0005);
}

TEST(Units, ZeroPoint001GramCentimetreIsTenMilligramMillimetres) {
  // Exact: both are weights of g0 times a lever, 1e-3 · 1e-3 kg · 1e-2 m = 10 · 1e-6 kg · 1e-3 m.
  EXPECT_TRUE(NearRel((0.001 * gram_cm).in(mg_mm), 10.0, kExactRel));
}

TEST(Units, OneDyneCentimetreIs0Point0000142InchOuncesNotTheHandbooks0Point0000143) {
  // Exact: 1e-7 N·m / 0.00706155181 N·m = 1.41612e-5 in·oz.
  EXPECT_TRUE(NearRel(dyne_cm.in(in_oz), 1.4161193266123495e-05, kExactRel));
  // The handbook's .0000143 is its own rounded figures chained, .014 in·oz / 980 dyne·cm =
  // 1.4286e-5, so it carries the 2-figure precision of ".014": ±0.0005/0.014 = ±3.6 %.
  EXPECT_NEAR(0.014 / 980.0, 1.43e-5, 0.005e-5);
  EXPECT_TRUE(NearRel(dyne_cm.in(in_oz), 1.43e-5, 0.0005 / 0.014));
}

TEST(Units, InchOunceIsOunceForceTimesInch) {
  // Avoirdupois ounce 0.028349523125 kg (lb/16, 1959), times g0 and 0.0254 m, all exact:
  // 0.0070615518142260435 N·m; ozf = 0.27801385095378125 N.
  EXPECT_TRUE(NearRel(in_oz.in(N_m), 0.0070615518142260435, kExactRel));
  EXPECT_TRUE(NearRel((in_oz / inch).in(N), 0.27801385095378125, kExactRel));
}

// ---------------------------------------------------------------------------------------------
// Conventions that cause factor-of-60 and g errors.

TEST(Units, OneDegreePerRootHourIsSixtyDegreesPerHourPerRootHertz) {
  // °/√h = ° / (60 √s) and °/h/√Hz = (° / 3600 s) · √s = ° / (3600 √s): ratio 60.
  EXPECT_TRUE(NearRel(deg_per_sqrt_h.in(deg_per_h_per_sqrt_hz), 60.0, kExactRel));
}

TEST(Units, OneDegreePerRootHourIsOneSixtiethDegreePerRootSecond) {
  // √h = √3600 √s = 60 √s exactly.
  EXPECT_TRUE(NearRel(deg_per_sqrt_h.in(deg / sqrt_s), 1.0 / 60.0, kExactRel));
  EXPECT_TRUE(NearRel(deg_per_sqrt_h.si(), std::numbers::pi / 180.0 / 60.0, kExactRel));
  // Same result through Sqrt of the hour.
  EXPECT_TRUE(NearRel((deg / Sqrt(hour)).in(deg_per_sqrt_h), 1.0, kExactRel));
}

TEST(Units, RateNoiseDensityInRadiansPerSecondPerRootHertzIsAnAngleRandomWalk) {
  // (rad/s)/√Hz = rad/√s, so 1 °/√h = (π/180)/60 rad/s/√Hz.
  EXPECT_TRUE(
      NearRel(deg_per_sqrt_h.in(rad_per_s_per_sqrt_hz), std::numbers::pi / 10800.0, kExactRel));
}

TEST(Units, RateRandomWalkAndVelocityRandomWalkUseRootHours) {
  // °/h/√h = (π/180)/3600/60 rad/s/√s; m/s/√h = (1/60) m/s/√s.
  EXPECT_TRUE(NearRel(deg_per_h_per_sqrt_h.si(), std::numbers::pi / 180.0 / 216000.0, kExactRel));
  EXPECT_TRUE(NearRel(m_per_s_per_sqrt_h.si(), 1.0 / 60.0, kExactRel));
  // 1 µg/√Hz = 9.80665e-6 m/s²·√s = 9.80665e-6 · 60 m/s/√h.
  EXPECT_TRUE(NearRel(ug_per_sqrt_hz.in(m_per_s_per_sqrt_h), 9.80665e-6 * 60.0, kExactRel));
}

TEST(Units, AccelerationRandomWalkAndRampsUseHours) {
  // m/s/h^1.5 = (1/3600)(1/60) m/s²/√s; µg/√h = 9.80665e-6/60 m/s²/√s = 0.0353 m/s/h^1.5.
  EXPECT_TRUE(NearRel(m_per_s_per_h_per_sqrt_h.si(), 1.0 / 216000.0, kExactRel));
  EXPECT_TRUE(NearRel(ug_per_sqrt_h.si(), 9.80665e-6 / 60.0, kExactRel));
  EXPECT_TRUE(NearRel(ug_per_sqrt_h.in(m_per_s_per_h_per_sqrt_h), 9.80665e-6 * 3600.0, kExactRel));
  EXPECT_TRUE(NearRel(ug_per_s.si(), 9.80665e-6, kExactRel));
  EXPECT_TRUE(NearRel(ug_per_s.in(ug_per_h), 3600.0, kExactRel));
  // °/h² = (π/180)/3600² rad/s².
  EXPECT_TRUE(NearRel(deg_per_h_per_h.si(), std::numbers::pi / 180.0 / 3600.0 / 3600.0, kExactRel));
}

TEST(Units, StandardGravityIsExactly9Point80665MetresPerSecondSquared) {
  // 3rd CGPM (1901): exact, and the double nearest 9.80665 with no arithmetic in between.
  EXPECT_EQ(g0.si(), 9.80665);
  EXPECT_EQ(g0.in(m_per_s2), 9.80665);
  EXPECT_TRUE(NearRel(mg.si(), 9.80665e-3, kExactRel));
  EXPECT_TRUE(NearRel(ug.si(), 9.80665e-6, kExactRel));
  EXPECT_TRUE(NearRel((1.0 * m_per_s2).in(mg), 1000.0 / 9.80665, kExactRel));
}

TEST(Units, DegreePerHourPerGIsARatePerStandardGravity) {
  // 1 °/h/g = 4.848e-6 rad/s / 9.80665 m/s² = 4.9437e-7 s/m, and under 1 g0 it drifts 1 °/h.
  EXPECT_TRUE(NearRel(deg_per_h_per_g.si(), std::numbers::pi / 648000.0 / 9.80665, kExactRel));
  EXPECT_TRUE(NearRel((0.3 * deg_per_h_per_g * (2.0 * g0)).in(deg_per_h), 0.6, kExactRel));
  EXPECT_TRUE(
      NearRel((0.02 * deg_per_h_per_g2 * (3.0 * g0) * (3.0 * g0)).in(deg_per_h), 0.18, kExactRel));
}

TEST(Units, TwentyFourThousandRpmIs800PiRadiansPerSecond) {
  // The handbook's synchronous wheel speed: 24 000 · 2π/60 = 800π = 2513.27 rad/s.
  EXPECT_TRUE(NearRel((24000.0 * rpm).in(rad_per_s), 800.0 * std::numbers::pi, kExactRel));
  // Handbook eq 42, N = (2φ/p)·f: a three-phase six-pole motor on 400 cps turns 400 rev/s.
  // Cycles become revolutions only through an explicit `rev`.
  const AngularRate wheel = (2.0 * 3.0 / 6.0) * (400.0 * cps) * rev;
  EXPECT_TRUE(NearRel(wheel.in(rpm), 24000.0, kExactRel));
  EXPECT_TRUE(NearRel((24000.0 * rpm).in(rev / s), 400.0, kExactRel));
  // A frequency in Hz is cycles per second, not rad/s: 1 rev/s is 2π Hz in this algebra.
  EXPECT_TRUE(NearRel((60.0 * rpm).in(Hz), 2.0 * std::numbers::pi, kExactRel));
  EXPECT_TRUE(cps == Hz);
}

TEST(Units, SiderealRateIs15Point0411DegreesPerHour) {
  // Handbook p. 26: 1.00274 turns per 24 h, i.e. 15.0411 °/h; printed to 6 figures, rounded.
  EXPECT_NEAR((rev / sidereal_day).in(deg_per_h), 15.0411, 0.00005);
  EXPECT_NEAR(day.in(sidereal_day), 1.00274, 0.000005);
  // The WGS84 earth rate agrees with the mean sidereal day to 1e-7 (precession and rounding
  // of ω_e to 7 figures: (86164.1006 - 86164.0905) / 86164 s = 1.2e-7).
  EXPECT_TRUE(NearRel((1000.0 * meru).in(rev / sidereal_day), 1.0, 2e-7));
}

TEST(Units, LengthAndTimeUnitsAreExact) {
  EXPECT_TRUE(NearRel(inch.si(), 0.0254, kExactRel));
  EXPECT_TRUE(NearRel(ft.in(inch), 12.0, kExactRel));
  EXPECT_TRUE(NearRel(nmi.in(m), 1852.0, kExactRel));
  EXPECT_TRUE(NearRel(ft_per_s.in(m_per_s), 0.3048, kExactRel));
  EXPECT_TRUE(NearRel(day.in(hour), 24.0, kExactRel));
  EXPECT_TRUE(NearRel(hour.in(min), 60.0, kExactRel));
  EXPECT_TRUE(NearRel((1.0 * s).in(ms), 1000.0, kExactRel));
  EXPECT_TRUE(NearRel((1.0 * ms).in(us), 1000.0, kExactRel));
  EXPECT_TRUE(NearRel((1.0 * kg).in(gram), 1000.0, kExactRel));
}

TEST(Units, AngleUnitsAreFractionsOfARevolution) {
  EXPECT_TRUE(NearRel(rev.in(deg), 360.0, kExactRel));
  EXPECT_TRUE(NearRel(deg.in(arcmin), 60.0, kExactRel));
  EXPECT_TRUE(NearRel(arcmin.in(arcsec), 60.0, kExactRel));
  EXPECT_TRUE(NearRel(mrad.in(urad), 1000.0, kExactRel));
  EXPECT_TRUE(NearRel(deg_per_s.in(deg_per_min), 60.0, kExactRel));
  EXPECT_TRUE(NearRel(deg_per_min.in(deg_per_h), 60.0, kExactRel));
  EXPECT_TRUE(NearRel((1.0 * deg_per_s2).in(rad_per_s2), std::numbers::pi / 180.0, kExactRel));
  EXPECT_TRUE(NearRel((50.0 * ppm).value(), 5e-5, kExactRel));
}

TEST(Units, GyroRotorAndFloatUnitsAreCgsMultiplesOfSi) {
  // g·cm² = 1e-7 kg·m²; dyne·cm = 1e-7 N·m; dyne = 1e-5 N (all exact CGS–SI factors).
  EXPECT_TRUE(NearRel(g_cm2.in(kg_m2), 1e-7, kExactRel));
  EXPECT_TRUE(NearRel(g_cm2_per_s.si(), 1e-7, kExactRel));
  EXPECT_TRUE(NearRel(dyne.in(N), 1e-5, kExactRel));
  EXPECT_TRUE(NearRel(dyne_cm.in(N_m), 1e-7, kExactRel));
  EXPECT_TRUE(NearRel(dyne_cm_s.si(), 1e-7, kExactRel));
  EXPECT_TRUE(NearRel(dyne_cm_per_rad.in(dyne_cm), 1.0, kExactRel));
  EXPECT_TRUE(NearRel(dyne_cm_per_mA.in(N_m / A), 1e-4, kExactRel));
  EXPECT_TRUE(NearRel(dyne_cm_per_mA2.in(N_m / (A * A)), 0.1, kExactRel));
  // H/B: a rotor of 2e5 g·cm²/s over a float damping of 1e5 dyne·cm·s is a gain of 2.
  EXPECT_TRUE(NearRel((2e5 * g_cm2_per_s / (1e5 * dyne_cm_s)).value(), 2.0, kExactRel));
  // Precession ω = T/H: 1 dyne·cm on 1e5 g·cm²/s precesses at 1e-5 rad/s.
  EXPECT_TRUE(NearRel((dyne_cm / (1e5 * g_cm2_per_s)).in(rad_per_s), 1e-5, kExactRel));
}

TEST(Units, ElectricalUnitsComposeToVolts) {
  // 1 V = 1 W / 1 A = 1 N·m/s / 1 A.
  EXPECT_TRUE(NearRel((N_m / s / A).in(V), 1.0, kExactRel));
  EXPECT_TRUE(NearRel(V.in(mV), 1000.0, kExactRel));
  EXPECT_TRUE(NearRel(mA.in(uA), 1000.0, kExactRel));
  // A 10 V/rad pickoff is 10·π/180 V/deg.
  EXPECT_TRUE(NearRel((10.0 * V_per_rad).in(V_per_deg), std::numbers::pi / 18.0, kExactRel));
  // A 15 °/h/mA torquer at 2 mA commands 30 °/h.
  EXPECT_TRUE(NearRel((15.0 * deg_per_h_per_mA * (2.0 * mA)).in(deg_per_h), 30.0, kExactRel));
  EXPECT_TRUE(NearRel((300.0 * K).si(), 300.0, kExactRel));
}

// ---------------------------------------------------------------------------------------------
// Arithmetic.

TEST(Units, SumsAndDifferencesStayInTheirDimension) {
  const AngularRate bias = 0.05 * deg_per_h + 2.0 * meru;
  EXPECT_TRUE(NearRel(bias.in(deg_per_h), 0.05 + 2.0 * meru.in(deg_per_h), kExactRel));
  const Length d = 1.0 * ft - 12.0 * inch;
  // 0.3048 - 12·0.0254 in double: a few ulp of 0.3 m.
  EXPECT_NEAR(d.si(), 0.0, 4 * kEps);
  EXPECT_TRUE(NearRel((-bias).in(deg_per_h), -bias.in(deg_per_h), 0.0));
  EXPECT_TRUE(NearRel((+bias).si(), bias.si(), 0.0));
}

TEST(Units, ComparisonsOrderQuantitiesOfOneDimension) {
  EXPECT_TRUE(1.0 * meru < 0.016 * deg_per_h);
  EXPECT_TRUE(1.0 * meru > 0.015 * deg_per_h);
  EXPECT_TRUE(1.0 * ft <= 1.0 * ft);
  EXPECT_TRUE(1.0 * inch != 1.0 * cm);
  EXPECT_TRUE(60.0 * min == 1.0 * hour);
  EXPECT_TRUE(Abs(-3.0 * mA) == 3.0 * mA);
  // NaN is unordered and unequal.
  const Length nan = std::numeric_limits<double>::quiet_NaN() * m;
  EXPECT_FALSE(nan == nan);
  EXPECT_FALSE(nan < 1.0 * m);
  EXPECT_FALSE(nan >= 1.0 * m);
}

TEST(Units, DefaultQuantityIsZeroAndFromSiRoundTrips) {
  EXPECT_EQ(Torque{}.si(), 0.0);
  EXPECT_EQ(AngularRate::FromSi(7.292115e-5).si(), 7.292115e-5);
  EXPECT_EQ(AngularRate::FromSi(7.292115e-5).in(rad_per_s), 7.292115e-5);
}

TEST(Units, PlainDegreeHelpersKeepTheirEvaluationOrderBitForBit) {
  // The helpers exist so that code that wrote x·180/π or d·π/180 by hand keeps its bits.
  volatile double three = 3.0, thirty = 30.0;  // defeat constant folding
  EXPECT_EQ(DegreesFromRadians(thirty), thirty * 180.0 / std::numbers::pi);
  EXPECT_EQ(RadiansFromDegrees(three), three * std::numbers::pi / 180.0);
  EXPECT_EQ(kDegreesPerRadian, 180.0 / std::numbers::pi);
  EXPECT_EQ(kRadiansPerDegree, std::numbers::pi / 180.0);
  EXPECT_EQ(kRadiansPerDegree, deg.si());
  // The other orders differ in the last bit for these inputs, so the choice matters.
  EXPECT_NE(RadiansFromDegrees(three), (three * deg).si());
  EXPECT_NE(DegreesFromRadians(thirty), thirty * kDegreesPerRadian);
  EXPECT_NE(DegreesFromRadians(thirty), (thirty * rad).in(deg));
  // ... by one ulp at most.
  EXPECT_TRUE(NearRel(RadiansFromDegrees(three), (three * deg).si(), kEps));
  EXPECT_TRUE(NearRel(DegreesFromRadians(thirty), (thirty * rad).in(deg), kEps));
}

TEST(Units, SqrtHalvesExponentsAndAgreesWithStdSqrtAtRunTime) {
  // Run time: std::sqrt, correctly rounded.
  volatile double x = 2.0;  // defeat constant folding
  EXPECT_EQ(Sqrt(x * s).si(), std::sqrt(2.0));
  // An angle random walk from a one-sided rate PSD: ARW = √S.
  const auto psd = (1e-10 * rad_per_s) * (1e-10 * rad_per_s) / Hz;
  EXPECT_TRUE(NearRel(Sqrt(psd).in(rad_per_s_per_sqrt_hz), 1e-10, kExactRel));
  // Compile time: Newton's iteration, within 1 ulp of std::sqrt.
  constexpr double kCompileTime[] = {Sqrt(2.0 * s).si(), Sqrt(1e-300 * s).si(),
                                     Sqrt(3.7e250 * s).si(), Sqrt(0.1 * s).si()};
  const double inputs[] = {2.0, 1e-300, 3.7e250, 0.1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(NearRel(kCompileTime[i], std::sqrt(inputs[i]), kEps)) << inputs[i];
  }
  static_assert(Sqrt(0.0 * s).si() == 0.0);
  static_assert(Sqrt(-1.0 * s).si() != Sqrt(-1.0 * s).si());  // NaN
  static_assert(Sqrt(std::numeric_limits<double>::infinity() * s).si() ==
                std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(Sqrt(-x * s).si()));
}

}  // namespace
}  // namespace gyrolab::units
