#pragma once
// Rate-table tests of a captured gyro mounted IA along the table axis (IEEE Std 528/517,
// handbook p. 6): per step, command the table rate, settle (not recorded), record the torquer
// current and the table's measured rate. Series, each coded in the segment position as
// 1000·series + step (reduction/gyro/rate_table.h):
//   1 ladder      0, +r₁ … +r_n, back down to 0, −r₁ … −r_n, back up to 0 (CW and CCW,
//                 increasing and decreasing rates)
//   2 threshold   0, +δ₁, 0, −δ₁, 0, +δ₂, 0, … (steps about zero rate)
//   3 resolution  Ω_b, Ω_b + δ₁, Ω_b, Ω_b − δ₁, Ω_b, … (steps about a base rate)
//   4 input limit +L₁, +L₂, … then −L₁, −L₂, … (past the capture range, last), with the
//                 table at rest for `limit_recovery_s` before each sign: a gyro that lost
//                 capture recovers only as its float integrates back off the stop
//                 (θ̇ = (H/B)(ω − K i_max), about 1.5 °/s for 450 °/h of excess)
#include <string>
#include <vector>

#include "gyrolab/lab/table_geometry.h"
#include "gyrolab/procedures/procedure.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::procedures {

struct RateTableTestOptions {
  std::vector<double> ladder_rates;       // magnitudes r₁ < … < r_n, rad/s (> 0)
  std::vector<double> threshold_steps;    // δ, rad/s (> 0); empty: no threshold series
  double resolution_baseline = 0.0;       // Ω_b, rad/s
  std::vector<double> resolution_steps;   // δ, rad/s (> 0); empty: no resolution series
  std::vector<double> input_limit_rates;  // L, rad/s (> 0, increasing); empty: none
  double limit_recovery_s = 5.0;          // at rest before each sign of the input-limit series
  double settle_s = 1.0;
  double record_s = 10.0;
  double sample_rate_hz = 10.0;
  std::string rate_input = "rate_command";  // the rig's table-rate command input
  // Throws ParameterError naming the option.
  void Validate() const;
  // Largest |commanded rate| of the ladder, threshold and resolution series (the rates that
  // must lie in the gyro's capture range), rad/s.
  double MaxInRangeRate() const;
};

Procedure RateTableTest(const RateTableTestOptions& options);

// Run() knows no table geometry (its segments carry MoveTo orientations): sets every
// segment's orientation to the case's nominal IA and OA on the table (NED).
void SetTableOrientation(const lab::TableGeometry& geometry, records::TestRecord& record);

}  // namespace gyrolab::procedures
