#include "gyrolab/instruments/accel/counting_accel.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/noise/noise_blocks.h"
#include "gyrolab/core/error.h"

namespace gyrolab::instruments {
namespace {

// The mechanism's outputs, exported under their own names.
std::vector<const char*> MechanismOutputs(CountingAccelType type) {
  switch (type) {
    case CountingAccelType::kVibratingString:
      return {"f1", "f2", "frequency_difference", "cycle_difference", "velocity", "bias_tension"};
    case CountingAccelType::kPiga:
      return {"gimbal_angle", "gimbal_rate", "float_angle", "velocity", "torquer_current"};
    case CountingAccelType::kPulseRebalanced:
      break;
  }
  return {"pulse_count",     "velocity",        "fine_velocity", "stored_velocity",
          "torquer_current", "sensed_velocity", "ia_velocity"};
}

}  // namespace

std::string CountingAccelTypeName(CountingAccelType type) {
  switch (type) {
    case CountingAccelType::kVibratingString:
      return "vibrating_string";
    case CountingAccelType::kPiga:
      return "piga";
    case CountingAccelType::kPulseRebalanced:
      break;
  }
  return "pulse_rebalanced";
}

void CountingAccelParameters::Validate() const {
  switch (type) {
    case CountingAccelType::kVibratingString:
      vsa.Validate();
      break;
    case CountingAccelType::kPiga:
      piga.Validate();
      if (encoder_counts_per_rev < 4) {
        throw ParameterError("PIGA encoder_counts_per_rev: must be >= 4");
      }
      break;
    case CountingAccelType::kPulseRebalanced:
      pulse.Validate();
      break;
  }
  if (!(velocity_random_walk >= 0 && std::isfinite(velocity_random_walk))) {
    throw ParameterError("counting accelerometer velocity_random_walk: must be >= 0");
  }
  if (!(noise_period_s > 0 && std::isfinite(noise_period_s))) {
    throw ParameterError("counting accelerometer noise_period_s: must be > 0");
  }
}

double CountingAccelParameters::EncoderQuantum() const {
  return 2.0 * std::numbers::pi / encoder_counts_per_rev;
}

CountingAccelParameters TypicalVibratingStringAccel() {
  CountingAccelParameters p;
  p.type = CountingAccelType::kVibratingString;
  p.name = "vibrating-string accelerometer";
  return p;
}

CountingAccelParameters TypicalPiga() {
  CountingAccelParameters p;
  p.type = CountingAccelType::kPiga;
  p.name = "PIGA";
  return p;
}

CountingAccelParameters TypicalPulseRebalancedCounting() { return CountingAccelParameters{}; }

CountingClosedForm CountingAccelClosedForm(const CountingAccelParameters& p) {
  CountingClosedForm c;
  switch (p.type) {
    case CountingAccelType::kVibratingString:
      if (p.vsa.servo_bandwidth_hz > 0) {
        // Eq 94 with f₁ + f₂ = S held.
        c.k1 = 1.0 / p.vsa.VelocityPerCycle();
      } else {
        // f₀(√(1+x) − √(1−x)) = f₀(x + x³/8 + ...), x = m a/(2T₀).
        const double b = p.vsa.proof_mass / (2.0 * p.vsa.RestTension());
        c.k1 = p.vsa.rest_frequency_hz * b;
        c.k3 = b * b / 8.0;
      }
      break;
    case CountingAccelType::kPiga:
      // Eq 99: Θ̇ = (m l/H) a, counted in encoder quanta.
      c.k1 = p.piga.AnglePerVelocity() / p.EncoderQuantum();
      break;
    case CountingAccelType::kPulseRebalanced: {
      // Ṅ = a_s/w with a_s of eq 101, normalised to unit coefficient on a.
      const double s = 1.0 + p.pulse.scale_error;
      c.k1 = s / p.pulse.pulse_weight;
      c.k0 = p.pulse.bias / s;
      c.k2 = p.pulse.k2 / s;
      c.k3 = p.pulse.k3 / s;
      break;
    }
  }
  return c;
}

std::shared_ptr<const sim::Diagram> BuildCountingAccel(const CountingAccelParameters& p,
                                                       const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  std::shared_ptr<const sim::Diagram> mechanism;
  switch (p.type) {
    case CountingAccelType::kVibratingString:
      mechanism = BuildVibratingStringAccel(p.vsa, "mechanism");
      break;
    case CountingAccelType::kPiga:
      mechanism = BuildPiga(p.piga, "mechanism");
      break;
    case CountingAccelType::kPulseRebalanced:
      mechanism = BuildPulseRebalancedAccel(p.pulse, "mechanism");
      break;
  }
  b.Add(mechanism);
  // f_ib_c + (n, 0, 0): the noise along IA.
  if (p.velocity_random_walk > 0) {
    b.Add(std::make_shared<blocks::WhiteNoise>("ia_noise", p.velocity_random_walk,
                                               SecondsToNs(p.noise_period_s)));
  } else {
    b.Add(std::make_shared<blocks::Constant>("ia_noise", Eigen::VectorXd::Zero(1)));
  }
  b.Add(std::make_shared<blocks::Gain>("ia_direction", Eigen::MatrixXd(Eigen::Vector3d::UnitX())));
  b.Add(std::make_shared<blocks::Summer>("f_sum", std::vector<double>{1.0, 1.0}, 3));
  b.Connect("ia_noise", "y", "ia_direction", "u");
  b.Connect("ia_direction", "y", "f_sum", "in1");
  b.ExportInput("f_sum", "in0", "f_ib_c");
  b.Connect("f_sum", "y", "mechanism", "f_ib_c");
  b.ExportInput("mechanism", "w_ib_c", "w_ib_c");
  b.ExportOutput("ia_noise", "y", "ia_noise");
  for (const char* port : MechanismOutputs(p.type)) b.ExportOutput("mechanism", port, port);
  // The count: the VSA's and the pulse loop's own integer counters, the PIGA's encoder.
  switch (p.type) {
    case CountingAccelType::kVibratingString:
      b.ExportOutput("mechanism", "cycle_difference", "count");
      break;
    case CountingAccelType::kPiga:
      b.Add(std::make_shared<blocks::Gain>("encoder_scale", 1.0 / p.EncoderQuantum()));
      b.Add(std::make_shared<blocks::Quantizer>("encoder", 1.0));
      b.Connect("mechanism", "gimbal_angle", "encoder_scale", "u");
      b.Connect("encoder_scale", "y", "encoder", "u");
      b.ExportOutput("encoder", "y", "count");
      break;
    case CountingAccelType::kPulseRebalanced:
      b.ExportOutput("mechanism", "pulse_count", "count");
      break;
  }
  return b.Build();
}

}  // namespace gyrolab::instruments
