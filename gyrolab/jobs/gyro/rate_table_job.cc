#include "gyrolab/jobs/gyro/rate_table_job.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/instruments/gyro/error_mechanisms.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

// Steady-state capture current for a sensed rate ω (rad/s): i + k3 i³ = ω/K, clipped at i_max.
double SteadyCurrent(const instruments::FloatedGyroParameters& g, double rate) {
  const double target = rate / g.RateScaleFactor();
  const double k3 = g.torquer_cubic_nonlinearity;
  double i = target;
  for (int k = 0; k < 60; ++k) {
    const double step = (i + k3 * i * i * i - target) / (1.0 + 3.0 * k3 * i * i);
    i -= step;
    if (std::fabs(step) <= 1e-17 * std::max(1.0, std::fabs(i))) break;
  }
  if (g.current_limit > 0) i = std::clamp(i, -g.current_limit, g.current_limit);
  return i;
}

const records::Channel& Truth(const records::TestRecord& r, const std::string& name) {
  for (const auto& c : r.truth)
    if (c.quantity == name) return c;
  throw InputError("rate-table job: truth channel '" + name + "' missing");
}

// Pivot stiction, quasi-statically: the indicated rate K(i + k3 i³) is a play operator of
// half-width w = M_s/H on the sensed rate (docs/gyro/rate-table-tests.md). The large ladder steps
// overshoot the band (the loop's ≈ 0.1 % overshoot of a 25 °/h step exceeds 2w), leaving the
// float at rest anywhere inside it, so each threshold/resolution series starts the operator
// from the float's observed rest point (its first recorded current); its small steps
// (overshoot ≪ w) then follow the operator. Other samples keep the stiction-free current.
void ApplyStiction(const RateTableScenario& s, const records::TestRecord& record,
                   const std::vector<double>& sensed, records::Channel& ideal) {
  const auto& g = s.gyro;
  const double half_width = g.mechanisms.stiction_torque / g.AngularMomentum();
  const std::vector<double>* measured = nullptr;
  for (const auto& c : record.readouts)
    if (c.quantity == s.reduction.current_channel) measured = &c.values;
  int series = 0;
  double indicated = 0.0;
  for (const auto& segment : record.segments) {
    const int code = segment.position / reduction::kRateTableSeriesStride;
    const bool steps = code == static_cast<int>(reduction::RateTableSeries::kThreshold) ||
                       code == static_cast<int>(reduction::RateTableSeries::kResolution);
    if (!steps) {
      series = 0;
      continue;
    }
    if (code != series && segment.end > segment.begin) {
      const double i0 = (*measured)[segment.begin];
      indicated = g.RateScaleFactor() * (i0 + g.torquer_cubic_nonlinearity * i0 * i0 * i0);
      series = code;
    }
    for (std::size_t k = segment.begin; k < segment.end; ++k) {
      indicated = instruments::StictionIndicatedRate(indicated, sensed[k], half_width);
      ideal.values[k] = SteadyCurrent(g, indicated);
    }
  }
}

void AttachTruth(const RateTableScenario& s, const records::TestRecord& record, Figures& figures) {
  const auto& g = s.gyro;
  records::TestRecord ideal = record;
  const auto& w = Truth(record, "true_input_rate").values;
  const auto& ai = Truth(record, "true_specific_force_ia").values;
  const auto& as = Truth(record, "true_specific_force_sa").values;
  std::vector<double> sensed(w.size());
  for (std::size_t k = 0; k < w.size(); ++k)
    sensed[k] = w[k] + g.fixed_drift - g.mass_unbalance_sa * ai[k] + g.mass_unbalance_ia * as[k] +
                g.anisoelastic * ai[k] * as[k];
  for (auto& channel : ideal.readouts) {
    if (channel.quantity != s.reduction.current_channel) continue;
    for (std::size_t k = 0; k < channel.values.size(); ++k)
      channel.values[k] = SteadyCurrent(g, sensed[k]);
    if (g.mechanisms.StictionActive()) ApplyStiction(s, record, sensed, channel);
  }
  // Threshold and resolution: the ideal record reduced by the same rule. A step that only
  // moves the float from one edge of the band to the other gives exactly half its expected
  // output (the before and after baselines differ by it): counted passed (the rule is ≥ 50 %),
  // with a margin against rounding. The ladder figures' truth is the stiction-free gyro's
  // (each ladder point rests within ±w of it).
  reduction::RateTableOptions ideal_options = s.reduction;
  ideal_options.threshold_fraction -= 1e-6;
  const Figures truth = reduction::ReduceRateTableTest(ideal, ideal_options).ToFigures();
  const double dph = u::deg_per_h.si();
  CopyTruthsByName(figures, truth, {"input_limit_CCW", "input_limit_CW"});
  SetTruth(figures, "input_limit_CCW", CaptureRange(s, +1) / dph);
  SetTruth(figures, "input_limit_CW", CaptureRange(s, -1) / dph);
}

bool AlongDirectionCode(const Eigen::Vector3d& v) {
  int ones = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(std::fabs(v[k]) - 1.0) < 1e-12)
      ++ones;
    else if (std::fabs(v[k]) > 1e-12)
      return false;
  }
  return ones == 1;
}

}  // namespace

RateTableJobResult RunRateTableJob(const RateTableScenario& scenario) {
  CheckCaptureRange(scenario);
  const auto gyro = instruments::BuildCapturedFloatedGyro(scenario.gyro, "gyro");
  const auto table = std::make_shared<lab::RateTable>("table", scenario.table);
  const TimeNs sample_period = SecondsToNs(1.0 / scenario.procedure.sample_rate_hz);
  const lab::TestRig rig =
      lab::Mount(gyro, table, scenario.table.site, {{"torquer_current", sample_period}});
  procedures::RunOptions run;
  run.simulator = scenario.simulator;
  run.seed = scenario.seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"},
                  {"table_rate", 0, scenario.reduction.rate_channel}};
  run.truth = {{"case_rate", 0, "true_input_rate"},
               {"case_specific_force", 0, "true_specific_force_ia"},
               {"case_specific_force", 2, "true_specific_force_sa"},
               {"random_drift", 0, "true_random_drift"}};
  procedures::RateTableTestOptions procedure = scenario.procedure;
  procedure.rate_input = lab::RateTable::kRateCommand;
  RateTableJobResult result;
  result.record = procedures::Run(procedures::RateTableTest(procedure), rig, run);
  procedures::SetTableOrientation(scenario.table.geometry, result.record);
  result.record.source = "simulation";
  result.reduction = reduction::ReduceRateTableTest(result.record, scenario.reduction);
  result.figures = result.reduction.ToFigures();
  AttachTruth(scenario, result.record, result.figures);
  return result;
}

JobOutput RunRateTableScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed) {
  RateTableScenario scenario = ParseRateTableScenario(doc);
  if (seed) scenario.seed = *seed;
  RateTableJobResult result = RunRateTableJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, result.record.procedure, scenario.seed);
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  if (scenario.gyro.mechanisms.StictionActive() &&
      (scenario.gyro.angle_random_walk > 0 || scenario.gyro.markov_sigma > 0)) {
    out.notes.push_back(
        "the random drift dithers the pivot stiction: the threshold and resolution truths are "
        "those of the noise-free gyro");
  }
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, {} samples in {} rate steps, full scale {:.6g} °/h",
      (scenario.table.site.latitude_rad * u::rad).in(u::deg), scenario.seed,
      result.record.time_s.size(), result.record.segments.size(),
      result.reduction.full_scale / u::deg_per_h.si());
  out.details = RateTableDetails(result.reduction);
  const auto& geometry = scenario.table.geometry;
  if (AlongDirectionCode(geometry.NominalIaNed()) && AlongDirectionCode(geometry.NominalOaNed())) {
    out.record = std::move(result.record);
  } else {
    out.notes.push_back(
        "record.csv not written: the table axis is not along N/E/S/W/Up/Down, which the record "
        "CSV cannot hold");
  }
  return out;
}

nlohmann::json RateTableDetails(const reduction::RateTableResult& r) {
  const double dph = u::deg_per_h.si();
  nlohmann::json d = nlohmann::json::object();
  nlohmann::json ladder = nlohmann::json::array();
  for (const auto& p : r.ladder) {
    ladder.push_back({{"position", p.position},
                      {"table_rate_deg_per_h", p.table_rate / dph},
                      {"input_rate_deg_per_h", p.input_rate / dph},
                      {"current_mA", p.current / u::mA.si()},
                      {"residual_deg_per_h", p.residual / dph},
                      {"residual_ppm_fs", 1e6 * p.residual / r.full_scale}});
  }
  d["ladder"] = ladder;
  auto steps = [&](const std::vector<reduction::RateTableStep>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& s : v)
      a.push_back({{"position", s.position},
                   {"baseline_deg_per_h", s.baseline_rate / dph},
                   {"step_deg_per_h", s.step / dph},
                   {"ratio", s.ratio},
                   {"ratio_sigma", s.ratio_sigma},
                   {"passed", s.passed}});
    return a;
  };
  d["threshold_steps"] = steps(r.threshold_steps);
  d["resolution_steps"] = steps(r.resolution_steps);
  nlohmann::json limits = nlohmann::json::array();
  for (const auto& l : r.limits) {
    nlohmann::json j = {{"direction", l.sign > 0 ? "CCW" : "CW"}};
    j["held_deg_per_h"] = l.held ? nlohmann::json(*l.held / dph) : nlohmann::json(nullptr);
    j["first_failed_deg_per_h"] =
        l.first_failed ? nlohmann::json(*l.first_failed / dph) : nlohmann::json(nullptr);
    limits.push_back(j);
  }
  d["input_limits"] = limits;
  return d;
}

}  // namespace gyrolab::jobs
