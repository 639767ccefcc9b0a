// Fault signatures end to end (handbook fig 22-28): a rung-1 gyro with an injected fault
// tumbles with OA horizontal (N), its capture current read by the lab meter; the drift-
// signature diagnosis of the record names the fault, and says nothing of a healthy gyro.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/instruments/gyro/model_equation_gyro.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/series/drift/drift_signature.h"
#include "gyrolab/sim/block.h"

namespace gyrolab {
namespace {

namespace u = gyrolab::units;

constexpr double kCycle = 3600.0;

// A test-only tumbling stand: OA along North, the case turned about it at the commanded
// table_rate (rad/s); IA = cos θ E − sin θ Down.
class TumblingStand final : public sim::Block {
 public:
  explicit TumblingStand(const earth::Site& site) : Block("stand") {
    table_rate_in_ = DeclareInputPort("table_rate", 1, /*feedthrough=*/true);
    DeclareContinuousState(1);
    w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
    f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
    R_nc_out_ = DeclareOutputPort("R_nc", 9);
    w_ie_n_ = earth::EarthRateNed(site.latitude_rad);
    f_n_ = Eigen::Vector3d(0, 0, -site.LocalGravity());
  }
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override {
    xdot[0] = c.scalar_input(table_rate_in_);
  }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override {
    const double theta = c.xc()[0];
    Eigen::Matrix3d R;  // columns IA, OA, SA in NED
    R.col(0) =
        std::cos(theta) * Eigen::Vector3d::UnitY() - std::sin(theta) * Eigen::Vector3d::UnitZ();
    R.col(1) = Eigen::Vector3d::UnitX();
    R.col(2) = R.col(0).cross(R.col(1));
    Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
        R.transpose() * w_ie_n_ + Eigen::Vector3d(0, c.scalar_input(table_rate_in_), 0);
    Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R.transpose() * f_n_;
    Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R;
  }

 private:
  Eigen::Vector3d w_ie_n_, f_n_;
  sim::InputPort table_rate_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_;
};

instruments::FloatedGyroParameters Gyro() {
  instruments::FloatedGyroParameters g = instruments::NavigationGradeFloatedGyro();
  g.noise_period_s = 0.1;
  return g;
}

reduction::drift::SignatureResult Diagnose(const instruments::FloatedGyroParameters& gyro,
                                           const instruments::DriftFaults& faults,
                                           std::uint64_t seed, double slew_period_s = 0.0) {
  const earth::Site site = earth::Site::AtDegrees(40.88);
  const lab::TestRig rig =
      lab::Mount(instruments::BuildModelEquationGyro(gyro, "gyro", faults),
                 std::make_shared<TumblingStand>(site), site, {{"torquer_current", 1'000'000'000}});
  procedures::Procedure p{"tumbling drift run", {}};
  p.steps.push_back(
      {"tumble", 0, procedures::Command{"table_rate", {2 * std::numbers::pi / kCycle}}});
  p.steps.push_back({"two cycles", 0, procedures::Record{2 * kCycle, 1.0}});
  procedures::RunOptions options;
  options.seed = seed;
  options.simulator.step_ns = 100'000'000;
  options.truth = {};
  const records::TestRecord record = procedures::Run(p, rig, options);
  std::vector<double> rate = record.Readout("torquer_current").values;
  for (double& x : rate) x = (x * gyro.RateScaleFactor() * u::rad_per_s).in(u::deg_per_h);
  reduction::drift::SignatureOptions o;
  o.cycle_s = kCycle;
  o.slew_period_s = slew_period_s;
  return reduction::drift::DiagnoseDriftSignature(rate, 1.0, o);
}

std::string Faults(const reduction::drift::SignatureResult& r) {
  std::string s;
  for (const auto& f : r.findings) s += f.fault + " (" + f.evidence + "); ";
  return s;
}

double DegPerH(double v) { return (v * u::deg_per_h).si(); }

TEST(DriftFaults, AHealthyGyroShowsNoFault) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto r = Diagnose(Gyro(), {}, seed, 600.0);
    EXPECT_TRUE(r.findings.empty()) << "seed " << seed << ": " << Faults(r);
  }
}

TEST(DriftFaults, EachInjectedFaultIsNamed) {
  instruments::FloatedGyroParameters aniso = Gyro();
  aniso.anisoelastic = (0.05 * u::deg_per_h_per_g2).si();
  EXPECT_TRUE(Diagnose(aniso, {}, 4).Has("anisoelasticity"));

  instruments::DriftFaults friction;
  friction.friction.rate_per_hour = 1.0;
  friction.friction.duration_s = 90.0;
  friction.friction.amplitude = DegPerH(0.3);
  const auto rf = Diagnose(Gyro(), friction, 5);
  EXPECT_TRUE(rf.Has("friction-binding")) << Faults(rf);

  instruments::DriftFaults bubble;
  bubble.gas_bubble.amplitude = DegPerH(0.05);
  bubble.gas_bubble.period_s = 300.0;
  bubble.gas_bubble.trigger_angle_rad = 1.0;
  const auto rb = Diagnose(Gyro(), bubble, 6);
  EXPECT_TRUE(rb.Has("gas-bubble")) << Faults(rb);
  EXPECT_FALSE(rb.Has("mass-shift")) << Faults(rb);

  instruments::DriftFaults shift;
  shift.mass_shift.drift_step = DegPerH(0.06);
  const auto rs = Diagnose(Gyro(), shift, 7);
  EXPECT_TRUE(rs.Has("mass-shift")) << Faults(rs);
  EXPECT_FALSE(rs.Has("gas-bubble")) << Faults(rs);

  instruments::DriftFaults warm;
  warm.flotation.temperature_offset_K = 2.0;
  warm.flotation.drift_per_kelvin = DegPerH(0.025);
  warm.flotation.slew_period_s = 600.0;
  const auto rt = Diagnose(Gyro(), warm, 8, 600.0);
  EXPECT_TRUE(rt.Has("flotation-temperature")) << Faults(rt);
}

}  // namespace
}  // namespace gyrolab
