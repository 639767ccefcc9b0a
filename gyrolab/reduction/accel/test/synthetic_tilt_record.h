#pragma once
// Test helper: dividing-head records of force-coil currents written from the eq-101 model
// independently of the reductions:
//   I = S0 (K0 + (1 + ΔK1) a_i + K2 a_i² + K3 a_i³ + M0 a_j + M1 a_i a_j + N0 a_k + N1 a_i a_k)
// with a = (a_i, a_j, a_k) the specific force in local g along (IA, PA, HA): up in case axes.
// Rotation about HA (tilt test): up = (sin α, cos α, 0); about IA (hinge test):
// up = (0, sin α, cos α). White current noise from a seeded RandomStream. Header-only.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::reduction::testing {

struct Eq101 {
  double S0 = 1.5e-3;  // A per local g (1.5 mA/g)
  double K0 = 0, dK1 = 0, K2 = 0, K3 = 0, M0 = 0, M1 = 0, N0 = 0, N1 = 0;  // g units
  double Current(const Eigen::Vector3d& a) const {
    const double ai = a(0), aj = a(1), ak = a(2);
    return S0 * (K0 + (1 + dK1) * ai + K2 * ai * ai + K3 * ai * ai * ai + M0 * aj + M1 * ai * aj +
                 N0 * ak + N1 * ai * ak);
  }
};

enum class Rotation { kAboutHa, kAboutIa };

inline Eigen::Vector3d UpInCase(Rotation r, double alpha) {
  return r == Rotation::kAboutHa ? Eigen::Vector3d(std::sin(alpha), std::cos(alpha), 0)
                                 : Eigen::Vector3d(0, std::sin(alpha), std::cos(alpha));
}

struct TiltRecordOptions {
  std::size_t samples = 100;  // per position
  double white_A = 0.0;       // σ per sample
  std::uint64_t seed = 1;
  double gravity_mps2 = 9.80222;
  double angle_scale = 1.0;  // multiplies the recorded dial angle (1/57.3: "radians" mistake)
};

inline records::TestRecord TiltRecord(const Eq101& m, Rotation rotation,
                                      const std::vector<double>& dial_deg,
                                      const TiltRecordOptions& o = {}) {
  records::TestRecord r;
  r.procedure = "accel-tilt";
  r.site.latitude_rad = 0.7;
  r.site.gravity_mps2 = o.gravity_mps2;
  r.source = "synthetic.csv";
  RandomStream noise(o.seed, "tilt-noise");
  records::Channel current{"torquer_current", {}}, angle{"head_angle_rad", {}};
  int k = 0;
  for (double d : dial_deg) {
    const double alpha = units::RadiansFromDegrees(d);
    const double i0 = m.Current(UpInCase(rotation, alpha));
    records::Segment seg;
    seg.position = ++k;
    seg.label = "dial " + std::to_string(d);
    seg.begin = current.values.size();
    for (std::size_t i = 0; i < o.samples; ++i) {
      r.time_s.push_back(static_cast<double>(r.time_s.size()));
      current.values.push_back(i0 + o.white_A * noise.Gaussian());
      angle.values.push_back(alpha * o.angle_scale);
    }
    seg.end = current.values.size();
    r.segments.push_back(seg);
  }
  r.readouts = {current, angle};
  return r;
}

}  // namespace gyrolab::reduction::testing
