// ReduceDriftRun on hand-made records: exact statistics of known readings, bad input.
#include "gyrolab/reduction/gyro/drift_run.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"

namespace gyrolab::reduction {
namespace {

using ::testing::HasSubstr;

// Two runs of n samples at 1 Hz; current i = (bias_r + alternating ±a)/K.
records::TestRecord TwoRuns(std::size_t n, double k, double a) {
  records::TestRecord r;
  r.procedure = "drift-run";
  r.source = "runs.csv";
  records::Channel c{"torquer_current", {}};
  for (int run = 0; run < 2; ++run) {
    records::Segment s;
    s.label = "run " + std::to_string(run + 1);
    s.begin = r.time_s.size();
    for (std::size_t i = 0; i < n; ++i) {
      r.time_s.push_back(run * 1e5 + static_cast<double>(i));
      c.values.push_back((1e-7 * (run + 1) + ((i / 10) % 2 ? a : -a)) / k);
    }
    s.end = r.time_s.size();
    r.segments.push_back(s);
  }
  r.readouts.push_back(c);
  return r;
}

TEST(DriftRun, ReadingsMeansSigmaAndDayToDayAreExact) {
  DriftRunOptions o;
  o.rate_scale_factor = 2.0;
  o.averaging_s = 10.0;
  o.fit_noise = false;
  const DriftRunReduction r = ReduceDriftRun(TwoRuns(200, 2.0, 1e-6), o);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_NEAR(r.runs[0].readings.mean, 1e-7, 1e-18);
  EXPECT_NEAR(r.runs[1].readings.mean, 2e-7, 1e-18);
  // Readings ±a alternate: σ (n − 1) of 20 readings = a·√(20/19).
  EXPECT_NEAR(r.runs[0].readings.sigma, 1e-6 * std::sqrt(20.0 / 19.0), 1e-15);
  EXPECT_NEAR(r.day_to_day.max_successive_change, 1e-7, 1e-18);
}

TEST(DriftRun, BadRecordsAreClearErrors) {
  DriftRunOptions o;
  o.rate_scale_factor = 1.0;
  o.averaging_s = 10.0;
  o.fit_noise = false;
  records::TestRecord gap = TwoRuns(100, 1.0, 0.0);
  gap.time_s[50] += 0.5;
  try {
    (void)ReduceDriftRun(gap, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("runs.csv: unequal sample spacing at sample 50"));
  }
  records::TestRecord none = TwoRuns(100, 1.0, 0.0);
  none.segments.clear();
  EXPECT_THROW((void)ReduceDriftRun(none, o), InputError);
  o.averaging_s = 60.0;
  EXPECT_THROW((void)ReduceDriftRun(TwoRuns(100, 1.0, 0.0), o), InputError);  // < 2 readings
}

}  // namespace
}  // namespace gyrolab::reduction
