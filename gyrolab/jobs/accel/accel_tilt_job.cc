#include "gyrolab/jobs/accel/accel_tilt_job.h"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/accel_turn_on.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/accel/bias_stability.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"
#include "gyrolab/reduction/accel/hinge_axis.h"
#include "gyrolab/scenario/accel_dividing_head.h"

namespace gyrolab::jobs {
namespace {

namespace red = gyrolab::reduction;
using instruments::PendulousAccelParameters;

// One procedure on the accelerometer mounted on the head; `ideal`: no bias noise, no dial
// errors (the truth run).
records::TestRecord Simulate(const AccelTiltScenario& s, const PendulousAccelParameters& p,
                             scenario::AccelHeadAxis axis, const procedures::Procedure& procedure,
                             std::uint64_t seed, bool ideal) {
  const double meter_period_s = 1.0 / s.dial.sample_rate_hz;
  PendulousAccelParameters instrument = p;
  if (ideal) instrument.velocity_random_walk = instrument.markov_sigma = 0.0;
  const lab::TestRig rig =
      lab::Mount(instruments::BuildPendulousAccel(instrument, s.accelerometer.rung, "accel"),
                 std::make_shared<lab::DividingHead>(
                     "head", scenario::AccelDividingHead(s.site, s.head, axis, ideal)),
                 s.site, {{"torquer_current", SecondsToNs(meter_period_s)}});
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"}, {"head_angle", 0, "head_angle_rad"}};
  // An accelerometer's truth probe is its bias noise (the default probes a gyro's drift).
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  records::TestRecord record = procedures::Run(procedure, rig, run);
  record.source = ideal ? "simulation without noise" : "simulation";
  return record;
}

red::DialRecordOptions RecordOptions(const AccelTiltScenario& s) {
  red::DialRecordOptions o;
  o.batches = s.batches;
  // Samples at the loop's largest current are saturated (capture lost): refused.
  const double capacity = s.accelerometer.parameters.CurrentCapacity();
  o.current_limit_A = std::isfinite(capacity) ? capacity : 0.0;
  return o;
}

// Truth of each figure: the figure of the same name reduced from the truth run.
Figures WithTruth(Figures measured, const Figures& truth) {
  CopyTruthsByName(measured, truth);
  return measured;
}
// As WithTruth, for the figures named in `only` (the others are properties of the record).
Figures WithTruthOf(Figures measured, const Figures& truth,
                    std::initializer_list<std::string_view> only) {
  CopyTruthsOfNames(measured, truth, only);
  return measured;
}

struct FourPoint {
  red::FourPointTiltResult measured, truth;
  records::TestRecord record;
};

FourPoint RunFourPoint(const AccelTiltScenario& s, const PendulousAccelParameters& p,
                       std::uint64_t seed) {
  const scenario::AccelHeadAxis axis =
      s.tilt_about_pa ? scenario::AccelHeadAxis::kPa : scenario::AccelHeadAxis::kHa;
  const procedures::Procedure procedure = procedures::FourPointTiltTest(s.dial);
  FourPoint r;
  r.record = Simulate(s, p, axis, procedure, seed, false);
  r.measured = red::ReduceFourPointTilt(r.record, RecordOptions(s));
  r.truth = red::ReduceFourPointTilt(Simulate(s, p, axis, procedure, seed, true), RecordOptions(s));
  return r;
}

// The per-start figures of a day-to-day series: B1 and S with the start's truth.
Figures StartFigures(const red::FourPointTiltResult& measured,
                     const red::FourPointTiltResult& truth) {
  Figures out;
  for (const char* name : {"B1_ug", "S"}) {
    for (const Figure& f : WithTruth(measured.ToFigures(), truth.ToFigures())) {
      if (f.name == name) out.push_back(f);
    }
  }
  return out;
}

}  // namespace

bool AccelTiltJobResult::pass() const { return AllPass(verdicts); }

AccelTiltJobResult RunAccelTiltJob(const AccelTiltScenario& s) {
  AccelTiltJobResult result;
  std::uint64_t run_index = 0;
  auto next_seed = [&] { return DeriveSeed(s.seed, run_index++); };
  // Every cold start draws its turn-on bias and scale-factor error (accel_turn_on.h); the
  // first start carries the tilt, hinge, soak and continuous tests (one power-up).
  const std::uint64_t first_seed = next_seed();
  const PendulousAccelParameters p = instruments::ColdStart(s.accelerometer.parameters, first_seed);

  // Batch means see correlation shorter than a batch only: a Gauss-Markov bias wander slower
  // than that shifts whole positions and is not in the σ of the tilt figures.
  const double batch_s = s.dial.record_s / s.batches;
  if (p.markov_sigma > 0.0 && p.markov_correlation_time > batch_s) {
    result.notes.push_back(fmt::format(
        "bias wander (Gauss-Markov σ {:.3g} ug, τ {:.3g} s) is slower than a batch ({:.3g} s): "
        "the σ of the tilt and hinge figures does not include it; the day-to-day stability "
        "does",
        (p.markov_sigma * units::m_per_s2).in(units::ug), p.markov_correlation_time, batch_s));
  }
  FourPoint tilt = RunFourPoint(s, p, first_seed);
  AppendPrefixed(result.figures, WithTruth(tilt.measured.ToFigures(), tilt.truth.ToFigures()),
                 "tilt");
  AppendPrefixedNotes(result.notes, tilt.measured.quality_flags, "tilt");

  if (s.hinge) {
    const procedures::Procedure procedure = procedures::HingeAxisTest(s.dial);
    const std::uint64_t seed = next_seed();
    red::HingeAxisOptions options;
    options.record = RecordOptions(s);
    options.scale_factor = tilt.measured.scale_factor;
    const red::HingeAxisResult hinge = red::ReduceHingeAxis(
        Simulate(s, p, scenario::AccelHeadAxis::kIa, procedure, seed, false), options);
    options.scale_factor = tilt.truth.scale_factor;
    const red::HingeAxisResult truth = red::ReduceHingeAxis(
        Simulate(s, p, scenario::AccelHeadAxis::kIa, procedure, seed, true), options);
    AppendPrefixed(result.figures, WithTruth(hinge.ToFigures(), truth.ToFigures()), "hinge");
    AppendPrefixedNotes(result.notes, hinge.quality_flags, "hinge");
  }

  if (s.cold_starts >= 2) {
    // Each cold start draws a new turn-on bias and scale-factor error and restarts the bias
    // noise from a new seed. The truth of each start is its noise-free run (its own turn-on
    // draw), so the stabilities' truth is the scatter of the drawn turn-on errors.
    std::vector<red::TiltSession> sessions, truths;
    sessions.push_back({"start 1", 0.0, p.temperature, tilt.measured});
    truths.push_back({"start 1", 0.0, p.temperature, tilt.truth});
    for (int k = 1; k < s.cold_starts; ++k) {
      const std::uint64_t seed = next_seed();
      const FourPoint r =
          RunFourPoint(s, instruments::ColdStart(s.accelerometer.parameters, seed), seed);
      const std::string label = fmt::format("start {}", k + 1);
      sessions.push_back({label, 0.0, p.temperature, r.measured});
      truths.push_back({label, 0.0, p.temperature, r.truth});
    }
    const red::DayToDayStability d = red::ReduceDayToDay(sessions);
    AppendPrefixed(result.figures,
                   WithTruthOf(d.ToFigures(), red::ReduceDayToDay(truths).ToFigures(),
                               {"B1_mean", "B1_stability", "S_mean", "S_stability", "V_stability"}),
                   "day_to_day");
    for (std::size_t k = 0; k < sessions.size(); ++k) {
      AppendPrefixed(result.figures, StartFigures(sessions[k].tilt, truths[k].tilt),
                     fmt::format("day_to_day.start_{}", k + 1));
    }
    AppendPrefixedNotes(result.notes, d.quality_flags, "day to day");
  }

  if (!s.soak_temperatures_K.empty()) {
    std::vector<red::TiltSession> sessions, truths;
    for (double temperature : s.soak_temperatures_K) {
      PendulousAccelParameters soaked = p;
      soaked.temperature = temperature;
      const FourPoint r = RunFourPoint(s, soaked, next_seed());
      const std::string label = fmt::format("soak {:g} K", temperature);
      sessions.push_back({label, 0.0, temperature, r.measured});
      truths.push_back({label, 0.0, temperature, r.truth});
    }
    AppendPrefixed(result.figures,
                   WithTruth(red::ReduceTemperatureCoefficients(sessions).ToFigures(),
                             red::ReduceTemperatureCoefficients(truths).ToFigures()),
                   "temperature");
  }

  if (s.continuous_stretches >= 2) {
    procedures::ContinuousZeroOptions options;
    options.dial = s.dial;
    options.stretches = s.continuous_stretches;
    options.step_rad = s.step_rad;
    const procedures::Procedure procedure = procedures::ContinuousZeroRun(options);
    const scenario::AccelHeadAxis axis =
        s.tilt_about_pa ? scenario::AccelHeadAxis::kPa : scenario::AccelHeadAxis::kHa;
    const std::uint64_t seed = next_seed();
    const red::ContinuousZeroStability c =
        red::ReduceContinuousZero(Simulate(s, p, axis, procedure, seed, false),
                                  tilt.measured.scale_factor.value, RecordOptions(s));
    const red::ContinuousZeroStability truth =
        red::ReduceContinuousZero(Simulate(s, p, axis, procedure, seed, true),
                                  tilt.truth.scale_factor.value, RecordOptions(s));
    AppendPrefixed(result.figures, WithTruthOf(c.ToFigures(), truth.ToFigures(), {"V_cont_mean"}),
                   "continuous");
  }

  result.verdicts = JudgeLimits(result.figures, s.limits);
  result.tilt_record = std::move(tilt.record);
  return result;
}

namespace {

JobOutput Output(AccelTiltScenario scenario, std::optional<std::uint64_t> seed) {
  if (seed) scenario.seed = *seed;
  AccelTiltJobResult result = RunAccelTiltJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  const auto& p = scenario.accelerometer.parameters;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung {}: dividing-head tests of a pendulous "
      "accelerometer (S = {:.4f} mA/g), tilt about {}",
      units::DegreesFromRadians(scenario.site.latitude_rad), scenario.seed,
      scenario.accelerometer.rung, p.ScaleFactorMilliampPerG(),
      scenario.tilt_about_pa ? "PA" : "HA");
  if (scenario.procedure == "accel-acceptance") {
    out.summary += "\n\n" + VerdictTable(result.verdicts);
    out.details["acceptance"] = VerdictsJson(result.verdicts);
  }
  out.figures = std::move(result.figures);
  out.record = std::move(result.tilt_record);
  return out;
}

}  // namespace

JobOutput RunAccelTiltScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed) {
  return Output(ParseAccelTiltScenario(doc, false), seed);
}

JobOutput RunAccelAcceptanceScenario(const scenario::ScenarioDocument& doc,
                                     std::optional<std::uint64_t> seed) {
  return Output(ParseAccelTiltScenario(doc, true), seed);
}

}  // namespace gyrolab::jobs
