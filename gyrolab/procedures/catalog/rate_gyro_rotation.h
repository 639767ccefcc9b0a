#pragma once
// Mass unbalance of a rate gyro (handbook p. 6): the case on a test stand is turned through
// 360° about a horizontal output axis (OA along the stand's E), IA stepping through the N-Up
// plane in `positions` equal steps from IA N; per position move, settle, record the pickoff.
#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct RateGyroRotationOptions {
  int positions = 8;  // ≥ 3, equally spaced over 360°
  double settle_s = 1.0;
  double record_s = 2.0;
  double sample_rate_hz = 100.0;
  void Validate() const;
};

Procedure RateGyroRotationTest(const RateGyroRotationOptions& options = {});

}  // namespace gyrolab::procedures
