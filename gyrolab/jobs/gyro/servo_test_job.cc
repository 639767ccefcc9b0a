#include "gyrolab/jobs/gyro/servo_test_job.h"

#include <fmt/format.h>

#include "gyrolab/jobs/gyro/torquer_linearity_job.h"

#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/servo_rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

void AttachServoTestTruth(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                          const std::vector<double>& turn_on_bias_rad_per_s, Figures& figures) {
  const double g = site.LocalGravity();
  const double unit = (1.0 * u::deg_per_h).si();
  double bias = 0;
  for (double b : turn_on_bias_rad_per_s) bias += b;
  if (!turn_on_bias_rad_per_s.empty()) bias /= static_cast<double>(turn_on_bias_rad_per_s.size());
  // At rest Kθ = H(ω_ia + ω_d): the spring at θ = −V₀/K_p reads as a rate −Kθ/H in S.
  const double spring = gyro.float_spring * gyro.pickoff_null_offset /
                        (gyro.pickoff_gradient * gyro.AngularMomentum());
  for (Figure& f : figures) {
    if (f.name == "R_IAV" || f.name == "R_SAVN" || f.name == "R_SAVS") {
      f.truth = (gyro.fixed_drift + bias + spring) / unit;
    } else if (f.name == "MU_IA") {
      f.truth = gyro.mass_unbalance_ia * g / unit;
    } else if (f.name == "MU_SA") {
      f.truth = gyro.mass_unbalance_sa * g / unit;
    }
  }
}

ServoTestJobResult RunServoTestJob(const ServoTestScenario& scenario) {
  ServoTestJobResult result;
  procedures::ServoTestOptions options = scenario.procedure;
  RandomStream stream(scenario.seed, "servo_test/turn_on_bias");
  for (int s = 0; s < options.series; ++s) {
    result.turn_on_bias_rad_per_s.push_back(scenario.turn_on_bias_sigma * stream.Gaussian());
  }
  options.turn_on_bias_rad_per_s = result.turn_on_bias_rad_per_s;
  // Cover timings + 1 precise angles at the slowest rate, less a margin of 50 °/h·g of drift.
  const double margin =
      std::fabs(scenario.gyro.fixed_drift) + 4 * scenario.turn_on_bias_sigma +
      (std::fabs(scenario.gyro.mass_unbalance_ia) + std::fabs(scenario.gyro.mass_unbalance_sa)) *
          scenario.site.LocalGravity();
  options.record_s = procedures::ServoTestRecordTime(scenario.reduction.precise_angle_rad,
                                                     scenario.reduction.timings,
                                                     scenario.site.latitude_rad, margin) +
                     2.0 / options.sample_rate_hz;
  const lab::ServoTableParameters table = TunedServoTable(
      scenario.gyro, scenario.site, scenario.servo_bandwidth_hz, scenario.table_errors);
  const lab::TestRig rig = MountOnServoTable(scenario.gyro, table);
  result.record = procedures::Run(procedures::SixPositionServoTest(options), rig,
                                  ServoRunOptions(scenario.simulator, scenario.seed));
  result.record.source = "simulation";
  result.reduction = reduction::ReduceServoTest(result.record, scenario.reduction);
  result.figures = result.reduction.ToFigures();
  AttachServoTestTruth(scenario.gyro, scenario.site, result.turn_on_bias_rad_per_s, result.figures);
  return result;
}

}  // namespace gyrolab::jobs

namespace gyrolab::jobs {

JobOutput RunServoTestScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed) {
  ServoTestScenario scenario = ParseServoTestScenario(doc);
  if (seed) scenario.seed = *seed;
  ServoTestJobResult result = RunServoTestJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, result.record.procedure, scenario.seed);
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, {} series × 6 positions × {} timings through {:.6g}°",
      (scenario.site.latitude_rad * u::rad).in(u::deg), scenario.seed, scenario.procedure.series,
      scenario.reduction.timings, (scenario.reduction.precise_angle_rad * u::rad).in(u::deg));
  nlohmann::json biases = nlohmann::json::array();
  for (double b : result.turn_on_bias_rad_per_s) biases.push_back(b / u::deg_per_h.si());
  out.details["turn_on_bias_deg_per_h"] = biases;
  out.record = std::move(result.record);
  return out;
}

JobOutput RunTorquerLinearityScenario(const scenario::ScenarioDocument& doc,
                                      std::optional<std::uint64_t> seed) {
  TorquerLinearityScenario scenario = ParseTorquerLinearityScenario(doc);
  if (seed) scenario.seed = *seed;
  TorquerLinearityJobResult result = RunTorquerLinearityJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, result.record.procedure, scenario.seed);
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  out.summary =
      fmt::format("servo position {}, null current {:.6g} mA, {} current levels", scenario.position,
                  result.null_current_A * 1e3, result.reduction.levels.size());
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
