// Accelerometer vibration tests on the shaker (accel_vibration.h).
#include "gyrolab/procedures/catalog/accel_vibration.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::procedures {
namespace {

VibrationLevel Sine(const std::string& what, const Eigen::Vector3d& direction, double amplitude,
                    double frequency_hz) {
  VibrationLevel level;
  level.label =
      fmt::format("{}, {:g} g peak at {:g} Hz", what, amplitude / units::g0.si(), frequency_hz);
  level.profile.direction = direction;
  level.profile.sine_amplitude = amplitude;
  level.profile.sine_frequency_hz = frequency_hz;
  return level;
}

}  // namespace

void AccelVibrationOptions::Validate() const {
  Require(!frequencies_hz.empty(), "accel vibration frequencies_hz", "needs at least one");
  Require(!amplitudes_mps2.empty(), "accel vibration amplitudes", "needs at least one");
  Require(!angles_rad.empty() || cross_axis, "accel vibration angles",
          "needs at least one mounting angle or the cross-axis dwells");
  for (double f : frequencies_hz) {
    Require(std::isfinite(f) && f > 0, fmt::format("accel vibration frequency {:g} Hz", f),
            "must be finite and > 0");
  }
  for (double a : amplitudes_mps2) {
    Require(std::isfinite(a) && a > 0, fmt::format("accel vibration amplitude {:g} m/s²", a),
            "must be finite and > 0");
  }
  for (double t : angles_rad) {
    Require(std::isfinite(t), "accel vibration angle", "must be finite");
  }
}

std::vector<VibrationLevel> AccelVibrationLevels(const AccelVibrationOptions& o) {
  o.Validate();
  std::vector<VibrationLevel> levels;
  levels.push_back({"reference, vibration off", {}});
  for (double theta : o.angles_rad) {
    const Eigen::Vector3d d(std::cos(theta), std::sin(theta), 0.0);
    const std::string what = fmt::format("Θ = {:g}°", units::DegreesFromRadians(theta));
    for (double a : o.amplitudes_mps2) {
      for (double f : o.frequencies_hz) levels.push_back(Sine(what, d, a, f));
    }
  }
  if (o.cross_axis) {
    for (double f : o.frequencies_hz) {
      levels.push_back(Sine("along PA", Eigen::Vector3d::UnitY(), o.amplitudes_mps2.front(), f));
    }
    for (double f : o.frequencies_hz) {
      levels.push_back(Sine("along HA", Eigen::Vector3d::UnitZ(), o.amplitudes_mps2.front(), f));
    }
  }
  return levels;
}

records::TestRecord RunAccelVibrationTest(const AccelVibrationOptions& o,
                                          const std::shared_ptr<const sim::System>& instrument,
                                          const earth::Site& site, RunOptions run) {
  VibrationTestOptions v;
  v.orientation.ia_n = -Eigen::Vector3d::UnitZ();  // IA up: +1 g
  v.orientation.oa_n = Eigen::Vector3d::UnitX();   // PA north (HA = IA × PA east)
  v.levels = AccelVibrationLevels(o);
  v.settle_s = o.settle_s;
  v.record_s = o.record_s;
  v.sample_rate_hz = o.sample_rate_hz;
  // RunVibrationTest adds case axes 1 and 3 (IA, HA for an accelerometer); PA here.
  run.readouts.push_back({"shaker_table_acceleration", 1, "table_acceleration_pa_mps2"});
  records::TestRecord r = RunVibrationTest(v, instrument, site, std::move(run));
  for (records::Channel& c : r.readouts) {
    if (c.quantity == "table_acceleration_sa_mps2") c.quantity = "table_acceleration_ha_mps2";
  }
  r.procedure = "accel-vibration";
  return r;
}

}  // namespace gyrolab::procedures
