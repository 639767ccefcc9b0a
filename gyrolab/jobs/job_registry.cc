#include "gyrolab/jobs/job_registry.h"

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/accel/accel_added_weight_job.h"
#include "gyrolab/jobs/accel/accel_centrifuge_job.h"
#include "gyrolab/jobs/accel/accel_counting_job.h"
#include "gyrolab/jobs/accel/accel_frequency_response_job.h"
#include "gyrolab/jobs/accel/accel_linearity_job.h"
#include "gyrolab/jobs/accel/accel_sled_job.h"
#include "gyrolab/jobs/accel/accel_threshold_job.h"
#include "gyrolab/jobs/accel/accel_tilt_job.h"
#include "gyrolab/jobs/accel/accel_transient_job.h"
#include "gyrolab/jobs/accel/accel_vibration_job.h"
#include "gyrolab/jobs/acceptance/acceptance_job.h"
#include "gyrolab/jobs/acceptance/fault_signature_job.h"
#include "gyrolab/jobs/acceptance/population_job.h"
#include "gyrolab/jobs/gyro/drift_run_job.h"
#include "gyrolab/jobs/gyro/dynamic_test_run.h"
#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_job.h"
#include "gyrolab/jobs/gyro/rate_switch_job.h"
#include "gyrolab/jobs/gyro/rate_table_job.h"
#include "gyrolab/jobs/gyro/servo_test_job.h"
#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/jobs/gyro/six_position_scenario.h"
#include "gyrolab/jobs/gyro/tumble_job.h"
#include "gyrolab/jobs/gyro/vibration_job.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

JobOutput SixPositionOutput(SixPositionScenario scenario, std::optional<std::uint64_t> seed) {
  if (seed) scenario.seed = *seed;
  SixPositionJobResult result = RunSixPositionJob(scenario);
  JobOutput out;
  out.name = scenario.name;
  out.procedure = result.record.procedure;
  out.seed = scenario.seed;
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  out.summary =
      fmt::format("site latitude {:.4f}°, seed {}, {} samples in {} positions",
                  (scenario.stand.site.latitude_rad * units::rad).in(units::deg), scenario.seed,
                  result.record.time_s.size(), result.record.segments.size());
  out.record = std::move(result.record);
  return out;
}

JobOutput RunSixPosition(std::string_view text, const std::string& source,
                         std::optional<std::uint64_t> seed) {
  return SixPositionOutput(ParseSixPositionScenario(text, source), seed);
}

constexpr ScenarioJob kJobs[] = {
    {"six-position-rate", "six-position rate test of a floated rate-integrating gyro (p. 15)",
     &RunSixPosition},
    {"gyro-acceptance", "acceptance test of one gyro: rate, tumble, rate-table, drift runs",
     &RunAcceptanceJob},
    {"fault-signature", "faults of fig 22-28 injected into a tumbling gyro and diagnosed",
     &RunFaultSignatureJob},
    {"gyro-population", "a lot of gyros through rate tests and drift runs: fig 17's table",
     &RunPopulationJob},
    {"tumble", "tumble test: harmonic drift coefficients, polar and equatorial axis",
     &RunTumbleScenarioText},
    {"rate-table", "rate-table tests: scale factor, non-linearity, asymmetry, threshold, limits",
     &RunRateTableScenario},
    {"drift-run", "drift runs with cold restarts: handbook statistics and Allan noise terms",
     &RunDriftRunScenario},
    {"vibration", "anisoelastic and rectified drift on a shaker (pp. 33-35)",
     &RunVibrationScenario},
    {"frequency-response", kFrequencyResponseDescription, &RunFrequencyResponseScenario},
    {"step-response", kStepResponseDescription, &RunStepResponseScenario},
    {"rate-switch", kRateSwitchDescription, &RunRateSwitchScenario},
    {"rate-gyro-mass-unbalance", kRateGyroMassUnbalanceDescription,
     &RunRateGyroMassUnbalanceScenario},
    {"six-position-servo", "six-position servo test on a servo table (pp. 13-14)",
     &RunServoTestScenario},
    {"torquer-linearity", "torquer linearity by the servo-table method (p. 11)",
     &RunTorquerLinearityScenario},
    {"accel-sled", "sled test of an accelerometer: K0, dK1, K2, K3 and miss distance (p. 54)",
     &RunAccelSledScenario},
    {"accel-tilt", "four-point tilt and hinge-axis tests of an accelerometer (pp. 56-59)",
     &RunAccelTiltScenario},
    {"accel-acceptance", "acceptance test of an accelerometer on the dividing head (pp. 56-59)",
     &RunAccelAcceptanceScenario},
    {"accel-linearity", "multi-point tilt of an accelerometer: linearity, two-cycle, eq 101 fit",
     &RunAccelLinearityScenario},
    {"accel-centrifuge", "centrifuge test of an accelerometer beyond 1 g: K2, K3 (p. 61)",
     &RunAccelCentrifugeScenario},
    {"accel-vibration",
     "vibration-induced error and cross-axis vibration of an accelerometer "
     "on the shaker (pp. 62-63)",
     &RunAccelVibrationScenario},
    {"accel-counting", "multi-point tilt of a VSA, PIGA or pulse-rebalanced accelerometer (p. 52)",
     &RunAccelCountingScenario},
    {"accel-frequency-response", kAccelFrequencyResponseDescription,
     &RunAccelFrequencyResponseScenario},
    {"accel-capture-limits", kAccelCaptureLimitsDescription, &RunAccelCaptureLimitsScenario},
    {"accel-transient-response",
     "transient response of an accelerometer released off its stops: t_63, settling (p. 63)",
     &RunAccelTransientScenario},
    {"accel-added-weight", "added-weight high-g test of an accelerometer: K2, K3 (p. 61)",
     &RunAccelAddedWeightScenario},
    {"accel-threshold", "threshold and sensitivity of an accelerometer, loaded beam (p. 62)",
     &RunAccelThresholdScenario},
};

std::string KnownProcedures() {
  std::string list;
  for (const ScenarioJob& job : kJobs) {
    if (!list.empty()) list += ", ";
    list += std::string(job.procedure);
  }
  return list;
}

}  // namespace

std::span<const ScenarioJob> ScenarioJobs() { return kJobs; }

JobOutput RunScenarioText(std::string_view text, const std::string& source,
                          std::optional<std::uint64_t> seed) {
  const toml::table root = scenario::ParseToml(text, source);
  const std::string procedure = scenario::ScenarioProcedure(root);
  scenario::TomlTableReader top(&root, "", source);
  // Version-1 scenario files may omit the procedure: they are six-position rate tests.
  const std::string name = procedure.empty() ? std::string(kJobs[0].procedure) : procedure;
  for (const ScenarioJob& job : kJobs) {
    if (job.procedure == name) return job.run(text, source, seed);
  }
  throw ConfigError(top.Table("scenario").Where("procedure") + "scenario.procedure: unknown '" +
                    procedure + "' (known: " + KnownProcedures() + ")");
}

JobOutput RunScenarioFile(const std::string& path, std::optional<std::uint64_t> seed) {
  return RunScenarioText(scenario::ReadScenarioText(path), path, seed);
}

JobOutput RunDefaultJob(std::optional<std::uint64_t> seed) {
  return AcceptanceOutput(DefaultAcceptanceScenario(), seed);
}

}  // namespace gyrolab::jobs
