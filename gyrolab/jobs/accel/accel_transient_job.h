#pragma once
// `gyrolab run` job "accel-transient-response" (accel_transient_scenario.h): the rung-3
// captured accelerometer of [accelerometer] with its test-torque input
// (instruments/accel/captured_pendulous_accel.h) on a test stand, the releases (or tilt
// steps) of procedures/catalog/accel_transient_response.h recorded at [test] sample_rate_hz and
// reduced as a lab file is (reduction/accel/transient_response.h). Truth: the same procedure
// simulated again without bias noise and reduced by the same code. JSON member linear_loop: the
// figures of the linearised loop's step (CapturedLoopTransferFunction through core's
// StepResponse and AnalyseStep) — what a small step gives, not the release from the stops.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/core/linear_systems.h"
#include "gyrolab/instruments/accel/accel_parameters.h"
#include "gyrolab/jobs/accel/accel_transient_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/transient_response.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelTransientJobResult {
  Figures figures;  // "transient.*" (transient_response.h)
  std::vector<std::string> notes;
  records::TestRecord record;
  nlohmann::json linear_loop = nlohmann::json::object();
};

// The step response of the linearised loop CapturedLoopTransferFunction(p), A per m/s² of
// step, sampled every dt_s to t_end_s: core's StepResponse run in time units of 1/ω_n (in
// seconds the realisation's coefficients span ~1e11 for a 500 Hz loop and lose ~1 %).
TimeResponse LinearLoopStep(const instruments::PendulousAccelParameters& p, double t_end_s,
                            double dt_s);

// The reduction options for a record of this scenario (input channel by [test] input).
reduction::accel::TransientResponseOptions TransientOptions(const AccelTransientScenario& s);

// The procedure simulated on the scenario's instrument; `ideal`: without bias noise.
records::TestRecord SimulateAccelTransient(const AccelTransientScenario& s, bool ideal);

AccelTransientJobResult RunAccelTransientJob(const AccelTransientScenario& scenario);

JobOutput RunAccelTransientScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
