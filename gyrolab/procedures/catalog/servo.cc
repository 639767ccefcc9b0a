#include "gyrolab/procedures/catalog/servo.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/records/servo_positions.h"

namespace gyrolab::procedures {
namespace {
constexpr double kEarthRate = 7.292115e-5;  // rad/s, WGS84 (earth/earth_constants.h)
}  // namespace

void ServoTestOptions::Validate() const {
  Require(series >= 1 && series <= 9, "servo test series", "must be 1-9");
  Require(settle_s > 0 && std::isfinite(settle_s), "servo test settle_s", "must be > 0 s");
  Require(record_s > 0 && std::isfinite(record_s), "servo test record_s", "must be > 0 s");
  Require(sample_rate_hz > 0 && std::isfinite(sample_rate_hz), "servo test sample_rate_hz",
          "must be > 0 Hz");
  Require(cooling_s > 0 && std::isfinite(cooling_s), "servo test cooling_s", "must be > 0 s");
  Require(turn_on_bias_rad_per_s.empty() ||
              turn_on_bias_rad_per_s.size() == static_cast<std::size_t>(series),
          "servo test turn_on_bias", "needs one value per series, or none");
}

double ServoTestRecordTime(double precise_angle_rad, int timings, double latitude_rad,
                           double drift_margin_rad_per_s) {
  const double slowest =
      kEarthRate * std::min(std::fabs(std::sin(latitude_rad)), std::cos(latitude_rad)) -
      std::fabs(drift_margin_rad_per_s);
  Require(precise_angle_rad > 0 && timings >= 1, "servo test precise angle and timings",
          "must be > 0 rad and >= 1");
  Require(slowest > 0, "servo test site latitude",
          "leaves an earth-rate component along IA no larger than the drift in some position: "
          "test away from the equator and the poles");
  return 1.1 * (timings + 1) * precise_angle_rad / slowest;
}

Procedure SixPositionServoTest(const ServoTestOptions& options) {
  options.Validate();
  Procedure p{"six-position-servo", {}};
  const double period = 1.0 / options.sample_rate_hz;
  // Round the record to whole samples (Procedure::Validate requires it).
  const double record_s = std::ceil(options.record_s / period - 1e-9) * period;
  p.steps.push_back({"torquer off", 0, Command{"torquer_current_command", {0.0}}});
  for (int s = 1; s <= options.series; ++s) {
    const std::string series = "series " + std::to_string(s);
    if (s > 1) p.steps.push_back({series + ": cooling, gyro off", 0, Dwell{options.cooling_s}});
    const double bias = options.turn_on_bias_rad_per_s.empty()
                            ? 0.0
                            : options.turn_on_bias_rad_per_s[static_cast<std::size_t>(s - 1)];
    if (s == 1 || !options.turn_on_bias_rad_per_s.empty()) {
      p.steps.push_back({series + ": turn on", 0, Command{"turn_on_bias", {bias}}});
    }
    for (int position = 1; position <= records::kServoPositionCount; ++position) {
      const int code = records::ServoSegmentCode(s, position);
      const std::string label = series + " " + records::ServoPositionLabel(position);
      p.steps.push_back({label, code, MoveTo{records::ServoPositionOrientation(position)}});
      p.steps.push_back({label + " settle", code, Dwell{options.settle_s}});
      p.steps.push_back({label, code, Record{record_s, period}});
    }
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
