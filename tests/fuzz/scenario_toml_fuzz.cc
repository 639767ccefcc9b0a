// Fuzz target: scenario TOML, every job's parser (gyrolab/jobs/**/_scenario.h). The input is
// dispatched on its [scenario] procedure like `gyrolab run`; an input without a known one is
// given to every parser, so a mutation of the procedure line still reaches them all. Parsing
// only: no simulation runs.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/jobs/accel/accel_added_weight_scenario.h"
#include "gyrolab/jobs/accel/accel_centrifuge_scenario.h"
#include "gyrolab/jobs/accel/accel_counting_scenario.h"
#include "gyrolab/jobs/accel/accel_frequency_response_scenario.h"
#include "gyrolab/jobs/accel/accel_linearity_scenario.h"
#include "gyrolab/jobs/accel/accel_sled_scenario.h"
#include "gyrolab/jobs/accel/accel_threshold_scenario.h"
#include "gyrolab/jobs/accel/accel_tilt_scenario.h"
#include "gyrolab/jobs/accel/accel_transient_scenario.h"
#include "gyrolab/jobs/accel/accel_vibration_scenario.h"
#include "gyrolab/jobs/acceptance/acceptance_job.h"
#include "gyrolab/jobs/acceptance/fault_signature_job.h"
#include "gyrolab/jobs/acceptance/population_job.h"
#include "gyrolab/jobs/gyro/drift_run_scenario.h"
#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"
#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_scenario.h"
#include "gyrolab/jobs/gyro/rate_switch_scenario.h"
#include "gyrolab/jobs/gyro/rate_table_scenario.h"
#include "gyrolab/jobs/gyro/servo_test_scenario.h"
#include "gyrolab/jobs/gyro/six_position_scenario.h"
#include "gyrolab/jobs/gyro/torquer_linearity_scenario.h"
#include "gyrolab/jobs/gyro/tumble_scenario.h"
#include "gyrolab/jobs/gyro/vibration_scenario.h"
#include "gyrolab/scenario/sections.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using gyrolab::fuzz::AcceptsOrRejects;
namespace jobs = gyrolab::jobs;

const std::string kSource = "fuzz.toml";

struct ScenarioParser {
  std::string_view procedure;  // [scenario] procedure, as in jobs/job_registry.cc
  void (*parse)(std::string_view text);
};

// One row per job of jobs::ScenarioJobs(), calling its parser with the job's arguments.
constexpr ScenarioParser kParsers[] = {
    {"six-position-rate", [](std::string_view t) { jobs::ParseSixPositionScenario(t, kSource); }},
    {"gyro-acceptance", [](std::string_view t) { jobs::ParseAcceptanceScenario(t, kSource); }},
    {"fault-signature", [](std::string_view t) { jobs::ParseFaultSignatureScenario(t, kSource); }},
    {"gyro-population", [](std::string_view t) { jobs::ParsePopulationScenario(t, kSource); }},
    {"tumble", [](std::string_view t) { jobs::ParseTumbleScenario(t, kSource); }},
    {"rate-table", [](std::string_view t) { jobs::ParseRateTableScenario(t, kSource); }},
    {"drift-run", [](std::string_view t) { jobs::ParseDriftRunScenario(t, kSource); }},
    {"vibration", [](std::string_view t) { jobs::ParseVibrationScenario(t, kSource); }},
    {"frequency-response",
     [](std::string_view t) { jobs::ParseDynamicTestScenario(t, kSource, "frequency-response"); }},
    {"step-response",
     [](std::string_view t) { jobs::ParseDynamicTestScenario(t, kSource, "step-response"); }},
    {"rate-switch", [](std::string_view t) { jobs::ParseRateSwitchScenario(t, kSource); }},
    {"rate-gyro-mass-unbalance",
     [](std::string_view t) { jobs::ParseRateGyroMassUnbalanceScenario(t, kSource); }},
    {"six-position-servo", [](std::string_view t) { jobs::ParseServoTestScenario(t, kSource); }},
    {"torquer-linearity",
     [](std::string_view t) { jobs::ParseTorquerLinearityScenario(t, kSource); }},
    {"accel-sled", [](std::string_view t) { jobs::ParseAccelSledScenario(t, kSource); }},
    {"accel-tilt", [](std::string_view t) { jobs::ParseAccelTiltScenario(t, kSource, false); }},
    {"accel-acceptance",
     [](std::string_view t) { jobs::ParseAccelTiltScenario(t, kSource, true); }},
    {"accel-linearity", [](std::string_view t) { jobs::ParseAccelLinearityScenario(t, kSource); }},
    {"accel-centrifuge",
     [](std::string_view t) { jobs::ParseAccelCentrifugeScenario(t, kSource); }},
    {"accel-vibration", [](std::string_view t) { jobs::ParseAccelVibrationScenario(t, kSource); }},
    {"accel-counting", [](std::string_view t) { jobs::ParseAccelCountingScenario(t, kSource); }},
    {"accel-frequency-response",
     [](std::string_view t) {
       jobs::ParseAccelShakerScenario(t, kSource, jobs::kAccelFrequencyResponseProcedure);
     }},
    {"accel-capture-limits",
     [](std::string_view t) {
       jobs::ParseAccelShakerScenario(t, kSource, jobs::kAccelCaptureLimitsProcedure);
     }},
    {"accel-transient-response",
     [](std::string_view t) { jobs::ParseAccelTransientScenario(t, kSource); }},
    {"accel-added-weight",
     [](std::string_view t) { jobs::ParseAccelAddedWeightScenario(t, kSource); }},
    {"accel-threshold", [](std::string_view t) { jobs::ParseAccelThresholdScenario(t, kSource); }},
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = gyrolab::fuzz::AsText(data, size);
  // The procedure named by the file, as `gyrolab run` dispatches ("" when it has none).
  std::string procedure;
  if (!AcceptsOrRejects([&] {
        procedure =
            gyrolab::scenario::ScenarioProcedure(gyrolab::scenario::ParseToml(text, kSource));
      })) {
    return 0;  // not TOML: every parser rejects it in ParseToml
  }
  if (procedure.empty()) procedure = "six-position-rate";  // version-1 files
  bool known = false;
  for (const ScenarioParser& p : kParsers) {
    if (p.procedure == procedure) {
      AcceptsOrRejects([&] { p.parse(text); });
      known = true;
    }
  }
  if (!known) {
    for (const ScenarioParser& p : kParsers) AcceptsOrRejects([&] { p.parse(text); });
  }
  return 0;
}
