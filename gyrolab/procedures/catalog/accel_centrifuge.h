#pragma once
// The accelerometer centrifuge test (handbook p. 61) on lab::Centrifuge: the arm is run
// through a ladder of rates, each settled and recorded as one segment numbered 1, 2, ...:
//   per rate k: rate_command = ω_k; settle; record
// The centrifuge's rate and radius readouts (centrifuge_rate, centrifuge_radius when the
// fixture is named "centrifuge") are recorded with the force-coil current.
#include <vector>

#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct AccelCentrifugeOptions {
  std::vector<double> rates_rad_per_s;  // > 0 (at least one)
  double settle_s = 2.0;
  double record_s = 10.0;
  double sample_rate_hz = 10.0;
  void Validate() const;
};

Procedure AccelCentrifugeTest(const AccelCentrifugeOptions& options);

}  // namespace gyrolab::procedures
