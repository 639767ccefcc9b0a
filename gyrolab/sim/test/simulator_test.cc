#include "gyrolab/sim/simulator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::sim {
namespace {

// Minimal local blocks so the sim tests do not depend on blocks/ (which depends on sim).
class ConstantSource final : public Block {
 public:
  ConstantSource(std::string name, double value) : Block(std::move(name)), value_(value) {
    y_out_ = DeclareOutputPort("y");
  }
  void CalcOutputs(const BlockContext&, const BlockOutputs& out) const override {
    out.scalar(y_out_) = value_;
  }

 private:
  double value_;
  OutputPort y_out_;
};

class Ramp final : public Block {
 public:
  explicit Ramp(std::string name, double nan_after = 1e300)
      : Block(std::move(name)), nan_after_(nan_after) {
    y_out_ = DeclareOutputPort("y");
  }
  void CalcOutputs(const BlockContext& c, const BlockOutputs& out) const override {
    out.scalar(y_out_) = c.time_s() > nan_after_ ? std::nan("") : c.time_s();
  }

 private:
  double nan_after_;
  OutputPort y_out_;
};

class Scale final : public Block {
 public:
  Scale(std::string name, double k, int size = 1) : Block(std::move(name)), k_(k) {
    u_in_ = DeclareInputPort("u", size);
    y_out_ = DeclareOutputPort("y", size);
  }
  void CalcOutputs(const BlockContext& c, const BlockOutputs& out) const override {
    auto u = c.input(u_in_);
    for (std::size_t i = 0; i < u.size(); ++i) out[y_out_][i] = k_ * u[i];
  }

 private:
  double k_;
  InputPort u_in_;
  OutputPort y_out_;
};

class Integrate final : public Block {
 public:
  Integrate(std::string name, double x0 = 0.0) : Block(std::move(name)), x0_(x0) {
    u_in_ = DeclareInputPort("u", 1, /*feedthrough=*/false);
    y_out_ = DeclareOutputPort("y");
    DeclareContinuousState(1);
  }
  void SetInitialState(std::span<double> xc, std::span<double>) const override { xc[0] = x0_; }
  void CalcOutputs(const BlockContext& c, const BlockOutputs& out) const override {
    out.scalar(y_out_) = c.xc()[0];
  }
  void CalcDerivatives(const BlockContext& c, std::span<double> xdot) const override {
    xdot[0] = c.scalar_input(u_in_);
  }

 private:
  double x0_;
  InputPort u_in_;
  OutputPort y_out_;
};

class Hold final : public Block {
 public:
  Hold(std::string name, TimeNs period) : Block(std::move(name)) {
    u_in_ = DeclareInputPort("u", 1, false);
    y_out_ = DeclareOutputPort("y");
    DeclareDiscreteState(1, period);
  }
  void CalcOutputs(const BlockContext& c, const BlockOutputs& out) const override {
    out.scalar(y_out_) = c.xd()[0];
  }
  void DiscreteUpdate(const BlockContext& c, std::span<double> next, RandomStream*) const override {
    next[0] = c.scalar_input(u_in_);
  }

 private:
  InputPort u_in_;
  OutputPort y_out_;
};

// ẍ = −ω² x as two integrators and a gain: x(t) = cos ωt.
std::shared_ptr<const Diagram> Oscillator(double omega) {
  DiagramBuilder b("oscillator");
  b.Add(std::make_shared<Integrate>("position", 1.0));
  b.Add(std::make_shared<Integrate>("velocity", 0.0));
  b.Add(std::make_shared<Scale>("spring", -omega * omega));
  b.Connect("velocity", "y", "position", "u");
  b.Connect("position", "y", "spring", "u");
  b.Connect("spring", "y", "velocity", "u");
  b.ExportOutput("position", "y", "x");
  return b.Build();
}

TEST(Simulator, IntegratesAConstantExactly) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<ConstantSource>("c", 2.5));
  b.Add(std::make_shared<Integrate>("i"));
  b.Connect("c", "y", "i", "u");
  Simulator sim(b.Build(), {.step_ns = 3'000'000});
  sim.AdvanceTo(SecondsToNs(1.0));
  // RK4 is exact for polynomial solutions of degree ≤ 4; only rounding remains.
  EXPECT_NEAR(sim.context().continuous_state()[0], 2.5, 1e-13);
  EXPECT_EQ(sim.context().time_ns(), kNsPerSecond);
}

TEST(Simulator, Rk4OscillatorErrorScalesWithTheFourthPowerOfTheStep) {
  const double omega = kTwoPi;
  auto error = [&](TimeNs h) {
    Simulator sim(Oscillator(omega), {.step_ns = h});
    // At t = 1.25 s, a zero crossing, the phase error (global O(h⁴)) dominates; at a peak
    // only the amplitude error (O(h⁵)) would show.
    sim.AdvanceTo(SecondsToNs(1.25));
    return std::fabs(sim.Evaluate("x")[0] - std::cos(omega * 1.25));
  };
  const double e1 = error(10'000'000), e2 = error(5'000'000);
  // Global error O(h⁴): halving h divides it by 16 (within 10 % asymptotically).
  EXPECT_NEAR(e1 / e2, 16.0, 1.6);
  EXPECT_LT(e2, 1e-6);
}

TEST(Simulator, DormandPrinceMeetsItsToleranceOnTheOscillator) {
  const double omega = kTwoPi;
  Simulator sim(Oscillator(omega), {.integrator = Integrator::kDormandPrince45,
                                    .step_ns = 1'000'000,
                                    .relative_tolerance = 1e-10,
                                    .absolute_tolerance = 1e-12});
  sim.AdvanceTo(SecondsToNs(10.0));
  // Local tolerance 1e-10 over ~10 periods accumulates to well under 1e-7.
  EXPECT_NEAR(sim.Evaluate("x")[0], std::cos(omega * 10.0), 1e-7);
  EXPECT_GT(sim.steps_taken(), 10);
  EXPECT_LT(sim.steps_taken(), 20000);
}

TEST(Simulator, DiscreteUpdatesAndLogsLandExactlyOnTheNanosecondGrid) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<Ramp>("ramp"));
  b.Add(std::make_shared<Hold>("hold", 10'000'000));
  b.Add(std::make_shared<Integrate>("i"));
  b.Connect("ramp", "y", "hold", "u");
  b.Connect("hold", "y", "i", "u");
  Simulator sim(b.Build(), {.step_ns = 3'000'000});
  auto& log = sim.AddLog("hold.y", 10'000'000);
  sim.AdvanceTo(SecondsToNs(0.1));
  ASSERT_EQ(log.samples(), 11u);
  for (std::size_t k = 0; k < log.samples(); ++k) {
    EXPECT_EQ(log.times_ns()[k], static_cast<TimeNs>(k) * 10'000'000);
    // The held value logged at t_k is the ramp sampled at t_k.
    EXPECT_NEAR(log.sample(k)[0], 0.01 * static_cast<double>(k), 1e-15);
  }
  // ∫ of the staircase: Σ_{k<10} 0.01 k · 0.01 = 0.0045.
  EXPECT_NEAR(sim.context().continuous_state()[0], 0.0045, 1e-15);
}

TEST(Simulator, NonFiniteStateNamesTheTimeAndTheBlock) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<Ramp>("source", 0.5));
  b.Add(std::make_shared<Integrate>("integrator"));
  b.Connect("source", "y", "integrator", "u");
  Simulator sim(b.Build(), {.step_ns = 100'000'000});
  try {
    sim.AdvanceTo(SecondsToNs(1.0));
    FAIL() << "expected SimulationError";
  } catch (const SimulationError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("integrator"), std::string::npos) << message;
    EXPECT_NE(message.find("t = 0.6"), std::string::npos) << message;
  }
}

TEST(DiagramBuilder, RejectsSizeMismatch) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<ConstantSource>("c", 1.0));
  b.Add(std::make_shared<Scale>("s", 1.0, 3));
  EXPECT_THROW(b.Connect("c", "y", "s", "u"), WiringError);
}

TEST(DiagramBuilder, RejectsAnUnconnectedInputNamingIt) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<Integrate>("lonely"));
  try {
    b.Build();
    FAIL();
  } catch (const WiringError& e) {
    EXPECT_NE(std::string(e.what()).find("root/lonely.u"), std::string::npos) << e.what();
  }
}

TEST(DiagramBuilder, RejectsAnAlgebraicLoopButAcceptsOneBrokenByAnIntegrator) {
  DiagramBuilder loop("root");
  loop.Add(std::make_shared<Scale>("a", 0.5));
  loop.Add(std::make_shared<Scale>("b", 0.5));
  loop.Connect("a", "y", "b", "u");
  loop.Connect("b", "y", "a", "u");
  try {
    loop.Build();
    FAIL();
  } catch (const WiringError& e) {
    EXPECT_NE(std::string(e.what()).find("algebraic loop"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Oscillator(1.0));
}

TEST(DiagramBuilder, RejectsADoublyConnectedInput) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<ConstantSource>("c1", 1.0));
  b.Add(std::make_shared<ConstantSource>("c2", 1.0));
  b.Add(std::make_shared<Integrate>("i"));
  b.Connect("c1", "y", "i", "u");
  b.Connect("c2", "y", "i", "u");
  EXPECT_THROW(b.Build(), WiringError);
}

TEST(DiagramBuilder, InlinesANestedDiagramUnderItsName) {
  DiagramBuilder inner("gyro");
  inner.Add(std::make_shared<Scale>("gain", 3.0));
  inner.Add(std::make_shared<Integrate>("float"));
  inner.Connect("gain", "y", "float", "u");
  inner.ExportInput("gain", "u", "rate");
  inner.ExportOutput("float", "y", "angle");
  DiagramBuilder outer("rig");
  outer.Add(std::make_shared<ConstantSource>("table", 2.0));
  outer.Add(inner.Build());
  outer.Connect("table", "y", "gyro", "rate");
  outer.ExportOutput("gyro", "angle", "angle");
  auto diagram = outer.Build();
  EXPECT_EQ(diagram->LeafIndex("gyro/float"), 2);
  Simulator sim(diagram, {.step_ns = 1'000'000});
  sim.AdvanceTo(SecondsToNs(2.0));
  EXPECT_NEAR(sim.Evaluate("angle")[0], 12.0, 1e-12);
  EXPECT_NEAR(sim.Evaluate("gyro/float.y")[0], 12.0, 1e-12);
}

TEST(Context, FixedRootInputsDriveTheDiagram) {
  DiagramBuilder b("root");
  b.Add(std::make_shared<Integrate>("i"));
  b.ExportInput("i", "u", "rate");
  Simulator sim(b.Build(), {.step_ns = 1'000'000});
  sim.context().FixInput("rate", Eigen::VectorXd::Constant(1, 4.0));
  sim.AdvanceTo(SecondsToNs(0.5));
  EXPECT_NEAR(sim.context().continuous_state()[0], 2.0, 1e-13);
  EXPECT_THROW(sim.context().FixInput("rate", Eigen::VectorXd::Zero(2)), WiringError);
}

}  // namespace
}  // namespace gyrolab::sim
