#pragma once
// The shaker part of the vibration job ([shaker_test] of scenarios/vibration.toml): the
// scenario's gyro as its rung-1 model equation (anisoelastic coefficient S from the
// scenario's [bearings], S = m²(1/K_s − 1/K_i)/H) mounted on lab::Shaker through lab::Mount,
// its torquer current recorded with the vibration off and at each level
// (procedures/catalog/vibration.h): the [vibration] sine amplitude at each of
// sine_frequencies_hz, then the [vibration] random PSD; reduced by
// reduction/gyro/vibration_drift.h. Truth of each drift change: S ⟨a_i a_s⟩ of the programmed
// vibration (½A² d_i d_s for a sine, Σ ½A_k² d_i d_s for the random part: eq 73 at the mean
// square load, the low-frequency limit of eq 74); eq 74 with the bearing dynamics is given
// beside it in the JSON details (the rung-1 model has no bearing resonance).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {

struct VibrationScenario;

struct ShakerTestSettings {
  bool enabled = true;
  std::vector<double> sine_frequencies_hz = {50.0, 100.0, 200.0};
  bool random = true;               // a level with the [vibration] PSD
  std::string ia = "Up", oa = "N";  // mounting on the shaker table
  double settle_s = 0.2;
  double record_s = 1.0;
  double sample_rate_hz = 5000.0;
};

// [shaker_test]: enabled, sine_frequencies_hz, random, ia, oa, settle_s, record_s,
// sample_rate_hz. ConfigError at the key's line.
void ReadShakerTest(scenario::TomlTableReader t, ShakerTestSettings& settings);

struct ShakerTestOutcome {
  records::TestRecord record;
  Figures figures;  // the reduction's figures with truth
  std::vector<std::string> notes;
  nlohmann::json details = nlohmann::json::array();  // per level: eq 73 / eq 74 comparison
};

// ConfigError (naming [shaker_test]) when the settings do not fit the vibration (record_s not
// a whole number of periods, sample rate too low).
ShakerTestOutcome RunShakerTest(const VibrationScenario& scenario);

}  // namespace gyrolab::jobs
