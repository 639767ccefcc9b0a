#include "gyrolab/scenario/sections.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::scenario {
namespace u = gyrolab::units;

std::optional<double> ExactValueInUnit(double si, double unit_si) {
  if (!std::isfinite(si) || !(unit_si > 0)) return std::nullopt;
  // si / unit_si is within an ulp or two of a double that multiplies back exactly, when any
  // does; look a few ulps either side.
  const double guess = si / unit_si;
  double below = guess, above = guess;
  for (int step = 0; step < 4; ++step) {
    if (below * unit_si == si) return below;
    if (above * unit_si == si) return above;
    below = std::nextafter(below, -std::numeric_limits<double>::infinity());
    above = std::nextafter(above, std::numeric_limits<double>::infinity());
  }
  return std::nullopt;
}

bool KeepsRule(double value, Rule rule) {
  if (rule == Rule::kPositive) return value > 0;
  if (rule == Rule::kNonNegative) return value >= 0;
  return true;
}

std::string ReadScenarioText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the scenario file; check the path");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

toml::table ParseToml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                      std::to_string(e.source().begin.column) +
                      ": TOML syntax: " + std::string(e.description()));
  }
}

void ReadScenarioHeader(TomlTableReader t, const std::string& expected_procedure,
                        ScenarioHeader& header) {
  if (auto v = t.String("name", header.name)) header.name = *v;
  if (auto v = expected_procedure.empty() ? t.String("procedure")
                                          : t.String("procedure", expected_procedure)) {
    if (!expected_procedure.empty() && *v != expected_procedure) {
      t.Fail("procedure",
             "this parser reads '" + expected_procedure + "' scenarios, not '" + *v + "'");
    }
    header.procedure = *v;
  }
  if (auto v = t.Integer("seed", static_cast<std::int64_t>(header.seed))) {
    if (*v < 0) t.Fail("seed", "must be >= 0");
    header.seed = static_cast<std::uint64_t>(*v);
  }
  t.Finish();
}

void ReadSharedSections(TomlTableReader& top, const std::string& procedure, std::string& name,
                        std::uint64_t& seed) {
  ScenarioHeader header{name, procedure, seed};
  ReadScenarioHeader(top.Table("scenario"), procedure, header);
  name = header.name;
  seed = header.seed;
}

void ReadSharedSections(TomlTableReader& top, const std::string& procedure, std::string& name,
                        std::uint64_t& seed, earth::Site& site) {
  ReadSharedSections(top, procedure, name, seed);
  ReadSite(top.Table("site"), site);
}

std::string ScenarioProcedure(const toml::table& root) {
  if (const auto* scenario = root["scenario"].as_table()) {
    if (auto v = (*scenario)["procedure"].value<std::string>()) return *v;
  }
  return "";
}

void ReadSimulator(TomlTableReader simulation, sim::SimulatorOptions& options) {
  if (auto v = simulation.Number("step_us", static_cast<double>(options.step_ns) / 1000.0)) {
    if (*v <= 0) simulation.Fail("step_us", "must be > 0 µs");
    options.step_ns = SecondsToNs((*v * u::us).si());
  }
  if (auto v = simulation.String(
          "integrator",
          options.integrator == sim::Integrator::kDormandPrince45 ? "dormand-prince" : "rk4")) {
    if (*v == "rk4") {
      options.integrator = sim::Integrator::kRungeKutta4;
    } else if (*v == "dormand-prince") {
      options.integrator = sim::Integrator::kDormandPrince45;
    } else {
      simulation.Fail("integrator", "must be \"rk4\" or \"dormand-prince\"");
    }
  }
  if (auto v = simulation.Number("relative_tolerance", options.relative_tolerance)) {
    options.relative_tolerance = *v;
  }
  if (auto v = simulation.Number("absolute_tolerance", options.absolute_tolerance)) {
    options.absolute_tolerance = *v;
  }
  simulation.Finish();
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(simulation.Where("") + "[simulation]: " + e.what());
  }
}

void ReadSite(TomlTableReader t, earth::Site& site) {
  ReadSi(t, "latitude_deg", u::deg, site.latitude_rad);
  ReadSi(t, "longitude_deg", u::deg, site.longitude_rad);
  if (auto v = t.Number("height_m", site.height_m)) site.height_m = *v;
  if (auto v = t.Number("gravity_mps2", site.gravity_mps2)) site.gravity_mps2 = *v;
  ReadSi(t, "azimuth_deg", u::deg, site.azimuth_rad);
  t.Finish();
  try {
    site.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[site]: " + e.what());
  }
}

void ReadGyro(TomlTableReader t, instruments::FloatedGyroParameters& g) {
  if (auto preset = t.String("preset")) {
    if (*preset != "navigation-grade-floated") {
      t.Fail("preset", "unknown preset '" + *preset + "' (known: navigation-grade-floated)");
    }
    g = instruments::NavigationGradeFloatedGyro();
  }
  if (auto v = t.String("name", g.name)) g.name = *v;
  // Spin motor (eq 42) and rotor.
  if (auto v = t.Integer("motor_phases", g.motor.phases)) {
    if (*v < 1 || *v > 12) t.Fail("motor_phases", "must be between 1 and 12");
    g.motor.phases = static_cast<int>(*v);
  }
  if (auto v = t.Integer("motor_poles", g.motor.poles)) {
    if (*v < 2 || *v > 64 || *v % 2) t.Fail("motor_poles", "must be an even number from 2 to 64");
    g.motor.poles = static_cast<int>(*v);
  }
  ReadSi(t, "excitation_frequency_hz", u::Hz, g.motor.excitation_hz, Rule::kPositive);
  ReadSi(t, "wheel_inertia_g_cm2", u::g_cm2, g.motor.wheel_inertia_kg_m2, Rule::kPositive);
  if (auto h = t.Number("angular_momentum_g_cm2_per_s")) {
    if (*h <= 0) t.Fail("angular_momentum_g_cm2_per_s", "must be > 0");
    // H given directly: wheel inertia follows at the motor's synchronous speed.
    g.motor.wheel_inertia_kg_m2 = (*h * u::g_cm2_per_s).si() / g.motor.SpinRate();
  }
  // Float.
  ReadSi(t, "float_inertia_g_cm2", u::g_cm2, g.float_inertia, Rule::kPositive);
  ReadSi(t, "float_damping_dyne_cm_s", u::dyne_cm_s, g.float_damping, Rule::kPositive);
  if (auto v = t.Number("characteristic_time_ms")) {
    if (*v <= 0) t.Fail("characteristic_time_ms", "must be > 0 ms");
    g.float_damping = g.float_inertia / (*v * u::ms).si();
  }
  ReadSi(t, "float_spring_dyne_cm_per_rad", u::dyne_cm, g.float_spring, Rule::kNonNegative);
  ReadSi(t, "stop_angle_deg", u::deg, g.stop_angle, Rule::kPositive);
  // Drift, eq 46.
  ReadSi(t, "fixed_drift_deg_per_h", u::deg_per_h, g.fixed_drift);
  ReadSi(t, "mass_unbalance_ia_deg_per_h_per_g", u::deg_per_h_per_g, g.mass_unbalance_ia);
  ReadSi(t, "mass_unbalance_sa_deg_per_h_per_g", u::deg_per_h_per_g, g.mass_unbalance_sa);
  ReadSi(t, "anisoelastic_deg_per_h_per_g2", u::deg_per_h_per_g2, g.anisoelastic);
  ReadSi(t, "angle_random_walk_deg_per_sqrt_h", u::deg_per_sqrt_h, g.angle_random_walk,
         Rule::kNonNegative);
  ReadSi(t, "markov_sigma_deg_per_h", u::deg_per_h, g.markov_sigma, Rule::kNonNegative);
  ReadSi(t, "markov_correlation_time_s", u::s, g.markov_correlation_time, Rule::kPositive);
  ReadSi(t, "noise_period_ms", u::ms, g.noise_period_s, Rule::kPositive);
  ReadSi(t, "turn_on_bias_sigma_deg_per_h", u::deg_per_h, g.turn_on_bias_sigma, Rule::kNonNegative);
  // Precession-axis error torques (docs/gyro/error-mechanisms.md), rungs 2 and 3.
  ReadSi(t, "friction_torque_dyne_cm", u::dyne_cm, g.mechanisms.friction_torque,
         Rule::kNonNegative);
  ReadSi(t, "stiction_torque_dyne_cm", u::dyne_cm, g.mechanisms.stiction_torque,
         Rule::kNonNegative);
  ReadSi(t, "taut_wire_bias_dyne_cm", u::dyne_cm, g.mechanisms.taut_wire_bias);
  ReadSi(t, "flex_lead_spring_dyne_cm_per_rad", u::dyne_cm_per_rad, g.mechanisms.flex_lead_spring,
         Rule::kNonNegative);
  ReadSi(t, "pickoff_reaction_spring_dyne_cm_per_rad", u::dyne_cm_per_rad,
         g.mechanisms.pickoff_reaction_spring, Rule::kNonNegative);
  ReadSi(t, "pickoff_reaction_offset_mrad", u::mrad, g.mechanisms.pickoff_null_offset);
  // Capture electronics.
  ReadSi(t, "pickoff_gradient_V_per_rad", u::V_per_rad, g.pickoff_gradient, Rule::kPositive);
  ReadSi(t, "pickoff_null_offset_mV", u::mV, g.pickoff_null_offset);
  ReadSi(t, "amplifier_gain_A_per_V", u::A / u::V, g.amplifier_gain, Rule::kPositive);
  ReadSi(t, "compensation_lead_ms", u::ms, g.compensation_lead_s, Rule::kNonNegative);
  ReadSi(t, "compensation_lag_ms", u::ms, g.compensation_lag_s, Rule::kNonNegative);
  ReadSi(t, "torquer_scale_factor_dyne_cm_per_mA", u::dyne_cm_per_mA, g.torquer_scale_factor,
         Rule::kPositive);
  if (auto k = t.Number("torquer_scale_factor_deg_per_h_per_mA")) {
    if (*k <= 0) t.Fail("torquer_scale_factor_deg_per_h_per_mA", "must be > 0");
    // K = K_T/H given as the test engineer states it.
    g.torquer_scale_factor = (*k * u::deg_per_h / u::mA).si() * g.AngularMomentum();
  }
  ReadSi(t, "torquer_cubic_nonlinearity_per_A2", 1.0 / (u::A * u::A), g.torquer_cubic_nonlinearity);
  ReadSi(t, "current_limit_mA", u::mA, g.current_limit, Rule::kNonNegative);
  if (auto f = t.Number("loop_natural_frequency_hz")) {
    // Amplifier gain from the captured loop's natural frequency: A·K_p·K_T = J ω_n² (eq 45
    // with the electrical spring in place of K, ω_n = sqrt(K/J) as eq 33).
    if (*f <= 0) t.Fail("loop_natural_frequency_hz", "must be > 0 Hz");
    // The gain is derived here: its default is not part of the complete scenario.
    t.ForgetDefault("amplifier_gain_A_per_V");
    if (t.Number("amplifier_gain_A_per_V")) {
      t.Fail("loop_natural_frequency_hz",
             "give either amplifier_gain_A_per_V or "
             "loop_natural_frequency_hz, not both");
    }
    const double wn = (*f * u::Hz).si() * 2.0 * std::numbers::pi;
    g.amplifier_gain = g.float_inertia * wn * wn / (g.pickoff_gradient * g.torquer_scale_factor);
  }
  t.Finish();
  try {
    g.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[gyro]: " + e.what());
  }
}

void ReadDwellTiming(TomlTableReader& test, double& settle_s, double& record_s, double& rate_hz,
                     int& batches) {
  if (auto v = test.Number("settle_s", settle_s)) settle_s = *v;
  if (auto v = test.Number("record_s", record_s)) record_s = *v;
  if (auto v = test.Number("sample_rate_hz", rate_hz)) rate_hz = *v;
  if (auto v = test.Integer("batches", batches)) {
    if (*v < 2 || *v > 1000) test.Fail("batches", "must be 2 to 1000");
    batches = static_cast<int>(*v);
  }
  // Each batch needs at least two samples.
  if (record_s * rate_hz < 2.0 * batches) {
    test.Fail("record_s", "gives fewer than 2 samples per batch: raise record_s or lower batches");
  }
}

}  // namespace gyrolab::scenario
