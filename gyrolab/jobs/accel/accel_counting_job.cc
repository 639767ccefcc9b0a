#include "gyrolab/jobs/accel/accel_counting_job.h"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/scenario/accel_dividing_head.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using instruments::CountingAccelType;

records::TestRecord Simulate(const AccelCountingScenario& s) {
  const lab::TestRig rig = lab::Mount(
      instruments::BuildCountingAccel(s.accelerometer, "accel"),
      std::make_shared<lab::DividingHead>(
          "head", scenario::AccelDividingHead(
                      s.site, s.head,
                      s.tilt_about_pa ? scenario::AccelHeadAxis::kPa : scenario::AccelHeadAxis::kHa,
                      false)),
      s.site);
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"count", 0, "count"}, {"head_angle", 0, "head_angle_rad"}};
  run.truth = {{"ia_noise", 0, "true_ia_noise_mps2"}};
  records::TestRecord record = procedures::Run(procedures::AccelLinearityTest(s.test), rig, run);
  record.source = "simulation";
  return record;
}

ra::CountingOptions Options(const AccelCountingScenario& s) {
  ra::CountingOptions o;
  o.kind = AccelCountingKind(s.accelerometer);
  o.encoder_quantum_rad = s.accelerometer.EncoderQuantum();
  if (o.kind == ra::CountingKind::kPulse)
    o.nominal_pulse_weight = s.accelerometer.pulse.pulse_weight;
  return o;
}

}  // namespace

ra::CountingKind AccelCountingKind(const instruments::CountingAccelParameters& p) {
  switch (p.type) {
    case CountingAccelType::kVibratingString:
      return ra::CountingKind::kVsa;
    case CountingAccelType::kPiga:
      return ra::CountingKind::kPiga;
    case CountingAccelType::kPulseRebalanced:
      break;
  }
  return ra::CountingKind::kPulse;
}

ra::CountingResult ReduceAccelCountingRecord(const records::TestRecord& record,
                                             const AccelCountingScenario& s) {
  ra::CountingRecordOptions ro;
  ro.batches = s.batches;
  std::vector<ra::CountingDwell> dwells =
      ra::CountingDwellsFromRecord(record, record.site.LocalGravity(), s.tilt_about_pa, ro);
  const ra::CountingOptions o = Options(s);
  // The PIGA's gimbal also turns at −ω_IA: add it back (known from the site and the head).
  if (o.kind == ra::CountingKind::kPiga) {
    for (ra::CountingDwell& d : dwells) {
      d.known_rate =
          ra::EarthRateAboutIa(record.site.latitude_rad, d.angle_rad) / o.encoder_quantum_rad;
    }
  }
  return ra::ReduceCounting(dwells, o);
}

ra::CountingResult AccelCountingTruth(const AccelCountingScenario& s) {
  const instruments::CountingClosedForm c = instruments::CountingAccelClosedForm(s.accelerometer);
  const ra::CountingOptions o = Options(s);
  ra::CountingResult t;
  t.kind = o.kind;
  t.encoder_quantum_rad = o.encoder_quantum_rad;
  t.nominal_pulse_weight = o.nominal_pulse_weight;
  t.K0 = {c.k0, 0.0};
  t.K1 = {c.k1, 0.0};
  t.K2 = {c.k2, 0.0};
  t.K3 = {c.k3, 0.0};
  return t;
}

AccelCountingJobResult RunAccelCountingJob(const AccelCountingScenario& s) {
  AccelCountingJobResult result;
  const instruments::CountingAccelParameters& p = s.accelerometer;
  const double g = s.site.LocalGravity();
  if (p.type == CountingAccelType::kPulseRebalanced && p.pulse.Sensed(g) > p.pulse.Capacity()) {
    throw ParameterError(fmt::format(
        "[accelerometer]: 1 g exceeds the pulse loop's capacity w f_c = {:.3g} g: raise "
        "clock_hz or pulse_weight_cm_per_s",
        p.pulse.Capacity() / units::g0.si()));
  }
  result.record = Simulate(s);
  result.reduction = ReduceAccelCountingRecord(result.record, s);
  Figures figures = result.reduction.ToFigures();
  // Truth from the closed forms; linearity and χ² are properties of this record, not of the
  // instrument.
  CopyTruthsByName(figures, AccelCountingTruth(s).ToFigures(), {"linearity", "chi2_per_dof"});
  AppendPrefixed(result.figures, figures, "counting");
  AppendPrefixedNotes(result.notes, result.reduction.quality_flags, "counting");
  if (p.type == CountingAccelType::kPiga) {
    result.notes.push_back(
        "counting: the earth rate about IA (Ω cos(α − L)) is added back to each dwell's gimbal "
        "rate before the fit");
  }
  return result;
}

JobOutput RunAccelCountingScenario(const scenario::ScenarioDocument& doc,
                                   std::optional<std::uint64_t> seed) {
  AccelCountingScenario scenario = ParseAccelCountingScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelCountingJobResult result = RunAccelCountingJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}: multi-point tilt of a {} ({}) at {} dial angles, "
      "{:g} s dwells, tilt about {}",
      units::DegreesFromRadians(scenario.site.latitude_rad), scenario.seed,
      scenario.accelerometer.name, instruments::CountingAccelTypeName(scenario.accelerometer.type),
      scenario.test.Angles().size(), scenario.test.record_s, scenario.tilt_about_pa ? "PA" : "HA");
  out.details["accelerometer_type"] =
      instruments::CountingAccelTypeName(scenario.accelerometer.type);
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
