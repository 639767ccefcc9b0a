#include "gyrolab/scenario/accel_counting_sections.h"

#include <cstdint>
#include <string>
#include <vector>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
namespace {

namespace u = gyrolab::units;
using instruments::CountingAccelParameters;
using instruments::CountingAccelType;

struct TypeKeys {
  CountingAccelType type;
  std::vector<const char*> keys;
};

// The type-specific keys, to reject one given for another type.
const std::vector<TypeKeys>& KeysByType() {
  static const std::vector<TypeKeys> keys{
      {CountingAccelType::kVibratingString,
       {"proof_mass_g", "string_mass_per_length_g_per_m", "string_length_mm", "rest_frequency_hz",
        "sum_servo_bandwidth_hz"}},
      {CountingAccelType::kPiga,
       {"pendulosity_g_cm", "angular_momentum_g_cm2_per_s", "float_damping_dyne_cm_s",
        "gimbal_inertia_g_cm2", "gimbal_servo_bandwidth_hz", "gimbal_damping_ratio",
        "encoder_counts_per_rev"}},
      {CountingAccelType::kPulseRebalanced,
       {"gating", "clock_hz", "pulse_weight_cm_per_s", "pulse_current_mA", "deadband_cm_per_s",
        "bias_ug", "scale_factor_error_ppm", "k2_ug_per_g2", "k3_ug_per_g3"}},
  };
  return keys;
}

CountingAccelType ParseType(TomlTableReader& t) {
  const auto type = t.String("type");
  if (!type) {
    t.Fail("type",
           "procedure accel-counting needs [accelerometer] type = \"vibrating_string\", "
           "\"piga\" or \"pulse_rebalanced\"");
  }
  if (*type == "vibrating_string") return CountingAccelType::kVibratingString;
  if (*type == "piga") return CountingAccelType::kPiga;
  if (*type == "pulse_rebalanced") return CountingAccelType::kPulseRebalanced;
  if (*type == "pendulous") {
    t.Fail(
        "type",
        "\"pendulous\" is run by the accel-tilt, accel-linearity, accel-centrifuge and "
        "accel-sled procedures; accel-counting takes vibrating_string, piga or pulse_rebalanced");
  }
  t.Fail("type", "unknown type '" + *type +
                     "' (known: vibrating_string, piga, pulse_rebalanced; pendulous for the "
                     "other accelerometer procedures)");
}

void ReadVsa(TomlTableReader& t, instruments::VibratingStringAccelParameters& v) {
  ReadSi(t, "proof_mass_g", u::gram, v.proof_mass, Rule::kPositive);
  // g/m → kg/m: the per-metre is SI already.
  ReadSi(t, "string_mass_per_length_g_per_m", u::gram, v.mass_per_length, Rule::kPositive);
  ReadSi(t, "string_length_mm", u::mm, v.length, Rule::kPositive);
  ReadSi(t, "rest_frequency_hz", u::Hz, v.rest_frequency_hz, Rule::kPositive);
  ReadSi(t, "sum_servo_bandwidth_hz", u::Hz, v.servo_bandwidth_hz, Rule::kNonNegative);
}

void ReadPiga(TomlTableReader& t, CountingAccelParameters& p) {
  instruments::PigaParameters& g = p.piga;
  ReadSi(t, "pendulosity_g_cm", u::g_cm, g.pendulosity, Rule::kPositive);
  ReadSi(t, "angular_momentum_g_cm2_per_s", u::g_cm2_per_s, g.angular_momentum, Rule::kPositive);
  ReadSi(t, "float_damping_dyne_cm_s", u::dyne_cm_s, g.float_damping, Rule::kPositive);
  ReadSi(t, "gimbal_inertia_g_cm2", u::g_cm2, g.gimbal_inertia, Rule::kPositive);
  ReadSi(t, "gimbal_servo_bandwidth_hz", u::Hz, g.servo_bandwidth_hz, Rule::kPositive);
  if (auto z = t.Number("gimbal_damping_ratio", g.servo_damping_ratio)) {
    if (!(*z > 0 && *z < 10)) t.Fail("gimbal_damping_ratio", "must be in (0, 10)");
    g.servo_damping_ratio = *z;
  }
  if (auto n = t.Integer("encoder_counts_per_rev", p.encoder_counts_per_rev)) {
    if (*n < 4 || *n > (std::int64_t{1} << 30)) {
      t.Fail("encoder_counts_per_rev", "must be 4 to 2^30 counts per revolution");
    }
    p.encoder_counts_per_rev = static_cast<int>(*n);
  }
}

void ReadPulse(TomlTableReader& t, instruments::PulseRebalancedAccelParameters& q) {
  if (auto gating = t.String("gating")) {
    if (*gating == "binary") {
      q.gating = instruments::PulseGating::kBinary;
    } else if (*gating == "ternary") {
      q.gating = instruments::PulseGating::kTernary;
    } else {
      t.Fail("gating", "must be \"binary\" or \"ternary\"");
    }
  }
  ReadSi(t, "clock_hz", u::Hz, q.clock_hz, Rule::kPositive);
  ReadSi(t, "pulse_weight_cm_per_s", u::cm / u::s, q.pulse_weight, Rule::kPositive);
  ReadSi(t, "pulse_current_mA", u::mA, q.pulse_current, Rule::kPositive);
  ReadSi(t, "deadband_cm_per_s", u::cm / u::s, q.deadband, Rule::kNonNegative);
  ReadSi(t, "bias_ug", u::ug, q.bias);
  ReadSi(t, "scale_factor_error_ppm", u::ppm, q.scale_error);
  ReadSi(t, "k2_ug_per_g2", u::ug_per_g2, q.k2);
  ReadSi(t, "k3_ug_per_g3", u::ug_per_g3, q.k3);
}

}  // namespace

void ReadCountingAccelerometer(TomlTableReader t, CountingAccelParameters& p) {
  if (!t.present()) {
    t.Fail("type",
           "procedure accel-counting needs an [accelerometer] table with type = "
           "\"vibrating_string\", \"piga\" or \"pulse_rebalanced\"");
  }
  const CountingAccelType type = ParseType(t);
  switch (type) {
    case CountingAccelType::kVibratingString:
      p = instruments::TypicalVibratingStringAccel();
      break;
    case CountingAccelType::kPiga:
      p = instruments::TypicalPiga();
      break;
    case CountingAccelType::kPulseRebalanced:
      p = instruments::TypicalPulseRebalancedCounting();
      break;
  }
  if (auto preset = t.String("preset")) {
    if (*preset != "typical") t.Fail("preset", "unknown preset '" + *preset + "' (known: typical)");
  }
  if (auto v = t.String("name", p.name)) p.name = *v;
  // A key of another mechanism is a mistake, not an unknown key: say whose it is.
  for (const TypeKeys& other : KeysByType()) {
    if (other.type == type) continue;
    for (const char* key : other.keys) {
      if (t.Where(key) != t.Where("")) {
        t.Fail(key, std::string("is a ") + instruments::CountingAccelTypeName(other.type) +
                        " key; this [accelerometer] has type = \"" +
                        instruments::CountingAccelTypeName(type) + "\"");
      }
    }
  }
  ReadSi(t, "velocity_random_walk_ug_per_sqrt_hz", u::ug_per_sqrt_hz, p.velocity_random_walk,
         Rule::kNonNegative);
  ReadSi(t, "noise_period_ms", u::ms, p.noise_period_s, Rule::kPositive);
  switch (type) {
    case CountingAccelType::kVibratingString:
      ReadVsa(t, p.vsa);
      break;
    case CountingAccelType::kPiga:
      ReadPiga(t, p);
      break;
    case CountingAccelType::kPulseRebalanced:
      ReadPulse(t, p.pulse);
      break;
  }
  t.Finish();
  try {
    p.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[accelerometer]: " + e.what());
  }
}

}  // namespace gyrolab::scenario
