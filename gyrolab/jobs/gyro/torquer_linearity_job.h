#pragma once
// The torquer-linearity job: scenario → uncaptured gyro on the servo table → the current
// ladder of TorquerLinearityTest → ReduceTorquerLinearity → figures with truth.
#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/torquer_linearity_scenario.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/torquer_linearity.h"

namespace gyrolab::jobs {

struct TorquerLinearityJobResult {
  records::TestRecord record;
  reduction::TorquerLinearityResult reduction;
  double null_current_A = 0;
  Figures figures;
};

TorquerLinearityJobResult RunTorquerLinearityJob(const TorquerLinearityScenario& scenario);

// Servo table rate at zero current in servo position `position`: ω_e·IA + ω_d (eq 46).
double ServoNullRate(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                     int position);

// Truth: K = K_T/H, k3, null_rate, and the asymmetry the cubic torquer gives for the levels.
void AttachTorquerLinearityTruth(const instruments::FloatedGyroParameters& gyro, double null_rate,
                                 double null_current_A, const std::vector<double>& steps_A,
                                 Figures& figures);

}  // namespace gyrolab::jobs
