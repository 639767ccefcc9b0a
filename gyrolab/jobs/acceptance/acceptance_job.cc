#include "gyrolab/jobs/acceptance/acceptance_job.h"

#include <cmath>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/drift_run_job.h"
#include "gyrolab/jobs/gyro/dynamic_test_job.h"
#include "gyrolab/jobs/gyro/rate_table_job.h"
#include "gyrolab/jobs/gyro/servo_test_job.h"
#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/jobs/gyro/six_position_scenario.h"
#include "gyrolab/jobs/gyro/tumble_job.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"

namespace gyrolab::jobs {
namespace {

AcceptanceLimit Limit(std::string figure, std::optional<double> low, std::optional<double> high) {
  return BuiltInLimit(std::move(figure), low, high);
}

}  // namespace

bool AcceptanceResult::pass() const { return AllPass(verdicts); }

AcceptanceScenario DefaultAcceptanceScenario() {
  AcceptanceScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.site = scenario::LabSite();
  // Acceptance limits of a navigation-grade floated gyro (drift in deg/h, K in deg/h/mA).
  s.limits = {
      Limit("six_position.K", 0.59, 0.61),
      Limit("six_position.R_OAV", -0.5, 0.5),
      Limit("six_position.R_SAV", -0.5, 0.5),
      Limit("six_position.R_IAV", -0.5, 0.5),
      Limit("six_position.MU_IA", -1.0, 1.0),
      Limit("six_position.MU_SA", -1.0, 1.0),
      Limit("tumble.polar.R", -0.5, 0.5),
      Limit("tumble.polar.MU_IA", -1.0, 1.0),
      Limit("tumble.polar.MU_SA", -1.0, 1.0),
      Limit("rate_table.K", 0.59, 0.61),
      Limit("rate_table.nonlinearity", std::nullopt, 2000.0),
      Limit("rate_table.asymmetry", -2000.0, 2000.0),
      Limit("drift_run.drift_sigma", std::nullopt, 0.01),
      Limit("drift_run.day_to_day_sigma", std::nullopt, 0.02),
      Limit("servo.MU_IA", -1.0, 1.0),
      Limit("servo.MU_SA", -1.0, 1.0),
      Limit("servo.R_IAV", -0.5, 0.5),
      Limit("frequency_response.f_n", 27.0, 33.0),
      Limit("frequency_response.zeta", 0.4, 0.7),
      Limit("frequency_response.S", 0.2, 0.25),
      Limit("step_response.t_90", std::nullopt, 15.0),
      Limit("step_response.M_p", std::nullopt, 25.0),
  };
  s.rate_gyro = instruments::TypicalRateGyro();
  return s;
}

AcceptanceResult RunAcceptance(const AcceptanceScenario& s) {
  AcceptanceResult result;
  const std::uint64_t seed = s.header.seed;
  if (s.six_position) {
    SixPositionScenario six = DefaultSixPositionScenario();
    six.gyro = s.gyro;
    six.stand.site = s.site;
    six.seed = DeriveSeed(seed, 1);
    SixPositionJobResult r = RunSixPositionJob(six);
    AppendPrefixed(result.figures, r.figures, "six_position");
    AppendPrefixedNotes(result.notes, r.reduction.quality_flags, "six-position");
    result.six_position_record = std::move(r.record);
  }
  if (s.tumble) {
    TumbleScenario tumble = DefaultTumbleScenario();
    tumble.gyro = s.gyro;
    tumble.table.site = s.site;
    tumble.seed = DeriveSeed(seed, 2);
    for (const TumbleRun& run : RunTumbleJob(tumble)) {
      const std::string axis = run.reduction.configuration == reduction::TumbleConfiguration::kPolar
                                   ? "polar"
                                   : "equatorial";
      AppendPrefixed(result.figures, run.figures, "tumble." + axis);
      AppendPrefixedNotes(result.notes, run.reduction.quality_flags, "tumble " + axis);
    }
  }
  if (s.rate_table) {
    RateTableScenario table = DefaultRateTableScenario();
    table.gyro = s.gyro;
    table.table.site = s.site;
    table.seed = DeriveSeed(seed, 3);
    CheckCaptureRange(table);
    const RateTableJobResult r = RunRateTableJob(table);
    AppendPrefixed(result.figures, r.figures, "rate_table");
    AppendPrefixedNotes(result.notes, r.reduction.quality_flags, "rate table");
  }
  if (s.drift_run) {
    DriftRunScenario drift = DefaultDriftRunScenario();
    drift.gyro = s.gyro;
    drift.site = s.site;
    drift.seed = DeriveSeed(seed, 4);
    const DriftRunJobResult r = RunDriftRunJob(drift);
    AppendPrefixed(result.figures, r.figures, "drift_run");
    AppendPrefixedNotes(result.notes, r.reduction.notes, "drift run");
  }
  if (s.servo) {
    ServoTestScenario servo = DefaultServoTestScenario();
    servo.gyro = s.gyro;
    servo.site = servo.table_errors.site = s.site;
    servo.seed = DeriveSeed(seed, 5);
    const ServoTestJobResult r = RunServoTestJob(servo);
    AppendPrefixed(result.figures, r.figures, "servo");
    AppendPrefixedNotes(result.notes, r.reduction.quality_flags, "servo");
  }
  if (s.frequency_response) {
    DynamicTestScenario dyn = DefaultDynamicTestScenario("frequency-response");
    dyn.gyro = s.rate_gyro;
    dyn.table.site = s.site;
    dyn.seed = DeriveSeed(seed, 6);
    // 7 frequencies around f_n at 20 °/s (the shipped file has 12 from 2 Hz: 3 s more).
    dyn.frequency.frequencies_hz = {5, 10, 20, 30, 40, 60, 100};
    dyn.frequency.rate_amplitude = (20.0 * units::deg_per_s).si();
    const FrequencyResponseJobResult r = RunFrequencyResponseJob(dyn);
    AppendPrefixed(result.figures, r.figures, "frequency_response");
    AppendPrefixedNotes(result.notes, r.reduction.quality_flags, "frequency response");
  }
  if (s.step_response) {
    DynamicTestScenario dyn = DefaultDynamicTestScenario("step-response");
    dyn.gyro = s.rate_gyro;
    dyn.table.site = s.site;
    dyn.seed = DeriveSeed(seed, 7);
    const StepResponseJobResult r = RunStepResponseJob(dyn);
    AppendPrefixed(result.figures, r.figures, "step_response");
    AppendPrefixedNotes(result.notes, r.reduction.quality_flags, "step response");
  }
  result.verdicts = JudgeLimits(result.figures, s.limits);
  return result;
}

std::string AcceptanceTable(const AcceptanceResult& r) { return VerdictTable(r.verdicts); }

AcceptanceScenario ParseAcceptanceScenario(std::string_view text, const std::string& source) {
  return ParseAcceptanceScenario(scenario::ParseScenarioDocument(text, source));
}

AcceptanceScenario ParseAcceptanceScenario(const scenario::ScenarioDocument& doc) {
  const toml::table& root = doc.root;
  AcceptanceScenario s = DefaultAcceptanceScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "gyro-acceptance", s.header.name, s.header.seed, s.site);
  scenario::ReadGyro(top.Table("gyro"), s.gyro);
  ReadRateGyro(top.Table("rate_gyro"), s.rate_gyro);
  scenario::TomlTableReader tests = top.Table("tests");
  if (tests.present()) {
    if (auto v = tests.Boolean("six_position", s.six_position)) s.six_position = *v;
    if (auto v = tests.Boolean("tumble", s.tumble)) s.tumble = *v;
    if (auto v = tests.Boolean("rate_table", s.rate_table)) s.rate_table = *v;
    if (auto v = tests.Boolean("drift_run", s.drift_run)) s.drift_run = *v;
    if (auto v = tests.Boolean("servo", s.servo)) s.servo = *v;
    if (auto v = tests.Boolean("frequency_response", s.frequency_response))
      s.frequency_response = *v;
    if (auto v = tests.Boolean("step_response", s.step_response)) s.step_response = *v;
    tests.Finish();
  }
  if (auto limits = ReadLimits(root, top)) s.limits = std::move(*limits);
  top.Finish();
  return s;
}

JobOutput AcceptanceOutput(AcceptanceScenario scenario, std::optional<std::uint64_t> seed) {
  if (seed) scenario.header.seed = *seed;
  AcceptanceResult result = RunAcceptance(scenario);
  JobOutput out = StartJobOutput(scenario.header.name, "gyro-acceptance", scenario.header.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}: six-position rate, tumble, rate-table, drift-run "
      "and servo tests of one gyro, dynamic tests of a rate gyro\n\n{}",
      units::DegreesFromRadians(scenario.site.latitude_rad), scenario.header.seed,
      AcceptanceTable(result));
  out.details["acceptance"] = VerdictsJson(result.verdicts);
  out.figures = std::move(result.figures);
  out.record = std::move(result.six_position_record);
  return out;
}

JobOutput RunAcceptanceJob(const scenario::ScenarioDocument& doc,
                           std::optional<std::uint64_t> seed) {
  return AcceptanceOutput(ParseAcceptanceScenario(doc), seed);
}

}  // namespace gyrolab::jobs
