#pragma once
// `gyrolab run` job "accel-added-weight" (accel_added_weight_scenario.h): the accelerometer of
// [accelerometer] (BuildPendulousAccel, rung 1 or 3) mounted on lab::AddedWeightRig "head"
// through lab::Mount (tilt about HA, lab::HingeAxisTiltGeometry()), the positions of
// procedures/catalog/accel_added_weight.h simulated and the record reduced as a lab file is
// (reduction/accel/added_weight_record.h: the eq 101 fit K0, K1, K2, K3 up to n g). Truth: the
// same procedure simulated again on the same instrument without bias noise and with exact
// weights, reduced by the same code; noise off, K2 and K3 are the instrument's
// (instruments::EffectiveCoefficients k2, k3; test jobs/accel/test/accel_added_weight_job_test.cc).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_added_weight_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelAddedWeightJobResult {
  Figures figures;  // "added_weight.*" (high_g.h figures)
  std::vector<std::string> notes;
  records::TestRecord record;
};

AccelAddedWeightJobResult RunAccelAddedWeightJob(const AccelAddedWeightScenario& scenario);

JobOutput RunAccelAddedWeightScenario(const scenario::ScenarioDocument& doc,
                                      std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
