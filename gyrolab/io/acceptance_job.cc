#include "gyrolab/io/acceptance_job.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/drift_run_job.h"
#include "gyrolab/io/dynamic_test_job.h"
#include "gyrolab/io/rate_table_job.h"
#include "gyrolab/io/servo_test_job.h"
#include "gyrolab/io/six_position_job.h"
#include "gyrolab/io/six_position_scenario.h"
#include "gyrolab/io/tumble_job.h"

namespace gyrolab::io {
namespace {

void Append(Figures& to, const Figures& from, const std::string& prefix) {
  for (Figure f : from) {
    f.name = prefix + "." + f.name;
    to.push_back(std::move(f));
  }
}

void AppendNotes(std::vector<std::string>& to, const std::vector<std::string>& from,
                 const std::string& prefix) {
  for (const auto& note : from) to.push_back(prefix + ": " + note);
}

AcceptanceLimit Limit(std::string figure, std::optional<double> low, std::optional<double> high) {
  return {std::move(figure), low, high, "built-in limits: "};
}

std::string LimitText(const AcceptanceLimit& l) {
  if (l.low && l.high && *l.low == -*l.high) return fmt::format("|x| ≤ {:g}", *l.high);
  if (l.low && l.high) return fmt::format("{:g} … {:g}", *l.low, *l.high);
  if (l.low) return fmt::format("≥ {:g}", *l.low);
  return fmt::format("≤ {:g}", *l.high);
}

}  // namespace

bool AcceptanceResult::pass() const {
  for (const auto& v : verdicts) {
    if (!v.pass) return false;
  }
  return true;
}

AcceptanceScenario DefaultAcceptanceScenario() {
  AcceptanceScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.site = earth::Site::AtDegrees(40.88, -74.26, 100.0);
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
    Append(result.figures, r.figures, "six_position");
    AppendNotes(result.notes, r.reduction.quality_flags, "six-position");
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
      Append(result.figures, run.figures, "tumble." + axis);
      AppendNotes(result.notes, run.reduction.quality_flags, "tumble " + axis);
    }
  }
  if (s.rate_table) {
    RateTableScenario table = DefaultRateTableScenario();
    table.gyro = s.gyro;
    table.table.site = s.site;
    table.seed = DeriveSeed(seed, 3);
    CheckCaptureRange(table);
    const RateTableJobResult r = RunRateTableJob(table);
    Append(result.figures, r.figures, "rate_table");
    AppendNotes(result.notes, r.reduction.quality_flags, "rate table");
  }
  if (s.drift_run) {
    DriftRunScenario drift = DefaultDriftRunScenario();
    drift.gyro = s.gyro;
    drift.site = s.site;
    drift.seed = DeriveSeed(seed, 4);
    const DriftRunJobResult r = RunDriftRunJob(drift);
    Append(result.figures, r.figures, "drift_run");
    AppendNotes(result.notes, r.reduction.notes, "drift run");
  }
  if (s.servo) {
    ServoTestScenario servo = DefaultServoTestScenario();
    servo.gyro = s.gyro;
    servo.site = servo.table_errors.site = s.site;
    servo.seed = DeriveSeed(seed, 5);
    const ServoTestJobResult r = RunServoTestJob(servo);
    Append(result.figures, r.figures, "servo");
    AppendNotes(result.notes, r.reduction.quality_flags, "servo");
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
    Append(result.figures, r.figures, "frequency_response");
    AppendNotes(result.notes, r.reduction.quality_flags, "frequency response");
  }
  if (s.step_response) {
    DynamicTestScenario dyn = DefaultDynamicTestScenario("step-response");
    dyn.gyro = s.rate_gyro;
    dyn.table.site = s.site;
    dyn.seed = DeriveSeed(seed, 7);
    const StepResponseJobResult r = RunStepResponseJob(dyn);
    Append(result.figures, r.figures, "step_response");
    AppendNotes(result.notes, r.reduction.quality_flags, "step response");
  }
  for (const AcceptanceLimit& limit : s.limits) {
    const Figure* found = nullptr;
    for (const Figure& f : result.figures) {
      if (f.name == limit.figure) found = &f;
    }
    if (found == nullptr) {
      throw ConfigError(limit.where + "limits: no test produced figure '" + limit.figure +
                        "'; check the name (the report lists every figure) or enable its test");
    }
    const bool pass = std::isfinite(found->value) && (!limit.low || found->value >= *limit.low) &&
                      (!limit.high || found->value <= *limit.high);
    result.verdicts.push_back({found, limit, pass});
  }
  return result;
}

std::string AcceptanceTable(const AcceptanceResult& r) {
  std::size_t failed = 0;
  for (const auto& v : r.verdicts) failed += v.pass ? 0 : 1;
  std::string text = fmt::format("acceptance: {} ({} limits, {} failed)\n",
                                 failed == 0 ? "PASS" : "FAIL", r.verdicts.size(), failed);
  text += fmt::format("  {:<32} {:>14} {:>12}  {:<10} {:<18} {}\n", "figure", "value", "±1σ",
                      "unit", "limit", "result");
  for (const auto& v : r.verdicts) {
    text += fmt::format("  {:<32} {:>14.6g} {:>12.3g}  {:<10} {:<18} {}\n", v.figure->name,
                        v.figure->value, v.figure->uncertainty, v.figure->unit, LimitText(v.limit),
                        v.pass ? "pass" : "FAIL");
  }
  return text;
}

AcceptanceScenario ParseAcceptanceScenario(std::string_view text, const std::string& source) {
  const toml::table root = ParseToml(text, source);
  AcceptanceScenario s = DefaultAcceptanceScenario();
  TomlTableReader top(&root, "", source);
  ReadScenarioHeader(top.Table("scenario"), "gyro-acceptance", s.header);
  ReadSite(top.Table("site"), s.site);
  ReadGyro(top.Table("gyro"), s.gyro);
  ReadRateGyro(top.Table("rate_gyro"), s.rate_gyro);
  TomlTableReader tests = top.Table("tests");
  if (tests.present()) {
    if (auto v = tests.Boolean("six_position")) s.six_position = *v;
    if (auto v = tests.Boolean("tumble")) s.tumble = *v;
    if (auto v = tests.Boolean("rate_table")) s.rate_table = *v;
    if (auto v = tests.Boolean("drift_run")) s.drift_run = *v;
    if (auto v = tests.Boolean("servo")) s.servo = *v;
    if (auto v = tests.Boolean("frequency_response")) s.frequency_response = *v;
    if (auto v = tests.Boolean("step_response")) s.step_response = *v;
    tests.Finish();
  }
  // [limits]: "figure" = { min = …, max = … } or { max_abs = … }, in the figure's unit. A
  // file with a [limits] table replaces the built-in limits.
  TomlTableReader limits = top.Table("limits");
  if (const toml::table* table = root["limits"].as_table()) {
    s.limits.clear();
    for (const auto& [key, node] : *table) {
      const std::string name(key.str());
      const std::string where = limits.Where(name);
      TomlTableReader entry = limits.Table(name);
      AcceptanceLimit limit{name, entry.Number("min"), entry.Number("max"), where};
      if (auto m = entry.Number("max_abs")) {
        if (limit.low || limit.high) entry.Fail("max_abs", "give max_abs or min/max, not both");
        if (*m < 0) entry.Fail("max_abs", "must be >= 0");
        limit.low = -*m;
        limit.high = *m;
      }
      entry.Finish();
      if (!limit.low && !limit.high) entry.Fail("", "give min, max or max_abs");
      if (limit.low && limit.high && *limit.low > *limit.high) entry.Fail("min", "must be <= max");
      s.limits.push_back(limit);
    }
  }
  top.Finish();
  return s;
}

JobOutput AcceptanceOutput(AcceptanceScenario scenario, std::optional<std::uint64_t> seed) {
  if (seed) scenario.header.seed = *seed;
  AcceptanceResult result = RunAcceptance(scenario);
  JobOutput out;
  out.name = scenario.header.name;
  out.procedure = "gyro-acceptance";
  out.seed = scenario.header.seed;
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}: six-position rate, tumble, rate-table, drift-run "
      "and servo tests of one gyro, dynamic tests of a rate gyro\n\n{}",
      scenario.site.latitude_rad * 180.0 / 3.14159265358979323846, scenario.header.seed,
      AcceptanceTable(result));
  nlohmann::json verdicts = nlohmann::json::array();
  for (const auto& v : result.verdicts) {
    verdicts.push_back({{"figure", v.figure->name},
                        {"value", v.figure->value},
                        {"unit", v.figure->unit},
                        {"min", v.limit.low ? nlohmann::json(*v.limit.low) : nlohmann::json()},
                        {"max", v.limit.high ? nlohmann::json(*v.limit.high) : nlohmann::json()},
                        {"pass", v.pass}});
  }
  out.details["acceptance"] = {{"pass", result.pass()}, {"limits", verdicts}};
  out.figures = std::move(result.figures);
  out.record = std::move(result.six_position_record);
  return out;
}

JobOutput RunAcceptanceJob(std::string_view text, const std::string& source,
                           std::optional<std::uint64_t> seed) {
  return AcceptanceOutput(ParseAcceptanceScenario(text, source), seed);
}

}  // namespace gyrolab::io
