#include "gyrolab/procedures/catalog/rate_switch.h"

#include <cmath>
#include <numbers>

#include "gyrolab/core/contracts.h"

namespace gyrolab::procedures {

void RateSwitchTestOptions::Validate() const {
  for (double v : {prescribed_rate, hold_s, oscillation_rate_amplitude, oscillation_frequency_hz,
                   oscillation_s, ramp, ramp_s, settle_s, sample_rate_hz}) {
    Require(std::isfinite(v) && v > 0, "rate-switch test options",
            "every rate, time and frequency must be finite and > 0");
  }
}

Procedure RateSwitchTest(const RateSwitchTestOptions& o) {
  o.Validate();
  const double dt = 1.0 / o.sample_rate_hz;
  auto whole = [&](double s) { return std::ceil(s * o.sample_rate_hz - 1e-9) * dt; };
  Procedure p{"rate-switch", {}};
  auto cmd = [&](const char* label, int pos, const char* input, double v) {
    p.steps.push_back({label, pos, Command{input, {v}}});
  };
  cmd("at rest", 1, "rate", 0.0);
  p.steps.push_back({"settle", 1, Dwell{o.settle_s}});
  cmd("prescribed rate", 1, "rate", o.prescribed_rate);
  p.steps.push_back({"time to close", 1, Record{whole(o.hold_s), dt}});
  cmd("back to rest", 2, "rate", 0.0);
  p.steps.push_back({"time to open", 2, Record{whole(o.hold_s), dt}});
  cmd("oscillation amplitude", 3, "amplitude",
      o.oscillation_rate_amplitude / (2 * std::numbers::pi * o.oscillation_frequency_hz));
  cmd("oscillation frequency", 3, "frequency", o.oscillation_frequency_hz);
  p.steps.push_back({"low-frequency oscillation", 3, Record{whole(o.oscillation_s), dt}});
  cmd("oscillation off", 4, "amplitude", 0.0);
  p.steps.push_back({"settle", 4, Dwell{o.settle_s}});
  cmd("ramp", 4, "rate_ramp", o.ramp);
  p.steps.push_back({"rate to close", 4, Record{whole(o.ramp_s), dt}});
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
