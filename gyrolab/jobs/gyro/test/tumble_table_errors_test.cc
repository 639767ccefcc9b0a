// Fingerprints of the tumble table's own errors in the harmonic coefficients (derivations:
// docs/gyro/tumble-test.md, "Table errors"): each error injected alone into the noise-free rung-3
// simulation, the coefficients compared with the run on the ideal table.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/jobs/gyro/tumble_job.h"
#include "gyrolab/lab/tumble_table.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

TumbleScenario QuietShipped() {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/tumble.toml";
  TumbleScenario s = ParseTumbleScenario(scenario::ReadScenarioText(path), path);
  s.gyro.angle_random_walk = 0.0;
  s.gyro.markov_sigma = 0.0;
  s.procedure.revolutions = 1;
  return s;
}

// (a0, a1, b1, a2, b2), rad/s.
Eigen::Matrix<double, 5, 1> Coefficients(const TumbleRun& run) {
  const auto& h = run.reduction.harmonics;
  Eigen::Matrix<double, 5, 1> c;
  c << run.reduction.mean.value, h[0].cos_term.value, h[0].sin_term.value, h[1].cos_term.value,
      h[1].sin_term.value;
  return c;
}

// Loop settling, integrating-readout and second-order terms: well below 1e-5 °/h here.
constexpr double kTolDegPerH = 2e-5;

void ExpectShift(const Eigen::Matrix<double, 5, 1>& measured,
                 const Eigen::Matrix<double, 5, 1>& expected, const char* what) {
  const char* names[] = {"a0", "a1", "b1", "a2", "b2"};
  const double dph = u::deg_per_h.si();
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(measured[i] / dph, expected[i] / dph, kTolDegPerH) << what << " " << names[i];
}

// Table axis misalignment α (rotation vector, NED): IA(θ) = Exp([α×])(cos θ IA0 − sin θ SA0),
// so the earth rate adds ω_ie·(α × IA(θ)):  Δa1 = α·(IA0 × ω_ie),  Δb1 = −α·(SA0 × ω_ie), the
// mean and the second harmonic unchanged (gravity's tilt changes U·G by U g α ≈ 1e-5 °/h).
// Polar: α about East reads as MU_SA, α about IA0 as MU_IA — an axis error looks like mass
// unbalance. Equatorial: it adds to the earth-rate harmonic (the K check).
TEST(TumbleTableErrors, AxisMisalignmentPutsEarthRateIntoTheFirstHarmonic) {
  TumbleScenario s = QuietShipped();
  const double lat = s.table.site.latitude_rad;
  const double we = earth::kEarthRate;
  const Eigen::Vector3d w_ie(we * std::cos(lat), 0.0, -we * std::sin(lat));
  const Eigen::Vector3d alpha = Eigen::Vector3d(60.0, -100.0, 40.0) * u::arcsec.si();
  for (lab::TumbleAxis axis : {lab::TumbleAxis::kPolar, lab::TumbleAxis::kEquatorial}) {
    const auto ideal = Coefficients(RunTumble(s, axis, 1));
    TumbleScenario t = s;
    t.table.axis_misalignment = alpha;
    const auto tilted = Coefficients(RunTumble(t, axis, 1));
    const Eigen::Matrix3d R0 = lab::TumbleTable::NominalAttitude(axis, lat);
    Eigen::Matrix<double, 5, 1> expected = Eigen::Matrix<double, 5, 1>::Zero();
    expected[1] = alpha.dot(R0.col(0).cross(w_ie));
    expected[2] = -alpha.dot(R0.col(2).cross(w_ie));
    ExpectShift(tilted - ideal, expected, axis == lab::TumbleAxis::kPolar ? "polar" : "equatorial");
    EXPECT_GT(expected.norm() / u::deg_per_h.si(), 100 * kTolDegPerH);  // visible
  }
}

// Encoder error: the readout θ_r = θ + e sin(θ + ψ), so the fit sees y(θ_r − e sin(θ_r + ψ)) ≈
// y(θ_r) − e sin(θ_r + ψ) y'(θ_r). With the first harmonic (a1, b1):
//   Δa0 = (e/2)(a1 cos ψ − b1 sin ψ),  Δa2 = −(e/2)(a1 cos ψ + b1 sin ψ),
//   Δb2 = (e/2)(a1 sin ψ − b1 cos ψ),  Δa1 = Δb1 = O(e²)
// — the first harmonic leaks into the fixed drift and the anisoelastic terms. Equatorial, where
// the first harmonic holds the whole earth rate (≈ 15 °/h), makes it visible.
TEST(TumbleTableErrors, EncoderErrorMovesTheFirstHarmonicIntoTheMeanAndTheSecond) {
  TumbleScenario s = QuietShipped();
  const auto axis = lab::TumbleAxis::kEquatorial;
  const auto ideal = Coefficients(RunTumble(s, axis, 1));
  const double e = 100.0 * u::arcsec.si(), psi = 30.0 * u::kRadiansPerDegree;
  TumbleScenario t = s;
  t.table.encoder_error = e;
  t.table.encoder_error_phase = psi;
  const auto read = Coefficients(RunTumble(t, axis, 1));
  const double a1 = ideal[1], b1 = ideal[2];
  Eigen::Matrix<double, 5, 1> expected;
  expected << 0.5 * e * (a1 * std::cos(psi) - b1 * std::sin(psi)), 0.0, 0.0,
      -0.5 * e * (a1 * std::cos(psi) + b1 * std::sin(psi)),
      0.5 * e * (a1 * std::sin(psi) - b1 * std::cos(psi));
  ExpectShift(read - ideal, expected, "encoder");
  EXPECT_GT(expected.norm() / u::deg_per_h.si(), 100 * kTolDegPerH);
}

// Rate ripple φ̇ = Ω(1 + r sin θ): the fit is against the measured angle, so the ripple only
// modulates the loop's lag angle Ωτ(1 + r sin θ): per direction ∓(Ωτ r/2)(a1, b1) moves into
// the mean and the second harmonic, opposite for CW and CCW — the CW/CCW mean cancels it
// (here Ωτ r/2 |A1| ≈ 1e-6 °/h even per direction). No fingerprint in the coefficients.
TEST(TumbleTableErrors, RateRippleLeavesTheCoefficients) {
  TumbleScenario s = QuietShipped();
  for (lab::TumbleAxis axis : {lab::TumbleAxis::kPolar, lab::TumbleAxis::kEquatorial}) {
    const auto ideal = Coefficients(RunTumble(s, axis, 1));
    TumbleScenario t = s;
    t.table.rate_ripple = 1e-3;
    const auto rippled = Coefficients(RunTumble(t, axis, 1));
    ExpectShift(rippled - ideal, Eigen::Matrix<double, 5, 1>::Zero(), "ripple");
  }
}

}  // namespace
}  // namespace gyrolab::jobs
