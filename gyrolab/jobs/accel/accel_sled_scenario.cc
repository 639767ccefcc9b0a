#include "gyrolab/jobs/accel/accel_sled_scenario.h"

#include <cmath>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

void ReadSled(scenario::TomlTableReader t, lab::SledParameters& sled) {
  if (!t.present()) return;
  auto durations = t.NumberArray("phase_durations_s");
  auto accelerations = t.NumberArray("phase_accelerations_g");
  if (durations.has_value() != accelerations.has_value()) {
    t.Fail(durations ? "phase_accelerations_g" : "phase_durations_s",
           "phase_durations_s and phase_accelerations_g must be given together");
  }
  if (durations) {
    if (durations->size() != accelerations->size() || durations->empty()) {
      t.Fail("phase_accelerations_g",
             "needs one acceleration per phase duration (and at least one phase)");
    }
    sled.phases.clear();
    for (std::size_t j = 0; j < durations->size(); ++j) {
      if (!(std::fabs((*accelerations)[j]) <= 100.0)) {
        t.Fail("phase_accelerations_g", "each acceleration must be within ±100 g");
      }
      sled.phases.push_back(
          lab::MakeSledPhase((*durations)[j], ((*accelerations)[j] * u::g0).si()));
    }
  }
  scenario::ReadSi(t, "ia_pitch_deg", u::deg, sled.ia_pitch);
  scenario::ReadSi(t, "case_roll_deg", u::deg, sled.case_roll);
  scenario::ReadSi(t, "update_period_ms", u::ms, sled.update_period_s, scenario::Rule::kPositive);
  try {
    sled.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("phase_durations_s") + "[sled]: " + e.what());
  }
  t.Finish();
}

void ReadVms(scenario::TomlTableReader t, lab::VmsParameters& vms) {
  if (!t.present()) return;
  scenario::ReadSi(t, "station_spacing_m", u::m, vms.station_spacing_m, scenario::Rule::kPositive);
  scenario::ReadSi(t, "first_station_m", u::m, vms.first_station_m, scenario::Rule::kNonNegative);
  scenario::ReadSi(t, "timing_error_us", u::us, vms.timing_error_s, scenario::Rule::kNonNegative);
  scenario::ReadSi(t, "survey_error_mm", u::mm, vms.survey_error_m, scenario::Rule::kNonNegative);
  if (vms.station_spacing_m < 1.0) t.Fail("station_spacing_m", "must be >= 1 m");
  t.Finish();
}

void ReadPulseAccelerometer(scenario::TomlTableReader t,
                            instruments::PulseRebalancedAccelParameters& p) {
  if (!t.present()) return;
  if (auto g = t.String("gating")) {
    if (*g == "binary") {
      p.gating = instruments::PulseGating::kBinary;
    } else if (*g == "ternary") {
      p.gating = instruments::PulseGating::kTernary;
    } else {
      t.Fail("gating", "unknown '" + *g + "' (known: binary, ternary)");
    }
  }
  scenario::ReadSi(t, "clock_hz", u::Hz, p.clock_hz, scenario::Rule::kPositive);
  scenario::ReadSi(t, "pulse_weight_cm_per_s", u::cm / u::s, p.pulse_weight,
                   scenario::Rule::kPositive);
  scenario::ReadSi(t, "pulse_current_mA", u::mA, p.pulse_current, scenario::Rule::kPositive);
  scenario::ReadSi(t, "deadband_cm_per_s", u::cm / u::s, p.deadband, scenario::Rule::kNonNegative);
  scenario::ReadSi(t, "bias_ug", u::ug, p.bias);
  if (auto v = t.Number("scale_error_ppm")) p.scale_error = *v * 1e-6;
  // K2 in µg/g²: 1e-6 g per g² = 1e-6/g0 s²/m; K3 in µg/g³.
  if (auto v = t.Number("k2_ug_per_g2")) p.k2 = *v * 1e-6 / u::g0.si();
  if (auto v = t.Number("k3_ug_per_g3")) p.k3 = *v * 1e-6 / (u::g0.si() * u::g0.si());
  // eq 101 cross-axis terms: M0, N0 in ppm (µg per g along PA, HA), M1, N1 in µg/g².
  if (auto v = t.Number("m0_ppm")) p.m0 = *v * 1e-6;
  if (auto v = t.Number("m1_ug_per_g2")) p.m1 = *v * 1e-6 / u::g0.si();
  if (auto v = t.Number("n0_ppm")) p.n0 = *v * 1e-6;
  if (auto v = t.Number("n1_ug_per_g2")) p.n1 = *v * 1e-6 / u::g0.si();
  try {
    p.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("clock_hz") + "[pulse_accelerometer]: " + e.what());
  }
  const double period_ns = 1e9 / p.clock_hz;
  if (std::fabs(period_ns - std::round(period_ns)) > 1e-6) {
    t.Fail("clock_hz", "the clock period must be a whole number of nanoseconds");
  }
  t.Finish();
}

}  // namespace

AccelSledScenario DefaultAccelSledScenario() {
  AccelSledScenario s;
  s.site = earth::Site::AtDegrees(32.8);  // a desert test track
  s.sled = lab::TypicalSledRun();
  s.accelerometer = instruments::TypicalPulseRebalancedAccel();
  return s;
}

AccelSledScenario ParseAccelSledScenario(std::string_view text, const std::string& source) {
  return ParseAccelSledScenario(scenario::ParseScenarioDocument(text, source));
}

AccelSledScenario ParseAccelSledScenario(const scenario::ScenarioDocument& doc) {
  AccelSledScenario s = DefaultAccelSledScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "accel-sled", s.name, s.seed, s.site);
  ReadSled(top.Table("sled"), s.sled);
  ReadVms(top.Table("vms"), s.vms);
  ReadPulseAccelerometer(top.Table("pulse_accelerometer"), s.accelerometer);
  scenario::TomlTableReader telemetry = top.Table("telemetry");
  if (telemetry.present()) {
    if (auto v = telemetry.Number("rate_hz", s.telemetry_rate_hz)) {
      if (!(*v >= 1 && *v <= 10000)) telemetry.Fail("rate_hz", "must be within 1 and 10000 Hz");
      s.telemetry_rate_hz = *v;
    }
    if (auto r = telemetry.String("readout")) {
      if (*r == "vernier") {
        s.readout = SledReadout::kVernier;
      } else if (*r == "counts") {
        s.readout = SledReadout::kCounts;
      } else {
        telemetry.Fail("readout", "unknown '" + *r + "' (known: vernier, counts)");
      }
    }
    const double period_ns = 1e9 / s.telemetry_rate_hz;
    if (std::fabs(period_ns - std::round(period_ns)) > 1e-6) {
      telemetry.Fail("rate_hz", "the telemetry period must be a whole number of nanoseconds");
    }
    telemetry.Finish();
  }
  scenario::TomlTableReader merit = top.Table("figure_of_merit");
  if (merit.present()) {
    scenario::ReadSi(merit, "boost_acceleration_g", u::g0, s.boost_acceleration,
                     scenario::Rule::kPositive);
    scenario::ReadSi(merit, "range_nmi", u::nmi, s.range_m, scenario::Rule::kPositive);
    if (s.range_m > 10000 * 1852.0) merit.Fail("range_nmi", "must be <= 10000 nmi");
    merit.Finish();
  }
  s.vms.seed = s.seed;
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
