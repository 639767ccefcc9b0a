#pragma once
// Torquer linearity by the servo-table method (handbook p. 11): the gyro on the servo table
// in one position; "the torquer is excited with enough current to maintain the gyro at null,
// and this current is then increased and subsequently decreased by the same amount. Turn
// rates of the servo table are measured for both the increase and decrease in current."
//
// Steps: MoveTo; then for the null current i₀ and each step Δ_k (ascending): Command i₀ + Δ_k,
// settle, Record; Command i₀ − Δ_k, settle, Record; with i₀ itself recorded first. Segment k
// (numbered 1, 2, ...) holds one current level; the record carries the supply's current and
// the table angle.
#include <vector>

#include "gyrolab/procedures/procedure.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::procedures {

struct TorquerLinearityOptions {
  records::GyroOrientation orientation;  // DefaultTorquerLinearityOptions: IA Up, OA N
  double null_current_A = 0.0;           // i₀: holds the float at null (table at rest)
  std::vector<double> steps_A = {0.005, 0.01, 0.02, 0.04, 0.08};  // Δ_k > 0
  double settle_s = 30.0;
  double record_s = 60.0;
  double sample_rate_hz = 10.0;
  void Validate() const;
};

// Default orientation: IA Up, OA N (servo position 1).
TorquerLinearityOptions DefaultTorquerLinearityOptions();

Procedure TorquerLinearityTest(const TorquerLinearityOptions& options);

}  // namespace gyrolab::procedures
