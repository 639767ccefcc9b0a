#pragma once
// The port contract every fixture of the lab follows, so that any instrument mounts on any
// fixture (lab::Mount) and a procedure commands any fixture through named root inputs.
//
// A fixture is a sim::System with at least these outputs, all in case axes of the unit under
// test (IA, OA, SA for a gyro; IA, PA, HA for an accelerometer):
//   w_ib_c (3)  inertial angular rate of the case, rad/s: earth rate plus fixture motion
//   f_ib_c (3)  specific force on the case, m/s²: −gravity plus fixture acceleration
//   R_nc   (9)  case-to-NED rotation, column-major
// Its inputs are commands (table rate, dial angle, oscillation amplitude...), set by a
// procedure as root inputs (procedures::Command), or fed back from the instrument for a
// slaved table (lab::FixtureFeedback). Other outputs (encoder angle, measured table rate) are
// exported by Mount as "<fixture name>_<port>" readouts; each fixture's own errors (rate
// error, wobble, dial error) are parameters, kept out of the readouts it reports as measured.
#include <string_view>

namespace gyrolab::lab {

inline constexpr std::string_view kCaseRatePort = "w_ib_c";
inline constexpr std::string_view kCaseSpecificForcePort = "f_ib_c";
inline constexpr std::string_view kCaseAttitudePort = "R_nc";

}  // namespace gyrolab::lab
