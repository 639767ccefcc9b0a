#pragma once
// The rate-table job, end to end: scenario → captured gyro (rung 3) mounted IA along the axis
// of a rate table → rate-table procedure → TestRecord (torquer current, measured table rate)
// → ReduceRateTableTest → figures with truth.
//
// Truth: the same reduction applied to the record's noise-free currents, computed from the
// injected case rate and specific force through the gyro's steady state
//   i + k3 i³ = (ω_IA + R + U_s a_i + U_i a_s + S a_i a_s) / K,  |i| ≤ i_max,
// so K, D, K_CCW, K_CW, asymmetry, non-linearity and hysteresis truths are what a perfect
// (noise-free) loop would give for the same table motion; the input limits' truth is the
// capture range (jobs/gyro/rate_table_scenario.h CaptureRange). Threshold and resolution carry no
// truth: the model has no dead band, so they are set by the noise of a segment mean.
#include <nlohmann/json.hpp>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/rate_table_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/rate_table.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct RateTableJobResult {
  records::TestRecord record;
  reduction::RateTableResult reduction;
  Figures figures;  // reduced figures with the injected truth attached
};

// Throws ParameterError when the scenario's in-range rates exceed the capture range.
RateTableJobResult RunRateTableJob(const RateTableScenario& scenario);

// `gyrolab run FILE` for [scenario] procedure = "rate-table" (a row of the kJobs table). The
// record is kept for --out only when the table axis lies along N/E/S/W/Up/Down (the record
// CSV holds axes by direction code); a polar table gives a note instead.
JobOutput RunRateTableScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed);

// The ladder residual table, threshold/resolution steps and limits as JSON.
nlohmann::json RateTableDetails(const reduction::RateTableResult& result);

}  // namespace gyrolab::jobs
