#pragma once
// Typed physical quantities for public boundaries: parameter structs, results, configuration.
// Values enter as `0.05 * deg_per_h` and leave as `.in(deg_per_h)`; inside kernels the SI value
// is lowered once with `.si()` and plain double / Eigen is used.
//
// A Quantity<L2, M2, T2, I2, Th2> holds one SI value (double) of dimension
//   m^(L2/2) · kg^(M2/2) · s^(T2/2) · A^(I2/2) · K^(Th2/2).
// The exponents are stored DOUBLED so that half-integer powers, which gyro and accelerometer
// noise coefficients need, are exact types: an angle random walk in rad/√s has T2 = -1, a
// rate random walk in rad/s/√s has T2 = -3.
//
// Angle is dimensionless (rad = 1), as in SI. Consequences the compiler cannot catch, so keep
// them in mind:
//   - AngularRate and Frequency are the same type (1/s). `Hz` and `cps` are cycles per second
//     as a frequency (1 Hz = 1/s); a shaft turning at one revolution per second turns at
//     2π rad/s, i.e. `1.0 * rev / s`, and `(60 * rpm).in(Hz)` is 2π, not 1.
//   - Torque and RotationalStiffness (N·m/rad) are the same type, and so are AngularMomentum
//     (kg·m²/s) and RotationalDamping (N·m·s/rad).
//   - Voltage and V/rad (a pickoff gradient) are the same type.
//
// Rules:
//   - `+ -`, `+= -=`, comparisons and `.in(unit)` only between quantities of one dimension;
//     anything else does not compile.
//   - `* /` between quantities combine dimensions; scalar `* /` keep them.
//   - `Sqrt(q)` halves every exponent. It takes only quantities whose exponents are whole
//     numbers (every doubled exponent even), so every exponent is always a whole multiple of
//     1/2: Sqrt(1.0 * Hz) is 1/√s, Sqrt(Sqrt(1.0 * Hz)) does not compile.
//   - There is no implicit conversion to or from double. `.si()` gives the SI value,
//     `.in(unit)` the value in a unit, `.value()` the value of a dimensionless quantity
//     (only those have it), `Quantity::FromSi(x)` builds one from an SI value.
//
// Unit constants are lower-case symbols (`deg_per_h`, `dyne_cm`, `g0`), an intended exception
// to the kUpperCamel constant rule so that code reads like the handbook. `u` stands for µ
// (us = microsecond, ug = micro-g, uA, urad). `mg` is milli-g (an acceleration); the
// milligram-force millimetre torque of the handbook's torque table is `mg_mm`. The symbols
// are short, so prefer `namespace u = gyrolab::units;` or `using gyrolab::units::deg_per_h;`
// over a using-directive in code with local variables.
//
// Every non-SI constant is SI-exact by definition, or names its defining source. Not here:
// affine units (°C, °F), which are not multiplicative; logarithmic units (dB).
#include <cmath>
#include <compare>
#include <limits>
#include <numbers>
#include <type_traits>

namespace gyrolab::units {

namespace internal {

// True when every doubled exponent is even, i.e. the quantity has whole-number exponents and
// its square root is representable.
template <int... kDoubledExponents>
concept AllEven = ((kDoubledExponents % 2 == 0) && ...);

// √x usable in constant expressions. At compile time: Newton's iteration from above, which
// decreases monotonically to within 1 ulp of √x; at run time: std::sqrt (correctly rounded).
// Negative or NaN x gives NaN, +∞ gives +∞.
constexpr double Sqrt(double x) {
  if (!std::is_constant_evaluated()) return std::sqrt(x);
  // NaN and negative inputs, then the fixed points 0 and +∞.
  if (!(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0 || x == std::numeric_limits<double>::infinity()) return x;
  // Start above √x (max(x, 1) ≥ √x) and iterate until Newton stops decreasing.
  double r = x > 1.0 ? x : 1.0;
  for (int i = 0; i < 4096; ++i) {
    const double next = 0.5 * (r + x / r);
    if (!(next < r)) break;
    r = next;
  }
  return r;
}

}  // namespace internal

// A value of dimension m^(L2/2) kg^(M2/2) s^(T2/2) A^(I2/2) K^(Th2/2), stored in SI.
// Default-constructed quantities are zero.
template <int L2, int M2, int T2, int I2, int Th2>
class Quantity {
 public:
  // Doubled exponents of length, mass, time, electric current, temperature.
  static constexpr int kLength2 = L2;
  static constexpr int kMass2 = M2;
  static constexpr int kTime2 = T2;
  static constexpr int kCurrent2 = I2;
  static constexpr int kTemperature2 = Th2;
  static constexpr bool kIsDimensionless = L2 == 0 && M2 == 0 && T2 == 0 && I2 == 0 && Th2 == 0;

  constexpr Quantity() = default;

  // The quantity whose SI value is `si` (e.g. AngularRate::FromSi(7.292115e-5)).
  static constexpr Quantity FromSi(double si) { return Quantity(si); }

  // The SI value (m, kg, s, A, K and their products; angles in rad).
  constexpr double si() const { return si_; }

  // The value expressed in `unit`: this / unit. Compiles only when `unit` has this dimension.
  constexpr double in(Quantity unit) const { return si_ / unit.si_; }

  // The plain number of a dimensionless quantity (an angle in rad, a ratio).
  constexpr double value() const requires kIsDimensionless { return si_; }

  constexpr Quantity operator+() const { return *this; }
  constexpr Quantity operator-() const { return Quantity(-si_); }

  constexpr Quantity& operator+=(Quantity other) {
    si_ += other.si_;
    return *this;
  }
  constexpr Quantity& operator-=(Quantity other) {
    si_ -= other.si_;
    return *this;
  }
  constexpr Quantity& operator*=(double factor) {
    si_ *= factor;
    return *this;
  }
  constexpr Quantity& operator/=(double divisor) {
    si_ /= divisor;
    return *this;
  }

  friend constexpr Quantity operator+(Quantity a, Quantity b) { return Quantity(a.si_ + b.si_); }
  friend constexpr Quantity operator-(Quantity a, Quantity b) { return Quantity(a.si_ - b.si_); }
  friend constexpr Quantity operator*(double factor, Quantity q) {
    return Quantity(factor * q.si_);
  }
  friend constexpr Quantity operator*(Quantity q, double factor) {
    return Quantity(q.si_ * factor);
  }
  friend constexpr Quantity operator/(Quantity q, double divisor) {
    return Quantity(q.si_ / divisor);
  }

  // ==, !=, <, <=, >, >= on the SI values (IEEE semantics: NaN is unordered).
  friend constexpr auto operator<=>(const Quantity&, const Quantity&) = default;

 private:
  explicit constexpr Quantity(double si) : si_(si) {}

  double si_ = 0.0;
};

// a·b: exponents add.
template <int La, int Ma, int Ta, int Ia, int Tha, int Lb, int Mb, int Tb, int Ib, int Thb>
constexpr Quantity<La + Lb, Ma + Mb, Ta + Tb, Ia + Ib, Tha + Thb> operator*(
    Quantity<La, Ma, Ta, Ia, Tha> a, Quantity<Lb, Mb, Tb, Ib, Thb> b) {
  return Quantity<La + Lb, Ma + Mb, Ta + Tb, Ia + Ib, Tha + Thb>::FromSi(a.si() * b.si());
}

// a/b: exponents subtract.
template <int La, int Ma, int Ta, int Ia, int Tha, int Lb, int Mb, int Tb, int Ib, int Thb>
constexpr Quantity<La - Lb, Ma - Mb, Ta - Tb, Ia - Ib, Tha - Thb> operator/(
    Quantity<La, Ma, Ta, Ia, Tha> a, Quantity<Lb, Mb, Tb, Ib, Thb> b) {
  return Quantity<La - Lb, Ma - Mb, Ta - Tb, Ia - Ib, Tha - Thb>::FromSi(a.si() / b.si());
}

// k/q: exponents change sign.
template <int L2, int M2, int T2, int I2, int Th2>
constexpr Quantity<-L2, -M2, -T2, -I2, -Th2> operator/(double k, Quantity<L2, M2, T2, I2, Th2> q) {
  return Quantity<-L2, -M2, -T2, -I2, -Th2>::FromSi(k / q.si());
}

// √q: exponents halve. Only for quantities with whole-number exponents (see the rules above).
template <int L2, int M2, int T2, int I2, int Th2>
requires internal::AllEven<L2, M2, T2, I2, Th2>
constexpr Quantity<L2 / 2, M2 / 2, T2 / 2, I2 / 2, Th2 / 2> Sqrt(Quantity<L2, M2, T2, I2, Th2> q) {
  return Quantity<L2 / 2, M2 / 2, T2 / 2, I2 / 2, Th2 / 2>::FromSi(internal::Sqrt(q.si()));
}

// |q|.
template <int L2, int M2, int T2, int I2, int Th2>
constexpr Quantity<L2, M2, T2, I2, Th2> Abs(Quantity<L2, M2, T2, I2, Th2> q) {
  return q < Quantity<L2, M2, T2, I2, Th2>{} ? -q : q;
}

// ---------------------------------------------------------------------------------------------
// Dimensions (doubled exponents: length, mass, time, current, temperature).
using Dimensionless = Quantity<0, 0, 0, 0, 0>;
using Angle = Dimensionless;  // rad = 1 (SI)
using Length = Quantity<2, 0, 0, 0, 0>;
using Mass = Quantity<0, 2, 0, 0, 0>;
using Time = Quantity<0, 0, 2, 0, 0>;
using Current = Quantity<0, 0, 0, 2, 0>;
using Temperature = Quantity<0, 0, 0, 0, 2>;  // thermodynamic temperature or a difference, K

using Frequency = Quantity<0, 0, -2, 0, 0>;            // Hz = 1/s
using AngularRate = Frequency;                         // rad/s = 1/s
using AngularAcceleration = Quantity<0, 0, -4, 0, 0>;  // rad/s²
using Velocity = Quantity<2, 0, -2, 0, 0>;             // m/s
using Acceleration = Quantity<2, 0, -4, 0, 0>;         // m/s²
using SpecificForce = Acceleration;                    // what an accelerometer senses, m/s²

using Force = Quantity<2, 2, -4, 0, 0>;              // N = kg·m/s²
using Torque = Quantity<4, 2, -4, 0, 0>;             // N·m
using RotationalStiffness = Torque;                  // N·m/rad = N·m
using MomentOfInertia = Quantity<4, 2, 0, 0, 0>;     // kg·m²
using AngularMomentum = Quantity<4, 2, -2, 0, 0>;    // kg·m²/s (rad/s × kg·m²)
using RotationalDamping = AngularMomentum;           // N·m·s/rad = kg·m²/s
using Voltage = Quantity<4, 2, -6, -2, 0>;           // V = W/A = kg·m²/(s³·A)
using TorquePerCurrent = Quantity<4, 2, -4, -2, 0>;  // torquer scale factor, N·m/A

// Noise coefficients. A white rate noise of two-sided PSD S₂ = N² (rad²/s²/Hz; one-sided
// S₁ = 2N², IEEE Std 952 uses the two-sided form) has angle random walk N rad/√s, so a rate
// noise density (rad/s)/√Hz is the same type as an angle random walk.
using AngleRandomWalk = Quantity<0, 0, -1, 0, 0>;         // rad/√s = (rad/s)/√Hz
using RateRandomWalk = Quantity<0, 0, -3, 0, 0>;          // rad/s/√s
using VelocityRandomWalk = Quantity<2, 0, -3, 0, 0>;      // m/s/√s = (m/s²)/√Hz
using AccelerationRandomWalk = Quantity<2, 0, -5, 0, 0>;  // m/s²/√s = m/s^2.5
using AccelerationRate = Quantity<2, 0, -6, 0, 0>;        // m/s³ (an accelerometer bias ramp)
using RateNoiseDensity = AngleRandomWalk;                 // (rad/s)/√Hz
using AccelerationNoiseDensity = VelocityRandomWalk;      // (m/s²)/√Hz

// Acceleration-sensitive drift coefficients of a gyro (handbook eq 46: U_s, U_i in °/h/g, the
// anisoelastic coefficient S in °/h/g²).
using RatePerAcceleration = Quantity<-2, 0, 2, 0, 0>;         // (rad/s)/(m/s²) = s/m
using RatePerAccelerationSquared = Quantity<-4, 0, 6, 0, 0>;  // (rad/s)/(m/s²)² = s³/m²

// ---------------------------------------------------------------------------------------------
// Units. Each is the SI value of one of that unit.

// Dimensionless: part per million (scale-factor errors).
inline constexpr Dimensionless ppm = Dimensionless::FromSi(1e-6);

// Length. Inch, foot: international yard and pound agreement (1959), exact.
// Nautical mile: international, 1852 m exactly (1929).
inline constexpr Length m = Length::FromSi(1.0);
inline constexpr Length cm = 1e-2 * m;
inline constexpr Length mm = 1e-3 * m;
inline constexpr Length km = 1e3 * m;
inline constexpr Length inch = 0.0254 * m;
inline constexpr Length ft = 0.3048 * m;
inline constexpr Length nmi = 1852.0 * m;

// Mass.
inline constexpr Mass kg = Mass::FromSi(1.0);
inline constexpr Mass gram = 1e-3 * kg;

// Time. The day is the 86 400 s solar (civil) day. The sidereal day is the mean sidereal day,
// 23 h 56 min 4.0905 s (Astronomical Almanac; IERS Conventions 2010), the period relative to
// the precessing equinox. Earth's rotation period relative to the stars (the stellar day) is
// 86164.0989 s, 8.4 ms longer; WGS84's ω_e = 7.292115e-5 rad/s is that rate to 7 digits.
// Earth-rate computations use ω_e from earth/, not this constant.
inline constexpr Time s = Time::FromSi(1.0);
inline constexpr Time ms = 1e-3 * s;
inline constexpr Time us = 1e-6 * s;
inline constexpr Time min = 60.0 * s;
inline constexpr Time hour = 3600.0 * s;
inline constexpr Time day = 86400.0 * s;
inline constexpr Time sidereal_day = 86164.0905 * s;

// Square roots of time and frequency, to build noise units: √h = 60 √s and √Hz = 1/√s exactly.
inline constexpr Quantity<0, 0, 1, 0, 0> sqrt_s = Quantity<0, 0, 1, 0, 0>::FromSi(1.0);
inline constexpr Quantity<0, 0, 1, 0, 0> sqrt_h = 60.0 * sqrt_s;
inline constexpr Quantity<0, 0, -1, 0, 0> sqrt_hz = 1.0 / sqrt_s;

// Frequency. cps (cycles per second) is the handbook's name for Hz (e.g. "400 cps").
inline constexpr Frequency Hz = 1.0 / s;
inline constexpr Frequency cps = Hz;

// Angle. deg = π/180 rad exactly; arcmin = deg/60; arcsec = deg/3600; rev = 2π rad.
inline constexpr Angle rad = Angle::FromSi(1.0);
inline constexpr Angle mrad = 1e-3 * rad;
inline constexpr Angle urad = 1e-6 * rad;
inline constexpr Angle deg = (std::numbers::pi / 180.0) * rad;
inline constexpr Angle arcmin = deg / 60.0;
inline constexpr Angle arcsec = deg / 3600.0;
inline constexpr Angle rev = (2.0 * std::numbers::pi) * rad;

// Angular rate. rpm: one revolution per minute, 2π/60 rad/s.
// meru: milli earth rate unit (MIT Instrumentation Lab), 1e-3 × WGS84 ω_e = 7.292115e-5 rad/s;
// the handbook ("Describing Drift", p. 29) rounds it to 0.015 °/h (exact: 0.0150411 °/h).
inline constexpr AngularRate rad_per_s = rad / s;
inline constexpr AngularRate mrad_per_s = mrad / s;
inline constexpr AngularRate deg_per_s = deg / s;
inline constexpr AngularRate deg_per_min = deg / min;
inline constexpr AngularRate deg_per_h = deg / hour;
inline constexpr AngularRate rpm = rev / min;
inline constexpr AngularRate meru = 1e-3 * (7.292115e-5 * rad_per_s);

// Angular acceleration.
inline constexpr AngularAcceleration rad_per_s2 = rad / (s * s);
inline constexpr AngularAcceleration deg_per_s2 = deg / (s * s);

// Gyro noise. 1 °/√h = (1/60) °/√s = 60 °/h/√Hz (the factor-of-60 convention: √h = 60 √s).
inline constexpr AngleRandomWalk deg_per_sqrt_h = deg / sqrt_h;
inline constexpr RateNoiseDensity deg_per_h_per_sqrt_hz = deg_per_h / sqrt_hz;
inline constexpr RateNoiseDensity rad_per_s_per_sqrt_hz = rad_per_s / sqrt_hz;
inline constexpr RateRandomWalk deg_per_h_per_sqrt_h = deg_per_h / sqrt_h;
// Rate ramp, °/h per hour (°/h²).
inline constexpr AngularAcceleration deg_per_h_per_h = deg_per_h / hour;

// Acceleration. Standard gravity g0 = 9.80665 m/s² exactly (3rd CGPM, 1901); mg and ug are
// milli- and micro-g0, not local g.
inline constexpr Acceleration m_per_s2 = m / (s * s);
inline constexpr Acceleration g0 = 9.80665 * m_per_s2;
inline constexpr Acceleration mg = 1e-3 * g0;
inline constexpr Acceleration ug = 1e-6 * g0;

// Velocity.
inline constexpr Velocity m_per_s = m / s;
inline constexpr Velocity ft_per_s = ft / s;

// Accelerometer noise.
inline constexpr VelocityRandomWalk m_per_s_per_sqrt_h = m_per_s / sqrt_h;
inline constexpr AccelerationNoiseDensity ug_per_sqrt_hz = ug / sqrt_hz;
// Acceleration random walk: m/s/h^1.5 = (m/s)/(h·√h) = (1/216000) m/s²/√s, and µg/√h
// (1 µg/√h = 9.80665e-6/60 m/s²/√s = 3600 · 9.80665e-6 m/s/h^1.5 = 0.0353039 m/s/h^1.5).
inline constexpr AccelerationRandomWalk m_per_s_per_h_per_sqrt_h = m_per_s / (hour * sqrt_h);
inline constexpr AccelerationRandomWalk ug_per_sqrt_h = ug / sqrt_h;
// Acceleration ramp (bias rate of change): µg per second, µg per hour.
inline constexpr AccelerationRate ug_per_s = ug / s;
inline constexpr AccelerationRate ug_per_h = ug / hour;

// Acceleration-sensitive gyro drift: rate per standard g, per standard g squared.
inline constexpr RatePerAcceleration deg_per_h_per_g = deg_per_h / g0;
inline constexpr RatePerAccelerationSquared deg_per_h_per_g2 = deg_per_h / (g0 * g0);

// Electrical.
inline constexpr Current A = Current::FromSi(1.0);
inline constexpr Current mA = 1e-3 * A;
inline constexpr Current uA = 1e-6 * A;
inline constexpr Voltage V = Voltage::FromSi(1.0);
inline constexpr Voltage mV = 1e-3 * V;
inline constexpr Voltage V_per_rad = V / rad;  // pickoff gradient
inline constexpr Voltage V_per_deg = V / deg;

// Temperature (kelvin; also temperature differences).
inline constexpr Temperature K = Temperature::FromSi(1.0);

// Force and torque. dyne = g·cm/s² = 1e-5 N exactly.
inline constexpr Force N = kg * m_per_s2;
inline constexpr Force dyne = gram * cm / (s * s);
inline constexpr Torque N_m = N * m;
inline constexpr Torque dyne_cm = dyne * cm;

// Gravitational torque units of the handbook's torque table (p. 66), using g0:
//   gram_cm: gram-force · cm           = 1e-3 kg · g0 · 1e-2 m  = 980.665 dyne·cm;
//   mg_mm:   milligram-force · mm      = 1e-6 kg · g0 · 1e-3 m  = 0.0980665 dyne·cm;
//   in_oz:   ounce-force · inch        = 0.028349523125 kg · g0 · 0.0254 m
//            (avoirdupois ounce = lb/16, lb = 0.45359237 kg exactly; ozf = 0.27801385095 N)
//            = 0.00706155181 N·m.
inline constexpr Torque gram_cm = gram * g0 * cm;
inline constexpr Torque mg_mm = (1e-6 * kg) * g0 * mm;
inline constexpr Torque in_oz = (0.028349523125 * kg) * g0 * inch;

// Rotor and float properties, loop gains.
inline constexpr MomentOfInertia kg_m2 = kg * m * m;
inline constexpr MomentOfInertia g_cm2 = gram * cm * cm;
inline constexpr AngularMomentum g_cm2_per_s = g_cm2 / s;              // rotor angular momentum H
inline constexpr RotationalDamping dyne_cm_s = dyne_cm * s;            // float damping B, per rad/s
inline constexpr RotationalStiffness dyne_cm_per_rad = dyne_cm / rad;  // spring K
inline constexpr TorquePerCurrent dyne_cm_per_mA = dyne_cm / mA;       // DC torquer K_t
// Microsyn torque generator, torque ∝ reference × control current (handbook pp. 9-10).
inline constexpr auto dyne_cm_per_mA2 = dyne_cm / (mA * mA);
// Torquer scale factor of a captured gyro, K in °/h/mA (handbook eq 47-55).
inline constexpr auto deg_per_h_per_mA = deg_per_h / mA;

// Accelerometer (handbook pp. 50-63, issue 5). Scale factor in mA per standard g; error
// coefficients of eq 101 per g, g² and g³ of input (µg/g is 1e-6, dimensionless); parts in
// 10,000 (1e-4); coil resistance in ohm (V/A); the Julian year (365.25 d) for magnet ageing;
// temperature coefficients per kelvin; the demagnetizing coefficient in ppm per mA of coil
// current.
inline constexpr auto mA_per_g = mA / g0;
inline constexpr Dimensionless ug_per_g = ug / g0;
inline constexpr auto ug_per_g2 = ug / (g0 * g0);
inline constexpr auto ug_per_g3 = ug / (g0 * g0 * g0);
inline constexpr Dimensionless parts_per_10k = Dimensionless::FromSi(1e-4);
inline constexpr auto ohm = V / A;
inline constexpr Time year = 365.25 * day;
inline constexpr auto ug_per_K = ug / K;
inline constexpr auto ppm_per_K = ppm / K;
inline constexpr auto ppm_per_year = ppm / year;
inline constexpr auto ppm_per_mA = ppm / mA;
inline constexpr auto g_cm = gram * cm;  // pendulosity m·l

// Plain-double angle conversions for messages and kernels that hold radians as double.
// DegreesFromRadians is rad·180/π evaluated in that order, RadiansFromDegrees is deg·π/180
// evaluated in that order, and the two factors are the correctly rounded 180/π and π/180, so
// every caller gets the same bits it got before these were shared. The orders differ in the
// last bit: 3·π/180 ≠ 3·(π/180) (what `3.0 * deg` gives), 30·180/π ≠ 30·(180/π), and `.in(deg)`
// divides by π/180. Choose the one the code had; new code may use any of them.
constexpr double DegreesFromRadians(double radians) { return radians * 180.0 / std::numbers::pi; }
constexpr double RadiansFromDegrees(double degrees) { return degrees * std::numbers::pi / 180.0; }
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
// A rate held as a plain double in rad/s, in °/h.
constexpr double DegreesPerHourFromSi(double rate_si) {
  return AngularRate::FromSi(rate_si).in(deg_per_h);
}

}  // namespace gyrolab::units
