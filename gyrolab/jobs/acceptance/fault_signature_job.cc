#include "gyrolab/jobs/acceptance/fault_signature_job.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/model_equation_gyro.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/lab/tumble_table.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

constexpr const char* kFaults[] = {"anisoelasticity", "friction-binding", "gas-bubble",
                                   "mass-shift", "flotation-temperature"};

}  // namespace

FaultSignatureScenario DefaultFaultSignatureScenario() {
  FaultSignatureScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.gyro.noise_period_s = 0.1;
  s.site = scenario::LabSite();
  // A mass shift: the handbook's fig 26.
  s.faults.mass_shift.drift_step = (0.06 * u::deg_per_h).si();
  return s;
}

FaultSignatureResult RunFaultSignature(const FaultSignatureScenario& s) {
  instruments::DriftFaults faults = s.faults;
  if (s.slew_period_s > 0) faults.flotation.slew_period_s = s.slew_period_s;
  lab::TumbleTableParameters table;
  table.site = s.site;
  table.axis = lab::TumbleAxis::kEquatorial;
  const lab::TestRig rig = lab::Mount(instruments::BuildModelEquationGyro(s.gyro, "gyro", faults),
                                      std::make_shared<lab::TumbleTable>("tumble_table", table),
                                      s.site, {{"torquer_current", SecondsToNs(s.sample_s)}});
  procedures::Procedure p{"fault-signature", {}};
  p.steps.push_back(
      {"turn", 0, procedures::Command{"table_rate", {2.0 * std::numbers::pi / s.cycle_s}}});
  p.steps.push_back({"index", 0, procedures::Command{"table_index", {0.0}}});
  p.steps.push_back({"cycles", 0, procedures::Record{s.cycles * s.cycle_s, s.sample_s}});
  procedures::RunOptions options;
  options.seed = s.header.seed;
  options.simulator.step_ns = SecondsToNs(std::min(s.gyro.noise_period_s, s.sample_s));
  options.truth = {};
  const records::TestRecord record = procedures::Run(p, rig, options);
  std::vector<double> rate = record.Readout("torquer_current").values;
  for (double& x : rate) x = (x * s.gyro.RateScaleFactor() * u::rad_per_s).in(u::deg_per_h);

  reduction::drift::SignatureOptions o = s.diagnosis;
  o.cycle_s = s.cycle_s;
  o.slew_period_s = s.slew_period_s;
  FaultSignatureResult r{reduction::drift::DiagnoseDriftSignature(rate, s.sample_s, o), {}};
  const double g = s.site.LocalGravity();
  // Second harmonic of S a_i a_s with gravity sweeping the IA–SA plane: S g²/2.
  const double a2 = (std::fabs(s.gyro.anisoelastic) * g * g / 2.0 * u::rad_per_s).in(u::deg_per_h);
  r.figures.push_back({"second_harmonic", r.diagnosis.second_harmonic, "deg/h",
                       r.diagnosis.second_harmonic_se, a2,
                       "second-harmonic amplitude over the cycle (truth S·g²/2)"});
  r.figures.push_back({"noise_sigma", r.diagnosis.noise_sigma, "deg/h", std::nan(""), std::nullopt,
                       "robust σ of the record's noise"});
  const bool injected[] = {
      a2 > o.anisoelastic_limit && a2 > 0.0,
      faults.friction.rate_per_hour > 0 && faults.friction.amplitude > 0,
      faults.gas_bubble.amplitude != 0, faults.mass_shift.drift_step != 0,
      faults.flotation.temperature_offset_K != 0 && faults.flotation.drift_per_kelvin != 0};
  for (std::size_t k = 0; k < 5; ++k) {
    std::string name = std::string(kFaults[k]) + "_detected";
    for (char& c : name) c = c == '-' ? '_' : c;
    r.figures.push_back({name, r.diagnosis.Has(kFaults[k]) ? 1.0 : 0.0, "1", std::nan(""),
                         injected[k] ? 1.0 : 0.0,
                         std::string("1 when the diagnosis names ") + kFaults[k]});
  }
  return r;
}

FaultSignatureScenario ParseFaultSignatureScenario(std::string_view text,
                                                   const std::string& source) {
  return ParseFaultSignatureScenario(scenario::ParseScenarioDocument(text, source));
}

FaultSignatureScenario ParseFaultSignatureScenario(const scenario::ScenarioDocument& doc) {
  const std::string& source = doc.source;
  FaultSignatureScenario s = DefaultFaultSignatureScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "fault-signature", s.header.name, s.header.seed, s.site);
  scenario::ReadGyro(top.Table("gyro"), s.gyro);
  scenario::TomlTableReader f = top.Table("faults");
  if (f.present()) {
    auto& x = s.faults;
    x = {};  // a [faults] table lists every fault to inject
    scenario::ReadSi(f, "friction_per_hour", 1.0 / u::hour, x.friction.rate_per_hour,
                     scenario::Rule::kNonNegative);
    scenario::ReadSi(f, "friction_duration_s", u::s, x.friction.duration_s,
                     scenario::Rule::kPositive);
    scenario::ReadSi(f, "friction_amplitude_deg_per_h", u::deg_per_h, x.friction.amplitude,
                     scenario::Rule::kNonNegative);
    scenario::ReadSi(f, "friction_hold_s", u::s, x.friction.hold_s, scenario::Rule::kPositive);
    scenario::ReadSi(f, "gas_bubble_amplitude_deg_per_h", u::deg_per_h, x.gas_bubble.amplitude);
    scenario::ReadSi(f, "gas_bubble_period_s", u::s, x.gas_bubble.period_s,
                     scenario::Rule::kPositive);
    scenario::ReadSi(f, "gas_bubble_angle_deg", u::deg, x.gas_bubble.trigger_angle_rad);
    scenario::ReadSi(f, "mass_shift_step_deg_per_h", u::deg_per_h, x.mass_shift.drift_step);
    if (auto v = f.Number("mass_shift_threshold_g", x.mass_shift.threshold)) {
      if (!(*v > 0 && *v < 1)) f.Fail("mass_shift_threshold_g", "must be in (0, 1) g");
      x.mass_shift.threshold = *v;
    }
    if (auto v = f.Number("flotation_offset_K", x.flotation.temperature_offset_K))
      x.flotation.temperature_offset_K = *v;
    scenario::ReadSi(f, "flotation_drift_deg_per_h_per_K", u::deg_per_h,
                     x.flotation.drift_per_kelvin);
    scenario::ReadSi(f, "flotation_decay_s", u::s, x.flotation.decay_s, scenario::Rule::kPositive);
    f.Finish();
  }
  scenario::TomlTableReader p = top.Table("procedure");
  if (p.present()) {
    if (auto v = p.Integer("cycles", s.cycles)) {
      if (*v < 2 || *v > 100) p.Fail("cycles", "must be between 2 and 100");
      s.cycles = static_cast<int>(*v);
    }
    scenario::ReadSi(p, "cycle_s", u::s, s.cycle_s, scenario::Rule::kPositive);
    scenario::ReadSi(p, "sample_s", u::s, s.sample_s, scenario::Rule::kPositive);
    scenario::ReadSi(p, "slew_period_s", u::s, s.slew_period_s, scenario::Rule::kNonNegative);
    p.Finish();
  }
  scenario::TomlTableReader d = top.Table("diagnosis");
  if (d.present()) {
    scenario::ReadSi(d, "window_s", u::s, s.diagnosis.window_s, scenario::Rule::kPositive);
    if (auto v = d.Number("significance", s.diagnosis.significance)) s.diagnosis.significance = *v;
    scenario::ReadSi(d, "anisoelastic_limit_deg_per_h", u::deg_per_h,
                     s.diagnosis.anisoelastic_limit, scenario::Rule::kNonNegative);
    d.Finish();
    s.diagnosis.anisoelastic_limit =
        (s.diagnosis.anisoelastic_limit * u::rad_per_s).in(u::deg_per_h);
  }
  top.Finish();
  try {
    s.faults.Validate();
    reduction::drift::SignatureOptions o = s.diagnosis;
    o.cycle_s = s.cycle_s;
    o.slew_period_s = s.slew_period_s;
    o.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return s;
}

JobOutput RunFaultSignatureJob(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed) {
  FaultSignatureScenario s = ParseFaultSignatureScenario(doc);
  if (seed) s.header.seed = *seed;
  FaultSignatureResult r = RunFaultSignature(s);
  JobOutput out = StartJobOutput(s.header.name, "fault-signature", s.header.seed);
  out.figures = std::move(r.figures);
  nlohmann::json findings = nlohmann::json::array();
  for (const auto& f : r.diagnosis.findings) {
    out.notes.push_back(fmt::format("{} at {:.0f} s: {}", f.fault, f.time_s, f.evidence));
    findings.push_back({{"fault", f.fault},
                        {"evidence", f.evidence},
                        {"time_s", f.time_s},
                        {"magnitude_deg_per_h", f.magnitude},
                        {"significance", f.significance}});
  }
  if (r.diagnosis.findings.empty()) out.notes.push_back("the drift follows the normal curve");
  out.details["findings"] = findings;
  out.summary = fmt::format(
      "{} cycles of {:.0f} s on the tumble table (OA east-west), {:g} s "
      "readings, seed {}",
      s.cycles, s.cycle_s, s.sample_s, s.header.seed);
  return out;
}

}  // namespace gyrolab::jobs
