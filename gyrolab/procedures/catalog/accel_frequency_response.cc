// Sine dwells of an accelerometer on the shaker (accel_frequency_response.h).
#include "gyrolab/procedures/catalog/accel_frequency_response.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/procedures/catalog/vibration.h"

namespace gyrolab::procedures {

void AccelShakerSineOptions::Validate() const {
  Require(dwells.size() >= 2, "accelerometer shaker dwells", "needs at least two sine dwells");
  for (std::size_t k = 0; k < dwells.size(); ++k) {
    const AccelSineDwell& d = dwells[k];
    Require(std::isfinite(d.frequency_hz) && d.frequency_hz > 0 && std::isfinite(d.amplitude) &&
                d.amplitude > 0,
            fmt::format("accelerometer shaker dwell {}", k + 1),
            "frequency and amplitude must be finite and > 0");
  }
}

std::vector<AccelSineDwell> FrequencyResponseDwells(const std::vector<double>& frequencies_hz,
                                                    double amplitude) {
  std::vector<AccelSineDwell> d;
  for (double f : frequencies_hz) d.push_back({f, amplitude});
  return d;
}

std::vector<AccelSineDwell> CaptureLimitDwells(const std::vector<double>& frequencies_hz,
                                               const std::vector<double>& amplitudes) {
  std::vector<AccelSineDwell> d;
  for (double f : frequencies_hz) {
    for (double a : amplitudes) d.push_back({f, a});
  }
  return d;
}

records::TestRecord RunAccelShakerSineTest(const AccelShakerSineOptions& o,
                                           const std::shared_ptr<const sim::System>& instrument,
                                           const earth::Site& site, RunOptions run,
                                           const std::string& procedure_name) {
  o.Validate();
  // Each dwell is one vibration level with the sine along IA (case axis 1).
  VibrationTestOptions v;
  v.orientation = o.orientation;
  v.settle_s = o.settle_s;
  v.record_s = o.record_s;
  v.sample_rate_hz = o.sample_rate_hz;
  for (const AccelSineDwell& d : o.dwells) {
    VibrationLevel level;
    level.label =
        fmt::format("sine {:.4g} g at {:.4g} Hz", d.amplitude / units::g0.si(), d.frequency_hz);
    level.profile.direction = Eigen::Vector3d::UnitX();
    level.profile.sine_amplitude = d.amplitude;
    level.profile.sine_frequency_hz = d.frequency_hz;
    v.levels.push_back(level);
  }
  run.readouts = {{"torquer_current", 0, "torquer_current"},
                  {"pendulum_angle", 0, "pendulum_angle_rad"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  records::TestRecord r = RunVibrationTest(v, instrument, site, run);
  r.procedure = procedure_name;
  return r;
}

}  // namespace gyrolab::procedures
