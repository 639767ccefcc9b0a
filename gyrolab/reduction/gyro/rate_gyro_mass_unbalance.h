#pragma once
// Mass unbalance of a spring-restrained rate gyro from its pickoff null while the case is
// turned through 360° about the output axis (handbook p. 6). In each position k (segment,
// orientation ia_k, sa_k in NED, at rest on a stand) the mean output is
//   V_k = V_0 + S (ω_ie·ia_k + U_s a_i,k + U_i a_s,k),   a = f·axis, f = (0, 0, −g) NED
// (rate_gyro_parameters.h: U_i = +mu_ia, U_s = −mu_sa). With the voltage sensitivity S known
// (from the frequency- or step-response test), y_k = V_k − S ω_ie·ia_k is linear in
// (V_0, S U_s, S U_i): weighted least squares over ≥ 3 positions whose IA and SA take at least
// two independent gravity components (a rotation about a horizontal OA does), weights from the
// segments' standard errors. Reported: MU_IA = U_i g, MU_SA = −U_s g (drift at 1 local g,
// positive when +IA / +SA heavy) and the null V_0. The Coulomb friction band ±M_f/H limits the
// accuracy (a systematic error up to the friction threshold).
#include <string>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct RateGyroMassUnbalanceOptions {
  std::string output_channel = "pickoff_voltage_V";
  double sensitivity = 0.0;  // S, V per rad/s (> 0 required)
};

struct RateGyroMassUnbalanceResult {
  Estimate null_voltage;  // V_0, V
  Estimate MU_IA;         // rad/s at 1 local g
  Estimate MU_SA;         // rad/s at 1 local g
  double chi_square = 0.0;
  int degrees_of_freedom = 0;
  Figures ToFigures() const;  // deg/s per g, V
  std::string Report() const;
};

// Throws ReductionError for fewer than 3 positions, orientations that do not separate the two
// unbalances, or a segment with fewer than 2 samples; ParameterError when sensitivity ≤ 0.
RateGyroMassUnbalanceResult ReduceRateGyroMassUnbalance(
    const records::TestRecord& record, const RateGyroMassUnbalanceOptions& options);

}  // namespace gyrolab::reduction
