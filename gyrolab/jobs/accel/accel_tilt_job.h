#pragma once
// `gyrolab run` jobs "accel-tilt" and "accel-acceptance" (accel_tilt_scenario.h): the
// accelerometer of instruments/accel/ (BuildPendulousAccel) mounted on lab::DividingHead
// "head" through lab::Mount, the procedures of procedures/catalog/accel_tilt.h simulated and
// the records reduced by reduction/accel/ exactly as lab files are; the rung is the
// scenario's ([accelerometer] rung = 1 | 3). Truth: each test simulated again on the same
// instrument without bias noise and without dial errors and reduced by the same code — what
// the test measures of this instrument when nothing random or fixture-borne disturbs it.
// Day-to-day and continuous-run scatter figures carry no truth (their expected value is the
// noise's); their means do.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_tilt_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelTiltJobResult {
  Figures figures;  // "tilt.*", "hinge.*", "day_to_day.*", "temperature.*", "continuous.*"
  std::vector<std::string> notes;
  std::vector<AcceptanceVerdict> verdicts;  // accel-acceptance: figures against the limits
  records::TestRecord tilt_record;          // the first four-point test
  bool pass() const;
};

// Throws ParameterError for an inconsistent scenario (e.g. currents beyond the capture range).
AccelTiltJobResult RunAccelTiltJob(const AccelTiltScenario& scenario);

JobOutput RunAccelTiltScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed);
JobOutput RunAccelAcceptanceScenario(const scenario::ScenarioDocument& doc,
                                     std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
