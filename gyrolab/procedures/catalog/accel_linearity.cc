#include "gyrolab/procedures/catalog/accel_linearity.h"

#include <cmath>
#include <string>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::procedures {
namespace {

std::string Number(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

void ValidateAccelTiming(const std::string& where, double settle_s, double record_s,
                         double rate_hz) {
  Require(std::isfinite(settle_s) && settle_s > 0, where + " settle_s", "must be > 0");
  Require(std::isfinite(record_s) && record_s > 0, where + " record_s", "must be > 0");
  Require(std::isfinite(rate_hz) && rate_hz > 0, where + " sample_rate_hz", "must be > 0");
  const double samples = record_s * rate_hz;
  Require(std::fabs(samples - std::round(samples)) < 1e-9 * samples, where + " record_s",
          "must be a whole number of samples at sample_rate_hz");
}

std::vector<double> AccelLinearityOptions::Angles() const {
  if (!angles_rad.empty()) return angles_rad;
  std::vector<double> a;
  for (int k = 0; k < 24; ++k) a.push_back(k * kPi / 12);
  return a;
}

void AccelLinearityOptions::Validate() const {
  ValidateAccelTiming("accel-linearity", settle_s, record_s, sample_rate_hz);
  const std::vector<double> a = Angles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    Require(std::isfinite(a[i]), "accel-linearity angles", "must be finite");
    for (std::size_t j = 0; j < i; ++j) {
      const double d = std::fabs(std::remainder(a[i] - a[j], 2 * kPi));
      Require(d > 1e-6, "accel-linearity angles",
              "angle " + Number(units::DegreesFromRadians(a[i])) +
                  " deg is given twice (modulo 360 deg)");
    }
  }
}

Procedure AccelLinearityTest(const AccelLinearityOptions& options) {
  options.Validate();
  Procedure p;
  p.name = "accel-linearity";
  int position = 0;
  for (double a : options.Angles()) {
    ++position;
    const std::string label = "position " + std::to_string(position) + ": dial " +
                              Number(units::DegreesFromRadians(a)) + " deg";
    p.steps.push_back({label, position, Command{"dial_angle", {a}}});
    p.steps.push_back({label, position, Dwell{options.settle_s}});
    p.steps.push_back({label, position, Record{options.record_s, 1.0 / options.sample_rate_hz}});
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
