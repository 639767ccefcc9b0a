// Centrifuge, added-weight rig and loaded beam against their closed forms: centripetal ω²r
// along IA plus gravity along PA, rate and radius errors, the emulated n·g load, the beam's
// end slope W L²/(2EI), and the configuration errors.
#include "gyrolab/lab/centrifuge.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/lab/added_weight.h"
#include "gyrolab/lab/loaded_beam.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

struct Outputs {
  Eigen::Vector3d w, f;
  Eigen::VectorXd extra;  // the scalar outputs after R_nc
};

// Runs `block` with root inputs `inputs` (name, value) for t_s and reads w, f and `extra`.
Outputs RunFixture(std::shared_ptr<sim::Block> block,
                   const std::vector<std::pair<std::string, double>>& inputs,
                   const std::vector<std::string>& extra, double t_s) {
  sim::DiagramBuilder b("root");
  const std::string name = block->name();
  b.Add(block);
  for (const auto& [port, v] : inputs) b.ExportInput(name, port, port);
  sim::SimulatorOptions options;
  options.step_ns = 1'000'000;
  sim::Simulator sim(b.Build(), options);
  for (const auto& [port, v] : inputs)
    sim.context().FixInput(port, Eigen::VectorXd::Constant(1, v));
  sim.AdvanceTo(SecondsToNs(t_s));
  const auto w = sim.Evaluate(name + ".w_ib_c");
  const auto f = sim.Evaluate(name + ".f_ib_c");
  Outputs o{Eigen::Vector3d(w[0], w[1], w[2]), Eigen::Vector3d(f[0], f[1], f[2]),
            Eigen::VectorXd(static_cast<Eigen::Index>(extra.size()))};
  for (std::size_t i = 0; i < extra.size(); ++i)
    o.extra[static_cast<Eigen::Index>(i)] = sim.Evaluate(name + "." + extra[i])[0];
  return o;
}

TEST(Centrifuge, CentripetalAccelerationAlongIaAndGravityAlongPa) {
  CentrifugeParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  p.radius_m = 1.5;
  const double omega = 2 * kPi;  // 1 rev/s: ω² r = 59.2 m/s² ≈ 6 g
  const double g = p.site.LocalGravity();
  const Outputs o =
      RunFixture(std::make_shared<Centrifuge>("c", p), {{Centrifuge::kRateCommand, omega}},
                 {"angle", "rate", "radius"}, 1.3);
  EXPECT_NEAR(o.f[0], omega * omega * 1.5, 1e-9);
  EXPECT_NEAR(o.f[1], g, 1e-9);
  EXPECT_NEAR(o.f[2], 0.0, 1e-9);
  EXPECT_NEAR(CentripetalAcceleration(omega, 1.5), omega * omega * 1.5, 1e-15);
  // The arm turns about PA (up): w_PA = ω + ω_e sin λ.
  EXPECT_NEAR(o.w[1], omega + earth::kEarthRate * std::sin(p.site.latitude_rad), 1e-12);
  EXPECT_NEAR(o.extra[0], omega * 1.3, 1e-9);
  EXPECT_DOUBLE_EQ(o.extra[1], omega);
  EXPECT_DOUBLE_EQ(o.extra[2], 1.5);
  EXPECT_NEAR((p.NominalSpecificForce(omega) - o.f).norm(), 0.0, 1e-9);
}

TEST(Centrifuge, RadiusAndRateErrorsAreTruthNotReadouts) {
  CentrifugeParameters p;
  p.radius_m = 1.0;
  p.radius_error_m = 1e-4;
  p.rate_scale_error = 1e-5;
  p.rate_offset = 1e-6;
  const double omega = 3.0;
  const Outputs o = RunFixture(std::make_shared<Centrifuge>("c", p),
                               {{Centrifuge::kRateCommand, omega}}, {"rate", "radius"}, 0.5);
  const double w_true = (1 + 1e-5) * omega + 1e-6;
  EXPECT_NEAR(o.f[0], w_true * w_true * (1.0 + 1e-4), 1e-9);
  EXPECT_NEAR((p.TrueSpecificForce(omega) - o.f).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(o.extra[0], omega);
  EXPECT_DOUBLE_EQ(o.extra[1], 1.0);
}

TEST(Centrifuge, RadiusOfZeroIsAConfigurationErrorNamingTheKey) {
  CentrifugeParameters p;
  p.radius_m = 0.0;
  EXPECT_THAT([&] { p.Validate(); }, ::testing::ThrowsMessage<ParameterError>(
                                         ::testing::HasSubstr("centrifuge radius_m")));
  EXPECT_THROW(Centrifuge("c", p), ParameterError);
}

TEST(AddedWeightRig, EmulatesNTimesTheTiltSpecificForce) {
  AddedWeightParameters p;
  p.head.site = earth::Site::AtDegrees(40.88);
  p.head.geometry = HingeAxisTiltGeometry();
  const double g = p.head.site.LocalGravity(), alpha = kPi / 3, n = 4.0;
  const Outputs o =
      RunFixture(std::make_shared<AddedWeightRig>("w", p),
                 {{AddedWeightRig::kDialAngle, alpha}, {AddedWeightRig::kLoadFactor, n}},
                 {"angle", "load_factor"}, 0.01);
  EXPECT_NEAR(o.f[0], n * g * std::sin(alpha), 1e-12);
  EXPECT_NEAR(o.f[1], n * g * std::cos(alpha), 1e-12);
  EXPECT_NEAR(o.f[2], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(o.extra[1], n);
  EXPECT_NEAR(o.w.norm(), earth::kEarthRate, 1e-15);
}

TEST(LoadedBeam, EndSlopeIsWLSquaredOverTwoEI) {
  LoadedBeamParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  p.length_m = 0.4;
  p.flexural_rigidity = 2.0e3;
  const double g = p.site.LocalGravity(), m = 0.01;
  const double theta = m * g * 0.16 / (2 * 2.0e3);
  EXPECT_NEAR(p.Slope(m), theta, 1e-18);
  const Outputs o = RunFixture(std::make_shared<LoadedBeam>("b", p), {{LoadedBeam::kLoad, m}},
                               {"load", "slope"}, 0.01);
  // Zero-g base: A_i = g sin θ ≈ g θ ("one radian is equivalent to one g").
  EXPECT_NEAR(o.f[0], g * std::sin(theta), 1e-15);
  EXPECT_NEAR(o.f[1], g * std::cos(theta), 1e-12);
  EXPECT_NEAR(o.extra[1], theta, 1e-18);
  EXPECT_NEAR(p.InputIncrement(m, m), g * (std::sin(2 * theta) - std::sin(theta)), 1e-18);
  p.length_m = -1;
  EXPECT_THROW(p.Validate(), ParameterError);
}

}  // namespace
}  // namespace gyrolab::lab
