// Pivot stiction of the floated gyro (docs/reference/models/floated-gyro.md): the elasto-plastic
// torque, the quasi-static play operator, and the captured loop holding or following rate steps.
#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/instruments/gyro/error_mechanisms.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

constexpr double kDegPerH = units::deg_per_h.si();

TEST(Stiction, TorqueSaturatesAtTheBreakawayTorqueBeyondThePreslidingAngle) {
  GyroErrorMechanisms m;
  m.stiction_torque = 2e-9;
  m.stiction_presliding_angle = 1e-11;
  EXPECT_DOUBLE_EQ(StictionTorque(m, 0.5e-11, 0.0), -1e-9);  // elastic: −M_s (θ − a)/z
  EXPECT_DOUBLE_EQ(StictionTorque(m, 5e-11, 0.0), -2e-9);    // sliding: −M_s
  EXPECT_DOUBLE_EQ(StictionTorque(m, -5e-11, 0.0), 2e-9);
  EXPECT_NEAR(StictionAnchor(m, 5e-11, 0.0), 4e-11, 1e-25);  // anchor follows to θ − z
  EXPECT_DOUBLE_EQ(StictionAnchor(m, 0.5e-11, 0.0), 0.0);    // inside: stays
  m.stiction_torque = 0.0;
  EXPECT_EQ(StictionTorque(m, 1.0, 0.0), 0.0);
}

TEST(Stiction, QuasiStaticIndicatedRateIsAPlayOperator) {
  const double w = 1.0;
  double x = 0.0;
  x = StictionIndicatedRate(x, 10.0, w);  // approached from below: lags by w
  EXPECT_DOUBLE_EQ(x, 9.0);
  x = StictionIndicatedRate(x, 10.5, w);  // a smaller step the same way follows it fully
  EXPECT_DOUBLE_EQ(x, 9.5);
  x = StictionIndicatedRate(x, 9.0, w);  // reversing by less than 2w: stuck
  EXPECT_DOUBLE_EQ(x, 9.5);
  x = StictionIndicatedRate(x, 7.0, w);  // past the band: lags by w from above
  EXPECT_DOUBLE_EQ(x, 8.0);
}

TEST(Stiction, RejectsANonPositivePreslidingAngleNamingTheField) {
  GyroErrorMechanisms m;
  m.stiction_presliding_angle = 0.0;
  try {
    m.Validate();
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("stiction_presliding_angle"), std::string::npos);
  }
}

// The captured loop with pivot stiction holds the current for an input change inside the
// band 2w = 2 M_s/H and follows a larger one to the band's edge, i = (ω ∓ w)/K, plus the
// loop's overshoot past the edge (the float sticks where it turns; the compensated loop
// overshoots by < 1 % of the travel) — the play operator StictionIndicatedRate.
TEST(Stiction, CapturedLoopHoldsInsideTheBandAndFollowsToItsEdge) {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.angle_random_walk = 0.0;
  p.markov_sigma = 0.0;
  p.fixed_drift = 0.0;  // the sensed rate is the input (no specific force)
  const double w = 0.02 * kDegPerH;
  p.mechanisms.stiction_torque = w * p.AngularMomentum();
  sim::DiagramBuilder b("root");
  b.Add(BuildCapturedFloatedGyro(p, "gyro"));
  b.Add(std::make_shared<blocks::Constant>("force", Eigen::Vector3d::Zero()));
  b.Connect("force", "y", "gyro", "f_ib_c");
  b.ExportInput("gyro", "w_ib_c", "rate");
  b.ExportOutput("gyro", "torquer_current", "current");
  sim::Simulator sim(b.Build(), {.step_ns = 100'000});
  const double K = p.RateScaleFactor();
  double t = 0.0;
  // Indicated rate K i in units of w, 1 s after setting the input to x·w.
  auto indicated = [&](double x) {
    sim.context().FixInput("rate", Eigen::Vector3d(x * w, 0, 0));
    t += 1.0;
    sim.AdvanceTo(SecondsToNs(t));
    return sim.Evaluate("current")[0] * K / w;
  };
  // From rest, 0.5 w: stuck at null (the pivot's elastic leak A K_p K_T z / M_s ≈ 2 %).
  EXPECT_NEAR(indicated(0.5), 0.0, 0.03);
  // 3 w: slides 2 w and stops at the lower edge 3 − 1 = 2 (plus overshoot).
  const double a = indicated(3.0);
  EXPECT_GE(a, 2.0 - 0.02);
  EXPECT_LE(a, 2.0 + 0.05);
  // Back by 1.5 w, inside the band: stuck.
  EXPECT_NEAR(indicated(1.5) - a, 0.0, 0.05);
  // −2 w: slides down to the upper edge −2 + 1 = −1 (minus overshoot).
  const double c = indicated(-2.0);
  EXPECT_LE(c, -1.0 + 0.02);
  EXPECT_GE(c, -1.0 - 0.05);
}

}  // namespace
}  // namespace gyrolab::instruments
