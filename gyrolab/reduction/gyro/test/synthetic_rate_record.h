#pragma once
// Test helper: a TestRecord of capture currents generated from known gyro coefficients with the
// model the rate-test reductions invert (docs/gyro/six-position-rate.md):
//   J = (ω_ie·ia + R + U_s a_i + U_i a_s + S a_i a_s) / K,  U_i = MU_IA/g, U_s = −MU_SA/g,
// a_i = f·ia, a_s = f·sa, f = g·Up, plus white and first-order Gauss-Markov current noise drawn
// from a seeded RandomStream (core/random.h). Header-only, for tests.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/records/six_position.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::reduction::testing {

// Coefficients of the gyro, SI.
struct GyroCoefficients {
  double K = 0.0;      // torquer scale factor, rad/s per A
  double R = 0.0;      // restraint, rad/s (unless a segment overrides it)
  double MU_IA = 0.0;  // mass unbalance along IA, drift at 1 local g, rad/s
  double MU_SA = 0.0;  // mass unbalance along SA, drift at 1 local g, rad/s
  double S = 0.0;      // anisoelastic coefficient, rad/s per (m/s²)²
};

// A typical floated rate-integrating gyro (°/h-class drifts, K = 0.6 °/h/mA).
inline GyroCoefficients TypicalGyro() {
  GyroCoefficients c;
  c.K = (0.6 * units::deg_per_h_per_mA).si();
  c.R = (0.10 * units::deg_per_h).si();
  c.MU_IA = (0.35 * units::deg_per_h).si();
  c.MU_SA = (-0.22 * units::deg_per_h).si();
  c.S = 0.0;
  return c;
}

struct SyntheticSegment {
  int position = 0;
  records::GyroOrientation orientation;
  std::optional<double> restraint;  // rad/s; overrides GyroCoefficients::R in this segment
};

struct SyntheticOptions {
  double latitude_deg = 40.88;
  double gravity_mps2 = 9.80222;
  std::size_t samples = 200;  // per segment
  double period_s = 1.0;      // sample period
  double white_A = 0.0;       // σ of white current noise per sample, A
  double markov_A = 0.0;      // steady-state σ of Gauss-Markov current noise, A
  double markov_tau_s = 1.0;  // its correlation time, s
  double ramp_A_per_s = 0.0;  // linear drift of the current over the whole record, A/s
  std::uint64_t seed = 1;
  bool same_noise_in_every_segment = false;  // restart the noise stream at each segment
};

// Noise-free capture current (A) of the model above in orientation `o`.
inline double ModelCurrent(const GyroCoefficients& c, const records::GyroOrientation& o,
                           double restraint, double latitude_rad, double g) {
  const Eigen::Vector3d f_n(0.0, 0.0, -g);
  const double a_i = f_n.dot(o.ia_n);
  const double a_s = f_n.dot(o.sa_n());
  const double U_i = c.MU_IA / g;
  const double U_s = -c.MU_SA / g;
  const double rate = earth::EarthRateNed(latitude_rad).dot(o.ia_n);
  return (rate + restraint + U_s * a_i + U_i * a_s + c.S * a_i * a_s) / c.K;
}

// The six handbook positions with restraints R_SAV (1, 2), R_IAV (3, 4), R_OAV (5, 6), rad/s.
inline std::vector<SyntheticSegment> SixPositionSegments(std::optional<double> R_SAV = {},
                                                         std::optional<double> R_IAV = {},
                                                         std::optional<double> R_OAV = {}) {
  std::vector<SyntheticSegment> segments;
  for (int p = 1; p <= 6; ++p) {
    SyntheticSegment s;
    s.position = p;
    s.orientation = records::SixPositionOrientation(p);
    s.restraint = p <= 2 ? R_SAV : (p <= 4 ? R_IAV : R_OAV);
    segments.push_back(s);
  }
  return segments;
}

// Orientation with OA along `oa_n` and IA = cos θ·u + sin θ·v, θ = angle_rad, for unit vectors
// u, v perpendicular to each other and to oa_n.
inline records::GyroOrientation Tilted(const Eigen::Vector3d& oa_n, const Eigen::Vector3d& u_n,
                                       const Eigen::Vector3d& v_n, double angle_rad) {
  records::GyroOrientation o;
  o.oa_n = oa_n;
  o.ia_n = std::cos(angle_rad) * u_n + std::sin(angle_rad) * v_n;
  return o;
}

inline records::TestRecord MakeRateTestRecord(const std::vector<SyntheticSegment>& segments,
                                              const GyroCoefficients& c,
                                              const SyntheticOptions& options) {
  records::TestRecord record;
  record.procedure = "six-position-rate";
  record.source = "synthetic";
  record.site.latitude_rad = (options.latitude_deg * units::deg).si();
  record.site.gravity_mps2 = options.gravity_mps2;
  RandomStream noise(options.seed, "synthetic/current_noise");
  const double phi = std::exp(-options.period_s / options.markov_tau_s);
  double markov = options.markov_A * noise.Gaussian();  // stationary start
  records::Channel current{"torquer_current", {}};
  for (const SyntheticSegment& s : segments) {
    records::Segment segment;
    segment.position = s.position;
    segment.orientation = s.orientation;
    segment.label = s.position >= 1 && s.position <= 6 &&
                            s.orientation.ia_n == records::SixPositionOrientation(s.position).ia_n
                        ? records::SixPositionLabel(s.position)
                        : "segment " + std::to_string(record.segments.size() + 1);
    segment.begin = current.values.size();
    const double J = ModelCurrent(c, s.orientation, s.restraint.value_or(c.R),
                                  record.site.latitude_rad, options.gravity_mps2);
    if (options.same_noise_in_every_segment) {
      noise = RandomStream(options.seed, "synthetic/current_noise");
      markov = options.markov_A * noise.Gaussian();
    }
    for (std::size_t i = 0; i < options.samples; ++i) {
      const double t = options.period_s * static_cast<double>(current.values.size());
      record.time_s.push_back(t);
      current.values.push_back(J + options.white_A * noise.Gaussian() + markov +
                               options.ramp_A_per_s * t);
      markov = phi * markov + std::sqrt(1.0 - phi * phi) * options.markov_A * noise.Gaussian();
    }
    segment.end = current.values.size();
    record.segments.push_back(segment);
  }
  record.readouts.push_back(current);
  return record;
}

}  // namespace gyrolab::reduction::testing
