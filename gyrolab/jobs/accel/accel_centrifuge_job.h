#pragma once
// `gyrolab run` job "accel-centrifuge" (accel_centrifuge_scenario.h): the accelerometer of
// [accelerometer] (BuildPendulousAccel, rung 1 or 3) mounted on lab::Centrifuge "centrifuge"
// through lab::Mount (IA towards the spin axis, PA up it), the rate ladder of
// procedures/catalog/accel_centrifuge.h simulated and the record reduced as a lab file is
// (reduction/accel/high_g.h: the eq 101 fit K0, K1, K2, K3 beyond 1 g from the commanded rate
// and the nominal radius, with the lab's radius and rate σ as input uncertainty). Truth: the
// same procedure simulated again on the same instrument without bias noise and without the
// machine's radius and rate errors, reduced by the same code.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_centrifuge_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/high_g.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelCentrifugeJobResult {
  Figures figures;  // "centrifuge.*" (high_g.h)
  std::vector<std::string> notes;
  records::TestRecord record;
};

// The reduction of a centrifuge record (shared with the test and with `gyrolab reduce
// accel-centrifuge`'s formulas): per segment the mean commanded rate (readout
// centrifuge_rate_rad_per_s) and the batch-means current.
reduction::accel::HighGResult ReduceAccelCentrifugeRecord(const records::TestRecord& record,
                                                          const AccelCentrifugeScenario& s);

// Throws ParameterError for an inconsistent scenario (e.g. currents beyond the capture range).
AccelCentrifugeJobResult RunAccelCentrifugeJob(const AccelCentrifugeScenario& scenario);

JobOutput RunAccelCentrifugeScenario(const scenario::ScenarioDocument& doc,
                                     std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
