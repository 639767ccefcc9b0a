#pragma once
// Dividing-head tests of an accelerometer (Kearfott 1967, pp. 56-59) as procedure steps on a
// rig whose fixture is a lab::DividingHead named "head" (its command input "dial_angle" is
// exported by lab::Mount, its angle output as "head_angle"). The head's TableGeometry decides
// the rotation: axis along HA (or PA) for the tilt test, along IA for the hinge test
// (docs/accelerometer/accelerometer-tilt-test.md). Per position: command the dial, settle (not
// recorded), record. Positions are numbered 1, 2, ... in order.
#include <vector>

#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct DialTestOptions {
  double settle_s = 1.0;         // the capture loop settles in ≪ 1 s
  double record_s = 60.0;        // per position
  double sample_rate_hz = 10.0;  // integrating readout
  void Validate() const;         // throws ParameterError
};

// The dial angles 0°, 90°, 180°, 270° (four-point tilt; about IA: the hinge test with PA
// check), `repeats` times in a row (a series numbered 1 .. 4·repeats).
Procedure FourPointTiltTest(const DialTestOptions& options = {}, int repeats = 1);

// The hinge-axis rotation about IA: dial 0° (HA up) and 180° (HA down).
Procedure HingeAxisTest(const DialTestOptions& options = {});

// Any list of dial angles (rad), one position each, under procedure name `name`.
Procedure DialSequence(const std::string& name, const std::vector<double>& angles_rad,
                       const DialTestOptions& options);

// Continuous zero-stability run (p. 58): the dial held at 0° and recorded in `stretches`
// segments; between two stretches a step disturbance (the dial turned by `step_rad` for
// `step_s` and back, then settled) that is not recorded.
struct ContinuousZeroOptions {
  DialTestOptions dial;
  int stretches = 5;
  double step_rad = 0.17453292519943295;  // 10°
  double step_s = 2.0;
  void Validate() const;
};
Procedure ContinuousZeroRun(const ContinuousZeroOptions& options = {});

}  // namespace gyrolab::procedures
