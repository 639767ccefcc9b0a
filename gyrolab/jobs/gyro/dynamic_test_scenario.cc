#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

}  // namespace

RateGyroDynamics ReadRateGyroDynamics(scenario::TomlTableReader& t,
                                      instruments::RateGyroParameters& g) {
  if (auto v = t.String("name", g.name)) g.name = *v;
  RateGyroDynamics d{g.AngularMomentum(), g.NaturalFrequency() / (2 * std::numbers::pi),
                     g.DampingRatio()};
  scenario::ReadSi(t, "angular_momentum_g_cm2_per_s", u::g_cm2_per_s, d.h,
                   scenario::Rule::kPositive);
  if (auto v = t.Number("natural_frequency_hz", d.fn_hz)) {
    if (!(*v > 0 && *v < 2000)) t.Fail("natural_frequency_hz", "must be in (0, 2000) Hz");
    d.fn_hz = *v;
  }
  if (auto v = t.Number("damping_ratio", d.zeta)) {
    if (!(*v > 0 && *v < 5)) t.Fail("damping_ratio", "must be in (0, 5) (fraction of critical)");
    d.zeta = *v;
  }
  return d;
}

void SetRateGyroDynamics(const RateGyroDynamics& d, double friction_threshold,
                         instruments::RateGyroParameters& g) {
  g.motor.wheel_inertia_kg_m2 = d.h / g.motor.SpinRate();
  const double wn = 2 * std::numbers::pi * d.fn_hz;
  g.gimbal_inertia = g.spring / (wn * wn);
  g.damping = 2 * d.zeta * std::sqrt(g.gimbal_inertia * g.spring);
  g.friction_torque = d.h * friction_threshold;
}

// [rate_gyro]: H, natural frequency, damping ratio, stops and input limit set J, B, K.
void ReadRateGyro(scenario::TomlTableReader t, instruments::RateGyroParameters& g) {
  if (!t.present()) return;
  double limit = g.InputLimit();
  const RateGyroDynamics dynamics = ReadRateGyroDynamics(t, g);
  scenario::ReadSi(t, "stop_angle_deg", u::deg, g.stop_angle, scenario::Rule::kPositive);
  scenario::ReadSi(t, "input_limit_deg_per_s", u::deg_per_s, limit, scenario::Rule::kPositive);
  double threshold = g.FrictionThreshold();
  scenario::ReadSi(t, "friction_threshold_deg_per_s", u::deg_per_s, threshold,
                   scenario::Rule::kNonNegative);
  scenario::ReadSi(t, "mass_unbalance_ia_deg_per_s_per_g", u::deg_per_s / u::g0,
                   g.mass_unbalance_ia);
  scenario::ReadSi(t, "mass_unbalance_sa_deg_per_s_per_g", u::deg_per_s / u::g0,
                   g.mass_unbalance_sa);
  scenario::ReadSi(t, "pickoff_gradient_V_per_deg", u::V_per_deg, g.pickoff_gradient,
                   scenario::Rule::kPositive);
  scenario::ReadSi(t, "pickoff_null_offset_V", u::V, g.pickoff_null_offset);
  if (auto v = t.Number("pickoff_nonlinearity_percent")) {
    if (!(std::fabs(*v) < 10)) t.Fail("pickoff_nonlinearity_percent", "must be within ±10 %");
    g.pickoff_nonlinearity = *v / 100.0;
  }
  scenario::ReadSi(t, "pickoff_nonlinearity_angle_deg", u::deg, g.pickoff_nonlinearity_angle,
                   scenario::Rule::kPositive);
  if (auto v = t.Number("pickoff_noise_V_per_sqrt_hz", g.pickoff_noise_density)) {
    if (!(*v >= 0)) t.Fail("pickoff_noise_V_per_sqrt_hz", "must be >= 0");
    g.pickoff_noise_density = *v;
  }
  scenario::ReadSi(t, "noise_period_ms", u::ms, g.noise_period_s, scenario::Rule::kPositive);
  t.Finish();
  // K = H ω_limit / θ_stop (stops reached at the input limit), J = K/ω_n², B = 2ζ√(JK).
  g.spring = dynamics.h * limit / g.stop_angle;
  SetRateGyroDynamics(dynamics, threshold, g);
  try {
    g.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[rate_gyro]: " + e.what());
  }
}

namespace {

void ReadTable(scenario::TomlTableReader t, lab::OscillatingTableParameters& p) {
  if (!t.present()) return;
  if (auto v = t.Number("amplitude_error_percent")) {
    if (!(std::fabs(*v) < 50)) t.Fail("amplitude_error_percent", "must be within ±50 %");
    p.amplitude_error = *v / 100.0;
  }
  scenario::ReadSi(t, "axis_wobble_oa_arcsec", u::arcsec, p.axis_wobble[1]);
  scenario::ReadSi(t, "axis_wobble_sa_arcsec", u::arcsec, p.axis_wobble[2]);
  scenario::ReadSi(t, "encoder_resolution_arcsec", u::arcsec, p.encoder_resolution,
                   scenario::Rule::kNonNegative);
  t.Finish();
  try {
    p.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[table]: " + e.what());
  }
}

void ReadFrequencyProcedure(scenario::TomlTableReader t,
                            procedures::FrequencyResponseTestOptions& o) {
  if (!t.present()) return;
  auto lo = t.Number("frequency_min_hz");
  auto hi = t.Number("frequency_max_hz");
  auto count = t.Integer("frequency_count");
  if (lo || hi || count) {
    if (!lo || !hi || !count) {
      t.Fail("frequency_count",
             "give frequency_min_hz, frequency_max_hz and frequency_count together");
    }
    if (!(*lo > 0 && *hi > *lo)) t.Fail("frequency_max_hz", "needs 0 < frequency_min_hz < max");
    if (*count < 3 || *count > 200) t.Fail("frequency_count", "must be from 3 to 200");
    o.frequencies_hz.clear();
    for (std::int64_t k = 0; k < *count; ++k) {  // log-spaced
      o.frequencies_hz.push_back(
          *lo * std::pow(*hi / *lo, static_cast<double>(k) / static_cast<double>(*count - 1)));
    }
  }
  scenario::ReadSi(t, "rate_amplitude_deg_per_s", u::deg_per_s, o.rate_amplitude,
                   scenario::Rule::kPositive);
  scenario::ReadSi(t, "settle_s", u::s, o.settle_s, scenario::Rule::kPositive);
  if (auto v = t.Number("record_cycles", o.record_cycles)) o.record_cycles = *v;
  scenario::ReadSi(t, "min_record_s", u::s, o.min_record_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "sample_rate_hz", u::Hz, o.sample_rate_hz, scenario::Rule::kPositive);
  t.Finish();
  try {
    o.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[procedure]: " + e.what());
  }
}

void ReadStepProcedure(scenario::TomlTableReader t, procedures::StepResponseTestOptions& o) {
  if (!t.present()) return;
  scenario::ReadSi(t, "rate_step_deg_per_s", u::deg_per_s, o.rate_step);
  scenario::ReadSi(t, "settle_s", u::s, o.settle_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "baseline_s", u::s, o.baseline_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "record_s", u::s, o.record_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "sample_rate_hz", u::Hz, o.sample_rate_hz, scenario::Rule::kPositive);
  t.Finish();
  try {
    o.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[procedure]: " + e.what());
  }
}

}  // namespace

DynamicTestScenario DefaultDynamicTestScenario(const std::string& procedure) {
  DynamicTestScenario s;
  s.procedure = procedure;
  s.name = procedure + " test of a spring-restrained rate gyro";
  s.gyro = instruments::TypicalRateGyro();
  s.table.site = scenario::LabSite();
  s.simulator.step_ns = 50'000;  // 50 µs RK4
  return s;
}

DynamicTestScenario ParseDynamicTestScenario(std::string_view text, const std::string& source,
                                             const std::string& procedure) {
  return ParseDynamicTestScenario(scenario::ParseScenarioDocument(text, source), procedure);
}

DynamicTestScenario ParseDynamicTestScenario(const scenario::ScenarioDocument& doc,
                                             const std::string& procedure) {
  DynamicTestScenario s = DefaultDynamicTestScenario(procedure);
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, procedure, s.name, s.seed, s.table.site);
  ReadRateGyro(top.Table("rate_gyro"), s.gyro);
  ReadTable(top.Table("table"), s.table);
  if (procedure == "frequency-response") {
    ReadFrequencyProcedure(top.Table("procedure"), s.frequency);
  } else {
    ReadStepProcedure(top.Table("procedure"), s.step);
  }
  // Inputs beyond the stops (H ω / K > θ_stop) measure the stops, not the gyro.
  const double limit = s.gyro.InputLimit();
  const bool frequency = procedure == "frequency-response";
  const double input = frequency ? s.frequency.rate_amplitude : std::fabs(s.step.rate_step);
  if (input >= limit) {
    const std::string key = frequency ? "rate_amplitude_deg_per_s" : "rate_step_deg_per_s";
    throw ConfigError(fmt::format(
        "{}procedure.{}: {:g} deg/s reaches the gyro's stops at its input limit {:g} deg/s; "
        "test within the range",
        top.Table("procedure").Where(key), key, (input * u::rad_per_s).in(u::deg_per_s),
        (limit * u::rad_per_s).in(u::deg_per_s)));
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
