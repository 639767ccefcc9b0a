#pragma once
// Six-position servo test reduction (handbook pp. 13-14): mass unbalance along SRA and IA,
// restraints, short-term and day-to-day repeatability of an uncaptured single-degree-of-
// freedom gyro on a servo table, from the table angle recorded against time. Derivation from
// figure 12's torque sum: docs/gyro/servo-test.md.
//
// The servo table turns the case about IA so that the float rests: the servo table rate
// S = −φ̇ (φ the table angle about +IA) equals the torque sum of figure 12 as a rate,
//   S = E_R + M_U + R,  E_R = ω_ie·IA (earth rate along IA), M_U = U_s a_i + U_i a_s,
// R the restraint. In the servo positions (records/servo_positions.h), with MU_IA = U_i g,
// MU_SA = −U_s g and c̄ the mean of cos φ over a timed window (a_s = ±g cos φ while the
// table turns about a horizontal IA):
//   S1 = +ω_e sin λ + R_IAV − MU_SA          S2 = −ω_e sin λ + R_IAV + MU_SA
//   S3 = +ω_e cos λ + R_SAVN + c̄ MU_IA      S4 = +ω_e cos λ + R_SAVN − c̄ MU_IA
//   S5 = −ω_e cos λ + R_SAVS + c̄ MU_IA      S6 = −ω_e cos λ + R_SAVS − c̄ MU_IA
// so that (c̄ = 1) MU_SA = ω_e sin λ − (S1 − S2)/2, R_IAV = (S1 + S2)/2,
// MU_IA = (S3 − S4 + S5 − S6)/4, R_SAVN = (S3 + S4)/2 − ω_e cos λ, R_SAVS = (S5 + S6)/2 + ω_e cos
// λ. Each series is solved by least squares over all its timings (the five unknowns above); the
// figures are the means over series.
//
// Timings: in each segment the table angle (unwrapped, in its direction of motion) crosses
// the marks m·α of the precise angle α; the crossing times are interpolated linearly between
// samples, the first mark after the segment start begins the timing ("after the table has
// turned through null"), and `timings` consecutive intervals T_j give S_j = α/T_j (signed).
//
// Uncertainty: per series σ̂²(AᵀA)⁻¹ from the timing residuals; for the means over N ≥ 2
// series the larger of the standard error s/√N of the series values (includes day-to-day
// changes) and the within-series one √(Σ σ²_series)/N, and for one series the series
// covariance. Short-term repeatability: the pooled standard
// deviation of the timings about their position means. Day-to-day repeatability: the
// standard deviation of each coefficient over the series.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct ServoReductionOptions {
  std::string angle_channel = "table_angle_rad";  // table angle readout, rad
  double precise_angle_rad = 0.0;                 // α (> 0); the handbook's is 1°
  int timings = 5;                                // per position (>= 1)
  void Validate() const;
};

// One timed drift through the precise angle.
struct ServoTiming {
  int series = 0, position = 0;
  double interval_s = 0;        // T_j
  double table_rate = 0;        // S_j, rad/s (servo table rate: −φ̇)
  double window_start_rad = 0;  // table angle at the start and end of the window
  double window_end_rad = 0;
  double mean_cos = 1;  // c̄ over the window
};

struct ServoSeries {
  int series = 0;
  // R_IAV, R_SAVN, R_SAVS, MU_IA, MU_SA (rad/s) and their covariance.
  Eigen::Matrix<double, 5, 1> values = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Matrix<double, 5, 5> covariance = Eigen::Matrix<double, 5, 5>::Zero();
  double position_rate[6] = {0, 0, 0, 0, 0, 0};  // mean S per position, rad/s
};

struct ServoTestResult {
  Estimate R_IAV, R_SAVN, R_SAVS, MU_IA, MU_SA;  // means over series, rad/s
  double short_term_sigma = 0;                   // pooled σ of the timings, rad/s
  // Day-to-day: σ over series of R_IAV, R_SAVN, R_SAVS, MU_IA, MU_SA (NaN for one series).
  Eigen::Matrix<double, 5, 1> day_to_day = Eigen::Matrix<double, 5, 1>::Zero();
  std::vector<ServoSeries> series;
  std::vector<ServoTiming> timings;
  std::vector<std::string> quality_flags;

  // deg/h: R_IAV, R_SAVN, R_SAVS, MU_IA, MU_SA, short_term_sigma, and the day-to-day σ of
  // each as "<name>_day_to_day" when there are >= 2 series.
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for a record without the angle channel or with bad segments;
// ReductionError (what, where, how to fix) for a segment position that is not 1-6 or
// 10·series + (1-6), a series missing a position or holding one twice, a segment whose table
// does not turn through timings + 1 precise angles, a segment without samples or with
// non-finite angles; ParameterError for bad options.
ServoTestResult ReduceServoTest(const records::TestRecord& record,
                                const ServoReductionOptions& options);

// The timings of one segment (exposed for tests and the report).
std::vector<ServoTiming> TimeSegment(const records::TestRecord& record,
                                     const records::Segment& segment,
                                     const std::vector<double>& angle_rad,
                                     const ServoReductionOptions& options);

}  // namespace gyrolab::reduction
