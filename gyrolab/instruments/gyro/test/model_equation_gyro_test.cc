// Rung 1 as a diagram: the capture current of the model equation and the random drift of
// rung 3, sample for sample.
#include "gyrolab/instruments/gyro/model_equation_gyro.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

std::shared_ptr<const sim::Diagram> Driven(std::shared_ptr<const sim::Diagram> gyro,
                                           const Eigen::Vector3d& w, const Eigen::Vector3d& f) {
  sim::DiagramBuilder b("root");
  b.Add(std::move(gyro));
  b.Add(std::make_shared<blocks::Constant>("rate", w));
  b.Add(std::make_shared<blocks::Constant>("force", f));
  b.Connect("rate", "y", "gyro", "w_ib_c");
  b.Connect("force", "y", "gyro", "f_ib_c");
  b.ExportOutput("gyro", "torquer_current", "current");
  b.ExportOutput("gyro", "random_drift", "random_drift");
  return b.Build();
}

TEST(ModelEquationGyro, CurrentIsTheModelEquationInEveryOrientation) {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.angle_random_walk = 0.0;
  p.markov_sigma = 0.0;
  p.torquer_cubic_nonlinearity = 0.5;
  const Eigen::Vector3d cases[][2] = {
      {Eigen::Vector3d(7.0e-5, 1e-5, -3e-5), Eigen::Vector3d(0, 0, 9.8)},
      {Eigen::Vector3d(-4.0e-5, 0, 2e-5), Eigen::Vector3d(9.8, 0, 0)},
      {Eigen::Vector3d(1.0e-3, 0, 0), Eigen::Vector3d(5.0, 2.0, 7.0)}};
  for (const auto& inputs : cases) {
    sim::Simulator sim(Driven(BuildModelEquationGyro(p), inputs[0], inputs[1]),
                       {.step_ns = 1'000'000});
    sim.AdvanceTo(SecondsToNs(0.01));
    EXPECT_EQ(sim.Evaluate("current")[0], CaptureCurrent(p, SensedRate(p, inputs[0], inputs[1])));
  }
}

TEST(ModelEquationGyro, RandomDriftIsRung3sSampleForSampleForTheSameSeed) {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.angle_random_walk = (0.003 * units::deg_per_sqrt_h).si();  // 0.003 °/√h
  p.markov_sigma = (0.002 * units::deg_per_h).si();
  p.markov_correlation_time = 100.0;
  p.noise_period_s = 0.01;
  const Eigen::Vector3d w(7e-5, 0, 0), f(0, 0, 9.8);
  sim::Simulator fast(Driven(BuildModelEquationGyro(p), w, f), {.step_ns = 10'000'000}, 7);
  sim::Simulator full(Driven(BuildCapturedFloatedGyro(p), w, f), {.step_ns = 100'000}, 7);
  double sum_square = 0.0;
  for (int k = 1; k <= 50; ++k) {
    const TimeNs t = k * 10'000'000 + 5'000'000;
    fast.AdvanceTo(t);
    full.AdvanceTo(t);
    const double a = fast.Evaluate("random_drift")[0];
    EXPECT_EQ(a, full.Evaluate("random_drift")[0]) << k;
    EXPECT_EQ(fast.Evaluate("current")[0], CaptureCurrent(p, SensedRate(p, w, f) + a)) << k;
    sum_square += a * a;
  }
  EXPECT_GT(sum_square, 0.0);  // the noise is on
}

}  // namespace
}  // namespace gyrolab::instruments
