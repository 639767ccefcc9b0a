#include "gyrolab/lab/test_stand.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

struct Outputs {
  Eigen::Vector3d w, f;
};

Outputs StandOutputs(const TestStandParameters& p, const Eigen::Vector3d& ia,
                     const Eigen::Vector3d& oa) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<TestStand>("stand", p));
  b.ExportInput("stand", "case_attitude", "attitude");
  sim::Simulator sim(b.Build());
  sim.context().FixInput("attitude", TestStand::AttitudeCommand(ia, oa));
  const auto w = sim.Evaluate("stand.w_ib_c");
  const auto f = sim.Evaluate("stand.f_ib_c");
  return {Eigen::Vector3d(w[0], w[1], w[2]), Eigen::Vector3d(f[0], f[1], f[2])};
}

TEST(TestStand, FeedsEarthRateAndGravityResolvedInCaseAxes) {
  TestStandParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  const double lat = units::RadiansFromDegrees(40.88);
  const double g = p.site.LocalGravity();
  const Eigen::Vector3d N(1, 0, 0), Up(0, 0, -1), W(0, -1, 0);
  // Position 3 of the six-position test: OA N, IA Up, SA W. IA senses ω_e sin λ (handbook
  // eq 49), OA senses ω_e cos λ, and the specific force (g up) lies along +IA.
  const Outputs pos3 = StandOutputs(p, Up, N);
  EXPECT_NEAR(pos3.w[0], earth::kEarthRate * std::sin(lat), 1e-18);
  EXPECT_NEAR(pos3.w[1], earth::kEarthRate * std::cos(lat), 1e-18);
  EXPECT_NEAR(pos3.w[2], 0.0, 1e-18);
  EXPECT_NEAR(pos3.f[0], g, 1e-12);
  EXPECT_NEAR(pos3.f.tail<2>().norm(), 0.0, 1e-12);
  // Position 5: OA Up, IA N, SA E: IA senses ω_e cos λ (eq 51), gravity along +OA.
  const Outputs pos5 = StandOutputs(p, N, Up);
  EXPECT_NEAR(pos5.w[0], earth::kEarthRate * std::cos(lat), 1e-18);
  EXPECT_NEAR(pos5.f[1], g, 1e-12);
  // Position 1: OA N, IA W, SA Down: no earth rate on IA, gravity along −SA.
  const Outputs pos1 = StandOutputs(p, W, N);
  EXPECT_NEAR(pos1.w[0], 0.0, 1e-18);
  EXPECT_NEAR(pos1.f[2], -g, 1e-12);
}

TEST(TestStand, AzimuthOfTheStandRotatesTheHorizontalEarthRate) {
  // With the stand's north mark 90° east of true north, "N" on the stand is true east: an IA
  // along the stand's N senses no earth rate.
  TestStandParameters p;
  p.site = earth::Site::AtDegrees(30.0);
  p.site.azimuth_rad = std::numbers::pi / 2;
  const Outputs o = StandOutputs(p, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, -1));
  EXPECT_NEAR(o.w[0], 0.0, 1e-18);
}

TEST(TestStand, MountingMisalignmentLeaksEarthRateIntoTheInputAxis) {
  // A rotation δ about OA tilts IA by δ toward SA: in position 1 (IA W, SA Down) IA then
  // picks up −δ·(vertical earth rate component along SA=Down) = δ ω_e sin λ for small δ.
  TestStandParameters p;
  p.site = earth::Site::AtDegrees(45.0);
  const double delta = 1e-4;
  p.mounting_misalignment = Eigen::Vector3d(0, delta, 0);
  const Outputs o = StandOutputs(p, Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 0, 0));
  const double down_rate = -earth::kEarthRate * std::sin(std::numbers::pi / 4);  // ω·Down
  // Case IA in n: R_nc e_ia with R = Rot(OA, δ): ia' = ia cos δ + (oa × ia) sin δ = ia − δ sa.
  EXPECT_NEAR(o.w[0], -delta * down_rate, 1e-12 * earth::kEarthRate);
}

TEST(TestStand, RejectsNonOrthogonalCommands) {
  EXPECT_THROW(TestStand::AttitudeCommand(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0)),
               ParameterError);
}

}  // namespace
}  // namespace gyrolab::lab
