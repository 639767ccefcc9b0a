#include "gyrolab/jobs/gyro/rate_switch_scenario.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;
constexpr auto kDegPerMinPerS = u::deg_per_min / u::s;

// [rate_switch]: H, natural frequency, damping ratio, close/open rates and the gimbal angle
// at closing set J, B, K (K = H ω_close / θ_close, J = K/ω_n², B = 2ζ√(JK)).
void ReadRateSwitch(scenario::TomlTableReader t, instruments::RateSwitchParameters& s) {
  if (!t.present()) return;
  instruments::RateGyroParameters& g = s.gimbal;
  double close_angle = s.CloseAngle();
  const RateGyroDynamics dynamics = ReadRateGyroDynamics(t, g);
  scenario::ReadSi(t, "close_rate_deg_per_min", u::deg_per_min, s.close_rate,
                   scenario::Rule::kPositive);
  scenario::ReadSi(t, "open_rate_deg_per_min", u::deg_per_min, s.open_rate,
                   scenario::Rule::kPositive);
  if (!(s.open_rate < s.close_rate)) {
    t.Fail("open_rate_deg_per_min", "must be below close_rate_deg_per_min (hysteresis)");
  }
  scenario::ReadSi(t, "close_angle_deg", u::deg, close_angle, scenario::Rule::kPositive);
  scenario::ReadSi(t, "stop_angle_deg", u::deg, g.stop_angle, scenario::Rule::kPositive);
  if (!(close_angle < g.stop_angle)) t.Fail("close_angle_deg", "must be below stop_angle_deg");
  double threshold = g.FrictionThreshold();
  scenario::ReadSi(t, "friction_threshold_deg_per_min", u::deg_per_min, threshold,
                   scenario::Rule::kNonNegative);
  scenario::ReadSi(t, "mass_unbalance_ia_deg_per_s_per_g", u::deg_per_s / u::g0,
                   g.mass_unbalance_ia);
  scenario::ReadSi(t, "mass_unbalance_sa_deg_per_s_per_g", u::deg_per_s / u::g0,
                   g.mass_unbalance_sa);
  scenario::ReadSi(t, "contact_rating_A", u::A, s.contact_rating_A, scenario::Rule::kPositive);
  scenario::ReadSi(t, "contact_voltage_V", u::V, s.contact_voltage_V, scenario::Rule::kPositive);
  scenario::ReadSi(t, "load_current_A", u::A, s.load_current_A, scenario::Rule::kNonNegative);
  scenario::ReadSi(t, "sample_period_ms", u::ms, s.sample_period_s, scenario::Rule::kPositive);
  t.Finish();
  g.spring = dynamics.h * s.close_rate / close_angle;
  SetRateGyroDynamics(dynamics, threshold, g);
  try {
    s.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[rate_switch]: " + e.what());
  }
}

void ReadProcedure(scenario::TomlTableReader t, procedures::RateSwitchTestOptions& o) {
  if (!t.present()) return;
  scenario::ReadSi(t, "prescribed_rate_deg_per_min", u::deg_per_min, o.prescribed_rate,
                   scenario::Rule::kPositive);
  scenario::ReadSi(t, "hold_s", u::s, o.hold_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "oscillation_rate_amplitude_deg_per_min", u::deg_per_min,
                   o.oscillation_rate_amplitude, scenario::Rule::kPositive);
  scenario::ReadSi(t, "oscillation_frequency_hz", u::Hz, o.oscillation_frequency_hz,
                   scenario::Rule::kPositive);
  scenario::ReadSi(t, "oscillation_s", u::s, o.oscillation_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "ramp_deg_per_min_per_s", kDegPerMinPerS, o.ramp, scenario::Rule::kPositive);
  scenario::ReadSi(t, "ramp_s", u::s, o.ramp_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "settle_s", u::s, o.settle_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "sample_rate_hz", u::Hz, o.sample_rate_hz, scenario::Rule::kPositive);
  t.Finish();
  try {
    o.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[procedure]: " + e.what());
  }
}

// The test must be able to close the switch: a prescribed rate above the close rate, below
// the input limit, and a ramp reaching ω_close + 2ζρ/ω_n (the gimbal's ramp lag) with margin.
void CheckReachable(const RateSwitchScenario& s, scenario::TomlTableReader p) {
  const auto& g = s.rate_switch.gimbal;
  const auto& o = s.procedure;
  auto dpm = [](double si) { return (si * u::rad_per_s).in(u::deg_per_min); };
  if (!(o.prescribed_rate > s.rate_switch.close_rate && o.prescribed_rate < g.InputLimit())) {
    throw ConfigError(fmt::format(
        "{}procedure.prescribed_rate_deg_per_min: {:g} deg/min must lie between the close "
        "rate {:g} and the input limit {:g} deg/min",
        p.Where("prescribed_rate_deg_per_min"), dpm(o.prescribed_rate),
        dpm(s.rate_switch.close_rate), dpm(g.InputLimit())));
  }
  const double needed =
      s.rate_switch.close_rate + 2 * g.DampingRatio() * o.ramp / g.NaturalFrequency();
  if (!(o.ramp * o.ramp_s > 1.2 * needed)) {
    throw ConfigError(fmt::format(
        "{}procedure.ramp_s: the ramp reaches {:g} deg/min, but the switch closes near {:g} "
        "deg/min; ramp longer or faster (20 % margin)",
        p.Where("ramp_s"), dpm(o.ramp * o.ramp_s), dpm(needed)));
  }
}

}  // namespace

RateSwitchScenario DefaultRateSwitchScenario() {
  RateSwitchScenario s;
  s.rate_switch = instruments::TypicalRateSwitch();
  s.table.site = scenario::LabSite();
  s.table.mount_ia = Eigen::Vector3d(0, 1, 0);   // IA E: no earth rate on IA
  s.table.mount_oa = Eigen::Vector3d(0, 0, -1);  // OA Up: no mass-unbalance torque (p. 6)
  s.simulator.step_ns = 50'000;
  return s;
}

RateSwitchScenario ParseRateSwitchScenario(std::string_view text, const std::string& source) {
  return ParseRateSwitchScenario(scenario::ParseScenarioDocument(text, source));
}

RateSwitchScenario ParseRateSwitchScenario(const scenario::ScenarioDocument& doc) {
  RateSwitchScenario s = DefaultRateSwitchScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "rate-switch", s.name, s.seed, s.table.site);
  ReadRateSwitch(top.Table("rate_switch"), s.rate_switch);
  ReadProcedure(top.Table("procedure"), s.procedure);
  CheckReachable(s, top.Table("procedure"));
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
