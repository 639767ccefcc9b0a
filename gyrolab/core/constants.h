#pragma once
// Mathematical constants shared by every module, so that no file defines its own π.
// Unit conversions are not here: they live in core/units.h.
#include <limits>
#include <numbers>

namespace gyrolab {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A figure or intermediate with no value (a reduction that could not form it).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace gyrolab
