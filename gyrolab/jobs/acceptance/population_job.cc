#include "gyrolab/jobs/acceptance/population_job.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/model_equation_gyro.h"
#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/records/six_position.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

double DegPerH(double rad_per_s) { return (rad_per_s * u::rad_per_s).in(u::deg_per_h); }

// One drift run of `duration_s` in handbook position `position`, samples `sample_s` means.
procedures::Procedure DriftRun(int position, double duration_s, double sample_s) {
  procedures::Procedure p{"drift-run", {}};
  const std::string label = "position " + std::to_string(position);
  p.steps.push_back(
      {label, position, procedures::MoveTo{records::SixPositionOrientation(position)}});
  p.steps.push_back({"settle", position, procedures::Dwell{1.0}});
  p.steps.push_back({"one-hour run", position, procedures::Record{duration_s, sample_s}});
  return p;
}

double Mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double SampleSigmaOrZero(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
double Spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// The lot mean of `values` with its standard error, and the lot mean of `truth`.
Figure LotMean(const std::string& name, const std::vector<double>& values,
               const std::vector<double>& truth, const std::string& description) {
  Figure f{name,         Mean(values),
           "deg/h",      SampleSigmaOrZero(values) / std::sqrt(static_cast<double>(values.size())),
           std::nullopt, description};
  if (!truth.empty()) f.truth = Mean(truth);
  return f;
}

}  // namespace

void PopulationScenario::Validate() const {
  nominal.Validate();
  tolerances.Validate();
  stand.Validate();
  six_position.Validate();
  Require(gyros >= 2 && gyros <= 100000, "population gyros", "must be between 2 and 100000");
  Require(days >= 2 && days <= 1000, "population days", "must be between 2 and 1000");
  Require(short_term_sample_s > 0 && short_term_run_s >= 2 * short_term_sample_s &&
              std::isfinite(short_term_run_s),
          "population short-term run", "needs a sample time > 0 and at least two samples");
  const double samples = short_term_run_s / short_term_sample_s;
  Require(std::fabs(samples - std::round(samples)) < 1e-9, "population short_term_run",
          "must be a whole number of short-term samples");
}

PopulationScenario DefaultPopulationScenario() {
  PopulationScenario s;
  s.nominal = instruments::NavigationGradeFloatedGyro();
  s.nominal.angle_random_walk = (0.0002 * u::deg_per_sqrt_h).si();
  s.nominal.markov_sigma = 0.0;
  s.nominal.noise_period_s = 0.1;
  s.stand.site = scenario::LabSite();
  auto& t = s.tolerances;
  t.fixed_drift = (0.3 * u::deg_per_h).si();
  t.mass_unbalance_ia = (0.5 * u::deg_per_h_per_g).si();
  t.mass_unbalance_sa = (0.5 * u::deg_per_h_per_g).si();
  t.torquer_scale_factor_relative = 1e-3;
  t.angle_random_walk_log_sigma = 0.6;
  t.restart_fixed_drift = (0.005 * u::deg_per_h).si();
  t.restart_mass_unbalance_ia = (0.006 * u::deg_per_h_per_g).si();
  t.restart_mass_unbalance_sa = (0.006 * u::deg_per_h_per_g).si();
  s.six_position.settle_s = 1.0;
  s.six_position.record_s = 60.0;
  s.six_position.sample_rate_hz = 1.0;
  return s;
}

PopulationResult RunPopulation(const PopulationScenario& scenario) {
  scenario.Validate();
  const std::uint64_t seed = scenario.header.seed;
  const double g = scenario.stand.site.LocalGravity();
  procedures::RunOptions run;
  run.simulator.step_ns = SecondsToNs(scenario.nominal.noise_period_s);
  run.truth = {{"random_drift", 0, "true_random_drift"}};
  const procedures::Procedure six_position = procedures::SixPositionRateTest(scenario.six_position);
  const procedures::Procedure iav =
      DriftRun(3, scenario.short_term_run_s, scenario.short_term_sample_s);
  const procedures::Procedure oav =
      DriftRun(5, scenario.short_term_run_s, scenario.short_term_sample_s);
  const TimeNs rate_test_period = SecondsToNs(1.0 / scenario.six_position.sample_rate_hz);
  const TimeNs drift_period = SecondsToNs(scenario.short_term_sample_s);

  PopulationResult result;
  for (int i = 0; i < scenario.gyros; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    RandomStream lot(seed, "lot/gyro/" + std::to_string(i));
    const instruments::FloatedGyroParameters as_built =
        instruments::DrawGyro(scenario.nominal, scenario.tolerances, lot);
    GyroOfLot gyro;
    for (int d = 0; d < scenario.days; ++d) {
      const instruments::FloatedGyroParameters today =
          instruments::ColdRestart(as_built, scenario.tolerances, lot);
      const auto model = instruments::BuildModelEquationGyro(today, "gyro");
      run.seed = DeriveSeed(DeriveSeed(seed, index), static_cast<std::uint64_t>(d));
      const lab::TestRig rig =
          lab::MountOnTestStand(model, scenario.stand, {{"torquer_current", rate_test_period}});
      const records::TestRecord record = procedures::Run(six_position, rig, run);
      const reduction::SixPositionRateResult reduced = reduction::ReduceSixPositionRateTest(record);
      gyro.mu_ia.push_back(DegPerH(reduced.MU_IA.value));
      gyro.mu_sa.push_back(DegPerH(reduced.MU_SA.value));
      gyro.restraint.push_back(
          DegPerH((reduced.R_OAV.value + reduced.R_SAV.value + reduced.R_IAV.value) / 3.0));
      gyro.true_mu_ia.push_back(DegPerH(today.mass_unbalance_ia * g));
      gyro.true_mu_sa.push_back(DegPerH(today.mass_unbalance_sa * g));
      gyro.true_restraint.push_back(DegPerH(today.fixed_drift));
      if (d != 0) continue;
      // Day one: the one-hour runs, drift rate = K·i with this day's K (constant earth rate
      // and g-terms drop out of σ).
      const lab::TestRig drift_rig =
          lab::MountOnTestStand(model, scenario.stand, {{"torquer_current", drift_period}});
      for (const auto* procedure : {&iav, &oav}) {
        procedures::RunOptions drift_run = run;  // fresh noise for each run
        drift_run.seed = DeriveSeed(run.seed, procedure == &iav ? 1u : 2u);
        const records::TestRecord drift = procedures::Run(*procedure, drift_rig, drift_run);
        std::vector<double> rate = drift.Readout("torquer_current").values;
        for (double& x : rate) x *= reduced.K.value;
        const double sigma =
            DegPerH(reduction::drift::DescribeDrift(rate, scenario.short_term_sample_s).sigma);
        (procedure == &iav ? gyro.short_term_iav : gyro.short_term_oav) = sigma;
      }
      // White rate noise N: the σ of τ-means is N/√τ (IEEE Std 952 C.1).
      gyro.true_short_term =
          DegPerH(today.angle_random_walk / std::sqrt(scenario.short_term_sample_s));
    }
    result.gyros.push_back(std::move(gyro));
  }

  // Lot tables and figures.
  std::vector<double> iav_sigma, oav_sigma, true_sigma;
  std::vector<double> spread[3], true_spread[3], sigma[3], true_sigma_days[3], first_day[3],
      true_first_day[3];
  for (const GyroOfLot& gyro : result.gyros) {
    iav_sigma.push_back(gyro.short_term_iav);
    oav_sigma.push_back(gyro.short_term_oav);
    true_sigma.push_back(gyro.true_short_term);
    const std::vector<double>* measured[3] = {&gyro.mu_ia, &gyro.mu_sa, &gyro.restraint};
    const std::vector<double>* truth[3] = {&gyro.true_mu_ia, &gyro.true_mu_sa,
                                           &gyro.true_restraint};
    for (int q = 0; q < 3; ++q) {
      spread[q].push_back(Spread(*measured[q]));
      true_spread[q].push_back(Spread(*truth[q]));
      sigma[q].push_back(SampleSigmaOrZero(*measured[q]));
      true_sigma_days[q].push_back(SampleSigmaOrZero(*truth[q]));
      first_day[q].push_back(measured[q]->front());
      true_first_day[q].push_back(truth[q]->front());
    }
  }
  const double resolution = scenario.class_resolution_deg_per_h;
  auto& dist = result.distributions;
  dist.push_back(reduction::Distribute(oav_sigma, scenario.short_term_edges_deg_per_h, resolution,
                                       "short-term random drift σ of a one-hour run, OA vertical",
                                       "deg/h"));
  dist.push_back(reduction::Distribute(iav_sigma, scenario.short_term_edges_deg_per_h, resolution,
                                       "short-term random drift σ of a one-hour run, IA vertical",
                                       "deg/h"));
  const char* names[3] = {"mass unbalance along IA (SAV)", "mass unbalance along SA (IAV)",
                          "restraints"};
  for (int q = 0; q < 3; ++q) {
    dist.push_back(reduction::Distribute(spread[q], scenario.day_to_day_edges_deg_per_h, resolution,
                                         std::string("day-to-day maximum spread, ") + names[q],
                                         "deg/h"));
  }
  for (int q = 0; q < 3; ++q) {
    dist.push_back(reduction::Distribute(sigma[q], scenario.day_to_day_edges_deg_per_h, resolution,
                                         std::string("day-to-day standard deviation, ") + names[q],
                                         "deg/h"));
  }
  const bool white_only = scenario.nominal.markov_sigma == 0.0;
  Figures& f = result.figures;
  f.push_back(LotMean("lot_short_term_sigma_OAV", oav_sigma,
                      white_only ? true_sigma : std::vector<double>{},
                      "lot mean of the short-term σ, one-hour run, OA vertical"));
  f.push_back(LotMean("lot_short_term_sigma_IAV", iav_sigma,
                      white_only ? true_sigma : std::vector<double>{},
                      "lot mean of the short-term σ, one-hour run, IA vertical"));
  const char* keys[3] = {"MU_IA", "MU_SA", "R"};
  for (int q = 0; q < 3; ++q) {
    f.push_back(LotMean(std::string("lot_day_to_day_spread_") + keys[q], spread[q], true_spread[q],
                        std::string("lot mean of the day-to-day maximum spread, ") + names[q]));
  }
  for (int q = 0; q < 3; ++q) {
    f.push_back(LotMean(std::string("lot_day_to_day_sigma_") + keys[q], sigma[q],
                        true_sigma_days[q],
                        std::string("lot mean of the day-to-day σ, ") + names[q]));
  }
  for (int q = 0; q < 3; ++q) {
    const double n = static_cast<double>(first_day[q].size());
    const double s = SampleSigmaOrZero(first_day[q]);
    f.push_back({std::string("lot_sigma_") + keys[q], s, "deg/h", s / std::sqrt(2.0 * (n - 1.0)),
                 SampleSigmaOrZero(true_first_day[q]),
                 std::string("gyro-to-gyro σ on day one, ") + names[q]});
  }
  return result;
}

PopulationScenario ParsePopulationScenario(std::string_view text, const std::string& source) {
  return ParsePopulationScenario(scenario::ParseScenarioDocument(text, source));
}

PopulationScenario ParsePopulationScenario(const scenario::ScenarioDocument& doc) {
  const std::string& source = doc.source;
  PopulationScenario s = DefaultPopulationScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "gyro-population", s.header.name, s.header.seed, s.stand.site);
  scenario::ReadGyro(top.Table("gyro"), s.nominal);
  scenario::TomlTableReader t = top.Table("tolerances");
  if (t.present()) {
    auto& tol = s.tolerances;
    scenario::ReadSi(t, "fixed_drift_deg_per_h", u::deg_per_h, tol.fixed_drift,
                     scenario::Rule::kNonNegative);
    scenario::ReadSi(t, "mass_unbalance_ia_deg_per_h_per_g", u::deg_per_h_per_g,
                     tol.mass_unbalance_ia, scenario::Rule::kNonNegative);
    scenario::ReadSi(t, "mass_unbalance_sa_deg_per_h_per_g", u::deg_per_h_per_g,
                     tol.mass_unbalance_sa, scenario::Rule::kNonNegative);
    scenario::ReadSi(t, "torquer_scale_factor_ppm", u::ppm, tol.torquer_scale_factor_relative,
                     scenario::Rule::kNonNegative);
    if (auto v = t.Number("angle_random_walk_log_sigma", tol.angle_random_walk_log_sigma)) {
      if (*v < 0 || *v > 3) t.Fail("angle_random_walk_log_sigma", "must be between 0 and 3");
      tol.angle_random_walk_log_sigma = *v;
    }
    scenario::ReadSi(t, "restart_fixed_drift_deg_per_h", u::deg_per_h, tol.restart_fixed_drift,
                     scenario::Rule::kNonNegative);
    scenario::ReadSi(t, "restart_mass_unbalance_ia_deg_per_h_per_g", u::deg_per_h_per_g,
                     tol.restart_mass_unbalance_ia, scenario::Rule::kNonNegative);
    scenario::ReadSi(t, "restart_mass_unbalance_sa_deg_per_h_per_g", u::deg_per_h_per_g,
                     tol.restart_mass_unbalance_sa, scenario::Rule::kNonNegative);
    t.Finish();
  }
  scenario::TomlTableReader lot = top.Table("population");
  if (lot.present()) {
    if (auto v = lot.Integer("gyros", s.gyros)) {
      if (*v < 2 || *v > 100000) lot.Fail("gyros", "must be between 2 and 100000");
      s.gyros = static_cast<int>(*v);
    }
    if (auto v = lot.Integer("days", s.days)) {
      if (*v < 2 || *v > 1000) lot.Fail("days", "must be between 2 and 1000 cold restarts");
      s.days = static_cast<int>(*v);
    }
    if (auto v = lot.Number("short_term_run_h")) {
      if (*v <= 0) lot.Fail("short_term_run_h", "must be > 0 h");
      s.short_term_run_s = (*v * u::hour).si();
    }
    scenario::ReadSi(lot, "short_term_sample_s", u::s, s.short_term_sample_s,
                     scenario::Rule::kPositive);
    if (auto v = lot.NumberArray("short_term_edges_deg_per_h", s.short_term_edges_deg_per_h))
      s.short_term_edges_deg_per_h = *v;
    if (auto v = lot.NumberArray("day_to_day_edges_deg_per_h", s.day_to_day_edges_deg_per_h))
      s.day_to_day_edges_deg_per_h = *v;
    if (auto v = lot.Number("class_resolution_deg_per_h", s.class_resolution_deg_per_h)) {
      if (*v <= 0) lot.Fail("class_resolution_deg_per_h", "must be > 0");
      s.class_resolution_deg_per_h = *v;
    }
    lot.Finish();
  }
  scenario::TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    if (auto v = procedure.Number("settle_s", s.six_position.settle_s))
      s.six_position.settle_s = *v;
    if (auto v = procedure.Number("record_s", s.six_position.record_s))
      s.six_position.record_s = *v;
    if (auto v = procedure.Number("sample_rate_hz", s.six_position.sample_rate_hz))
      s.six_position.sample_rate_hz = *v;
    procedure.Finish();
  }
  top.Finish();
  try {
    s.Validate();
    // The class edges are checked by a trial distribution.
    (void)reduction::Distribute({}, s.short_term_edges_deg_per_h, s.class_resolution_deg_per_h,
                                "short-term", "deg/h");
    (void)reduction::Distribute({}, s.day_to_day_edges_deg_per_h, s.class_resolution_deg_per_h,
                                "day-to-day", "deg/h");
  } catch (const ParameterError& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return s;
}

JobOutput RunPopulationJob(const scenario::ScenarioDocument& doc,
                           std::optional<std::uint64_t> seed) {
  PopulationScenario scenario = ParsePopulationScenario(doc);
  if (seed) scenario.header.seed = *seed;
  PopulationResult result = RunPopulation(scenario);
  JobOutput out = StartJobOutput(scenario.header.name, "gyro-population", scenario.header.seed);
  out.figures = std::move(result.figures);
  out.summary = fmt::format(
      "{} gyros × {} days (cold restarts), six-position rate test each day, one-hour runs IA "
      "and OA vertical; seed {}\n\n{}",
      scenario.gyros, scenario.days, scenario.header.seed,
      reduction::FrequencyTable(result.distributions));
  nlohmann::json tables = nlohmann::json::array();
  for (const auto& d : result.distributions) {
    nlohmann::json classes = nlohmann::json::array();
    for (const auto& c : d.classes) classes.push_back({{"class", c.label}, {"gyros", c.count}});
    tables.push_back({{"quantity", d.quantity}, {"unit", d.unit}, {"classes", classes}});
  }
  out.details["frequency_distribution"] = tables;
  if (scenario.nominal.markov_sigma != 0.0) {
    out.notes.push_back(
        "short-term σ figures carry no truth: the Gauss-Markov drift's share of a one-hour σ "
        "depends on the run's own mean removal");
  }
  return out;
}

}  // namespace gyrolab::jobs
