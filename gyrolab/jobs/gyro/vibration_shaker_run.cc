#include "gyrolab/jobs/gyro/vibration_shaker_run.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/error_mechanisms.h"
#include "gyrolab/instruments/gyro/model_equation_gyro.h"
#include "gyrolab/jobs/gyro/vibration_scenario.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/vibration_profile.h"
#include "gyrolab/procedures/catalog/vibration.h"
#include "gyrolab/records/six_position.h"
#include "gyrolab/reduction/gyro/vibration_drift.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

}  // namespace

void ReadShakerTest(scenario::TomlTableReader t, ShakerTestSettings& s) {
  if (!t.present()) return;
  if (auto v = t.Boolean("enabled", s.enabled)) s.enabled = *v;
  if (auto v = t.NumberArray("sine_frequencies_hz", s.sine_frequencies_hz)) {
    for (double f : *v) {
      if (!(f > 0 && f <= 2000)) t.Fail("sine_frequencies_hz", "each must be > 0 and <= 2000 Hz");
    }
    s.sine_frequencies_hz = *v;
  }
  if (auto v = t.Boolean("random", s.random)) s.random = *v;
  for (auto [key, value] : {std::pair{"ia", &s.ia}, std::pair{"oa", &s.oa}}) {
    if (auto v = t.String(key)) {
      if (!records::ParseDirection(*v)) t.Fail(key, "must be N, E, S, W, Up or Down");
      *value = *v;
    }
  }
  scenario::ReadSi(t, "settle_s", u::s, s.settle_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "record_s", u::s, s.record_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "sample_rate_hz", u::Hz, s.sample_rate_hz, scenario::Rule::kPositive);
  const Eigen::Vector3d ia = *records::ParseDirection(s.ia), oa = *records::ParseDirection(s.oa);
  if (std::fabs(ia.dot(oa)) > 0.5) t.Fail("oa", "must be perpendicular to ia");
  t.Finish();
}

ShakerTestOutcome RunShakerTest(const VibrationScenario& s) {
  const ShakerTestSettings& st = s.shaker_test;
  instruments::FloatedGyroParameters gyro = s.gyro;
  const double h = gyro.AngularMomentum();
  gyro.anisoelastic = instruments::AnisoelasticCoefficient(s.bearings, h);

  procedures::VibrationTestOptions o;
  o.orientation.ia_n = *records::ParseDirection(st.ia);
  o.orientation.oa_n = *records::ParseDirection(st.oa);
  o.settle_s = st.settle_s;
  o.record_s = st.record_s;
  o.sample_rate_hz = st.sample_rate_hz;
  // Level truth: ⟨a_i a_s⟩ = Σ ½A² d_i d_s and eq 74 with the bearings.
  struct Programmed {
    double q = 0.0, eq74_torque = 0.0;
  };
  std::vector<Programmed> programmed;
  o.levels.push_back({"vibration off", {}});
  programmed.push_back({});
  const double didS = s.sine.direction[0] * s.sine.direction[2];
  if (s.sine.sine_amplitude > 0) {
    for (double f : st.sine_frequencies_hz) {
      lab::VibrationProfileParameters p = s.sine;
      p.sine_frequency_hz = f;
      o.levels.push_back(
          {fmt::format("sine {:.3g} g at {:g} Hz", s.sine.sine_amplitude / u::g0.si(), f), p});
      const double a = s.sine.sine_amplitude;
      programmed.push_back(
          {0.5 * a * a * didS, instruments::VibratoryAnisoelasticTorque(
                                   s.bearings, a, 2 * std::numbers::pi * f, s.angle)});
    }
  }
  if (st.random && !s.random.psd.empty()) {
    const lab::VibrationProfile v(s.random);
    o.levels.push_back({fmt::format("random {:.3g} g rms", v.RandomRms() / u::g0.si()), s.random});
    Programmed p;
    const double dr = s.random.direction[0] * s.random.direction[2];
    for (std::size_t k = 0; k < v.random_frequencies().size(); ++k) {
      const double a = v.random_amplitudes()[k];
      p.q += 0.5 * a * a * dr;
      p.eq74_torque += instruments::VibratoryAnisoelasticTorque(
          s.bearings, a, 2 * std::numbers::pi * v.random_frequencies()[k], s.angle);
    }
    programmed.push_back(p);
  }
  try {
    o.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(std::string("[shaker_test]: ") + e.what() +
                      "; adjust shaker_test.record_s or sample_rate_hz");
  }

  procedures::RunOptions run;
  run.seed = s.seed;
  run.simulator.step_ns = static_cast<TimeNs>(std::llround(1e9 / st.sample_rate_hz));
  run.readouts = {{"torquer_current", 0, "torquer_current"}};
  run.truth = {{"random_drift", 0, "true_random_drift_rad_per_s"}};
  earth::Site site = scenario::LabSite();
  ShakerTestOutcome out;
  out.record =
      procedures::RunVibrationTest(o, instruments::BuildModelEquationGyro(gyro, "gyro"), site, run);
  reduction::VibrationDriftOptions ro;
  ro.scale_factor = gyro.RateScaleFactor();
  const reduction::VibrationDriftResult r = reduction::ReduceVibrationDrift(out.record, ro);
  out.figures = r.ToFigures();
  out.notes = r.quality_flags;
  const double d = u::deg_per_h.si(), g2 = u::g0.si() * u::g0.si();
  for (std::size_t k = 1; k < o.levels.size(); ++k) {
    const int position = static_cast<int>(k) + 1;
    const double truth = gyro.anisoelastic * programmed[k].q;
    SetTruth(out.figures, fmt::format("drift_change_{}", position), truth / d);
    SetTruth(out.figures, fmt::format("vibration_level_{}", position), programmed[k].q / g2);
    out.details.push_back({{"position", position},
                           {"label", o.levels[k].label},
                           {"drift_change_deg_per_h", r.levels[k - 1].drift_change.value / d},
                           {"eq73_mean_square_deg_per_h", truth / d},
                           {"eq74_deg_per_h", programmed[k].eq74_torque / h / d}});
  }
  SetTruth(out.figures, "anisoelastic_coefficient_fit",
           gyro.anisoelastic / u::deg_per_h_per_g2.si());
  return out;
}

}  // namespace gyrolab::jobs
