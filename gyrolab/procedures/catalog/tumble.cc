#include "gyrolab/procedures/catalog/tumble.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"

namespace gyrolab::procedures {
namespace {}

void TumbleTestOptions::Validate() const {
  Require(revolutions >= 1, "tumble test revolutions", "must be >= 1 per direction");
  Require(settle_s > 0 && std::isfinite(settle_s), "tumble test settle time", "must be > 0 s");
  Require(sample_rate_hz > 0 && std::isfinite(sample_rate_hz), "tumble test sample rate",
          "must be > 0 Hz");
  if (motion == TumbleMotion::kContinuous) {
    Require(table_rate > 0 && std::isfinite(table_rate), "tumble test table rate",
            "must be > 0 (the direction is set by the procedure)");
    const double samples = kTwoPi / table_rate * sample_rate_hz;
    Require(std::fabs(samples - std::round(samples)) < 1e-6 && samples >= 10,
            "tumble test table rate",
            fmt::format("one revolution takes {:g} samples; choose the rate so that a revolution "
                        "is a whole number (>= 10) of samples",
                        samples));
  } else {
    Require(steps_per_revolution >= 5, "tumble test steps_per_revolution",
            "must be >= 5 (the second harmonic needs 5 equal steps)");
    Require(step_record_s > 0 && std::isfinite(step_record_s), "tumble test step record time",
            "must be > 0 s");
  }
}

Procedure TumbleTest(const TumbleTestOptions& options) {
  options.Validate();
  Procedure p{"tumble", {}};
  const double period = 1.0 / options.sample_rate_hz;
  int position = 0;
  for (int direction : {+1, -1}) {
    if (direction < 0 && !options.both_directions) break;
    const char* sense = direction > 0 ? "CCW" : "CW";
    if (options.motion == TumbleMotion::kContinuous) {
      p.steps.push_back({fmt::format("turn {}", sense), 0, Command{"table_index", {0.0}}});
      p.steps.push_back({fmt::format("turn {}", sense), 0,
                         Command{"table_rate", {direction * options.table_rate}}});
      p.steps.push_back({fmt::format("settle {}", sense), 0, Dwell{options.settle_s}});
      const double revolution_s =
          std::round(kTwoPi / options.table_rate * options.sample_rate_hz) / options.sample_rate_hz;
      for (int r = 1; r <= options.revolutions; ++r) {
        ++position;
        p.steps.push_back({fmt::format("revolution {} {}", position, sense), position,
                           Record{revolution_s, period}});
      }
    } else {
      p.steps.push_back({"table still", 0, Command{"table_rate", {0.0}}});
      const int n = options.steps_per_revolution;
      for (int r = 1; r <= options.revolutions; ++r) {
        for (int k = 0; k < n; ++k) {
          ++position;
          const double angle = direction * kTwoPi * k / n;
          const std::string label =
              fmt::format("step {} at {:g}° {}", position, angle * 360.0 / kTwoPi, sense);
          p.steps.push_back({label, position, Command{"table_index", {angle}}});
          p.steps.push_back({label + " settle", position, Dwell{options.settle_s}});
          p.steps.push_back({label, position, Record{options.step_record_s, period}});
        }
      }
    }
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
