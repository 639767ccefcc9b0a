#include "gyrolab/jobs/job_registry.h"

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/accel/accel_added_weight_job.h"
#include "gyrolab/jobs/accel/accel_added_weight_scenario.h"
#include "gyrolab/jobs/accel/accel_centrifuge_job.h"
#include "gyrolab/jobs/accel/accel_centrifuge_scenario.h"
#include "gyrolab/jobs/accel/accel_counting_job.h"
#include "gyrolab/jobs/accel/accel_counting_scenario.h"
#include "gyrolab/jobs/accel/accel_frequency_response_job.h"
#include "gyrolab/jobs/accel/accel_frequency_response_scenario.h"
#include "gyrolab/jobs/accel/accel_linearity_job.h"
#include "gyrolab/jobs/accel/accel_linearity_scenario.h"
#include "gyrolab/jobs/accel/accel_sled_job.h"
#include "gyrolab/jobs/accel/accel_sled_scenario.h"
#include "gyrolab/jobs/accel/accel_threshold_job.h"
#include "gyrolab/jobs/accel/accel_threshold_scenario.h"
#include "gyrolab/jobs/accel/accel_tilt_job.h"
#include "gyrolab/jobs/accel/accel_tilt_scenario.h"
#include "gyrolab/jobs/accel/accel_transient_job.h"
#include "gyrolab/jobs/accel/accel_transient_scenario.h"
#include "gyrolab/jobs/accel/accel_vibration_job.h"
#include "gyrolab/jobs/accel/accel_vibration_scenario.h"
#include "gyrolab/jobs/acceptance/acceptance_job.h"
#include "gyrolab/jobs/acceptance/fault_signature_job.h"
#include "gyrolab/jobs/acceptance/population_job.h"
#include "gyrolab/jobs/gyro/drift_run_job.h"
#include "gyrolab/jobs/gyro/drift_run_scenario.h"
#include "gyrolab/jobs/gyro/dynamic_test_run.h"
#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"
#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_job.h"
#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_scenario.h"
#include "gyrolab/jobs/gyro/rate_switch_job.h"
#include "gyrolab/jobs/gyro/rate_switch_scenario.h"
#include "gyrolab/jobs/gyro/rate_table_job.h"
#include "gyrolab/jobs/gyro/rate_table_scenario.h"
#include "gyrolab/jobs/gyro/servo_test_job.h"
#include "gyrolab/jobs/gyro/servo_test_scenario.h"
#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/jobs/gyro/six_position_scenario.h"
#include "gyrolab/jobs/gyro/torquer_linearity_scenario.h"
#include "gyrolab/jobs/gyro/tumble_job.h"
#include "gyrolab/jobs/gyro/tumble_scenario.h"
#include "gyrolab/jobs/gyro/vibration_job.h"
#include "gyrolab/jobs/gyro/vibration_scenario.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

JobOutput SixPositionOutput(SixPositionScenario scenario, std::optional<std::uint64_t> seed) {
  if (seed) scenario.seed = *seed;
  SixPositionJobResult result = RunSixPositionJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, result.record.procedure, scenario.seed);
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  out.summary =
      fmt::format("site latitude {:.4f}°, seed {}, {} samples in {} positions",
                  (scenario.stand.site.latitude_rad * units::rad).in(units::deg), scenario.seed,
                  result.record.time_s.size(), result.record.segments.size());
  out.record = std::move(result.record);
  return out;
}

JobOutput RunSixPosition(const scenario::ScenarioDocument& doc, std::optional<std::uint64_t> seed) {
  return SixPositionOutput(ParseSixPositionScenario(doc), seed);
}

using Doc = scenario::ScenarioDocument;

// One row per job. The parse column only validates (`--print-scenario`, `run --check`-like
// uses); the run column parses again and runs.
constexpr Job kJobs[] = {
    {"six-position-rate", "six-position rate test of a floated rate-integrating gyro (p. 15)",
     "scenarios/six_position_rate.toml", [](const Doc& d) { (void)ParseSixPositionScenario(d); },
     &RunSixPosition},
    {"gyro-acceptance",
     "acceptance test of one gyro: rate, tumble, rate-table, drift runs (the built-in job)",
     "scenarios/acceptance.toml", [](const Doc& d) { (void)ParseAcceptanceScenario(d); },
     &RunAcceptanceJob},
    {"fault-signature", "faults of fig 22-28 injected into a tumbling gyro and diagnosed",
     "scenarios/fault_signature.toml", [](const Doc& d) { (void)ParseFaultSignatureScenario(d); },
     &RunFaultSignatureJob},
    {"gyro-population", "a lot of gyros through rate tests and drift runs: fig 17's table",
     "scenarios/gyro_population.toml", [](const Doc& d) { (void)ParsePopulationScenario(d); },
     &RunPopulationJob},
    {"tumble", "tumble test: harmonic drift coefficients, polar and equatorial axis",
     "scenarios/tumble.toml", [](const Doc& d) { (void)ParseTumbleScenario(d); },
     &RunTumbleScenarioText},
    {"rate-table", "rate-table tests: scale factor, non-linearity, asymmetry, threshold, limits",
     "scenarios/rate_table.toml", [](const Doc& d) { (void)ParseRateTableScenario(d); },
     &RunRateTableScenario},
    {"drift-run", "drift runs with cold restarts: handbook statistics and Allan noise terms",
     "scenarios/drift_run.toml", [](const Doc& d) { (void)ParseDriftRunScenario(d); },
     &RunDriftRunScenario},
    {"vibration", "anisoelastic and rectified drift on a shaker (pp. 33-35)",
     "scenarios/vibration.toml", [](const Doc& d) { (void)ParseVibrationScenario(d); },
     &RunVibrationScenario},
    {"frequency-response", kFrequencyResponseDescription, "scenarios/frequency_response.toml",
     [](const Doc& d) { (void)ParseDynamicTestScenario(d, "frequency-response"); },
     &RunFrequencyResponseScenario},
    {"step-response", kStepResponseDescription, "scenarios/step_response.toml",
     [](const Doc& d) { (void)ParseDynamicTestScenario(d, "step-response"); },
     &RunStepResponseScenario},
    {"rate-switch", kRateSwitchDescription, "scenarios/rate_switch.toml",
     [](const Doc& d) { (void)ParseRateSwitchScenario(d); }, &RunRateSwitchScenario},
    {"rate-gyro-mass-unbalance", kRateGyroMassUnbalanceDescription,
     "scenarios/rate_gyro_mass_unbalance.toml",
     [](const Doc& d) { (void)ParseRateGyroMassUnbalanceScenario(d); },
     &RunRateGyroMassUnbalanceScenario},
    {"six-position-servo", "six-position servo test on a servo table (pp. 13-14)",
     "scenarios/servo_test.toml", [](const Doc& d) { (void)ParseServoTestScenario(d); },
     &RunServoTestScenario},
    {"torquer-linearity", "torquer linearity by the servo-table method (p. 11)",
     "scenarios/torquer_linearity.toml",
     [](const Doc& d) { (void)ParseTorquerLinearityScenario(d); }, &RunTorquerLinearityScenario},
    {"accel-sled", "sled test of an accelerometer: K0, dK1, K2, K3 and miss distance (p. 54)",
     "scenarios/accel_sled.toml", [](const Doc& d) { (void)ParseAccelSledScenario(d); },
     &RunAccelSledScenario},
    {"accel-tilt", "four-point tilt and hinge-axis tests of an accelerometer (pp. 56-59)",
     "scenarios/accel_tilt.toml", [](const Doc& d) { (void)ParseAccelTiltScenario(d, false); },
     &RunAccelTiltScenario},
    {"accel-acceptance", "acceptance test of an accelerometer on the dividing head (pp. 56-59)",
     "scenarios/accel_acceptance.toml", [](const Doc& d) { (void)ParseAccelTiltScenario(d, true); },
     &RunAccelAcceptanceScenario},
    {"accel-linearity", "multi-point tilt of an accelerometer: linearity, two-cycle, eq 101 fit",
     "scenarios/accel_linearity.toml", [](const Doc& d) { (void)ParseAccelLinearityScenario(d); },
     &RunAccelLinearityScenario},
    {"accel-centrifuge", "centrifuge test of an accelerometer beyond 1 g: K2, K3 (p. 61)",
     "scenarios/accel_centrifuge.toml", [](const Doc& d) { (void)ParseAccelCentrifugeScenario(d); },
     &RunAccelCentrifugeScenario},
    {"accel-vibration",
     "vibration-induced error and cross-axis vibration of an accelerometer "
     "on the shaker (pp. 62-63)",
     "scenarios/accel_vibration.toml", [](const Doc& d) { (void)ParseAccelVibrationScenario(d); },
     &RunAccelVibrationScenario},
    {"accel-counting", "multi-point tilt of a VSA, PIGA or pulse-rebalanced accelerometer (p. 52)",
     "scenarios/accel_vibrating_string.toml scenarios/accel_piga.toml "
     "scenarios/accel_pulse_rebalanced.toml",
     [](const Doc& d) { (void)ParseAccelCountingScenario(d); }, &RunAccelCountingScenario},
    {"accel-frequency-response", kAccelFrequencyResponseDescription,
     "scenarios/accel_frequency_response.toml",
     [](const Doc& d) { (void)ParseAccelShakerScenario(d, kAccelFrequencyResponseProcedure); },
     &RunAccelFrequencyResponseScenario},
    {"accel-capture-limits", kAccelCaptureLimitsDescription, "scenarios/accel_capture_limits.toml",
     [](const Doc& d) { (void)ParseAccelShakerScenario(d, kAccelCaptureLimitsProcedure); },
     &RunAccelCaptureLimitsScenario},
    {"accel-transient-response",
     "transient response of an accelerometer released off its stops: t_63, settling (p. 63)",
     "scenarios/accel_transient_response.toml",
     [](const Doc& d) { (void)ParseAccelTransientScenario(d); }, &RunAccelTransientScenario},
    {"accel-added-weight", "added-weight high-g test of an accelerometer: K2, K3 (p. 61)",
     "scenarios/accel_added_weight.toml",
     [](const Doc& d) { (void)ParseAccelAddedWeightScenario(d); }, &RunAccelAddedWeightScenario},
    {"accel-threshold", "threshold and sensitivity of an accelerometer, loaded beam (p. 62)",
     "scenarios/accel_threshold.toml", [](const Doc& d) { (void)ParseAccelThresholdScenario(d); },
     &RunAccelThresholdScenario},
};

std::string KnownProcedures() {
  std::string list;
  for (const Job& job : kJobs) {
    if (!list.empty()) list += ", ";
    list += std::string(job.procedure);
  }
  return list;
}

}  // namespace

JobOutput StartJobOutput(std::string name, std::string procedure, std::uint64_t seed) {
  JobOutput out;
  out.name = std::move(name);
  out.procedure = std::move(procedure);
  out.seed = seed;
  return out;
}

std::span<const Job> Jobs() { return kJobs; }

const Job* FindJob(std::string_view procedure) {
  for (const Job& job : kJobs) {
    if (job.procedure == procedure) return &job;
  }
  return nullptr;
}

const Job& JobOfDocument(const scenario::ScenarioDocument& doc) {
  const std::string procedure = scenario::ScenarioProcedure(doc.root);
  // Version-1 scenario files may omit the procedure: they are six-position rate tests.
  const std::string name = procedure.empty() ? std::string(kJobs[0].procedure) : procedure;
  if (const Job* job = FindJob(name)) return *job;
  scenario::TomlTableReader top = doc.Reader();
  throw ConfigError(top.Table("scenario").Where("procedure") + "scenario.procedure: unknown '" +
                    procedure + "' (known: " + KnownProcedures() +
                    "; `gyrolab run --list` lists them)");
}

JobOutput RunScenario(const scenario::ScenarioDocument& doc, std::optional<std::uint64_t> seed) {
  return JobOfDocument(doc).run(doc, seed);
}

JobOutput RunScenarioText(std::string_view text, const std::string& source,
                          std::optional<std::uint64_t> seed,
                          const std::vector<std::string>& overrides) {
  return RunScenario(scenario::ParseScenarioDocument(text, source, overrides), seed);
}

JobOutput RunScenarioFile(const std::string& path, std::optional<std::uint64_t> seed,
                          const std::vector<std::string>& overrides) {
  return RunScenario(scenario::ReadScenarioDocument(path, overrides), seed);
}

JobOutput RunDefaultJob(std::optional<std::uint64_t> seed,
                        const std::vector<std::string>& overrides) {
  if (overrides.empty()) return AcceptanceOutput(DefaultAcceptanceScenario(), seed);
  // The default scenario is what an empty document parses to; the overrides go on top of it.
  return AcceptanceOutput(
      ParseAcceptanceScenario(scenario::ParseScenarioDocument("", "built-in", overrides)), seed);
}

}  // namespace gyrolab::jobs
