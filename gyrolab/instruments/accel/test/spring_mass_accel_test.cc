// The spring-mass vertical-reference accelerometer against eq 87: amplitude and phase at
// several frequencies, the step rise, the threshold and the table p. 55 preset.
#include "gyrolab/instruments/accel/spring_mass_accel.h"

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {
namespace u = gyrolab::units;
const double g = u::g0.si();

std::shared_ptr<const sim::Diagram> Driven(const SpringMassAccelParameters& p,
                                           blocks::TimeFunction::Function f) {
  sim::DiagramBuilder b("root");
  b.Add(BuildSpringMassAccel(p));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d::Zero()));
  b.Add(std::make_shared<blocks::TimeFunction>("force", 3, std::move(f)));
  b.Connect("rate", "y", "accel", "w_ib_c");
  b.Connect("force", "y", "accel", "f_ib_c");
  b.ExportOutput("accel", "output_voltage", "e");
  return b.Build();
}

SpringMassAccelParameters Linear() {
  SpringMassAccelParameters p = VerticalReferenceSpringMass();
  p.threshold = 0.0;
  p.travel_limit = 0.0;
  return p;
}

TEST(SpringMassAccel, PresetIsTheTableVerticalReference) {
  const SpringMassAccelParameters p = VerticalReferenceSpringMass();
  EXPECT_NO_THROW(p.Validate());
  EXPECT_NEAR(p.NaturalFrequency() / (2 * kPi), 9.0, 1e-12);
  EXPECT_NEAR(p.DampingRatio(), 5.0, 1e-12);
  EXPECT_NEAR(p.DcSensitivity() * g, 1000.0 * g / std::pow(2 * kPi * 9.0, 2), 1e-12);
  EXPECT_NEAR(p.Transfer().DcGain(), p.DcSensitivity(), 1e-15);
  SpringMassAccelParameters bad = p;
  bad.spring = -1.0;
  EXPECT_THROW(bad.Validate(), ParameterError);
}

TEST(SpringMassAccel, FrequencyResponseIsEq87) {
  const SpringMassAccelParameters p = Linear();
  const TransferFunction eq87 = p.Transfer();
  const double a0 = 0.2 * g;
  for (double f_hz : {0.5, 3.0, 9.0, 30.0, 60.0}) {
    const double w = 2.0 * kPi * f_hz;
    sim::Simulator sim(Driven(p,
                              [a0, w](double t, std::span<double> y) {
                                y[0] = a0 * std::sin(w * t);
                                y[1] = y[2] = 0.0;
                              }),
                       {.step_ns = 100'000});
    const double period = 1.0 / f_hz;
    // The slow pole ω_n(ζ − √(ζ² − 1)) ≈ 5.7 rad/s: 4 s is e^-23.
    const int settle = static_cast<int>(std::ceil(4.0 / period));
    const int per = 200, periods = 2;
    double s_sum = 0.0, c_sum = 0.0;
    for (int k = 0; k < per * periods; ++k) {
      const TimeNs t = SecondsToNs((settle + static_cast<double>(k) / per) * period);
      sim.AdvanceTo(t);
      const double e = sim.Evaluate("e")[0];
      s_sum += e * std::sin(w * NsToSeconds(t));
      c_sum += e * std::cos(w * NsToSeconds(t));
    }
    const std::complex<double> measured(2 * s_sum / (per * periods) / a0,
                                        2 * c_sum / (per * periods) / a0);
    const std::complex<double> expected = eq87.Evaluate({0.0, w});
    EXPECT_LT(std::abs(measured - expected), 1e-4 * std::abs(expected)) << f_hz;
    EXPECT_NEAR(std::arg(measured), std::arg(expected), 1e-4) << f_hz;
  }
}

TEST(SpringMassAccel, StepRiseIsEq87) {
  const SpringMassAccelParameters p = Linear();
  const double a0 = 0.5 * g;
  const TimeResponse step = StepResponse(p.Transfer(), 1.0, 1e-3);
  sim::Simulator sim(Driven(p,
                            [a0](double, std::span<double> y) {
                              y[0] = a0;
                              y[1] = y[2] = 0.0;
                            }),
                     {.step_ns = 100'000});
  for (std::size_t k = 1; k < step.t_s.size(); k += 13) {
    sim.AdvanceTo(SecondsToNs(step.t_s[k]));
    EXPECT_NEAR(sim.Evaluate("e")[0], a0 * step.y[k], 1e-7 * a0 * p.DcSensitivity()) << k;
  }
  // Over-damped: no overshoot; the response time is about 2ζ/ω_n (the slow pole).
  const StepMetrics m = AnalyseStep(step, p.DcSensitivity());
  EXPECT_EQ(m.overshoots, 0);
  EXPECT_NEAR(m.response_time_s, 2.0 * 5.0 / p.NaturalFrequency(), 0.05);
}

TEST(SpringMassAccel, BelowThresholdThereIsNoOutput) {
  SpringMassAccelParameters p = VerticalReferenceSpringMass();
  for (double a : {0.9 * p.threshold, -0.9 * p.threshold, 1.2 * p.threshold, 0.5 * g}) {
    sim::Simulator sim(Driven(p,
                              [a](double, std::span<double> y) {
                                y[0] = a;
                                y[1] = y[2] = 0.0;
                              }),
                       {.step_ns = 200'000});
    sim.AdvanceTo(SecondsToNs(5.0));
    const double e = sim.Evaluate("e")[0];
    if (std::fabs(a) < p.threshold) {
      EXPECT_EQ(e, 0.0) << a;
    } else {
      // Quantized to 2 a_th of input: within a_th of the linear output.
      EXPECT_NEAR(e, a * p.DcSensitivity(), p.threshold * p.DcSensitivity() * 1.0001) << a;
      EXPECT_NE(e, 0.0);
    }
  }
}

}  // namespace
}  // namespace gyrolab::instruments
