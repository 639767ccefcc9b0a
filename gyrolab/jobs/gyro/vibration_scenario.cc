#include "gyrolab/jobs/gyro/vibration_scenario.h"

#include <cmath>
#include <sstream>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

Eigen::Vector3d InPlane(double theta) { return {std::sin(theta), 0.0, std::cos(theta)}; }

// "f:level, f:level, ..." (Hz : g²/Hz).
std::vector<lab::PsdPoint> ParsePsd(scenario::TomlTableReader& t, const std::string& key,
                                    const std::string& text) {
  std::vector<lab::PsdPoint> psd;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ',')) {
    lab::PsdPoint p;
    char colon = 0;
    std::stringstream one(item);
    if (!(one >> p.frequency_hz >> colon >> p.g2_per_hz) || colon != ':') {
      t.Fail(key, "'" + item + "' is not 'frequency_Hz:level_g2_per_Hz'");
    }
    if (!psd.empty() && p.frequency_hz <= psd.back().frequency_hz)
      t.Fail(key, "frequencies must increase");
    if (!(p.frequency_hz > 0 && p.g2_per_hz > 0)) t.Fail(key, "frequency and level must be > 0");
    psd.push_back(p);
  }
  if (psd.size() < 2) t.Fail(key, "needs at least two points");
  return psd;
}

}  // namespace

VibrationScenario DefaultVibrationScenario() {
  VibrationScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.gyro.angle_random_walk = s.gyro.markov_sigma = 0.0;
  s.bearings.rotor_mass = 0.1;  // 100 g rotor
  s.bearings.axial_stiffness = 2.0e7;
  s.bearings.radial_stiffness = 1.8e7;
  s.bearings.damping_ratio = 0.05;
  s.sine.direction = InPlane(s.angle);
  s.sine.sine_amplitude = 5 * u::g0.si();
  s.sine.sine_frequency_hz = 100.0;
  s.random.direction = InPlane(s.angle);
  s.random.psd = {{20.0, 0.04}, {1000.0, 0.04}};
  s.random.random_resolution_hz = 10.0;
  s.coning.angular_amplitude = {100e-6, 0.0, 100e-6};
  s.coning.angular_frequency_hz = 20.0;
  return s;
}

VibrationScenario ParseVibrationScenario(std::string_view text, const std::string& source) {
  return ParseVibrationScenario(scenario::ParseScenarioDocument(text, source));
}

VibrationScenario ParseVibrationScenario(const scenario::ScenarioDocument& doc) {
  VibrationScenario s = DefaultVibrationScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "vibration", s.name, s.seed);
  scenario::ReadGyro(top.Table("gyro"), s.gyro);
  scenario::TomlTableReader b = top.Table("bearings");
  if (b.present()) {
    scenario::ReadSi(b, "rotor_mass_g", u::gram, s.bearings.rotor_mass, scenario::Rule::kPositive);
    scenario::ReadSi(b, "axial_stiffness_N_per_m", u::N / u::m, s.bearings.axial_stiffness,
                     scenario::Rule::kPositive);
    scenario::ReadSi(b, "radial_stiffness_N_per_m", u::N / u::m, s.bearings.radial_stiffness,
                     scenario::Rule::kPositive);
    if (auto v = b.Number("damping_ratio", s.bearings.damping_ratio)) {
      if (!(*v > 0 && *v < 1)) b.Fail("damping_ratio", "must be > 0 and < 1");
      s.bearings.damping_ratio = *v;
    }
    b.Finish();
  }
  scenario::TomlTableReader v = top.Table("vibration");
  if (v.present()) {
    scenario::ReadSi(v, "angle_from_sa_deg", u::deg, s.angle);
    s.sine.direction = s.random.direction = InPlane(s.angle);
    scenario::ReadSi(v, "static_load_g", u::g0, s.static_load, scenario::Rule::kNonNegative);
    scenario::ReadSi(v, "sine_amplitude_g", u::g0, s.sine.sine_amplitude,
                     scenario::Rule::kNonNegative);
    if (auto x = v.Number("sine_frequency_hz", s.sine.sine_frequency_hz)) {
      if (!(*x > 0 && *x <= 5000)) v.Fail("sine_frequency_hz", "must be > 0 and <= 5000 Hz");
      s.sine.sine_frequency_hz = *x;
    }
    if (auto x = v.String("psd")) s.random.psd = ParsePsd(v, "psd", *x);
    if (auto x = v.Number("random_resolution_hz", s.random.random_resolution_hz)) {
      if (!(*x >= 1 && *x <= 100)) v.Fail("random_resolution_hz", "must be 1 to 100 Hz");
      s.random.random_resolution_hz = *x;
    }
    if (s.random.psd.back().frequency_hz > 2000) v.Fail("psd", "must end at or below 2000 Hz");
    scenario::ReadSi(v, "coning_amplitude_ia_urad", u::urad, s.coning.angular_amplitude[0],
                     scenario::Rule::kNonNegative);
    scenario::ReadSi(v, "coning_amplitude_sa_urad", u::urad, s.coning.angular_amplitude[2],
                     scenario::Rule::kNonNegative);
    scenario::ReadSi(v, "coning_phase_deg", u::deg, s.coning.angular_phase[2]);
    if (auto x = v.Number("coning_frequency_hz", s.coning.angular_frequency_hz)) {
      if (!(*x > 0 && *x <= 200)) v.Fail("coning_frequency_hz", "must be > 0 and <= 200 Hz");
      s.coning.angular_frequency_hz = *x;
    }
    v.Finish();
  }
  s.random.seed = s.seed;
  ReadShakerTest(top.Table("shaker_test"), s.shaker_test);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
