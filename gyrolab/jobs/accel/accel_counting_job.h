#pragma once
// `gyrolab run` job "accel-counting" (accel_counting_scenario.h): the counting accelerometer of
// [accelerometer] (instruments/accel/counting_accel.h: VSA, PIGA or pulse rebalanced) mounted
// on lab::DividingHead "head" through lab::Mount, the multi-point tilt of
// procedures/catalog/accel_linearity.h simulated (one dwell per dial angle) and the record
// reduced as a lab file is (reduction/accel/counting.h: count over each whole dwell → count
// rate → weighted eq 101 fit; the PIGA's earth rate about IA removed as a known rate).
// Truth: the closed forms of the instrument's parameters (counting_accel.h: eq 94, eq 99-100,
// the pulse weight and eq 101), not a second reduction.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_counting_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/counting.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelCountingJobResult {
  Figures figures;  // "counting.*" (counting.h), each with its closed-form truth
  std::vector<std::string> notes;
  records::TestRecord record;
  reduction::accel::CountingResult reduction;
};

// The reduction of a counting tilt record with the scenario's kind, quantum and mounting
// (shared with the test; `gyrolab reduce accel-counts` does the same from its options).
reduction::accel::CountingResult ReduceAccelCountingRecord(const records::TestRecord& record,
                                                           const AccelCountingScenario& s);
// The closed-form coefficients of the instrument as a CountingResult (its ToFigures() gives
// the truth of every figure that has one).
reduction::accel::CountingResult AccelCountingTruth(const AccelCountingScenario& s);
reduction::accel::CountingKind AccelCountingKind(const instruments::CountingAccelParameters& p);

// Throws ParameterError for an inconsistent scenario (an input beyond the pulse loop's
// capacity).
AccelCountingJobResult RunAccelCountingJob(const AccelCountingScenario& scenario);

JobOutput RunAccelCountingScenario(const scenario::ScenarioDocument& doc,
                                   std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
