#include "gyrolab/jobs/gyro/drift_run_job.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <Eigen/Geometry>  // cross()

#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/instruments/gyro/model_equation_sampler.h"
#include "gyrolab/jobs/truth.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

// Case-axis inputs of the fixed stand: earth rate and specific force −g resolved on IA, OA, SA.
void StandInputs(const DriftRunScenario& s, Eigen::Vector3d& w_c, Eigen::Vector3d& f_c) {
  const Eigen::Vector3d sa = s.ia_n.cross(s.oa_n);
  const Eigen::Vector3d w_n = earth::EarthRateNed(s.site.latitude_rad);
  const Eigen::Vector3d f_n(0.0, 0.0, -s.site.LocalGravity());
  w_c = {s.ia_n.dot(w_n), s.oa_n.dot(w_n), sa.dot(w_n)};
  f_c = {s.ia_n.dot(f_n), s.oa_n.dot(f_n), sa.dot(f_n)};
}

double SampleSigma(const std::vector<double>& x) {
  if (x.size() < 2) return std::nan("");
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

}  // namespace

double ExpectedReadingSigma(const instruments::FloatedGyroParameters& g, double tau) {
  const double n = g.angle_random_walk, sm = g.markov_sigma, tc = g.markov_correlation_time;
  const double r = tau / tc;
  return std::sqrt(n * n / tau + 2 * sm * sm * (r - 1 + std::exp(-r)) / (r * r));
}

records::TestRecord SimulateDriftRuns(const DriftRunScenario& s, std::vector<double>& bias) {
  Eigen::Vector3d w_c, f_c;
  StandInputs(s, w_c, f_c);
  const double dt = 1.0 / s.sample_rate_hz;
  const auto n = static_cast<std::size_t>(std::llround(s.run_s * s.sample_rate_hz));
  records::TestRecord record;
  record.procedure = "drift-run";
  record.site = s.site;
  record.source = "simulation";
  const std::size_t total = n * static_cast<std::size_t>(s.runs);
  record.time_s.resize(total);
  records::Channel current{"torquer_current", std::vector<double>(total)};
  constexpr std::size_t kChunk = 1 << 14;
  const std::vector<double> w(kChunk, w_c[0]), ai(kChunk, f_c[0]), as(kChunk, f_c[2]);
  bias.clear();
  for (int run = 0; run < s.runs; ++run) {
    instruments::ModelEquationSampler sampler(s.gyro, dt, s.seed,
                                              "gyro/turn_on_" + std::to_string(run + 1));
    bias.push_back(sampler.turn_on_bias());
    const std::size_t begin = n * static_cast<std::size_t>(run);
    const double t0 = run * s.restart_interval_s;
    for (std::size_t k = 0; k < n; ++k) record.time_s[begin + k] = t0 + static_cast<double>(k) * dt;
    for (std::size_t k = 0; k < n; k += kChunk) {
      const std::size_t m = std::min(kChunk, n - k);
      sampler.Sample(std::span(w).first(m), std::span(ai).first(m), std::span(as).first(m),
                     std::span(current.values).subspan(begin + k, m));
    }
    records::Segment seg;
    seg.label = fmt::format("run {} (turn-on {})", run + 1, run + 1);
    seg.position = run + 1;
    seg.begin = begin;
    seg.end = begin + n;
    seg.orientation.ia_n = s.ia_n;
    seg.orientation.oa_n = s.oa_n;
    record.segments.push_back(seg);
  }
  record.readouts.push_back(std::move(current));
  return record;
}

DriftRunJobResult RunDriftRunJob(const DriftRunScenario& s) {
  DriftRunJobResult out;
  out.record = SimulateDriftRuns(s, out.turn_on_bias);
  Eigen::Vector3d w_c, f_c;
  StandInputs(s, w_c, f_c);
  reduction::DriftRunOptions options;
  options.rate_scale_factor = s.gyro.RateScaleFactor();
  options.reference_rate = w_c[0];
  options.averaging_s = s.averaging_s;
  options.fit_noise = s.fit_noise;
  out.reduction = reduction::ReduceDriftRun(out.record, options);
  out.figures = out.reduction.figures;
  // Truth: the systematic drift at the stand position plus the run's turn-on bias.
  const double dph = u::deg_per_h.si();
  const double systematic = instruments::SystematicDrift(s.gyro, f_c[0], f_c[2]);
  SetTruth(out.figures, "drift_mean", (systematic + out.turn_on_bias.front()) / dph);
  SetTruth(out.figures, "integrated_drift_rate", (systematic + out.turn_on_bias.front()) / dph);
  const double sigma = ExpectedReadingSigma(s.gyro, s.averaging_s) / dph;
  SetTruth(out.figures, "drift_sigma", sigma);
  SetTruth(out.figures, "short_term_sigma", sigma);
  SetTruth(out.figures, "long_term_sigma", sigma);
  SetTruth(out.figures, "within_1sigma", 68.2689);
  if (s.runs >= 2) {
    SetTruth(out.figures, "day_to_day_sigma", SampleSigma(out.turn_on_bias) / dph);
    double change = 0;
    for (std::size_t k = 1; k < out.turn_on_bias.size(); ++k)
      change = std::max(change, std::fabs(out.turn_on_bias[k] - out.turn_on_bias[k - 1]));
    SetTruth(out.figures, "day_to_day_max_change", change / dph);
  }
  SetTruth(out.figures, "angle_random_walk", s.gyro.angle_random_walk / u::deg_per_sqrt_h.si());
  SetTruth(out.figures, "markov_sigma", s.gyro.markov_sigma / dph);
  SetTruth(out.figures, "markov_correlation_time", s.gyro.markov_correlation_time);
  SetTruth(out.figures, "rate_random_walk", 0.0);
  SetTruth(out.figures, "rate_random_walk_upper_limit", 0.0);
  SetTruth(out.figures, "rate_random_walk_density", 0.0);
  SetTruth(out.figures, "rate_random_walk_discrete_sigma", 0.0);
  SetTruth(out.figures, "markov_sigma_upper_limit", s.gyro.markov_sigma / dph);
  SetTruth(out.figures, "angle_random_walk_upper_limit",
           s.gyro.angle_random_walk / u::deg_per_sqrt_h.si());
  SetTruth(out.figures, "angle_random_walk_density", s.gyro.angle_random_walk);  // rad/s/√Hz
  SetTruth(out.figures, "angle_random_walk_discrete_sigma",
           s.gyro.angle_random_walk * std::sqrt(s.sample_rate_hz));  // rad/s
  return out;
}

JobOutput RunDriftRunScenario(const scenario::ScenarioDocument& doc,
                              std::optional<std::uint64_t> seed) {
  DriftRunScenario scenario = ParseDriftRunScenario(doc);
  if (seed) scenario.seed = *seed;
  DriftRunJobResult result = RunDriftRunJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, "drift-run", scenario.seed);
  out.figures = std::move(result.figures);
  out.notes = result.reduction.notes;
  out.summary = fmt::format("{} run(s) of {:.2f} h at {} Hz ({} samples), readings of {} s",
                            scenario.runs, scenario.run_s / 3600.0, scenario.sample_rate_hz,
                            result.record.time_s.size(), scenario.averaging_s);
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t k = 0; k < result.reduction.runs.size(); ++k) {
    const auto& r = result.reduction.runs[k];
    runs.push_back({{"label", r.label},
                    {"mean_deg_per_h", r.readings.mean / u::deg_per_h.si()},
                    {"sigma_deg_per_h", r.readings.sigma / u::deg_per_h.si()},
                    {"truth_turn_on_bias_deg_per_h", result.turn_on_bias[k] / u::deg_per_h.si()}});
  }
  out.details["runs"] = runs;
  if (scenario.keep_record) out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
