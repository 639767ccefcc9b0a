#pragma once
// Rate-switch test reduction (procedure procedures/catalog/rate_switch.h). Segments by
// position: 1 rate step from rest (time to close), 2 step back to rest (time to open),
// 3 low-frequency oscillation (closures; none expected), 4 rate ramp (rate to close).
// Step instants are the midpoint between the last sample at the old rate and the first that
// moved half-way to the segment's final rate; contact changes at the midpoint between the
// samples around it; times carry ±√2·Δt/√12. The rate to close is the table rate at the
// contact change (it includes the gimbal's ramp lag 2ζ/ω_n · ramp).
#include <string>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct RateSwitchTestOptions {
  std::string rate_channel = "table_rate_rad_per_s";
  std::string contact_channel = "contact";  // 0 open, 1 closed
};

struct RateSwitchTestResult {
  double prescribed_rate = 0.0;        // rad/s, segment 1
  Estimate time_to_close;              // s
  Estimate time_to_open;               // s
  int oscillation_closures = 0;        // contact closings in segment 3
  double oscillation_peak_rate = 0.0;  // rad/s
  Estimate rate_to_close;              // rad/s
  std::vector<std::string> quality_flags;
  Figures ToFigures() const;  // ms, deg/min
  std::string Report() const;
};

// Throws ReductionError naming the missing position, a segment without its step or contact
// change; InputError for missing channels.
RateSwitchTestResult ReduceRateSwitchTest(const records::TestRecord& record,
                                          const RateSwitchTestOptions& options = {});

}  // namespace gyrolab::reduction
