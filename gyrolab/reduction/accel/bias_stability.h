#pragma once
// Bias, scale-factor and zero stability of an accelerometer from repeated tilt tests
// (Kearfott 1967, pp. 57-58): day-to-day figures from four-point tests after cold starts,
// zero stability over a continuous run with step disturbances, and the temperature
// coefficients of bias and scale factor from tests at several soak temperatures.
//
//   Day to day (n sessions, each a FourPointTiltResult):
//     mean x̄ = Σ x_k / n, u(x̄) = s/√n;  stability s = √(Σ (x_k − x̄)²/(n − 1)), u(s) ≈ s/√(2(n−1))
//     spread = max − min ("a spread of values no greater than 0.0001 g to 0.0002 g", p. 57),
//     for B1 (g), S (ppm of the mean) and the zero V = I0/S (arcsec; p. 58 "day-to-day zero
//     stability ... in equivalent arc seconds"). Zero uncertainty = max_k |V_k| ("a maximum
//     condition of error", p. 58; limit 0.1 mrad).
//   Continuous run: IA horizontal (α = 0) held, recorded in segments between step
//     disturbances; V_k = I_k/S per segment and the same statistics (2-5 arcsec typical).
//   Temperature: weighted straight line y = a + b (T − T̄) through (T_k, y_k ± u_k) for
//     y = B1 and y = S/S̄ − 1; cov = (AᵀWA)⁻¹ · max(1, χ²/(n − 2)) (Birge ratio: scatter
//     beyond the stated uncertainties widens the slope's σ). Bias coefficient in µg/K (and
//     µg/K (the handbook limit 1e-5 g per °F = 18 µg/K), scale-factor coefficient in ppm/K.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

// One four-point test in a series (a cold start, a day, a soak temperature).
struct TiltSession {
  std::string label;  // "day 3", "soak 330 K"
  double time_s = 0.0;
  double temperature_K = std::numeric_limits<double>::quiet_NaN();
  FourPointTiltResult tilt;
};

// Statistics of n values (SI).
struct Spread {
  std::size_t n = 0;
  Estimate mean;  // x̄ ± s/√n
  Estimate std;   // s ± s/√(2(n − 1))
  double min = 0.0, max = 0.0;
};
// Throws ReductionError (naming `what`) for fewer than 2 values.
Spread SpreadOf(const std::vector<double>& values, const std::string& what);

struct DayToDayStability {
  Spread bias;                        // B1, m/s²
  Spread scale_factor;                // S/S̄ − 1 (dimensionless)
  double scale_factor_mean = 0.0;     // S̄, A/(m/s²)
  Spread zero;                        // V, rad
  double zero_uncertainty_rad = 0.0;  // max |V_k|
  std::vector<std::string> quality_flags;
  // B1_mean (g), B1_stability (µg, 1σ), B1_spread (µg), S_mean (mA/g), S_stability (ppm),
  // S_spread (ppm), V_stability (arcsec), V_spread (arcsec), zero_uncertainty (mrad, arcsec).
  Figures ToFigures() const;
};
// Throws ReductionError for fewer than 2 sessions.
DayToDayStability ReduceDayToDay(const std::vector<TiltSession>& sessions);

struct ContinuousZeroStability {
  std::vector<PositionMean> segments;  // each segment's mean current
  Spread zero;                         // V_k = I_k/S, rad
  // V_cont_mean (arcsec), V_cont_stability (arcsec), V_cont_spread (arcsec).
  Figures ToFigures() const;
};
// Every segment of `record` is one stretch at α = 0 between disturbances; `scale_factor` in
// A/(m/s²) (from a four-point test). Throws InputError (missing channel, < 2 segments),
// ParameterError for S <= 0.
ContinuousZeroStability ReduceContinuousZero(const records::TestRecord& record, double scale_factor,
                                             const DialRecordOptions& options);

// y = a + b (x − x0), x0 = the weighted mean of x.
struct LineFit {
  std::size_t n = 0;
  double x0 = 0.0;
  Estimate intercept;        // a (at x0)
  Estimate slope;            // b
  double birge_ratio = 1.0;  // √(χ²/(n − 2)), 1 for n = 2
};
// Weighted least squares with weights 1/u_k² (u_k > 0; all-zero u: unweighted with σ from
// the residuals). Throws ReductionError (naming `what`) for fewer than 2 points or all x equal.
LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y,
                const std::vector<double>& u, const std::string& what);

struct TemperatureCoefficients {
  LineFit bias;          // B1 vs T: m/s² per K
  LineFit scale_factor;  // S/S̄ − 1 vs T: per K
  double scale_factor_mean = 0.0;
  // B1_tc (µg/K; the handbook limit 1e-5 g/°F is 18 µg/K), S_tc (ppm/K), B1_at_T0 (g), T0 (K).
  Figures ToFigures() const;
};
// Sessions must carry temperature_K. Throws ReductionError for fewer than 2 temperatures.
TemperatureCoefficients ReduceTemperatureCoefficients(const std::vector<TiltSession>& sessions);

}  // namespace gyrolab::reduction
