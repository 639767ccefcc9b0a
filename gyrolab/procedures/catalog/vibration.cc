#include "gyrolab/procedures/catalog/vibration.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/lab/shaker.h"

namespace gyrolab::procedures {
namespace {

bool Whole(double x) { return std::fabs(x - std::round(x)) < 1e-6 * std::max(1.0, x); }

// Highest frequency present in a profile, Hz (0 when off).
double HighestFrequency(const lab::VibrationProfileParameters& p) {
  double f = 0;
  if (p.sine_amplitude > 0) f = std::max(f, p.sine_frequency_hz);
  if (!p.psd.empty()) f = std::max(f, p.psd.back().frequency_hz);
  if (!p.angular_amplitude.isZero(0)) f = std::max(f, p.angular_frequency_hz);
  return f;
}

}  // namespace

void VibrationTestOptions::Validate() const {
  Require(levels.size() >= 2, "vibration test levels",
          "needs the reference (vibration off) and at least one vibration level");
  for (double v : {settle_s, record_s, sample_rate_hz}) {
    Require(std::isfinite(v) && v > 0, "vibration test times", "must be finite and > 0");
  }
  Require(Whole(record_s * sample_rate_hz), "vibration test record_s",
          "must be a whole number of sample periods");
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const auto& p = levels[k].profile;
    const std::string where = fmt::format("vibration level {} '{}'", k + 1, levels[k].label);
    p.Validate();
    if (p.sine_amplitude > 0) {
      Require(Whole(record_s * p.sine_frequency_hz), where,
              "record_s must hold a whole number of sine periods");
    }
    if (!p.psd.empty()) {
      Require(Whole(record_s * p.random_resolution_hz / 2), where,
              "record_s must hold a whole number of the random part's period 2/Δf");
    }
    Require(sample_rate_hz > 4 * HighestFrequency(p), where,
            "sample_rate_hz must exceed 4 × the highest vibration frequency (2f of the "
            "rectified products below Nyquist)");
  }
}

Procedure VibrationLevelProcedure(const VibrationTestOptions& o, std::size_t index) {
  Require(index < o.levels.size(), "vibration level", "index beyond the levels");
  const int position = static_cast<int>(index) + 1;
  const std::string label = fmt::format("level {}: {}", position, o.levels[index].label);
  const double dt = 1.0 / o.sample_rate_hz;
  Procedure p{"vibration", {}};
  p.steps.push_back({label, position, MoveTo{o.orientation}});
  p.steps.push_back({label + " settle", position, Dwell{o.settle_s}});
  p.steps.push_back({label, position, Record{std::round(o.record_s * o.sample_rate_hz) * dt, dt}});
  p.Validate();
  return p;
}

records::TestRecord RunVibrationTest(const VibrationTestOptions& o,
                                     const std::shared_ptr<const sim::System>& instrument,
                                     const earth::Site& site, RunOptions run) {
  o.Validate();
  // The control accelerometer (case axes IA, OA, SA) along IA and SA.
  run.readouts.push_back({"shaker_table_acceleration", 0, "table_acceleration_ia_mps2"});
  run.readouts.push_back({"shaker_table_acceleration", 2, "table_acceleration_sa_mps2"});
  const std::uint64_t seed = run.seed;
  records::TestRecord joined;
  double offset = 0;
  for (std::size_t k = 0; k < o.levels.size(); ++k) {
    const lab::TestRig rig = lab::Mount(
        instrument, std::make_shared<lab::Shaker>("shaker", site, o.levels[k].profile), site);
    run.seed = seed + k;
    records::TestRecord r = Run(VibrationLevelProcedure(o, k), rig, run);
    if (k == 0) {
      joined.procedure = r.procedure;
      joined.site = r.site;
      for (const auto& c : r.readouts) joined.readouts.push_back({c.quantity, {}});
      for (const auto& c : r.truth) joined.truth.push_back({c.quantity, {}});
    }
    const std::size_t base = joined.time_s.size();
    for (double t : r.time_s) joined.time_s.push_back(t + offset);
    for (std::size_t c = 0; c < r.readouts.size(); ++c) {
      auto& v = joined.readouts[c].values;
      v.insert(v.end(), r.readouts[c].values.begin(), r.readouts[c].values.end());
    }
    for (std::size_t c = 0; c < r.truth.size(); ++c) {
      auto& v = joined.truth[c].values;
      v.insert(v.end(), r.truth[c].values.begin(), r.truth[c].values.end());
    }
    for (records::Segment s : r.segments) {
      s.begin += base;
      s.end += base;
      joined.segments.push_back(std::move(s));
    }
    offset += o.settle_s + o.record_s;  // each level's clock starts at its own t = 0
  }
  joined.Validate();
  return joined;
}

}  // namespace gyrolab::procedures
