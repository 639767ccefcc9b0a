#pragma once
// The rate gyro's dynamic-test jobs, end to end: scenario → rate gyro (instruments) on the
// oscillating table (lab) → procedure → TestRecord → reduction → figures with truth.
#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/frequency_response.h"
#include "gyrolab/reduction/gyro/step_response.h"

namespace gyrolab::jobs {

struct FrequencyResponseJobResult {
  records::TestRecord record;
  reduction::FrequencyResponseResult reduction;
  Figures figures;
};

struct StepResponseJobResult {
  records::TestRecord record;
  reduction::StepResponseResult reduction;
  Figures figures;
};

FrequencyResponseJobResult RunFrequencyResponseJob(const DynamicTestScenario& scenario);
StepResponseJobResult RunStepResponseJob(const DynamicTestScenario& scenario);

// Truth of the figures from the gyro's parameters (second-order closed forms of eq 27-33).
void AttachFrequencyResponseTruth(const instruments::RateGyroParameters& gyro, Figures& figures);
void AttachStepResponseTruth(const instruments::RateGyroParameters& gyro, double rate_step,
                             double baseline_angle, Figures& figures);

}  // namespace gyrolab::jobs
